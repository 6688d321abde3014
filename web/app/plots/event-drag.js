// Dragging an event on a plot (issue 27), as on the timeline (ui/timeline-events.js): a press
// within a few pixels of the selected event's line (drawn thicker; selected on the timeline, in
// Info or by adding it) takes it instead of starting a range selection or a scrub; a drag moves
// it, snapped to the frames of the time base, with a line in its side's colour under the pointer
// and the playhead following so the frame there shows; on release it is one edit (state/events.js
// update: one undo step, Ctrl+Z). Over its line the pointer shows that it can be moved. Only the
// selected one: a running trial's contacts lie a few pixels apart on a plot, and a drag among
// them must still select a range.
import { nearestSample } from '../../lib/nearest.js';
import { sideColor } from '../theme.js';

const REACH_PX = 5; // how near an event's line a press takes it
const DRAG_PX = 3; // a press that moves less is a click

// plot: plots/plot.js's (its uPlot once mounted); events: state/events.js; playhead; times(): the
// time base's frame times (an event's time is on it).
export function attachEventDrag(plot, { events, playhead, times }) {
  let drag = null; // { id, x0, moved, time, was, context }

  // The selected event when its line is within reach of x (px in the plot area), else null.
  function hit(u, x) {
    const e = events.selected == null ? null : events.get(events.selected);
    return e && Math.abs(u.valToPos(e.time, 'x') - x) <= REACH_PX ? e : null;
  }

  function attach(u) {
    const over = u.over;
    const guide = document.createElement('div');
    guide.className = 'plot-event-drag';
    guide.hidden = true;
    over.appendChild(guide);
    const xOf = (e) => e.clientX - over.getBoundingClientRect().left;
    // The frame time of the time base nearest the pointer, inside the plot's shown span.
    const timeAt = (e) => {
      const x = Math.min(Math.max(xOf(e), 0), over.clientWidth);
      const t = u.posToVal(x, 'x');
      const i = nearestSample(times(), t);
      return i >= 0 ? times()[i] : t;
    };
    const stop = (e) => {
      e.stopImmediatePropagation();
      e.preventDefault(); // no mousedown for uPlot's range selection either
    };

    // Capture phase: before the range selection (uPlot) and the scrub and seek (plots/pointer.js).
    over.addEventListener(
      'pointerdown',
      (e) => {
        if (e.button !== 0 || e.shiftKey) return; // Shift-drag scrubs
        const ev = hit(u, xOf(e));
        if (!ev) return;
        stop(e);
        over.setPointerCapture(e.pointerId);
        drag = { id: ev.id, x0: e.clientX, moved: false, time: ev.time, was: ev.time, context: ev.context };
      },
      { capture: true },
    );
    over.addEventListener(
      'pointermove',
      (e) => {
        if (!drag) {
          over.classList.toggle('over-event', !!hit(u, xOf(e)));
          return;
        }
        if (!over.hasPointerCapture(e.pointerId)) return;
        e.stopImmediatePropagation();
        if (!drag.moved && Math.abs(e.clientX - drag.x0) < DRAG_PX) return;
        if (!drag.moved) {
          drag.moved = true;
          playhead.pause();
          const label = over.querySelector('.plot-hover-time'); // uPlot's cursor stands still during the drag: its time label too
          if (label) label.hidden = true;
          guide.style.setProperty('--ev', sideColor(drag.context));
          guide.hidden = false;
        }
        const t = timeAt(e);
        guide.style.transform = `translateX(${u.valToPos(t, 'x').toFixed(1)}px)`;
        if (t === drag.time) return;
        drag.time = t;
        playhead.seek(t);
      },
      { capture: true },
    );
    const release = (e, cancelled) => {
      if (!drag || !over.hasPointerCapture(e.pointerId)) return;
      e.stopImmediatePropagation();
      over.releasePointerCapture(e.pointerId);
      const d = drag;
      drag = null;
      guide.hidden = true;
      if (cancelled) return;
      if (!d.moved) return playhead.seek(d.was); // a click on its line: to the event
      if (d.time === d.was) return;
      events.update(d.id, { time: d.time }).catch((err) => console.error('[viewer] the event could not be moved:', err));
    };
    over.addEventListener('pointerup', (e) => release(e, false), { capture: true });
    over.addEventListener('pointercancel', (e) => release(e, true), { capture: true });
  }

  const mount = plot.mount;
  plot.mount = (...args) => {
    const had = plot.u;
    const r = mount.apply(plot, args);
    if (plot.u && plot.u !== had) attach(plot.u);
    return r;
  };
}
