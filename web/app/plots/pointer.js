// Pointer gestures on a plot: a click seeks; Shift-drag or a touch drag scrubs (pauses and seeks
// as it moves); a double-click resets the zoom. A plain mouse drag is left to the range selection.
// While the pointer is over the plot, a label at it shows the time of the frame whose values the
// headers show (the last frame at or before the pointer's time).
import { fixed } from '../format.js';
import { indexAtTime } from '../state/playhead.js';

const CLICK_MAX_PX = 4;

// The hovered-time label in the plot area, at uPlot's cursor: the same position the headers'
// values are read at (plugins.js hoverPlugin), so the time and the values agree.
function hoverTime(u, times) {
  const label = document.createElement('div');
  label.className = 'plot-hover-time';
  label.hidden = true;
  u.over.appendChild(label);
  const place = () => {
    const x = u.cursor.left;
    if (x == null || x < 0 || !times.length) {
      label.hidden = true;
      return;
    }
    const i = indexAtTime(times, u.posToVal(x, 'x'));
    label.textContent = `${fixed(times[i], 3)} s`;
    const w = u.over.clientWidth;
    label.style.left = `${Math.min(Math.max(x, 30), Math.max(30, w - 30))}px`;
    label.hidden = false;
  };
  (u.hooks.setCursor ??= []).push(place);
  return { hide: () => (label.hidden = true) };
}

// gesture: { scrubbing } shared with the range selection, which ignores a scrub's drag.
export function attachPointer(u, gesture, { playhead, onEnter, onLeave }) {
  const over = u.over;
  const timeAt = (e) => {
    const r = over.getBoundingClientRect();
    return u.posToVal(Math.min(Math.max(e.clientX - r.left, 0), r.width), 'x');
  };
  const hovered = hoverTime(u, playhead.times);
  let down = null;
  over.addEventListener('pointerdown', (e) => {
    if (e.button !== 0) return;
    down = { x: e.clientX, y: e.clientY, touch: e.pointerType !== 'mouse', shift: e.shiftKey };
    gesture.scrubbing = down.touch || down.shift;
    if (gesture.scrubbing) {
      over.setPointerCapture(e.pointerId);
      playhead.pause();
      playhead.seek(timeAt(e));
    }
  });
  over.addEventListener('pointermove', (e) => {
    if (down && gesture.scrubbing) playhead.seek(timeAt(e));
  });
  const end = (e) => {
    if (!down) return;
    const moved = Math.abs(e.clientX - down.x) > CLICK_MAX_PX;
    if (!moved && !gesture.scrubbing && e.type === 'pointerup') playhead.seek(timeAt(e));
    down = null;
    // The select hook runs on mouseup right after; keep the flag until then.
    setTimeout(() => (gesture.scrubbing = false), 0);
  };
  over.addEventListener('pointerup', end);
  over.addEventListener('pointercancel', end);
  over.addEventListener('dblclick', (e) => {
    e.preventDefault();
    playhead.setRange(null);
  });
  over.addEventListener('pointerenter', onEnter);
  over.addEventListener('pointerleave', (e) => {
    hovered.hide();
    onLeave(e);
  });
}
