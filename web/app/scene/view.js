// The 3D view's drawing surface: WebGL renderer, lights, the camera with orbit controls, sizing to
// the container, drawing on demand, and pictures and video of it. Null when WebGL is unavailable.
import * as THREE from 'three';
import { OrbitControls } from 'three/examples/jsm/controls/OrbitControls.js';
import { SCENE, onThemeChange } from '../theme.js';
import { canvasPng } from '../dom.js';

const MAX_PIXEL_RATIO = 2;

// The view as PNG at `scale` times the screen's pixels (names are HTML and not included).
async function snapshot(renderer, render, scale) {
  const base = renderer.getPixelRatio();
  const { x: w, y: h } = renderer.getSize(new THREE.Vector2());
  try {
    if (scale !== 1) {
      renderer.setPixelRatio((window.devicePixelRatio || 1) * scale);
      renderer.setSize(w, h, false);
    }
    render();
    return await canvasPng(renderer.domElement);
  } finally {
    if (scale !== 1) {
      renderer.setPixelRatio(base);
      renderer.setSize(w, h, false);
      render();
    }
  }
}

// A video stream of the canvas at `fps`, or null where the browser has none. The canvas only
// makes frames when drawn, so it is redrawn every 1/fps s until the stream's tracks stop.
function captureStream(canvas, render, fps) {
  if (!canvas.captureStream) return null;
  const stream = canvas.captureStream(fps);
  const redraw = setInterval(() => {
    if (stream.getTracks().every((t) => t.readyState === 'ended')) clearInterval(redraw);
    else render();
  }, 1000 / fps);
  return stream;
}

// Whether WebGL here is drawn by a software rasteriser (SwiftShader, llvmpipe: no usable GPU).
// There each of multisampling's four samples costs its share: GPU-process CPU a frame with and
// without it, medians of 3 alternated pages, 61.6 and 55.0 ms (demo), 95.3 and 69.8 (50 bodies,
// 10 s trails), 82.6 and 65.0 (200 markers, 10 s trails). So the view is drawn without it there
// (edges a little jagged), and with it on a GPU, where it costs next to nothing.
// The probe is a context of its own, about 7 ms here after the page's first (which starts the GPU
// process, about 0.4 s, and is then this one); three.js needs WebGL 2, as the probe does.
function softwareRasteriser() {
  try {
    const gl = document.createElement('canvas').getContext('webgl2');
    if (!gl) return false;
    const info = gl.getExtension('WEBGL_debug_renderer_info');
    const name = String(gl.getParameter(info ? info.UNMASKED_RENDERER_WEBGL : gl.RENDERER));
    gl.getExtension('WEBGL_lose_context')?.loseContext();
    return /swiftshader|llvmpipe|softpipe|software/i.test(name);
  } catch {
    return false;
  }
}

// One closure: the renderer, camera, controls and the draw-on-demand flag are shared by every
// method here (resize, render, snapshot, stream); the pure helpers are above.
export function createView(container, { afterRender }) {
  let renderer;
  try {
    renderer = new THREE.WebGLRenderer({ antialias: !softwareRasteriser(), preserveDrawingBuffer: true, powerPreference: 'high-performance' });
  } catch {
    return null;
  }
  const width = () => Math.max(1, container.clientWidth);
  const height = () => Math.max(1, container.clientHeight);
  const canvas = renderer.domElement;
  renderer.setPixelRatio(Math.min(window.devicePixelRatio || 1, MAX_PIXEL_RATIO));
  renderer.setSize(width(), height(), false);
  renderer.setClearColor(SCENE.background, 1);
  canvas.className = 'scene-canvas';
  canvas.setAttribute('aria-label', '3D view of the capture');
  container.prepend(canvas);

  const scene = new THREE.Scene();
  scene.add(new THREE.HemisphereLight(0xdde6f0, 0x1a2230, 2.2));
  const sun = new THREE.DirectionalLight(0xffffff, 1.6);
  sun.position.set(-0.5, -0.8, 1.5);
  scene.add(sun);

  const camera = new THREE.PerspectiveCamera(40, width() / height(), 1, 1e6);
  camera.up.set(0, 0, 1); // QTM: Z up
  camera.position.set(-3000, -3000, 2500);

  const controls = new OrbitControls(camera, canvas);
  controls.enableDamping = false;
  controls.screenSpacePanning = true;
  controls.zoomToCursor = true;

  function render() {
    renderer.render(scene, camera);
    afterRender();
  }
  let pending = 0;
  function requestRender() {
    if (pending) return;
    pending = requestAnimationFrame(() => {
      pending = 0;
      render();
    });
  }
  controls.addEventListener('change', requestRender);
  const offTheme = onThemeChange(() => {
    renderer.setClearColor(SCENE.background, 1);
    requestRender();
  });

  // The toolbar floats over the top of the view: shift the picture's centre down by half its
  // height (a view offset into a taller virtual frame), so framed data is not hidden under it.
  const toolbar = container.querySelector('.view-tools');
  function resize() {
    const w = width();
    const h = height();
    const pad = toolbar ? Math.min(h * 0.25, toolbar.offsetTop + toolbar.offsetHeight) : 0;
    renderer.setSize(w, h, false);
    camera.aspect = w / (h + pad);
    camera.setViewOffset(w, h + pad, 0, 0, w, h);
    camera.updateProjectionMatrix();
  }
  const observer = new ResizeObserver(() => {
    resize();
    render(); // at once: a resize clears the drawing buffer
    // And once more next frame: the names' layer (scene/labels.js) measures the controls it keeps
    // out from again after its own resize callback, which may run after this one.
    requestRender();
  });
  observer.observe(container);
  if (toolbar) observer.observe(toolbar); // it wraps, or changes in presentation: the offset follows

  function dispose() {
    observer.disconnect();
    offTheme();
    controls.dispose();
    renderer.dispose();
  }

  return {
    renderer, // for scene/video-frames.js
    scene,
    camera,
    controls,
    canvas,
    width,
    height,
    render,
    requestRender,
    resize,
    dispose,
    snapshot: (scale = 1) => snapshot(renderer, render, scale),
    // Shader programs alive (and their ids, which grow with each program made), draw calls and
    // triangles of the last render, antialiasing.
    stats: () => ({
      programs: renderer.info.programs?.length ?? 0,
      programIds: renderer.info.programs?.map((p) => p.id) ?? [],
      calls: renderer.info.render.calls,
      triangles: renderer.info.render.triangles,
      antialias: renderer.getContextAttributes()?.antialias ?? null,
    }),
    captureStream: (fps) => captureStream(canvas, render, fps),
  };
}
