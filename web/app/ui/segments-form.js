// The Channels tab's "Segments from markers": definitions typed one a line (NAME=ORIGIN;AXIS:FROM>TO;
// AXIS:FROM>TO, a cluster fitted by least squares NAME=fit:A,B,C[,...][;ORIGIN;AXIS...;AXIS...],
// or a point NAME=SEGMENT@X,Y,Z), or filled by the lower-body template matched to the file's
// marker names, its hip joint centres by the regression chosen (Harrington 2007 or Bell 1990;
// which segments it can build, and per segment left out the markers it looked for), then built as
// bodies of the model (state/segments.js); what the C++ said of each definition under the form.
// Names are file text: everything goes in as textContent or a value.
import { el } from '../dom.js';

// The name a definition gives (the text before '='), for the list of what a template builds.
const nameOf = (definition) => definition.slice(0, Math.max(0, definition.indexOf('='))).trim();

function list(className, title) {
  const box = el('div', className);
  box.hidden = true;
  const head = el('p', 'segments-list-title', title);
  const ul = el('ul');
  box.append(head, ul);
  return {
    el: box,
    set(lines) {
      ul.replaceChildren(...lines.map((line) => el('li', null, line)));
      box.hidden = lines.length === 0;
    },
  };
}

export function createSegmentsForm({ store, segments }) {
  const root = el('details', 'segments-add');
  root.dataset.testid = 'segments-form';
  const summary = el('summary', 'btn small segments-summary', 'Segments from markers');
  const form = el('form', 'segments-form');
  const intro = el('p', 'segments-intro', 'A segment a line: NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO (markers joined by + are their midpoint); a cluster NAME=fit:A,B,C,… fitted by least squares, then its origin and axes from those markers (three present give a pose; its residual is plotted); or a point NAME=SEGMENT@X,Y,Z in mm.');
  const template = el('button', 'btn small', 'Lower-body template');
  template.type = 'button';
  const hip = el('select', 'segments-hip');
  hip.setAttribute('aria-label', 'Hip joint centre regression');
  hip.title = 'Where the template puts the hip joint centres, from the pelvis markers';
  for (const [value, text] of [['harrington', 'Hip centre: Harrington 2007'], ['bell', 'Hip centre: Bell 1990']]) {
    const o = el('option', null, text);
    o.value = value;
    hip.append(o);
  }
  const text = el('textarea', 'segments-text');
  Object.assign(text, { rows: 6, spellcheck: false, wrap: 'off' });
  text.setAttribute('aria-label', 'Segment definitions, one a line');
  text.placeholder = 'RShank=RANK+RMED;y:RANK+RMED>RKNE+RKNM;z:RMED>RANK';
  const apply = el('button', 'btn small primary', 'Build segments');
  apply.type = 'submit';
  const clear = el('button', 'btn small', 'Remove segments');
  clear.type = 'button';
  const actions = el('div', 'segments-actions');
  actions.append(template, hip, apply, clear);
  const status = el('p', 'segments-status');
  status.setAttribute('role', 'status');
  const builds = list('segments-builds', 'The template builds:');
  const missing = list('segments-missing', 'Left out:');
  const errors = list('segments-errors', 'Not built:');
  errors.el.setAttribute('role', 'alert');
  form.append(intro, text, actions, status, builds.el, missing.el, errors.el);
  root.append(summary, form);

  const lines = () => text.value.split('\n').map((s) => s.trim()).filter(Boolean);
  const busy = (on) => {
    for (const b of [template, hip, apply, clear]) b.disabled = on;
  };

  function show(s) {
    clear.hidden = s.definitions.length === 0;
    errors.set([...s.errors, ...s.warnings]);
    const built = [...s.bodies, ...s.points];
    status.textContent = built.length ? `Built ${s.bodies.length} segment${s.bodies.length === 1 ? '' : 's'} (${s.bodies.join(', ')})${s.points.length ? ` and ${s.points.join(', ')}` : ''}: bodies in the lists below, drawn as bones in 3D.` : '';
  }

  template.addEventListener('click', () => {
    busy(true);
    segments
      .template({ hip: hip.value })
      .then((t) => {
        if (!t) return;
        text.value = t.definitions.join('\n');
        builds.set(t.definitions.map((d) => (d.includes('@') ? `${nameOf(d)} (a point: the hip joint centre by ${t.hipMethod})` : nameOf(d))));
        missing.set(t.missing);
        status.textContent = t.definitions.length ? 'Check the definitions, edit any, then Build segments.' : 'The template found no pelvis markers in this file.';
      })
      .catch((err) => errors.set([err?.message ?? String(err)]))
      .finally(() => busy(false));
  });
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    busy(true);
    builds.set([]);
    segments
      .apply(lines())
      .then(show, (err) => errors.set([err?.message ?? String(err)]))
      .finally(() => busy(false));
  });
  clear.addEventListener('click', () => {
    busy(true);
    segments
      .apply([])
      .then(show)
      .finally(() => busy(false));
  });

  // A new capture: the form empty (its segments are gone with the old model); a link's segments
  // restored: shown in it.
  segments.on('change', (s) => {
    if (lines().join('\n') !== s.definitions.join('\n')) {
      text.value = s.definitions.join('\n');
      builds.set([]);
      missing.set([]);
    }
    show(s);
  });
  store.on('capture', (m) => {
    root.hidden = !m || !(m.capture.markers?.length > 0);
  });
  show(segments.state());
  return { el: root };
}
