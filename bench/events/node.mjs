#!/usr/bin/env node
// The events benchmark in Node (bench/events/core.js): node bench/events/node.mjs [--runs R].
import { detectEvents, findCycles, normaliseCycles } from '../../web/lib/index.js';
import { formatEventsResult, runEventsBench } from './core.js';

const i = process.argv.indexOf('--runs');
const r = await runEventsBench({ detectEvents, findCycles, normaliseCycles }, { runs: i > 0 ? Number(process.argv[i + 1]) : 5 });
console.log(formatEventsResult(`Node ${process.version}`, r));
