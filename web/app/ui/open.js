// The one way in: every open (drop, file picker, ?url=, window.viewer.load, the demo) goes
// through open(). It sets document.body.dataset.state, shows progress for anything longer than a
// blink, and on any failure shows the error sentence while the capture already open stays open.
// An array opens as one measurement (state/open-model.js): the files that open do, a notice names the rest.
import { openModel } from '../state/open-model.js';
import { openingName } from '../state/source.js';

const PROGRESS_DELAY_MS = 150;

export function isCancel(err) {
  return err?.name === 'AbortError' || err?.code === 'CANCELLED';
}

// What to do, for the reader's errors whose sentence says what is wrong but not that.
const ADVICE = {
  BINARY: 'Open a TSV or C3D file that QTM exports (File > Export > To TSV, or To C3D).',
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
  if (err.code === 'OFFLINE') return `${msg} Connect to the network and open the link again, or download the file when online and drop it here.`;
  if (err.code === 'HTTP') {
    const what = err.status === 404 ? 'There is no file at that address: check the link.' : 'The server refused the file: try again later, or download it and drop it here.';
    return `${msg} ${what}`;
  }
  if (err.name === 'CaptureError' || 'line' in err) return ADVICE[err.code] ? `${msg} ${ADVICE[err.code]}` : msg;
  if (err instanceof TypeError && /fetch/i.test(msg)) return `The file could not be downloaded (${msg}). Check the address, and that the server allows it to be read from this page.`;
  return /[.!?]$/.test(msg) ? msg : `${msg}.`;
}

// The notice after a measurement opened: which files failed (one FILE_FAILED notice each), which
// do not belong together; null if none.
function measurementNotice(model) {
  if (!model.notices.length) return null;
  const failed = model.notices.filter((n) => n.code === 'FILE_FAILED').length;
  const opened = model.files.length;
  const heading = failed
    ? `Opened ${opened} of ${opened + failed} files of “${model.name}”`
    : `Not all files are of “${model.name}”`;
  return { heading, sentence: model.notices.map((n) => n.message).join(' '), kind: failed ? 'error' : 'info' };
}

// One open at a time: a newer open (or Cancel, or Escape) aborts the one before, whose result is
// then dropped. onModel(model): a model opened (state/open-model.js) and is the page's now.
export function createOpener({ onModel, hasCapture, notice, progress, maxBytes }) {
  let current = null;

  function setState(s) {
    document.body.dataset.state = s;
  }

  // quiet: open without touching the page's state or message (a fallback behind an error).
  async function open(source, { quiet = false } = {}) {
    const name = openingName(source);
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
    const superseded = () => {
      if (job !== current) throw Object.assign(new Error('Superseded by a newer open.'), { name: 'AbortError' });
      if (job.controller.signal.aborted) throw Object.assign(new Error('Cancelled.'), { name: 'AbortError' });
    };
    try {
      const model = await openModel(source, { onProgress, signal: job.controller.signal, maxBytes });
      superseded();
      onModel(model);
      const said = measurementNotice(model);
      if (said && !quiet) notice.show(said.heading, said.sentence, said.kind);
      if (!quiet) setState('ready');
      return model;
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
