#!/usr/bin/env node
// The derive benchmark in headless Chromium (bench/derive/core.js in a page that imports
// web/lib/index.js as it is, served from the repo): node bench/derive/chromium.mjs [--frames N]
// [--bodies B] [--runs R]. Prints medians, of wall time and of the renderer's CPU time (from /proc);
// never passes or fails.
import { inChromiumPage } from '../page.mjs';
import { formatDeriveResult } from './core.js';

function option(name, fallback) {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? Number(process.argv[i + 1]) : fallback;
}
const page = `<!doctype html><meta charset="utf-8"><title>derive bench</title><script type="module">
import { deriveSeries } from '/web/lib/index.js';
import { runDeriveBench, synthCapture } from '/bench/derive/core.js';
window.bench = async (frames, bodies, runs) =>
  runDeriveBench(deriveSeries, synthCapture(frames, bodies), runs, () => performance.now(), window.rendererCpu);
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'bench/derive'], async (tab, version) => {
  const r = await tab.evaluate(([f, b, n]) => window.bench(f, b, n), [option('frames', 1_000_000), option('bodies', 10), option('runs', 5)]);
  console.log(formatDeriveResult(`Chromium ${version}`, r));
});
