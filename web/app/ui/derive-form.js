// The Channels tab's Add control: a small form that builds a derived series' SPEC (kind, the open
// capture's bodies and markers by name, sequence, cutoff, frame) and adds it through the deriver,
// the same path as window.viewer.derive. Names are file text: options get them as textContent.
import { el } from '../dom.js';

// The 24 sequences as analysis.h names them: 12 intrinsic (moving axes), then 12 extrinsic.
const INTRINSIC = ['XYZ', 'XZY', 'YXZ', 'YZX', 'ZXY', 'ZYX', 'XYX', 'XZX', 'YXY', 'YZY', 'ZXZ', 'ZYZ'];
export const SEQUENCES = [...INTRINSIC, ...INTRINSIC.map((s) => s.toLowerCase())];

// items: the roles of the items chosen; bodies: only 6D bodies qualify; seq: the first choice
// of the sequence list (absent: no sequence); cutoff: a low-pass field; frame: global or local.
const KINDS = [
  { kind: 'angles', text: 'Angles of a body', items: ['Body'], bodies: true, seq: "the file's own (else XYZ)" },
  { kind: 'relative', text: 'Pose of B relative to A', items: ['A (reference)', 'B'], bodies: true, seq: 'XYZ (default)' },
  { kind: 'velocity', text: 'Velocity', items: ['Of'], cutoff: true },
  { kind: 'speed', text: 'Speed', items: ['Of'], cutoff: true },
  { kind: 'acceleration', text: 'Acceleration', items: ['Of'], cutoff: true },
  { kind: 'angvel', text: 'Angular velocity', items: ['Body'], bodies: true, frame: true },
  { kind: 'distance', text: 'Distance P–Q', items: ['P', 'Q'] },
  { kind: 'angle3', text: 'Angle at Q of P–Q–R', items: ['P', 'Q', 'R'] },
  { kind: 'filled', text: 'Gap-filled position', items: ['Of'], fill: true },
];

// The SPEC of a kind, item names and options { seq, cutoff, frame, method, maxGap }
// (analysis.h's grammar; method and maxGap: filled's).
export function buildSpec(kind, names, { seq = '', cutoff = '', frame = 'global', method = '', maxGap = '' } = {}) {
  const parts = [kind, ...names];
  if (method) parts.push(method);
  if (String(maxGap).trim() !== '') parts.push(String(maxGap).trim());
  if (seq) parts.push(seq);
  if (String(cutoff).trim() !== '' && Number(cutoff) !== 0) parts.push(String(cutoff).trim());
  if (frame === 'local') parts.push('local');
  return parts.join(':');
}

function field(labelText, control) {
  const label = el('label', 'derive-field');
  const span = el('span', 'derive-label', labelText);
  label.append(span, control);
  return { label, span, control };
}

function select(options) {
  const s = el('select');
  for (const [value, text] of options) {
    const o = el('option', null, text);
    o.value = value;
    s.append(o);
  }
  return s;
}

// The item <select>s' options: bodies, then (unless bodiesOnly) markers, grouped, by label;
// true when the choice made before is still there (and kept).
function fillItems(s, items, bodiesOnly) {
  const keep = s.value;
  s.replaceChildren();
  for (const [type, title] of [['body', 'Rigid bodies'], ['segment', 'Skeleton segments'], ['marker', 'Markers']]) {
    const list = items.filter((it) => it.type === type && (!bodiesOnly || type !== 'marker'));
    if (!list.length) continue;
    const group = el('optgroup');
    group.label = title;
    for (const it of list) {
      const o = el('option', null, it.label);
      o.value = it.id;
      group.append(o);
    }
    s.append(group);
  }
  if (![...s.options].some((o) => o.value === keep)) return false;
  s.value = keep;
  return true;
}

export function createDeriveForm({ store, deriver }) {
  const root = el('details', 'derive-add');
  const summary = el('summary', 'btn small derive-summary', 'Add a derived series');
  const form = el('form', 'derive-form');
  const kind = field('Kind', select(KINDS.map((k) => [k.kind, k.text])));
  const items = [0, 1, 2].map(() => field('', el('select')));
  const seq = field('Sequence', el('select'));
  const cutoff = field('Low-pass (Hz)', el('input'));
  Object.assign(cutoff.control, { type: 'number', min: '0', step: 'any', placeholder: 'none' });
  const frame = field('Frame', select([['global', 'global'], ['local', "the body's own"]]));
  const method = field('Fill', select([['linear', 'linear'], ['cubic', 'cubic']]));
  const maxGap = field('Longest gap (s)', el('input'));
  Object.assign(maxGap.control, { type: 'number', min: '0', step: 'any', placeholder: '0.5' });
  const spec = el('output', 'derive-spec');
  const add = el('button', 'btn small primary', 'Add');
  add.type = 'submit';
  const row = el('div', 'derive-actions');
  row.append(spec, add);
  // Why the last Add failed (the deriver's sentence), here by the form rather than in the notice,
  // which would float over it; cleared when the form changes or the next Add is made.
  const failure = el('p', 'derive-error');
  failure.setAttribute('role', 'alert');
  failure.hidden = true;
  form.append(kind.label, ...items.map((f) => f.label), seq.label, cutoff.label, frame.label, method.label, maxGap.label, row, failure);
  root.append(summary, form);

  let usable = [];
  let seqKind = ''; // the kind the sequence select was last filled for
  const current = () => KINDS.find((k) => k.kind === kind.control.value);
  const chosen = () => current().items.map((_, k) => usable.find((it) => it.id === items[k].control.value)?.name ?? '');
  // Only the options the kind takes (a hidden field keeps its value for when it shows again).
  const specNow = () => {
    const k = current();
    return buildSpec(k.kind, chosen(), {
      seq: k.seq ? seq.control.value : '',
      cutoff: k.cutoff ? cutoff.control.value : '',
      frame: k.frame ? frame.control.value : 'global',
      method: k.fill ? method.control.value : '',
      maxGap: k.fill ? maxGap.control.value : '',
    });
  };

  function update() {
    const k = current();
    // A new list starts at a different item per role (P, Q, R: the first three).
    items.forEach((f, i) => {
      f.label.hidden = i >= k.items.length;
      f.span.textContent = k.items[i] ?? '';
      if (!fillItems(f.control, usable, k.bodies)) f.control.selectedIndex = Math.min(i, f.control.options.length - 1);
    });
    seq.label.hidden = !k.seq;
    if (k.seq) {
      // Another kind starts at its own default: a sequence chosen for Angles carried over into
      // a Relative SPEC unasked.
      const keep = k.kind === seqKind ? seq.control.value : '';
      seq.control.replaceChildren(...select([['', k.seq], ...SEQUENCES.map((s) => [s, s])]).children);
      seq.control.value = SEQUENCES.includes(keep) ? keep : '';
    }
    seqKind = k.kind;
    cutoff.label.hidden = !k.cutoff;
    frame.label.hidden = !k.frame;
    method.label.hidden = maxGap.label.hidden = !k.fill;
    // A distance, angle or relative pose of one item with itself is 0, undefined or the identity.
    const ids = k.items.map((_, i) => items[i].control.value);
    const repeated = new Set(ids).size < ids.length;
    // A cutoff or gap below 0 (or not a number): said here, not only in the browser's own bubble.
    const bad = (k.cutoff && !cutoff.control.validity.valid && 'The cutoff is a number of Hz, 0 or more (0: unfiltered).') ||
      (k.fill && !maxGap.control.validity.valid && 'The longest gap is a number of seconds, 0 or more.') || '';
    const hint = repeated ? `Choose ${ids.length === 2 ? 'two' : 'three'} different items.` : bad;
    add.disabled = chosen().some((n) => !n) || !!hint;
    spec.textContent = hint || (add.disabled ? '' : specNow());
    spec.classList.toggle('derive-hint', !!hint);
  }

  const changed = () => {
    failure.hidden = true;
    update();
  };
  form.addEventListener('input', changed);
  form.addEventListener('change', changed);
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    if (add.disabled) return;
    failure.hidden = true;
    deriver.add(specNow(), { notify: false }).catch((err) => {
      failure.textContent = err?.message ?? String(err);
      failure.hidden = false;
      failure.scrollIntoView({ block: 'nearest' }); // on a phone the form ends below the fold
    });
  });

  store.on('capture', (m) => {
    // Items named in the file only: a SPEC names its items as the file does. Of a measurement,
    // every file's (state/derived.js derives on the file holding them; items of two files refused).
    usable = m.items.filter((it) => ['body', 'segment', 'marker'].includes(it.type) && it.name && it.name.trim());
    const bodies = usable.some((it) => it.type !== 'marker'); // segments derive as bodies
    for (const o of kind.control.options) o.disabled = !bodies && KINDS.find((k) => k.kind === o.value).bodies;
    if (kind.control.selectedOptions[0]?.disabled) kind.control.value = 'velocity';
    root.hidden = usable.length === 0;
    update();
  });
  return { el: root };
}
