#!/usr/bin/env node
// The joints benchmark's API side in its two phases (bench/joints/core.js's capture): the
// segments (segmentsFromMarkers: markers copied in, 7 bodies built and copied out) and the joint
// angles (deriveSeries of the 6 joint: SPECs: the bodies copied in, the angles out), by wall and
// by this process's CPU time (on a loaded machine the CPU time is the steadier figure), and the
// floor (the outputs written once). Medians of --runs R (5) over --frames N (1,000,000).
//   node bench/joints/phases.mjs [--runs R] [--frames N]
import { deriveSeries, segmentsFromMarkers } from '../../web/lib/index.js';
import { DEFINITIONS, JOINTS, synthCapture } from './core.js';

const arg = (name, dflt) => (process.argv.includes(name) ? Number(process.argv[process.argv.indexOf(name) + 1]) : dflt);
const frames = arg('--frames', 1_000_000);
const runs = arg('--runs', 5);
const capture = synthCapture(frames);
const cpu = () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
async function timed(fn) {
  const [w0, c0] = [performance.now(), cpu()];
  const out = await fn();
  return { out, wall: performance.now() - w0, cpu: cpu() - c0 };
}
const floor = () => {
  for (let b = 0; b < DEFINITIONS.length; b++) {
    for (let i = 0; i < 3; i++) new Float64Array(frames).fill(1);
    new Float64Array(9 * frames).fill(1);
    new Uint8Array(frames).fill(1);
  }
  for (let i = 0; i < 3 * JOINTS.length; i++) new Float64Array(frames).fill(1);
};
const t = { segments: [], joints: [], floor: [] };
await segmentsFromMarkers(capture, DEFINITIONS); // the module loaded and warm
for (let r = 0; r < runs; r++) {
  const s = await timed(() => segmentsFromMarkers(capture, DEFINITIONS));
  const j = await timed(() => deriveSeries({ ...capture, bodies: s.out.bodies }, JOINTS));
  const f = await timed(floor);
  t.segments.push(s);
  t.joints.push(j);
  t.floor.push(f);
}
const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];
const ms = (v) => v.toFixed(0);
const line = (name) => `${name}: wall ${ms(median(t[name].map((x) => x.wall)))} ms, CPU ${ms(median(t[name].map((x) => x.cpu)))} ms`;
console.log(`Node ${process.version}, ${frames} frames, medians of ${runs}`);
for (const name of ['segments', 'joints', 'floor']) console.log(`  ${line(name)}`);
