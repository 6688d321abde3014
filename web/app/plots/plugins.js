// uPlot plugins: events as lines with their names above the data, the playhead line,
// drag-to-select a time range, and the values under the pointer. Each is { hooks } (and the
// options it sets: opts) plus what its plot calls on it.
import { plotFont, sideColor } from '../theme.js';

const EVENT_FONT_PX = 12; // an event's name at the page's usual size
const PENDING_ALPHA = 0.5; // a detected event not yet accepted: drawn lighter
// A strike solid, an off dashed, any other event dotted (in device pixels per page pixel).
const ROLE_DASH = { contact: [], off: [6, 4], other: [2, 3] };

// The room above a plot's data without events (css px): uPlot's own, half its top tick's type.
const EDGE_PX = 17;

// Where each event's name goes on plot `u`: [{ ev, at, row }], `at` its text's left edge in
// device px, just right of its line (left of it near the plot's right edge), in the
// first row where it overlaps no name already placed, else left out (dense contacts: the lines
// stay, their names are in the tooltips and in Info). `rows` rows at most; `row` counts from the
// top. ctx has the names' font.
function placeNames(u, shown, ctx, size, rows) {
  const { left, width } = u.bbox;
  const pad = Math.round(size / 4);
  const taken = Array.from({ length: rows }, () => []); // the [from, to] each row's names cover
  const out = [];
  for (const [ev, x] of shown) {
    const w = ctx.measureText(String(ev.name)).width;
    const gap = Math.max(2, devicePixelRatio) + pad; // clear of the line's width
    const at = x + gap + w + pad <= left + width ? x + gap : x - gap - w;
    const box = [at - pad, at + w + pad];
    const row = taken.findIndex((r) => r.every(([a, b]) => box[1] < a || box[0] > b));
    if (row < 0) continue;
    taken[row].push(box);
    out.push({ ev, at, row });
  }
  return out;
}

// events(): [{ name, time, context, role, pending?, selected? }] to draw (state/events.js);
// textScale(): the type's size against the page's usual now. Each line is its side's colour
// (theme.js sideColor), lighter while pending, thicker when selected. The names are written in a
// band above the plot's data (its top padding), never over a curve: one row, or two on a plot tall
// enough to spare them where names would collide (placeNames). The band is laid out with the plot
// (uPlot's padding, asked again on a resize, a zoom and plot.redraw).
export function eventsPlugin(events, textScale) {
  // Each name's size, padding and row height (device px) at the type's scale now.
  const metrics = () => {
    const size = EVENT_FONT_PX * textScale() * devicePixelRatio;
    const pad = Math.round(size / 4);
    return { size, pad, rowHeight: size + 2 * pad };
  };
  const inRange = (u) => {
    const { left, width } = u.bbox;
    return events().map((ev) => [ev, Math.round(u.valToPos(ev.time, 'x', true))]).filter(([, x]) => x >= left && x <= left + width);
  };
  // The rows of names plot `u` can spare: two where they fill a sixth of its height at most.
  const rowsFor = (u, rowHeight) => (2 * rowHeight <= (u.height * devicePixelRatio) / 6 ? 2 : 1);
  // The band's rows for the names shown now (0 without events).
  function bandRows(u) {
    if (!events().length) return 0;
    const { size, rowHeight } = metrics();
    const most = rowsFor(u, rowHeight);
    if (most === 1 || !u.bbox?.width) return 1;
    const { ctx } = u;
    ctx.save();
    ctx.font = plotFont(size);
    const rows = 1 + Math.max(0, ...placeNames(u, inRange(u), ctx, size, most).map((p) => p.row));
    ctx.restore();
    return rows;
  }
  const band = { rows: 0, px: EDGE_PX }; // as last laid out: its rows, its height (css px)
  const padTop = (u) => {
    band.rows = bandRows(u);
    band.px = Math.max(EDGE_PX, Math.ceil((band.rows * metrics().rowHeight) / devicePixelRatio));
    return band.px;
  };

  function draw(u) {
    const list = events();
    if (!list.length) return;
    const { ctx } = u;
    const { top, height, left, width } = u.bbox;
    const px = devicePixelRatio;
    const { size, pad, rowHeight } = metrics();
    const bandPx = Math.round(band.px * px);
    const shown = inRange(u);
    ctx.save();
    ctx.beginPath();
    ctx.rect(left, top - bandPx, width, height + bandPx);
    ctx.clip();
    for (const [ev, x] of shown) {
      ctx.globalAlpha = ev.pending ? PENDING_ALPHA : 1;
      ctx.strokeStyle = sideColor(ev.context);
      ctx.lineWidth = Math.max(1, px) * (ev.selected ? 2.5 : 1.25);
      ctx.setLineDash((ROLE_DASH[ev.role] ?? ROLE_DASH.other).map((d) => d * px));
      ctx.beginPath();
      ctx.moveTo(x, top - bandPx);
      ctx.lineTo(x, top + height);
      ctx.stroke();
    }
    ctx.font = plotFont(size);
    ctx.textBaseline = 'top';
    ctx.textAlign = 'left'; // uPlot leaves the y axis' alignment on the context
    for (const { ev, at, row } of placeNames(u, shown, ctx, size, Math.max(1, band.rows))) {
      ctx.globalAlpha = ev.pending ? PENDING_ALPHA + 0.2 : 1;
      ctx.fillStyle = sideColor(ev.context);
      ctx.fillText(String(ev.name), at, top - bandPx + row * rowHeight + pad);
    }
    ctx.restore();
  }
  return {
    opts: (u, opts) => ({ ...opts, padding: [padTop, null, null, null] }),
    hooks: { draw },
  };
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
