// The Info tab's "C3D and TSV" section: where a C3D's parts and the TSV exports of the same trial,
// opened together, disagree (frames, rates, time spans, event times, units; web/lib c3dAgreement),
// one table per pair that differs, then the pairs that agree. Placed by ui/info-files.js after
// its Files section; absent when no C3D part has a TSV twin.
import { c3dAgreement } from '../../lib/index.js';
import { el } from '../dom.js';

const both = (p) => `${p.c3d} and ${p.tsv}`;

export function c3dSection(model) {
  const pairs = c3dAgreement(model.files);
  if (!pairs.length) return null;
  const s = el('section', 'info-section');
  s.dataset.section = 'c3d-tsv';
  const differ = pairs.filter((p) => p.rows.length);
  s.append(el('h3', null, `C3D and TSV (${differ.length ? `${differ.length} of ${pairs.length} differ` : 'agree'})`));
  for (const p of differ) {
    s.append(el('p', 'info-note', `${both(p)}:`));
    const t = el('table', 'info-table info-c3d');
    t.dataset.pair = p.c3d;
    const head = el('tr');
    for (const h of ['', 'C3D', 'TSV']) head.append(el('th', null, h));
    const thead = el('thead');
    thead.append(head);
    const body = el('tbody');
    for (const r of p.rows) {
      const tr = el('tr');
      tr.append(el('td', null, r.what), el('td', null, r.c3d), el('td', null, r.tsv));
      body.append(tr);
    }
    t.append(thead, body);
    s.append(t);
  }
  const agree = pairs.filter((p) => !p.rows.length);
  if (agree.length) {
    s.append(el('p', 'info-ok', `The same frames, rate, time span, events and units: ${agree.map(both).join('; ')}.`));
  }
  return s;
}
