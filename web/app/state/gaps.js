// Gaps: the runs of frames in which a body, marker or segment is not tracked, per item of the open
// model (every file of a measurement), and the gaps the timeline and the gap keys follow (the
// followed item's, else the plotted items', else every item's). Rows are indices into the time
// base's capture.time; a gap is { start, frames }, and a gap of another file's item also has
// `own`: { start, frames } in that file's own rows.

const cache = new WeakMap(); // model -> Map(item id -> gaps)

function runsOfZero(tracked) {
  const out = [];
  let start = -1;
  for (let i = 0; i < tracked.length; i++) {
    if (!tracked[i]) {
      if (start < 0) start = i;
    } else if (start >= 0) {
      out.push({ start, frames: i - start });
      start = -1;
    }
  }
  if (start >= 0) out.push({ start, frames: tracked.length - start });
  return out;
}

// A gap of another file's samples in the time base's rows: from the time-base frame nearest its
// first sample's time to the one nearest its last's (at least one frame), its own rows kept.
function inBase(model, file, own) {
  const t = model.files[file].time;
  const start = model.sampleAt(model.base, t[own.start]);
  const last = model.sampleAt(model.base, t[own.start + own.frames - 1]);
  return { start, frames: Math.max(1, last - start + 1), own };
}

// Map(item id -> [{ start, frames[, own] }]) for every body, marker and segment of the model, of
// every file (computed once).
export function itemGaps(model) {
  let map = cache.get(model);
  if (map) return map;
  map = new Map();
  for (const it of model.items) {
    const c = model.files[it.file].capture;
    const data = { body: c.bodies, marker: c.markers, segment: c.segments }[it.type]?.[it.index];
    if (!data?.tracked) continue;
    const runs = runsOfZero(data.tracked);
    map.set(it.id, it.file === model.base ? runs : runs.map((g) => inBase(model, it.file, g)));
  }
  cache.set(model, map);
  return map;
}

// The items whose gaps the timeline and the keys follow: the followed one, else those with a
// plot shown, else all of them; never the items never tracked. isVisible(groupId) is the store's.
export function gapItems(model, follow, isVisible) {
  // A never-tracked item is one gap from start to end: it would hide every other gap.
  const withGaps = model.items.filter((it) => !it.never && itemGaps(model).has(it.id));
  const followed = withGaps.find((it) => it.id === follow);
  if (followed) return [followed];
  const plotted = withGaps.filter((it) => it.groups.some((g) => isVisible(g.id)));
  return plotted.length ? plotted : withGaps;
}

// The gaps of those items merged where they overlap or touch: [{ start, frames }] by start.
export function mergedGaps(model, items) {
  const all = items.flatMap((it) => itemGaps(model).get(it.id) ?? []).sort((a, b) => a.start - b.start);
  const out = [];
  for (const g of all) {
    const last = out[out.length - 1];
    if (last && g.start <= last.start + last.frames) last.frames = Math.max(last.frames, g.start + g.frames - last.start);
    else out.push({ ...g });
  }
  return out;
}

// The rows where a gap of those items starts, ascending, each once.
export function gapStarts(model, items) {
  const rows = new Set(items.flatMap((it) => (itemGaps(model).get(it.id) ?? []).map((g) => g.start)));
  return [...rows].sort((a, b) => a - b);
}

// The next (dir > 0) or previous (dir < 0) of the ascending rows `starts` from row `index`, or -1.
export function gapStartFrom(starts, index, dir) {
  if (dir > 0) return starts.find((s) => s > index) ?? -1;
  for (let k = starts.length - 1; k >= 0; k--) if (starts[k] < index) return starts[k];
  return -1;
}
