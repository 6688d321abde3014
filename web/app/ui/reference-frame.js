// The 3D toolbar's "Frame" select: the view seen from the lab, from one of the capture's bodies or
// from a skeleton segment (listed after the bodies; scene.setReferenceFrame, scene/reference.js).
// Names are file text: options get them as textContent. Follows store.settings.referenceFrame, which a link may set.
import { $, el } from '../dom.js';

export function createReferenceFrameSelect({ store, scene }) {
  if (!scene.available || !scene.setReferenceFrame) return null;
  const field = el('label', 'tool-field');
  field.title = 'See the 3D view from a body or a skeleton segment: it stays fixed and everything else moves relative to it';
  const select = el('select');
  select.id = 'reference-frame';
  field.append(el('span', null, 'Frame'), select);
  ($('#glyph') ?? $('#follow')).closest('.tool-field').after(field);

  select.addEventListener('change', () => scene.setReferenceFrame(select.value || null));
  store.on('capture', (model) => {
    const lab = el('option', null, 'lab');
    lab.value = '';
    const frames = [...model.items.filter((it) => it.type === 'body'), ...model.items.filter((it) => it.type === 'segment')];
    select.replaceChildren(lab, ...frames.map((b) => Object.assign(el('option', null, b.label), { value: b.id })));
    select.value = '';
    field.hidden = frames.length === 0;
  });
  store.on('settings', (s, key) => {
    if (key === 'referenceFrame' && select.value !== (s.referenceFrame || '')) select.value = s.referenceFrame || '';
  });
  return { el: field };
}
