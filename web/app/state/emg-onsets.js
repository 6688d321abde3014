// EMG onsets on the timeline (issue 28): each EMG envelope or moving RMS shown (an emg SPEC's
// derived series, state/derived.js) gives its channel's onsets and offsets (web/lib emgOnsets,
// the C++'s: above the baseline's mean + 3 SD for 25 ms or more, of the channel's side where its
// name says L or R), offered to the events as detected ones (state/events.js offer), pending
// until accepted or discarded with the foot contacts. Each envelope once per model.
import { emgOnsets } from '../../lib/index.js';

const ENVELOPES = new Set(['envelope', 'rms']); // what an onset is found on: not a filtered or rectified signal

// createEmgOnsets({ store, events }); warn(sentence): where an envelope gives no onset (its
// reason), for the page's notice. Returns { settled }: a Promise of the offers made so far.
export function createEmgOnsets({ store, events, warn = () => {} }) {
  let seen = new Set(); // SPECs whose onsets were offered, of this model
  let model = null;
  let settled = Promise.resolve();

  async function offer(m, r) {
    const c = m.files[r.file ?? m.base].capture;
    const found = await emgOnsets(r.values[0], c.time, { name: r.of, frame: c.frame?.length === c.time.length ? c.frame : null });
    if (m !== model) return;
    if (found.error && !found.events.length) warn(`${r.label}: ${found.error}`);
    events.offer(found.events.map((e) => ({ ...e, file: r.file ?? m.base })), 'emg');
  }

  store.on('capture', (m) => {
    model = m;
    seen = new Set();
  });
  store.on('derived', (list) => {
    const m = model;
    for (const r of list) {
      if (r.kind !== 'emg' || !ENVELOPES.has(r.columnInfo?.[0]?.component) || seen.has(r.spec)) continue;
      seen.add(r.spec);
      settled = settled.then(() => offer(m, r)).catch((err) => warn(`${r.label}: its onsets could not be found (${err.message}).`));
    }
  });
  return {
    get settled() {
      return settled;
    },
  };
}
