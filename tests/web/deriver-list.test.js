// createDeriver().addAll (web/app/state/derived.js), a link's path, on the real wasm: the SPECs of
// one file derived as one list give each SPEC's own numbers, in the order asked, and a SPEC that
// does not fit the file fails on its own while the others are added.
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { deriveSeries, parseCapture } from '../../web/lib/index.js';
import { createDeriver } from '../../web/app/state/derived.js';
import { readBytes, root } from './helpers.js';

// The store's part the deriver uses, over a one-file model of `capture`.
function storeOf(capture) {
  const items = capture.bodies.map((b) => ({ file: 0, type: 'body', name: b.name }));
  const store = { model: { base: 0, files: [{ index: 0, name: 'demo', capture }], items }, derived: [], revealed: [] };
  store.addDerived = (r) => store.derived.some((d) => d.spec === r.spec) || store.derived.push(r); // once per SPEC, as store.js
  store.reveal = (id) => store.revealed.push(id);
  return store;
}

describe("the deriver's addAll", () => {
  it("adds each SPEC's own result in order, and one that does not fit fails alone", async () => {
    const capture = await parseCapture(readBytes(join(root, 'public/demo/gimbal-aircraft_6D.tsv')));
    const store = storeOf(capture);
    const shown = [];
    const deriver = createDeriver({ store, notice: { show: (...a) => shown.push(a) } });
    const specs = ['acceleration:aircraft:8', 'angvel:gimbal', 'velocity:nope', 'velocity:aircraft:8', 'relative:gimbal:aircraft'];
    const answers = await Promise.allSettled(deriver.addAll(specs, { reveal: false, notify: false }));
    expect(answers.map((a) => a.status)).toEqual(['fulfilled', 'fulfilled', 'rejected', 'fulfilled', 'fulfilled']);
    expect(answers[2].reason).toMatchObject({ code: 'BAD_SPEC', message: expect.stringContaining("'nope'") });
    expect(store.derived.map((d) => d.spec)).toEqual(specs.filter((s) => s !== 'velocity:nope'));
    for (const d of store.derived) {
      const alone = await deriveSeries(capture, d.spec);
      expect(d.columns).toEqual(alone.columns);
      d.values.forEach((v, k) => expect(Buffer.compare(Buffer.from(v.buffer), Buffer.from(alone.values[k].buffer))).toBe(0));
    }
    expect(shown).toEqual([]); // notify false: the caller says what failed
    // Asked again, nothing is derived twice.
    await Promise.all(deriver.addAll(['angvel:gimbal', 'velocity:aircraft:8']));
    expect(store.derived).toHaveLength(4);
  });
});
