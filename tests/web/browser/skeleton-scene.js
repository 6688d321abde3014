// The page of tests/web/skeleton.browser.test.js: window.buildScene(t) puts the skeleton file and
// both force files of walk_01 in one 3D view with the viewer's own builders, each file at its
// sample nearest t (s), and returns where the feet and each centre of pressure are on screen.
import '/web/app/styles.css';

window.buildScene = async (t) => {
  const { parseCapture } = await import('/web/lib/index.js');
  const { createView } = await import('/web/app/scene/view.js');
  const { createLabelLayer } = await import('/web/app/scene/labels.js');
  const { circleTexture } = await import('/web/app/scene/shapes.js');
  const { buildContent } = await import('/web/app/scene/content.js');
  const { createForcePlates } = await import('/web/app/scene/forceplates.js');
  const { buildModel } = await import('/web/app/state/model.js');
  const { kindItems } = await import('/web/app/state/model-kinds.js');
  const { preparePlateLoads } = await import('/web/app/state/plate-load.js');
  const THREE = await import('three');
  // As openModel does: the C++ measures each force plate's loads before the scene is built.
  const load = async (n) => {
    const capture = await parseCapture(new Uint8Array(await (await fetch(`/tests/data/measurement/${n}`)).arrayBuffer()));
    await preparePlateLoads([capture]);
    return capture;
  };
  const nearest = (times, s) => times.reduce((best, v, k) => (Math.abs(v - s) < Math.abs(times[best] - s) ? k : best), 0);

  document.body.innerHTML = '<section class="viewport" style="position:relative;width:1100px;height:760px"></section>';
  const container = document.querySelector('.viewport');
  let labels = null;
  const view = createView(container, { afterRender: () => labels?.update(view.camera, view.width(), view.height()) });
  labels = createLabelLayer(container);
  const skel = await load('walk_01_s_Walker.tsv');
  const skelModel = buildModel(skel, { name: 'walk_01_s_Walker.tsv' });
  const settings = { trailSeconds: 0.6, labels: true, follow: '' };
  const content = buildContent(skelModel, { scene: view.scene, labels, dotTexture: circleTexture(), viewWidth: 1100, overlay: container });
  const i = nearest(skel.time, t);
  content.update(i, settings);
  const plates = [];
  for (const [k, name] of [[1, 'walk_01_f_1.tsv'], [2, 'walk_01_f_2.tsv']]) {
    const capture = await load(name);
    const labeller = (n) => n;
    const { items } = kindItems(capture, { fileIndex: k, item: (o) => o, label: labeller });
    const built = createForcePlates({ items, capture, root: view.scene, labels, disposables: [], overlay: k === 1 ? container : null, nPerMm: 1 });
    built.update(nearest(capture.time, t), settings);
    plates.push({ built, id: items[0].id });
  }
  view.camera.position.set(-1700, -3000, 1500);
  view.controls.target.set(550, 0, 600);
  view.controls.update();
  view.render();
  const rect = view.canvas.getBoundingClientRect();
  const toScreen = (v) => {
    const p = v.clone().project(view.camera);
    return { x: rect.left + ((p.x + 1) / 2) * rect.width, y: rect.top + ((1 - p.y) / 2) * rect.height };
  };
  // content.position(id, i, out); a plate part's position(id, out) is at the sample it was updated to.
  const at = (part, id) => {
    const v = new THREE.Vector3();
    return (part === content ? part.position(id, i, v) : part.position(id, v)) ? toScreen(v) : null;
  };
  const seg = (name) => `s${skel.segments.findIndex((s) => s.name === name)}`;
  return {
    leftFoot: at(content, seg('LeftFoot')),
    leftToe: at(content, seg('LeftToeBase')),
    rightFoot: at(content, seg('RightFoot')),
    rightToe: at(content, seg('RightToeBase')),
    cops: plates.map((p) => ({ id: p.id, at: at(p.built, p.id) })),
  };
};
document.body.dataset.state = 'ready';
