// uPlot plugins: events as dashed lines, the playhead line, drag-to-select a time
// range, and the values under the pointer. Each is { hooks } plus what its plot calls on it.
import { PLOT, PLOTS_IMAGE, plotFont } from '../theme.js';

const EVENT_FONT_PX = 12; // an event's name at the page's usual size

// events(): [{ name, time }] to draw; textScale(): the type's size against the page's usual now.
// Each name sits just right of its line (left of it near the plot's right edge) on the page's
// background, so neither its own line nor another event's line or a series runs through it.
export function eventsPlugin(events, textScale) {
  function draw(u) {
    const list = events();
    if (!list.length) return;
    const { ctx } = u;
    const { top, height, left, width } = u.bbox;
    const px = devicePixelRatio;
    const size = EVENT_FONT_PX * textScale() * px;
    const pad = Math.round(size / 4);
    const shown = list.map((ev) => [ev, Math.round(u.valToPos(ev.time, 'x', true))]).filter(([, x]) => x >= left && x <= left + width);
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top, width, height);
    ctx.clip();
    ctx.strokeStyle = PLOT.eventStroke;
    ctx.lineWidth = Math.max(1, px);
    ctx.setLineDash([4 * px, 4 * px]);
    for (const [, x] of shown) {
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + height);
      ctx.stroke();
    }
    ctx.font = plotFont(size);
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left'; // uPlot leaves the y axis' alignment on the context
    for (const [ev, x] of shown) {
      const text = String(ev.name);
      const w = ctx.measureText(text).width;
      const gap = Math.max(2, px) + pad; // clear of the line's width
      const at = x + gap + w + pad <= left + width ? x + gap : x - gap - w;
      ctx.globalAlpha = 0.85; // a series under the name still shows faintly
      ctx.fillStyle = PLOTS_IMAGE.background;
      ctx.fillRect(at - pad, top, w + 2 * pad, size + 2 * pad);
      ctx.globalAlpha = 1;
      ctx.fillStyle = PLOT.eventFill;
      ctx.fillText(text, at, top + pad);
    }
    ctx.restore();
  }
  return { hooks: { draw } };
}

// The playhead as a line over the plot at time(), hidden outside range(). It is placed after
// every draw: a new uPlot sets its scales and size a moment after it is made.
export function playheadPlugin(time, range) {
  const line = document.createElement('div');
  line.className = 'plot-playhead';
  function place(u) {
    const t = time();
    const [a, b] = range();
    if (t < a || t > b) {
      line.style.display = 'none';
      return;
    }
    line.style.display = '';
    line.style.transform = `translateX(${u.valToPos(t, 'x').toFixed(1)}px)`;
  }
  return { hooks: { init: (u) => u.over.appendChild(line), draw: place }, place };
}

// A drag across the plot selects [t0, t1] (onRange); none while scrubbing() or under 6 px.
export function rangeSelectPlugin(onRange, scrubbing) {
  function setSelect(u) {
    const sel = { left: u.select.left, width: u.select.width }; // setSelect mutates u.select
    const scrubbed = scrubbing();
    u.setSelect({ left: 0, top: 0, width: 0, height: 0 }, false);
    if (scrubbed || sel.width < 6) return;
    onRange([u.posToVal(sel.left, 'x'), u.posToVal(sel.left + sel.width, 'x')]);
  }
  return { hooks: { setSelect } };
}

// The cursor over this plot (active()) at time t: onHover(t).
export function hoverPlugin(onHover, active) {
  function setCursor(u) {
    if (!active() || u.cursor.left == null || u.cursor.left < 0) return;
    onHover(u.posToVal(u.cursor.left, 'x'));
  }
  return { hooks: { setCursor } };
}
