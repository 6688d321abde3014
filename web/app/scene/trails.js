// Trails: wide screen-space line segments over the last few seconds, for many items in one
// geometry and one draw call. Allocated once at `capacity` segments in all; each item's trail
// is sampled with a stride to at most `perItem` segments. The older end fades into the
// background colour, and a gap in tracking stays a gap. linewidth 1 draws plain GL lines (two
// vertices a segment, far cheaper on a software rasteriser than the wide lines' six).
import * as THREE from 'three';
import { LineMaterial } from 'three/examples/jsm/lines/LineMaterial.js';
import { LineSegments2 } from 'three/examples/jsm/lines/LineSegments2.js';
import { LineSegmentsGeometry } from 'three/examples/jsm/lines/LineSegmentsGeometry.js';
import { indexAtTime } from '../state/playhead.js';
import { SCENE } from '../theme.js';

const background = new THREE.Color();

// A wide-line segment is an instance of six vertices, and on a software rasteriser the instances,
// not the pixels, are the cost: the demo's two bodies with 3 s trails at 300 Hz (1800 segments)
// took about 90 ms of the GPU process's CPU a frame, 400 segments about 20. A wide trail keeps at
// most this many segments an item, sampled with a stride (a 10 s trail: one every 42 ms).
export const WIDE_SEGMENTS_PER_ITEM = 240;

// linewidth: pixels. Use: begin(); add(...) per item; end().
// Geometry, material and object for `capacity` segments; setCount(n) draws the first n.
function wideLines(capacity, linewidth) {
  const geom = new LineSegmentsGeometry();
  geom.setPositions(new Float32Array(capacity * 6));
  geom.setColors(new Float32Array(capacity * 6));
  geom.instanceCount = 0;
  const posBuf = geom.attributes.instanceStart.data;
  const colBuf = geom.attributes.instanceColorStart.data;
  const mat = new LineMaterial({ vertexColors: true, linewidth, worldUnits: false, transparent: true, depthWrite: false });
  return { geom, mat, line: new LineSegments2(geom, mat), posBuf, colBuf, setCount: (n) => (geom.instanceCount = n) };
}

function plainLines(capacity) {
  const geom = new THREE.BufferGeometry();
  const posBuf = new THREE.BufferAttribute(new Float32Array(capacity * 6), 3);
  const colBuf = new THREE.BufferAttribute(new Float32Array(capacity * 6), 3);
  geom.setAttribute('position', posBuf);
  geom.setAttribute('color', colBuf);
  geom.setDrawRange(0, 0);
  const mat = new THREE.LineBasicMaterial({ vertexColors: true, transparent: true, depthWrite: false });
  return { geom, mat, line: new THREE.LineSegments(geom, mat), posBuf, colBuf, setCount: (n) => geom.setDrawRange(0, 2 * n) };
}

export function createTrails({ capacity, perItem, linewidth, disposables }) {
  if (linewidth > 1) perItem = Math.min(perItem, WIDE_SEGMENTS_PER_ITEM);
  const { geom, mat, line, posBuf, colBuf, setCount } = linewidth > 1 ? wideLines(Math.max(1, capacity), linewidth) : plainLines(Math.max(1, capacity));
  posBuf.setUsage(THREE.DynamicDrawUsage);
  colBuf.setUsage(THREE.DynamicDrawUsage);
  disposables.push(geom, mat);
  line.frustumCulled = false;
  const positions = posBuf.array;
  const colors = colBuf.array;
  let n = 0;

  // The trail of `data` ({ x, y, z, tracked }) ending at frame i over `seconds` of `times`, in
  // colour `rgb` (a THREE.Color).
  function add(data, times, i, seconds, rgb) {
    if (!(seconds > 0) || !data.tracked.length) return;
    const start = indexAtTime(times, times[i] - seconds);
    const span = i - start;
    const stride = Math.max(1, Math.ceil(span / perItem));
    const { x, y, z, tracked } = data;
    const bg = background.set(SCENE.background); // the theme's, now
    for (let j = start; j + stride <= i && n < capacity; j += stride) {
      const k = j + stride;
      if (!tracked[j] || !tracked[k] || !Number.isFinite(x[j]) || !Number.isFinite(x[k])) continue;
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
  }

  return {
    line,
    begin: () => (n = 0),
    add,
    end() {
      setCount(n);
      if (n) {
        posBuf.addUpdateRange(0, n * 6);
        colBuf.addUpdateRange(0, n * 6);
        posBuf.needsUpdate = true;
        colBuf.needsUpdate = true;
      }
    },
    // Segments drawn now (for tests and the benchmark).
    get count() {
      return n;
    },
  };
}
