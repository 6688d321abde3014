// The Info tab's "Files" section for a measurement of several files: one row per open file (name,
// kind, rate, frames, time span), the time base marked, then the open's notices. Placed after
// the Capture section that ui/info.js writes (its 'capture' listener runs first); where a C3D and
// its TSVs are open together, ui/info-c3d.js's section after it.
import { el } from '../dom.js';
import { fixed } from '../format.js';
import { c3dSection } from './info-c3d.js';

function filesTable(model) {
  const t = el('table', 'info-table info-files');
  const head = el('tr');
  for (const h of ['File', 'Kind', 'Rate', 'Frames', 'Time']) head.append(el('th', null, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  for (const f of model.files) {
    const tr = el('tr');
    tr.dataset.file = String(f.index);
    const name = el('td', null, f.name);
    if (f.index === model.base) name.append(el('span', 'info-note', ' (time base)'));
    const n = f.time.length;
    const span = n ? `${fixed(f.time[0], 3)} – ${fixed(f.time[n - 1], 3)} s` : '—';
    const rate = Number.isFinite(f.frequency) ? `${f.frequency} Hz` : '—';
    tr.append(name, el('td', null, f.kind), el('td', null, rate), el('td', null, String(f.frames)), el('td', null, span));
    body.append(tr);
  }
  t.append(thead, body);
  return t;
}

export function createInfoFiles(container, { store }) {
  store.on('capture', (model) => {
    if (model.files.length < 2 && !model.notices.length) return;
    const s = el('section', 'info-section');
    s.dataset.section = 'files';
    s.append(el('h3', null, `Files (${model.files.length})`), filesTable(model));
    for (const n of model.notices) s.append(el('p', 'info-note', n.message));
    const first = container.querySelector('.info-section');
    if (first) first.after(s);
    else container.append(s);
    const c3d = c3dSection(model);
    if (c3d) s.after(c3d);
  });
}
