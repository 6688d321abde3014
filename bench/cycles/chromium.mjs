#!/usr/bin/env node
// The % of cycle plot's benchmark in headless Chromium (bench/cycles/core.js in a page that
// imports web/app/plots/cycle-plot.js and web/lib as they are, uPlot and three through an import
// map): node bench/cycles/chromium.mjs [--runs R] [--cycles N]. Never passes or fails.
import { inChromiumPage } from '../page.mjs';
import { formatCyclesResult } from './core.js';

const arg = (flag, dflt) => (process.argv.includes(flag) ? Number(process.argv[process.argv.indexOf(flag) + 1]) : dflt);
const runs = arg('--runs', 30);
const count = arg('--cycles', 1000);
const page = `<!doctype html><meta charset="utf-8"><title>cycles bench</title>
<script type="importmap">{ "imports": { "uplot": "/node_modules/uplot/dist/uPlot.esm.js", "three": "/node_modules/three/build/three.module.js" } }</script>
<script type="module">
import { normaliseCycles } from '/web/lib/index.js';
import { createCycleView, strokeCurves } from '/web/app/plots/cycle-plot.js';
import { createUPlot } from '/web/app/plots/uplot.js';
import { runCyclesBench } from '/bench/cycles/core.js';
window.bench = (o) => runCyclesBench({ normaliseCycles, createCycleView, strokeCurves, createUPlot }, o);
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'web/app', 'bench/cycles', 'node_modules/uplot/dist', 'node_modules/three/build'], async (tab, version) => {
  console.log(formatCyclesResult(`Chromium ${version}`, await tab.evaluate((o) => window.bench(o), { runs, count })));
});
