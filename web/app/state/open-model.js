// The one way from a source to a model, for the page's open (ui/open.js) and the comparison
// (state/compare.js): a File, Blob or URL opens as one file (web/lib openCapture), an array (of
// them or of { name, source }) as one measurement (openCaptures: the files that open do, the
// model's notices name the rest); either way state/model.js builds the model and picks its time
// base, and the C++ measures its force plates' loads and contacts (state/plate-load.js). Rejects with the reader's CaptureError (NONE_OPENED when no file of a list opened,
// CANCELLED when `signal` aborts).
import { measurementOf, openCapture, openCaptures } from '../../lib/index.js';
import { measurementModel, oneFile } from './model.js';
import { preparePlateLoads } from './plate-load.js';
import { absolute, sourceName } from './source.js';

// The members of a list as { name, source } (source: a File, Blob or absolute URL).
function members(list) {
  return list.map((entry) => {
    if (entry && typeof entry === 'object' && 'source' in entry && !(entry instanceof Blob)) {
      return { name: String(entry.name), source: absolute(entry.source) };
    }
    return { name: sourceName(entry), source: absolute(entry) };
  });
}

// maxBytes: web/lib's size limit (absent: its default).
export async function openModel(source, options = {}) {
  const model = await readModel(source, options);
  await preparePlateLoads(model.files.map((f) => f.capture));
  return model;
}

async function readModel(source, { onProgress, signal, maxBytes } = {}) {
  const options = { onProgress, signal, ...(maxBytes ? { maxBytes } : {}) };
  if (Array.isArray(source)) {
    const list = members(source);
    const set = await openCaptures(list, options);
    const files = set.files.map((f) => ({ ...f, source: list[f.input] }));
    return measurementModel({ ...set, files }, { name: set.name, source: list[0].source, sources: list });
  }
  const capture = await openCapture(absolute(source), options);
  const opened = { name: sourceName(source), source };
  // A C3D is a measurement of its own: its markers, bodies, analog and plates (web/lib measurementOf).
  if (capture.parts) {
    const set = measurementOf(opened.name, capture);
    return measurementModel({ ...set, files: set.files.map((f) => ({ ...f, source: opened })) }, opened);
  }
  return measurementModel(oneFile(capture, opened), opened);
}
