// The skeleton and both force plates of walk_01 in one 3D scene, in Chromium, built the way a
// measurement of several files will be: the viewer's own builders (buildContent for the skeleton
// file, createForcePlates for each force file's items of kindItems with its file index), each
// file at its nearest sample (tests/web/browser/skeleton-scene.js). Checks each loaded plate's arrow starts at its foot on screen and
// writes tests/artifacts/skeleton-force-combined.png.
import { mkdirSync } from 'node:fs';
import { join } from 'node:path';
import { createServer as createViteServer } from 'vite';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { SOFTWARE_WEBGL_ARGS, launchChromium } from '../../scripts/chromium.mjs';
import { root } from './helpers.js';

let vite;
let browser;
let page;

beforeAll(async () => {
  vite = await createViteServer({ configFile: false, root, logLevel: 'error', server: { host: '127.0.0.1', port: 0 } });
  await vite.listen();
  browser = await launchChromium({ args: ['--headless=new', ...SOFTWARE_WEBGL_ARGS] });
  page = await browser.newPage({ viewport: { width: 1100, height: 760 } });
  page.on('pageerror', (e) => console.error('page error:', e));
  await page.goto(`${vite.resolvedUrls.local[0]}tests/web/browser/skeleton-scene.html`);
  await page.waitForSelector('body[data-state="ready"]', { state: 'attached' });
}, 180_000);

afterAll(async () => {
  await browser?.close();
  await vite?.close();
});

const buildScene = (t) => page.evaluate((t) => window.buildScene(t), t);

// The distance in pixels from point p to the segment a-b on screen.
function toSegment(p, a, b) {
  const dx = b.x - a.x;
  const dy = b.y - a.y;
  const u = Math.max(0, Math.min(1, ((p.x - a.x) * dx + (p.y - a.y) * dy) / (dx * dx + dy * dy)));
  return Math.hypot(p.x - (a.x + u * dx), p.y - (a.y + u * dy));
}

describe('skeleton and force plates in one scene', () => {
  it('draws both arrows from the feet in double support (0.66 s), ids by file', async () => {
    const r = await buildScene(0.66);
    expect(r.cops.map((c) => c.id)).toEqual(['f1p0', 'f2p0']);
    for (const [cop, foot, toe] of [[r.cops[0].at, r.leftFoot, r.leftToe], [r.cops[1].at, r.rightFoot, r.rightToe]]) {
      expect(cop).not.toBeNull();
      // Under the foot: near the ankle-to-toe bone on screen (the floor below it, a few cm away).
      expect(toSegment(cop, foot, toe)).toBeLessThan(60);
    }
    mkdirSync(join(root, 'tests/artifacts'), { recursive: true });
    await page.waitForTimeout(200);
    await page.screenshot({ path: join(root, 'tests/artifacts/skeleton-force-combined.png') });
  }, 120_000);
});
