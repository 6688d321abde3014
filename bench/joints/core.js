// The joints benchmark (issue 30), for Node and the page alike: the 7 segments of a lower body
// (pelvis, thighs, shanks, feet) from 20 markers and the 6 joints' angles (hips, knees, ankles)
// over `frames` frames, by the API on the wasm (segmentsFromMarkers, then deriveSeries of the
// joint: SPECs) against the same maths written straightforwardly in JS (Gram-Schmidt frames, the
// relative rotation, ZXY angles), alternating, beside the floor: the output arrays (7 bodies' x, y,
// z, rotation and tracked, 6 x 3 angle series) written once, fresh. And the fused job
// (deriveWithSegments: the angles only, the bodies never copied out and back), beside its own
// floor (the 6 x 3 angle series written once). Medians; never passes or fails.

// The definitions of tests/data/joints/make_joints.py's walker (ISB axes).
export const DEFINITIONS = [
  'Pelvis=LASI+RASI;z:LASI>RASI;x:LPSI+RPSI>LASI+RASI',
  'RThigh=RHJC;y:RKNE+RKNM>RHJC;z:RKNM>RKNE',
  'RShank=RANK+RMED;y:RANK+RMED>RKNE+RKNM;z:RMED>RANK',
  'RFoot=RANK+RMED;x:RHEE>RTOE;z:RMT1>RMT5',
  'LThigh=LHJC;y:LKNE+LKNM>LHJC;z:LKNE>LKNM',
  'LShank=LANK+LMED;y:LANK+LMED>LKNE+LKNM;z:LANK>LMED',
  'LFoot=LANK+LMED;x:LHEE>LTOE;z:LMT5>LMT1',
];
export const JOINTS = ['joint:Pelvis:RThigh', 'joint:RThigh:RShank', 'joint:RShank:RFoot', 'joint:Pelvis:LThigh', 'joint:LThigh:LShank', 'joint:LShank:LFoot'];

// Rz(a) Rx(b) Ry(c) (intrinsic ZXY), row-major 3x3.
function zxy(a, b, c) {
  const [ca, sa, cb, sb, cc, sc] = [Math.cos(a), Math.sin(a), Math.cos(b), Math.sin(b), Math.cos(c), Math.sin(c)];
  const rz = [ca, -sa, 0, sa, ca, 0, 0, 0, 1];
  const rx = [1, 0, 0, 0, cb, -sb, 0, sb, cb];
  const ry = [cc, 0, sc, 0, 1, 0, -sc, 0, cc];
  return mul(mul(rz, rx), ry);
}
function mul(a, b) {
  const o = new Array(9);
  for (let i = 0; i < 3; i++) for (let j = 0; j < 3; j++) o[3 * i + j] = a[3 * i] * b[j] + a[3 * i + 1] * b[3 + j] + a[3 * i + 2] * b[6 + j];
  return o;
}
const apply = (r, p, l) => [p[0] + r[0] * l[0] + r[1] * l[1] + r[2] * l[2], p[1] + r[3] * l[0] + r[4] * l[1] + r[5] * l[2], p[2] + r[6] * l[0] + r[7] * l[1] + r[8] * l[2]];

// A capture of the walker's 20 markers over `frames` frames at 100 Hz, its joints bending as it walks.
export function synthCapture(frames) {
  const names = ['RASI', 'LASI', 'RPSI', 'LPSI'];
  for (const s of ['R', 'L']) names.push(...['HJC', 'KNE', 'KNM', 'ANK', 'MED', 'HEE', 'TOE', 'MT1'].map((m) => s + m));
  names.push('RMT5', 'LMT5');
  const markers = names.map((name) => ({ name, x: new Float64Array(frames), y: new Float64Array(frames), z: new Float64Array(frames), tracked: new Uint8Array(frames).fill(1) }));
  const at = Object.fromEntries(markers.map((m) => [m.name, m]));
  const put = (name, k, p) => {
    const m = at[name];
    m.x[k] = p[0];
    m.y[k] = p[1];
    m.z[k] = p[2];
  };
  const pelvis0 = [1, 0, 0, 0, 0, -1, 0, 1, 0]; // columns X forward, Y up, Z right (lab -Y)
  for (let k = 0; k < frames; k++) {
    const t = k / 100;
    const p = 2 * Math.PI * t;
    const pelvis = mul(zxy(0.07 * Math.sin(p), 0, 0), pelvis0);
    const c = [1300 * t, 0, 950];
    put('RASI', k, apply(pelvis, c, [60, 0, 120]));
    put('LASI', k, apply(pelvis, c, [60, 0, -120]));
    put('RPSI', k, apply(pelvis, c, [-110, 0, 45]));
    put('LPSI', k, apply(pelvis, c, [-110, 0, -45]));
    for (const [s, z, q] of [['R', 1, p], ['L', -1, p + Math.PI]]) {
      const hjc = apply(pelvis, c, [9.3, -82.9, 86.5 * z]);
      const thigh = mul(pelvis, zxy(0.35 * Math.cos(q), 0.08 * z * Math.sin(q), 0.1 * z * Math.sin(q)));
      const knee = apply(thigh, hjc, [0, -420, 0]);
      const shank = mul(thigh, zxy(-0.6 + 0.5 * Math.cos(q), 0.05 * z, 0.12 * z * Math.sin(q)));
      const ankle = apply(shank, knee, [0, -400, 0]);
      const foot = mul(shank, zxy(0.14 * Math.sin(q), 0.08 * z * Math.sin(q), 0.06 * z));
      put(`${s}HJC`, k, hjc);
      put(`${s}KNE`, k, apply(thigh, knee, [0, 0, 50 * z]));
      put(`${s}KNM`, k, apply(thigh, knee, [0, 0, -50 * z]));
      put(`${s}ANK`, k, apply(shank, ankle, [0, 0, 38 * z]));
      put(`${s}MED`, k, apply(shank, ankle, [0, 0, -38 * z]));
      put(`${s}HEE`, k, apply(foot, ankle, [-60, -50, 0]));
      put(`${s}TOE`, k, apply(foot, ankle, [140, -50, 0]));
      put(`${s}MT1`, k, apply(foot, ankle, [110, -55, -35 * z]));
      put(`${s}MT5`, k, apply(foot, ankle, [110, -55, 35 * z]));
    }
  }
  const time = Float64Array.from({ length: frames }, (_, k) => k / 100);
  return {
    kind: '3D', metadata: { frequency: 100 }, events: [], warnings: [], frame: Int32Array.from(time, (_, k) => k + 1), time,
    bodies: [], markers, channels: [], segments: [], skeletonName: '', forcePlates: [], typeNames: [],
  };
}

// The same in plain JS: each definition's frame by Gram-Schmidt (column-major, as Rot[]), then
// each joint's R = Rp^T Rd and its ZXY angles with the clinical signs.
function jsJoints(capture) {
  const n = capture.time.length;
  const m = Object.fromEntries(capture.markers.map((x) => [x.name, x]));
  const point = (text, k, out) => {
    const names = text.split('+');
    out[0] = out[1] = out[2] = 0;
    for (const nm of names) {
      out[0] += m[nm].x[k] / names.length;
      out[1] += m[nm].y[k] / names.length;
      out[2] += m[nm].z[k] / names.length;
    }
  };
  const bodies = {};
  const a = [0, 0, 0], b = [0, 0, 0], o = [0, 0, 0];
  for (const def of DEFINITIONS) {
    const [name, rest] = def.split('=');
    const [origin, first, second] = rest.split(';');
    const axes = [first, second].map((f) => ({ axis: 'xyz'.indexOf(f[0]), from: f.slice(2).split('>')[0], to: f.slice(2).split('>')[1] }));
    const body = { x: new Float64Array(n), y: new Float64Array(n), z: new Float64Array(n), rotation: new Float64Array(9 * n), tracked: new Uint8Array(n) };
    const [p, s] = axes;
    const third = 3 - p.axis - s.axis;
    const cyclic = (p.axis + 1) % 3 === s.axis;
    for (let k = 0; k < n; k++) {
      point(origin, k, o);
      point(p.from, k, a);
      point(p.to, k, b);
      const e = [[], [], []];
      let u = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
      let nu = Math.hypot(...u);
      e[p.axis] = u.map((v) => v / nu);
      point(s.from, k, a);
      point(s.to, k, b);
      const w = [b[0] - a[0], b[1] - a[1], b[2] - a[2]];
      const d = w[0] * e[p.axis][0] + w[1] * e[p.axis][1] + w[2] * e[p.axis][2];
      u = w.map((v, i) => v - d * e[p.axis][i]);
      nu = Math.hypot(...u);
      e[s.axis] = u.map((v) => v / nu);
      const [x, y] = cyclic ? [e[p.axis], e[s.axis]] : [e[s.axis], e[p.axis]];
      e[third] = [x[1] * y[2] - x[2] * y[1], x[2] * y[0] - x[0] * y[2], x[0] * y[1] - x[1] * y[0]];
      for (let col = 0; col < 3; col++) for (let row = 0; row < 3; row++) body.rotation[9 * k + 3 * col + row] = e[col][row];
      body.x[k] = o[0];
      body.y[k] = o[1];
      body.z[k] = o[2];
      body.tracked[k] = 1;
    }
    bodies[name] = body;
  }
  const out = [];
  for (const spec of JOINTS) {
    const [, prox, dist] = spec.split(':');
    const P = bodies[prox].rotation;
    const D = bodies[dist].rotation;
    const knee = dist.endsWith('Shank');
    const mirror = dist.startsWith('L') ? -1 : 1;
    const cols = [new Float64Array(n), new Float64Array(n), new Float64Array(n)];
    for (let k = 0; k < n; k++) {
      // R = P^T D (column-major): R[i][j] = sum_r P[r][i] D[r][j].
      const r = (i, j) => P[9 * k + 3 * i] * D[9 * k + 3 * j] + P[9 * k + 3 * i + 1] * D[9 * k + 3 * j + 1] + P[9 * k + 3 * i + 2] * D[9 * k + 3 * j + 2];
      // ZXY: R = Rz Rx Ry; x = asin(R[2][1]), z = atan2(-R[0][1], R[1][1]), y = atan2(-R[2][0], R[2][2]).
      const xa = Math.asin(Math.max(-1, Math.min(1, r(2, 1))));
      const za = Math.atan2(-r(0, 1), r(1, 1));
      const ya = Math.atan2(-r(2, 0), r(2, 2));
      cols[0][k] = ((knee ? -za : za) * 180) / Math.PI;
      cols[1][k] = (mirror * xa * 180) / Math.PI;
      cols[2][k] = (mirror * ya * 180) / Math.PI;
    }
    out.push(cols);
  }
  return out;
}

async function apiJoints(api, capture) {
  const { bodies } = await api.segmentsFromMarkers(capture, DEFINITIONS);
  return api.deriveSeries({ ...capture, bodies }, JOINTS);
}

async function fusedJoints(api, capture) {
  return (await api.deriveWithSegments(capture, DEFINITIONS, JOINTS)).results;
}

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

export async function runJointsBench(api, { frames = 1_000_000, runs = 5, now = () => performance.now() } = {}) {
  const capture = synthCapture(frames);
  // The two agree (to rounding) before they are timed.
  const [mine, theirs, fused] = [jsJoints(capture), await apiJoints(api, capture), await fusedJoints(api, capture)];
  let worst = 0;
  for (let j = 0; j < JOINTS.length; j++) {
    for (let c = 0; c < 3; c++) {
      for (let k = 0; k < frames; k += 997) worst = Math.max(worst, Math.abs(mine[j][c][k] - theirs[j].values[c][k]), Math.abs(mine[j][c][k] - fused[j].values[c][k]));
    }
  }
  const t = { api: [], fused: [], js: [], floor: [], angles: [] };
  for (let r = 0; r < runs; r++) {
    for (const side of r % 2 ? ['js', 'fused', 'api', 'floor', 'angles'] : ['api', 'fused', 'js', 'floor', 'angles']) {
      const t0 = now();
      if (side === 'api') await apiJoints(api, capture);
      else if (side === 'fused') await fusedJoints(api, capture);
      else if (side === 'js') jsJoints(capture);
      else if (side === 'angles') {
        for (let i = 0; i < 3 * JOINTS.length; i++) new Float64Array(frames).fill(1);
      } else {
        // What either writes once: 7 bodies (x, y, z, 9 rotation, tracked) and 6 x 3 angle series.
        for (let b = 0; b < DEFINITIONS.length; b++) {
          for (let i = 0; i < 3; i++) new Float64Array(frames).fill(1);
          new Float64Array(9 * frames).fill(1);
          new Uint8Array(frames).fill(1);
        }
        for (let i = 0; i < 3 * JOINTS.length; i++) new Float64Array(frames).fill(1);
      }
      t[side].push(now() - t0);
    }
  }
  const above = (side, floor = t.floor) => median(t[side].map((w, i) => w - floor[i]));
  return {
    frames, worst, api: median(t.api), fused: median(t.fused), js: median(t.js), floor: median(t.floor), anglesFloor: median(t.angles),
    apiAbove: above('api'), jsAbove: above('js'), fusedAbove: above('fused', t.angles),
  };
}

export function formatJointsResult(where, r) {
  const ms = (v) => v.toFixed(1);
  return [
    `${where}: 7 segments from 20 markers and 6 joints' angles over ${r.frames} frames, medians (API and JS agree to ${r.worst.toExponential(1)} deg)`,
    `  API (C++ in wasm) ${ms(r.api)} ms, plain JS ${ms(r.js)} ms, floor (the outputs written once) ${ms(r.floor)} ms`,
    `  above the floor: API ${ms(r.apiAbove)} ms, plain JS ${ms(r.jsAbove)} ms, ratio API/JS ${(r.apiAbove / r.jsAbove).toFixed(2)}`,
    `  fused (deriveWithSegments, the angles only) ${ms(r.fused)} ms, its floor (the angles written once) ${ms(r.anglesFloor)} ms, above it ${ms(r.fusedAbove)} ms`,
  ].join('\n');
}
