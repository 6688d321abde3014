// `sixdof events` through the command line, on the real running trial (3D and two force
// plates): the CSV's header, contacts alternating left and right from the force plate the runner
// is on, the empty plate's sentence on stderr, the file's own EVENT lines, and bad arguments.
// Run by ctest (CMakeLists.txt) with the path of the built CLI.
import { spawnSync } from 'node:child_process';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const cli = process.argv[2];
const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const problems = [];
const check = (ok, what) => { if (!ok) problems.push(what); };
const run = (...args) => spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 26 });

const trial = join(root, 'tests/data/samples/qtm-running-JDX_S999_run_0021');
const r = run('events', `${trial}.tsv`, `${trial}_f_1.tsv`, `${trial}_f_2.tsv`);
check(r.status === 0, `events exits ${r.status}: ${r.stderr}`);
const [header, ...lines] = r.stdout.trim().split('\n');
check(header === 'name,context,time,frame,source,file', `header ${header}`);
const rows = lines.map((l) => l.split(','));
const strikes = rows.filter((x) => x[0].endsWith('Foot Strike'));
check(strikes.length >= 20, `${strikes.length} strikes in 10 s of running`);
check(strikes.every((x, i) => i === 0 || x[1] !== strikes[i - 1][1]), 'strikes alternate Left and Right');
check(rows.every((x) => x[4] === 'detected' && x[5] === 'qtm-running-JDX_S999_run_0021_f_2.tsv'), 'all from the Right plate, detected');
check(rows.every((x, i) => i === 0 || Number(x[2]) >= Number(rows[i - 1][2])), 'in time order');
check(/qtm-running-JDX_S999_run_0021_f_1\.tsv: The plate 'Left': No load exceeds/.test(r.stderr), `the empty plate's sentence: ${r.stderr}`);
// A higher threshold: fewer or equal contacts, never more.
const high = run('events', `${trial}.tsv`, `${trial}_f_2.tsv`, '--force-threshold', '400');
check(high.status === 0 && high.stdout.trim().split('\n').length - 1 <= rows.length, 'a higher threshold finds no more');

const own = run('events', join(root, 'tests/data/fixtures/6d-trimmed-events.tsv'));
check(own.stdout === 'name,context,time,frame,source,file\nStart,General,9.84,985,file,6d-trimmed-events.tsv\nImpact point,General,9.89,990,file,6d-trimmed-events.tsv\n', `the file's EVENT lines: ${own.stdout}`);
check(run('events').status === 1, 'no file: usage');
check(run('events', `${trial}.tsv`, '--force-threshold', 'x').status === 1, 'a bad threshold: usage');
check(run('events', '/nonexistent.tsv').status === 1, 'a missing file: I/O');
const binary = run('events', join(root, 'tests/data/malformed/binary.bin'));
check(binary.status === 2 && /Line 1, column 1/.test(binary.stderr), `not a TSV export: exit ${binary.status}, ${binary.stderr}`);

if (problems.length) {
  console.error(problems.join('\n'));
  process.exit(1);
}
console.log('events: ok');
