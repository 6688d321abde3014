// `sixdof cycles` through the command line, on the real running trial: every cycle's curve is
// the SPEC's own column (from `sixdof derive`) interpolated linearly in time at 101 points from
// one Right Foot Strike (from `sixdof events`) to the next; the mean and SD rows are those of the
// cycles at each point; bad names get a sentence. Run by ctest with the path of the built CLI.
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const cli = process.argv[2];
const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const problems = [];
const check = (ok, what) => { if (!ok) problems.push(what); };
const run = (...args) => spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
const csv = (text) => text.trim().split('\n').slice(1).map((l) => l.split(','));

const trial = join(root, 'tests/data/samples/qtm-running-JDX_S999_run_0021');
const files = [`${trial}.tsv`, `${trial}_f_2.tsv`];
const spec = 'distance:R_heel_B:L_heel_B';
const r = run('cycles', ...files, '--by', 'Right Foot Strike', '--series', spec);
check(r.status === 0, `cycles exits ${r.status}: ${r.stderr}`);
check(r.stdout.startsWith('trial,file,context,cycle,percent,series,value\n'), 'header');
const rows = csv(r.stdout);

// The oracle: the strikes from `sixdof events`, the series from `sixdof derive`, interpolated here.
const strikes = csv(run('events', ...files).stdout).filter((e) => e[0] === 'Right Foot Strike').map((e) => Number(e[2]));
const derived = csv(run('derive', files[0], spec).stdout).map((x) => [Number(x[1]), x[2] === '' ? NaN : Number(x[2])]);
const at = (x) => {
  const k = derived.findIndex(([t]) => t >= x);
  if (k < 0) return NaN;
  if (derived[k][0] === x) return derived[k][1];
  if (k === 0) return NaN;
  const [[t0, v0], [t1, v1]] = [derived[k - 1], derived[k]];
  return v0 + (x - t0) * ((v1 - v0) / (t1 - t0));
};
const cycles = strikes.length - 1;
check(cycles >= 8, `${cycles} right cycles`);
const curve = (c) => rows.filter((x) => x[2] === 'Right' && x[3] === String(c)).map((x) => Number(x[6]));
let worst = 0;
for (let c = 1; c <= cycles; c++) {
  const got = curve(c);
  check(got.length === 101, `cycle ${c}: ${got.length} points`);
  const [a, b] = [strikes[c - 1], strikes[c]];
  got.forEach((v, p) => {
    const want = at(p === 100 ? b : a + (b - a) * (p / 100));
    worst = Math.max(worst, Math.abs(v - want) / (1 + Math.abs(want)));
  });
}
check(worst < 1e-9, `curves off the interpolated column by ${worst}`);
check(!rows.some((x) => x[3] === String(cycles + 1)), 'no cycle past the last strike');
const mean = curve('mean');
const sd = curve('sd');
let off = 0;
for (let p = 0; p < 101; p++) {
  const v = Array.from({ length: cycles }, (_, c) => curve(c + 1)[p]);
  const m = v.reduce((s, x) => s + x, 0) / v.length;
  const s = Math.sqrt(v.reduce((t, x) => t + (x - m) ** 2, 0) / (v.length - 1));
  off = Math.max(off, Math.abs(mean[p] - m), Math.abs(sd[p] - s));
}
check(mean.length === 101 && off < 1e-9, `mean and SD rows off by ${off}`);

const none = run('cycles', ...files, '--by', 'Nope', '--series', spec);
check(none.status === 2 && /No event is named 'Nope'/.test(none.stderr), `an unknown event: ${none.status} ${none.stderr}`);
const bad = run('cycles', ...files, '--by', 'Right Foot Strike', '--series', 'speed:nose');
check(bad.status === 2 && /'nose'/.test(bad.stderr), `a bad SPEC: ${bad.status} ${bad.stderr}`);
check(run('cycles', ...files, '--series', spec).status === 1, 'no --by: usage');

if (problems.length) {
  console.error(problems.join('\n'));
  process.exit(1);
}
console.log('cycles: ok');
