#!/usr/bin/env node
// The joints benchmark in Node (bench/joints/core.js): node bench/joints/node.mjs [--runs R] [--frames N].
import { deriveSeries, deriveWithSegments, segmentsFromMarkers } from '../../web/lib/index.js';
import { formatJointsResult, runJointsBench } from './core.js';

const arg = (name, dflt) => (process.argv.includes(name) ? Number(process.argv[process.argv.indexOf(name) + 1]) : dflt);
const r = await runJointsBench({ deriveSeries, deriveWithSegments, segmentsFromMarkers }, { runs: arg('--runs', 5), frames: arg('--frames', 1_000_000) });
console.log(formatJointsResult(`Node ${process.version}`, r));
