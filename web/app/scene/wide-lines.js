// Wide screen-space line segments drawn WITHOUT instancing: each segment is four vertices (both
// ends in every vertex, a corner attribute) and two indexed triangles, widened in the vertex
// shader. three.js's LineSegments2 draws each segment as an instance, and a software rasteriser
// (SwiftShader) pays per instance: 2400 wide segments cost about 100 ms a frame there, these 10.
// Use: set(i, ax, ay, az, bx, by, bz) and colour(i, r0, g0, b0, r1, g1, b1), then commit(n).
import * as THREE from 'three';

const vertexShader = /* glsl */ `
attribute vec3 segmentEnd;
attribute vec2 corner; // x: 0 at the start, 1 at the end; y: -1 or 1, the side
uniform vec2 resolution;
uniform float linewidth;
varying vec3 vColor;

void main() {
  vColor = color;
  vec4 a = modelViewMatrix * vec4(position, 1.0);
  vec4 b = modelViewMatrix * vec4(segmentEnd, 1.0);
  // An end behind the camera moves along the segment to the near plane (as LineMaterial does).
  bool perspective = projectionMatrix[2][3] == -1.0;
  if (perspective) {
    float near = -0.5 * projectionMatrix[3][2] / projectionMatrix[2][2];
    if (a.z > -near && b.z < -near) a.xyz = mix(a.xyz, b.xyz, (a.z + near) / (a.z - b.z));
    else if (b.z > -near && a.z < -near) b.xyz = mix(b.xyz, a.xyz, (b.z + near) / (b.z - a.z));
  }
  vec4 ca = projectionMatrix * a;
  vec4 cb = projectionMatrix * b;
  vec2 d = (cb.xy / cb.w - ca.xy / ca.w) * resolution;
  float len = length(d);
  vec2 normal = len > 0.0 ? vec2(-d.y, d.x) / len : vec2(0.0, 1.0);
  vec4 p = corner.x > 0.5 ? cb : ca;
  p.xy += normal * (corner.y * linewidth) / resolution * p.w;
  gl_Position = p;
}
`;

const fragmentShader = /* glsl */ `
uniform float opacity;
varying vec3 vColor;

void main() {
  gl_FragColor = vec4(vColor, opacity);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
`;

const viewport = new THREE.Vector4();

// `capacity` segments, `linewidth` CSS pixels wide, vertex colours. Returns { object, geometry,
// material, set, colour, commit }; the object is drawn transparent over the opaque scene.
export function createWideSegments(capacity, linewidth) {
  const n = Math.max(1, capacity);
  const start = new Float32Array(n * 12);
  const end = new Float32Array(n * 12);
  const colour = new Float32Array(n * 12);
  const corner = new Float32Array(n * 8);
  const index = new Uint32Array(n * 6);
  for (let i = 0; i < n; i++) {
    corner.set([0, -1, 1, -1, 1, 1, 0, 1], 8 * i);
    const v = 4 * i;
    index.set([v, v + 1, v + 2, v, v + 2, v + 3], 6 * i);
  }
  const geometry = new THREE.BufferGeometry();
  const attributes = {
    position: new THREE.BufferAttribute(start, 3),
    segmentEnd: new THREE.BufferAttribute(end, 3),
    color: new THREE.BufferAttribute(colour, 3),
  };
  for (const [name, a] of Object.entries(attributes)) geometry.setAttribute(name, a.setUsage(THREE.DynamicDrawUsage));
  geometry.setAttribute('corner', new THREE.BufferAttribute(corner, 2));
  geometry.setIndex(new THREE.BufferAttribute(index, 1));
  geometry.setDrawRange(0, 0);
  const material = new THREE.ShaderMaterial({
    uniforms: { resolution: { value: new THREE.Vector2(1, 1) }, linewidth: { value: linewidth }, opacity: { value: 1 } },
    vertexShader,
    fragmentShader,
    vertexColors: true,
    transparent: true,
    depthWrite: false,
  });
  const object = new THREE.Mesh(geometry, material);
  object.frustumCulled = false;
  object.raycast = () => {}; // never picked: the corner geometry is not where the line is drawn
  object.onBeforeRender = (renderer) => {
    renderer.getViewport(viewport);
    material.uniforms.resolution.value.set(viewport.z, viewport.w);
  };

  return {
    object,
    geometry,
    material,
    // Segment i from (ax, ay, az) to (bx, by, bz).
    set(i, ax, ay, az, bx, by, bz) {
      const o = 12 * i;
      for (let c = 0; c < 12; c += 3) {
        start[o + c] = ax;
        start[o + c + 1] = ay;
        start[o + c + 2] = az;
        end[o + c] = bx;
        end[o + c + 1] = by;
        end[o + c + 2] = bz;
      }
    },
    // Segment i's colours at its start and its end (linear RGB).
    colour(i, r0, g0, b0, r1, g1, b1) {
      const o = 12 * i;
      colour[o] = colour[o + 9] = r0;
      colour[o + 1] = colour[o + 10] = g0;
      colour[o + 2] = colour[o + 11] = b0;
      colour[o + 3] = colour[o + 6] = r1;
      colour[o + 4] = colour[o + 7] = g1;
      colour[o + 5] = colour[o + 8] = b1;
    },
    // Segment i's start (which 0) or end (which 1) as the buffer holds it.
    drawn: (i, which) => Array.from((which ? end : start).subarray(12 * i, 12 * i + 3)),
    // Draw the first `count` segments (uploading only those).
    commit(count) {
      geometry.setDrawRange(0, 6 * count);
      if (!count) return;
      for (const a of Object.values(attributes)) {
        a.clearUpdateRanges();
        a.addUpdateRange(0, count * 12);
        a.needsUpdate = true;
      }
    },
  };
}
