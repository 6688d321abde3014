// The Channels tab's Add control: a small form built from the C++'s table of SPEC kinds
// (specGrammar: each kind's roles, options and defaults) that makes a derived series' SPEC from
// the kind, the open capture's items by name and the options (the C++ writes the SPEC) and adds
// it through the deriver, the same path as window.viewer.derive. After an Add the form stays as
// it was, in the Channels tab, for the next series; a line says what was added, with a button to
// its plot. Names are file text: options get them as textContent.
//
// With segments from markers built (state/segments.js), Joint angles offers the joints between
// adjacent segments by the names the C++ gives them ("Right knee"): a choice sets Proximal and
// Distal.
//
// An EMG series' MVC trial: a file chosen beside the Peak (MVC) field gives its peak of the same
// signal (state/mvc.js) and its name, as peak= and mvc=.
import { specGrammar } from '../../lib/index.js';
import { el } from '../dom.js';
import { derivedGroupId } from '../state/derived.js';
import { mvcPeak } from '../state/mvc.js';

// What the form says of an option value that is not valid, by the option's type.
const INVALID = {
  cutoff: 'The cutoff is a number of Hz, 0 or more (0: unfiltered).',
  seconds: 'The longest gap is a number of seconds, 0 or more.',
  mass: 'The body mass is a number of kg, 0 or more (0: forces in N).',
  number: 'The value is a number, 0 or more.',
};

// The item types a role takes, by what the table says it accepts (segments derive as bodies).
const ACCEPTS = { body: ['body', 'segment'], point: ['body', 'segment', 'marker'], plate: ['plate'], channel: ['channel'] };

// What an Add made, beside the form that stays open for the next one: its name and Show plot,
// which brings the Plots tab forward and the card into sight (store.reveal), as the Add itself
// did before; scrolled into sight (on a phone the form ends below the fold).
function addedNote(store) {
  const note = el('p', 'derive-added');
  note.setAttribute('role', 'status');
  note.hidden = true;
  const text = el('span');
  const show = el('button', 'btn small', 'Show plot');
  show.type = 'button';
  let id = null;
  show.addEventListener('click', () => id && store.reveal(id));
  note.append(text, show);
  return {
    el: note,
    say(message, groupId) {
      text.textContent = message;
      id = groupId;
      note.hidden = false;
      note.scrollIntoView({ block: 'nearest' });
    },
    clear: () => (note.hidden = true),
  };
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

// The item <select>s' options: the items of the types the role accepts (bodies, segments,
// markers; force plates; or channels), grouped, by label; true when the choice made before is still there (and
// kept).
function fillItems(s, items, accepts) {
  const keep = s.value;
  s.replaceChildren();
  const types = ACCEPTS[accepts] ?? ACCEPTS.point;
  for (const [type, title] of [['body', 'Rigid bodies'], ['segment', 'Skeleton segments'], ['marker', 'Markers'], ['plate', 'Force plates'], ['channel', 'Channels']]) {
    const list = items.filter((it) => it.type === type && types.includes(type));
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

// A control for an option of the table: a select of its choices (a sequence's first choice its
// default, '' for "the kind's default"), a number field, or a text field.
function optionControl(o) {
  if (o.type === 'text') {
    const input = el('input');
    Object.assign(input, { type: 'text', maxLength: 200, spellcheck: false, autocomplete: 'off', placeholder: o.defaultText });
    return input;
  }
  if (o.type === 'cutoff' || o.type === 'seconds' || o.type === 'mass' || o.type === 'number') {
    const input = el('input');
    Object.assign(input, { type: 'number', min: '0', step: 'any', placeholder: o.defaultText });
    return input;
  }
  return select([...(o.type === 'sequence' ? [['', o.defaultText]] : []), ...o.choices.map((c) => [c.value, c.text])]);
}

export function createDeriveForm({ store, deriver, segments = null }) {
  const root = el('details', 'derive-add');
  const summary = el('summary', 'btn small derive-summary', 'Add a derived series');
  const form = el('form', 'derive-form');
  const kind = field('Kind', el('select'));
  const joint = field('Joint', el('select'));
  joint.control.classList.add('derive-joint');
  let joints = []; // [{ proximal, distal, name }] of the segments built
  const items = [0, 1, 2].map(() => field('', el('select')));
  const options = new Map(); // option name -> its field, one for every kind that has it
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
  const added = addedNote(store);
  root.append(summary, form);

  let grammar = null;
  let usable = [];
  let seqKind = ''; // the kind the sequence select was last filled for
  const current = () => grammar.kind(kind.control.value);
  const chosen = () => current().roles.map((_, k) => usable.find((it) => it.id === items[k].control.value)?.name ?? '');
  // Only the options the kind takes (a hidden field keeps its value for when it shows again).
  const specNow = () => {
    const k = current();
    return grammar.format({ kind: k.name, items: chosen(), options: Object.fromEntries(k.options.map((o) => [o.name, options.get(o.name).control.value])) });
  };

  function build(g) {
    grammar = g;
    kind.control.replaceChildren(...select(g.kinds.map((k) => [k.name, k.text])).children);
    for (const k of g.kinds) {
      for (const o of k.options) if (!options.has(o.name)) options.set(o.name, field(o.text, optionControl(o)));
    }
    form.append(kind.label, joint.label, ...items.map((f) => f.label), ...[...options.values()].map((f) => f.label), row, failure, added.el);
    options.get('mvc')?.label.append(mvcButton, mvcFile);
  }

  // The MVC trial: its file's peak of the signal the form makes, unnormalised, into Peak (MVC),
  // and its name into MVC trial; the C++'s sentence where the file lacks the channel.
  const mvcButton = el('button', 'btn small derive-mvc', 'Open MVC trial…');
  mvcButton.type = 'button';
  mvcButton.title = 'Take the peak from a maximal voluntary contraction trial: the same channel\'s signal in another file';
  const mvcFile = el('input');
  Object.assign(mvcFile, { type: 'file', hidden: true, accept: '.tsv,.txt,.c3d' });
  mvcButton.addEventListener('click', (e) => {
    e.preventDefault(); // inside the field's label: the button's own click, not the field's
    mvcFile.click();
  });
  mvcFile.addEventListener('change', async () => {
    const file = mvcFile.files[0];
    mvcFile.value = '';
    if (!file || !grammar) return;
    const k = current();
    const opts = Object.fromEntries(k.options.map((o) => [o.name, options.get(o.name).control.value]));
    failure.hidden = true;
    try {
      const plain = grammar.format({ kind: k.name, items: chosen(), options: { ...opts, norm: '', peak: '', mvc: '' } });
      const { peak, name } = await mvcPeak(file, plain);
      options.get('norm').control.value = 'none';
      options.get('peak').control.value = String(peak);
      options.get('mvc').control.value = name;
      changed();
    } catch (err) {
      failure.textContent = err?.message ?? String(err);
      failure.hidden = false;
    }
  });

  function update() {
    if (!grammar) return;
    const k = current();
    // A new list starts at a different item per role (P, Q, R: the first three).
    items.forEach((f, i) => {
      const role = k.roles[i];
      f.label.hidden = !role;
      f.span.textContent = role?.text ?? '';
      if (!fillItems(f.control, usable, role?.accepts)) f.control.selectedIndex = Math.min(i, f.control.options.length - 1);
    });
    for (const [name, f] of options) f.label.hidden = !k.options.some((o) => o.name === name);
    joint.label.hidden = k.name !== 'joint' || joints.length === 0;
    const pick = joints.findIndex((j) => j.proximal === chosen()[0] && j.distal === chosen()[1]);
    joint.control.value = pick < 0 ? '' : String(pick);
    const seq = k.options.find((o) => o.type === 'sequence');
    if (seq) {
      // Another kind starts at its own default: a sequence chosen for Angles carried over into
      // a Relative SPEC unasked.
      const control = options.get(seq.name).control;
      const keep = k.name === seqKind ? control.value : '';
      control.replaceChildren(...optionControl(seq).children);
      control.value = seq.choices.some((c) => c.value === keep) ? keep : '';
    }
    seqKind = k.name;
    // A distance, angle or relative pose of one item with itself is 0, undefined or the identity.
    const ids = k.roles.map((_, i) => items[i].control.value);
    const repeated = new Set(ids).size < ids.length;
    // A cutoff or gap below 0 (or not a number): said here, not only in the browser's own bubble.
    const bad = k.options.map((o) => !options.get(o.name).control.validity.valid && INVALID[o.type]).find(Boolean) || '';
    const hint = repeated ? `Choose ${ids.length === 2 ? 'two' : 'three'} different items.` : bad;
    add.disabled = chosen().some((n) => !n) || !!hint;
    let text = hint;
    let plotted = false;
    if (!add.disabled) {
      try {
        text = specNow();
        // The form stays as it was after an Add: the same SPEC again would add nothing.
        plotted = store.derived.some((d) => d.spec === text);
        if (plotted) text = `${text} is plotted already.`;
      } catch (e) {
        text = e.message;
        add.disabled = true;
      }
    }
    add.disabled ||= plotted;
    spec.textContent = text;
    spec.classList.toggle('derive-hint', !!hint || plotted);
  }

  const changed = () => {
    failure.hidden = true;
    added.clear();
    update();
  };
  // A joint chosen: its two segments in Proximal and Distal, before the form's own listeners
  // (they show the joint the two segments make).
  const chooseJoint = () => {
    const j = joints[Number(joint.control.value)];
    if (!j || joint.control.value === '') return;
    items.forEach((f, i) => {
      const name = [j.proximal, j.distal][i];
      const it = name && usable.find((x) => x.type === 'body' && x.name === name);
      if (it) f.control.value = it.id;
    });
  };
  joint.control.addEventListener('input', chooseJoint);
  joint.control.addEventListener('change', chooseJoint);
  form.addEventListener('input', changed);
  form.addEventListener('change', changed);
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    if (add.disabled) return;
    failure.hidden = true;
    added.clear();
    deriver.add(specNow(), { notify: false, reveal: false }).then(
      (r) => store.derived.includes(r) && added.say(`Added ${r.heading}.`, derivedGroupId(r.spec)), // not of a capture opened since
      (err) => {
        failure.textContent = err?.message ?? String(err);
        failure.hidden = false;
        failure.scrollIntoView({ block: 'nearest' }); // on a phone the form ends below the fold
      },
    );
  });

  function onCapture(m) {
    added.clear();
    if (!m) return;
    // Items named in the file only: a SPEC names its items as the file does. Of a measurement,
    // every file's (state/derived.js derives on the file holding them; items of two files refused).
    usable = m.items.filter((it) => ['body', 'segment', 'marker', 'plate', 'channel'].includes(it.type) && it.name && it.name.trim());
    root.hidden = usable.length === 0;
    if (!grammar) return;
    // A kind is offered where the files hold an item for each of its roles (segments derive as bodies).
    const offered = (k) => k.roles.every((r) => usable.some((it) => (ACCEPTS[r.accepts] ?? []).includes(it.type)));
    for (const o of kind.control.options) o.disabled = !offered(grammar.kind(o.value));
    if (kind.control.selectedOptions[0]?.disabled) kind.control.value = [...kind.control.options].find((o) => !o.disabled)?.value ?? 'velocity';
    update();
    fillJoints(m);
  }

  // The joints of the segments built, each named by the C++ (a joint SPEC's `name`): computed
  // through the deriver's cache, which an Add then takes.
  async function fillJoints(m) {
    const pairs = segments?.joints() ?? [];
    const named = await Promise.all(pairs.map((p) => deriver.result(`joint:${p.proximal}:${p.distal}`, m).then((r) => ({ ...p, name: r.name }), () => null)));
    if (store.model !== m) return;
    joints = named.filter(Boolean);
    const none = el('option', null, 'Choose a joint…');
    none.value = '';
    joint.control.replaceChildren(none, ...joints.map((j, k) => {
      const o = el('option', null, `${j.name} (${j.proximal} → ${j.distal})`);
      o.value = String(k);
      return o;
    }));
    update();
  }
  store.on('capture', onCapture);
  store.on('derived', () => grammar && update()); // a series removed can be added again
  specGrammar().then((g) => {
    build(g);
    onCapture(store.model);
  });
  return { el: root };
}
