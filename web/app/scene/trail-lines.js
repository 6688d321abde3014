// The trails' GPU buffers: `slots` line segments in one draw call, each with the capture sample
// index of both ends, so that the vertex shader fades a segment by its age and drops it when it
// lies outside the samples drawn now (uniform `window`: first and last sample). What a segment
// holds does not change as the playhead moves: a frame uploads only the segments that changed
// (scene/trails.js), never the whole buffer. A software rasteriser pays for the upload of every
// byte: 200 markers with 10 s trails spent about 29 ms of a 88 ms frame uploading their 8000
// segments (GPU-process CPU, medians of 5 interleaved runs, the same with none uploaded).
//
// Wide segments (linewidth > 1) are four vertices (both ends in every vertex, a corner attribute)
// and two indexed triangles, widened in the vertex shader, WITHOUT instancing: three.js's
// LineSegments2 draws each segment as an instance, and SwiftShader pays per instance (2400 wide
// segments cost about 100 ms a frame there, these 10). Linewidth 1: plain GL lines.
//
// Use: set(i, ax, ay, az, bx, by, bz, j0, j1), colour(i, r, g, b) (linear), clear(i); then
// upload(first, count) for what changed and draw(count) (0: nothing).
import * as THREE from 'three';
import { LINE_CONTRAST } from '../theme.js';

// Shared by both shaders: `samples` is (this end's sample, the other end's).
const cullAndFade = /* glsl */ `
attribute vec2 samples;
uniform vec2 window;
uniform vec3 background;
varying vec3 vColor;

bool outsideWindow() {
  return min(samples.x, samples.y) < window.x || max(samples.x, samples.y) > window.y;
}

// The older end fades towards the background, down to the share of the colour that still stands
// LINE_CONTRAST against it at the window's first sample (fadeFloor, below, in JavaScript).
float luminance(vec3 c) {
  return dot(c, vec3(0.2126, 0.7152, 0.0722));
}

vec3 faded() {
  float age = clamp((samples.x - window.x) / max(1.0, window.y - window.x), 0.0, 1.0);
  float lb = luminance(background);
  float lc = luminance(color);
  float k = ${LINE_CONTRAST.toFixed(3)};
  float target = lc >= lb ? k * (lb + 0.05) - 0.05 : (lb + 0.05) / k - 0.05;
  float floor0 = clamp((target - lb) / (abs(lc - lb) < 1e-6 ? 1e-6 : lc - lb), 0.0, 1.0);
  return mix(background, color, floor0 + (1.0 - floor0) * pow(age, 1.5));
}
`;

// What faded() keeps of `color` at a trail's oldest end over `background` (linear THREE.Colors):
// the least share whose mix with the background stands LINE_CONTRAST against it (1: the colour
// itself is fainter than that).
export function fadeFloor(color, background) {
  const lum = (c) => 0.2126 * c.r + 0.7152 * c.g + 0.0722 * c.b;
  const [lb, lc] = [lum(background), lum(color)];
  const target = lc >= lb ? LINE_CONTRAST * (lb + 0.05) - 0.05 : (lb + 0.05) / LINE_CONTRAST - 0.05;
  const d = Math.abs(lc - lb) < 1e-6 ? 1e-6 : lc - lb;
  return Math.min(1, Math.max(0, (target - lb) / d));
}

const CULLED = 'gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return;'; // outside the clip volume

// A segment from `a` to `b` (view space) widened to `linewidth` CSS pixels on screen: the clip
// position of this vertex (corner.x 0: at a, 1: at b; corner.y: the side). An end behind the
// camera moves along the segment to the near plane (as LineMaterial does). Shared with
// scene/axis-lines.js.
export const widenGLSL = /* glsl */ `
attribute vec2 corner;
uniform vec2 resolution;
uniform float linewidth;

vec4 widened(vec4 a, vec4 b) {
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
  return p;
}
`;

const wideVertexShader = /* glsl */ `
attribute vec3 segmentEnd;
${widenGLSL}
${cullAndFade}

void main() {
  if (outsideWindow()) { ${CULLED} }
  vColor = faded();
  gl_Position = widened(modelViewMatrix * vec4(position, 1.0), modelViewMatrix * vec4(segmentEnd, 1.0));
}
`;

const plainVertexShader = /* glsl */ `
${cullAndFade}

void main() {
  if (outsideWindow()) { ${CULLED} }
  vColor = faded();
  gl_Position = projectionMatrix * modelViewMatrix * vec4(position, 1.0);
}
`;

const fragmentShader = /* glsl */ `
varying vec3 vColor;

void main() {
  gl_FragColor = vec4(vColor, 1.0);
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
`;

const viewport = new THREE.Vector4();

// widenGLSL's per-vertex corners and two triangles for each of `n` segments of four vertices.
export function wideQuads(geometry, n) {
  const corner = new Float32Array(n * 8);
  const index = new Uint32Array(n * 6);
  for (let i = 0; i < n; i++) {
    corner.set([0, -1, 1, -1, 1, 1, 0, 1], 8 * i);
    const v = 4 * i;
    index.set([v, v + 1, v + 2, v, v + 2, v + 3], 6 * i);
  }
  geometry.setAttribute('corner', new THREE.BufferAttribute(corner, 2));
  geometry.setIndex(new THREE.BufferAttribute(index, 1));
}

// widenGLSL's `resolution` uniform kept to the viewport `object` is drawn into.
export function trackResolution(object, uniforms) {
  object.onBeforeRender = (renderer) => {
    renderer.getViewport(viewport);
    uniforms.resolution.value.set(viewport.z, viewport.w);
  };
}

// `slots` segments, `linewidth` CSS pixels wide (1: plain GL lines). Returns { object, geometry,
// material, set, colour, clear, drawn, upload, drawnCount, draw }; drawn over the opaque scene.
export function createTrailLines(slots, linewidth) {
  const n = Math.max(1, slots);
  const wide = linewidth > 1;
  const V = wide ? 4 : 2; // vertices a segment
  const start = new Float32Array(n * V * 3);
  const colour = new Float32Array(n * V * 3);
  const samples = new Float32Array(n * V * 2).fill(-1);
  const end = wide ? new Float32Array(n * V * 3) : null;
  const geometry = new THREE.BufferGeometry();
  const attributes = {
    position: new THREE.BufferAttribute(start, 3),
    color: new THREE.BufferAttribute(colour, 3),
    samples: new THREE.BufferAttribute(samples, 2),
  };
  if (wide) attributes.segmentEnd = new THREE.BufferAttribute(end, 3);
  for (const [name, a] of Object.entries(attributes)) geometry.setAttribute(name, a.setUsage(THREE.DynamicDrawUsage));
  if (wide) wideQuads(geometry, n);
  geometry.setDrawRange(0, 0);
  const uniforms = { window: { value: new THREE.Vector2(0, -1) }, background: { value: new THREE.Color() } };
  if (wide) Object.assign(uniforms, { resolution: { value: new THREE.Vector2(1, 1) }, linewidth: { value: linewidth } });
  const material = new THREE.ShaderMaterial({
    uniforms,
    vertexShader: wide ? wideVertexShader : plainVertexShader,
    fragmentShader,
    vertexColors: true,
    transparent: true,
    depthWrite: false,
  });
  const object = wide ? new THREE.Mesh(geometry, material) : new THREE.LineSegments(geometry, material);
  object.frustumCulled = false;
  object.raycast = () => {}; // never picked: what is drawn depends on the window
  if (wide) trackResolution(object, uniforms);

  return {
    object,
    geometry,
    material,
    // Segment i from (ax, ay, az), sample j0, to (bx, by, bz), sample j1.
    set(i, ax, ay, az, bx, by, bz, j0, j1) {
      for (let v = 0; v < V; v++) {
        const atEnd = wide ? v === 1 || v === 2 : v === 1; // corner.x 1: the end
        const o = 3 * (V * i + v);
        start[o] = ax;
        start[o + 1] = ay;
        start[o + 2] = az;
        if (wide) {
          end[o] = bx;
          end[o + 1] = by;
          end[o + 2] = bz;
        } else if (atEnd) {
          start[o] = bx;
          start[o + 1] = by;
          start[o + 2] = bz;
        }
        samples[2 * (V * i + v)] = atEnd ? j1 : j0;
        samples[2 * (V * i + v) + 1] = atEnd ? j0 : j1;
      }
    },
    // Segment i's colour (linear RGB) where it is newest.
    colour(i, r, g, b) {
      for (let o = 3 * V * i; o < 3 * V * (i + 1); o += 3) {
        colour[o] = r;
        colour[o + 1] = g;
        colour[o + 2] = b;
      }
    },
    // Segment i is never drawn (samples -1, before any window).
    clear(i) {
      samples.fill(-1, 2 * V * i, 2 * V * (i + 1));
    },
    // Segment i's start (which 0) or end (which 1) as the buffer holds it.
    drawn(i, which) {
      const o = 3 * V * i + (!wide && which ? 3 : 0);
      return Array.from((wide && which ? end : start).subarray(o, o + 3));
    },
    // Segments first .. first + count - 1 go to the GPU with the next draw.
    upload(first, count) {
      for (const a of Object.values(attributes)) {
        a.addUpdateRange(first * V * a.itemSize, count * V * a.itemSize);
        a.needsUpdate = true;
      }
    },
    // Segments the shader draws now (their samples inside the window), counted on the CPU copy.
    drawnCount() {
      const [lo, hi] = [uniforms.window.value.x, uniforms.window.value.y];
      let k = 0;
      const count = geometry.drawRange.count / (wide ? 6 : 2);
      for (let i = 0; i < count; i++) {
        const a = samples[2 * V * i];
        const b = samples[2 * V * i + 1];
        if (Math.min(a, b) >= lo && Math.max(a, b) <= hi) k++;
      }
      return k;
    },
    // Draw the first `count` segments, those of samples lo .. hi, fading into `bg` (THREE.Color).
    draw(count, lo, hi, bg) {
      uniforms.window.value.set(lo, hi);
      uniforms.background.value.copy(bg);
      geometry.setDrawRange(0, (wide ? 6 : 2) * count);
    },
  };
}
