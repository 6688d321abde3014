// The lab's axes in a corner of the view when its origin is out of sight: Fit frames what moves,
// not the origin, so the triad drawn there (scene/grid.js buildAxes) can be off screen; this one,
// turned as the lab is seen, stays in the view, clear of the bodies, above the axes legend.
import * as THREE from 'three';
import { AXIS, inked } from '../theme.js';
import { triad } from './shapes.js';

const SIZE_PX = 96; // the inset's side, CSS pixels
const MARGIN_PX = { right: 12, bottom: 52 }; // from the view's corner: above .axes-legend
const IN_VIEW = 0.95; // the origin counts as in sight inside this share of the view (NDC)

export function createOriginInset() {
  const disposables = [];
  const scene = new THREE.Scene();
  const mats = [AXIS.x, AXIS.y, AXIS.z].map((c) => inked(new THREE.MeshBasicMaterial(), c));
  disposables.push(...mats);
  const axes = triad(1, 0.035, mats, disposables);
  axes.matrixAutoUpdate = false;
  scene.add(axes);
  const camera = new THREE.OrthographicCamera(-1.25, 1.25, 1.25, -1.25, 0.1, 10);
  const origin = new THREE.Vector3();
  const rotation = new THREE.Matrix4();
  let shown = false;

  return {
    // Whether the inset was drawn by the last render().
    get shown() {
      return shown;
    },
    // After the view's own drawing: the inset, when the lab's origin (where `root`, the content's
    // group, puts it) is behind `view`'s camera or outside its view.
    render(renderer, view, root) {
      const main = view.camera;
      origin.setFromMatrixPosition(root.matrixWorld).project(main);
      shown = root.visible && !(origin.z > -1 && origin.z < 1 && Math.abs(origin.x) < IN_VIEW && Math.abs(origin.y) < IN_VIEW);
      if (!shown) return;
      axes.matrix.copy(rotation.extractRotation(root.matrixWorld));
      axes.matrixWorldNeedsUpdate = true;
      camera.quaternion.copy(main.quaternion);
      camera.position.set(0, 0, 3).applyQuaternion(main.quaternion);
      camera.updateMatrixWorld();
      const x = view.width() - SIZE_PX - MARGIN_PX.right;
      const { autoClear } = renderer;
      renderer.autoClear = false;
      renderer.info.autoReset = false; // the view's draw calls and these together
      renderer.clearDepth();
      renderer.setScissorTest(true);
      renderer.setViewport(x, MARGIN_PX.bottom, SIZE_PX, SIZE_PX); // from the bottom left, CSS px
      renderer.setScissor(x, MARGIN_PX.bottom, SIZE_PX, SIZE_PX);
      renderer.render(scene, camera);
      renderer.setScissorTest(false);
      renderer.setViewport(0, 0, view.width(), view.height());
      renderer.autoClear = autoClear;
      renderer.info.autoReset = true;
    },
    dispose() {
      for (const d of disposables) d.dispose();
    },
  };
}
