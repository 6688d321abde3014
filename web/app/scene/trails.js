// A body's trail: wide screen-space line segments over the last few seconds, allocated once at
// `capacity` segments (longer windows are sampled with a stride); the older end fades into the
// background colour, and a gap in tracking stays a gap.
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { indexAtTime } from '../state/playhead.js';
import { SCENE } from '../theme.js';

const background = new THREE.Color();

export function createTrail(color, capacity, disposables) {
  const geom = new LineSegmentsGeometry();
  geom.setPositions(new Float32Array(capacity * 6));
  geom.setColors(new Float32Array(capacity * 6));
  geom.instanceCount = 0;
  const posBuf = geom.attributes.instanceStart.data;
  const colBuf = geom.attributes.instanceColorStart.data;
  posBuf.setUsage(THREE.DynamicDrawUsage);
  colBuf.setUsage(THREE.DynamicDrawUsage);
  const mat = new LineMaterial({ vertexColors: true, linewidth: 2.5, worldUnits: false, transparent: true, depthWrite: false });
  disposables.push(geom, mat);
  const line = new LineSegments2(geom, mat);
  line.frustumCulled = false;
  const positions = posBuf.array;
  const colors = colBuf.array;
  const rgb = new THREE.Color(color);

  // Fills the trail ending at frame i over `seconds` of `times` from the body's data.
  function update(data, times, i, seconds) {
    if (!(seconds > 0) || !data.tracked.length) {
      geom.instanceCount = 0;
      return;
    }
    const start = indexAtTime(times, times[i] - seconds);
    const span = i - start;
    const stride = Math.max(1, Math.ceil(span / capacity));
    const { x, y, z, tracked } = data;
    const bg = background.set(SCENE.background); // the theme's, now
    let n = 0;
    for (let j = start; j + stride <= i && n < capacity; j += stride) {
      const k = j + stride;
      if (!tracked[j] || !tracked[k]) continue; // a gap stays a gap
      const p = n * 6;
      positions[p] = x[j];
      positions[p + 1] = y[j];
      positions[p + 2] = z[j];
      positions[p + 3] = x[k];
      positions[p + 4] = y[k];
      positions[p + 5] = z[k];
      const a0 = 0.05 + 0.95 * ((j - start) / Math.max(1, span)) ** 1.5;
      const a1 = 0.05 + 0.95 * ((k - start) / Math.max(1, span)) ** 1.5;
      colors[p] = bg.r + (rgb.r - bg.r) * a0;
      colors[p + 1] = bg.g + (rgb.g - bg.g) * a0;
      colors[p + 2] = bg.b + (rgb.b - bg.b) * a0;
      colors[p + 3] = bg.r + (rgb.r - bg.r) * a1;
      colors[p + 4] = bg.g + (rgb.g - bg.g) * a1;
      colors[p + 5] = bg.b + (rgb.b - bg.b) * a1;
      n++;
    }
    geom.instanceCount = n;
    posBuf.needsUpdate = true;
    colBuf.needsUpdate = true;
  }

  return { line, update, hide: () => (geom.instanceCount = 0) };
}
