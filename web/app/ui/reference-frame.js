// The 3D toolbar's "Frame" select: the view seen from the lab, from one of the capture's bodies or
// from a skeleton segment (listed after the bodies; scene.setReferenceFrame, scene/reference.js).
// Names are file text: options get them as textContent. Follows store.settings.referenceFrame, which a link may set.
import { $, el, field } from '../dom.js';

export function createReferenceFrameSelect({ store, scene }) {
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
    if (key === 'referenceFrame' && select.value !== (s.referenceFrame || '')) select.value = s.referenceFrame || '';
  });
  return { el: frameField };
}
