// Where the camera is: framing the data from a named direction, following a body or marker, and
// the camera pose shared through the store (published when the user orbits, applied from a link).
// The camera never looks straight along Z (polar angle kept off 0 and 180 degrees): there the
// azimuth is ill-defined and a wheel zoom or a follow step could swing the view about Z.
import * as THREE from 'three';
import { DEFAULT_BOUNDS } from './content.js';

const MIN_POLAR = 0.02; // rad from straight down or up (about 1.1 degrees)

const VIEWS = {
  home: new THREE.Vector3(-0.6, -1.5, 1.0), // from behind and to the right, above
  top: new THREE.Vector3(-Math.tan(MIN_POLAR * 1.5), 0, 1), // looking down, X forward up the screen
  side: new THREE.Vector3(0, -1, 0.0001), // from the right (-Y): X to the right, Z up
  front: new THREE.Vector3(1, 0, 0.0001), // facing the nose (+X)
};

// Frames the data from `direction`: aims at the centre of its bounds (drawn a little towards the
// floor) and backs off until frameBox, the data and the floor under it, fits the view.
function frameCamera(camera, controls, bounds, frameBox, direction) {
  const center = new THREE.Vector3();
  bounds.getCenter(center);
  const floorCenter = new THREE.Vector3();
  frameBox.getCenter(floorCenter);
  center.lerp(floorCenter, 0.35);
  const size = new THREE.Vector3();
  frameBox.getSize(size);
  const radius = Math.max(size.length() / 2, 250);
  const vfov = (camera.fov * Math.PI) / 180;
  const hfov = 2 * Math.atan(Math.tan(vfov / 2) * camera.aspect);
  const dist = (radius / Math.sin(Math.min(vfov, hfov) / 2)) * 1.18;
  const dir = direction.clone().normalize();
  camera.position.copy(center).addScaledVector(dir, dist);
  camera.near = Math.max(0.5, dist / 500);
  camera.far = dist * 200;
  camera.updateProjectionMatrix();
  controls.target.copy(center);
  controls.minDistance = radius / 40;
  controls.maxDistance = dist * 40;
  controls.update();
}

// view: scene/view.js; followed(out): writes the followed item's position into out, false if none.
export function createFraming(view, { store, followed }) {
  const { camera, controls } = view;
  controls.minPolarAngle = MIN_POLAR;
  controls.maxPolarAngle = Math.PI - MIN_POLAR;
  let bounds = DEFAULT_BOUNDS.clone();
  let frameBox = bounds.clone(); // what the camera frames: the data and the floor under it
  let followPrev = null; // where the followed item was at the last follow(), or null: centre on it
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
      controls.target.copy(target);
      camera.position.copy(target).add(offset);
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
    frameCamera(camera, controls, bounds, frameBox, direction);
    followPrev = null;
    if (store.settings.follow) follow();
    store.setCamera(pose(), 'scene');
    view.requestRender();
  }

  return {
    pose,
    applyPose,
    follow,
    // A new item to follow, or none: the next follow() centres on it.
    refollow() {
      followPrev = null;
      controls.zoomToCursor = !store.settings.follow;
    },
    setBounds(data, framed) {
      bounds = data;
      frameBox = framed;
      followPrev = null;
    },
    setView: (name) => place(VIEWS[name] ?? VIEWS.home),
    // The screen's up direction in world coordinates ([x, y, z], unit length).
    up() {
      camera.updateMatrixWorld();
      const e = camera.matrixWorld.elements;
      return new THREE.Vector3(e[4], e[5], e[6]).normalize().toArray();
    },
  };
}
