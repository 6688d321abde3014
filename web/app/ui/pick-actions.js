// Adding from the 3D view: after a click on a body or marker (store.settings.selected, set by
// scene/picking.js) a small popup beside it offers the distance to the item picked before it
// (distance:P:Q through the deriver, as the Add form does) and, for a body, "Use as reference
// frame" (or back to the lab). Names are file text: set as textContent only.
import { el } from '../dom.js';
import '../styles/reference.css';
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

  const hide = () => (box.hidden = true);
  close.addEventListener('click', hide);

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
    const p = scene.screenPoint(item.id);
    const r = container.getBoundingClientRect();
    box.hidden = false;
    const x = p ? p.x - r.left + 14 : 12;
    const y = p ? p.y - r.top + 16 : 12;
    box.style.left = `${Math.max(4, Math.min(x, r.width - box.offsetWidth - 4))}px`;
    box.style.top = `${Math.max(4, Math.min(y, r.height - box.offsetHeight - 4))}px`;
  }

  store.on('capture', () => {
    last = null;
    hide();
  });
  store.on('settings', (s, key) => {
    if (key !== 'selected') return;
    const item = s.selected ? store.model?.items.find((it) => it.id === s.selected) : null;
    if (!item) return hide();
    const before = last;
    last = item;
    show(item, before);
  });
  return { el: box };
}
