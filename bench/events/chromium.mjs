#!/usr/bin/env node
// The events benchmark in headless Chromium (bench/events/core.js in a page that imports
// web/lib/index.js as it is): node bench/events/chromium.mjs [--runs R]. Medians; never passes
// or fails.
import { inChromiumPage } from '../page.mjs';
import { formatEventsResult } from './core.js';

const i = process.argv.indexOf('--runs');
const runs = i > 0 ? Number(process.argv[i + 1]) : 5;
const page = `<!doctype html><meta charset="utf-8"><title>events bench</title><script type="module">
import { detectEvents, findCycles, normaliseCycles } from '/web/lib/index.js';
import { runEventsBench } from '/bench/events/core.js';
window.bench = (runs) => runEventsBench({ detectEvents, findCycles, normaliseCycles }, { runs });
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'bench/events'], async (tab, version) => {
  console.log(formatEventsResult(`Chromium ${version}`, await tab.evaluate((n) => window.bench(n), runs)));
});
