// Axis triads as lines a few pixels wide, every body's in one draw call: the triads of a swarm.
// A software rasteriser pays per triangle: 50 bodies' 3D arrow triads (84 triangles each) cost
// the same drawn as one instanced mesh or as 50 meshes; these lines are two triangles an axis
// (GPU-process CPU, 50 bodies, 10 s trails, medians of 8 alternations in one page: 92.7 ms a
// frame with the arrows, 80.8 with these lines).
//
// Use: set(n, matrix, length, alpha) for triad n (a THREE.Matrix4 pose, `length` mm, alpha 0:
// not drawn), then done() once a frame.
import * as THREE from 'three';
import { AXIS, ink, onThemeChange } from '../theme.js';
import { trackResolution, wideQuads, widenGLSL } from './trail-lines.js';

const vertexShader = /* glsl */ `
attribute vec3 segmentEnd;
attribute vec4 rgba;
varying vec4 vColor;
${widenGLSL}

void main() {
  vColor = rgba;
  if (rgba.a == 0.0) { gl_Position = vec4(2.0, 2.0, 2.0, 1.0); return; } // outside the clip volume
  gl_Position = widened(modelViewMatrix * vec4(position, 1.0), modelViewMatrix * vec4(segmentEnd, 1.0));
}
`;

const fragmentShader = /* glsl */ `
varying vec4 vColor;

void main() {
  gl_FragColor = vColor;
  #include <tonemapping_fragment>
  #include <colorspace_fragment>
}
`;

// `count` triads, `linewidth` CSS pixels wide. Returns { object, set, drawn, done, dispose }.
export function createAxisLines(count, linewidth) {
  const segments = 3 * Math.max(1, count);
  const start = new Float32Array(segments * 12);
  const end = new Float32Array(segments * 12);
  const rgba = new Float32Array(segments * 16);
  const geometry = new THREE.BufferGeometry();
  const attributes = {
    position: new THREE.BufferAttribute(start, 3),
    segmentEnd: new THREE.BufferAttribute(end, 3),
    rgba: new THREE.BufferAttribute(rgba, 4),
  };
  for (const [name, a] of Object.entries(attributes)) geometry.setAttribute(name, a.setUsage(THREE.DynamicDrawUsage));
  wideQuads(geometry, segments);
  const colours = [AXIS.x, AXIS.y, AXIS.z].map(() => new THREE.Color()); // linear, as vertex colours are
  const paint = () => [AXIS.x, AXIS.y, AXIS.z].forEach((c, k) => colours[k].set(ink(c)));
  paint();
  const offTheme = onThemeChange(paint); // the next set() writes them
  const uniforms = { resolution: { value: new THREE.Vector2(1, 1) }, linewidth: { value: linewidth } };
  const material = new THREE.ShaderMaterial({ uniforms, vertexShader, fragmentShader, transparent: true });
  const object = new THREE.Mesh(geometry, material);
  object.frustumCulled = false;
  object.raycast = () => {}; // bodies are picked by their poses (scene/picking.js)
  trackResolution(object, uniforms);

  return {
    object,
    // Triad n at `matrix` (its columns the axes), `length` mm long; alpha 0 hides it.
    set(n, matrix, length, alpha) {
      const e = matrix.elements;
      for (let axis = 0; axis < 3; axis++) {
        const s = 3 * n + axis;
        const c = colours[axis];
        for (let v = 0; v < 4; v++) {
          const o = 3 * (4 * s + v);
          start[o] = e[12];
          start[o + 1] = e[13];
          start[o + 2] = e[14];
          end[o] = e[12] + length * e[4 * axis];
          end[o + 1] = e[13] + length * e[4 * axis + 1];
          end[o + 2] = e[14] + length * e[4 * axis + 2];
          const q = 4 * (4 * s + v);
          rgba[q] = c.r;
          rgba[q + 1] = c.g;
          rgba[q + 2] = c.b;
          rgba[q + 3] = alpha;
        }
      }
    },
    // Triads drawn (alpha above 0), counted on the CPU copy.
    drawn() {
      let k = 0;
      for (let t = 0; t < count; t++) if (rgba[4 * 4 * 3 * t + 3] > 0) k++;
      return k;
    },
    // The triads set this frame go to the GPU with the next draw.
    done() {
      for (const a of Object.values(attributes)) a.needsUpdate = true;
    },
    dispose() {
      offTheme();
      geometry.dispose();
      material.dispose();
    },
  };
}
