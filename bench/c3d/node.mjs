#!/usr/bin/env node
// The C3D benchmark in Node (bench/c3d/core.js): node --expose-gc bench/c3d/node.mjs [--mb MB] [--runs R].
import { parseCapture } from '../../web/lib/index.js';
import { formatC3dResult, runC3dBench } from './core.js';

const option = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const r = await runC3dBench({ parseCapture }, { mb: option('mb', 100), runs: option('runs', 5) });
console.log(formatC3dResult(`Node ${process.version}`, r));
