// The geometries and textures the 3D view is made of: arrows, axis triads, the glyphs that stand
// for a rigid body (a small cube, axes alone, neutral box, aircraft, quadcopter), the round marker
// sprite. A glyph is one merged geometry (one draw call); the triad carries its axis colours as
// vertex colours.
import * as THREE from 'three';
import { mergeGeometries } from 'three/examples/jsm/utils/BufferGeometryUtils.js';
import { AXIS, ink } from '../theme.js';

// The kinds of glyph a body can be drawn as, in the Shape list's order, with their names there:
// 'glyph' a small cube at the origin with the body's axes, 'axes' the axes alone (the body's own
// markers stay in sight), 'none' nothing.
export const GLYPHS = ['glyph', 'axes', 'aircraft', 'quadcopter', 'box', 'none'];
export const GLYPH_LABELS = { glyph: 'Cube', axes: 'Axes', aircraft: 'Aircraft', quadcopter: 'Quad', box: 'Box', none: 'None' };

export function circleTexture() {
  const c = document.createElement('canvas');
  c.width = c.height = 64;
  const g = c.getContext('2d');
  g.beginPath();
  g.arc(32, 32, 26, 0, Math.PI * 2);
  g.fillStyle = '#ffffff';
  g.fill();
  g.lineWidth = 6;
  g.strokeStyle = 'rgba(10,14,20,0.9)';
  g.stroke();
  const t = new THREE.CanvasTexture(c);
  t.colorSpace = THREE.SRGBColorSpace;
  return t;
}

// Geometries with only position and normal (what mergeGeometries needs to match), merged.
function merged(parts) {
  const clean = parts.map((g) => {
    const n = g.index ? g.toNonIndexed() : g;
    for (const k of Object.keys(n.attributes)) if (k !== 'position' && k !== 'normal') n.deleteAttribute(k);
    return n;
  });
  const out = mergeGeometries(clean, false);
  for (const g of [...parts, ...clean]) g.dispose();
  return out;
}

// An arrow along +X of the given length (shaft + head), as geometries. Unlit, a 6-sided shaft
// and an 8-sided head look as round as 10 and 14 sides, and the shaft needs no caps (the head's
// base and the origin hide its ends): 28 triangles an arrow. A software rasteriser pays per
// triangle, and these are drawn for every body (measurements: docs/design-notes.md, the 3D view).
function arrowParts(length, radius) {
  const shaftLen = length * 0.8;
  const shaft = new THREE.CylinderGeometry(radius, radius, shaftLen, 6, 1, true);
  shaft.rotateZ(-Math.PI / 2);
  shaft.translate(shaftLen / 2, 0, 0);
  const head = new THREE.ConeGeometry(radius * 2.6, length * 0.2, 8);
  head.rotateZ(-Math.PI / 2);
  head.translate(shaftLen + length * 0.1, 0, 0);
  return [shaft, head];
}

// The X (red), Y (green), Z (blue) arrows as one geometry with a colour attribute (paintTriad).
export function triadGeometry(length, radius) {
  const rot = [new THREE.Matrix4(), new THREE.Matrix4().makeRotationZ(Math.PI / 2), new THREE.Matrix4().makeRotationY(-Math.PI / 2)];
  const axes = [AXIS.x, AXIS.y, AXIS.z].map((hex, k) => {
    const g = merged(arrowParts(length, radius));
    g.applyMatrix4(rot[k]);
    g.setAttribute('color', new THREE.BufferAttribute(new Float32Array(g.attributes.position.count * 3), 3));
    return g;
  });
  const out = mergeGeometries(axes, false);
  for (const g of axes) g.dispose();
  return paintTriad(out);
}

// A triadGeometry's X, Y, Z (a third of its vertices each) in their ink() for the theme now;
// called again after a theme change.
export function paintTriad(geometry) {
  const col = geometry.attributes.color;
  const per = col.count / 3;
  [AXIS.x, AXIS.y, AXIS.z].forEach((hex, k) => {
    const c = new THREE.Color(ink(hex));
    for (let i = k * per; i < (k + 1) * per; i++) col.setXYZ(i, c.r, c.g, c.b);
  });
  col.needsUpdate = true;
  return geometry;
}

// Three arrows X, Y, Z in a group, one mesh per axis with its material (the global axes).
export function triad(length, radius, materials, disposables) {
  const g = new THREE.Group();
  const rot = [0, Math.PI / 2, 0];
  materials.forEach((mat, k) => {
    const geom = merged(arrowParts(length, radius));
    if (k === 1) geom.rotateZ(rot[1]);
    if (k === 2) geom.rotateY(-Math.PI / 2);
    disposables.push(geom);
    g.add(new THREE.Mesh(geom, mat));
  });
  return g;
}

// A small aircraft in the body's frame (X forward, Y left, Z up), L long.
function aircraft(L) {
  const fuselage = new THREE.CylinderGeometry(0.05 * L, 0.035 * L, 0.78 * L, 14);
  fuselage.rotateZ(-Math.PI / 2);
  fuselage.translate(-0.06 * L, 0, 0);
  const nose = new THREE.ConeGeometry(0.05 * L, 0.2 * L, 14);
  nose.rotateZ(-Math.PI / 2);
  nose.translate(0.43 * L, 0, 0);
  const wing = new THREE.BoxGeometry(0.2 * L, 1.0 * L, 0.018 * L);
  wing.translate(0.04 * L, 0, 0.01 * L);
  const tail = new THREE.BoxGeometry(0.12 * L, 0.36 * L, 0.014 * L);
  tail.translate(-0.4 * L, 0, 0.01 * L);
  const fin = new THREE.BoxGeometry(0.14 * L, 0.014 * L, 0.17 * L);
  fin.translate(-0.41 * L, 0, 0.095 * L);
  return [fuselage, nose, wing, tail, fin];
}

// A quadcopter L across (motor to motor, X forward): a hub, two crossed arms, four rotor discs.
function quadcopter(L) {
  const hub = new THREE.BoxGeometry(0.22 * L, 0.16 * L, 0.07 * L);
  const parts = [hub];
  for (const a of [Math.PI / 4, -Math.PI / 4]) {
    const arm = new THREE.BoxGeometry(L * 1.0, 0.035 * L, 0.025 * L);
    arm.rotateZ(a);
    parts.push(arm);
  }
  for (const [sx, sy] of [[1, 1], [1, -1], [-1, 1], [-1, -1]]) {
    const rotor = new THREE.CylinderGeometry(0.2 * L, 0.2 * L, 0.012 * L, 20);
    rotor.rotateX(Math.PI / 2);
    rotor.translate((sx * L) / (2 * Math.SQRT2), (sy * L) / (2 * Math.SQRT2), 0.04 * L);
    parts.push(rotor);
  }
  return parts;
}

// The body-coloured part of a glyph, L its size in mm, as one merged geometry ('glyph': a cube
// of L/5 at the triad's origin); null for 'axes' and 'none'.
export function glyphGeometry(kind, L) {
  if (kind === 'aircraft') return merged(aircraft(L));
  if (kind === 'quadcopter') return merged(quadcopter(L));
  if (kind === 'box') return merged([new THREE.BoxGeometry(0.5 * L, 0.35 * L, 0.25 * L)]);
  if (kind === 'glyph') return merged([new THREE.BoxGeometry(0.2 * L, 0.2 * L, 0.2 * L)]);
  return null;
}
