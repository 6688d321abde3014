// The Info tab's Events section (state/events.js): the pending group with Accept and Discard, what
// detection could not find (as sentences), Add at playhead and Undo, and a table of every event by
// time: name, side, time, frame, source, Delete. A click on a row selects the event and seeks the
// playhead to it; the selected row edits in place (its name a field, its side a list). Placed
// before the parser warnings that ui/info.js writes (its 'capture' listener runs first), and
// written again on every change of the events, never per frame.
import { el } from '../dom.js';
import { fixed } from '../format.js';
import { sideColor } from '../theme.js';
import { pendingText } from './event-bar.js';
import { eventTitle } from './timeline-events.js';

const SIDES = ['Left', 'Right', 'General'];
const SOURCE_NAMES = { file: 'file', detected: 'detected', user: 'added' };

const button = (text, className = 'btn small') => {
  const b = el('button', className, text);
  b.type = 'button';
  return b;
};

// actions: ui/event-bar.js's { add, removeSelected, undo, accept, discard, say }.
export function createInfoEvents(container, { store, playhead, events, actions }) {
  let section = null;

  // The selected row's name field and side list.
  function editors(e) {
    const name = el('input', 'event-name');
    Object.assign(name, { type: 'text', value: e.name, maxLength: 80, spellcheck: false, autocomplete: 'off' });
    name.setAttribute('aria-label', 'Event name');
    name.dataset.field = 'name';
    name.addEventListener('change', () => {
      const text = name.value.trim();
      if (!text) name.value = e.name;
      else if (text !== e.name) events.update(e.id, { name: text }).catch((err) => actions.say(err.message));
    });
    name.addEventListener('keydown', (ev) => {
      if (ev.key === 'Enter') name.blur();
      if (ev.key === 'Escape') {
        ev.stopPropagation();
        name.value = e.name;
        name.blur();
      }
    });
    const side = el('select', 'event-side');
    side.setAttribute('aria-label', 'Side');
    side.dataset.field = 'side';
    for (const s of SIDES) side.append(Object.assign(el('option', null, s), { value: s }));
    side.value = e.context;
    side.addEventListener('change', () => events.update(e.id, { context: side.value }).catch((err) => actions.say(err.message)));
    return [name, side];
  }

  // Its frame in its own file's numbering (as the CSV and `sixdof events` give it): a force
  // file's sample number names its file in the tooltip.
  function frameCell(e) {
    const m = store.model;
    const td = el('td', 'num', String(e.frame));
    const f = m.files[e.file];
    if (f && e.file !== m.base) td.title = `Sample ${e.frame} of ${f.name}`;
    return td;
  }

  function row(e, pending) {
    const tr = el('tr', pending ? 'pending' : null);
    tr.dataset.id = String(e.id);
    tr.title = eventTitle(e, pending);
    const chosen = e.id === events.selected;
    if (chosen) tr.classList.add('selected');
    const dot = el('span', 'event-dot');
    dot.style.background = sideColor(e.context);
    dot.dataset.role = e.role;
    const nameCell = el('td', 'event-name-cell');
    const sideCell = el('td');
    if (chosen) {
      const [name, side] = editors(e);
      nameCell.append(dot, name);
      sideCell.append(side);
    } else {
      nameCell.append(dot, el('span', null, e.name));
      sideCell.textContent = e.context;
    }
    const del = button('×', 'btn small event-delete');
    del.setAttribute('aria-label', `Delete ${e.name}`);
    del.title = 'Delete this event';
    del.dataset.field = 'delete';
    del.addEventListener('click', (ev) => {
      ev.stopPropagation();
      events.select(e.id);
      actions.removeSelected();
    });
    const delCell = el('td');
    delCell.append(del);
    tr.append(
      nameCell,
      sideCell,
      el('td', 'num', `${fixed(e.time, 3)} s`),
      frameCell(e),
      el('td', null, pending ? 'pending' : (SOURCE_NAMES[e.source] ?? e.source)), // a pending one is detected
      delCell,
    );
    return tr;
  }

  function table() {
    const t = el('table', 'info-table info-events');
    const head = el('tr');
    for (const h of ['Event', 'Side', 'Time', 'Frame', 'Source', '']) head.append(el('th', null, h));
    const thead = el('thead');
    thead.append(head);
    const body = el('tbody');
    const rows = [...events.events.map((e) => [e, false]), ...events.pending.map((e) => [e, true])].sort((a, b) => a[0].time - b[0].time || a[0].id - b[0].id);
    for (const [e, pending] of rows) body.append(row(e, pending));
    // A click on a row (not on its controls) selects the event and seeks there.
    body.addEventListener('click', (ev) => {
      if (ev.target.closest('input, select, button')) return;
      const tr = ev.target.closest('tr[data-id]');
      const e = tr && events.get(Number(tr.dataset.id));
      if (!e) return;
      events.select(e.id);
      playhead.seek(e.time);
    });
    t.append(thead, body);
    return t;
  }

  function render() {
    if (!section || !section.isConnected || !store.model) return;
    // The field that had the focus gets it back in the new row (a Tab from the name to the side).
    const active = document.activeElement;
    const focus = section.contains(active) ? { id: active.closest('tr')?.dataset.id, field: active.dataset.field } : null;
    const n = events.events.length;
    const waiting = events.pending.length;
    const parts = [el('h3', null, waiting ? `Events (${n}, ${waiting} pending)` : `Events (${n})`)];
    if (events.pending.length) {
      const bar = el('div', 'info-events-pending');
      const accept = button('Accept', 'btn small primary');
      const discard = button('Discard');
      accept.addEventListener('click', actions.accept);
      discard.addEventListener('click', actions.discard);
      bar.append(el('span', null, `${pendingText(events.pending)}, listed as pending and drawn lighter.`), accept, discard);
      parts.push(bar);
    }
    for (const w of events.warnings) parts.push(el('p', 'info-note', w));
    const tools = el('div', 'info-events-tools');
    const add = button('Add at playhead');
    add.title = 'Add an event at the playhead (E)';
    add.dataset.field = 'add';
    add.addEventListener('click', () => actions.add().catch((err) => actions.say(err.message)));
    const undo = button('Undo');
    undo.title = 'Undo the last edit of the events (Ctrl+Z)';
    undo.dataset.field = 'undo';
    undo.disabled = !events.canUndo;
    undo.addEventListener('click', actions.undo);
    tools.append(add, undo);
    parts.push(tools);
    if (n || events.pending.length) parts.push(table());
    else parts.push(el('p', 'info-note', 'No events. Add one at the playhead with the flag beside the timeline or the E key.'));
    section.replaceChildren(...parts);
    if (focus) {
      const scope = focus.id ? section.querySelector(`tr[data-id="${focus.id}"]`) : section;
      const again = focus.field ? scope?.querySelector(`[data-field="${focus.field}"]`) : null;
      again?.focus();
    }
  }

  store.on('capture', () => {
    section = el('section', 'info-section');
    section.dataset.section = 'events';
    const warnings = container.querySelector('[data-section="warnings"]');
    if (warnings) warnings.before(section);
    else container.append(section);
    render();
  });
  events.on('change', render);
  events.on('select', render);
}
