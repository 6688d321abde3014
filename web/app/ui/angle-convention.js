// A body's angle plot in another Euler/Cardan convention: a select in the header of the file's
// angles card and of each derived "angles:BODY:SEQ" card. Another sequence shows the derived
// series angles:BODY:SEQ (the C++ analysis) in place of the file's plot; "the file's own" shows
// the file's columns again. The file's own sequence (convention detection) is marked as such. A
// skeleton segment's card too: its own angles are the viewer's XYZ from the file's quaternions.
import { deriveSeries } from '../../lib/index.js';
import { el } from '../dom.js';
import { isFrameItem } from '../state/model.js';
import { SEQUENCES } from './derive-form.js';

// The sequence deriveSeries names as the file's own in its label ("gimbal angles, XYZ (the
// file's own), deg", cpp/src/analysis/spec.cpp), or '' where none was found.
export function ownSequence(label) {
  const m = /angles, ([XYZxyz]{3}) \(the file's own\), deg$/.exec(label ?? '');
  return m ? m[1] : '';
}

// The body a card shows: { item, seq } (item: the model's body or segment item, of any file of a
// measurement) for its angles group (seq '') or a derived "angles:NAME:SEQ" (the body of the
// file its result came from); null for any other group.
function cardBody(group, model) {
  if (group.quantity === 'angles') return group.item && isFrameItem(group.item) ? { item: group.item, seq: '' } : null;
  const spec = group.spec ?? '';
  if (!spec.startsWith('angles:')) return null;
  const k = spec.lastIndexOf(':');
  const seq = spec.slice(k + 1);
  if (k <= 'angles'.length || !SEQUENCES.includes(seq)) return null;
  const file = group.item?.file ?? model.base;
  const name = spec.slice('angles:'.length, k);
  const item = model.items.find((it) => isFrameItem(it) && it.file === file && it.name === name);
  return item ? { item, seq } : null;
}

// attach(group, cardElement): adds the select to the card's header where the card is a body's
// angles; nothing else.
export function createAngleConvention({ store, deriver }) {
  const own = new Map(); // body item id -> Promise of the body's own sequence, for the open capture
  let model = null;

  function ownOf(item) {
    if (store.model !== model) {
      model = store.model;
      own.clear();
    }
    if (!own.has(item.id)) {
      const capture = model.files[item.file].capture;
      own.set(item.id, deriveSeries(capture, `angles:${item.name}`).then((r) => ownSequence(r.label), () => ''));
    }
    return own.get(item.id);
  }

  // Shows `seq` ('' = the file's columns) for the body `item` instead of what the card `from` shows.
  async function show(item, seq, from) {
    const fileId = item.groups.find((g) => g.quantity === 'angles').id;
    if (seq) await deriver.add(`angles:${item.name}:${seq}`);
    else store.setVisible(fileId, true);
    if (from.seq) deriver.remove(`angles:${item.name}:${from.seq}`);
    else store.setVisible(fileId, false);
  }

  function attach(group, card) {
    const m = store.model;
    const at = m && cardBody(group, m);
    if (!at) return;
    const select = el('select', 'angle-convention');
    select.title = 'Euler/Cardan sequence of this plot';
    select.setAttribute('aria-label', `Angle convention of ${at.item.name}`);
    const segment = at.item.type === 'segment';
    const fileOption = el('option', null, segment ? 'XYZ, from the quaternions' : 'as in the file');
    fileOption.value = '';
    select.append(fileOption, ...SEQUENCES.map((s) => {
      const o = el('option', null, s);
      o.value = s;
      return o;
    }));
    select.value = at.seq;
    if (!segment) {
      ownOf(at.item).then((seq) => {
        if (!seq) return;
        fileOption.textContent = `as in the file (${seq})`;
        const o = [...select.options].find((x) => x.value === seq);
        if (o) o.textContent = `${seq} (the file's own)`;
      });
    }
    select.addEventListener('change', () => {
      const seq = select.value;
      select.disabled = true;
      show(at.item, seq, at).catch(() => {
        select.value = at.seq; // the notice says why
        select.disabled = false;
      });
    });
    const head = card.querySelector('.plot-head');
    head.insertBefore(select, head.querySelector('.plot-legend'));
  }

  return { attach };
}
