// The events on the timeline (state/events.js): a mark per event at its time, in its side's
// colour (theme.js sideColor), a strike's head on top, an off's below (other events a dot),
// the pending group lighter and dashed; its name, side, time and source in the tooltip (text, never
// HTML: names are the user's). A click selects an event and seeks there; a drag moves it, snapped to
// the frames of the time base, with the playhead following so the frame under it shows, and is one
// edit (one undo step) on release. Mouse, pen and touch alike (pointer events, pointer capture).
//
// The marks are built once per change of the list, the selection or the theme, never per frame:
// the timeline's knob moves every frame and must not lay them out again.
import { nearestSample } from '../../lib/nearest.js';
import { fixed, timeSpan } from '../format.js';
import { onThemeChange, sideColor } from '../theme.js';

const DRAG_PX = 4; // a press that moves less is a click

const SOURCE_WORDS = { file: 'from the file', detected: 'detected in the force plates', user: 'added in the viewer' };
const DETECTED_VIA = { markers: 'detected from the heel and toe markers', emg: 'detected in the EMG envelope' };

// One line saying what an event is: "Left Foot Strike · Left · 1.234 s, frame 296 · detected in
// the force plates (not yet accepted)". The timeline's tooltips and Info's rows use it.
export function eventTitle(e, pending = false) {
  const words = (e.source === 'detected' && DETECTED_VIA[e.via]) || (SOURCE_WORDS[e.source] ?? e.source);
  const source = `${words}${pending ? ' (not yet accepted)' : ''}`;
  return `${e.name} · ${e.context} · ${fixed(e.time, 3)} s, frame ${e.frame} · ${source}`;
}

// box: #timeline-events, inside the track: its width is the capture's span.
export function createTimelineEvents(box, { store, playhead, events }) {
  let drag = null; // { id, mark, x0, moved, time, was (its time before) }

  const times = () => store.model?.capture.time ?? [];
  const span = () => timeSpan(times());
  const frac = (t) => {
    const [a, b] = span();
    return b > a ? Math.min(1, Math.max(0, (t - a) / (b - a))) : 0;
  };

  function mark(e, pending) {
    const m = document.createElement('span');
    m.className = 'timeline-event';
    m.dataset.id = String(e.id);
    m.dataset.role = e.role;
    m.dataset.context = e.context;
    if (pending) m.classList.add('pending');
    if (e.id === events.selected) m.classList.add('selected');
    m.style.left = `${frac(e.time) * 100}%`;
    m.style.setProperty('--ev', sideColor(e.context));
    m.title = eventTitle(e, pending);
    return m;
  }

  function render() {
    if (drag) return; // the drag's mark stays under the pointer; drawn again on release
    if (!store.model) return box.replaceChildren();
    // The pending group first: an accepted event at the same time is drawn above it.
    box.replaceChildren(...events.pending.map((e) => mark(e, true)), ...events.events.map((e) => mark(e, false)));
  }

  // The time base's frame time nearest the pointer's x (on the box, where the marks are placed).
  function timeAt(clientX) {
    const r = box.getBoundingClientRect();
    const [a, b] = span();
    const t = a + Math.min(1, Math.max(0, (clientX - r.left) / r.width)) * (b - a);
    const i = nearestSample(times(), t);
    return i >= 0 ? times()[i] : t;
  }

  // The mark a press at clientX means: of the marks under it (they overlap where events lie a few
  // pixels apart), the selected one, else the one whose line is nearest.
  function markAt(clientX, hit) {
    const r = box.getBoundingClientRect();
    const reach = hit.getBoundingClientRect().width / 2;
    let best = null;
    for (const m of box.children) {
      const e = events.get(Number(m.dataset.id));
      if (!e) continue;
      const d = Math.abs(r.left + frac(e.time) * r.width - clientX);
      if (d > reach) continue;
      const score = e.id === events.selected ? d - 3 : d; // the selected one wins a near tie
      if (!best || score < best.score) best = { m, e, score };
    }
    return best;
  }

  // Pressed on a mark: the timeline's own scrub does not start (this listener is below it).
  box.addEventListener('pointerdown', (e) => {
    const hit = e.target instanceof Element ? e.target.closest('.timeline-event') : null;
    if (!hit || !store.model || e.button > 0) return;
    const found = markAt(e.clientX, hit);
    if (!found) return;
    const { m, e: ev } = found;
    e.stopPropagation();
    e.preventDefault();
    m.setPointerCapture(e.pointerId);
    drag = { id: ev.id, mark: m, x0: e.clientX, moved: false, time: ev.time, was: ev.time };
  });
  box.addEventListener('pointermove', (e) => {
    if (!drag || !drag.mark.hasPointerCapture(e.pointerId)) return;
    if (!drag.moved && Math.abs(e.clientX - drag.x0) < DRAG_PX) return;
    if (!drag.moved) {
      drag.moved = true;
      playhead.pause();
      drag.mark.classList.add('dragging');
      events.select(drag.id);
    }
    const t = timeAt(e.clientX);
    if (t === drag.time) return;
    drag.time = t;
    drag.mark.style.left = `${frac(t) * 100}%`;
    playhead.seek(t);
  });
  const release = (e, cancelled) => {
    if (!drag || !drag.mark.hasPointerCapture(e.pointerId)) return;
    drag.mark.releasePointerCapture(e.pointerId);
    const d = drag;
    drag = null;
    if (cancelled) return render();
    if (!d.moved) {
      events.select(d.id);
      playhead.seek(d.was);
      return;
    }
    if (d.time === d.was) return render();
    // The mark stays where it was dropped until the edit lands (a rename's meaning is async).
    events.update(d.id, { time: d.time }).catch((err) => console.error('[viewer] the event could not be moved:', err));
  };
  box.addEventListener('pointerup', (e) => release(e, false));
  box.addEventListener('pointercancel', (e) => release(e, true));

  events.on('change', render);
  events.on('select', render);
  store.on('capture', render); // a new span (the list's own change came first, on the old one)
  onThemeChange(render);
  return { render };
}
