// `sixdof derive` with emg SPECs, and `sixdof events --emg`, through the command line, on the synthetic analog export
// tests/data/emg/emg_01_a.tsv: the envelope's column against SciPy's (golden/analysis/emg.json,
// scripts/make-emg-golden.py), a normalised RMS peaking at 100, and bad SPECs exiting 2 with
// their sentence. Run by ctest (CMakeLists.txt) with the path of the built CLI.
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const cli = process.argv[2];
const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const file = join(root, 'tests/data/emg/emg_01_a.tsv');
const golden = JSON.parse(readFileSync(join(root, 'tests/data/golden/analysis/emg.json'), 'utf8'));
const problems = [];
const check = (ok, what) => { if (!ok) problems.push(what); };
const run = (...args) => spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 28 });

const d = run('derive', file, 'emg:EMG R VL', 'emg:EMG R VL:rms:norm=peak');
check(d.status === 0, `derive exit ${d.status}: ${d.stderr}`);
const rows = d.stdout.trim().split('\n').map((l) => l.split(','));
check(rows[0].join(',') === 'frame,time,emg:EMG R VL,emg:EMG R VL:rms:norm=peak', `header ${rows[0]}`);
const want = golden.channels['EMG R VL'].envelope;
check(rows.length - 1 === want.length, `${rows.length - 1} rows for ${want.length} samples`);
const peak = Math.max(...want);
let worst = 0;
let top = 0;
for (let i = 1; i < rows.length; i++) {
  worst = Math.max(worst, Math.abs(Number(rows[i][2]) - want[i - 1]));
  top = Math.max(top, Number(rows[i][3]));
}
// The CSV's shortest round-trip digits; the envelope within 1e-9 of its peak as in the C++ test.
check(worst <= 1e-9 * peak, `envelope off SciPy's by ${worst} (peak ${peak})`);
check(Math.abs(top - 100) < 1e-9, `normalised RMS peaks at ${top}, not 100`);

const bad = {
  'emg:EMG R TA': "sixdof derive: The SPEC 'emg:EMG R TA' names the channel 'EMG R TA', which this file does not have; its channels are 'EMG R VL', 'EMG R BF', 'Sync'.",
  'emg:EMG R VL:band=20-1200': "sixdof derive: The SPEC 'emg:EMG R VL:band=20-1200' asks for a band-pass up to 1200 Hz, but it must be below half the sampling rate (1000 Hz).",
};
for (const [spec, sentence] of Object.entries(bad)) {
  const r = run('derive', file, spec);
  check(r.status === 2 && r.stderr.trim() === sentence, `${spec}: exit ${r.status}, ${r.stderr.trim()}`);
}
// The 500 Hz file: the default 450 Hz edge lowered, said as a warning on stderr.
const low = run('derive', join(root, 'tests/data/emg/emg_02_a.tsv'), 'emg:EMG L TA');
check(low.status === 0 && low.stderr.includes('warning: EMG L TA: The band-pass\'s high edge 450 Hz is not below half the sampling rate (250 Hz): it was lowered to 237.5 Hz.'),
  `500 Hz: exit ${low.status}, ${low.stderr}`);

// `sixdof events --emg SPEC`: each envelope's onsets and offsets, numpy's (the golden data's
// sample indices), in time order.
const ev = run('events', file, '--emg', 'emg:EMG R VL', '--emg', 'emg:EMG R BF');
check(ev.status === 0, `events exit ${ev.status}: ${ev.stderr}`);
const got = ev.stdout.trim().split('\n').slice(1).map((l) => l.split(',')).map(([name, , , frame]) => `${name} ${frame}`);
const wanted = Object.entries(golden.channels)
  .flatMap(([name, g]) => g.onsets.events.map(([kind, k]) => ({ text: `${name} ${kind} ${k + 1}`, k })))
  .sort((a, b) => a.k - b.k)
  .map((e) => e.text);
check(JSON.stringify(got) === JSON.stringify(wanted), `events --emg: ${JSON.stringify(got)}, expected ${JSON.stringify(wanted)}`);
const none = run('events', file, '--emg', 'velocity:EMG R VL');
check(none.status === 2 && none.stderr.includes("neither a body nor a marker"), `events --emg velocity: ${none.status} ${none.stderr}`);

if (problems.length) {
  console.error(problems.join('\n'));
  process.exit(1);
}
console.log('cli emg: ok');
