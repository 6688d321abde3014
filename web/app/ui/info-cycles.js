// The Info tab's "Cycles" section (issue 27): what a cycle is (a select: strides, or from one
// event name to the next), and the cycle table of state/cycles.js: per cycle its side, start,
// end, duration, cadence (a stride: steps a minute, 120 / duration) or cycles a minute, stance and
// swing % (from the middle event, a foot off); and below it, for one plotted series (a select), its
// min and max in each cycle and where each lies, in % of the cycle, and its range: the C++'s
// extremes of the series' own samples in the cycle (analysis::cycle_extremes), not of the 101
// normalised points (a load read negative peaks at its min: both are shown); then its value at
// each event of the cycle, as Visual3D gives them (a stride's foot strike, opposite foot off and
// strike, foot off; a cycle by name its first event). Each table ends with
// a row per side of its mean ± SD (sample SD) of every column. With no cycles, the
// sentence saying why; a capture with no events at all has no section.
import { el } from '../dom.js';
import { fixed } from '../format.js';
import { CYCLE_COLORS } from '../theme.js';
import { seriesName } from './cycles-csv.js';
import { sideSummary } from '../state/cycles.js';

const RENDER_DELAY_MS = 80; // the plots come and go in bursts (a new capture): one table for them

function headerRow(names) {
  const tr = el('tr');
  for (const h of names) tr.append(el('th', null, h));
  const thead = el('thead');
  thead.append(tr);
  return thead;
}

// The series a table can show: [{ key, group, label, name }] of `groups`' own series.
const seriesChoices = (groups) => groups.flatMap((g) => g.series.filter((s) => s.trial == null).map((s) => ({ key: `${g.id}\u0000${s.label}`, group: g.id, label: s.label, name: seriesName(g, s.label), unit: g.unit ?? '' })));

export function createInfoCycles(container, { store, cycles, plots }) {
  const section = el('section', 'info-section info-cycles');
  section.dataset.section = 'cycles';
  section.dataset.testid = 'info-cycles';
  const title = el('h3', null, 'Cycles');
  const controls = el('div', 'cycle-controls');
  const bySelect = el('select', 'cycle-by');
  bySelect.setAttribute('aria-label', 'What a cycle is');
  const seriesSelect = el('select', 'cycle-table-series');
  seriesSelect.setAttribute('aria-label', 'The series whose values the table shows');
  const byLabel = el('label', 'cycle-control');
  byLabel.append(el('span', null, 'Cycle'), bySelect);
  const seriesLabel = el('label', 'cycle-control');
  seriesLabel.append(el('span', null, 'Series'), seriesSelect);
  controls.append(byLabel);
  const summary = el('p', 'info-note cycle-summary');
  const timing = el('div', 'cycle-timing-box');
  const values = el('div', 'cycle-values-box');
  const valueControls = el('div', 'cycle-controls');
  valueControls.append(seriesLabel);
  section.append(title, controls, summary, timing, valueControls, values);

  let timer = 0;
  let asked = 0;
  let seriesKey = '';
  let last = null; // { table, groups } shown now

  bySelect.addEventListener('change', () => cycles.setBy(bySelect.value));
  seriesSelect.addEventListener('change', () => {
    seriesKey = seriesSelect.value;
    if (last) draw(last.table, last.groups);
  });

  function place() {
    if (section.isConnected) return;
    const after = container.querySelector('[data-section="compare"]') ?? container.querySelector('[data-testid="info-stats"]') ?? container.querySelector('.info-section');
    if (after) after.after(section);
    else container.append(section);
  }

  function fillBy() {
    const choices = cycles.choices();
    bySelect.replaceChildren(...choices.map((c) => Object.assign(el('option', null, c.label), { value: c.value })));
    bySelect.value = cycles.by;
  }

  // A cycle's first two cells: its number and side (a swatch in the side's colour).
  function lead(c) {
    const side = el('td', 'cycle-side-cell');
    const sw = el('span', 'cycle-swatch');
    sw.style.setProperty('--c', CYCLE_COLORS[c.context]);
    side.append(sw, document.createTextNode(c.context));
    return [el('td', 'num', String(c.number)), side];
  }

  // A table of one row per cycle, cells(c) its columns as [number, digits, summed?]; below them,
  // per side of two cycles or more, the mean ± SD of each summed column (not of start and end
  // times; one cycle's row is its own summary).
  function tableOf(className, headers, cycles, cells) {
    const t = el('table', `info-table cycle-table ${className}`);
    const body = el('tbody');
    for (const c of cycles) {
      const tr = el('tr');
      tr.dataset.context = c.context;
      tr.append(...lead(c), ...cells(c).map(([v, digits]) => el('td', 'num', fixed(v, digits))));
      body.append(tr);
    }
    const foot = el('tfoot');
    const first = cycles.length ? cells(cycles[0]) : [];
    for (const side of sideSummary(cycles, (c) => cells(c).map(([v]) => v))) {
      if (side.n < 2) continue;
      const tr = el('tr', 'cycle-summary-row');
      tr.dataset.context = side.context;
      const label = el('th', 'cycle-side-cell');
      label.colSpan = 2;
      label.scope = 'row';
      const sw = el('span', 'cycle-swatch');
      sw.style.setProperty('--c', CYCLE_COLORS[side.context]);
      label.append(sw, document.createTextNode(`${side.context} mean \u00b1 SD (n = ${side.n})`));
      // The mean, and its SD under it (the column stays as narrow as its values).
      const cell = (m, [, d, summed = true]) => {
        const td = el('td', 'num');
        if (!summed) return td;
        if (m.mean == null) td.textContent = '\u2014';
        else td.append(el('span', null, fixed(m.mean, d)), document.createTextNode(' '), el('span', 'cycle-sd', `\u00b1 ${fixed(m.sd, d)}`));
        return td;
      };
      tr.append(label, ...side.columns.map((m, j) => cell(m, first[j])));
      foot.append(tr);
    }
    t.append(headerRow(['#', 'Side', ...headers]), body, foot);
    const box = el('div', 'cycle-table-scroll');
    box.append(t);
    return box;
  }

  function draw(table, groups) {
    const choices = seriesChoices(groups);
    if (!choices.some((c) => c.key === seriesKey)) seriesKey = choices[0]?.key ?? '';
    seriesSelect.replaceChildren(...choices.map((c) => Object.assign(el('option', null, c.name), { value: c.key })));
    seriesSelect.value = seriesKey;
    const chosen = choices.find((c) => c.key === seriesKey);
    timing.replaceChildren();
    values.replaceChildren();
    if (table.error || !table.cycles.length) {
      summary.textContent = table.error ?? 'No cycles.';
      summary.classList.add('cycle-none');
      seriesLabel.hidden = true;
      return;
    }
    summary.classList.remove('cycle-none');
    const per = ['Left', 'Right', 'General'].map((c) => [c, table.cycles.filter((x) => x.context === c).length]).filter(([, n]) => n);
    summary.textContent = `${per.map(([c, n]) => `${n} ${c}`).join(', ')} ${per.length === 1 && per[0][1] === 1 ? 'cycle' : 'cycles'}, from the events on the timeline (detected contacts not yet accepted included).`;
    const rate = table.strides ? 'Cadence (steps/min)' : 'Rate (/min)';
    timing.append(
      tableOf('cycle-timing', ['Start (s)', 'End (s)', 'Duration (s)', rate, 'Stance %', 'Swing %'], table.cycles, (c) => [
        [c.start, 3, false],
        [c.end, 3, false],
        [c.duration, 3],
        [table.strides ? c.cadence : c.perMinute, 1],
        [c.stance, 1],
        [c.swing, 1],
      ]),
    );
    seriesLabel.hidden = !choices.length;
    if (!chosen) {
      values.append(el('p', 'info-note', 'Plot a series (the Channels tab) to see its values in each cycle.'));
      return;
    }
    const unit = chosen.unit ? ` (${chosen.unit})` : '';
    values.append(
      el('p', 'info-note', `Of ${chosen.name}'s own samples in each cycle (not its 101 points over the cycle): the least and greatest value, and where each lies, in % of the cycle.`),
      tableOf('cycle-values', [`Min${unit}`, 'Min at %', `Max${unit}`, 'Max at %', `Range${unit}`], table.cycles, (c) => {
        const v = c.series.find((x) => x.group === chosen.group && x.label === chosen.label);
        return [[v?.min, 2], [v?.minAt, 1], [v?.max, 2], [v?.maxAt, 1], [v?.range, 2]];
      }),
    );
    const at = table.at ?? [];
    if (!at.length) return;
    values.append(
      el('p', 'info-note', `${chosen.name}${unit} at each event of the cycle, between its samples linearly in time as its curve over the cycle is (— where the cycle has no such event, or the series a gap there).`),
      tableOf('cycle-at-events', at.map((a) => `At ${a.label}`), table.cycles, (c) => {
        const v = c.series.find((x) => x.group === chosen.group && x.label === chosen.label);
        return at.map((a) => [v?.at?.[a.key], 2]);
      }),
    );
  }

  async function render() {
    clearTimeout(timer);
    if (!store.model) return;
    place();
    const mine = ++asked;
    const groups = plots.groups();
    let table;
    try {
      table = await cycles.table(groups);
    } catch (err) {
      table = { by: cycles.by, strides: false, events: 1, cycles: [], error: `The cycle table could not be made: ${err?.message ?? err}` };
    }
    if (mine !== asked) return;
    fillBy();
    last = { table, groups };
    section.hidden = !table.events; // a capture without events (a drone's): no section of cycles
    draw(table, groups);
    section.dataset.ready = '1';
  }
  const later = () => {
    clearTimeout(timer);
    delete section.dataset.ready;
    timer = setTimeout(render, RENDER_DELAY_MS);
  };

  store.on('capture', () => {
    delete section.dataset.ready;
    section.hidden = true;
    timing.replaceChildren();
    values.replaceChildren();
    summary.textContent = 'Finding the cycles…';
    place();
  });
  cycles.on('change', later);
  plots.on(later);
  return { render, get table() {
    return last?.table ?? null;
  } };
}
