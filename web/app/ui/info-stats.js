// The Info tab's statistics: min, max, range, mean, SD, RMS, the times of min and max, tracked
// share and longest gap of every series of the plots shown (derived series and the file's own),
// over the selected range or the whole capture, computed by the C++ analysis (seriesStatistics).
import { seriesStatistics } from '../../lib/index.js';
import { el } from '../dom.js';
import { fixed, reading } from '../format.js';
import { derivedGroup, derivedGroups } from '../state/derived.js';

const MAX_GROUPS = 24; // a range drag stays cheap with every plot shown; past it a note says so

// Frames [begin, end) of `time` (increasing) within [t0, t1]; the whole base for null.
export function rangeFrames(time, range) {
  const n = time.length;
  if (!range) return [0, n];
  const lower = (t) => {
    let lo = 0;
    let hi = n;
    while (lo < hi) {
      const mid = (lo + hi) >> 1;
      if (time[mid] < t) lo = mid + 1;
      else hi = mid;
    }
    return lo;
  };
  const begin = lower(range[0]);
  let end = lower(range[1]);
  while (end < n && time[end] <= range[1]) end++;
  return [begin, Math.max(begin, end)];
}

// The plot groups shown: the derived series (what the user added, listed first so that a cap
// never drops them), then the file's visible ones.
function shownGroups(store) {
  const m = store.model;
  if (!m) return [];
  return [...store.derived.flatMap(derivedGroups), ...m.groups.filter((g) => store.isVisible(g.id))];
}

// A group by a derived SPEC, a group id, or an item's label (with a quantity where it has several).
function findGroup(store, key, quantity) {
  const m = store.model;
  if (!m) return null;
  const derived = store.derived.findIndex((d) => d.spec === key || d.label === key);
  if (derived >= 0) return derivedGroup(store.derived[derived], derived);
  return m.groups.find((g) => g.id === key || (g.item.label === key && (!quantity || g.quantity === quantity))) ?? null;
}

// { title, unit, range, series: [{ label, ...SeriesStatistics }] } of one group over the range.
async function groupStats(model, group, range) {
  const time = model.files[group.item?.file ?? model.base]?.time ?? model.capture.time; // the series' own file's
  const [begin, end] = rangeFrames(time, range);
  const series = group.statsSeries ?? group.series; // a gap-filled column whole (state/filled.js)
  const stats = await seriesStatistics(series.map((s) => s.values), time, { begin, end });
  // A derived label names its unit, except a relative pose's two plots' (derivedGroups: a title).
  const named = group.quantity === 'derived' && !group.title;
  const title = named ? group.item.label : `${group.item.label}, ${group.title || group.quantity}`;
  return {
    title,
    unit: named ? '' : group.unit,
    range: range ? [...range] : null,
    frames: end - begin,
    series: series.map((s, k) => ({ label: s.label, ...stats[k] })),
  };
}

// For window.viewer.stats(key, quantity): resolves to groupStats of that group over the
// playhead's range, or null when no group has that SPEC, id or label.
export async function statsFor({ store, playhead }, key, quantity) {
  const group = findGroup(store, String(key ?? ''), quantity);
  return group ? groupStats(store.model, group, playhead.range) : null;
}

const HEAD = ['Series', 'Min', 'Max', 'Range', 'Mean', 'SD', 'RMS', 'At min', 'At max', 'Tracked', 'Longest gap'];

function statsTable(result) {
  const t = el('table', 'info-table info-stats');
  const tr = el('tr');
  for (const h of HEAD) tr.append(el('th', null, h));
  const thead = el('thead');
  thead.append(tr);
  const tbody = el('tbody');
  for (const s of result.series) {
    const row = el('tr');
    const gap = s.longestGap ? `${s.longestGap} fr (${fixed(s.longestGapSeconds, 3)} s)` : 'none';
    const cells = [
      s.label,
      reading(s.min),
      reading(s.max),
      reading(s.range),
      reading(s.mean),
      reading(s.sd),
      reading(s.rms),
      fixed(s.timeOfMin, 3, ' s'),
      fixed(s.timeOfMax, 3, ' s'),
      `${fixed(100 * s.trackedShare, 1)}%`,
      gap,
    ];
    for (const c of cells) row.append(el('td', null, c));
    tbody.append(row);
  }
  t.append(thead, tbody);
  const scroll = el('div', 'info-stats-scroll');
  scroll.append(t);
  return scroll;
}

// element: the section, for info.js to place; it refreshes itself when the plots shown, the
// derived series or the range change.
export function createInfoStats({ store, playhead }) {
  const element = el('section', 'info-section info-stats-section');
  element.dataset.testid = 'info-stats';
  let generation = 0;
  let timer = 0;

  async function refresh() {
    const mine = ++generation;
    const m = store.model;
    const shown = shownGroups(store);
    const groups = shown.slice(0, MAX_GROUPS);
    const range = playhead.range;
    let results;
    try {
      results = m ? await Promise.all(groups.map((g) => groupStats(m, g, range))) : [];
    } catch (err) {
      results = err;
    }
    if (mine !== generation) return;
    const where = range ? `${fixed(range[0], 3)} – ${fixed(range[1], 3)} s` : 'whole capture';
    const children = [el('h3', null, `Statistics (${where})`)];
    if (results instanceof Error) children.push(el('p', 'info-note', `Statistics could not be computed: ${results.message}`));
    else if (!results.length) children.push(el('p', 'info-note', 'No plot is shown: show one or add a derived series.'));
    else if (shown.length > groups.length) {
      const more = `The first ${groups.length} of the ${shown.length} plots shown (derived series first); hide some in Channels to see the others here.`;
      children.push(el('p', 'info-note info-stats-cut', more));
    }
    for (const r of results instanceof Error ? [] : results) {
      const unit = r.unit ? ` (${r.unit})` : '';
      const title = el('h4', 'info-stats-title', `${r.title}${unit}`);
      children.push(title, statsTable(r));
    }
    element.replaceChildren(...children);
    element.dataset.ready = String(mine);
  }

  const schedule = () => {
    clearTimeout(timer);
    timer = setTimeout(refresh, 120);
  };
  store.on('capture', schedule);
  store.on('visible', schedule);
  store.on('derived', schedule);
  playhead.on('state', schedule);
  return { element, refresh };
}
