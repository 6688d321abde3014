// The Export menu: CSV of the range and the visible channels (ui/csv.js; tidy, or wide for
// spreadsheets, with the events at each frame), the events' own CSV (as `sixdof events` writes
// it), PNG of the 3D view and of the plots (asked of the scene and the plots), video of the 3D
// view over the range: frame by frame at capture time (ui/video-dialog.js), or recorded in real
// time where WebCodecs is absent.
import { plural } from '../format.js';
import { captureCsv, eventsCsv, measurementCsvs } from './csv.js';
import { cycleCurvesCsv, cycleTableCsv } from './cycles-csv.js';
import { canEncodeFrames, createVideoDialog } from './video-dialog.js';

export function download(blob, name) {
  const url = URL.createObjectURL(blob);
  const a = document.createElement('a');
  a.href = url;
  a.download = name;
  a.hidden = true;
  document.body.append(a);
  a.click();
  a.remove();
  setTimeout(() => URL.revokeObjectURL(url), 60_000);
}

// VP8 first: much cheaper to encode than VP9 in software, and every player reads it.
export const VIDEO_TYPES = ['video/webm;codecs=vp8', 'video/webm;codecs=vp9', 'video/webm'];

// The fallback without WebCodecs: records the 3D view (scene.captureStream) while the playhead
// plays the range once, at the current speed (wall-clock time, so a slow machine drops frames),
// for at least a second; a recording with no data is an error, not an empty file.
export function recordWebm(scene, playhead, { fps = 30 } = {}) {
  const cannot = () => Promise.reject(new Error('This browser cannot record video of the page.'));
  if (typeof MediaRecorder === 'undefined') return cannot();
  const type = VIDEO_TYPES.find((t) => MediaRecorder.isTypeSupported(t));
  if (!type) return Promise.reject(new Error('This browser cannot encode WebM video.'));
  const stream = scene.captureStream(fps);
  if (!stream) return cannot();
  const rec = new MediaRecorder(stream, { mimeType: type, videoBitsPerSecond: 8e6 });
  const chunks = [];
  rec.ondataavailable = (e) => e.data.size && chunks.push(e.data);
  const [t0, t1] = playhead.bounds();
  const wasLoop = playhead.loop;
  return new Promise((ok, fail) => {
    let off = () => {};
    let started = 0;
    rec.onstop = () => {
      off();
      playhead.setLoop(wasLoop);
      stream.getTracks().forEach((t) => t.stop());
      const blob = new Blob(chunks, { type: 'video/webm' });
      if (blob.size) ok(blob);
      else fail(new Error('The browser recorded no video.'));
    };
    rec.onerror = (e) => fail(e.error ?? new Error('Recording failed.'));
    const stop = () => {
      // At least a second of recording, so the encoder has produced data.
      const wait = Math.max(200, 1000 - (performance.now() - started));
      setTimeout(() => rec.state === 'recording' && rec.stop(), wait);
    };
    playhead.pause();
    playhead.setLoop(false);
    playhead.seek(t0);
    scene.render();
    rec.start(250);
    started = performance.now();
    off = playhead.on('state', (s) => {
      if (!s.playing && rec.state === 'recording') stop();
    });
    // play() stops by itself at the end of the range.
    setTimeout(() => {
      playhead.play();
      if (!playhead.playing) stop();
    }, 150);
  });
}

// events: state/events.js (its accepted list: the pending group is not yet the user's).
export function createExport({ button, menu, store, playhead, scene, plots, toast, notice, cycles = null, events = null }) {
  const base = () => (store.model?.source.name ?? 'capture').replace(/\.[^.]+$/, '');
  const rangeTag = () => {
    const r = playhead.range;
    return r ? `_${r[0].toFixed(2)}-${r[1].toFixed(2)}s` : '';
  };
  const video = createVideoDialog({
    dialog: document.getElementById('video-dialog'),
    store,
    playhead,
    scene,
    title: () => store.model?.source.name ?? '',
    save: (blob, ext) => download(blob, `${base()}${rangeTag()}.${ext}`),
  });
  // The CSV in either layout (ui/csv.js): tidy, as `sixdof convert` writes it, or wide, a row per
  // frame for spreadsheets, named "_wide".
  function csv(layout) {
    const m = store.model;
    const marks = layout === 'wide' ? (events?.events ?? []) : [];
    const tag = `${rangeTag()}${layout === 'wide' ? '_wide' : ''}.csv`;
    if (m.files.length > 1) {
      // A measurement: a CSV per file with anything shown, named after the file.
      const csvs = measurementCsvs(m, store.isVisible, playhead.range, store.derived, layout, marks);
      if (!csvs.length) throw new Error('Nothing is shown: show a channel or add a derived series, then export.');
      for (const { file, text } of csvs) download(new Blob([text], { type: 'text/csv' }), `${file.name.replace(/\.[^.]+$/, '')}${tag}`);
      toast.show(csvs.length === 1 ? '1 CSV file' : `${csvs.length} CSV files, one per file of the measurement`);
      return;
    }
    const text = captureCsv(m, store.isVisible, playhead.range, store.derived, layout, marks);
    download(new Blob([text], { type: 'text/csv' }), `${base()}${tag}`);
  }
  // The cycle table and the curves over % of cycle (ui/cycles-csv.js), of the plotted series.
  const trial = () => store.model?.name ?? base();
  async function cyclesCsv(curves) {
    if (!cycles) throw new Error('There are no cycles in this page.');
    const groups = plots.groups();
    const table = await cycles.table(groups);
    if (table.error || !table.cycles.length) throw new Error(table.error ?? 'No cycles.');
    if (!curves) return download(new Blob([cycleTableCsv(table, trial(), groups)], { type: 'text/csv' }), `${base()}_cycles.csv`);
    if (!groups.length) throw new Error('Nothing is plotted: show a series in the Channels tab, then export its curves.');
    const results = await Promise.all(groups.map((g) => cycles.normalised(g)));
    const text = cycleCurvesCsv(results, trial(), (k) => store.model.files[k]?.name ?? '');
    download(new Blob([text], { type: 'text/csv' }), `${base()}_cycle_curves.csv`);
  }
  // Every accepted event of the capture (not only the range's: a list of events is small).
  function eventsFile() {
    const list = events?.events ?? [];
    const waiting = events?.pending.length ?? 0;
    if (!list.length) throw new Error(waiting ? `No events accepted yet: accept the ${plural(waiting, 'detected event')} (Info, or the bar above the timeline), or add one at the playhead (E).` : 'No events: add one at the playhead (E), or open the force plates\' files with the capture.');
    download(new Blob([eventsCsv(store.model, list)], { type: 'text/csv' }), `${base()}_events.csv`);
    toast.show(waiting ? `${plural(list.length, 'event')}; the ${plural(waiting, 'detected event')} not accepted are left out` : plural(list.length, 'event'), waiting ? 4000 : 1800);
  }
  const actions = {
    'cycles-csv': () => cyclesCsv(false),
    'cycle-curves-csv': () => cyclesCsv(true),
    csv: async () => csv('tidy'),
    'events-csv': async () => eventsFile(),
    'csv-wide': async () => csv('wide'),
    'scene-png': async () => download(await scene.snapshot(1), `${base()}_3d.png`),
    'scene-png-2x': async () => download(await scene.snapshot(2), `${base()}_3d@2x.png`),
    'plots-png': async () => download(await plots.image(1), `${base()}_plots.png`),
    'plots-png-2x': async () => download(await plots.image(2), `${base()}_plots@2x.png`),
    webm: async () => {
      if (scene.available && !hasScene()) throw new Error('This capture has nothing to draw in 3D, so there is no video of it.');
      if (canEncodeFrames() || !scene.available) return video.open();
      toast.show('Recording the range…', 60_000);
      const blob = await recordWebm(scene, playhead);
      toast.show('Video ready');
      download(blob, `${base()}${rangeTag()}.webm`);
    },
  };
  const close = () => {
    menu.hidden = true;
    button.setAttribute('aria-expanded', 'false');
  };
  button.addEventListener('click', () => {
    const open = menu.hidden;
    menu.hidden = !open;
    button.setAttribute('aria-expanded', String(open));
    if (open) menu.querySelector('button')?.focus();
  });
  document.addEventListener('pointerdown', (e) => {
    if (!menu.hidden && !menu.contains(e.target) && !button.contains(e.target)) close();
  });
  menu.addEventListener('click', async (e) => {
    const b = e.target.closest('[data-export]');
    if (!b) return;
    close();
    if (!store.model) return;
    try {
      await actions[b.dataset.export]();
    } catch (err) {
      notice.show('Export failed', String(err?.message ?? err), 'error');
    }
  });
  const hasScene = () => scene.available && !document.body.classList.contains('no-3d');
  store.on('capture', () => {
    for (const b of menu.querySelectorAll('[data-needs=scene]')) b.disabled = !hasScene();
  });
  // closeMenu(): closes the menu if open (the page's Esc, ui/keyboard.js, asks it first, with the
  // focus anywhere), giving the focus back to its button from inside it; whether it was open.
  const closeMenu = () => {
    if (menu.hidden) return false;
    const inside = menu.contains(document.activeElement);
    close();
    if (inside) button.focus();
    return true;
  };
  return { run: (name) => actions[name](), closeMenu };
}
