// Markers in 3D: one THREE.Points with a position and an RGBA colour per marker, its name, its
// trail (all markers' trails in one draw call), and a white halo behind the selected and the
// followed marker. Each is drawn in its item's colour (by name group: theme.js markerGroups, the
// colour its plots and list row show); a Type other than Measured draws it faded. An untracked
// marker is transparent, never at the origin.
import * as THREE from 'three';
import { markerGroups } from '../theme.js';
import { createTrails, trailColour } from './trails.js';

// Trail segments of all markers together (plain GL lines), shared out between them: 53 markers
// keep 150 each (a 3 s trail at 100 Hz: one every other frame), 200 keep 40. A software
// rasteriser pays per line: 200 markers with 10 s trails, GPU-process CPU a frame, two A/B runs,
// 141 and 117 ms at 16000, 107 and 92 at 8000 (about 57 ms without trails).
const TRAIL_SEGMENTS_ALL_MARKERS = 8000;
const FADED_ALPHA = 0.55;

// items: the model's marker items; pointSize: pixels; dotTexture: the round sprite;
// trailCapacity: segments per marker at most. One closure: the buffers of points, halos and
// trails are shared by update, pickables and position.
export function createMarkers({ items, capture, root, labels, disposables, pointSize, dotTexture, trailCapacity }) {
  const n = items.length;
  const data = items.map((it) => capture.markers[it.index]);
  const positions = new Float32Array(n * 3);
  const colors = new Float32Array(n * 4);
  const geom = new THREE.BufferGeometry();
  const posAttr = new THREE.BufferAttribute(positions, 3).setUsage(THREE.DynamicDrawUsage);
  const colAttr = new THREE.BufferAttribute(colors, 4).setUsage(THREE.DynamicDrawUsage);
  geom.setAttribute('position', posAttr);
  geom.setAttribute('color', colAttr);
  const mat = new THREE.PointsMaterial({ size: pointSize, sizeAttenuation: false, vertexColors: true, map: dotTexture, transparent: true, alphaTest: 0.2 });
  const halo = new Float32Array(6);
  const haloGeom = new THREE.BufferGeometry();
  const haloAttr = new THREE.BufferAttribute(halo, 3).setUsage(THREE.DynamicDrawUsage);
  haloGeom.setAttribute('position', haloAttr);
  const haloMat = new THREE.PointsMaterial({ size: pointSize * 2, sizeAttenuation: false, color: 0xffffff, map: dotTexture, transparent: true, alphaTest: 0.2 });
  disposables.push(geom, mat, haloGeom, haloMat);
  const points = new THREE.Points(geom, mat);
  const haloPoints = new THREE.Points(haloGeom, haloMat);
  points.frustumCulled = haloPoints.frustumCulled = false;
  haloPoints.renderOrder = -1;
  root.add(haloPoints, points);
  const rgb = items.map((it) => new THREE.Color(it.color));
  const measured = (capture.typeNames ?? []).indexOf('Measured');
  const trails = createTrails({
    capacity: Math.min(TRAIL_SEGMENTS_ALL_MARKERS, trailCapacity * n),
    perItem: Math.max(2, Math.min(trailCapacity, Math.floor(TRAIL_SEGMENTS_ALL_MARKERS / Math.max(1, n)))),
    linewidth: 1, // plain lines: 200 markers' trails in wide lines cost 4x the frame rate
    disposables,
  });
  root.add(trails.line);
  const names = items.map((item) => {
    const l = labels.add(item.label, 'marker', { declutter: true });
    l.dx = 8;
    l.dy = -8;
    return l;
  });
  const indexOf = (id) => items.findIndex((it) => it.id === id);

  // Positions, colours, halos and trails at frame i; names shown when settings.labels.
  function update(i, settings, times) {
    for (let j = 0; j < n; j++) {
      const mk = data[j];
      const ok = mk.tracked[i] && Number.isFinite(mk.x[i]);
      const p = 3 * j;
      const c = 4 * j;
      if (ok) {
        positions[p] = mk.x[i];
        positions[p + 1] = mk.y[i];
        positions[p + 2] = mk.z[i];
        const col = rgb[j];
        colors[c] = col.r;
        colors[c + 1] = col.g;
        colors[c + 2] = col.b;
        colors[c + 3] = mk.type && measured >= 0 && mk.type[i] !== measured ? FADED_ALPHA : 1;
      } else {
        colors[c + 3] = 0; // untracked: invisible where it last was, never drawn at the origin
      }
      const l = names[j];
      l.visible = ok && settings.labels;
      l.first = items[j].id === settings.selected || items[j].id === settings.follow;
      if (ok) l.position.set(mk.x[i], mk.y[i], mk.z[i]);
    }
    posAttr.needsUpdate = true;
    colAttr.needsUpdate = true;
    let h = 0;
    for (const id of new Set([settings.selected, settings.follow])) {
      const j = id ? indexOf(id) : -1;
      if (j < 0 || colors[4 * j + 3] === 0) continue;
      halo.set(positions.subarray(3 * j, 3 * j + 3), 3 * h++);
    }
    haloGeom.setDrawRange(0, h);
    haloAttr.needsUpdate = true;
    trails.begin();
    if (settings.trailSeconds > 0) for (let j = 0; j < n; j++) trails.add(data[j], times, i, settings.trailSeconds, trailColour(items[j].color), settings.trailFrame);
    trails.end();
  }

  // What can be pointed at now: { item, x, y, z } of every drawn marker (mm).
  function pickables(i, out) {
    for (let j = 0; j < n; j++) {
      if (colors[4 * j + 3] === 0) continue; // untracked now: not drawn
      const mk = data[j];
      out.push({ item: items[j], x: mk.x[i], y: mk.y[i], z: mk.z[i] });
    }
  }

  // Writes where marker `id` is at frame i into `out`; false when untracked, null when no such marker.
  function position(id, i, out) {
    const j = indexOf(id);
    if (j < 0) return null;
    const mk = data[j];
    if (!mk.tracked[i]) return false;
    out.set(mk.x[i], mk.y[i], mk.z[i]);
    return true;
  }

  // For tests and the benchmark: each marker's colour and group, the halos and trail segments.
  const groups = markerGroups(items.map((it) => it.name));
  const describe = () => ({
    colors: Object.fromEntries(items.map((it) => [it.id, it.color])),
    groups: Object.fromEntries(items.map((it, j) => [it.id, groups[j].key])),
    halos: haloGeom.drawRange.count,
    trailSegments: trails.count,
    trail: { drawn: trails.drawnCount(), uploaded: trails.uploaded, slots: trails.slots },
  });

  // Dots drawn k times their size (larger when presenting).
  function setPointScale(k) {
    mat.size = pointSize * k;
    haloMat.size = pointSize * 2 * k;
  }

  return { update, pickables, position, describe, setPointScale };
}
