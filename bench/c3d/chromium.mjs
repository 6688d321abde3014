#!/usr/bin/env node
// The C3D benchmark in headless Chromium (bench/c3d/core.js in a page that imports web/lib/index.js
// as it is; openCapture through its Worker too): node bench/c3d/chromium.mjs [--mb MB] [--runs R].
// Medians; never passes or fails.
import { inChromiumPage } from '../page.mjs';
import { formatC3dResult } from './core.js';

const option = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
};
const page = `<!doctype html><meta charset="utf-8"><title>C3D bench</title><script type="module">
import { openCapture, parseCapture } from '/web/lib/index.js';
import { runC3dBench } from '/bench/c3d/core.js';
window.bench = (options) => runC3dBench({ openCapture, parseCapture }, options);
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'bench/c3d'], async (tab, version) => {
  const r = await tab.evaluate((o) => window.bench(o), { mb: option('mb', 100), runs: option('runs', 5) });
  console.log(formatC3dResult(`Chromium ${version}`, r));
});
