// The viewer's skeleton and force-plate parts on the measurement fixtures through the real wasm:
// the hierarchy from QTM's segment names, segment angles against the 6D file's own Roll Pitch Yaw
// of bodies fixed to those segments (also through the C++ analysis, segments derived as bodies),
// and force plates drawn in the lab (COP on the plate, force up).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import * as THREE from 'three';
import { describe, expect, it } from 'vitest';
import { deriveSeries, parseCapture } from '../../web/lib/index.js';
import { plateFrame, plateVectors } from '../../web/app/scene/forceplates.js';
import { skeletonParents } from '../../web/app/scene/skeleton.js';
import { buildModel } from '../../web/app/state/model.js';
import { preparePlateLoads } from '../../web/app/state/plate-load.js';
import { captureCsv } from '../../web/app/ui/csv.js';
import { dataDir } from './helpers.js';

// As openModel does: the C++ measures each force plate's loads (state/plate-load.js).
const parse = async (rel) => {
  const capture = await parseCapture(new Uint8Array(readFileSync(join(dataDir, rel))));
  await preparePlateLoads([capture]);
  return capture;
};
const parentNames = (names, skeleton) => {
  const p = skeletonParents(names, skeleton);
  return Object.fromEntries(names.map((n, k) => [n, p[k] < 0 ? null : names[p[k]]]));
};

describe('skeletonParents', () => {
  it('gives the 21 segments of the Walker fixture their parents (no Spine2: Neck and shoulders on Spine1)', async () => {
    const c = await parse('measurement/walk_01_s_Walker.tsv');
    const got = parentNames(c.segments.map((s) => s.name), c.skeletonName);
    expect(got).toEqual({
      Hips: null, Spine: 'Hips', Spine1: 'Spine', Neck: 'Spine1', Head: 'Neck',
      LeftShoulder: 'Spine1', LeftArm: 'LeftShoulder', LeftForeArm: 'LeftArm', LeftHand: 'LeftForeArm',
      RightShoulder: 'Spine1', RightArm: 'RightShoulder', RightForeArm: 'RightArm', RightHand: 'RightForeArm',
      LeftUpLeg: 'Hips', LeftLeg: 'LeftUpLeg', LeftFoot: 'LeftLeg', LeftToeBase: 'LeftFoot',
      RightUpLeg: 'Hips', RightLeg: 'RightUpLeg', RightFoot: 'RightLeg', RightToeBase: 'RightFoot',
    });
  });

  it("strips the 'Q_' prefix of the prefixed fixture and the skeleton's own name, ignoring case", async () => {
    const c = await parse('fixtures/skeleton.tsv');
    expect(parentNames(c.segments.map((s) => s.name), c.skeletonName)).toEqual({ Q_Hips: null, Q_Spine: 'Q_Hips', Q_Head: null });
    expect(parentNames(['Walker_hips', 'WALKER_SPINE', 'Walker_Spine1', 'Walker_Spine2', 'Walker_Neck'], 'Walker')).toEqual({
      Walker_hips: null, WALKER_SPINE: 'Walker_hips', Walker_Spine1: 'WALKER_SPINE', Walker_Spine2: 'Walker_Spine1', Walker_Neck: 'Walker_Spine2',
    });
  });

  it('places Spine2 children on Spine2, fingers on their hand, and leaves unknown names unconnected', () => {
    const names = ['Hips', 'Spine', 'Spine1', 'Spine2', 'LeftShoulder', 'LeftArm', 'LeftForeArm', 'LeftHand'];
    names.push('LeftHandIndex1', 'LeftHandIndex2', 'Tail', 'Prop');
    expect(parentNames(names)).toEqual({
      Hips: null, Spine: 'Hips', Spine1: 'Spine', Spine2: 'Spine1', LeftShoulder: 'Spine2', LeftArm: 'LeftShoulder',
      LeftForeArm: 'LeftArm', LeftHand: 'LeftForeArm', LeftHandIndex1: 'LeftHand', LeftHandIndex2: 'LeftHandIndex1', Tail: null, Prop: null,
    });
    // A parent missing from the file leaves its child a root, never pointing at a wrong segment.
    expect(parentNames(['LeftFoot', 'LeftToeBase', 'RightToeBase'])).toEqual({ LeftFoot: null, LeftToeBase: 'LeftFoot', RightToeBase: null });
    expect(skeletonParents([])).toEqual([]);
  });
});

describe('segment and plate items', () => {
  it("plots a segment's angles as the 6D file's Roll Pitch Yaw of a body fixed to it (Pelvis cluster on Hips, Headband on Head)", async () => {
    const skel = await parse('measurement/walk_01_s_Walker.tsv');
    const six = await parse('measurement/walk_01_6D.tsv');
    const model = buildModel(skel, { name: 'walk_01_s_Walker.tsv' });
    const segments = model.items.filter((it) => it.type === 'segment');
    expect(segments.map((s) => s.name)).toEqual(skel.segments.map((s) => s.name));
    expect(model.items.filter((it) => it.type === 'channel')).toEqual([]); // the 147 channels are the segments'
    for (const [bodyName, segName] of [['Pelvis cluster', 'Hips'], ['Headband', 'Head']]) {
      const body = six.bodies.find((b) => b.name === bodyName);
      const angles = segments.find((s) => s.name === segName).groups.find((g) => g.quantity === 'angles');
      expect(angles.series.map((s) => s.label)).toEqual(body.angles.names);
      let compared = 0;
      for (let k = 0; k < 3; k++) {
        for (let i = 0; i < skel.time.length; i++) {
          if (!body.tracked[i]) continue;
          expect(Math.abs(angles.series[k].values[i] - body.angles.values[k][i])).toBeLessThan(0.01);
          compared++;
        }
      }
      expect(compared).toBeGreaterThan(140);
    }
  });

  it('draws each plate of the force files in the lab: COP inside the plate at Z = 0, the reaction about body weight and up', async () => {
    for (const [file, centreX] of [['walk_01_f_1.tsv', 300], ['walk_01_f_2.tsv', 900]]) {
      const c = await parse(`measurement/${file}`);
      const model = buildModel(c, { name: file });
      expect(model.items.map((it) => [it.id, it.type])).toEqual([['p0', 'plate']]);
      expect(model.items[0].groups.map((g) => g.quantity)).toEqual(['force', 'moment', 'cop']);
      const plate = c.forcePlates[0];
      const frame = plateFrame(plate);
      expect(frame.centre.toArray()).toEqual([centreX, 0, 0]);
      expect(frame.z.toArray().map((v) => Math.round(v))).toEqual([0, 0, -1]); // z down, as QTM's manual says
      const cop = new THREE.Vector3();
      const force = new THREE.Vector3();
      let drawn = 0;
      for (let i = 0; i < c.time.length; i++) {
        if (!plateVectors(c, plate, frame, i, cop, force)) continue;
        drawn++;
        expect(Math.abs(cop.x - centreX)).toBeLessThanOrEqual(300);
        expect(Math.abs(cop.y)).toBeLessThanOrEqual(200);
        expect(cop.z).toBeCloseTo(0, 6);
        expect(force.z).toBeGreaterThan(0);
        // COP_lab = centre + x COP_X + y COP_Y with y = lab -Y (README of the fixtures).
        expect(cop.y).toBeCloseTo(-c.channels[plate.cop[1]].values[i], 6);
      }
      expect(drawn).toBeGreaterThan(100);
      const fz = c.channels[plate.force[2]].values;
      const peak = Math.max(...fz);
      expect(peak).toBeGreaterThan(600);
    }
  });
});

describe('one measurement: the force files against the skeleton file', () => {
  it('starts each arrow under the loaded foot (heel to toes, at its side) and points it up, braking then pushing off', async () => {
    const skel = await parse('measurement/walk_01_s_Walker.tsv');
    for (const [file, side] of [['walk_01_f_1.tsv', 'Left'], ['walk_01_f_2.tsv', 'Right']]) {
      const c = await parse(`measurement/${file}`);
      const plate = c.forcePlates[0];
      const frame = plateFrame(plate);
      const ankle = skel.segments.find((s) => s.name === `${side}Foot`);
      const toe = skel.segments.find((s) => s.name === `${side}ToeBase`);
      const cop = new THREE.Vector3();
      const force = new THREE.Vector3();
      const fx = [];
      for (let i = 0; i < skel.time.length; i++) {
        const j = c.time.findIndex((t) => Math.abs(t - skel.time[i]) < 1e-9); // the same instant, 10 samples a frame
        if (!plateVectors(c, plate, frame, j, cop, force)) continue;
        expect(cop.x).toBeGreaterThan(ankle.x[i] - 100); // not behind the heel
        expect(cop.x).toBeLessThan(toe.x[i] + 60); // not past the toes
        expect(Math.abs(cop.y - ankle.y[i])).toBeLessThan(20);
        expect(force.z).toBeGreaterThan(Math.abs(force.x));
        fx.push(force.x);
      }
      expect(fx.length).toBeGreaterThan(8);
      expect(fx[1]).toBeLessThan(0); // braking after heel strike (walking along +X)
      if (side === 'Left') expect(fx[fx.length - 2]).toBeGreaterThan(0); // pushing off
    }
  });
});

describe('derived series of segments (deriveSeries: the C++ analysis takes segments as bodies)', () => {
  it("angles:Hips equals the 6D file's Roll Pitch Yaw of Pelvis cluster, fixed to Hips", async () => {
    const skel = await parse('measurement/walk_01_s_Walker.tsv');
    const six = await parse('measurement/walk_01_6D.tsv');
    const r = await deriveSeries(skel, 'angles:Hips');
    const body = six.bodies.find((b) => b.name === 'Pelvis cluster');
    expect(r.values.length).toBe(3);
    for (let k = 0; k < 3; k++) {
      for (let i = 0; i < skel.time.length; i++) expect(Math.abs(r.values[k][i] - body.angles.values[k][i])).toBeLessThan(0.01);
    }
  });

  it("distance:LeftFoot:LeftToeBase is the generator's fixed bone, |(140, 0, -75)| mm, in every frame", async () => {
    const skel = await parse('measurement/walk_01_s_Walker.tsv');
    const r = await deriveSeries(skel, 'distance:LeftFoot:LeftToeBase');
    expect(r.values[0].length).toBe(50);
    for (const d of r.values[0]) expect(Math.abs(d - Math.hypot(140, 75))).toBeLessThan(0.01);
    // A segment's velocity and angular velocity too (its position and quaternion copied in).
    const v = await deriveSeries(skel, 'angvel:LeftFoot:local');
    expect(v.columns).toEqual(['angvel:LeftFoot:local wx', 'angvel:LeftFoot:local wy', 'angvel:LeftFoot:local wz']);
    expect(v.values[0].filter(Number.isFinite).length).toBe(48); // all but the two ends
  });
});

describe('CSV of segments and plates (ui/csv.js): the file channels of the shown groups', () => {
  it("writes a shown segment group's own columns with the file's numbers, a plate's nine columns", async () => {
    const file = 'measurement/walk_01_s_Walker.tsv';
    const skel = await parse(file);
    const model = buildModel(skel, { name: file });
    const id = (name) => model.items.find((it) => it.name === name).id;
    const shown = new Set([`${id('Hips')}:position`, `${id('LeftFoot')}:angles`]);
    const lines = captureCsv(model, (g) => shown.has(g)).trim().split('\n');
    expect(lines[0]).toBe('frame,time,Hips X,Hips Y,Hips Z,LeftFoot QX,LeftFoot QY,LeftFoot QZ,LeftFoot QW');
    expect(lines.length).toBe(51);
    // Frame 7 of the file: Hips X Y Z at fields 3-5, LeftFoot's seven after its own (empty) field.
    const text = readFileSync(join(dataDir, file), 'latin1').split(/\r?\n/);
    const header = text.find((l) => l.startsWith('Frame\t')).split('\t');
    const row = text.find((l) => l.startsWith('7\t')).split('\t');
    const foot = header.indexOf('LeftFoot') + 1;
    const want = [row[0], row[1], row[3], row[4], row[5], ...row.slice(foot + 3, foot + 7)].map(Number);
    expect(lines[7].split(',').map(Number)).toEqual(want);

    const force = await parse('measurement/walk_01_f_1.tsv');
    const fm = buildModel(force, { name: 'walk_01_f_1.tsv' });
    const csv = captureCsv(fm, () => true).split('\n');
    expect(csv[0]).toBe('frame,time,Force_X,Force_Y,Force_Z,Moment_X,Moment_Y,Moment_Z,COP_X,COP_Y,COP_Z');
  });
});
