// The 3D view: QTM's own frame as it is (right-handed, X forward, Y left, Z up, millimetres).
// Composes the drawing surface, the capture's content, names, pointing and framing; it draws on
// demand (playhead, camera or setting changes), and releases a capture's objects when replaced:
// after the new capture's first drawing, so the shader programs they share are never compiled
// again (a second open compiles none).
import { buildContent } from './content.js';
import { createFraming } from './framing.js';
import { createGhost } from './ghost.js';
import { createLabelLayer } from './labels.js';
import { createOriginInset } from './origin-inset.js';
import { disposeMesh, loadMesh, parseMeshLinks } from './mesh.js';
import { createPicker } from './picking.js';
import { createReference } from './reference.js';
import { circleTexture, GLYPHS } from './shapes.js';
import { unavailableScene } from './unavailable.js';
import { createVideoFrames } from './video-frames.js';
import { createView } from './view.js';
import { warmPrograms } from './warm-up.js';
import { onThemeChange } from '../theme.js';

const DEFAULT_SCALE = { step: 100, major: 500 };
// Glyphs and marker dots are drawn this much larger in presentation (the root's class
// 'presenting', ui/present.js), to be seen across a room.
const PRESENT_GLYPH_SCALE = 1.6;
// The controls and notices drawn over the view, which names and grid ticks keep out from.
const OVERLAYS = '.view-tools > :not(.tool-more-menu), .tool-more-menu > *, .scale-badge, .axes-legend, .viewport-note, .reference-note';

// One closure: the composition of the parts and the store and playhead listeners that drive
// them, which share the current capture's content and meshes; each part's work is in its module.
export function createScene(container, { store, playhead, onNotice, comparison = null }) {
  let labels = null;
  let picker = null;
  let namesCamera = null; // the camera as the names' lab positions need it (scene/reference.js)
  let content = null; // the open capture's objects (scene/content.js)
  let inset = null; // the lab's axes in a corner when the origin is out of sight
  const view = createView(container, {
    afterRender() {
      if (content) inset.render(view.renderer, view, content.root);
      labels.update(namesCamera, view.width(), view.height());
      picker.refresh();
    },
  });
  if (!view) {
    onNotice?.('The 3D view needs WebGL2, which this browser does not provide; the plots still work.');
    return unavailableScene();
  }
  inset = createOriginInset();
  labels = createLabelLayer(container, { overlays: () => container.querySelectorAll(OVERLAYS), onResize: () => view.requestRender() });
  const reference = createReference({ store, container }); // before build's capture listener
  namesCamera = reference.projecting(view.camera);
  const dotTexture = circleTexture();
  let meshes = new Map(); // body id -> the attached mesh of the open capture
  let currentIndex = 0;
  // The compared capture's ghosts (scene/ghost.js), when a comparison can be opened.
  const ghost = comparison && createGhost({ scene: view.scene, labels, dotTexture, comparison, store, bounds: () => content?.bounds, nPerMm: () => content?.nPerMm, index: () => currentIndex, viewWidth: view.width, onChange: () => view.requestRender() });
  picker = createPicker(container, view, { store, pickables: () => reference.pickables(ghost?.pickables(content?.pickables(currentIndex) ?? []) ?? content?.pickables(currentIndex) ?? []) });
  const framing = createFraming(view, {
    store,
    followed: (out) => !!store.settings.follow && !!content && content.position(store.settings.follow, currentIndex, out) && reference.toView(out),
    extent: () => content?.extent(store.settings.follow) ?? null,
  });
  const glyphScale = () => (document.documentElement.classList.contains('presenting') ? PRESENT_GLYPH_SCALE : 1);
  const presenting = new MutationObserver(() => {
    content?.setGlyphScale(glyphScale());
    update(currentIndex);
  });
  presenting.observe(document.documentElement, { attributes: true, attributeFilter: ['class'] });

  function releaseMeshes() {
    for (const m of meshes.values()) disposeMesh(m);
    meshes = new Map();
  }

  function clear() {
    picker.clear();
    content?.dispose();
    content = null;
    releaseMeshes();
  }

  function build(model) {
    picker.clear();
    if (store.settings.selected) store.set('selected', ''); // a new capture: nothing picked yet
    const old = content;
    old?.detach();
    releaseMeshes();
    view.resize(); // the layout may have just changed (a capture with or without 3D data)
    content = buildContent(model, { scene: view.scene, labels: labels.scope(), dotTexture, viewWidth: view.width(), overlay: container });
    content.setGlyphScale(glyphScale());
    framing.setFrame(content.frameBox);
    fit();
    currentIndex = playhead.index;
    reference.update(content.root, currentIndex);
    content.update(currentIndex, reference.settings(store.settings));
    view.render(); // the new materials take over the old ones' programs before those are released
    old?.dispose();
    update(playhead.index);
    const links = store.settings.meshLinks;
    if (links?.length) attachLinks(links);
    warmSoon();
  }

  // Once, when the page is next idle after the first capture is drawn (scene/warm-up.js).
  let warm = null; // the warm-up's content, kept for its programs; false while waiting
  function warmSoon() {
    if (warm !== null) return;
    warm = false;
    const idle = window.requestIdleCallback ?? ((f) => setTimeout(f, 500));
    idle(() => {
      warm = warmPrograms(view, { dotTexture });
      view.render(); // in the same task: only this drawing is ever shown
    }, { timeout: 3000 });
  }

  // The compared capture's ghosts at frame i, in the view's frame (a body's, where one is chosen).
  function updateGhost(i) {
    if (!ghost) return;
    ghost.update(i);
    if (ghost.root) reference.update(ghost.root, i);
  }

  // Poses for frame index i.
  function update(i) {
    if (!content) return;
    currentIndex = i;
    reference.update(content.root, i);
    content.update(i, reference.settings(store.settings));
    updateGhost(i);
    framing.follow();
    view.requestRender();
  }

  const bodyId = (nameOrId) => store.model?.items.find((it) => it.type === 'body' && (it.id === nameOrId || it.name === nameOrId || it.label === nameOrId))?.id ?? null;

  // Attaches the mesh in `source` (URL or File) to body `nameOrId`; resolves to the body's id,
  // rejects with an Error that names the mesh or the body.
  async function attachMesh(nameOrId, source) {
    const id = bodyId(nameOrId);
    if (!id) throw new Error(`There is no body named ${nameOrId} in this capture.`);
    const mine = content;
    const item = store.model.items.find((it) => it.id === id);
    const object = await loadMesh(source, undefined, item.color);
    if (content !== mine) {
      disposeMesh(object); // another capture opened meanwhile
      throw new Error('Another capture was opened while the mesh loaded.');
    }
    disposeMesh(meshes.get(id));
    meshes.set(id, object);
    content.bodies.setMesh(id, object);
    view.requestRender();
    return id;
  }

  function attachLinks(links) {
    // A link's mesh for a body this capture does not have is left out without a word.
    for (const { body, url } of parseMeshLinks(links)) {
      if (bodyId(body)) attachMesh(body, url).catch((e) => onNotice?.(e.message));
    }
  }

  const fit = () => framing.setView('home');
  view.canvas.addEventListener('dblclick', fit);

  const offCapture = store.on('capture', build);
  const offSettings = store.on('settings', (s, key) => {
    if (key === 'follow') framing.refollow();
    if (key === 'meshLinks' && content) attachLinks(s.meshLinks ?? []);
    update(currentIndex);
  });
  const offTime = playhead.on('time', (i) => update(i));
  const offTheme = onThemeChange(() => update(currentIndex)); // trails fade into the background
  const offCamera = store.on('camera', (p, from) => {
    if (from !== 'scene') framing.applyPose(p);
  });

  return {
    available: true,
    canvas: view.canvas,
    fit,
    setView: framing.setView,
    setProgression: framing.setProgression,
    requestRender: view.requestRender,
    render: view.render,
    camera: framing.pose,
    // The screen's up direction in world coordinates, [x, y, z].
    cameraUp: framing.up,
    // Where a body's or segment's origin, a marker or a plate's centre of pressure is drawn now,
    // in client pixels ({ x, y }), or null when it is not drawn (untracked, behind the camera, no such item).
    screenPoint: picker.screenPoint,
    get scale() {
      return content?.scale ?? DEFAULT_SCALE;
    },
    glyphs: GLYPHS,
    // Draws body `nameOrId` as `kind` (one of GLYPHS); false when there is no such body or kind.
    setGlyph(nameOrId, kind) {
      const id = bodyId(nameOrId);
      if (!id || !GLYPHS.includes(kind) || !content?.bodies.setGlyph(id, kind)) return false;
      view.requestRender();
      return true;
    },
    attachMesh,
    // The view seen from body or segment `nameOrId`'s frame, or the lab's (null), framed anew;
    // false when there is no such item (scene/reference.js).
    setReferenceFrame(nameOrId) {
      const ok = reference.choose(nameOrId);
      if (ok && content) {
        reference.update(content.root, currentIndex);
        framing.setFrame(...reference.boxes(content.frameBox));
        fit();
      }
      return ok;
    },
    // Where a point [x, y, z] (mm, in the view's frame: the lab's or the reference body's) is drawn.
    projectPoint: (p) => reference.project(view, p),
    get referenceFrame() {
      return reference.item?.name ?? null; // null: the lab
    },
    trailPath: (id) => reference.trailPath(id),
    // What is drawn: programs and draw calls (view.stats), glyphs, marker colours, trail segments.
    stats: () => ({ ...view.stats(), warm: !!warm, originInset: inset.shown, ...(content?.describe() ?? {}) }),
    snapshot: view.snapshot,
    captureStream: view.captureStream,
    // Frames drawn now at width x height for the video export (scene/video-frames.js).
    videoFrames: (width, height) =>
      createVideoFrames(view, reference.labelsInView(labels), {
        width,
        height,
        pose: (i) => content && (reference.update(content.root, i), content.update(i, reference.settings(store.settings)), updateGhost(i), framing.follow()),
        restore: () => update(playhead.index),
      }),
    dispose() {
      offCapture();
      offSettings();
      offTime();
      offTheme();
      offCamera();
      presenting.disconnect();
      ghost?.dispose();
      clear();
      if (warm) warm.dispose();
      dotTexture.dispose();
      inset.dispose();
      view.dispose();
    },
  };
}
