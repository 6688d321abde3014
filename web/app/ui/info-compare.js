// The Info tab's "Comparison" section while a second trial is compared (state/compare.js): the
// compared file, the alignment and offset, what matched and what did not (unmatched items are
// drawn as ghosts but have no dashed plots), and per matched series the mean and max |difference|
// over the selected range (or the whole capture), at the open capture's frames.
import { el } from '../dom.js';
import { fixed } from '../format.js';

const RENDER_DELAY_MS = 120; // while the offset is dragged, the table follows at this pace

// A plain description of an alignment.
export function alignText(align, scale = 1) {
  if (align === 'start') return 'Start (both starts together)';
  if (Array.isArray(align?.events)) {
    const [a, b] = align.events;
    return `Cycle “${a}” – “${b}” normalised to 0–100 % in both (compared time × ${scale.toFixed(3)})`;
  }
  if (align?.event != null) return `Event “${align.event}”${align.compareEvent != null ? ` / “${align.compareEvent}”` : ''} at the same time`;
  return 'Offset';
}

function kvTable(rows) {
  const t = el('table', 'info-table kv');
  const body = el('tbody');
  for (const [k, v] of rows) {
    const tr = el('tr');
    tr.append(el('td', null, k), el('td', null, v));
    body.append(tr);
  }
  t.append(body);
  return t;
}

function diffTable(diffs) {
  const t = el('table', 'info-table info-compare');
  const head = el('tr');
  for (const h of ['Item', 'Series', 'Mean |Δ|', 'Max |Δ|', 'Frames']) head.append(el('th', null, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  for (const d of diffs) {
    const tr = el('tr');
    const unit = d.unit ? ` ${d.unit}` : '';
    tr.append(
      el('td', null, d.item),
      el('td', null, `${d.title || d.quantity} ${d.series}`),
      el('td', 'num', fixed(d.mean, 2, unit)),
      el('td', 'num', fixed(d.max, 2, unit)),
      el('td', 'num', String(d.frames)),
    );
    body.append(tr);
  }
  t.append(thead, body);
  return t;
}

export function createInfoCompare(container, { store, playhead, comparison }) {
  let timer = 0;

  function render() {
    clearTimeout(timer);
    container.querySelector('[data-section="compare"]')?.remove();
    const cmp = comparison.current;
    if (!cmp || !store.model) return;
    const range = playhead.range;
    const s = el('section', 'info-section');
    s.dataset.section = 'compare';
    s.append(el('h3', null, 'Comparison'));
    const files = cmp.model.files.map((f) => f.name).join(', ');
    const unmatched = cmp.unmatched.map((it) => it.label);
    s.append(
      kvTable([
        ['Compared', files],
        ['Aligned by', alignText(cmp.align, cmp.scale)],
        ['Offset', cmp.scale === 1 ? `${fixed(cmp.offset, 3)} s (compared time = time − offset)` : `${fixed(cmp.offset, 3)} s at “${cmp.align.events[0]}”`],
        ['Over', range ? `the range ${fixed(range[0], 3)} – ${fixed(range[1], 3)} s` : 'the whole capture'],
        ['Matched by name', String(cmp.matches.filter((m) => m.main.type !== 'channel').length)],
        ['Unmatched', unmatched.length ? `${unmatched.join(', ')} (drawn as ghosts, not plotted)` : 'none'],
      ]),
    );
    const diffs = comparison.differences(range);
    if (diffs.length) s.append(diffTable(diffs));
    else s.append(el('p', 'info-note', 'No body, segment or marker of the compared trial has the name of one here.'));
    const after = container.querySelector('[data-section="files"]') ?? container.querySelector('.info-section');
    if (after) after.after(s);
    else container.append(s);
  }

  const later = () => {
    clearTimeout(timer);
    timer = setTimeout(render, RENDER_DELAY_MS);
  };
  comparison.on('change', render);
  comparison.on('offset', later);
  let lastRange = '';
  playhead.on('state', (st) => {
    const key = st.range ? st.range.join(',') : '';
    if (key === lastRange) return;
    lastRange = key;
    if (comparison.current) later();
  });
  return { render };
}
