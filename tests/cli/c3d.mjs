// `sixdof inspect`, `convert`, `events` and `derive` on C3D files through the command line: the parts of a
// C3D (markers, ROTATION bodies, analog, one force capture per plate) in inspect's JSON, the
// tidy CSVs convert writes beside OUT.csv, the events of the file and of its plates, and a broken
// C3D's sentence on stderr with exit code 2.
// Run by ctest (CMakeLists.txt) with the path of the built CLI.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync, writeFileSync, existsSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const cli = process.argv[2];
const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const problems = [];
const check = (ok, what) => { if (!ok) problems.push(what); };
const run = (...args) => spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 26 });
const gen = join(root, 'tests/data/c3d/generated/gen-mips-int.c3d');

const inspect = run('inspect', gen, '--json');
check(inspect.status === 0, `inspect exits ${inspect.status}: ${inspect.stderr}`);
let summary = null;
try {
  summary = JSON.parse(inspect.stdout);
} catch (e) {
  problems.push(`inspect --json is not JSON: ${e.message}`);
}
if (summary) {
  check(summary.format === 'c3d', `format ${summary.format}`);
  const suffixes = summary.parts.map((p) => p.suffix).join(' ');
  check(suffixes === ' _6D _a _f_1 _f_2 _f_3', `parts ${suffixes}`);
  const [points, bodies, analog, plate] = summary.parts.map((p) => p.capture);
  check(points.kind === '3D' && points.frames === 20 && points.frequency === 100, `points ${JSON.stringify(points).slice(0, 200)}`);
  check(points.items.map((i) => `${i.name}:${i.tracked}`).join(' ') === 'LHEE:20 RHEE:18 SACR:20', 'markers and their gaps');
  check(points.events.map((e) => e.name).join('|') === 'Left Foot Strike|Right Foot Off|Start', 'events with contexts');
  check(bodies.kind === '6D' && bodies.items.length === 2, 'ROTATION segments as bodies');
  check(analog.kind === 'analog' && analog.frames === 80 && analog.frequency === 400, 'analog at its own rate');
  check(plate.kind === 'force' && plate.force_plate && plate.force_plate.coordinates === 'lab', 'a force plate in lab coordinates');
}
const text = run('inspect', gen);
check(text.status === 0 && /^== 3D\n/.test(text.stdout) && /== force \(_f_3\)/.test(text.stdout), `inspect's text: ${text.stdout.slice(0, 80)}`);

const dir = mkdtempSync(join(tmpdir(), 'sixdof-c3d-'));
try {
  const out = join(dir, 'trial.csv');
  const convert = run('convert', gen, '-o', out);
  check(convert.status === 0, `convert exits ${convert.status}: ${convert.stderr}`);
  for (const suffix of ['', '_6D', '_a', '_f_1', '_f_2', '_f_3']) {
    check(existsSync(join(dir, `trial${suffix}.csv`)), `convert writes trial${suffix}.csv`);
  }
  const markers = readFileSync(out, 'utf8').split('\n');
  check(markers[0] === 'frame,time,marker,x,y,z', `markers' header ${markers[0]}`);
  check(markers[1] === '1,0,LHEE,100,0,500', `the first marker row in mm: ${markers[1]}`);
  const force = readFileSync(join(dir, 'trial_f_1.csv'), 'utf8').split('\n');
  check(force[0] === 'frame,time,Force_X,Force_Y,Force_Z,Moment_X,Moment_Y,Moment_Z,COP_X,COP_Y,COP_Z,Free_Moment', `force header ${force[0]}`);
  check(force[1].startsWith('1,0,20,10,-500,') && force[1].includes(',970,550,0,2'), `the first force row: ${force[1]}`);

  // A C3D whose parameter block is outside the file: exit 2, the sentence with its byte.
  const bytes = readFileSync(gen);
  bytes[0] = 200;
  const broken = join(dir, 'broken.c3d');
  writeFileSync(broken, bytes);
  const bad = run('inspect', broken);
  check(bad.status === 2 && /broken\.c3d: At byte 0: the header puts the parameter section at block 200/.test(bad.stderr), `a broken C3D: exit ${bad.status}, ${bad.stderr}`);
} finally {
  rmSync(dir, { recursive: true, force: true });
}

// events: the file's EVENT group once, and contacts detected from a real file's plates.
const events = run('events', join(root, 'tests/data/c3d/sample_02/pc_real.c3d'));
check(events.status === 0, `events exits ${events.status}: ${events.stderr}`);
const rows = events.stdout.trim().split('\n').slice(1).map((l) => l.split(','));
check(rows.some((r) => r[0] === 'RHS' && r[1] === 'Right' && r[4] === 'file' && r[5] === 'pc_real.c3d'), 'the header events, side from the name');
check(rows.some((r) => r[0] === 'Foot Strike' && r[4] === 'detected' && r[5] === 'pc_real.c3d:_f_2'), 'a contact on plate 2');
const own = run('events', gen).stdout.trim().split('\n');
check(own.length === 4, `each of the 3 events once: ${own.length - 1}`);

// derive: on the markers of a C3D (LHEE moves 2.5 mm in x and 20 mm in y per 0.01 s frame).
const derived = run('derive', gen, 'speed:LHEE').stdout.trim().split('\n');
check(derived[0] === 'frame,time,speed:LHEE' && Math.abs(Number(derived[2].split(',')[2]) - Math.hypot(250, 2000, 250)) < 1e-6, `derive on a C3D: ${derived.slice(0, 3).join(' | ')}`);

if (problems.length) {
  console.error(`cli c3d: ${problems.length} problem(s):\n  ${problems.join('\n  ')}`);
  process.exit(1);
}
console.log('cli c3d: inspect, convert and events read C3D files');
