// `sixdof derive` and the conventions of `sixdof inspect --json`, through the command line:
// the file's own angle columns (from `sixdof convert`) are the oracle for angles:BODY; a bad
// SPEC exits 2 with its sentence. Run by ctest (CMakeLists.txt) with the path of the built CLI.
import { spawnSync } from 'node:child_process';
import { mkdtempSync, readFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { dirname, join } from 'node:path';
import { fileURLToPath } from 'node:url';

const cli = process.argv[2];
const root = join(dirname(fileURLToPath(import.meta.url)), '../..');
const tmp = mkdtempSync(join(tmpdir(), 'sixdof-derive-'));
const problems = [];
const check = (ok, what) => { if (!ok) problems.push(what); };
const run = (...args) => spawnSync(cli, args, { encoding: 'utf8', maxBuffer: 1 << 28 });
const rows = (text) => text.trim().split('\n').map((l) => l.split(','));

// 1. Conventions per 6D body, as inspect --json reports them.
const conventions = {
  'tests/data/fixtures/6d-2010-leading-space.tsv': ['ZYX'],
  'tests/data/fixtures/6d-2022-origins.tsv': ['XYZ', 'XYZ'],
  'tests/data/fixtures/6d-custom-angles.tsv': ['ZYX', 'ZYX'],
  'tests/data/fixtures/6d-null-strings.tsv': ['XYZ', 'XYZ', null],
  'tests/data/samples/synthetic-6d-two-bodies.tsv': ['XYZ', 'XYZ'],
  'public/demo/gimbal-aircraft_6D.tsv': ['XYZ', 'XYZ'],
};
for (const [file, want] of Object.entries(conventions)) {
  const r = run('inspect', join(root, file), '--json');
  const got = r.status === 0 ? JSON.parse(r.stdout).items.map((i) => i.convention) : r.stderr;
  check(JSON.stringify(got) === JSON.stringify(want), `${file}: conventions ${JSON.stringify(got)}, expected ${JSON.stringify(want)}`);
}
const markers = JSON.parse(run('inspect', join(root, 'tests/data/samples/qtm-3d-2014-two-markers.tsv'), '--json').stdout);
check(markers.items.every((i) => !('convention' in i)), '3D items carry no convention');

// 2. angles:BODY against the file's own columns, empty where untracked, on every tracked frame.
for (const file of ['public/demo/gimbal-aircraft_6D.tsv', 'tests/data/fixtures/6d-2022-origins.tsv', 'tests/data/fixtures/6d-2010-leading-space.tsv']) {
  const path = join(root, file);
  const summary = JSON.parse(run('inspect', path, '--json').stdout);
  const bodies = summary.items.map((i) => i.name);
  const d = run('derive', path, ...bodies.map((b) => `angles:${b}`));
  check(d.status === 0, `${file}: derive exit ${d.status}: ${d.stderr}`);
  const out = rows(d.stdout);
  check(out[0].length === 2 + 3 * bodies.length && out[0][0] === 'frame' && out[0][1] === 'time', `${file}: header ${out[0]}`);
  check(out.length - 1 === summary.frames, `${file}: ${out.length - 1} rows for ${summary.frames} frames`);
  const conv = rows(readFileSync((run('convert', path, '-o', join(tmp, 'c.csv')), join(tmp, 'c.csv')), 'utf8'));
  let worst = 0;
  let compared = 0;
  for (let r = 1; r < conv.length; r++) {
    const [frame, , body] = conv[r];
    const b = bodies.indexOf(body);
    const row = out.find((x) => x[0] === frame);
    for (let i = 0; i < 3; i++) {
      const want = conv[r][6 + i];
      const got = row[2 + 3 * b + i];
      if (want === '') { check(got === '', `${file} frame ${frame} ${body}: '${got}' where the file has no angle`); continue; }
      let diff = Math.abs(Number(got) - Number(want)) % 360;
      diff = Math.min(diff, 360 - diff);
      if (Math.abs(Math.abs(Number(want)) - 90) > 1 || i !== 1) { worst = Math.max(worst, diff); compared++; }
    }
  }
  check(compared > 0 && worst <= 0.002, `${file}: angles differ from the file's columns by up to ${worst} deg (${compared} compared)`);
}

// 3. -o writes what stdout gets; columns are named after their SPEC.
const demo = join(root, 'public/demo/gimbal-aircraft_6D.tsv');
const specs = ['velocity:aircraft:10', 'angvel:gimbal:local', 'distance:gimbal:aircraft'];
const std = run('derive', demo, ...specs);
const file = run('derive', demo, ...specs, '-o', join(tmp, 'd.csv'));
check(file.status === 0 && std.status === 0 && readFileSync(join(tmp, 'd.csv'), 'utf8') === std.stdout, '-o and stdout differ');
check(std.stdout.split('\n')[0] === 'frame,time,velocity:aircraft:10 vx,velocity:aircraft:10 vy,velocity:aircraft:10 vz,' +
  'angvel:gimbal:local wx,angvel:gimbal:local wy,angvel:gimbal:local wz,distance:gimbal:aircraft', `header: ${std.stdout.split('\n')[0]}`);

// 4. Bad SPECs: exit 2, the sentence on stderr, nothing on stdout.
for (const [spec, says] of [['angles:plane', "'plane'"], ['angles:gimbal:XYQ', "'XYQ'"], ['jerk:gimbal', "'jerk'"],
  ['velocity:gimbal:500', 'half the sampling rate']]) {
  const r = run('derive', demo, 'speed:gimbal', spec);
  check(r.status === 2 && r.stdout === '' && r.stderr.includes(says) && r.stderr.trim().endsWith('.'),
    `${spec}: exit ${r.status}, stderr ${r.stderr.trim()}`);
}
check(run('derive', demo).status === 1, 'no SPEC is a usage error');

// 5. filled:ITEM: x, y, z, three angles, then a 0/1 "filled" column, 1 exactly on the demo
// aircraft's untracked frames (3391..3480, 0.3 s); measured cells are the file's own (convert).
{
  const d = run('derive', demo, 'filled:aircraft:cubic', 'filled:gimbal');
  check(d.status === 0, `filled: exit ${d.status}: ${d.stderr}`);
  const out = rows(d.stdout);
  const head = out[0];
  check(head.length === 2 + 7 + 7 && head[8] === 'filled:aircraft:cubic filled' && head[15] === 'filled:gimbal filled',
    `filled header: ${head}`);
  const conv = rows(readFileSync((run('convert', demo, '-o', join(tmp, 'f.csv')), join(tmp, 'f.csv')), 'utf8'));
  const fileX = new Map(conv.slice(1).filter((r) => r[2] === 'aircraft').map((r) => [r[0], r[3]]));
  let ones = 0;
  let bad = 0;
  for (const r of out.slice(1)) {
    const frame = Number(r[0]);
    const inGap = frame >= 3391 && frame <= 3480;
    if (r[8] !== (inGap ? '1' : '0') || r[15] !== '0') bad++;
    ones += r[8] === '1';
    if (inGap ? r[2] === '' || fileX.get(r[0]) !== '' : r[2] !== fileX.get(r[0])) bad++;
  }
  check(ones === 90 && bad === 0, `filled column: ${ones} ones, ${bad} rows wrong`);
  const short = rows(run('derive', demo, 'filled:aircraft:0.2').stdout);
  check(short.slice(1).every((r) => r[8] === '0') && short.slice(1).some((r) => r[2] === ''), 'a 0.3 s gap is not filled with 0.2 s');
}

// 5. Segments from markers (--segment) and joint angles: the walker made from known angles
// (tests/data/joints/make_joints.py) gives them back within 0.01 degrees; the real running trial's
// knees, from its thigh and shank clusters, flex as a runner's do; bad definitions say why.
{
  const joints = JSON.parse(readFileSync(join(root, 'tests/data/joints/expected.json'), 'utf8'));
  const walker = join(root, 'tests/data/joints/walker.tsv');
  const seg = joints.segments.flatMap((d) => ['--segment', d]);
  const specs = Object.keys(joints.joints);
  const r = run('derive', walker, ...specs, ...seg);
  check(r.status === 0, `joint: exit ${r.status}: ${r.stderr}`);
  const out = rows(r.stdout);
  check(out[0][2] === 'joint:Pelvis:RThigh flexion' && out[0][4] === 'joint:Pelvis:RThigh rotation', `joint header: ${out[0].slice(2, 5)}`);
  let worst = 0;
  specs.forEach((spec, j) => joints.joints[spec].forEach((want, i) => want.forEach((v, k) => (worst = Math.max(worst, Math.abs(Number(out[i + 1][2 + 3 * j + k]) - v))))));
  check(worst < 0.01, `joint angles ${worst} degrees from the walker's`);

  // The lower-body template finds the same segments from the walker's marker names.
  const t = run('derive', walker, ...specs, '--segments', 'lower-body');
  const tout = rows(t.stdout);
  let tworst = 0;
  specs.forEach((spec, j) => joints.joints[spec].forEach((want, i) => want.forEach((v, k) => (tworst = Math.max(tworst, Math.abs(Number(tout[i + 1][2 + 3 * j + k]) - v))))));
  check(t.status === 0 && t.stderr === '' && tworst < 0.01, `--segments lower-body: exit ${t.status}, ${tworst} degrees off: ${t.stderr}`);

  const trial = join(root, 'tests/data/samples/qtm-running-JDX_S999_run_0021.tsv');
  const lacking = run('derive', trial, 'angles:Pelvis', '--segments', 'lower-body');
  check(lacking.status === 0 && lacking.stderr.includes('lower-body: not defined: RThigh, RShank: medial knee marker'), `the running trial's template: ${lacking.stderr}`);
  for (const s of ['R', 'L']) {
    const cluster = (part) => `${s}_${part}_BA+${s}_${part}_BP>${s}_${part}_TA+${s}_${part}_TP;x:${s}_${part}_BP+${s}_${part}_TP>${s}_${part}_BA+${s}_${part}_TA`;
    const k = run('derive', trial, `joint:${s}Thigh:${s}Shank`, '--segment', `${s}Thigh=${s}_kneejoint_LA;y:${cluster('thigh')}`, '--segment', `${s}Shank=${s}_ankle_LA;y:${cluster('shank')}`);
    const flex = rows(k.stdout).slice(1).map((x) => x[2]).filter(Boolean).map(Number);
    const lo = Math.min(...flex);
    const hi = Math.max(...flex);
    // Running: 10-20 degrees at contact, 90-120 in swing; without a static trial the clusters'
    // placement shifts the whole curve by some degrees.
    check(k.status === 0 && flex.length > 2000 && lo > -10 && lo < 25 && hi > 85 && hi < 130, `${s} running knee flexion ${lo}..${hi} (exit ${k.status}: ${k.stderr})`);
  }
  const bad = run('derive', walker, 'joint:RThigh:RShank', '--segment', 'RThigh=RHJC;y:RKNE>RHJC');
  check(bad.status === 2 && bad.stderr.includes("The segment 'RThigh' must give an origin and two axes"), `a bad --segment: ${bad.status} ${bad.stderr}`);
  const none = run('derive', walker, 'joint:RThigh:RShank', '--segment', 'RThigh=RHJC;y:RKNEE>RHJC;z:RKNM>RKNE');
  check(none.status === 2 && none.stderr.includes("needs the marker 'RKNEE', which the file does not have"), `a missing marker: ${none.stderr}`);

  // A cluster (scripts/make-cluster-golden.py) in the lab's axes of a static trial, the walker's
  // first frame held: its angles near 0 on that frame; no pose where two markers are left.
  const fit = 'RThighLab=fit:RHJC,RKNE,RKNM,RTHI';
  const c = run('derive', join(root, 'tests/data/joints/cluster.tsv'), 'angles:RThighLab:ZXY', '--static', join(root, 'tests/data/joints/static.tsv'), '--segment', fit);
  const crow = rows(c.stdout);
  const first = crow[1].slice(2).map(Number);
  check(c.status === 0 && first.every((v) => Math.abs(v) < 1) && crow[151][2] === '' && crow[150][2] !== '', `a cluster on a static trial: exit ${c.status}, ${first}, ${crow[151]}: ${c.stderr}`);
}

for (const p of problems) console.log(`FAIL ${p}`);
console.log(problems.length ? `${problems.length} failed` : 'derive: all passed');
process.exit(problems.length ? 1 : 0);
