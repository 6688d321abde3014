// What the 3D view frames and how large it draws a body (scene/content.js motionBox,
// scene/framing.js boxDistance and followRadius, scene/body-markers.js ownMarkers): plain
// functions of positions, checked against cases worked out by hand.
import { Box3, PerspectiveCamera, Vector3 } from 'three';
import { describe, expect, it } from 'vitest';
import { namedAfter, ownMarkers } from '../../web/app/scene/body-markers.js';
import { motionBox } from '../../web/app/scene/content.js';
import { boxDistance, followRadius } from '../../web/app/scene/framing.js';

// n samples of a point going round a circle of radius r about (cx, cy, cz), all tracked.
function circling(n, r, [cx, cy, cz], phase = 0) {
  const a = (i) => phase + (2 * Math.PI * i) / n;
  return {
    x: Float64Array.from({ length: n }, (_, i) => cx + r * Math.cos(a(i))),
    y: Float64Array.from({ length: n }, (_, i) => cy + r * Math.sin(a(i))),
    z: new Float64Array(n).fill(cz),
    tracked: new Uint8Array(n).fill(1),
  };
}

describe('what Fit frames', () => {
  it('is the 1st to 99th percentile of where things were, not a stray sample or the origin', () => {
    const a = circling(1000, 500, [3000, 2000, 1000]);
    a.x[10] = 90000; // one wild sample
    const box = motionBox([a]);
    expect(box.max.x).toBeLessThan(3600);
    expect(box.min.x).toBeGreaterThan(2400);
    expect(box.containsPoint(new Vector3(0, 0, 0))).toBe(false);
    expect(box.min.z).toBeCloseTo(1000);
  });

  it('puts the camera where every corner of the box is in view, and no farther than the bounding sphere', () => {
    const camera = new PerspectiveCamera(40, 16 / 9);
    const box = new Box3(new Vector3(-500, -300, 0), new Vector3(500, 300, 400));
    const center = box.getCenter(new Vector3());
    const dir = new Vector3(-0.6, -1.5, 1).normalize();
    const d = boxDistance(camera, box, center, dir);
    camera.position.copy(center).addScaledVector(dir, d);
    camera.lookAt(center);
    camera.updateMatrixWorld();
    for (let k = 0; k < 8; k++) {
      const p = new Vector3(k & 1 ? 500 : -500, k & 2 ? 300 : -300, k & 4 ? 400 : 0).project(camera);
      expect(Math.max(Math.abs(p.x), Math.abs(p.y))).toBeLessThanOrEqual(1);
    }
    const sphere = box.getSize(new Vector3()).length() / 2 / Math.sin(((40 * Math.PI) / 180) / 2);
    expect(d).toBeLessThan(sphere);
  });

  it('follows an item from its size and how far it moves, never 40 m from a drone', () => {
    expect(followRadius({ size: 300, radius: 20000 })).toBe(750); // half of 1.5 m at most
    expect(followRadius({ size: 1000, radius: 100 })).toBe(1200);
    expect(followRadius({ size: 0, radius: 0 })).toBe(150);
  });
});

describe("a body's own markers", () => {
  const body = { name: 'Drone', ...circling(500, 2000, [0, 0, 1500]) };
  // A marker fixed to the body at (dx, dy, dz) from its origin (the body does not turn here).
  const fixed = (name, [dx, dy, dz]) => ({ name, x: body.x.map((v) => v + dx), y: body.y.map((v) => v + dy), z: body.z.map((v) => v + dz), tracked: body.tracked, at: (j) => j });

  it('are those named after it, where any are', () => {
    expect(namedAfter('Drone - 1', 'Drone')).toBe(true);
    expect(namedAfter('Drone2', 'drone')).toBe(true);
    expect(namedAfter('DroneElCapitan - 1', 'Drone')).toBe(false);
    const markers = [fixed('Drone - 1', [60, 0, 0]), fixed('Drone - 2', [0, 45, 10]), fixed('Wand', [0, 0, 30])];
    const own = ownMarkers(body, markers, 500);
    expect(own.markers).toEqual([0, 1]);
    expect(own.radius).toBeCloseTo(60, 0);
  });

  it('else those that stay at one distance within reach, not one passing by', () => {
    const passing = { name: 'Hand', ...circling(500, 2000, [0, 0, 1500], 0.05), at: (j) => j }; // about 100 mm away, then and there
    passing.x = passing.x.map((v, i) => v + 300 * Math.sin(i / 20));
    const markers = [fixed('M1', [80, 0, 0]), fixed('M2', [0, -70, 0]), passing, fixed('Far', [3000, 0, 0])];
    const own = ownMarkers(body, markers, 500);
    expect(own.markers).toEqual([0, 1]);
    expect(own.radius).toBeCloseTo(80, 0);
  });

  it('are none where nothing fits: the glyph keeps the size the data gives', () => {
    expect(ownMarkers(body, [fixed('Far', [3000, 0, 0])], 500)).toEqual({ markers: [], radius: 0 });
  });
});
