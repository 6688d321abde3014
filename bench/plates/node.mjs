#!/usr/bin/env node
// The force-plate benchmark in Node (bench/plates/core.js): node bench/plates/node.mjs [--runs R].
import { plateContacts } from '../../web/lib/index.js';
import { formatPlatesResult, runPlatesBench } from './core.js';

const i = process.argv.indexOf('--runs');
const r = await runPlatesBench({ plateContacts }, { runs: i > 0 ? Number(process.argv[i + 1]) : 5 });
console.log(formatPlatesResult(`Node ${process.version}`, r));
