#!/usr/bin/env node
// The joints benchmark in headless Chromium (bench/joints/core.js in a page that imports
// web/lib/index.js as it is): node bench/joints/chromium.mjs [--runs R] [--frames N]. Medians;
// never passes or fails.
import { inChromiumPage } from '../page.mjs';
import { formatJointsResult } from './core.js';

const arg = (name, dflt) => (process.argv.includes(name) ? Number(process.argv[process.argv.indexOf(name) + 1]) : dflt);
const options = { runs: arg('--runs', 5), frames: arg('--frames', 1_000_000) };
const page = `<!doctype html><meta charset="utf-8"><title>joints bench</title><script type="module">
import { deriveSeries, deriveWithSegments, segmentsFromMarkers } from '/web/lib/index.js';
import { runJointsBench } from '/bench/joints/core.js';
window.bench = (o) => runJointsBench({ deriveSeries, deriveWithSegments, segmentsFromMarkers }, o);
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'bench/joints'], async (tab, version) => {
  console.log(formatJointsResult(`Chromium ${version}`, await tab.evaluate((o) => window.bench(o), options)));
});
