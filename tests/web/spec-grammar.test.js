// The SPEC route as data, on the real wasm: the C++'s table of kinds (specGrammar), a SPEC made
// from its parts, a result that says its kind, items, parts and units, and errors with a reason
// and fields; the viewer's plot groups built from them without reading a label.
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { deriveSeries, parseCapture, parseSpec, specGrammar } from '../../web/lib/index.js';
import { derivedGroups } from '../../web/app/state/derived.js';
import { readBytes, root } from './helpers.js';

let demo;
beforeAll(async () => {
  demo = await parseCapture(readBytes(join(root, 'public/demo/gimbal-aircraft_6D.tsv')));
});

describe('specGrammar', () => {
  it('lists the kinds with their roles, options and parts, as the C++ table has them', async () => {
    const g = await specGrammar();
    expect(g.kinds.map((k) => k.name)).toEqual(['angles', 'relative', 'joint', 'velocity', 'speed', 'acceleration', 'angvel', 'distance', 'angle3', 'filled', 'grf', 'freemoment', 'emg']);
    expect(g.kind('freemoment').roles.map((r) => [r.name, r.accepts])).toEqual([['plate', 'plate']]);
    expect(g.kind('grf').options.map((o) => [o.name, o.type, o.implicit])).toEqual([['mass', 'mass', '0']]);
    const rel = g.kind('relative');
    expect(rel.roles.map((r) => [r.name, r.accepts])).toEqual([['a', 'body'], ['b', 'body']]);
    expect(rel.subject).toBe(1);
    expect(rel.parts.map((p) => [p.name, p.unit])).toEqual([['position', 'mm'], ['angles', 'deg']]);
    const seq = g.kind('angles').options[0];
    expect(seq.type).toBe('sequence');
    expect(seq.choices).toHaveLength(24);
    expect(seq.choices[0].value).toBe('XYZ');
    expect(g.kind('angvel').options[0].choices.map((c) => c.value)).toEqual(['global', 'local']);
    expect(g.kind('angvel').options.map((o) => o.name)).toEqual(['frame', 'cutoff']); // the Add form's Low-pass field
    expect(g.kind('velocity').roles[0].accepts).toBe('point');
    // An option added to the C++ table reaches every caller: angles unwrapped, for the Add form too.
    const wrap = g.kind('angles').options.find((o) => o.name === 'wrap');
    expect([wrap.type, wrap.implicit, wrap.choices.map((c) => c.value)]).toEqual(['wrap', 'wrapped', ['wrapped', 'unwrap']]);
    expect(g.format({ kind: 'angles', items: ['gimbal'], options: { sequence: 'ZYX', wrap: 'unwrap' } })).toBe('angles:gimbal:ZYX:unwrap');
    const r = await deriveSeries(demo, 'angles:aircraft:XYZ:unwrap');
    expect(r.label).toBe('aircraft angles, XYZ, unwrapped, deg');
  });

  it('writes a SPEC from its parts, and says what is wrong in one', async () => {
    const g = await specGrammar();
    expect(g.format({ kind: 'velocity', items: ['aircraft'], options: { cutoff: '6' } })).toBe('velocity:aircraft:6');
    expect(g.format({ kind: 'velocity', items: ['aircraft'], options: { cutoff: 0 } })).toBe('velocity:aircraft');
    expect(g.format({ kind: 'angvel', items: ['a:b'], options: { frame: 'local' } })).toBe('angvel:a:b:local');
    expect(g.format({ kind: 'filled', items: ['m'], options: { method: 'cubic', max_gap: '' } })).toBe('filled:m:cubic');
    const bad = (() => {
      try {
        g.format({ kind: 'angles', items: ['gimbal'], options: { sequence: 'XYY' } });
      } catch (e) {
        return e;
      }
      return null;
    })();
    expect([bad?.code, bad?.reason, bad?.fields?.value]).toEqual(['BAD_SPEC', 'BAD_SEQUENCE', 'XYY']);
    // deriveSeries takes the parts as well as the string: the same result.
    const a = await deriveSeries(demo, { kind: 'speed', items: ['aircraft'], options: { cutoff: 8 } });
    const b = await deriveSeries(demo, 'speed:aircraft:8');
    expect(a.spec).toBe('speed:aircraft:8');
    expect(Buffer.from(a.values[0].buffer).equals(Buffer.from(b.values[0].buffer))).toBe(true);
  });

  it('low-passes angular velocity as velocity is (issue 31): the cutoff in the SPEC, the label and the values', async () => {
    const g = await specGrammar();
    expect(g.format({ kind: 'angvel', items: ['aircraft'], options: { frame: 'local', cutoff: '6' } })).toBe('angvel:aircraft:local:6');
    const raw = await deriveSeries(demo, 'angvel:aircraft:local');
    const low = await deriveSeries(demo, { kind: 'angvel', items: ['aircraft'], options: { frame: 'local', cutoff: 6 } });
    expect(low.spec).toBe('angvel:aircraft:local:6');
    expect(low.label).toBe('aircraft angular velocity, body frame, low-pass 6 Hz, deg/s');
    // The filter moves the values (the demo's rotations carry noise) but keeps their course.
    let moved = 0;
    let most = 0;
    for (let k = 0; k < raw.values[0].length; k++) {
      const d = Math.abs(low.values[0][k] - raw.values[0][k]);
      if (Number.isFinite(d)) moved = Math.max(moved, d);
      if (Number.isFinite(raw.values[0][k])) most = Math.max(most, Math.abs(raw.values[0][k]));
    }
    expect(moved).toBeGreaterThan(0.01);
    expect(moved).toBeLessThan(most);
    await expect(deriveSeries(demo, 'angvel:aircraft:200')).rejects.toMatchObject({ reason: 'CUTOFF_TOO_HIGH' });
  });
});

describe('a result says what it is', () => {
  it('kind, items, subject, sequence, parts, and per column component and unit', async () => {
    const r = await deriveSeries(demo, 'relative:gimbal:aircraft');
    expect([r.kind, r.subject, r.name, r.heading, r.sequence, r.sequenceSource]).toEqual(['relative', 1, 'aircraft in gimbal', 'aircraft in gimbal, XYZ', 'XYZ', 'default']);
    expect(r.items.map((it) => [it.role, it.name, it.type])).toEqual([['a', 'gimbal', 'body'], ['b', 'aircraft', 'body']]);
    expect(r.parts.map((p) => [p.name, p.title, p.unit, p.first, p.count])).toEqual([['position', 'Position', 'mm', 0, 3], ['angles', 'Angles', 'deg', 3, 3]]);
    expect(r.columnInfo.map((c) => `${c.component} ${c.unit}`)).toEqual(['x mm', 'y mm', 'z mm', 'X deg', 'Y deg', 'Z deg']);
    const own = await deriveSeries(demo, 'angles:aircraft');
    expect(own.sequenceSource).toBe('file');
    const speed = await deriveSeries(demo, 'speed:aircraft');
    expect([speed.of, speed.columnInfo[0].component, speed.parts[0].unit]).toEqual(['aircraft', 'speed', 'mm/s']);
    const acc = await deriveSeries(demo, 'acceleration:aircraft');
    expect(acc.parts[0].unit).toBe('mm/s²');
  });

  it('rejects with the reason and fields of the C++, and parseSpec names the items without computing', async () => {
    const err = await deriveSeries(demo, 'speed:nose').catch((e) => e);
    expect([err.code, err.reason, err.fields.name, err.spec]).toEqual(['BAD_SPEC', 'UNKNOWN_ITEM', 'nose', 'speed:nose']);
    const named = await deriveSeries(demo, 'speed:nose', { fileName: 'walk.tsv' }).catch((e) => e);
    expect(named.message).toMatch(/neither a body nor a marker of this file \(walk\.tsv\); its bodies are 'gimbal', 'aircraft'/);
    const cut = await deriveSeries(demo, 'velocity:aircraft:200').catch((e) => e);
    expect([cut.reason, cut.fields.nyquist]).toEqual(['CUTOFF_TOO_HIGH', '150']);
    expect(await parseSpec(demo, 'distance:gimbal:aircraft')).toEqual({
      spec: 'distance:gimbal:aircraft',
      kind: 'distance',
      items: [
        { role: 'p', name: 'gimbal', type: 'body' },
        { role: 'q', name: 'aircraft', type: 'body' },
      ],
    });
  });

  it('makes a pose two cards from its parts: position in mm, angles in deg, named by the heading', async () => {
    const cards = derivedGroups(await deriveSeries(demo, 'relative:gimbal:aircraft:zyx'), 0);
    expect(cards.map((g) => [g.id, g.title, g.unit, g.item.label])).toEqual([
      ['derived:relative:gimbal:aircraft:zyx', 'Position', 'mm', 'aircraft in gimbal, zyx'],
      ['derived:relative:gimbal:aircraft:zyx#angles', 'Angles', 'deg', 'aircraft in gimbal, zyx'],
    ]);
    expect(cards[1].series.map((s) => s.label)).toEqual(['z', 'y', 'x']);
    const one = derivedGroups(await deriveSeries(demo, 'angvel:aircraft'), 0);
    expect(one.map((g) => [g.unit, g.item.label])).toEqual([['deg/s', 'aircraft angular velocity, global frame, deg/s']]);
  });
});
