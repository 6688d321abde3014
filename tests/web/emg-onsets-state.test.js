// EMG onsets on the timeline (web/app/state/emg-onsets.js) on the real wasm: an envelope or RMS
// shown (the store's derived list) offers its channel's onsets and offsets (emgOnsets, the C++'s)
// to the events as a pending detected group, of the channel's side where its name says R or L;
// a filtered signal gives none; accept and discard act on them as on the plates' contacts.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { deriveSeries, emgOnsets, parseCapture } from '../../web/lib/index.js';
import { buildModel } from '../../web/app/state/model.js';
import { createStore } from '../../web/app/state/store.js';
import { createEvents } from '../../web/app/state/events.js';
import { createEmgOnsets } from '../../web/app/state/emg-onsets.js';
import { dataDir, readBytes } from './helpers.js';

async function open() {
  const capture = await parseCapture(readBytes(join(dataDir, 'emg/emg_01_a.tsv')));
  const model = buildModel(capture, { name: 'emg_01_a.tsv' });
  const store = createStore();
  const events = createEvents({ store });
  const warnings = [];
  const onsets = createEmgOnsets({ store, events, warn: (w) => warnings.push(w) });
  store.setModel(model);
  await events.detect(); // no plates or markers: nothing of its own
  return { capture, model, store, events, onsets, warnings };
}

describe('EMG onsets as detected events', () => {
  it("offers an envelope's onsets and offsets as pending, Right from 'EMG R VL', and accept takes them", async () => {
    const { capture, store, events, onsets } = await open();
    expect(events.pending).toEqual([]);
    const [env, filtered] = await deriveSeries(capture, ['emg:EMG R VL', 'emg:EMG R BF:filtered']);
    store.addDerived({ ...env, file: 0 });
    store.addDerived({ ...filtered, file: 0 });
    await onsets.settled;
    const direct = await emgOnsets(env.values[0], capture.time, { name: 'EMG R VL', frame: capture.frame });
    expect(direct.events.length).toBeGreaterThanOrEqual(4);
    // The C++'s events, each of the right side, detected and pending; the filtered signal gives none.
    expect(events.pending.map((e) => [e.name, e.time, e.frame])).toEqual(direct.events.map((e) => [e.name, e.time, e.frame]));
    expect(events.pending.every((e) => e.context === 'Right' && e.source === 'detected' && e.via === 'emg' && e.file === 0)).toBe(true);
    expect(events.pending[0].name).toBe('EMG R VL onset');
    // Shown again (a second 'derived' change): not offered twice.
    store.addDerived({ ...(await deriveSeries(capture, 'emg:EMG R BF:rms')), file: 0 });
    await onsets.settled;
    const bf = events.pending.filter((e) => e.name.startsWith('EMG R BF'));
    expect(bf.length).toBeGreaterThan(0);
    expect(events.pending.length).toBe(direct.events.length + bf.length);
    expect(events.accept()).toBe(direct.events.length + bf.length);
    expect(events.events.filter((e) => e.via === 'emg')).toHaveLength(direct.events.length + bf.length);
    expect(events.pending).toEqual([]);
  });
});
