// A body's angle plot in another Euler/Cardan convention: a select in the header of the file's
// angles card and of each derived "angles:BODY:SEQ" card. Another sequence shows the derived
// series angles:BODY:SEQ (the C++ analysis) in place of the file's plot; "the file's own" shows
// the file's columns again. The file's own sequence (convention detection) is marked as such. A
// skeleton segment's card too: its own angles are the viewer's XYZ from the file's quaternions.
import { specGrammar } from '../../lib/index.js';
import { el } from '../dom.js';
import { isFrameItem } from '../state/model.js';

// The body a card shows: { item, seq } (item: the model's body or segment item, of any file of a
// measurement) for its angles group (seq '') or a derived angles result in a sequence asked for
// (the body of the file its result came from: the result says its kind, item and sequence); null
// for any other group.
function cardBody(group, model) {
  if (group.quantity === 'angles') return group.item && isFrameItem(group.item) ? { item: group.item, seq: '' } : null;
  const r = group.result;
  if (r?.kind !== 'angles' || r.sequenceSource !== 'given') return null;
  const file = r.file ?? model.base;
  const name = r.items[0].name;
  const item = model.items.find((it) => isFrameItem(it) && it.file === file && it.name === name);
  return item ? { item, seq: r.sequence } : null;
}

// attach(group, cardElement): adds the select to the card's header where the card is a body's
// angles; nothing else.
export function createAngleConvention({ store, deriver }) {
  let grammar = null;
  const ready = specGrammar().then((g) => (grammar = g));
  const angles = (item, seq) => grammar.format({ kind: 'angles', items: [item.name], options: { sequence: seq } });

  // The body's own sequence: angles:BODY's (the deriver's result, computed once per capture) where
  // the C++ found it in the file's columns, else ''.
  const ownOf = (item) => deriver.result(angles(item, '')).then((r) => (r.sequenceSource === 'file' ? r.sequence : ''), () => '');

  // Shows `seq` ('' = the file's columns) for the body `item` instead of what the card `from` shows.
  async function show(item, seq, from) {
    const fileId = item.groups.find((g) => g.quantity === 'angles').id;
    if (seq) await deriver.add(angles(item, seq));
    else store.setVisible(fileId, true);
    if (from.seq) deriver.remove(angles(item, from.seq));
    else store.setVisible(fileId, false);
  }

  function attach(group, card) {
    if (!grammar) {
      ready.then(() => attach(group, card));
      return;
    }
    const m = store.model;
    const at = m && cardBody(group, m);
    if (!at) return;
    const SEQUENCES = grammar.kind('angles').options.find((o) => o.type === 'sequence').choices.map((c) => c.value);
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
