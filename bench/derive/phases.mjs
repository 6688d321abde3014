#!/usr/bin/env node
// Where deriveSeries's time goes, per phase, in Node (CPU time of this thread): node
// bench/derive/phases.mjs [--frames N] [--bodies B] [--runs R] [LIB_DIR...]. Each LIB_DIR (default
// web/lib) is a copy of web/lib with its wasm; several are run alternately in one process, for A/B.
// The phases are deriveOn's (web/lib/derive.js) steps, done here one by one; never passes or fails.
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { synthCapture } from './core.js';

const args = process.argv.slice(2);
function option(name, fallback) {
  const i = args.indexOf(`--${name}`);
  if (i < 0) return fallback;
  const v = Number(args[i + 1]);
  args.splice(i, 2);
  return v;
}
const frames = option('frames', 1_000_000), bodies = option('bodies', 10), runs = option('runs', 5);
const libs = args.length ? args : [new URL('../../web/lib', import.meta.url).pathname];

const cpu = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};
const PHASES = ['prepare', 'copy-in', 'run', 'copy-out', 'release'];
const KINDS = ['velocity', 'acceleration', 'angvel'];

// One SPEC, timed phase by phase into t[kind][phase] (ms, summed over the run).
function derive(module, capture, spec, t) {
  const kind = spec.slice(0, spec.indexOf(':'));
  const add = (phase, t0) => {
    t[kind][phase] += cpu() - t0;
  };
  let t0 = cpu();
  const names = [capture.bodies.map((b) => b.name), [], [], capture.time.length, capture.metadata.frequency];
  // Three revisions of the API: a SPEC parsed once (_parse, then its index), a list of SPEC
  // strings (_uses), one SPEC a call.
  const parsed = module._Analysis.prototype._parse !== undefined;
  const a = parsed ? new module._Analysis(...names, '') : new module._Analysis(...names);
  const list = typeof a._uses === 'function';
  let index = spec;
  if (parsed) index = a._parse(spec).index;
  else if (list) a._uses(spec);
  const prepared = a._prepare(parsed ? [index] : list ? [spec] : spec);
  add('prepare', t0);
  t0 = cpu();
  for (const { path, view } of prepared.arrays) {
    let source = capture;
    for (const key of path) source = source[key];
    view.set(source);
  }
  add('copy-in', t0);
  t0 = cpu();
  const r = a._run(index);
  add('run', t0);
  t0 = cpu();
  const values = r.values.map((v) => v.slice());
  add('copy-out', t0);
  t0 = cpu();
  a._release();
  a.delete();
  add('release', t0);
  return values[0][(capture.time.length >> 1) + 7]; // a defined frame (the gaps are at 1000 k)
}

const capture = synthCapture(frames, bodies);
const sides = [];
for (const dir of libs) {
  const { loadModule } = await import(pathToFileURL(resolve(dir, 'loader.js')).href);
  sides.push({ dir, module: await loadModule(), runs: [] });
}
let check = 0;
const floors = [];
for (let r = 0; r < runs; r++) {
  const order = r % 2 ? [...sides].reverse() : sides;
  for (const side of order) {
    const t = Object.fromEntries(KINDS.map((k) => [k, Object.fromEntries(PHASES.map((p) => [p, 0]))]));
    for (const b of capture.bodies) {
      for (const kind of KINDS) check += derive(side.module, capture, `${kind}:${b.name}`, t);
    }
    side.runs.push(t);
  }
  const t0 = cpu();
  for (let i = 0; i < 9 * bodies; i++) check += new Float64Array(frames).fill(i)[frames >> 1];
  floors.push(cpu() - t0);
}
console.log(`deriveSeries phases, ${bodies} bodies x ${frames} frames, CPU ms per run (medians of ${runs}); floor ${median(floors).toFixed(0)} ms`);
for (const side of sides) {
  console.log(side.dir);
  const m = (f) => median(side.runs.map(f)).toFixed(0).padStart(6);
  console.log(`  ${'phase'.padEnd(10)}${KINDS.map((k) => k.padStart(13)).join('')}        all`);
  for (const p of PHASES) {
    console.log(`  ${p.padEnd(10)}${KINDS.map((k) => m((t) => t[k][p]).padStart(13)).join('')} ${m((t) => KINDS.reduce((s, k) => s + t[k][p], 0)).padStart(10)}`);
  }
  const total = (t) => KINDS.reduce((s, k) => s + PHASES.reduce((u, p) => u + t[k][p], 0), 0);
  const above = (t) => total(t) - KINDS.reduce((s, k) => s + t[k]['copy-out'], 0);
  console.log(`  total ${m(total)}; all but copy-out ${m(above)}`);
}
if (!Number.isFinite(check)) console.log('check: not finite');
