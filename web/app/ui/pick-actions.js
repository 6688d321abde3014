// Adding from the 3D view: after each click on a body or marker (scene/picking.js's SCENE_PICKED,
// also on the item already selected, so a popup closed by × or Esc opens again) a small popup
// beside it offers the distance to the item picked before it (distance:P:Q through the deriver,
// as the Add form does) and, for a body, "Use as reference frame" (or back to the lab). It stays
// beside its item as the view moves (follow, orbit, play) and closes when the item leaves the
// view; Esc or its × closes it. Names are file text: set as textContent only.
import { el } from '../dom.js';
import '../styles/reference.css';
import { SCENE_DRAWN, SCENE_PICKED } from '../scene/picking.js';
import { isFrameItem } from '../state/model.js';

const POINT_TYPES = ['body', 'segment', 'marker'];

// container: the 3D view's element; deriver: state/derived.js; scene: scene/index.js.
export function createPickActions(container, { store, scene, deriver }) {
  if (!scene.available) return null;
  const box = el('div', 'pick-actions');
  box.hidden = true;
  box.setAttribute('role', 'dialog');
  const title = el('strong', 'pick-title');
  const close = el('button', 'pick-close', '×');
  close.type = 'button';
  close.title = 'Close';
  close.setAttribute('aria-label', 'Close');
  const actions = el('div', 'pick-buttons');
  box.append(title, close, actions);
  container.appendChild(box);
  let last = null; // the item picked last (model item), for a distance to the next one
  let anchor = null; // the id of the item the popup is beside while it shows

  const hide = () => {
    box.hidden = true;
    anchor = null;
  };
  close.addEventListener('click', hide);
  // On the window while capturing, as ui/keyboard.js listens (it stops Esc from going further).
  window.addEventListener('keydown', (e) => e.key === 'Escape' && !box.hidden && hide(), true);

  // Beside item `anchor` where it is drawn now, inside the view; closed when it is not in view.
  function place() {
    const p = scene.screenPoint(anchor);
    const r = container.getBoundingClientRect();
    if (!p || p.x < r.left || p.x > r.right || p.y < r.top || p.y > r.bottom) return hide();
    const x = p.x - r.left + 14;
    const y = p.y - r.top + 16;
    box.style.left = `${Math.max(4, Math.min(x, r.width - box.offsetWidth - 4))}px`;
    box.style.top = `${Math.max(4, Math.min(y, r.height - box.offsetHeight - 4))}px`;
  }
  container.addEventListener(SCENE_DRAWN, () => anchor && place());

  function button(text, run) {
    const b = el('button', 'btn small', text);
    b.type = 'button';
    b.addEventListener('click', () => {
      hide();
      run();
    });
    actions.append(b);
    return b;
  }

  // Items a SPEC can name: the time base file's bodies, segments and markers (state/derived.js).
  const derivable = (it) => POINT_TYPES.includes(it?.type) && it.file === store.model.base && it.name?.trim();

  function show(item, before) {
    actions.replaceChildren();
    title.textContent = item.label;
    if (before && before.id !== item.id && derivable(before) && derivable(item)) {
      const b = button(`Distance ${before.label} – ${item.label}`, () => deriver.add(`distance:${before.name}:${item.name}`).catch(() => null));
      b.dataset.action = 'distance';
    }
    if (isFrameItem(item) && scene.setReferenceFrame) {
      const isRef = store.settings.referenceFrame === item.id;
      const b = button(isRef ? 'Back to the lab frame' : 'Use as reference frame', () => scene.setReferenceFrame(isRef ? null : item.id));
      b.dataset.action = 'reference';
    }
    if (!actions.children.length) actions.append(el('span', 'pick-hint', 'Click another body or marker for their distance.'));
    box.hidden = false;
    anchor = item.id;
    place();
  }

  store.on('capture', () => {
    last = null;
    hide();
  });
  // Not the store's 'selected' setting: it changes only when another item is picked, and a click
  // on the same item must open its closed popup again.
  container.addEventListener(SCENE_PICKED, (e) => {
    const item = store.model?.items.find((it) => it.id === e.detail.id);
    if (!item) return hide();
    const before = last;
    last = item;
    show(item, before);
  });
  return { el: box };
}
