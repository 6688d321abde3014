#!/usr/bin/env node
// The EMG benchmark in headless Chromium (bench/emg/core.js in a page that imports
// web/lib/index.js as it is): node bench/emg/chromium.mjs [--runs R]. Medians; never passes or
// fails.
import { inChromiumPage } from '../page.mjs';
import { formatEmgResult } from './core.js';

const i = process.argv.indexOf('--runs');
const runs = i > 0 ? Number(process.argv[i + 1]) : 5;
const page = `<!doctype html><meta charset="utf-8"><title>emg bench</title><script type="module">
import { deriveSeries } from '/web/lib/index.js';
import { runEmgBench } from '/bench/emg/core.js';
window.bench = (runs) => runEmgBench({ deriveSeries }, { runs });
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'bench/emg'], async (tab, version) => {
  console.log(formatEmgResult(`Chromium ${version}`, await tab.evaluate((n) => window.bench(n), runs)));
});
