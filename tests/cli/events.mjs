// `sixdof events` through the command line, on the real running trial (3D and two force
// plates): the CSV's header, contacts alternating left and right from the force plate the runner
// is on, the empty plate's sentence on stderr, the file's own EVENT lines, contacts from markers
// (the walking fixture), and bad arguments.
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

// From markers: the walking fixture along +Y (names guessed), a list of names, auto without
// plates, a marker not in the file, a bad --from.
const walk = join(root, 'tests/data/gait/walk_y.tsv');
const m = run('events', walk, '--markers');
const mrows = m.stdout.trim().split('\n').slice(1).map((l) => l.split(','));
check(m.status === 0 && /walk_y\.tsv: progression \+Y\n/.test(m.stderr), `markers: exit ${m.status}, ${m.stderr}`);
check(mrows.length === 14 && mrows.every((x) => x[4] === 'detected' && x[5] === 'walk_y.tsv'), `14 detected contacts: ${m.stdout}`);
const mstrikes = mrows.filter((x) => x[0].endsWith('Foot Strike'));
check(mstrikes.length === 7 && mstrikes.every((x, i) => i === 0 || x[1] !== mstrikes[i - 1][1]), 'marker strikes alternate');
const named = run('events', walk, '--markers', 'L_heel_B,R_heel_B,L_toe,R_toe,WaistLFront,WaistRFront,WaistLBack,WaistRBack');
check(named.stdout === m.stdout, 'the names given are the names guessed');
check(run('events', walk, '--from', 'auto').stdout === m.stdout, 'auto without plates: the markers');
const missing = run('events', walk, '--markers', 'LHEE,R_heel_B,L_toe,R_toe');
check(/walk_y\.tsv: The marker 'LHEE' is not in the file\./.test(missing.stderr) && missing.stdout === 'name,context,time,frame,source,file\n',
  `a marker not in the file: ${missing.stderr}`);
check(run('events', walk, '--from', 'feet').status === 1, 'a bad --from: usage');

if (problems.length) {
  console.error(problems.join('\n'));
  process.exit(1);
}
console.log('events: ok');
