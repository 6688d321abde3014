// The spectrum of an analog channel over the selected range (issue 28): Welch's power spectral
// density with its mean and median frequency (web/lib welchSpectrum: the C++'s, SciPy's
// defaults), drawn under the channel's time series in its card while its Spectrum button is on;
// the loop or zoom range, else the whole channel, and again when the range changes. The mean
// frequency is a dashed line, the median a solid one, each named in the line above the plot.
import { welchSpectrum } from '../../lib/index.js';
import { el } from '../dom.js';
import { fixed, round } from '../format.js';
import { ink } from '../theme.js';
import { createUPlot } from './uplot.js';
import { plotOptions, restyle } from './options.js';
import { runAfter } from './plot.js';

// Which plot groups have a spectrum: an analog channel's values.
export const hasSpectrum = (group) => group.quantity === 'values' && !group.spec && !group.custom;

// The samples [begin, end) of `time` within [a, b].
function span(time, [a, b]) {
  let begin = 0;
  let end = time.length;
  while (begin < end && time[begin] < a) begin++;
  while (end > begin && time[end - 1] > b) end--;
  return [begin, end];
}

// A power's tick: EMG in volts gives 1e-4 V²/Hz, which three decimals would write as 0.
const powerTick = (v) => (v === 0 ? '0' : Math.abs(v) < 0.01 || Math.abs(v) >= 1e5 ? v.toExponential(1) : String(round(v, 3)));

// The x positions (Hz) of the mean and median frequency as vertical lines on the plot's canvas.
function markLines(u, marks, color) {
  const { ctx } = u;
  const { top, height } = u.bbox;
  ctx.save();
  ctx.strokeStyle = color;
  ctx.lineWidth = Math.max(1, devicePixelRatio);
  for (const { hz, dash } of marks) {
    if (!Number.isFinite(hz)) continue;
    const x = u.valToPos(hz, 'x', true);
    ctx.setLineDash(dash ? [6 * devicePixelRatio, 4 * devicePixelRatio] : []);
    ctx.beginPath();
    ctx.moveTo(x, top);
    ctx.lineTo(x, top + height);
    ctx.stroke();
  }
  ctx.restore();
}

// Gives `plot` (plots/plot.js) of a channel a Spectrum button and the spectrum under its time
// series. model, playhead; range(): the shown time range; style(): the plot's { scale, height }.
// Returns { drawn() }: what the spectrum shows now (for tests and viewer), or null when off.
export function attachSpectrum(plot, { model, playhead, range, style }) {
  const { card, group } = plot;
  const series = group.series[0];
  const file = model.files[plot.file];
  const button = card.addToggle('spectrum-toggle', 'Spectrum',
    'Show the power spectrum (Welch) of this channel over the range, with its mean and median frequency');

  const box = el('div', 'spectrum-view');
  box.hidden = true;
  const line = el('p', 'spectrum-line');
  const area = el('div', 'spectrum-area');
  box.append(line, area);
  card.body.append(box);

  let on = false;
  let u = null;
  let result = null; // welchSpectrum's, with the range it is of
  let asked = 0;
  const width = () => Math.max(120, card.body.clientWidth || card.el.clientWidth - 2);
  const color = () => ink(series.color);

  function options(w) {
    const unit = group.unit ? `${group.unit}²/Hz` : 'power/Hz';
    const o = plotOptions({ group: { unit, series: [] }, width: w, range: () => [0, 1], plugins: [], textScale: () => style().scale, height: style().height });
    o.cursor = { show: false };
    o.select = { show: false };
    const top = result.frequency[result.frequency.length - 1];
    o.scales.x = { time: false, range: () => [0, top] };
    o.axes[0].values = (p, splits) => splits.map((v, i) => (i === splits.length - 1 ? `${round(v, 1)} Hz` : String(round(v, 1))));
    o.axes[1].values = (p, splits) => splits.map(powerTick);
    o.series = [{ label: 'Hz' }, { label: 'PSD', stroke: color, width: 1.6 * Math.max(1, style().scale * 0.75), points: { show: false } }];
    o.hooks = { draw: [(p) => markLines(p, [{ hz: result.meanFrequency, dash: true }, { hz: result.medianFrequency, dash: false }], color())] };
    return o;
  }

  function draw() {
    u?.destroy();
    u = null;
    area.replaceChildren();
    const [a, b] = result.range;
    const where = `${fixed(a, 2)}–${fixed(b, 2)} s`;
    if (result.error) {
      line.textContent = `No spectrum over ${where}: ${result.error}`;
      return;
    }
    line.textContent = `Welch PSD over ${where} · mean ${fixed(result.meanFrequency, 1)} Hz (dashed) · median ${fixed(result.medianFrequency, 1)} Hz`;
    u = createUPlot(options(width()), [result.frequency, result.power], area);
  }

  async function update() {
    const mine = ++asked;
    const r = range();
    const [begin, end] = span(file.time, r);
    line.textContent = 'Computing the spectrum…';
    let s;
    try {
      s = await welchSpectrum(series.values, { rate: file.frequency, begin, end });
    } catch (err) {
      s = { error: err.message, frequency: new Float64Array(0), power: new Float64Array(0) };
    }
    if (mine !== asked || !on) return;
    result = { ...s, asked: r, range: [file.time[begin] ?? r[0], file.time[end - 1] ?? r[1]] };
    draw();
  }

  function set(next) {
    on = next;
    button.setAttribute('aria-pressed', String(on));
    button.classList.toggle('on', on);
    box.hidden = !on;
    if (on) update();
    else {
      asked++;
      u?.destroy();
      u = null;
    }
  }
  button.addEventListener('click', () => set(!on));
  // A new loop or zoom range (the state also says play, pause and speed: those leave it).
  const offState = playhead.on('state', () => on && String(range()) !== String(result?.asked) && update());

  // The plot's own methods, each followed by the spectrum's.
  runAfter(plot, 'mount', () => card.body.append(box)); // under the time series, which mounts into the body
  runAfter(plot, 'resize', () => u && Math.abs(u.width - width()) >= 2 && u.setSize({ width: width(), height: u.height }));
  runAfter(plot, 'restyle', () => u && (restyle(u, style()), u.redraw(false, false)));
  runAfter(plot, 'redraw', () => u?.redraw(false, false));
  runAfter(plot, 'destroy', () => {
    offState();
    u?.destroy();
  });

  return {
    set,
    // { range: [a, b] s (first and last sample), asked (the range asked), frequency, power,
    // meanFrequency, medianFrequency, nperseg, segments, error } or null.
    drawn: () => (on && result ? result : null),
  };
}
