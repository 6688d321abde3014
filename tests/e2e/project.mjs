// The e2e tests' own projection of a world point through the viewer's camera (state().camera),
// done here and not by three.js, and an assertion that a drawn point is near where it should be.
import assert from 'node:assert/strict';

// Where the viewer's camera (state().camera, 40° vertical field, Z up, the toolbar's view offset)
// puts world point p, in client pixels: the projection done here, not by three.js.
export async function projected(page, p) {
  const { cam, box } = await page.evaluate(() => {
    const r = document.querySelector('.scene-canvas').getBoundingClientRect();
    const bar = document.querySelector('#viewport .view-tools');
    const pad = bar ? Math.min(r.height * 0.25, bar.offsetTop + bar.offsetHeight) : 0;
    return { cam: window.viewer.state().camera, box: { left: r.left, top: r.top, width: r.width, height: r.height + pad } };
  });
  const sub = (a, b) => a.map((v, i) => v - b[i]);
  const dot = (a, b) => a.reduce((s, v, i) => s + v * b[i], 0);
  const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
  const unit = (a) => a.map((v) => v / Math.hypot(...a));
  const f = unit(sub(cam.target, cam.position));
  const r = unit(cross(f, [0, 0, 1]));
  const u = cross(r, f);
  const d = sub(p, cam.position);
  const t = Math.tan((40 * Math.PI) / 360);
  const nx = dot(d, r) / (dot(d, f) * t * (box.width / box.height));
  const ny = dot(d, u) / (dot(d, f) * t);
  return { x: box.left + ((nx + 1) / 2) * box.width, y: box.top + ((1 - ny) / 2) * box.height };
}

export function near(actual, want, what, tol = 2) {
  assert.ok(actual, `${what}: not drawn`);
  const dist = Math.hypot(actual.x - want.x, actual.y - want.y);
  assert.ok(dist <= tol, `${what}: drawn at (${actual.x.toFixed(1)}, ${actual.y.toFixed(1)}), expected (${want.x.toFixed(1)}, ${want.y.toFixed(1)}): ${dist.toFixed(1)} px off`);
}
