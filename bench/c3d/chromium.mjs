#!/usr/bin/env node
// The C3D benchmark in headless Chromium (bench/c3d/core.js in a page that imports web/lib/index.js
// as it is; openCapture through its Worker too):
//   node bench/c3d/chromium.mjs [--mb MB] [--runs R] [--baseline REV]
// --baseline REV also opens the C3D through REV's web/lib (its JS, this tree's wasm), alternating
// with this tree's, in the same page. Medians; never passes or fails.
import { execSync } from 'node:child_process';
import { cpSync, mkdirSync, rmSync } from 'node:fs';
import { fileURLToPath } from 'node:url';
import { inChromiumPage } from '../page.mjs';
import { formatC3dResult } from './core.js';

const root = fileURLToPath(new URL('../../', import.meta.url));
const option = (name, fallback) => {
  const i = process.argv.indexOf(`--${name}`);
  return i > 0 ? process.argv[i + 1] : fallback;
};
const baseline = option('baseline', null);
if (baseline) {
  const dir = `${root}bench/out/baseline`;
  rmSync(dir, { recursive: true, force: true });
  mkdirSync(dir, { recursive: true });
  execSync(`git archive ${JSON.stringify(baseline)} web/lib | tar -x -C ${JSON.stringify(dir)}`, { cwd: root });
  cpSync(`${root}web/lib/wasm`, `${dir}/web/lib/wasm`, { recursive: true });
}
const page = `<!doctype html><meta charset="utf-8"><title>C3D bench</title><script type="module">
import { openCapture, parseCapture } from '/web/lib/index.js';
import { runC3dBench } from '/bench/c3d/core.js';
const openBaseline = ${baseline ? "(await import('/bench/out/baseline/web/lib/index.js')).openCapture" : 'undefined'};
window.bench = (options) => runC3dBench({ openCapture, parseCapture, openBaseline }, options);
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'bench/c3d', 'bench/out/baseline'], async (tab, version) => {
  const r = await tab.evaluate((o) => window.bench(o), { mb: Number(option('mb', 100)), runs: Number(option('runs', 5)) });
  console.log(formatC3dResult(`Chromium ${version}`, { ...r, baseline }));
});
