// The comparison: a second capture (or measurement) opened beside the open one (its model from
// state/open-model.js, as the page's), its items matched BY NAME (and type) to the open model's,
// and the alignment: compared time = main time - offset, or for a cycle normalised between two
// events (each file's from the first to the second event is 0-100 %) pivot - offset +
// (time - pivot) x scale.
// A new open (store 'capture') closes it. Events:
//   'change' (comparison|null)  opened, re-aligned to another rule, or closed
//   'offset' (offset)           the offset changed (the same capture: values are refilled in place)
import { createHub } from './hub.js';
import { openModel } from './open-model.js';
import { absolute } from './source.js';
import { sampleWithin } from '../../lib/nearest.js';

const MATCHED_TYPES = new Set(['body', 'marker', 'segment']);

// The tracked flags of a model item (bodies, markers, segments), or null (channels, plates).
function trackedOf(model, item) {
  const c = model.files[item.file]?.capture;
  const list = { body: c?.bodies, marker: c?.markers, segment: c?.segments }[item.type];
  return list?.[item.index]?.tracked ?? null;
}

// Writes into `out` (one per time in `times`) the compared series `values` (on `cmpTimes`) at
// toCmp(time), nearest sample (sampleWithin); NaN outside the compared capture or where it is
// untracked.
export function resampleInto(out, times, toCmp, values, cmpTimes, tracked = null) {
  for (let i = 0; i < times.length; i++) {
    const j = sampleWithin(cmpTimes, toCmp(times[i]));
    const v = j < 0 || (tracked && !tracked[j]) ? NaN : values[j];
    out[i] = Number.isFinite(v) ? v : NaN;
  }
  return out;
}

// The first event named `name` in a model's files (its time base's first), or null.
function findEvent(model, name) {
  const order = [model.base, ...model.files.map((f) => f.index).filter((k) => k !== model.base)];
  for (const k of order) {
    const e = (model.files[k].capture.events ?? []).find((ev) => ev.name === name);
    if (e) return e;
  }
  return null;
}

// The events named `name` in the open (main) and compared models; throws naming a missing one.
function eventPair(main, cmp, name, cmpName = name) {
  const a = findEvent(main, String(name));
  const b = findEvent(cmp, String(cmpName));
  if (!a) throw new Error(`There is no event “${name}” in the open capture.`);
  if (!b) throw new Error(`There is no event “${cmpName}” in the compared capture.`);
  return [a.time, b.time];
}

function givenOffset(value) {
  const s = Number(value);
  if (!Number.isFinite(s)) throw new Error(`The offset must be a number of seconds, not “${value}”.`);
  return s;
}

// The time map { offset, scale, pivot } (compared time = pivot - offset + (t - pivot) x scale)
// of an alignment: 'start' (both start together), { event: NAME[, compareEvent: NAME] } (the
// events coincide), { offset: s }, or { events: [FROM, TO][, compareEvents] } (a cycle: both
// files' FROM..TO span 0-100 %; an `offset` with it shifts that). Throws an Error saying why not.
export function alignment(main, cmp, align = 'start') {
  const plain = (offset) => ({ offset, scale: 1, pivot: 0 });
  if (align == null || align === 'start') return plain(main.capture.time[0] - cmp.capture.time[0]);
  if (typeof align !== 'object') throw new Error("Align by 'start', { event: NAME }, { events: [FROM, TO] } or { offset: seconds }.");
  if (Array.isArray(align.events)) {
    const [from, to] = align.events;
    const [cFrom, cTo] = align.compareEvents ?? align.events;
    const [a1, b1] = eventPair(main, cmp, from, cFrom);
    const [a2, b2] = eventPair(main, cmp, to, cTo);
    if (!(a2 > a1) || !(b2 > b1)) throw new Error(`The cycle's events must come one after the other in both files (“${from}” before “${to}”).`);
    return { offset: 'offset' in align ? givenOffset(align.offset) : a1 - b1, scale: (b2 - b1) / (a2 - a1), pivot: a1 };
  }
  if ('offset' in align) return plain(givenOffset(align.offset));
  if (align.event != null) {
    const [a, b] = eventPair(main, cmp, align.event, align.compareEvent ?? align.event);
    return plain(a - b);
  }
  throw new Error("Align by 'start', { event: NAME }, { events: [FROM, TO] } or { offset: seconds }.");
}

// A plain copy of an alignment for state and the API.
const alignOf = (align) => (align == null || align === 'start' ? 'start' : { ...align });

// Matches by name: [{ main, cmp }] of items of one type and name (the first of duplicates), and
// the compared items without a match.
function matchItems(main, cmp) {
  const key = (it) => `${it.type}\u0000${it.name}`;
  const byKey = new Map();
  for (const it of main.items) if (!byKey.has(key(it))) byKey.set(key(it), it);
  const matches = [];
  const unmatched = [];
  const used = new Set();
  for (const it of cmp.items) {
    const m = byKey.get(key(it));
    if (m && !used.has(m)) {
      used.add(m);
      matches.push({ main: m, cmp: it });
    } else if (MATCHED_TYPES.has(it.type)) unmatched.push(it);
  }
  return { matches, unmatched };
}

export function createComparison({ store }) {
  const hub = createHub();
  let current = null; // { model, sources, align, offset, scale, pivot, matches, unmatched, name }
  let job = 0;
  let filled = new Map(); // group id + series label -> { out, times, values, cmpTimes, tracked }: refilled on offset

  function close() {
    job++;
    if (!current) return;
    current = null;
    filled = new Map();
    hub.emit('change', null);
  }
  store.on('capture', close);

  // Opens `source` (File, Blob, URL, or an array of them: a measurement) to compare with the open
  // capture; resolves to the comparison, rejects with the reader's error or an alignment's.
  async function open(source, { align = 'start', signal } = {}) {
    const main = store.model;
    if (!main) throw new Error('Open a capture first, then one to compare with it.');
    const mine = ++job;
    const model = await openModel(source, { signal });
    if (mine !== job || store.model !== main) throw Object.assign(new Error('Superseded by a newer open.'), { name: 'AbortError' });
    const map = alignment(main, model, align);
    filled = new Map();
    const sources = [].concat(source).map(absolute); // URLs as absolute addresses, or Files (for the link)
    current = { model, sources, align: alignOf(align), ...map, name: model.name, ...matchItems(main, model) };
    hub.emit('change', current);
    return current;
  }

  // Compared time at main time t (s).
  const toCmp = (t) => current.pivot - current.offset + (t - current.pivot) * current.scale;
  const refill = () => {
    for (const f of filled.values()) resampleInto(f.out, f.times, toCmp, f.values, f.cmpTimes, f.tracked);
  };

  // A new offset (a cycle stays normalised, shifted by it).
  function setOffset(seconds) {
    const s = Number(seconds);
    if (!current || !Number.isFinite(s) || s === current.offset) return;
    current.offset = s;
    current.align = Array.isArray(current.align?.events) ? { ...current.align, offset: s } : { offset: s };
    refill();
    hub.emit('offset', s);
  }

  // Re-aligns to another rule (as alignment() takes); throws as it does, changing nothing.
  function setAlign(align) {
    if (!current) return;
    Object.assign(current, alignment(store.model, current.model, align), { align: alignOf(align) });
    refill();
    hub.emit('change', current);
  }

  const matchOf = (item) => current?.matches.find((m) => m.main === item) ?? null;

  // The compared item's plot group matching `group` (same item name and type, same quantity).
  function groupFor(group) {
    const m = group.item && matchOf(group.item);
    return m ? (m.cmp.groups.find((g) => g.quantity === group.quantity) ?? null) : null;
  }

  // `group` with the compared series added (dashed, on `times`: the plot's own file's time,
  // labelled with the compared trial's name), kept up to date on offset changes; `group` itself
  // when nothing matches.
  function withCompared(group, times) {
    const cg = groupFor(group);
    if (!cg) return group;
    const cm = current.model;
    const cItem = matchOf(group.item).cmp;
    const cmpTimes = cm.files[cItem.file].time;
    const tracked = trackedOf(cm, cItem);
    const extra = [];
    for (const s of group.series) {
      const c = cg.series.find((x) => x.label === s.label);
      if (!c) continue;
      const f = { out: new Float64Array(times.length), times, values: c.values, cmpTimes, tracked };
      resampleInto(f.out, times, toCmp, f.values, cmpTimes, tracked);
      filled.set(`${group.id}\u0000${s.label}`, f);
      // label: the series and the trial, as plotSeries and the plots PNG name it; the card shows
      // `short` under the trial's tag (plots/card.js).
      extra.push({ label: `${s.label} · ${current.name}`, short: s.label, trial: current.name, values: f.out, color: s.color, dash: [6, 4], compared: true });
    }
    return extra.length ? { ...group, series: [...group.series, ...extra] } : group;
  }

  // Per matched series, over main times in [t0, t1] (null: all): mean and max |main - compared|
  // (nearest compared sample; degrees wrapped to ±180), and the frames both have.
  function differences(range = null) {
    if (!current) return [];
    const main = store.model;
    const cm = current.model;
    const out = [];
    for (const { main: a, cmp: b } of current.matches) {
      if (!MATCHED_TYPES.has(a.type)) continue;
      const times = main.files[a.file].time;
      const cmpTimes = cm.files[b.file].time;
      const ta = trackedOf(main, a);
      const tb = trackedOf(cm, b);
      for (const g of a.groups) {
        const cg = b.groups.find((x) => x.quantity === g.quantity);
        if (!cg) continue;
        for (const s of g.series) {
          const c = cg.series.find((x) => x.label === s.label);
          if (!c) continue;
          let sum = 0;
          let max = 0;
          let n = 0;
          for (let i = 0; i < times.length; i++) {
            if (range && (times[i] < range[0] || times[i] > range[1])) continue;
            const j = sampleWithin(cmpTimes, toCmp(times[i]));
            if (j < 0 || (ta && !ta[i]) || (tb && !tb[j])) continue;
            let d = s.values[i] - c.values[j];
            if (!Number.isFinite(d)) continue;
            if (g.unit === 'deg') d = ((((d + 180) % 360) + 360) % 360) - 180;
            const ad = Math.abs(d);
            sum += ad;
            if (ad > max) max = ad;
            n++;
          }
          out.push({ item: a.label, quantity: g.quantity, title: g.title, series: s.label, unit: g.unit, mean: n ? sum / n : NaN, max: n ? max : NaN, frames: n });
        }
      }
    }
    return out;
  }

  return {
    on: hub.on,
    open,
    close,
    setOffset,
    setAlign,
    withCompared,
    // The compared trial's plot group matching `group` (same item name and type, same quantity),
    // with the file it is of: { group, file } or null (state/cycles.js: its own cycles).
    comparedGroup(group) {
      const cg = current && groupFor(group);
      return cg ? { group: cg, file: matchOf(group.item).cmp.file } : null;
    },
    differences,
    // For the API: { name, align, offset, matched (labels here), unmatched (compared labels),
    // differences(range) } or null.
    describe(range = null) {
      if (!current) return null;
      const labels = (list) => list.map((it) => it.label);
      const { name, align, offset, scale } = current;
      return { name, align, offset, scale, matched: labels(current.matches.map((m) => m.main)), unmatched: labels(current.unmatched), differences: differences(range) };
    },
    // The open comparison ({ model, sources, align, offset, matches, unmatched, name }) or null.
    get current() {
      return current;
    },
    get model() {
      return current?.model ?? null;
    },
    // The compared capture's time at the open model's frame i (s).
    timeAt(i) {
      const t = store.model?.capture.time;
      return current && t?.length ? toCmp(t[Math.min(Math.max(i, 0), t.length - 1)]) : NaN;
    },
    // Where main time t lies in a normalised cycle, 0-100 % (outside it: below 0 or above 100),
    // or null when the alignment is not a cycle.
    cyclePercent(t) {
      const ev = current?.align?.events;
      if (!Array.isArray(ev)) return null;
      const a1 = findEvent(store.model, String(ev[0]))?.time;
      const a2 = findEvent(store.model, String(ev[1]))?.time;
      return Number.isFinite(a1) && a2 > a1 ? (100 * (t - a1)) / (a2 - a1) : null;
    },
  };
}
