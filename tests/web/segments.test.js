// segmentsFromMarkers and joint:PROXIMAL:DISTAL on the real wasm: the walker made from known joint
// angles (tests/data/joints/make_joints.py, through SciPy's Rotation) comes back within 0.01
// degrees, and as `sixdof derive --segment` gives it (to libm's last bits); bad definitions say why.
import { execFileSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { deriveSeries, deriveWithSegments, lowerBodyTemplate, parseCapture, segmentsFromMarkers } from '../../web/lib/index.js';
import { cliPath, dataDir, readBytes } from './helpers.js';

const walkerPath = join(dataDir, 'joints/walker.tsv');
const want = JSON.parse(readFileSync(join(dataDir, 'joints/expected.json'), 'utf8'));
let capture;
beforeAll(async () => {
  capture = await parseCapture(readBytes(walkerPath));
}, 60_000);

describe('segmentsFromMarkers', () => {
  it("builds the walker's segments as bodies, their frames the generator's", async () => {
    const { bodies, errors, warnings } = await segmentsFromMarkers(capture, want.segments);
    expect(errors).toEqual([]);
    expect(warnings).toEqual([]);
    expect(bodies.map((b) => b.name)).toEqual(['Pelvis', 'RThigh', 'RShank', 'RFoot', 'LThigh', 'LShank', 'LFoot']);
    expect(bodies.map((b) => b.definition)).toEqual(want.segments);
    let worst = 0;
    for (const b of bodies) {
      expect(b.tracked.every((t) => t === 1)).toBe(true);
      want.rotations[b.name].forEach((r, i) => r.forEach((v, k) => (worst = Math.max(worst, Math.abs(b.rotation[9 * i + k] - v)))));
    }
    expect(worst).toBeLessThan(2e-5);
  });

  it("gives the joint angles the walker was made from, and the CLI's (to 1e-11: libm)", async () => {
    const { bodies } = await segmentsFromMarkers(capture, want.segments);
    const withSegments = { ...capture, bodies: [...capture.bodies, ...bodies] };
    const specs = Object.keys(want.joints);
    const results = await deriveSeries(withSegments, specs);
    const csv = execFileSync(cliPath, ['derive', walkerPath, ...specs, ...want.segments.flatMap((d) => ['--segment', d])], { encoding: 'utf8' })
      .trim()
      .split('\n')
      .slice(1)
      .map((l) => l.split(','));
    results.forEach((r, j) => {
      const [, prox, dist] = specs[j].split(':');
      const side = dist.startsWith('R') ? 'Right' : 'Left';
      expect(r.name).toBe(`${side} ${prox === 'Pelvis' ? 'hip' : prox.endsWith('Thigh') ? 'knee' : 'ankle'}`);
      expect(r.columnInfo.map((c) => c.component)).toEqual(['flexion', 'adduction', 'rotation']);
      expect(r.columns).toEqual(['flexion', 'adduction', 'rotation'].map((c) => `${specs[j]} ${c}`));
      let worst = 0;
      let cliWorst = 0;
      want.joints[specs[j]].forEach((row, i) =>
        row.forEach((v, k) => {
          worst = Math.max(worst, Math.abs(r.values[k][i] - v));
          // Through trigonometry the wasm's and the native build's libm may differ in the last bits.
          const cli = Number(csv[i][2 + 3 * j + k]);
          cliWorst = Math.max(cliWorst, Math.abs(r.values[k][i] - cli) / Math.max(1, Math.abs(cli)));
        }),
      );
      expect(worst).toBeLessThan(0.01);
      expect(cliWorst).toBeLessThan(1e-11);
    });
  });

  it('says which definition does not read or names a marker the file lacks, and builds the others', async () => {
    const { bodies, errors } = await segmentsFromMarkers(capture, ['RThigh=RHJC;y:RKNE>RHJC', 'RShank=RANK;y:RANK>RKNEE;z:RMED>RANK', want.segments[0]]);
    expect(bodies.map((b) => b.name)).toEqual(['Pelvis']);
    expect(errors).toEqual([
      "The segment 'RThigh' must give an origin and two axes, separated by ';': NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO.",
      "The segment 'RShank' needs the marker 'RKNEE', which the file does not have.",
    ]);
  });
});

describe('a cluster fitted by least squares', () => {
  // scripts/make-cluster-golden.py: the walker's right thigh markers with 0.5 mm of noise and gaps,
  // and a static trial; NumPy and SciPy's align_vectors.
  const golden = JSON.parse(readFileSync(join(dataDir, 'joints/cluster.json'), 'utf8'));
  it("is SciPy's fit, frame by frame, with one marker missing, its residual the fit's RMS", async () => {
    const noisy = await parseCapture(readBytes(join(dataDir, 'joints/cluster.tsv')));
    for (const name of ['RThighFit', 'RThighLab']) {
      const fit = golden.fits[name];
      const { bodies, errors } = await segmentsFromMarkers(noisy, [fit.definition]);
      expect(errors).toEqual([]);
      const [b] = bodies;
      expect(b.definition).toBe(fit.definition);
      expect(b.fitted).toBe(true);
      let rot = 0;
      let res = 0;
      fit.rotation.forEach((r, i) => {
        if (r === null) {
          expect(b.tracked[i]).toBe(0);
          expect(b.residual[i]).toBeNaN();
          return;
        }
        expect(b.tracked[i]).toBe(1);
        r.forEach((v, k) => (rot = Math.max(rot, Math.abs(b.rotation[9 * i + k] - v))));
        res = Math.max(res, Math.abs(b.residual[i] - fit.residual[i]));
      });
      expect(rot).toBeLessThan(1e-9);
      expect(res).toBeLessThan(1e-7);
      // Frames 60-89 lack RKNM: still a pose there.
      expect(b.tracked.subarray(60, 90).every((t) => t === 1)).toBe(true);
    }
  });
});

describe('deriveWithSegments', () => {
  it('gives what segmentsFromMarkers then deriveSeries give, to the bit, in one job', async () => {
    const specs = [...Object.keys(want.joints), 'joint:RThigh:RShank:6'];
    const { results, errors, warnings } = await deriveWithSegments(capture, want.segments, specs);
    expect(errors).toEqual([]);
    expect(warnings).toEqual([]);
    const { bodies } = await segmentsFromMarkers(capture, want.segments);
    const apart = await deriveSeries({ ...capture, bodies: [...capture.bodies, ...bodies] }, specs);
    results.forEach((r, j) => {
      expect(r.spec).toBe(specs[j]);
      expect([r.name, r.heading, r.context, r.columns]).toEqual([apart[j].name, apart[j].heading, apart[j].context, apart[j].columns]);
      expect(r.columnInfo).toEqual(apart[j].columnInfo);
      expect(r.values).toEqual(apart[j].values);
    });
    await expect(deriveWithSegments(capture, want.segments, ['joint:RThigh:NOPE'])).rejects.toMatchObject({ code: 'BAD_SPEC' });
  });
});

describe('joint angles low-passed', () => {
  it("are SciPy's butter(2) and sosfiltfilt of the walker's angles", async () => {
    const golden = JSON.parse(readFileSync(join(dataDir, 'joints/cluster.json'), 'utf8')).lowpass;
    const { bodies } = await segmentsFromMarkers(capture, want.segments);
    const withSegments = { ...capture, bodies: [...capture.bodies, ...bodies] };
    for (const [spec, rows] of Object.entries(golden)) {
      const r = await deriveSeries(withSegments, spec);
      expect(r.error ?? null).toBeNull();
      let worst = 0;
      rows.forEach((row, i) => row.forEach((v, k) => (worst = Math.max(worst, Math.abs(r.values[k][i] - v)))));
      expect(worst).toBeLessThan(0.01);
    }
  });
});

describe('lowerBodyTemplate', () => {
  it('puts the hip joint centres where Bell (1990) does when asked, and names the regression', async () => {
    const noHjc = { ...capture, markers: capture.markers.filter((m) => !m.name.endsWith('HJC')) };
    const bell = await lowerBodyTemplate(noHjc, { hip: 'bell' });
    expect(bell.hipMethod).toBe('Bell et al. 1990');
    expect(bell.definitions[1]).toBe('RHJC=Pelvis@-45.6,-72.0,86.4');
    expect((await lowerBodyTemplate(noHjc)).hipMethod).toBe('Harrington et al. 2007');
    expect((await lowerBodyTemplate(capture, { hip: 'bell' })).hipMethod).toBe("the file's own");
  });

  it("without the file's hip joint centres, defines them where Harrington puts them, and the walker's angles follow", async () => {
    const noHjc = { ...capture, markers: capture.markers.filter((m) => !m.name.endsWith('HJC')) };
    const t = await lowerBodyTemplate(noHjc);
    expect(t.missing).toEqual([]);
    expect(t.pelvisWidth).toBeCloseTo(240, 3);
    expect(t.pelvisDepth).toBeCloseTo(170, 3);
    expect(t.definitions[1]).toBe('RHJC=Pelvis@-50.7,-82.9,86.5');
    const { bodies, points, errors } = await segmentsFromMarkers(noHjc, t.definitions);
    expect(errors).toEqual([]);
    expect(points.map((p) => p.name)).toEqual(['RHJC', 'LHJC']);
    // The points lie where the file's own centres were (to the definitions' 0.1 mm).
    const own = capture.markers.find((m) => m.name === 'RHJC');
    for (let i = 0; i < own.x.length; i += 37) expect(Math.abs(points[0].x[i] - own.x[i])).toBeLessThan(0.2);
    const knee = await deriveSeries({ ...noHjc, bodies: [...noHjc.bodies, ...bodies] }, 'joint:RThigh:RShank');
    let worst = 0;
    want.joints['joint:RThigh:RShank'].forEach((row, i) => row.forEach((v, k) => (worst = Math.max(worst, Math.abs(knee.values[k][i] - v)))));
    expect(worst).toBeLessThan(0.01);
  });

  it("names what the running trial's markers lack for the thighs and shanks", async () => {
    const run = await parseCapture(readBytes(join(dataDir, 'samples/qtm-running-JDX_S999_run_0021.tsv')));
    const t = await lowerBodyTemplate(run);
    expect(t.definitions[0]).toBe('Pelvis=L_asis+R_asis;z:L_asis>R_asis;x:L_psis+R_psis>L_asis+R_asis');
    expect(t.missing[0]).toMatch(/^RThigh, RShank: medial knee marker \(RKNM, \.\.\.\)/);
  });
});

describe('segmentsFromMarkers on a long capture', () => {
  it('gives every segment whole when building the later ones grows the heap (the views are made last)', async () => {
    // The walker 300 times over: 60,000 frames, 7 segments of 60,000 x 12 doubles each.
    const times = 300;
    const tile = (a) => {
      const out = new a.constructor(a.length * times);
      for (let i = 0; i < times; i++) out.set(a, i * a.length);
      return out;
    };
    const n = capture.time.length * times;
    const long = {
      ...capture,
      time: Float64Array.from({ length: n }, (_, k) => k / 100),
      frame: Int32Array.from({ length: n }, (_, k) => k + 1),
      markers: capture.markers.map((m) => ({ ...m, x: tile(m.x), y: tile(m.y), z: tile(m.z), tracked: tile(m.tracked) })),
    };
    const { bodies, errors } = await segmentsFromMarkers(long, want.segments);
    expect(errors).toEqual([]);
    expect(bodies).toHaveLength(7);
    const short = (await segmentsFromMarkers(capture, want.segments)).bodies;
    bodies.forEach((b, j) => {
      expect(b.rotation.length).toBe(9 * n);
      // The last tile is the walker's own frames, to the bit.
      expect(b.rotation.subarray(9 * (n - 200))).toEqual(short[j].rotation);
      expect(b.x.subarray(n - 200)).toEqual(short[j].x);
    });
  }, 60_000);
});
