// Segments from markers in the viewer's state (web/app/state/segments.js) on the real wasm and the
// marker walker (tests/data/joints/walker.tsv, made by make_joints.py with SciPy): the template's
// segments become bodies of a rebuilt model (the file's markers and their ids kept), each with its
// bone's ends as the C++ gives them; a cluster fit plots its residual; a joint SPEC on that model gives what the JS API gives on the capture with
// segmentsFromMarkers' bodies, to the bit; the view is saved before and given back after; a new
// capture clears them; a definition that does not build says why and changes nothing; the link
// keeps the definitions (seg=).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { deriveSeries, lowerBodyTemplate, parseCapture, segmentsFromMarkers } from '../../web/lib/index.js';
import { buildModel } from '../../web/app/state/model.js';
import { createStore } from '../../web/app/state/store.js';
import { adjacentPairs, createSegments } from '../../web/app/state/segments.js';
import { formatLink, parseLink } from '../../web/app/state/link/codec.js';
import { dataDir } from './helpers.js';

const want = JSON.parse(readFileSync(join(dataDir, 'joints/expected.json'), 'utf8'));
let capture;
beforeAll(async () => {
  capture = await parseCapture(new Uint8Array(readFileSync(join(dataDir, 'joints/walker.tsv'))));
}, 60_000);

function setUp() {
  const store = createStore();
  const timebases = [];
  const playhead = { setTimebase: (t) => timebases.push(t) };
  const views = { saved: 0, restored: [] };
  const view = { save: () => (views.saved++, { derived: ['speed:RHEE'] }), restore: (v) => views.restored.push(v) };
  const segments = createSegments({ store, playhead, view });
  store.setModel(buildModel(capture, { name: 'walker.tsv', source: 'walker.tsv' }));
  return { store, segments, views, timebases };
}

describe('segments from markers in the viewer', () => {
  it("makes the template's segments bodies of the model, the markers and their ids kept", async () => {
    const { store, segments, views, timebases } = setUp();
    const before = store.model;
    const template = await segments.template();
    expect(template.missing).toEqual([]);
    const s = await segments.apply(template.definitions);
    expect(s.errors).toEqual([]);
    expect(s.bodies).toEqual(['Pelvis', 'RThigh', 'RShank', 'RFoot', 'LThigh', 'LShank', 'LFoot']);
    expect(segments.definitions).toEqual(template.definitions);
    const m = store.model;
    expect(m).not.toBe(before);
    const bodies = m.items.filter((it) => it.type === 'body');
    expect(bodies.map((it) => [it.id, it.name])).toEqual(s.bodies.map((n, i) => [`b${i}`, n]));
    // A segment plots its position only: its angles are a SPEC's.
    expect(bodies[0].groups.map((g) => g.quantity)).toEqual(['position']);
    const markerIds = (model) => model.items.filter((it) => it.type === 'marker').map((it) => `${it.id}=${it.name}`);
    expect(markerIds(m)).toEqual(markerIds(before));
    // The bone of the right thigh, as data from the C++: from the knee's centre, 420 mm down the
    // thigh's y axis, to the hip joint centre, its origin.
    const thigh = m.capture.bodies[1].bone;
    [0, -420, 0].forEach((v, k) => expect(thigh.from[k]).toBeCloseTo(v, 2));
    [0, 0, 0].forEach((v, k) => expect(thigh.to[k]).toBeCloseTo(v, 2));
    // The view saved before the rebuild and given back after it; the time base the same.
    expect(views.saved).toBe(1);
    expect(views.restored).toEqual([{ derived: ['speed:RHEE'] }]);
    expect(timebases.at(-1)).toBe(capture.time);
    expect(capture.bodies.length).toBe(0); // the file's capture is not changed
    expect(segments.joints()).toEqual([
      { proximal: 'Pelvis', distal: 'RThigh' },
      { proximal: 'RThigh', distal: 'RShank' },
      { proximal: 'RShank', distal: 'RFoot' },
      { proximal: 'Pelvis', distal: 'LThigh' },
      { proximal: 'LThigh', distal: 'LShank' },
      { proximal: 'LShank', distal: 'LFoot' },
    ]);
  });

  it("gives a knee's flexion on the model what the JS API gives, to the bit", async () => {
    const { store, segments } = setUp();
    const template = await lowerBodyTemplate(capture);
    await segments.apply(template.definitions);
    const inPage = await deriveSeries(store.model.capture, 'joint:RThigh:RShank');
    const { bodies } = await segmentsFromMarkers(capture, template.definitions);
    const api = await deriveSeries({ ...capture, bodies: [...capture.bodies, ...bodies] }, 'joint:RThigh:RShank');
    expect(inPage.heading).toBe('Right knee flexion, adduction, rotation (ISB)');
    expect(inPage.columnInfo.map((c) => c.component)).toEqual(['flexion', 'adduction', 'rotation']);
    expect([...inPage.values[0]]).toEqual([...api.values[0]]);
    // ... and the generator's knee (SciPy), within 0.01 degrees.
    const flexion = want.joints['joint:RThigh:RShank'].map((row) => row[0]);
    expect(flexion.length).toBe(inPage.values[0].length);
    flexion.forEach((v, i) => expect(Math.abs(inPage.values[0][i] - v)).toBeLessThan(0.01));
  });

  it('clears the segments when another capture opens, and takes them away on []', async () => {
    const { store, segments } = setUp();
    const opened = store.model;
    await segments.apply(want.segments);
    await segments.apply([]);
    expect(store.model).toBe(opened);
    expect(segments.state().bodies).toEqual([]);
    await segments.apply(want.segments);
    store.setModel(buildModel(capture, { name: 'again.tsv', source: 'again.tsv' }));
    expect(segments.definitions).toEqual([]);
    expect(segments.state().bodies).toEqual([]);
  });

  it('says why a definition does not build, and keeps the model', async () => {
    const { store, segments, views } = setUp();
    const opened = store.model;
    const s = await segments.apply(['RThigh=RHJC;y:RKNE+NOPE>RHJC;z:RKNM>RKNE']);
    expect(s.bodies).toEqual([]);
    expect(s.errors.length).toBe(1);
    expect(s.errors[0]).toMatch(/NOPE/);
    expect(store.model).toBe(opened);
    expect(views.saved).toBe(1); // saved, not given back: nothing was rebuilt
    expect(views.restored).toEqual([]);
  });
});

describe('a cluster in the viewer', () => {
  it('plots its fit residual and draws its bone from the ends the C++ gives', async () => {
    const { store, segments } = setUp();
    const s = await segments.apply(['RThighFit=fit:RHJC,RKNE,RKNM,RTHI;RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE', 'RShank=RANK+RMED;y:RANK+RMED>RKNE+RKNM;z:RMED>RANK']);
    expect(s.errors).toEqual([]);
    const [fit, shank] = store.model.items.filter((it) => it.type === 'body');
    expect(fit.groups.map((g) => g.quantity)).toEqual(['position', 'residual']);
    expect(shank.groups.map((g) => g.quantity)).toEqual(['position']);
    // The walker's markers are exact to 0.0005 mm: the fit's residual is that small.
    expect(fit.residualMax).toBeLessThan(0.002);
    const bone = store.model.capture.bodies[0].bone;
    expect(bone.from[1]).toBeCloseTo(-420, 2);
  });
});

describe('segments: the helpers and the link', () => {
  it("finds the lower body's adjacent pairs", () => {
    expect(adjacentPairs(['Pelvis', 'LThigh', 'LShank', 'RShank'])).toEqual([
      { proximal: 'Pelvis', distal: 'LThigh' },
      { proximal: 'LThigh', distal: 'LShank' },
    ]);
  });

  it('keeps the definitions in the link, in order, before the derived series', () => {
    const seg = ['Pelvis=L_asis+R_asis;z:L_asis>R_asis;x:L_psis+R_psis>L_asis+R_asis', 'RHJC=Pelvis@-59.4,-84.1,87.9', 'Ä,b=x;y:a>b;z:c>d'];
    const text = formatLink({ seg, derived: ['joint:Pelvis:RThigh'] });
    expect(text.indexOf('seg=')).toBeLessThan(text.indexOf('derived='));
    expect(parseLink(`#${text}`).seg).toEqual(seg);
    expect(parseLink('#seg=%E0%A4%A,abc').seg).toEqual(['abc']); // a malformed one left out
  });
});
