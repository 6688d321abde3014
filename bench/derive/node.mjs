#!/usr/bin/env node
// The derive benchmark in Node's V8 (bench/derive/core.js): node bench/derive/node.mjs
// [--frames N] [--bodies B] [--runs R] (with node --expose-gc each side starts with the last one's
// outputs collected). Prints medians (wall and CPU time); never passes or fails.
import { deriveSeries } from '../../web/lib/index.js';
import { formatDeriveResult, runDeriveBench, synthCapture } from './core.js';

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
}
const capture = synthCapture(option('frames', 1_000_000), option('bodies', 10));
const cpu = async () => {
  const u = process.cpuUsage();
  return (u.user + u.system) / 1000;
};
const result = await runDeriveBench(deriveSeries, capture, option('runs', 5), () => performance.now(), cpu);
console.log(formatDeriveResult(`Node ${process.version}`, result));
