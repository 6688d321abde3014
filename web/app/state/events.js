// The events of the open model (issue 27): one list the timeline, the plots, Info, the link and
// the CSV all read. Each event is { id, name, context ('Left' | 'Right' | 'General'), role
// ('contact' | 'off' | 'other'), time (s, on the model's time line), frame (the frame or sample
// number in its own file), source ('file' | 'detected' | 'user'), file (its file's index in the
// model), via (a detected one's: 'plates' | 'markers' | 'emg') }. What a name means (its side, a strike or an off) is the C++'s answer
// (capture.events' context and role; eventMeaning for a name typed here).
//
// A model opens with its files' own EVENT lines; the foot contacts its force plates give are
// found then (detectEvents, the C++'s) and wait as a pending group, shown dashed, until the user
// accepts or discards them. Every edit (add, move, rename, set the side, delete, accept, discard,
// restore) can be undone, back to the list the model opened with. A discard is kept (`discarded`:
// the link carries it), so a detection that ends after it, or the link's page, offers none again.
//
// One event may be selected (the timeline's and Info's editor act on it): select(id), 'select'.
//
// Events, with their arguments:
//   'change'  (events, pending)  the list or the pending group changed (a new model, an edit, an undo)
//   'progression' (p)            the direction of progression found (or null for a new model)
//   'select'  (id | null)        another event was selected, or none (it was deleted, a new model)
import { detectEvents, eventMeaning } from '../../lib/index.js';
import { nearestSample } from '../../lib/nearest.js';
import { createHub } from './hub.js';

const CONTEXTS = ['Left', 'Right', 'General'];
const SOURCES = ['file', 'detected', 'user'];

const byTime = (a, b) => a.time - b.time || a.id - b.id;

// Whether `list` holds an event of e's name within a millisecond of it (a link keeps 4 decimals).
const holds = (list, e) => list.some((x) => x.name === e.name && Math.abs(x.time - e.time) < 1e-3);

// The events of every file of `model`, each name and time once: QTM writes a measurement's events
// into each of its files (the 3D, 6D and skeleton exports carry the same EVENT lines).
export function fileEvents(model) {
  const seen = new Set();
  const out = [];
  for (const f of model.files) {
    for (const e of f.capture.events ?? []) {
      const key = `${e.name}\u0000${e.time}`;
      if (seen.has(key)) continue;
      seen.add(key);
      out.push({ name: e.name, context: e.context ?? 'General', role: e.role ?? 'other', time: e.time, frame: e.frame, source: 'file', file: f.index });
    }
  }
  return out;
}

// The frame number of the model's time base nearest `time`, in its own numbering.
function baseFrame(model, time) {
  const c = model.capture;
  const i = nearestSample(c.time, time);
  return i >= 0 ? c.frame[i] : 0;
}

// The frame (or sample) number of file `file` of `model` nearest `time`, in that file's numbering:
// a detected contact's time is one of its force file's samples, so its own number comes back.
function fileFrame(model, file, time) {
  const c = model.files[file].capture;
  const i = nearestSample(c.time, time);
  return i >= 0 ? (c.frame?.[i] ?? i + 1) : 0;
}

// createEvents({ store }): the list, kept for the store's model. detect: detectEvents (a test may
// give other options through detectOptions).
export function createEvents({ store, detectOptions = {} }) {
  const hub = createHub();
  let model = null;
  let list = []; // accepted: the file's, the user's and detected ones accepted; by time
  let pending = []; // detected, not yet accepted or discarded
  let warnings = []; // detection's sentences (a plate without a contact)
  let progression = null; // the direction of progression the markers give, or null
  let undo = []; // [{ list, pending, discarded }] before each edit
  let discarded = false; // the detected group was discarded: detection offers none
  let nextId = 1;
  let generation = 0; // a model opened since detection began: its result is dropped
  let selected = null; // the selected event's id
  let lastName = ''; // the name last given to an event (added or renamed): a new one's default

  const stamp = (e) => ({ ...e, id: nextId++ });
  const find = (id) => list.find((e) => e.id === id) ?? pending.find((e) => e.id === id);
  const select = (id) => {
    const next = id != null && find(id) ? id : null;
    if (next === selected) return;
    selected = next;
    hub.emit('select', selected);
  };
  const emit = () => {
    hub.emit('change', list, pending);
    if (selected !== null && !find(selected)) select(null); // deleted, undone or a new model
  };
  const edit = (fn) => {
    undo.push({ list, pending, discarded });
    fn();
    list = [...list].sort(byTime);
    emit();
  };

  // The plates' contacts; without plates, the heel and toe markers' (Zeni et al.), offered only
  // where they give some (a drone's markers give none, and no sentence about feet). The markers
  // also give the direction of progression, plates or not.
  async function detect() {
    const m = model;
    const g = ++generation;
    const captures = m.files.map((f) => f.capture);
    const hasPlates = captures.some((c) => c.forcePlates?.length);
    const hasMarkers = captures.some((c) => c.markers?.length);
    let found = hasPlates ? await detectEvents(captures, detectOptions) : { events: [], warnings: [], progression: null };
    let via = 'plates';
    let walk = null;
    if (hasMarkers && g === generation) {
      const byMarkers = await detectEvents(captures, { ...detectOptions, from: 'markers' });
      walk = byMarkers.progression;
      if (!hasPlates && byMarkers.events.length) (found = byMarkers), (via = 'markers');
    }
    if (g !== generation || m !== model) return found;
    // A contact already in the list (a link restored it, or it was accepted) is not offered again,
    // nor any after a Discard; what else was offered meanwhile (offer: EMG onsets) stays.
    const contacts = discarded ? [] : found.events.filter((e) => !holds(list, e)).map((e) => stamp({ ...e, via }));
    pending = [...contacts, ...pending.filter((e) => e.via === 'emg')].sort(byTime);
    warnings = found.warnings;
    progression = walk;
    hub.emit('progression', progression);
    emit();
    return found;
  }

  store.on('capture', (m) => {
    model = m;
    generation++;
    progression = null;
    hub.emit('progression', null);
    list = fileEvents(m).map(stamp).sort(byTime);
    pending = [];
    warnings = [];
    undo = [];
    discarded = false;
    emit();
    // Detection runs after the model is shown; a failure is a warning, never a lost capture.
    detect().catch((err) => {
      warnings = [`Foot contacts could not be found: ${err.message}`];
      emit();
    });
  });

  return {
    on: hub.on,
    // The accepted events, by time (a copy of each: edit through the methods).
    get events() {
      return list;
    },
    // The detected events waiting to be accepted or discarded.
    get pending() {
      return pending;
    },
    get warnings() {
      return warnings;
    },
    // The subject's direction of progression from the markers ({ x, y, name: '+X', treadmill,
    // file }), or null: where Side and Front look from.
    get progression() {
      return progression;
    },
    get canUndo() {
      return undo.length > 0;
    },
    // The selected event's id, or null; select(id) (null: none) tells 'select' listeners.
    get selected() {
      return selected;
    },
    select,
    // What a new event is called: the name last given to one, else "Event".
    get nextName() {
      return lastName || 'Event';
    },
    // Whether the detected group was discarded (and none is offered until a new model).
    get discarded() {
      return discarded;
    },
    // Whether the list is other than the model's files give, or the detected group was discarded
    // (a link then carries it).
    get edited() {
      if (discarded) return true;
      const own = fileEvents(model ?? { files: [] });
      return list.length !== own.length || list.some((e, i) => e.source !== 'file' || e.name !== own[i].name || e.time !== own[i].time || e.context !== own[i].context);
    },
    get(id) {
      return find(id) ?? null;
    },
    // Resolves to the new event: { name, time (s), context? } (the side the name says where not
    // given), a user's, of the time base.
    async add({ name, time, context }) {
      if (!model) throw new Error('No capture is open.');
      const text = String(name ?? '').trim();
      if (!text) throw new Error('An event needs a name.');
      if (!Number.isFinite(time)) throw new Error('An event needs a time.');
      const meaning = await eventMeaning(text);
      const side = CONTEXTS.includes(context) ? context : meaning.context;
      const e = stamp({ name: text, context: side, role: meaning.role, time, frame: baseFrame(model, time), source: 'user', file: model.base });
      edit(() => (list = [...list, e]));
      lastName = text;
      return e;
    },
    // Changes an event's time (s), name or context; a new name's meaning is read again (its side
    // too, unless a context is given). Resolves to the event, or null when there is none.
    async update(id, { time, name, context } = {}) {
      const e = find(id);
      if (!e) return null;
      const next = { ...e };
      if (Number.isFinite(time)) {
        next.time = time;
        next.frame = baseFrame(model, time);
        next.file = model.base;
      }
      if (name !== undefined && String(name).trim() && String(name).trim() !== e.name) {
        next.name = String(name).trim();
        const meaning = await eventMeaning(next.name);
        next.role = meaning.role;
        if (!CONTEXTS.includes(context)) next.context = meaning.context;
      }
      if (CONTEXTS.includes(context)) next.context = context;
      if (find(id) !== e) return find(id) ?? null; // edited meanwhile
      if (next.name !== e.name) lastName = next.name;
      edit(() => {
        list = list.map((x) => (x.id === id ? next : x));
        pending = pending.map((x) => (x.id === id ? next : x));
      });
      return next;
    },
    remove(id) {
      if (!find(id)) return false;
      edit(() => {
        list = list.filter((e) => e.id !== id);
        pending = pending.filter((e) => e.id !== id);
      });
      return true;
    },
    // The pending group joins the list (accept) or is dropped (discard).
    accept() {
      if (!pending.length) return 0;
      const n = pending.length;
      edit(() => {
        list = [...list, ...pending];
        pending = [];
      });
      return n;
    },
    discard() {
      if (!pending.length) return 0;
      const n = pending.length;
      edit(() => {
        pending = [];
        discarded = true;
      });
      return n;
    },
    undo() {
      const last = undo.pop();
      if (!last) return false;
      ({ list, pending, discarded } = last);
      emit();
      return true;
    },
    // Detection again (after a threshold change): resolves to detectEvents' { events, warnings }.
    detect,
    // Detected events found elsewhere (`via` 'emg': an EMG envelope's onsets, state/emg-onsets.js)
    // join the pending group, those the list or the group holds left out. Not an edit: no undo.
    offer(found, via) {
      const fresh = found.filter((e) => !holds(list, e) && !holds(pending, e));
      if (!model || !fresh.length) return;
      pending = [...pending, ...fresh.map((e) => stamp({ ...e, source: 'detected', via }))].sort(byTime);
      emit();
    },
    // Replaces the list with `events` ([{ name, context, time, source, file? }], a link's; null:
    // the files' own, kept): sides and sources not known are read from the name and taken as the
    // user's; each frame is its file's (the time base without a file of the model's). discarded:
    // the detected group was discarded (none offered). Not an edit: no undo.
    async restore(events, { discarded: gone = false } = {}) {
      if (!model) return;
      const m = model;
      const out = [];
      for (const e of events ?? []) {
        const meaning = await eventMeaning(e.name);
        const context = CONTEXTS.includes(e.context) ? e.context : meaning.context;
        const source = SOURCES.includes(e.source) ? e.source : 'user';
        const file = Number.isInteger(e.file) && e.file >= 0 && e.file < m.files.length ? e.file : m.base;
        out.push({ name: e.name, context, role: meaning.role, time: e.time, frame: fileFrame(m, file, e.time), source, file });
      }
      if (m !== model) return;
      // What the link holds is where the page starts: not an edit to undo.
      if (events) list = out.map(stamp).sort(byTime);
      discarded = !!gone;
      pending = discarded ? [] : pending.filter((e) => !holds(list, e)); // a contact the link holds is not offered twice
      undo = [];
      emit();
    },
  };
}
