// uPlot plugins: events as lines, the playhead line, drag-to-select a time
// range, and the values under the pointer. Each is { hooks } plus what its plot calls on it.
import { PLOTS_IMAGE, plotFont, sideColor } from '../theme.js';

const EVENT_FONT_PX = 12; // an event's name at the page's usual size
const PENDING_ALPHA = 0.5; // a detected event not yet accepted: drawn lighter
// A strike solid, an off dashed, any other event dotted (in device pixels per page pixel).
const ROLE_DASH = { contact: [], off: [6, 4], other: [2, 3] };

// events(): [{ name, time, context, role, pending?, selected? }] to draw (state/events.js);
// textScale(): the type's size against the page's usual now. Each line is its side's colour
// (theme.js sideColor), lighter while pending, thicker when selected. Each name sits just right
// of its line (left of it near the plot's right edge) on the page's background, in the first row
// where it overlaps no name already written (two rows on a tall plot, one on a short one, whose
// data the names would hide), else it is left out (dense contacts: the lines stay, their names
// are in the tooltips and in Info).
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
    for (const [ev, x] of shown) {
      ctx.globalAlpha = ev.pending ? PENDING_ALPHA : 1;
      ctx.strokeStyle = sideColor(ev.context);
      ctx.lineWidth = Math.max(1, px) * (ev.selected ? 2.5 : 1.25);
      ctx.setLineDash((ROLE_DASH[ev.role] ?? ROLE_DASH.other).map((d) => d * px));
      ctx.beginPath();
      ctx.moveTo(x, top);
      ctx.lineTo(x, top + height);
      ctx.stroke();
    }
    ctx.font = plotFont(size);
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left'; // uPlot leaves the y axis' alignment on the context
    const rowHeight = size + 2 * pad;
    const rows = height >= 8 * rowHeight ? [[], []] : [[]]; // the [from, to] each row's names cover
    for (const [ev, x] of shown) {
      const text = String(ev.name);
      const w = ctx.measureText(text).width;
      const gap = Math.max(2, px) + pad; // clear of the line's width
      const at = x + gap + w + pad <= left + width ? x + gap : x - gap - w;
      const box = [at - pad, at + w + pad];
      const row = rows.findIndex((r) => r.every(([a, b]) => box[1] < a || box[0] > b));
      if (row < 0) continue;
      rows[row].push(box);
      const y = top + row * rowHeight;
      ctx.globalAlpha = 0.85; // a series under the name still shows faintly
      ctx.fillStyle = PLOTS_IMAGE.background;
      ctx.fillRect(box[0], y, box[1] - box[0], rowHeight);
      ctx.globalAlpha = ev.pending ? PENDING_ALPHA + 0.2 : 1;
      ctx.fillStyle = sideColor(ev.context);
      ctx.fillText(text, at, y + pad);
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
