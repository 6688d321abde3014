// The floor: a grid in the XY plane under the data (fine and bold lines at 1-2-5 steps), a ruler
// along each axis labelled in millimetres, and the global axes at the origin.
import * as THREE from 'three';
import { round } from '../format.js';
import { AXIS, inked, themed } from '../theme.js';
import { triad } from './shapes.js';

// 1, 2, 5 x 10^k at or above v.
function niceStep(v) {
  const p = 10 ** Math.floor(Math.log10(v));
  for (const m of [1, 2, 5, 10]) if (m * p >= v) return m * p;
  return 10 * p;
}

const mmText = (mm) => String(round(mm, 1));

export function buildGrid(box, labels, disposables) {
  const size = new THREE.Vector3();
  box.getSize(size);
  const center = new THREE.Vector3();
  box.getCenter(center);
  const span = Math.max(size.x, size.y, 600) * 1.6;
  const step = niceStep(span / 16);
  const major = step * 5;
  const half = Math.ceil(span / 2 / major) * major;
  const cx = Math.round(center.x / major) * major;
  const cy = Math.round(center.y / major) * major;
  const zFloor = box.min.z >= 0 ? 0 : Math.floor(box.min.z / step) * step;
  const grid = new THREE.Group();

  const lines = (spacing, colorKey, opacity) => {
    const pts = [];
    for (let v = -half; v <= half + 1e-6; v += spacing) {
      pts.push(cx + v, cy - half, zFloor, cx + v, cy + half, zFloor);
      pts.push(cx - half, cy + v, zFloor, cx + half, cy + v, zFloor);
    }
    const geom = new THREE.BufferGeometry();
    geom.setAttribute('position', new THREE.Float32BufferAttribute(pts, 3));
    const mat = themed(new THREE.LineBasicMaterial({ transparent: true, opacity, depthWrite: false }), colorKey);
    disposables.push(geom, mat);
    return new THREE.LineSegments(geom, mat);
  };
  grid.add(lines(step, 'gridMinor', 0.28), lines(major, 'gridMajor', 0.6));

  // Scale: a ruler along each axis line through the origin (or the nearest floor edge when
  // the origin is off the floor), every major line labelled in millimetres.
  const rulerY = Math.min(Math.max(0, cy - half), cy + half);
  const rulerX = Math.min(Math.max(0, cx - half), cx + half);
  // The axes' names first: where a tick would cover one, the tick gives way.
  const xName = labels.add('X mm', 'tick axis-name', { background: true });
  xName.position.set(cx + half + major * 0.3, rulerY, zFloor);
  const yName = labels.add('Y mm', 'tick axis-name', { background: true });
  yName.position.set(rulerX, cy + half + major * 0.3, zFloor);
  for (let v = -half; v <= half + 1e-6; v += major) {
    if (Math.abs(cx + v) > 1e-6) {
      const lx = labels.add(mmText(cx + v), 'tick', { background: true });
      lx.position.set(cx + v, rulerY, zFloor);
      lx.dy = 6;
    }
    if (Math.abs(cy + v) > 1e-6) {
      const ly = labels.add(mmText(cy + v), 'tick', { background: true });
      ly.position.set(rulerX, cy + v, zFloor);
      ly.dy = 6;
    }
  }
  return { grid, step, major, half, zFloor, center: new THREE.Vector3(cx, cy, zFloor) };
}

// The global X (red), Y (green), Z (blue) arrows at the origin, sized to the data and the grid,
// and short of `motion` (a Box3 of what moves), to stay out of the bodies' way.
export function buildAxes(bounds, grid, labels, disposables, motion) {
  const dataSize = new THREE.Vector3();
  bounds.getSize(dataSize);
  const clear = motion.isEmpty() ? Infinity : 0.8 * motion.distanceToPoint(new THREE.Vector3());
  const axisLen = Math.min(grid.major * 0.5, Math.max(grid.step, dataSize.length() * 0.3), Math.max(grid.step, clear));
  const axisMats = [AXIS.x, AXIS.y, AXIS.z].map((c) => inked(new THREE.MeshBasicMaterial(), c));
  disposables.push(...axisMats);
  const axes = triad(axisLen, axisLen * 0.01, axisMats, disposables);
  axes.position.set(0, 0, 0);
  ['X', 'Y', 'Z'].forEach((name, k) => {
    const l = labels.add(name, `axis axis-${name.toLowerCase()}`);
    l.position.set(k === 0 ? axisLen * 1.12 : 0, k === 1 ? axisLen * 1.12 : 0, k === 2 ? axisLen * 1.12 : 0);
  });
  return axes;
}
