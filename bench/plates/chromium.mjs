#!/usr/bin/env node
// The force-plate benchmark in headless Chromium (bench/plates/core.js in a page that imports
// web/lib/index.js as it is): node bench/plates/chromium.mjs [--runs R]. Medians; never passes
// or fails.
import { inChromiumPage } from '../page.mjs';
import { formatPlatesResult } from './core.js';

const i = process.argv.indexOf('--runs');
const runs = i > 0 ? Number(process.argv[i + 1]) : 5;
const page = `<!doctype html><meta charset="utf-8"><title>plates bench</title><script type="module">
import { plateContacts } from '/web/lib/index.js';
import { runPlatesBench } from '/bench/plates/core.js';
window.bench = (runs) => runPlatesBench({ plateContacts }, { runs });
window.ready = true;
</script>`;

await inChromiumPage(page, ['web/lib', 'bench/plates'], async (tab, version) => {
  console.log(formatPlatesResult(`Chromium ${version}`, await tab.evaluate((n) => window.bench(n), runs)));
});
