// The events benchmark (issue 27), for Node and the page alike: event detection and the curves
// over 0-100 % of 50 series over 10 trials of 100 cycles each, by the API on the wasm
// (detectEvents, findCycles, normaliseCycles) against the same written straightforwardly in JS,
// alternating, beside the floor: the output arrays (10 x 50 x 100 curves of 101 points, and the
// means and SDs) written once, fresh. Medians; never passes or fails.

const PLATE_HZ = 1000;
const SERIES_HZ = 100;
const STRIDE_S = 1.1;

// A trial: a force plate under both feet (a contact of 0.4 s each 0.55 s, left and right in
// turn, loads read positive over a 12 N offset) and 50 series at 100 Hz, long enough for `cycles`
// cycles, left and right together (cycles / 2 strides).
export function synthTrial(cycles, seed) {
  const seconds = (cycles / 2 + 1) * STRIDE_S;
  const n = Math.round(seconds * PLATE_HZ);
  const time = new Float64Array(n);
  const fz = new Float64Array(n);
  let s = seed;
  const noise = () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5) * 4;
  for (let k = 0; k < n; k++) {
    const t = k / PLATE_HZ;
    time[k] = t;
    const phase = (t % (STRIDE_S / 2)) / 0.4; // a 0.4 s contact every half stride, 0.15 s flight
    fz[k] = 12 + (phase < 1 ? 700 * Math.sin(Math.PI * phase) : 0) + noise();
  }
  const m = Math.round(seconds * SERIES_HZ);
  const st = new Float64Array(m);
  for (let k = 0; k < m; k++) st[k] = k / SERIES_HZ;
  const series = Array.from({ length: 50 }, (_, j) => Float64Array.from(st, (t) => 20 * Math.sin((2 * Math.PI * t) / STRIDE_S + j) + j));
  const channels = [{ name: 'Force_X', values: new Float64Array(n) }, { name: 'Force_Y', values: new Float64Array(n) }, { name: 'Force_Z', values: fz }];
  const force = {
    kind: 'force', metadata: {}, events: [], warnings: [], frame: Int32Array.from(time, (_, k) => k + 1), time, bodies: [], markers: [], channels, segments: [],
    skeletonName: '', forcePlates: [{ name: 'Treadmill', force: [0, 1, 2], moment: [-1, -1, -1], cop: [-1, -1, -1] }], typeNames: [],
  };
  return { force, seriesTime: st, series };
}

// The same maths in plain JS: contacts above 20 N over the level (here known: the densest
// 20 N window's median, found as the C++ does), strikes alternate sides; np.interp per point.
function jsTrial(trial) {
  const f = trial.force.channels[2].values;
  const t = trial.force.time;
  const sorted = Float64Array.from(f).sort();
  let best = 0;
  let count = 0;
  for (let i = 0, j = 0; i < sorted.length; i++) {
    while (j < sorted.length && sorted[j] - sorted[i] <= 20) j++;
    if (j - i > count) (best = i), (count = j - i);
  }
  const level = sorted[best + (count >> 1)];
  const strikes = [[], []];
  let side = 0;
  for (let k = 1; k < f.length; k++) {
    if (f[k] - level > 20 && !(f[k - 1] - level > 20)) {
      strikes[side].push(t[k]);
      side ^= 1;
    }
  }
  const out = [];
  for (const s of trial.series) {
    for (const list of strikes) {
      for (let c = 0; c + 1 < list.length; c++) {
        const a = list[c];
        const b = list[c + 1];
        const curve = new Float64Array(101);
        let lo = 0;
        let hi = trial.seriesTime.length;
        while (lo < hi) {
          const mid = (lo + hi) >> 1;
          if (trial.seriesTime[mid] < a) lo = mid + 1;
          else hi = mid;
        }
        let k = lo;
        for (let p = 0; p < 101; p++) {
          const x = p === 100 ? b : a + ((b - a) * p) / 100;
          while (k < trial.seriesTime.length && trial.seriesTime[k] < x) k++;
          const t0 = trial.seriesTime[k - 1];
          curve[p] = trial.seriesTime[k] === x ? s[k] : s[k - 1] + (x - t0) * ((s[k] - s[k - 1]) / (trial.seriesTime[k] - t0));
        }
        out.push(curve);
      }
    }
  }
  return out;
}

async function apiTrial(api, trial) {
  const { events } = await api.detectEvents(trial.force);
  // No markers: one plate and one context, so each foot's strikes are every other one.
  const strikes = events.filter((e) => e.name.endsWith('Strike'));
  const named = strikes.map((e, i) => ({ name: i % 2 ? 'Right' : 'Left', time: e.time, context: i % 2 ? 'Right' : 'Left' }));
  const out = [];
  for (const by of ['Left', 'Right']) {
    const { cycles } = await api.findCycles(named, by);
    for (const r of await api.normaliseCycles(trial.series, trial.seriesTime, cycles)) out.push(r.curves);
  }
  return out;
}

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

export async function runEventsBench(api, { trials = 10, cycles = 100, runs = 5, now = () => performance.now() } = {}) {
  const data = Array.from({ length: trials }, (_, i) => synthTrial(cycles, i + 1));
  const t = { api: [], js: [], floor: [] };
  let curves = 0;
  for (let r = 0; r < runs; r++) {
    for (const side of r % 2 ? ['js', 'api', 'floor'] : ['api', 'js', 'floor']) {
      const t0 = now();
      if (side === 'api') {
        let n = 0;
        for (const trial of data) n += (await apiTrial(api, trial)).reduce((s, c) => s + c.length, 0);
        curves = n;
      } else if (side === 'js') {
        for (const trial of data) jsTrial(trial);
      } else {
        for (let i = 0; i < curves; i++) new Float64Array(101).fill(1); // each curve's array, written once
      }
      t[side].push(now() - t0);
    }
  }
  const above = (side) => median(t[side].map((w, i) => w - t.floor[i]));
  return { trials, cycles, curves, api: median(t.api), js: median(t.js), floor: median(t.floor), apiAbove: above('api'), jsAbove: above('js') };
}

export function formatEventsResult(where, r) {
  const ms = (v) => v.toFixed(1);
  return [
    `${where}: ${r.trials} trials x ${r.cycles} cycles, 50 series (${r.curves} curves of 101 points), medians`,
    `  API (C++ in wasm) ${ms(r.api)} ms, plain JS ${ms(r.js)} ms, floor (the curves written once) ${ms(r.floor)} ms`,
    `  above the floor: API ${ms(r.apiAbove)} ms, plain JS ${ms(r.jsAbove)} ms, ratio API/JS ${(r.apiAbove / r.jsAbove).toFixed(2)}`,
  ].join('\n');
}
