// The cycles of the open model (issue 27): from the events the timeline shows (the accepted ones
// and the pending contacts, state/events.js), each cycle from an event to the next of its name and
// side, found by the C++ (findCycles); every plotted series over 0-100 % of each cycle, per side,
// with the mean and SD at each point and each cycle's extremes from the series' own samples
// (normaliseCycles, analysis::normalise_cycle / ensemble / cycle_extremes); and the cycle table.
// Which plots show % of cycle instead of time is kept here too (the link reads and sets it). A
// trial open in Compare (state/compare.js) has its cycles found the same way from its own events
// (its files' EVENT lines and its plates' contacts), and each plotted series' match in it
// normalised over them: a second ensemble, on its own clock (no offset or alignment applies).
//
// The default cycle is the stride: Left and Right each from a foot strike (an event whose role is
// 'contact', whatever the file calls it: RHS, Right Foot Strike) to the next strike of that side,
// the first foot off of that side inside it the middle event (stance, then swing). setBy(name)
// takes cycles from one event named `name` to the next of its side instead (a file's own 'Hit').
//
// Events, with their arguments:
//   'change'  (current)          new cycles (an edit of the events, another `by`, a new model)
//   'mode'    (groupId, percent) a plot switched between time and % of cycle
import { detectEvents, findCycles, normaliseCycles } from '../../lib/index.js';
import { fileEvents } from './events.js';
import { createHub } from './hub.js';

export const STRIDES = ''; // setBy's value for the default: foot strike to foot strike
export const POINTS = 101;
export const CONTEXTS = ['Left', 'Right', 'General'];

// The names the C++ pairs for strides: every contact event under one name and every foot off
// under another, so 'RHS' and 'Right Foot Strike' both start Right cycles. Not shown to anyone.
const CONTACT = '\u0000contact';
const OFF = '\u0000off';

// The file whose time base series k of `group` is on (plots/plot.js's fileOf, without the import
// of uPlot a state module should not need).
const fileOfSeries = (model, group, s) => s.file ?? group.item?.file ?? model.base;

// The series of a plot group that are its own (a compared trial's are another model's), each with
// its time base: [{ k, label, values: Float64Array, time, file }].
function ownSeries(model, group) {
  const out = [];
  group.series.forEach((s, k) => {
    if (s.trial != null) return;
    const file = fileOfSeries(model, group, s);
    const time = model.files[file]?.time;
    if (!time || !s.values || s.values.length !== time.length) return;
    const values = s.values instanceof Float64Array ? s.values : Float64Array.from(s.values);
    out.push({ k, label: s.label, color: s.color, values, time, file });
  });
  return out;
}

// The events of a cycle whose values the table gives: for a stride, as Visual3D's gait events,
// its foot strike, the opposite foot's off and strike and its own foot off; for a cycle by name,
// its first event.
export const STRIDE_EVENTS = Object.freeze([
  { key: 'strike', label: 'foot strike' },
  { key: 'oppositeOff', label: 'opposite foot off' },
  { key: 'oppositeStrike', label: 'opposite foot strike' },
  { key: 'off', label: 'foot off' },
]);
const OTHER_SIDE = { Left: 'Right', Right: 'Left' };

// The times of those events in cycle `c` ({ start, end, middle, context }), from `list` (the
// events its cycles were found from, { role, context, time }): { key: time | null } (null: no
// such event in the cycle; a General cycle has no opposite foot). The opposite foot's events are
// the first of each inside the cycle.
export function cycleEvents(c, list, strides) {
  if (!strides) return { start: c.start };
  const other = OTHER_SIDE[c.context];
  const first = (role) => (other ? list.find((e) => e.context === other && e.role === role && e.time > c.start && e.time < c.end)?.time ?? null : null);
  return { strike: c.start, oppositeOff: first('off'), oppositeStrike: first('contact'), off: c.middle ?? null };
}

// Each series of `values` (Float64Arrays on `time`) at each of `times` (s): [Float64Array per
// series], by the C++'s interpolation of the curves over a cycle (analysis::normalise_cycle over
// the instant: linear in time, a sample's own value on it, NaN where a gap lies either side).
export async function valuesAt(values, time, times) {
  if (!times.length) return values.map(() => new Float64Array(0));
  const results = await normaliseCycles(values, time, times.map((t) => ({ start: t, end: t })), { points: 1 });
  return results.map((r) => Float64Array.from(r.curves, (c) => c[0]));
}

// The grand mean ± SD across trials at each point of the cycle: `means` (a Float64Array per trial,
// its mean over its own cycles, of one length) laid end to end as one series on a time base of its
// points, each trial one cycle of it at its own points, so the C++'s ensemble gives the mean and
// the sample SD across the trials, NaN skipped (analysis::ensemble): { mean, sd, count, trials }.
export async function grandMean(means) {
  const points = means[0]?.length ?? 0;
  if (!points) return { mean: new Float64Array(0), sd: new Float64Array(0), count: new Uint32Array(0), trials: 0 };
  const values = new Float64Array(points * means.length);
  means.forEach((m, k) => values.set(m, k * points));
  const time = Float64Array.from(values, (_, i) => i);
  const cycles = means.map((_, k) => ({ start: k * points, end: k * points + points - 1 }));
  const r = await normaliseCycles(values, time, cycles, { points });
  return { mean: r.mean, sd: r.sd, count: r.count, trials: means.length };
}

// Timing of a cycle from the C++'s fields: duration (s), stance and swing (% of the cycle, from
// the middle event; null without one) and the rate: cycles a minute, and for a stride the
// cadence, steps a minute (a stride is two steps: 120 / duration).
export function cycleTiming(c, strides) {
  const duration = c.end - c.start;
  const stance = c.middle == null ? null : ((c.middle - c.start) / duration) * 100;
  return { duration, stance, swing: stance == null ? null : 100 - stance, perMinute: 60 / duration, cadence: strides ? 120 / duration : null };
}

// The mean and sample SD (n - 1) of `values`, skipping null and NaN: { n, mean, sd } (sd null below
// two values, mean null with none), as the ensemble's band has them at each point (ensemble in
// cpp/src/analysis/cycles.cpp).
export function meanSd(values) {
  const v = values.filter((x) => x != null && Number.isFinite(x));
  if (!v.length) return { n: 0, mean: null, sd: null };
  const mean = v.reduce((a, b) => a + b, 0) / v.length;
  const sd = v.length > 1 ? Math.sqrt(v.reduce((a, b) => a + (b - mean) ** 2, 0) / (v.length - 1)) : null;
  return { n: v.length, mean, sd };
}

// Per side of `rows` (cycles with a context), in CONTEXTS order, the mean and SD of each column
// cells(row) gives (an array of numbers): [{ context, n, columns: [{ n, mean, sd }] }].
export function sideSummary(rows, cells) {
  return CONTEXTS.map((context) => {
    const mine = rows.filter((r) => r.context === context).map(cells);
    if (!mine.length) return null;
    const columns = mine[0].map((_, j) => meanSd(mine.map((c) => c[j])));
    return { context, n: mine.length, columns };
  }).filter(Boolean);
}

// The plot group among `groups` that is `group`'s other side, or null: a series of one side (a
// joint's "Right knee", item.context) and one of the other side of the same name but for the side
// word ("Left knee"), quantity and unit. Their % plot can show both: Left against Right.
export function partnerOf(group, groups) {
  const side = group.item?.context;
  const other = OTHER_SIDE[side];
  if (!other) return null;
  const bare = (g) => String(g.item?.label ?? '').replace(/\b(left|right)\b/gi, '').replace(/\s+/g, ' ').trim().toLowerCase();
  return groups.find((g) => g !== group && g.item?.context === other && g.quantity === group.quantity && (g.unit ?? '') === (group.unit ?? '') && bare(g) === bare(group)) ?? null;
}

// createCycles({ store, events, comparison }): events is state/events.js's (its events and pending
// contacts); comparison state/compare.js's, or null.
export function createCycles({ store, events, comparison = null }) {
  const hub = createHub();
  let model = null;
  let by = STRIDES;
  let current = { by, cycles: [], error: null, ready: false, events: 0 };
  const foundFrom = new WeakMap(); // a `current` -> the events its cycles were found from
  let generation = 0;
  let computing = Promise.resolve(current);
  const normalised = new Map(); // group id -> { group, promise } for the current cycles
  const percent = new Set(); // group ids shown over % of cycle

  const shownEvents = () => [...events.events, ...events.pending];

  // The cycles of events `list` ({ name, role, time, context }): resolves to { cycles, error }.
  async function find(list = shownEvents()) {
    if (by === STRIDES) {
      const named = list
        .filter((e) => e.role === 'contact' || e.role === 'off')
        .map((e) => ({ name: e.role === 'contact' ? CONTACT : OFF, time: e.time, context: e.context }));
      const r = await findCycles(named, CONTACT, { middle: OFF });
      const contacts = named.filter((e) => e.name === CONTACT).length;
      const error = r.cycles.length
        ? null
        : contacts === 0
          ? 'No foot strikes: the files have no foot-contact events (RHS, Left Foot Strike, ...) and none were found in force plates.'
          : 'Only one foot strike of each side: a stride is from one strike to the next of the same foot.';
      return { cycles: r.cycles, error };
    }
    const r = await findCycles(list.map((e) => ({ name: e.name, time: e.time, context: e.context })), by);
    return { cycles: r.cycles, error: r.error };
  }

  // Every cycle of `cycles` in time order, with its index and its number among its side's.
  function numbered(cycles) {
    const seen = {};
    return [...cycles]
      .sort((a, b) => a.start - b.start || CONTEXTS.indexOf(a.context) - CONTEXTS.indexOf(b.context))
      .map((c, index) => ({ ...c, index, number: (seen[c.context] = (seen[c.context] ?? 0) + 1) }));
  }

  // The compared trial's cycles, by the same rule from its own events: resolves to { name, model,
  // cycles, error } or null with no comparison; found once per comparison and rule.
  let comparedCycles = null; // { key, promise }
  function compared() {
    const c = comparison?.current;
    if (!c) return Promise.resolve(null);
    if (comparedCycles?.key === c && comparedCycles.by === by) return comparedCycles.promise;
    const promise = (async () => {
      const own = fileEvents(c.model);
      const hasPlates = c.model.files.some((f) => f.capture.forcePlates?.length);
      const found = hasPlates ? (await detectEvents(c.model.files.map((f) => f.capture))).events : [];
      const r = await find([...own, ...found]);
      return { name: c.name, model: c.model, cycles: numbered(r.cycles), error: r.error };
    })();
    comparedCycles = { key: c, by, promise };
    return promise;
  }

  function refresh() {
    const g = ++generation;
    normalised.clear();
    if (!model) return computing;
    const shown = shownEvents();
    computing = find(shown).then(
      ({ cycles, error }) => {
        if (g === generation) {
          current = { by, cycles: numbered(cycles), error, ready: true, events: shown.length };
          foundFrom.set(current, shown);
          hub.emit('change', current);
        }
        return current;
      },
      (err) => {
        if (g === generation) {
          current = { by, cycles: [], error: `The cycles could not be found: ${err.message}`, ready: true, events: shown.length };
          hub.emit('change', current);
        }
        return current;
      },
    );
    return computing;
  }

  // The cycles' sides, in order, each with its cycles.
  const sidesOf = (cycles) => CONTEXTS.map((context) => ({ context, cycles: cycles.filter((c) => c.context === context) })).filter((s) => s.cycles.length);

  // The cycles a group is normalised over: a series of one side (a derived joint's "Right knee",
  // its item's context) over that side's cycles only, where there are any; else all of them.
  const sideCycles = (group, cycles) => {
    const side = group.item?.context;
    const mine = side ? cycles.filter((c) => c.context === side) : [];
    return mine.length ? mine : cycles;
  };

  // Each of `series` ({ values, time, file }) over each side of `cycles`: its `sides`, the C++'s
  // results, one call per file and side.
  async function normaliseAll(series, cycles) {
    const sides = sidesOf(cycles);
    const byFile = new Map();
    for (const s of series) byFile.set(s.file, [...(byFile.get(s.file) ?? []), s]);
    for (const list of byFile.values()) {
      for (const side of sides) {
        const results = await normaliseCycles(list.map((s) => s.values), list[0].time, side.cycles, { points: POINTS });
        list.forEach((s, i) => s.sides.push({ context: side.context, cycles: side.cycles, ...results[i] }));
      }
    }
    for (const s of series) s.sides.sort((a, b) => CONTEXTS.indexOf(a.context) - CONTEXTS.indexOf(b.context));
    return series;
  }

  // Resolves to { group, series: [{ k, label, file, sides: [{ context, cycles, curves, mean, sd,
  // count, min, max, minAt, maxAt }] }], cycles, error, compared, grand } for `group` (a plot
  // group), on the cycles now; compared: the compared trial's { name, error, files (its files'
  // names), series (as series, its match of each by label) } or null; grand: with a compared
  // trial, the grand mean of both trials' means, [{ label, sides: [{ context, mean, sd, count,
  // trials }] }] per series both have, else null.
  async function compute(group) {
    const { cycles, error } = await computing;
    const series = await normaliseAll(ownSeries(model, group).map((s) => ({ ...s, sides: [] })), sideCycles(group, cycles));
    const compared = await comparedOf(group);
    return { group, series, cycles, error, compared, grand: compared && (await grandOf(series, compared.series)) };
  }

  // Per series of this trial and its match in the compared one, per side both have: grandMean.
  async function grandOf(series, other) {
    const out = [];
    for (const s of series) {
      const match = other.find((x) => x.label === s.label);
      const sides = [];
      for (const side of s.sides) {
        const theirs = match?.sides.find((x) => x.context === side.context);
        if (theirs) sides.push({ context: side.context, ...(await grandMean([side.mean, theirs.mean])) });
      }
      if (sides.length) out.push({ label: s.label, sides });
    }
    return out;
  }

  async function comparedOf(group) {
    const c = await compared();
    const match = c && comparison.comparedGroup(group);
    if (!match) return null;
    const own = ownSeries(c.model, { ...match.group, item: { file: match.file } }).map((s) => ({ ...s, sides: [] }));
    return { name: c.name, error: c.error, files: c.model.files.map((f) => f.name), series: await normaliseAll(own, sideCycles(group, c.cycles)) };
  }

  store.on('capture', (m) => {
    model = m;
    by = STRIDES;
    percent.clear();
    current = { by, cycles: [], error: null, ready: false, events: 0 };
    refresh();
  });
  events.on('change', () => {
    if (model) refresh();
  });
  // A comparison opened or closed: the plots' compared ensembles anew.
  comparison?.on('change', () => {
    if (model) refresh();
  });

  return {
    on: hub.on,
    // { by, cycles, error, ready, events }: the cycles now (ready false until the first are found;
    // events: how many events the timeline showed, 0 for a capture with none, where the page
    // offers no cycles).
    get current() {
      return current;
    },
    // Resolves to current once the cycles of the events now are found.
    ready: () => computing,
    get by() {
      return by;
    },
    // The choices of what a cycle is: [{ value, label }]: the strides, then every event name shown
    // on the timeline twice or more, in order of first appearance.
    choices() {
      const counts = new Map();
      for (const e of shownEvents()) counts.set(e.name, (counts.get(e.name) ?? 0) + 1);
      const names = [...counts].filter(([, n]) => n > 1).map(([name]) => ({ value: name, label: `${name} to ${name}` }));
      return [{ value: STRIDES, label: 'Foot strike to foot strike (Left, Right)' }, ...names];
    },
    // Cycles from one event named `name` to the next of its side ('' or STRIDES: strides).
    setBy(name) {
      const next = String(name ?? '');
      if (next === by) return computing;
      by = next;
      return refresh();
    },
    // Resolves to compute(group) for the cycles now, computed once per group and cycles.
    normalised(group) {
      const had = normalised.get(group.id);
      if (had && had.group === group) return had.promise;
      const promise = compute(group);
      normalised.set(group.id, { group, promise });
      return promise;
    },
    // Resolves to `group` and `partner` (partnerOf's: the same series of the other side) on one
    // Left-vs-Right figure: normalised(group)'s, each series' sides the Left group's over the Left
    // cycles and the Right group's over the Right, matched by label; pair: [Left group, Right
    // group]; no compared trial.
    async pair(group, partner) {
      const [a, b] = await Promise.all([this.normalised(group), this.normalised(partner)]);
      const own = (g, s) => s?.sides.filter((x) => x.context === g.item.context) ?? [];
      const series = a.series.map((s) => {
        const match = b.series.find((x) => x.label === s.label);
        const sides = [...own(group, s), ...own(partner, match)].sort((x, y) => CONTEXTS.indexOf(x.context) - CONTEXTS.indexOf(y.context));
        return { ...s, sides };
      });
      const pair = group.item.context === 'Left' ? [group, partner] : [partner, group];
      return { ...a, series, compared: null, pair };
    },
    // Resolves to the cycle table over `groups` (the plotted groups): { by, strides, error, events,
    // at: [{ key, label }] (the events whose values it gives: STRIDE_EVENTS, or a cycle's first
    // event), cycles: [{ number, context, start, end, middle, duration, stance, swing, perMinute,
    // cadence, times: { key: s | null }, series: [{ group, label, heading, unit, min, max, range,
    // minAt, maxAt, at: { key: value | null } }] }] }.
    async table(groups) {
      const now = await computing;
      const { cycles, error, by: was, events: count } = now;
      const from = foundFrom.get(now) ?? [];
      const strides = was === STRIDES;
      const at = strides ? STRIDE_EVENTS : [{ key: 'start', label: was }];
      const rows = cycles.map((c) => ({ ...c, ...cycleTiming(c, strides), times: cycleEvents(c, from, strides), series: [] }));
      for (const group of groups) {
        const r = await this.normalised(group);
        if (r.cycles !== cycles) continue; // the cycles changed meanwhile: a new table follows
        for (const s of r.series) {
          for (const side of s.sides) {
            // The series at every event of its side's cycles, in one call.
            const times = side.cycles.flatMap((c) => at.map((a) => rows[c.index].times[a.key]).filter((t) => t != null));
            const [values] = await valuesAt([s.values], s.time, times);
            let k = 0;
            side.cycles.forEach((c, i) => {
              const min = side.min[i];
              const max = side.max[i];
              const row = rows[c.index];
              const atEvents = Object.fromEntries(at.map((a) => [a.key, row.times[a.key] == null ? null : values[k++]]));
              row.series.push({ group: group.id, label: s.label, item: group.item?.label ?? '', title: group.title ?? '', unit: group.unit ?? '', min, max, range: max - min, minAt: side.minAt[i], maxAt: side.maxAt[i], at: atEvents });
            });
          }
        }
      }
      return { by: was, strides, error, events: count, at, cycles: rows };
    },
    // Whether plot group `id` shows % of cycle; setPercent switches it.
    isPercent: (id) => percent.has(id),
    get percent() {
      return [...percent];
    },
    setPercent(id, on) {
      if (on === percent.has(id)) return;
      if (on) percent.add(id);
      else percent.delete(id);
      hub.emit('mode', id, on);
    },
  };
}
