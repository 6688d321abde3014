// Where the camera is: framing what moves from a named direction, following a body or marker (at a
// distance from its size and how far it moves), and the camera pose shared through the store
// (published when the user orbits, applied from a link).
// The camera never looks straight along Z (polar angle kept off 0 and 180 degrees): there the
// azimuth is ill-defined and a wheel zoom or a follow step could swing the view about Z.
import * as THREE from 'three';
import { DEFAULT_BOUNDS } from './content.js';

const MIN_POLAR = 0.02; // rad from straight down or up (about 1.1 degrees)
const MIN_RADIUS = 150; // mm: the least framed, a still marker or a small glyph
const FIT_MARGIN = 1.08; // Fit leaves this much room about what it frames
// Follow frames a sphere about the item: its glyph's size times this, or this share of how far
// it moves (capped: following, the camera moves with it), whichever is larger.
const FOLLOW_GLYPHS = 1.2;
const FOLLOW_MOTION = 0.5;
const FOLLOW_MOTION_MAX = 1500; // mm

const VIEWS = {
  home: new THREE.Vector3(-0.6, -1.5, 1.0), // from behind and to the right, above
  top: new THREE.Vector3(-Math.tan(MIN_POLAR * 1.5), 0, 1), // looking down, X forward up the screen
  side: new THREE.Vector3(0, -1, 0.0001), // from the right (-Y): X to the right, Z up
  front: new THREE.Vector3(1, 0, 0.0001), // facing the nose (+X)
};

// Side and Front see the sagittal and frontal planes whichever way the subject walks: Side from
// the subject's right (progression x up: (y, -x)), the walk going left to right on the screen;
// Front facing the subject. Without a progression, the lab's +X is forward.
function viewDirection(name, progression) {
  if (!progression || (name !== 'side' && name !== 'front')) return VIEWS[name] ?? VIEWS.home;
  const { x, y } = progression;
  return name === 'front' ? new THREE.Vector3(x, y, 0.0001) : new THREE.Vector3(y, -x, 0.0001);
}

// How far from its centre the camera sees a sphere of `radius` (mm) whole, with a margin.
function fitDistance(camera, radius) {
  const vfov = (camera.fov * Math.PI) / 180;
  const hfov = 2 * Math.atan(Math.tan(vfov / 2) * camera.aspect);
  return (Math.max(radius, MIN_RADIUS) / Math.sin(Math.min(vfov, hfov) / 2)) * 1.18;
}

// The camera `dist` from `center` along `dir` (unit), aimed at it, with the zoom limits to match.
function aim(camera, controls, center, dir, dist) {
  camera.position.copy(center).addScaledVector(dir, dist);
  camera.near = Math.max(0.5, dist / 500);
  camera.far = dist * 200;
  camera.updateProjectionMatrix();
  controls.target.copy(center);
  controls.minDistance = Math.min(controls.minDistance, dist / 40);
  controls.maxDistance = Math.max(controls.maxDistance, dist * 40);
  controls.update();
}

// How far from `center` along `dir` (unit, towards the camera) the camera sees every corner of
// `box` inside its view, with a margin: the box as seen from there, not its bounding sphere (which
// left the data a third smaller than the view).
export function boxDistance(camera, box, center, dir) {
  const tanV = Math.tan((camera.fov * Math.PI) / 360);
  const tanH = tanV * camera.aspect;
  const right = new THREE.Vector3().crossVectors(camera.up, dir).normalize();
  const up = new THREE.Vector3().crossVectors(dir, right);
  const q = new THREE.Vector3();
  let dist = 0;
  for (let k = 0; k < 8; k++) {
    q.set(k & 1 ? box.max.x : box.min.x, k & 2 ? box.max.y : box.min.y, k & 4 ? box.max.z : box.min.z).sub(center);
    const towards = q.dot(dir); // how much nearer the camera than the centre
    dist = Math.max(dist, Math.abs(q.dot(right)) / tanH + towards, Math.abs(q.dot(up)) / tanV + towards);
  }
  return dist * FIT_MARGIN;
}

// Frames frameBox (what moves) from `direction`: aims at its centre and backs off until it fits.
function frameCamera(camera, controls, frameBox, direction) {
  const center = frameBox.getCenter(new THREE.Vector3());
  const dir = direction.clone().normalize();
  const dist = Math.max(boxDistance(camera, frameBox, center, dir), fitDistance(camera, MIN_RADIUS));
  controls.minDistance = dist / 80;
  controls.maxDistance = dist * 40;
  aim(camera, controls, center, dir, dist);
}

// Follow's distance for an item of extent { size, radius } (content.js extent).
export function followRadius({ size, radius }) {
  return Math.max(FOLLOW_GLYPHS * size, FOLLOW_MOTION * Math.min(radius, FOLLOW_MOTION_MAX), MIN_RADIUS);
}

// view: scene/view.js; followed(out): writes the followed item's position into out, false if none;
// extent(): the followed item's { size, radius } (content.js extent), or null.
export function createFraming(view, { store, followed, extent }) {
  const { camera, controls } = view;
  controls.minPolarAngle = MIN_POLAR;
  controls.maxPolarAngle = Math.PI - MIN_POLAR;
  let frameBox = DEFAULT_BOUNDS.clone(); // what the camera frames: what moves
  let followPrev = null; // where the followed item was at the last follow(), or null: centre on it
  let progression = null; // the subject's direction of walking ({ x, y }), or null: +X
  let zoom = false; // the next follow() that centres also sets the distance (followRadius)
  const target = new THREE.Vector3();

  let applyingPose = false;
  const pose = () => ({ position: camera.position.toArray(), target: controls.target.toArray() });
  controls.addEventListener('change', () => {
    if (!applyingPose) store.setCamera(pose(), 'scene');
  });

  function applyPose(p) {
    if (!p?.position || !p?.target) return;
    applyingPose = true;
    camera.position.fromArray(p.position);
    controls.target.fromArray(p.target);
    const dist = camera.position.distanceTo(controls.target);
    camera.near = Math.max(0.5, dist / 500);
    camera.far = Math.max(camera.far, dist * 200);
    controls.maxDistance = Math.max(controls.maxDistance, dist * 2);
    camera.updateProjectionMatrix();
    controls.update();
    applyingPose = false;
    followPrev = null;
    zoom = false; // the link's distance is kept
    view.requestRender();
  }

  // Keeps the followed item at the orbit target: the camera moves with it, its direction kept.
  // While following, the wheel zooms towards the target, not the pointer: a zoom to the pointer
  // moves the camera sideways, and re-aiming at the item would then turn the view.
  function follow() {
    controls.zoomToCursor = !store.settings.follow;
    if (!followed(target)) return;
    if (!followPrev) {
      followPrev = target.clone();
      const offset = camera.position.clone().sub(controls.target);
      const e = zoom && extent();
      zoom = false;
      if (e) aim(camera, controls, target, offset.normalize(), fitDistance(camera, followRadius(e)));
      else {
        controls.target.copy(target);
        camera.position.copy(target).add(offset);
      }
    } else {
      camera.position.x += target.x - followPrev.x;
      camera.position.y += target.y - followPrev.y;
      camera.position.z += target.z - followPrev.z;
      controls.target.copy(target);
      followPrev.copy(target);
    }
    controls.update();
  }

  function place(direction) {
    frameCamera(camera, controls, frameBox, direction);
    followPrev = null;
    zoom = true;
    if (store.settings.follow) follow();
    store.setCamera(pose(), 'scene');
    view.requestRender();
  }

  return {
    pose,
    applyPose,
    follow,
    // A new item to follow, or none: the next follow() centres on it and zooms to it.
    refollow() {
      followPrev = null;
      zoom = true;
      controls.zoomToCursor = !store.settings.follow;
    },
    // What Fit frames (a THREE.Box3, mm, in the view's frame).
    setFrame(framed) {
      frameBox = framed;
      followPrev = null;
    },
    setView: (name) => place(viewDirection(name, progression)),
    // The subject's direction of progression ({ x, y }: a horizontal unit vector in the lab, as
    // detectEvents finds it from the markers), or null for +X: Side and Front follow it.
    setProgression(p) {
      progression = p && Number.isFinite(p.x) && Number.isFinite(p.y) && Math.hypot(p.x, p.y) > 0.5 ? { x: p.x, y: p.y } : null;
    },
    // The screen's up direction in world coordinates ([x, y, z], unit length).
    up() {
      camera.updateMatrixWorld();
      const e = camera.matrixWorld.elements;
      return new THREE.Vector3(e[4], e[5], e[6]).normalize().toArray();
    },
  };
}
