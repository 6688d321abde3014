// Editing events at the timeline (state/events.js): an Add event button beside it (and the E key:
// an event at the playhead, named as the last one named, else "Event"), and a small bar over the
// view above the transport, shown while there is something to answer: the pending group ("24 foot
// contacts found in the force plates", Accept, Discard), the selected event (its name, its side,
// Delete) and what the last edit did, with Undo. Names go in through value and textContent only.
import { el } from '../dom.js';
import { fixed, plural } from '../format.js';
import { sideColor } from '../theme.js';

const SIDES = ['Left', 'Right', 'General'];

function svgIcon(id) {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('class', 'icon');
  svg.setAttribute('aria-hidden', 'true');
  const use = document.createElementNS(ns, 'use');
  use.setAttribute('href', `#${id}`);
  svg.append(use);
  return svg;
}

const button = (text, className = 'btn small') => {
  const b = el('button', className, text);
  b.type = 'button';
  return b;
};

// What the pending group is, as the bar and Info say it: "24 foot contacts found in the force
// plates" (or "from the heel and toe markers"), a contact counted with its foot off, and "6 EMG
// onsets found in the envelopes", an onset with its offset (pending: the group's events).
export function pendingText(pending) {
  const emg = pending.filter((e) => e.via === 'emg');
  const feet = pending.filter((e) => e.via !== 'emg');
  const parts = [];
  if (feet.length) {
    const contacts = feet.filter((e) => e.role === 'contact').length;
    const where = feet.some((e) => e.via === 'markers') ? 'from the heel and toe markers' : 'in the force plates';
    parts.push(`${plural(contacts || feet.length, 'foot contact')} found ${where}`);
  }
  if (emg.length) parts.push(`${plural(emg.filter((e) => e.name.endsWith(' onset')).length || emg.length, 'EMG onset')} found in the envelopes`);
  return parts.join(' and ');
}

// root: the transport (the bar opens above it); after: the element the Add button follows.
// Returns { add, removeSelected, undo, accept, discard, say } for the keys (ui/keyboard.js), Info
// (ui/info-events.js) and window.viewer: each says in the bar what it did.
export function createEventBar(root, { after, store, playhead, events }) {
  const addBtn = el('button', 'btn icon-btn event-add-btn');
  addBtn.type = 'button';
  addBtn.setAttribute('aria-label', 'Add event');
  addBtn.title = 'Add an event at the playhead (E)';
  addBtn.append(svgIcon('i-event'));
  after.after(addBtn);

  const bar = el('div', 'event-bar');
  bar.setAttribute('role', 'region');
  bar.setAttribute('aria-label', 'Events');
  bar.hidden = true;

  const pendingRow = el('div', 'event-row event-pending');
  const pendingNote = el('span', 'event-text');
  const accept = button('Accept', 'btn small primary');
  const discard = button('Discard');
  pendingRow.append(pendingNote, accept, discard);

  const edit = el('form', 'event-row event-edit');
  const swatch = el('span', 'event-swatch');
  const name = el('input', 'event-name');
  Object.assign(name, { type: 'text', maxLength: 80, spellcheck: false, autocomplete: 'off' });
  name.setAttribute('aria-label', 'Event name');
  const side = el('select', 'event-side');
  side.setAttribute('aria-label', 'Side');
  for (const s of SIDES) side.append(Object.assign(el('option', null, s), { value: s }));
  const when = el('span', 'event-when dim');
  const del = button('Delete');
  edit.append(swatch, name, side, when, del);

  const statusRow = el('div', 'event-row event-status');
  const status = el('output', 'event-text');
  const undoBtn = button('Undo');
  undoBtn.title = 'Undo the last edit of the events (Ctrl+Z)';
  const close = button('×', 'btn small event-close');
  close.setAttribute('aria-label', 'Close');
  statusRow.append(status, undoBtn, close);
  bar.append(pendingRow, edit, statusRow);
  root.append(bar);

  let said = ''; // what the last action did, until another event is chosen or the bar is closed

  function render() {
    const open = !!store.model;
    addBtn.disabled = !open;
    const e = events.selected != null ? events.get(events.selected) : null;
    const pending = events.pending.length;
    pendingRow.hidden = !pending;
    pendingNote.textContent = pending ? `${pendingText(events.pending)}, drawn lighter.` : '';
    edit.hidden = !e;
    if (e) {
      if (document.activeElement !== name) name.value = e.name;
      side.value = e.context;
      swatch.style.background = sideColor(e.context);
      const waiting = events.pending.some((p) => p.id === e.id);
      when.textContent = `${fixed(e.time, 3)} s · frame ${e.frame}${waiting ? ' · pending' : ''}`;
    }
    status.textContent = said;
    // Undo (when there is an edit to undo) and Close (when there is something to close: the group
    // waits for Accept or Discard) end the last row shown: what was said, the event's, the group's.
    undoBtn.hidden = !events.canUndo;
    close.hidden = !said && !e;
    const last = said ? statusRow : e ? edit : pending ? pendingRow : statusRow;
    if (undoBtn.parentElement !== last) last.append(undoBtn, close);
    statusRow.hidden = !said;
    bar.hidden = !open || (!pending && !e && !said);
    if (!bar.hidden) place();
  }
  // Over the 3D view, its right edge at the view's (the plots and Info stay readable beside it);
  // a phone's or a view too narrow for it: the stylesheet's, across the transport.
  function place() {
    const view = document.querySelector('#viewport');
    const v = view?.getBoundingClientRect();
    const r = root.getBoundingClientRect();
    const wide = v && v.width >= 480 && !document.body.classList.contains('no-3d') && innerWidth > 820;
    bar.style.right = wide ? `${Math.max(12, r.right - v.right + 12)}px` : '';
  }
  window.addEventListener('resize', () => !bar.hidden && place());
  const say = (text) => {
    said = text;
    render();
  };

  async function add() {
    if (!store.model) return null;
    const e = await events.add({ name: events.nextName, time: playhead.time });
    events.select(e.id);
    say(`Added “${e.name}” at ${fixed(e.time, 3)} s.`);
    return e;
  }
  function removeSelected() {
    const e = events.selected != null ? events.get(events.selected) : null;
    if (!e || !events.remove(e.id)) return false;
    say(`Deleted “${e.name}” at ${fixed(e.time, 3)} s.`);
    return true;
  }
  function undo() {
    if (!events.undo()) return false;
    say('Undone.');
    return true;
  }

  function acceptAll() {
    const n = events.accept();
    if (n) say(`${plural(n, 'detected event')} accepted.`);
    return n;
  }
  function discardAll() {
    const n = events.discard();
    if (n) say(`${plural(n, 'detected event')} discarded.`);
    return n;
  }

  addBtn.addEventListener('click', () => add().catch((err) => say(err.message)));
  accept.addEventListener('click', acceptAll);
  discard.addEventListener('click', discardAll);
  // A name is taken on Enter or when the field is left; an empty one puts the old one back.
  const rename = () => {
    const id = events.selected;
    const e = id != null ? events.get(id) : null;
    if (!e) return;
    const text = name.value.trim();
    if (!text) return (name.value = e.name);
    if (text !== e.name) events.update(id, { name: text }).catch((err) => say(err.message));
  };
  name.addEventListener('change', rename);
  edit.addEventListener('submit', (ev) => {
    ev.preventDefault();
    rename();
    name.blur();
  });
  name.addEventListener('keydown', (ev) => {
    if (ev.key !== 'Escape') return;
    ev.stopPropagation();
    name.value = events.get(events.selected)?.name ?? '';
    name.blur();
  });
  side.addEventListener('change', () => {
    if (events.selected != null) events.update(events.selected, { context: side.value }).catch((err) => say(err.message));
  });
  del.addEventListener('click', removeSelected);
  undoBtn.addEventListener('click', undo);
  close.addEventListener('click', () => {
    said = '';
    events.select(null);
    render();
  });

  events.on('change', render);
  events.on('select', (id) => {
    if (id != null) said = ''; // another event: what was said was of the last one
    render();
  });
  store.on('capture', () => {
    said = '';
    render();
  });
  render();

  return { add, removeSelected, undo, accept: acceptAll, discard: discardAll, say };
}
