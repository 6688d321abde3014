// A range snapped to the cycles or the events (issue 27), in the transport's Range form
// (ui/transport.js): a Cycle select sets the range to one cycle, from its first event to the
// next (state/cycles.js: a stride of one foot, or a cycle by name), or to every cycle of a side;
// To events moves the typed start and end each to the nearest event on the timeline (the
// accepted and the pending ones). Either sets the range at once, to the events' own times (the
// loop, the plots, the statistics and the link follow, as a drag on a plot's does), and the
// fields show it.
import { el } from '../dom.js';
import { fixed } from '../format.js';

// [a, b] with each end moved to the nearest of `times` (s, any order): the end to the nearest
// after the start where both would meet one event; null when there are not two distinct times.
export function snapToEvents([a, b], times) {
  const t = [...new Set(times.filter(Number.isFinite))].sort((x, y) => x - y);
  if (t.length < 2) return null;
  const nearest = (x, list) => list.reduce((best, v) => (Math.abs(v - x) < Math.abs(best - x) ? v : best), list[0]);
  const from = nearest(a, t);
  let to = nearest(b, t);
  if (to <= from) to = t.find((v) => v > from) ?? null;
  if (to == null) return [t[t.length - 2], t[t.length - 1]];
  return [from, to];
}

// The ranges the Cycle select offers: each side's every cycle, then each cycle, in time order:
// [{ value, label, range: [a, b] }].
export function cycleRanges(cycles) {
  const sides = ['Left', 'Right', 'General'].map((s) => cycles.filter((c) => c.context === s)).filter((l) => l.length > 1);
  const span = (a, b) => `${fixed(a, 3)}–${fixed(b, 3)} s`;
  return [
    ...sides.map((l) => ({ value: `all:${l[0].context}`, label: `Every ${l[0].context} cycle · ${span(l[0].start, l[l.length - 1].end)}`, range: [l[0].start, l[l.length - 1].end] })),
    ...cycles.map((c) => ({ value: String(c.index), label: `${c.context} ${c.number} · ${span(c.start, c.end)}`, range: [c.start, c.end] })),
  ];
}

// form: the Range form (.range-form, its two number fields the start and the end); playhead;
// cycles: state/cycles.js; events: state/events.js.
export function createRangeSnap(form, { playhead, cycles, events }) {
  const [from, to] = form.querySelectorAll('.range-fields input');
  const row = el('div', 'range-snap');
  const select = el('select', 'range-cycle');
  select.setAttribute('aria-label', 'A cycle as the range');
  const toEvents = el('button', 'btn small range-to-events', 'To events');
  toEvents.type = 'button';
  toEvents.title = 'Move the start and the end each to the nearest event on the timeline';
  row.append(el('span', 'range-label', 'Snap'), select, toEvents);
  form.querySelector('.range-actions')?.before(row);
  let offered = [];

  const eventTimes = () => [...events.events, ...events.pending].map((e) => e.time);
  // The range set, and shown in the fields (the form says the frames it holds).
  function apply(r) {
    playhead.setRange(r);
    from.value = fixed(r[0], 3, '', '');
    to.value = fixed(r[1], 3, '', '');
    from.dispatchEvent(new Event('input', { bubbles: true }));
  }

  function fill() {
    offered = cycleRanges(cycles.current.cycles);
    const none = el('option', null, offered.length ? 'Cycle…' : 'No cycles');
    none.value = '';
    select.replaceChildren(none, ...offered.map((o) => Object.assign(el('option', null, o.label), { value: o.value })));
    select.disabled = !offered.length;
    toEvents.disabled = eventTimes().length < 2;
    row.hidden = !cycles.current.events; // a capture without events: nothing to snap to
  }

  select.addEventListener('change', () => {
    const o = offered.find((x) => x.value === select.value);
    if (o) apply(o.range);
  });
  toEvents.addEventListener('click', () => {
    const r = snapToEvents([from.valueAsNumber, to.valueAsNumber], eventTimes());
    if (r) apply(r);
    select.value = '';
  });
  cycles.on('change', fill);
  events.on('change', fill);
  fill();
  return { fill };
}
