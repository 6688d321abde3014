// `sixdof contacts` through the command line, on the real running trial's two plates: the CSV's
// header, the Right plate's 29 contacts with numpy's figures (tests/data/golden/analysis/
// plates.json), body weights from --mass and from --standing (the synthetic local plate's 700 N),
// the sentences for an empty plate and a threshold above every load, and bad arguments.
// Run by ctest (CMakeLists.txt) with the path of the built CLI.
import { spawnSync } from 'node:child_process';
import { readFileSync } from 'node:fs';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const cli = process.argv[2];
const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const problems = [];
const check = (ok, what) => { if (!ok) problems.push(what); };
const run = (...args) => spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
const golden = JSON.parse(readFileSync(join(root, 'tests/data/golden/analysis/plates.json'), 'utf8'));
const close = (a, b) => Math.abs(a - b) <= 1e-9 * Math.max(1, Math.abs(b));

const trial = join(root, 'tests/data/samples/qtm-running-JDX_S999_run_0021');
const r = run('contacts', `${trial}_f_1.tsv`, `${trial}_f_2.tsv`, '--mass', '70');
check(r.status === 0, `contacts exits ${r.status}: ${r.stderr}`);
const [header, ...lines] = r.stdout.trim().split('\n');
check(header === 'file,plate,contact,start_s,end_s,duration_s,peak_N,peak_BW,time_to_peak_s,impulse_Ns,first_peak_N,' +
  'first_peak_time_s,loading_rate_N_s,loading_rate_max_N_s,loading_rate_BW_s,loading_rate_max_BW_s', `header ${header}`);
const rows = lines.map((l) => l.split(','));
const want = golden.running.plates[1].contacts;
check(rows.length === 29 && want.length === 29, `${rows.length} contacts (numpy: ${want.length})`);
check(rows.every((x) => x[0] === 'qtm-running-JDX_S999_run_0021_f_2.tsv' && x[1] === 'Right'), 'all on the Right plate');
rows.forEach((x, i) => {
  const w = want[i] ?? {};
  const pairs = [[3, w.start], [4, w.end], [6, w.peak], [7, w.peak_bw], [9, w.impulse], [10, w.first_peak],
    [12, w.loading_rate], [13, w.loading_rate_max]];
  for (const [col, value] of pairs) check(close(Number(x[col]), value), `contact ${i + 1} column ${col}: ${x[col]} vs numpy ${value}`);
  check(close(Number(x[7]), Number(x[6]) / (70 * 9.80665)), `contact ${i + 1}: peak_BW is peak / 70 kg's weight`);
});
check(/f_1\.tsv: The plate 'Left': no load exceeds the threshold of 20 N/.test(r.stderr), `the empty plate's sentence: ${r.stderr}`);
check(/f_2\.tsv: the plate 'Right': baseline Force_Z 15\.51 N, the mean over .* s \(found\); 29 contacts/.test(r.stderr), `the baseline: ${r.stderr}`);
check(/body weight 686\.5 N \(70 kg\)/.test(r.stderr), `the body weight: ${r.stderr}`);

// Without a body weight the BW columns are empty.
const plain = run('contacts', `${trial}_f_2.tsv`);
check(plain.stdout.trim().split('\n')[1].split(',')[7] === '', `no mass, no BW: ${plain.stdout.split('\n')[1]}`);
// A threshold above every load: no row, and the sentence says the highest.
const high = run('contacts', `${trial}_f_2.tsv`, '--force-threshold', '5000');
check(high.status === 0 && high.stdout.trim().split('\n').length === 1, 'a threshold above every load: no row');
check(/no sample rises more than the threshold of 5000 N above its baseline \(15\.5 N\); the highest load is 20\d\d\.\d N/.test(high.stderr),
  `the threshold's sentence: ${high.stderr}`);
// A quiet-standing range: the synthetic local plate stands at 700 N for its first 0.6 s.
const local = run('contacts', join(root, 'tests/data/plates/synthetic-local-plate_f_1.tsv'), '--standing', '0.1,0.5');
const lrows = local.stdout.trim().split('\n').slice(1).map((l) => l.split(','));
check(local.status === 0 && /body weight 700 N \(71\.4 kg\)/.test(local.stderr), `standing: ${local.stderr}`);
check(lrows.length === 3 && close(Number(lrows[1][7]), golden.synthetic.plates[0].contacts[1].peak_bw), `standing BW: ${local.stdout}`);

check(run('contacts').status === 1, 'no file: usage');
check(run('contacts', `${trial}_f_2.tsv`, '--mass', 'x').status === 1, 'a bad mass: usage');
check(run('contacts', `${trial}_f_2.tsv`, '--mass', '70', '--standing', '0,1').status === 1, 'mass and standing: usage');
check(run('contacts', `${trial}_f_2.tsv`, '--baseline', '2,1').status === 1, 'a backwards window: usage');
check(run('contacts', '/nonexistent.tsv').status === 1, 'a missing file: I/O');

if (problems.length) {
  console.error(problems.join('\n'));
  process.exit(1);
}
console.log('contacts: ok');
