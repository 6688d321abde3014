#!/usr/bin/env node
// The EMG benchmark in Node (bench/emg/core.js): node bench/emg/node.mjs [--runs R].
import { deriveSeries } from '../../web/lib/index.js';
import { formatEmgResult, runEmgBench } from './core.js';

const i = process.argv.indexOf('--runs');
const r = await runEmgBench({ deriveSeries }, { runs: i > 0 ? Number(process.argv[i + 1]) : 5 });
console.log(formatEmgResult(`Node ${process.version}`, r));
