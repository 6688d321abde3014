// The Info tab's Contacts section (issue 28): each force plate's contacts as the C++ gives them
// (state/plate-load.js keeps plateContacts' figures: a stretch of vertical load 20 N above the
// baseline, 50 ms or longer, peaking at 100 N or more): start, end, duration, peak vertical force
// (and in body weights where a weight is known), time to peak, impulse, the average and the
// steepest loading rate between 20 % and 80 % of the first peak. A click on a row seeks to its
// start. Its CSV (contactsCsv) is `sixdof contacts`'s, column for column.
import { el } from '../dom.js';
import { fixed } from '../format.js';
import { plateLoad } from '../state/plate-load.js';
import { field, num } from './csv.js';
import { download } from './export.js';

const MAX_ROWS = 500; // beyond that the table says how many it left out; the CSV has them all

const CSV_HEADER = 'file,plate,contact,start_s,end_s,duration_s,peak_N,peak_BW,time_to_peak_s,impulse_Ns,first_peak_N,first_peak_time_s,' +
  'loading_rate_N_s,loading_rate_max_N_s,loading_rate_BW_s,loading_rate_max_BW_s';
const CSV_FIGURES = ['start', 'end', 'duration', 'peak', 'peakBW', 'timeToPeak', 'impulse', 'firstPeak', 'firstPeakTime',
  'loadingRate', 'loadingRateMax', 'loadingRateBW', 'loadingRateMaxBW'];

// Every plate of `model` as { item, file (its file's name), name (the plate's, as the file gives
// it), load (plateLoad) }, in the model's order.
function plates(model) {
  return model.items.filter((it) => it.type === 'plate').map((item) => {
    const f = model.files?.[item.file];
    const c = f?.capture ?? model.capture;
    const plate = c.forcePlates[item.index];
    return { item, file: f?.name ?? model.source?.name ?? '', name: plate.name || item.label, load: plateLoad(c, plate) };
  });
}

// The contacts of every plate of `model` as `sixdof contacts` writes them: a row per contact, each
// number its shortest round-trip text, empty for NaN (the BW columns without a body weight).
export function contactsCsv(model) {
  const out = [CSV_HEADER];
  for (const p of plates(model)) {
    p.load.contacts.forEach((c, k) => out.push([field(p.file), field(p.name), k + 1, ...CSV_FIGURES.map((f) => num(c[f]))].join(',')));
  }
  return out.join('\n') + '\n';
}

// { title, note, content } for info.js to add, or null without a force plate. seek(t): the
// playhead's; fileBase: what the CSV's name starts with.
export function contactsSection(model, { seek, fileBase }) {
  const list = plates(model);
  if (!list.length) return null;
  const total = list.reduce((n, p) => n + p.load.contacts.length, 0);
  const bw = list.some((p) => p.load.contacts.some((c) => Number.isFinite(c.peakBW)));
  const content = el('div', 'contacts');
  for (const p of list) if (p.load.error) content.append(el('p', 'info-note', p.load.error));
  if (!total) return { title: 'Contacts (0)', note: '', content };
  const csv = el('button', 'btn small', 'CSV');
  csv.type = 'button';
  csv.title = 'Every contact of every plate, as sixdof contacts writes them';
  csv.dataset.field = 'contacts-csv';
  csv.addEventListener('click', () => download(new Blob([contactsCsv(model)], { type: 'text/csv' }), `${fileBase}_contacts.csv`));
  const tools = el('div', 'contacts-tools');
  tools.append(csv);
  // Units in the head, numbers alone in the cells: ten columns fit a 1280 px page's panel.
  const headers = ['Plate', '#', 'Start s', 'End s', 'Duration s', 'Peak N', ...(bw ? ['Peak BW'] : []), 'Time to peak s', 'Impulse N·s',
    'Loading rate kN/s', 'Max rate kN/s'];
  const t = el('table', 'info-table contacts-table');
  const head = el('tr');
  for (const h of headers) head.append(el('th', null, h));
  const thead = el('thead');
  thead.append(head);
  const body = el('tbody');
  let rows = 0;
  // A plate by its own name where no other has it (the item's label, a measurement's file name
  // and all, would widen the table past the panel); the row's title gives the whole label.
  const names = list.map((p) => p.name);
  for (const p of list) {
    const shown = names.indexOf(p.name) === names.lastIndexOf(p.name) ? p.name : p.item.label;
    p.load.contacts.forEach((c, k) => {
      if (rows++ >= MAX_ROWS) return;
      const tr = el('tr');
      tr.title = `${p.item.label}: go to its start`;
      const cells = [shown, String(k + 1), fixed(c.start, 3), fixed(c.end, 3), fixed(c.duration, 3), fixed(c.peak, 0),
        ...(bw ? [fixed(c.peakBW, 2)] : []), fixed(c.timeToPeak, 3), fixed(c.impulse, 1), fixed(c.loadingRate / 1000, 1), fixed(c.loadingRateMax / 1000, 1)];
      for (const cell of cells) tr.append(el('td', null, cell));
      tr.addEventListener('click', () => seek(c.start));
      body.append(tr);
    });
  }
  t.append(thead, body);
  const scroll = el('div', 'contacts-scroll');
  scroll.append(t);
  content.append(tools, scroll);
  let note = 'Stretches of vertical load 20 N above the plate\'s baseline, 50 ms or longer, peaking at 100 N or more; loading rates between 20 % and 80 % of the first peak.';
  if (total > MAX_ROWS) note += ` The first ${MAX_ROWS} are listed; the CSV has all ${total}.`;
  return { title: `Contacts (${total})`, note, content };
}
