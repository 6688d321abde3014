// Comparing two trials, the page's side: a Compare… button beside Open file (its own file
// chooser), and while a comparison is open a bar over the 3D view with the compared file's name,
// the alignment (start, an event both files have, or an offset), the offset in seconds as a number
// and a slider, and a close button. open() is the one way in (button, Alt/Shift-drop, the API).
import '../styles/compare.css';
import { el } from '../dom.js';
import { errorSentence, isCancel } from './open.js';
import { sourceName } from '../state/source.js';

// The names of events present in both models (the open one's order).
function commonEvents(main, cmp) {
  const names = (m) => new Set(m.files.flatMap((f) => (f.capture.events ?? []).map((e) => e.name)));
  const theirs = names(cmp);
  return [...names(main)].filter((n) => theirs.has(n));
}

const alignValue = (align) => (align === 'start' ? 'start' : align?.event != null ? `event:${align.event}` : 'offset');

// The bar's controls, built once; show(cmp) fills them for a comparison, hide() takes it away.
function createBar(parent, { comparison, store, notice }) {
  const bar = el('div', 'compare-bar');
  bar.hidden = true;
  bar.setAttribute('role', 'group');
  bar.setAttribute('aria-label', 'Comparison');
  const name = el('span', 'compare-name');
  const align = el('select', 'compare-align');
  align.title = 'Align the compared trial: both starts together, one event of both at the same time, or an offset';
  align.setAttribute('aria-label', 'Align by');
  const number = el('input', 'compare-offset');
  Object.assign(number, { type: 'number', step: '0.01', title: 'Offset in seconds: compared time = time − offset' });
  number.setAttribute('aria-label', 'Offset (s)');
  const slider = el('input', 'compare-slider');
  Object.assign(slider, { type: 'range', step: '0.005', title: 'Drag the offset' });
  slider.setAttribute('aria-label', 'Offset slider');
  const close = el('button', 'compare-close', '×');
  Object.assign(close, { type: 'button', title: 'Stop comparing' });
  close.setAttribute('aria-label', 'Stop comparing');
  const offsetLabel = el('label', 'compare-field');
  offsetLabel.append(el('span', 'compare-label', 'Offset'), number, el('span', 'compare-unit', 's'), slider);
  const alignLabel = el('label', 'compare-field');
  alignLabel.append(el('span', 'compare-label', 'Align'), align);
  bar.append(el('span', 'compare-label', 'Compared'), name, alignLabel, offsetLabel, close);
  parent.append(bar);

  const setOffset = (v) => {
    if (v !== '' && Number.isFinite(Number(v))) comparison.setOffset(Number(v));
  };
  number.addEventListener('input', () => setOffset(number.value));
  slider.addEventListener('input', () => setOffset(slider.value));
  close.addEventListener('click', () => comparison.close());
  align.addEventListener('change', () => {
    const v = align.value;
    try {
      comparison.setAlign(v === 'start' ? 'start' : v.startsWith('event:') ? { event: v.slice(6) } : { offset: comparison.current.offset });
    } catch (err) {
      notice.show('Could not align the trials', errorSentence(err), 'error');
    }
  });

  function showOffset(offset) {
    const text = String(Math.round(offset * 1e4) / 1e4);
    if (document.activeElement !== number) number.value = text;
    slider.value = String(offset);
  }

  return {
    show(cmp) {
      name.textContent = cmp.name;
      name.title = cmp.model.files.map((f) => f.name).join(', ');
      align.replaceChildren(el('option', null, 'Start'), ...commonEvents(store.model, cmp.model).map((n) => el('option', null, `Event ${n}`)), el('option', null, 'Offset'));
      const opts = [...align.options];
      opts[0].value = 'start';
      opts.slice(1, -1).forEach((o, k) => (o.value = `event:${commonEvents(store.model, cmp.model)[k]}`));
      opts[opts.length - 1].value = 'offset';
      align.value = alignValue(cmp.align);
      if (align.value === '') align.value = 'offset';
      // The slider spans either trial's length each way around the alignment's offset.
      const span = Math.max(store.model.duration, cmp.model.duration, 1);
      slider.min = String(cmp.offset - span);
      slider.max = String(cmp.offset + span);
      showOffset(cmp.offset);
      bar.hidden = false;
    },
    showOffset(offset) {
      align.value = 'offset';
      showOffset(offset);
    },
    hide: () => (bar.hidden = true),
  };
}

// button: where the Compare… button goes (after it); viewport: the 3D view, which holds the bar.
export function createCompareUi({ after, viewport, comparison, store, notice }) {
  const button = el('button', 'btn compare-btn');
  button.type = 'button';
  button.id = 'compare-button';
  button.title = 'Open a second capture to compare with this one (or drop it with Alt or Shift held)';
  button.append(el('span', 'label', 'Compare…'));
  const input = el('input');
  Object.assign(input, { type: 'file', id: 'compare-input', accept: '.tsv,.txt,text/tab-separated-values,text/plain', multiple: true, hidden: true });
  after.after(button, input);
  const bar = createBar(viewport, { comparison, store, notice });
  document.body.classList.toggle('comparing', false);

  // Opens `source` to compare (a File, URL or an array: one measurement); on failure shows why
  // and rejects, and the comparison open before stays.
  async function open(source, { align } = {}) {
    const name = Array.isArray(source) ? (source.length === 1 ? sourceName(source[0]) : `${source.length} files`) : sourceName(source);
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
