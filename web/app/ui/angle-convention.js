// A body's angle plot in another Euler/Cardan convention: a select in the header of the file's
// angles card and of each derived "angles:BODY:SEQ" card. Another sequence shows the derived
// series angles:BODY:SEQ (the C++ analysis) in place of the file's plot; "the file's own" shows
// the file's columns again. The file's own sequence (convention detection) is marked as such.
import { deriveSeries } from '../../lib/index.js';
import { el } from '../dom.js';
import { SEQUENCES } from './derive-form.js';

// The sequence deriveSeries names as the file's own in its label ("gimbal angles, XYZ (the
// file's own), deg", cpp/src/analysis/spec.cpp), or '' where none was found.
export function ownSequence(label) {
  const m = /angles, ([XYZxyz]{3}) \(the file's own\), deg$/.exec(label ?? '');
  return m ? m[1] : '';
}

// The body a card shows: { file, index, seq } for a file's angles group ("b3:angles" of the time
// base, "f1.b3:angles" of file 1 of a measurement; seq '') or a derived "angles:NAME:SEQ" (on the
// file its result came from); null for any other group.
function cardBody(group, model) {
  const own = /^(?:f(\d+)\.)?b(\d+):angles$/.exec(group.id);
  if (own) {
    const file = own[1] === undefined ? model.base : Number(own[1]);
    const index = Number(own[2]);
    return model.files[file]?.capture.bodies?.[index] ? { file, index, seq: '' } : null;
  }
  const spec = group.spec ?? '';
  if (!spec.startsWith('angles:')) return null;
  const k = spec.lastIndexOf(':');
  const seq = spec.slice(k + 1);
  if (k <= 'angles'.length || !SEQUENCES.includes(seq)) return null;
  const file = group.item?.file ?? model.base;
  const index = (model.files[file]?.capture.bodies ?? []).findIndex((b) => b.name === spec.slice('angles:'.length, k));
  return index >= 0 ? { file, index, seq } : null;
}

// attach(group, cardElement): adds the select to the card's header where the card is a body's
// angles; nothing else.
export function createAngleConvention({ store, deriver }) {
  const own = new Map(); // "file:body" -> Promise of the body's own sequence, for the open capture
  let model = null;
  const bodyOf = (m, at) => m.files[at.file].capture.bodies[at.index];

  function ownOf(at) {
    if (store.model !== model) {
      model = store.model;
      own.clear();
    }
    const key = `${at.file}:${at.index}`;
    if (!own.has(key)) {
      const capture = model.files[at.file].capture;
      own.set(key, deriveSeries(capture, `angles:${bodyOf(model, at).name}`).then((r) => ownSequence(r.label), () => ''));
    }
    return own.get(key);
  }

  // Shows `seq` ('' = the file's columns) for the body `at` instead of what the card `from` shows.
  async function show(at, seq, from) {
    const m = store.model;
    const body = bodyOf(m, at);
    const fileId = `${at.file === m.base ? '' : `f${at.file}.`}b${at.index}:angles`; // state/model.js's ids
    if (seq) await deriver.add(`angles:${body.name}:${seq}`);
    else store.setVisible(fileId, true);
    if (from.seq) deriver.remove(`angles:${body.name}:${from.seq}`);
    else store.setVisible(fileId, false);
  }

  function attach(group, card) {
    const m = store.model;
    const at = m && cardBody(group, m);
    if (!at) return;
    const select = el('select', 'angle-convention');
    select.title = 'Euler/Cardan sequence of this plot';
    select.setAttribute('aria-label', `Angle convention of ${bodyOf(m, at).name}`);
    const fileOption = el('option', null, 'as in the file');
    fileOption.value = '';
    select.append(fileOption, ...SEQUENCES.map((s) => {
      const o = el('option', null, s);
      o.value = s;
      return o;
    }));
    select.value = at.seq;
    ownOf(at).then((seq) => {
      if (!seq) return;
      fileOption.textContent = `as in the file (${seq})`;
      const o = [...select.options].find((x) => x.value === seq);
      if (o) o.textContent = `${seq} (the file's own)`;
    });
    select.addEventListener('change', () => {
      const seq = select.value;
      select.disabled = true;
      show(at, seq, at).catch(() => {
        select.value = at.seq; // the notice says why
        select.disabled = false;
      });
    });
    const head = card.querySelector('.plot-head');
    head.insertBefore(select, head.querySelector('.plot-legend'));
  }

  return { attach };
}
