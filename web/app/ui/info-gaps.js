// The Info tab's Gaps section: each body's, marker's and segment's runs of untracked frames (start
// time and frame, length in frames and seconds; of a measurement's other file in its own frames),
// from state/gaps.js. gapsSection(model) -> { title, note, content } for info.js to add, or null
// when nothing in the capture can have gaps.
import { el } from '../dom.js';
import { fixed } from '../format.js';
import { itemGaps } from '../state/gaps.js';

const MAX_ROWS = 500; // beyond that the list says how many it left out

// Length of `frames` rows from row `start`: to the next frame's time where there is one, else
// frames / frequency.
function seconds(times, start, frames, frequency) {
  const end = start + frames;
  if (end < times.length) return times[end] - times[start];
  return Number.isFinite(frequency) && frequency > 0 ? frames / frequency : times[times.length - 1] - times[start];
}

export function gapsSection(model) {
  const gaps = itemGaps(model);
  if (!gaps.size) return null;
  const rows = [];
  let total = 0;
  for (const it of model.items) {
    const f = model.files[it.file];
    const c = f.capture;
    for (const { own, ...inBase } of gaps.get(it.id) ?? []) {
      total++;
      if (rows.length >= MAX_ROWS) continue;
      const g = own ?? inBase; // in the item's own file's rows
      const len = seconds(c.time, g.start, g.frames, f.frequency);
      const frame = String(c.frame?.[g.start] ?? g.start + 1);
      rows.push([it.label, `${fixed(c.time[g.start], 3)} s`, frame, String(g.frames), `${fixed(len, 3)} s`]);
    }
  }
  const withGaps = [...gaps.values()].filter((list) => list.length).length;
  const table = el('table', 'info-table gaps');
  const head = el('tr');
  for (const h of ['Item', 'Starts', 'Frame', 'Frames', 'Length']) head.append(el('th', null, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  for (const r of rows) {
    const tr = el('tr');
    for (const cell of r) tr.append(el('td', null, cell));
    body.append(tr);
  }
  table.append(thead, body);
  const content = total ? table : el('p', 'info-ok', 'None: every body and marker is tracked in every frame.');
  let note = total ? `${total} gap${total === 1 ? '' : 's'} in ${withGaps} of ${gaps.size} items; G and Shift+G seek to the next and previous one.` : '';
  if (total > rows.length) note += ` The first ${rows.length} are listed.`;
  return { title: `Gaps (${total})`, note, content };
}
