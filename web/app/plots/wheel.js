// Wheel gestures on a plot's time axis: Ctrl+wheel (a trackpad's pinch) zooms every plot about the
// time under the pointer; a horizontal wheel (Shift+wheel with a mouse) pans the zoomed range. A
// plain vertical wheel is left to the page (the plot list scrolls). However many wheel events come,
// the range is set once per frame (playhead.setRange, as a drag zoom: in the link, loop kept).
const ZOOM_PER_PX = 0.002; // a 100 px wheel step zooms by e^0.2
const LINE_PX = 16; // a DOM_DELTA_LINE step
const MIN_SAMPLES = 4; // the narrowest range, in sample intervals

// The range [a, b] zoomed by factor k about time `at`, or panned by dt, kept inside [s0, s1] (a
// pan keeps the width) and at least minWidth wide. Pure, for tests.
export function wheelRange([a, b], [s0, s1], { at = null, k = 1, dt = 0, minWidth = 0 }) {
  if (at !== null) {
    const w = Math.max(minWidth, (b - a) * k);
    const f = b > a ? (at - a) / (b - a) : 0.5;
    a = at - f * w;
    b = a + w;
  } else {
    a += dt;
    b += dt;
  }
  const w = Math.min(b - a, s1 - s0);
  if (a < s0) [a, b] = [s0, s0 + w];
  if (b > s1) [a, b] = [s1 - w, s1];
  return [a, b];
}

// playhead: state/playhead.js (its times are the time base's).
export function attachWheel(u, playhead) {
  let pending = null; // the range to set at the next frame
  let frame = 0;
  const span = () => {
    const t = playhead.times;
    return t.length ? [t[0], t[t.length - 1]] : [0, 0];
  };
  function apply() {
    frame = 0;
    const r = pending;
    pending = null;
    playhead.setRange(r, { keepLoop: true });
  }
  u.over.addEventListener(
    'wheel',
    (e) => {
      const px = e.deltaMode === 1 ? LINE_PX : e.deltaMode === 2 ? u.over.clientWidth : 1;
      const zoom = e.ctrlKey || e.metaKey;
      const dx = e.deltaX !== 0 ? e.deltaX : e.shiftKey ? e.deltaY : 0; // Shift+wheel: some systems swap the axes, some do not
      if (!zoom && !(dx !== 0 && (e.shiftKey || Math.abs(e.deltaX) >= Math.abs(e.deltaY)))) return;
      e.preventDefault(); // Ctrl+wheel: not the page's zoom
      const [s0, s1] = span();
      if (!(s1 > s0)) return;
      const current = pending ?? playhead.range ?? [s0, s1];
      const width = u.over.clientWidth || 1;
      const minWidth = ((s1 - s0) / Math.max(1, playhead.times.length - 1)) * MIN_SAMPLES;
      if (zoom) {
        const x = e.clientX - u.over.getBoundingClientRect().left;
        const at = current[0] + (Math.min(Math.max(x, 0), width) / width) * (current[1] - current[0]);
        pending = wheelRange(current, [s0, s1], { at, k: Math.exp(e.deltaY * px * ZOOM_PER_PX), minWidth });
      } else {
        pending = wheelRange(current, [s0, s1], { dt: ((dx * px) / width) * (current[1] - current[0]) });
      }
      if (!frame) frame = requestAnimationFrame(apply);
    },
    { passive: false },
  );
}
