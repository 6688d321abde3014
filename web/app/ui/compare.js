// Comparing two trials, the page's side: a Compare… button beside Open file (its own file
// chooser), and while a comparison is open a bar over the 3D view that is also the comparison's
// legend (a solid line and the open trial's name, vs a dashed line and the compared one's: the
// compared trial is dashed in the plots and outlined dashed in 3D), the alignment (start, an event both files have, a cycle between two events normalised 0-100 %,
// or an offset), the offset in seconds as a number and a slider, the cycle's % at the playhead,
// and a close button. open() is the one way in (button, Alt/Shift-drop, the API).
import '../styles/compare.css';
import { el } from '../dom.js';
import { errorSentence, isCancel } from './open.js';
import { openingName } from '../state/source.js';
import { onReadout } from '../state/readout.js';

// The names of events present in both models (the open one's order).
function commonEvents(main, cmp) {
  const names = (m) => new Set(m.files.flatMap((f) => (f.capture.events ?? []).map((e) => e.name)));
  const theirs = names(cmp);
  return [...names(main)].filter((n) => theirs.has(n));
}

const SEP = '\u0000';
const alignValue = (align) =>
  align === 'start' ? 'start' : Array.isArray(align?.events) ? `cycle:${align.events.join(SEP)}` : align?.event != null ? `event:${align.event}` : 'offset';

// The alignment an option's value stands for ('offset': the current offset, as it is).
function alignFor(value, offset) {
  if (value === 'start') return 'start';
  if (value.startsWith('event:')) return { event: value.slice(6) };
  if (value.startsWith('cycle:')) return { events: value.slice(6).split(SEP) };
  return { offset };
}

// The select's options: Start, Event E per common event, Cycle A–B per pair in order, Offset.
function alignOptions(events) {
  const opt = (value, text) => Object.assign(el('option', null, text), { value });
  const cycles = events.flatMap((a, i) => events.slice(i + 1).map((b) => opt(`cycle:${a}${SEP}${b}`, `Cycle ${a}–${b}`)));
  return [opt('start', 'Start'), ...events.map((n) => opt(`event:${n}`, `Event ${n}`)), ...cycles, opt('offset', 'Offset')];
}

// The bar's controls, built once; show(cmp) fills them for a comparison, hide() takes it away.
function createBar(parent, { comparison, store, playhead, notice }) {
  const bar = el('div', 'compare-bar');
  bar.hidden = true;
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', 'Comparison');
  const own = el('span', 'compare-own');
  const name = el('span', 'compare-name');
  const sample = (kind) => el('span', `compare-sample ${kind}`);
  const align = el('select', 'compare-align');
  align.title = 'Align the compared trial: both starts together, one event of both at the same time, or an offset';
  align.setAttribute('aria-label', 'Align by');
  const number = el('input', 'compare-offset');
  Object.assign(number, { type: 'number', step: '0.01', title: 'Offset in seconds: compared time = time − offset' });
  number.setAttribute('aria-label', 'Offset (s)');
  const slider = el('input', 'compare-slider');
  Object.assign(slider, { type: 'range', step: '0.005', title: 'Drag the offset' });
  slider.setAttribute('aria-label', 'Offset slider');
  const cycle = el('span', 'compare-cycle');
  cycle.title = 'Where the playhead is in the cycle (0–100 % from its first event to its second, in both trials)';
  const close = el('button', 'compare-close', '×');
  Object.assign(close, { type: 'button', title: 'Stop comparing' });
  close.setAttribute('aria-label', 'Stop comparing');
  const offsetLabel = el('label', 'compare-field');
  offsetLabel.append(el('span', 'compare-label', 'Offset'), number, el('span', 'compare-unit', 's'), slider);
  const alignLabel = el('label', 'compare-field');
  alignLabel.append(el('span', 'compare-label', 'Align'), align);
  const legend = el('span', 'compare-legend');
  legend.append(sample('solid'), own, el('span', 'compare-label', 'vs'), sample('dashed'), name);
  bar.append(legend, alignLabel, offsetLabel, cycle, close);
  parent.append(bar);

  const setOffset = (v) => {
    if (v !== '' && Number.isFinite(Number(v))) comparison.setOffset(Number(v));
  };
  number.addEventListener('input', () => setOffset(number.value));
  slider.addEventListener('input', () => setOffset(slider.value));
  close.addEventListener('click', () => comparison.close());
  align.addEventListener('change', () => {
    try {
      comparison.setAlign(alignFor(align.value, comparison.current.offset));
    } catch (err) {
      notice.show('Could not align the trials', errorSentence(err), 'error');
    }
  });

  // The cycle's % at main time t, when the alignment is a cycle.
  function showCycle(t) {
    const pct = comparison.cyclePercent(t);
    cycle.hidden = pct === null;
    if (pct !== null) cycle.textContent = `${pct.toFixed(0)} %`;
  }
  onReadout(playhead, (i, t) => {
    if (!bar.hidden) showCycle(t);
  });

  function showOffset(offset) {
    const text = String(Math.round(offset * 1e4) / 1e4);
    if (Number(number.value) !== offset || number.value === '') number.value = text; // not while it is typed
    slider.value = String(offset);
  }

  return {
    show(cmp) {
      own.textContent = store.model.name;
      own.title = `Solid: ${store.model.files.map((f) => f.name).join(', ')}, the open trial`;
      name.textContent = cmp.name;
      name.title = `Dashed: ${cmp.model.files.map((f) => f.name).join(', ')}, the compared trial`;
      align.replaceChildren(...alignOptions(commonEvents(store.model, cmp.model)));
      align.value = alignValue(cmp.align);
      if (align.value === '') align.value = 'offset';
      // The slider spans either trial's length each way around the alignment's offset.
      const span = Math.max(store.model.duration, cmp.model.duration, 1);
      slider.min = String(cmp.offset - span);
      slider.max = String(cmp.offset + span);
      showOffset(cmp.offset);
      showCycle(playhead.time);
      bar.hidden = false;
    },
    showOffset(offset) {
      if (!align.value.startsWith('cycle:')) align.value = 'offset'; // a cycle stays normalised, shifted
      showOffset(offset);
    },
    hide: () => (bar.hidden = true),
  };
}

// The button's icon: a trial and its dashed twin.
function compareIcon() {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('class', 'icon');
  svg.setAttribute('viewBox', '0 0 24 24');
  svg.setAttribute('aria-hidden', 'true');
  for (const [cx, dash] of [[9, null], [15, '3 2.2']]) {
    const c = document.createElementNS(ns, 'circle');
    for (const [k, v] of Object.entries({ cx, cy: 12, r: 6, fill: 'none', stroke: 'currentColor', 'stroke-width': 2 })) c.setAttribute(k, String(v));
    if (dash) c.setAttribute('stroke-dasharray', dash);
    svg.append(c);
  }
  return svg;
}

// after: the element the Compare… button goes after; viewport: the 3D view, which holds the bar.
export function createCompareUi({ after, viewport, comparison, store, playhead, notice }) {
  const button = el('button', 'btn compare-btn');
  button.type = 'button';
  button.id = 'compare-button';
  button.title = 'Open a second capture to compare with this one (or drop it with Alt or Shift held)';
  button.setAttribute('aria-label', 'Compare…');
  button.append(compareIcon(), el('span', 'label', 'Compare…'));
  const input = el('input');
  Object.assign(input, { type: 'file', id: 'compare-input', accept: '.tsv,.txt,text/tab-separated-values,text/plain', multiple: true, hidden: true });
  after.after(button, input);
  const bar = createBar(viewport, { comparison, store, playhead, notice });

  // Opens `source` to compare (a File, URL or an array: one measurement); on failure shows why
  // and rejects, and the comparison open before stays.
  async function open(source, { align } = {}) {
    const name = openingName(source);
    button.disabled = true;
    try {
      return await comparison.open(source, { align });
    } catch (err) {
      if (!isCancel(err)) notice.show(`Could not compare “${name}”`, errorSentence(err), 'error');
      throw err;
    } finally {
      button.disabled = false;
    }
  }

  button.addEventListener('click', () => input.click());
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    if (files.length) open(files.length > 1 ? files : files[0]).catch(() => null);
    input.value = '';
  });
  comparison.on('change', (cmp) => {
    document.body.classList.toggle('comparing', !!cmp);
    if (cmp) bar.show(cmp);
    else bar.hide();
  });
  comparison.on('offset', (s) => bar.showOffset(s));

  return { open };
}
