// detectEvents on the real wasm, against the native CLI (`sixdof events`) on the real running
// trial: the same events, to the bit; the empty plate's sentence; options reach the C++. From
// markers: the walking fixture's truth within 2 frames and the CLI's events to the bit, the
// direction of progression, auto, a missing marker's sentence; crossings of a value. Cycles
// and curves over 0-100 % against numpy's interp (golden data) and `sixdof cycles`, to the bit.
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { readFileSync } from 'node:fs';
import { deriveSeries, detectCrossings, detectEvents, findCycles, normaliseCycles, parseCapture } from '../../web/lib/index.js';
import { cliPath, dataDir, readBytes } from './helpers.js';

const base = join(dataDir, 'samples/qtm-running-JDX_S999_run_0021');
const files = [`${base}.tsv`, `${base}_f_1.tsv`, `${base}_f_2.tsv`];
let captures;
beforeAll(async () => {
  captures = await Promise.all(files.map((f) => parseCapture(readBytes(f))));
}, 60_000);

const cli = (...args) =>
  execFileSync(cliPath, ['events', ...files, ...args], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] })
    .trim()
    .split('\n')
    .slice(1)
    .map((l) => l.split(','));

describe('detectEvents', () => {
  it("gives the CLI's events for the running trial, to the bit, sides from the foot markers", async () => {
    const { events, warnings } = await detectEvents(captures);
    const want = cli();
    expect(events.length).toBe(want.length);
    expect(events.length).toBeGreaterThan(40);
    events.forEach((e, i) => {
      const [name, context, time, frame, source, file] = want[i];
      expect([e.name, e.context, e.time, e.frame, e.source, files[e.file].split('/').pop()]).toEqual([name, context, Number(time), Number(frame), source, file]);
    });
    expect(new Set(events.map((e) => e.context))).toEqual(new Set(['Left', 'Right']));
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/^The plate 'Left': No load exceeds the threshold of 20 N/);
  });

  it('takes the threshold and minimum peak as the CLI does', async () => {
    const { events } = await detectEvents(captures, { threshold: 400, minPeak: 1500 });
    const want = cli('--force-threshold', '400', '--min-peak', '1500');
    expect(events.map((e) => [e.name, e.time])).toEqual(want.map((w) => [w[0], Number(w[2])]));
    const all = await detectEvents(captures);
    expect(events.length).toBeLessThanOrEqual(all.events.length);
  });

  it('finds nothing without plates, and a force file alone gives its plate as the side', async () => {
    expect(await detectEvents(captures[0])).toEqual({ events: [], warnings: [], progression: null });
    const alone = await detectEvents(captures[2]);
    expect(alone.events.length).toBeGreaterThan(40);
    expect(new Set(alone.events.map((e) => e.context))).toEqual(new Set(['Right'])); // no markers: the plate's name
  });
});

describe('findCycles and normaliseCycles', () => {
  it("are numpy's interp over each cycle, with the mean and SD across cycles (golden data)", async () => {
    const g = JSON.parse(readFileSync(join(dataDir, 'golden/analysis/events.json'), 'utf8')).series;
    const strikes = g.strikes.map((time) => ({ name: 'RHS', time }));
    const { cycles, error } = await findCycles(strikes, 'RHS');
    expect(error).toBe(null);
    expect(cycles.map((c) => [c.start, c.end, c.context])).toEqual([[0.5, 1.7, 'Right'], [1.7, 2.9, 'Right'], [2.9, 4.1, 'Right']]);
    const r = await normaliseCycles(Float64Array.from(g.values), Float64Array.from(g.time), cycles);
    const near = (a, b, tol) => a.every((v, i) => Math.abs(v - b[i]) <= tol * (1 + Math.abs(b[i])));
    expect(r.curves.every((c, i) => c.length === 101 && near(c, g.curves[i], 1e-12))).toBe(true);
    expect(near(r.mean, g.mean, 1e-12) && near(r.sd, g.sd, 1e-10)).toBe(true);
    expect([...r.count].every((n) => n === 3)).toBe(true);
    expect((await findCycles(strikes.slice(0, 1), 'RHS')).error).toMatch(/Only one event named 'RHS'/);
    expect((await findCycles(strikes, 'LHS')).error).toBe("No event is named 'LHS': no cycles.");
  });

  it("give the running trial's curves that sixdof cycles writes, to the bit", async () => {
    const spec = 'distance:R_heel_B:L_heel_B';
    const { events } = await detectEvents(captures);
    const { cycles } = await findCycles(events, 'Right Foot Strike');
    const series = await deriveSeries(captures[0], spec);
    const r = await normaliseCycles(series.values[0], captures[0].time, cycles);
    const out = execFileSync(cliPath, ['cycles', files[0], files[2], '--by', 'Right Foot Strike', '--series', spec], { encoding: 'utf8' });
    const rows = out.trim().split('\n').slice(1).map((l) => l.split(','));
    const cli = (cycle) => rows.filter((x) => x[2] === 'Right' && x[3] === cycle).map((x) => (x[6] === '' ? NaN : Number(x[6])));
    expect(cycles.length).toBeGreaterThan(8);
    r.curves.forEach((c, i) => expect([...c]).toEqual(cli(String(i + 1))));
    expect([...r.mean]).toEqual(cli('mean'));
    expect([...r.sd]).toEqual(cli('sd'));
    // A list of series on one time base: each the result it gives alone.
    const speed = await deriveSeries(captures[0], 'speed:R_heel_B:8');
    const both = await normaliseCycles([series.values[0], speed.values[0]], captures[0].time, cycles);
    const alone = await normaliseCycles(speed.values[0], captures[0].time, cycles);
    expect(both).toHaveLength(2);
    expect([...both[0].mean]).toEqual([...r.mean]);
    expect(both[1].curves.map((c) => [...c])).toEqual(alone.curves.map((c) => [...c]));
  });
});

const gaitDir = join(dataDir, 'gait');
const gait = JSON.parse(readFileSync(join(gaitDir, 'expected.json'), 'utf8'));
const rows = (out) => out.trim().split('\n').slice(1).map((l) => l.split(','));
const cliRun = (args) => execFileSync(cliPath, ['events', ...args], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });
const asRow = (e, name) => [e.name, e.context, e.time, e.frame, e.source, name];
const fromRow = ([name, context, time, frame, source, file]) => [name, context, Number(time), Number(frame), source, file];

describe('detectEvents from markers', () => {
  it("finds the walking fixture's heel strikes and toe offs within 2 frames, as the CLI does, to the bit", async () => {
    for (const t of gait.trials) {
      const path = join(gaitDir, t.file);
      const capture = await parseCapture(readBytes(path));
      const { events, warnings, progression } = await detectEvents(capture, { from: 'markers' });
      expect(warnings, t.file).toEqual([]);
      expect([progression.name, progression.treadmill, progression.file], t.file).toEqual([t.progression, t.treadmill, 0]);
      expect(Math.hypot(progression.x, progression.y)).toBeCloseTo(1, 12);
      expect(events.length, t.file).toBe(t.events.length);
      for (const want of t.events) {
        const got = events.filter((e) => e.name === want.name).sort((a, b) => Math.abs(a.time - want.time) - Math.abs(b.time - want.time))[0];
        expect(Math.abs(got.frame - want.frame), `${t.file} ${want.name} at ${want.time}`).toBeLessThanOrEqual(gait.tolerance_frames);
        expect(got.context).toBe(want.context);
      }
      expect(events.map((e) => asRow(e, t.file))).toEqual(rows(cliRun([path, '--markers'])).map(fromRow));
    }
  });

  it("gives the running trial's marker contacts as the CLI does, on a treadmill along +Y, and auto takes the plates", async () => {
    const r = await detectEvents(captures, { from: 'markers' });
    expect(r.progression).toMatchObject({ name: '+Y', treadmill: true, file: 0 });
    expect(r.events.length).toBeGreaterThan(50);
    expect(r.events.map((e) => asRow(e, files[e.file].split('/').pop()))).toEqual(rows(cliRun([...files, '--markers'])).map(fromRow));
    const auto = await detectEvents(captures, { from: 'auto' });
    expect(auto.events).toEqual((await detectEvents(captures)).events);
    expect(auto.progression).toBe(null);
    const named = await detectEvents(captures[0], { from: 'auto', markers: { leftHeel: 'L_heel_B', rightHeel: 'R_heel_B', leftToe: 'L_toe', rightToe: 'R_toe' } });
    expect(named.events).toEqual(r.events); // the names it guesses
  });

  it('says which markers are not in the file, and takes no unknown source', async () => {
    const capture = await parseCapture(readBytes(join(gaitDir, 'walk_x.tsv')));
    const r = await detectEvents(capture, { from: 'markers', markers: { leftHeel: 'L_Heel', pelvis: ['SACR', 'PELV'] } });
    expect(r).toEqual({ events: [], warnings: ["The markers 'L_Heel' and 'PELV' are not in the file."], progression: null });
    await expect(detectEvents(capture, { from: 'feet' })).rejects.toThrow(/from: 'plates', 'markers' or 'auto'/);
  });
});

describe('detectCrossings', () => {
  it('finds a series through a value with the minimum durations, names and frames', async () => {
    const n = 200;
    const time = Float64Array.from({ length: n }, (_, k) => k / 100);
    const values = new Float64Array(n);
    values.fill(5, 20, 60);
    values.fill(0, 40, 43); // a 30 ms dip: one stretch
    values.fill(5, 80, 83); // a 30 ms spike: noise
    values.fill(5, 100, 150);
    values.fill(NaN, 150, 160); // its fall is at a gap: none
    const frame = Int32Array.from({ length: n }, (_, k) => 1001 + k);
    const r = await detectCrossings(values, time, { value: 1, risingName: 'Right Foot Strike', fallingName: 'Right Foot Off', frame });
    expect(r.error).toBe(null);
    expect(r.events.map((e) => [e.name, e.context, e.time, e.frame, e.source])).toEqual([
      ['Right Foot Strike', 'Right', 0.2, 1021, 'detected'],
      ['Right Foot Off', 'Right', 0.6, 1061, 'detected'],
      ['Right Foot Strike', 'Right', 1, 1101, 'detected'],
    ]);
    const loose = await detectCrossings(values, time, { value: 1, minContact: 0, minFlight: 0, falling: false, name: 'Up' });
    expect(loose.events.map((e) => [e.name, e.frame])).toEqual([['Up', 21], ['Up', 44], ['Up', 81], ['Up', 101]]);
    expect((await detectCrossings(values, time, { value: 10 })).error).toBe('The series is never above 10: it does not cross it.');
    await expect(detectCrossings([1, 2], time)).rejects.toThrow(TypeError);
  });
});

describe('normaliseCycles on many series of many cycles', () => {
  it('gives each series whole when the later ones grow the heap (the views are made last)', async () => {
    // 4 series x 2,000 cycles x 1,001 points: 64 MB of curves, more than the heap holds at first.
    const n = 20_000;
    const time = Float64Array.from({ length: n }, (_, k) => k / 100);
    const series = Array.from({ length: 4 }, (_, j) => Float64Array.from(time, (t) => Math.sin(t * (j + 1))));
    const cycles = Array.from({ length: 2000 }, (_, i) => ({ start: i * 0.1, end: i * 0.1 + 0.1 }));
    const all = await normaliseCycles(series, time, cycles, { points: 1001 });
    expect(all).toHaveLength(4);
    for (const [j, r] of all.entries()) {
      const alone = await normaliseCycles(series[j], time, cycles.slice(-3), { points: 1001 });
      expect(r.curves[1999]).toEqual(alone.curves[2]);
      expect(r.mean.length).toBe(1001);
      expect(r.max[1999]).toBe(alone.max[2]);
    }
  }, 60_000);
});
