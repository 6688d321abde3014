// The 3D toolbar's "Frame" select: the view seen from the lab, from one of the capture's bodies or
// from a skeleton segment (listed after the bodies; scene.setReferenceFrame, scene/reference.js),
// and the view's caption that names it ("Seen from gimbal"; none in the lab's frame). Names are
// file text: options and the caption get them as textContent. Both follow
// store.settings.referenceFrame, which a link or a click in 3D (ui/pick-actions.js) may set.
import { $, el, field } from '../dom.js';
import { isFrameItem } from '../state/model.js';

export function createReferenceFrameSelect({ store, scene, caption = $('#frame-caption') }) {
  if (!scene.available || !scene.setReferenceFrame) return null;
  const select = el('select');
  select.id = 'reference-frame';
  const frameField = field('Frame', select, 'tool-field');
  frameField.title = 'See the 3D view from a body or a skeleton segment: it stays fixed and everything else moves relative to it';
  ($('#glyph') ?? $('#follow')).closest('.tool-field').after(frameField);

  select.addEventListener('change', () => scene.setReferenceFrame(select.value || null));
  store.on('capture', (model) => {
    const lab = el('option', null, 'lab');
    lab.value = '';
    const frames = [...model.items.filter((it) => it.type === 'body'), ...model.items.filter((it) => it.type === 'segment')];
    select.replaceChildren(lab, ...frames.map((b) => Object.assign(el('option', null, b.label), { value: b.id })));
    select.value = '';
    frameField.hidden = frames.length === 0;
  });
  store.on('settings', (s, key) => {
    if (key !== 'referenceFrame') return;
    if (select.value !== (s.referenceFrame || '')) select.value = s.referenceFrame || '';
    const item = s.referenceFrame ? store.model?.items.find((it) => isFrameItem(it) && it.id === s.referenceFrame) : null;
    caption.textContent = item ? `Seen from ${item.label}` : '';
    caption.hidden = !item;
  });
  return { el: frameField };
}
