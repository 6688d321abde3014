// The one way in: every open (drop, file picker, ?url=, window.viewer.load, the demo) goes
// through open(). It sets document.body.dataset.state, shows progress for anything longer than a
// blink, and on any failure shows the error sentence while the capture already open stays open.
// An array opens as one measurement (openCaptures): the files that open do, a notice names the rest.
import { openCapture, openCaptures } from '../../lib/index.js';
import { baseFile } from '../state/model.js';
import { isUrl, sourceName } from '../state/source.js';

const PROGRESS_DELAY_MS = 150;

export function isCancel(err) {
  return err?.name === 'AbortError' || err?.code === 'CANCELLED';
}

// What to do, for the reader's errors whose sentence says what is wrong but not that.
const ADVICE = {
  BINARY: 'Open the TSV file that QTM exports (File > Export > To TSV).',
  EMPTY_FILE: 'Export the measurement from QTM again (File > Export > To TSV).',
  NO_DATA: 'Export the measurement from QTM again, with its frames (File > Export > To TSV).',
  BAD_NUMBER: 'Correct that field in a text editor, or export the measurement from QTM again.',
};

// The sentence to show for any failure. CaptureError messages are full sentences already
// ("Line 1204, column 37: expected a number for 'Drone Z', found '12,5'.").
export function errorSentence(err) {
  if (!err) return 'Unknown error.';
  const msg = String(err.message || err);
  // Where fetching a URL failed, say what to do about it as well.
  if (err.code === 'NETWORK') {
    return `${msg} If the server did not allow this page to read the file (CORS), ask its owner to send Access-Control-Allow-Origin, or download the file and drop it here.`;
  }
  if (err.code === 'HTTP') {
    const what = err.status === 404 ? 'There is no file at that address: check the link.' : 'The server refused the file: try again later, or download it and drop it here.';
    return `${msg} ${what}`;
  }
  if (err.name === 'CaptureError' || 'line' in err) return ADVICE[err.code] ? `${msg} ${ADVICE[err.code]}` : msg;
  if (err instanceof TypeError && /fetch/i.test(msg)) return `The file could not be downloaded (${msg}). Check the address, and that the server allows it to be read from this page.`;
  return /[.!?]$/.test(msg) ? msg : `${msg}.`;
}

// A URL as an absolute address; anything else as it is.
const absolute = (source) => (isUrl(source) ? new URL(String(source), location.href).href : source);

// The members of a set as { name, source } (source: a File, Blob or absolute URL).
function members(list) {
  return list.map((entry) => {
    if (entry && typeof entry === 'object' && 'source' in entry && !(entry instanceof Blob)) {
      return { name: String(entry.name), source: absolute(entry.source) };
    }
    return { name: sourceName(entry), source: absolute(entry) };
  });
}

// The notice after a set opened: which files failed, which do not belong together; null if none.
function setNotice(set) {
  if (!set.notices.length) return null;
  const failed = set.files.filter((f) => f.error).length;
  const opened = set.files.length - failed;
  const heading = failed
    ? `Opened ${opened} of ${set.files.length} files of “${set.name}”`
    : `Not all files are of “${set.name}”`;
  return { heading, sentence: set.notices.map((n) => n.message).join(' '), kind: failed ? 'error' : 'info' };
}

// About 85 lines: one job's controller, progress timer and state changes are shared by the
// single-file and the set paths.
export function createOpener({ onCapture, hasCapture, notice, progress, maxBytes }) {
  let current = null;

  function setState(s) {
    document.body.dataset.state = s;
  }

  // quiet: open without touching the page's state or message (a fallback behind an error).
  async function open(source, { quiet = false } = {}) {
    const list = Array.isArray(source) ? members(source) : null;
    const name = list ? (list.length === 1 ? list[0].name : `${list.length} files`) : sourceName(source);
    current?.controller.abort();
    const job = { controller: new AbortController(), name };
    current = job;
    if (!quiet) {
      setState('loading');
      notice.hide();
    }
    const started = performance.now();
    let last = { bytesDone: 0, bytesTotal: 0 };
    let shown = false;
    const timer = setTimeout(() => {
      if (job !== current) return;
      shown = true;
      progress.show(name, () => job.controller.abort());
      progress.update(last.bytesDone, last.bytesTotal, performance.now() - started);
    }, PROGRESS_DELAY_MS);
    const onProgress = (p) => {
      if (job !== current) return;
      last = p;
      if (shown) progress.update(p.bytesDone, p.bytesTotal, performance.now() - started);
    };
    const options = { onProgress, signal: job.controller.signal, ...(maxBytes ? { maxBytes } : {}) };
    const superseded = () => {
      if (job !== current) throw Object.assign(new Error('Superseded by a newer open.'), { name: 'AbortError' });
      if (job.controller.signal.aborted) throw Object.assign(new Error('Cancelled.'), { name: 'AbortError' });
    };
    try {
      if (list) {
        const set = await openCaptures(list, options);
        superseded();
        const captures = set.files.filter((f) => f.capture).map((f) => f.capture);
        onCapture(captures[baseFile(captures)], { name: set.name, source: list[0].source, sources: list }, set);
        const said = setNotice(set);
        if (said && !quiet) notice.show(said.heading, said.sentence, said.kind);
        if (!quiet) setState('ready');
        return set;
      }
      const capture = await openCapture(absolute(source), options);
      superseded();
      onCapture(capture, { name, source });
      if (!quiet) setState('ready');
      return capture;
    } catch (err) {
      if (job === current && !quiet) {
        if (isCancel(err)) {
          notice.show(`Opening “${name}” was cancelled.`, '', 'info');
          setState(hasCapture() ? 'ready' : 'error');
        } else {
          notice.show(`Could not open “${name}”`, errorSentence(err), 'error');
          setState('error');
          console.warn('[viewer] open failed:', err);
        }
      }
      throw err;
    } finally {
      clearTimeout(timer);
      if (job === current) {
        progress.hide();
        current = null;
      }
    }
  }

  return { open, cancel: () => current?.controller.abort() };
}
