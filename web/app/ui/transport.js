// The transport bar: play/pause, step, speed, loop, the range typed in seconds, time and frame
// readouts, and the timeline (a scrubbable track with the loop/zoom range and the gaps the G key
// follows; the events on it are ui/timeline-events.js's). It drives the playhead and reads the
// open capture from the store.
import { el } from '../dom.js';
import { fixed, plural, timeSpan } from '../format.js';
import { gapItems, mergedGaps } from '../state/gaps.js';
import { SPEEDS, indexAtTime } from '../state/playhead.js';
import { onReadout } from '../state/readout.js';

const fmtTime = (t) => fixed(t, 3);

function speedOption(select, s) {
  const o = document.createElement('option');
  o.value = String(s);
  o.textContent = `${s}×`;
  select.appendChild(o);
}

// A mark on the timeline per gap (merged where gaps of several items overlap) of the items the
// gap keys follow (state/gaps.js), at least 2 px wide so that a one-frame gap shows.
function showGaps(box, model, items, frac) {
  box.replaceChildren();
  if (!model) return;
  const t = model.capture.time;
  const names = items.length === 1 ? items[0].label : `${items.length} items`;
  box.title = items.length ? `Gaps of ${names}` : '';
  for (const g of mergedGaps(model, items)) {
    const mark = document.createElement('span');
    mark.className = 'timeline-gap';
    const a = frac(t[g.start]);
    const end = g.start + g.frames;
    const b = end < t.length ? frac(t[end]) : 1;
    mark.style.left = `${a * 100}%`;
    mark.style.width = `max(2px, ${(b - a) * 100}%)`;
    mark.title = `Gap (${names}): ${fmtTime(t[g.start])} s, frame ${model.capture.frame?.[g.start] ?? g.start + 1}, ${g.frames} frame${g.frames === 1 ? '' : 's'}`;
    box.appendChild(mark);
  }
}

// Scrubbing the timeline: mouse, pen and touch through pointer events and pointer capture;
// playback pauses while dragging and resumes after. span(): [t0, t1]; active(): a capture is open.
function installScrub(track, playhead, span, active) {
  let wasPlaying = false;
  const seekAt = (e) => {
    const r = track.getBoundingClientRect();
    const [a, b] = span();
    playhead.seek(a + ((e.clientX - r.left) / r.width) * (b - a));
  };
  track.addEventListener('pointerdown', (e) => {
    if (!active()) return;
    track.setPointerCapture(e.pointerId);
    wasPlaying = playhead.playing;
    playhead.pause();
    track.classList.add('dragging');
    seekAt(e);
  });
  track.addEventListener('pointermove', (e) => {
    if (track.hasPointerCapture(e.pointerId)) seekAt(e);
  });
  const release = (e) => {
    if (!track.hasPointerCapture(e.pointerId)) return;
    track.releasePointerCapture(e.pointerId);
    track.classList.remove('dragging');
    if (wasPlaying) playhead.play();
  };
  track.addEventListener('pointerup', release);
  track.addEventListener('pointercancel', release);
}

// The Range button's icon, two bounds and the span between them (drawn here: the page's sprite
// has no such icon).
function rangeIcon() {
  const ns = 'http://www.w3.org/2000/svg';
  const svg = document.createElementNS(ns, 'svg');
  svg.setAttribute('class', 'icon');
  svg.setAttribute('aria-hidden', 'true');
  const use = document.createElementNS(ns, 'use');
  use.setAttribute('href', '#i-range');
  svg.append(use);
  return svg;
}

// The range typed: a Range button opens a small form, From and To in seconds, whose Set gives the
// playhead the range a drag on a plot gives it (so the loop, the plots, the statistics and the link
// follow); Whole capture clears it. The form says the frames it covers, or why it cannot be set.
// capture(): the open capture or null.
function createRangeForm(playhead, capture) {
  const button = el('button', 'btn icon-btn range-btn');
  button.type = 'button';
  button.setAttribute('aria-haspopup', 'dialog');
  button.setAttribute('aria-expanded', 'false');
  button.setAttribute('aria-label', 'Range');
  button.append(rangeIcon());
  const form = el('form', 'range-form');
  form.hidden = true;
  form.setAttribute('role', 'dialog');
  form.setAttribute('aria-label', 'Range in seconds');
  const input = (label) => {
    const i = el('input');
    Object.assign(i, { type: 'number', step: 'any', required: true });
    i.inputMode = 'decimal';
    i.setAttribute('aria-label', label);
    return i;
  };
  const from = input('Range start, s');
  const to = input('Range end, s');
  const row = el('div', 'range-fields');
  row.append(el('span', 'range-label', 'Range'), from, el('span', 'dim', 'to'), to, el('span', 'dim', 's'));
  const note = el('output', 'range-note');
  const whole = el('button', 'btn small', 'Whole capture');
  whole.type = 'button';
  const set = el('button', 'btn small primary', 'Set');
  set.type = 'submit';
  const actions = el('div', 'range-actions');
  actions.append(note, whole, set);
  form.append(row, actions);

  // [a, b] as typed, or a sentence saying why it is not a range.
  function typed() {
    const c = capture();
    const a = from.valueAsNumber;
    const b = to.valueAsNumber;
    if (!c?.time.length) return 'No capture is open.';
    if (!Number.isFinite(a) || !Number.isFinite(b)) return 'Type a start and an end in seconds.';
    if (!(b > a)) return 'The end must be after the start.';
    const t = c.time;
    if (b <= t[0] || a >= t[t.length - 1]) return `The capture runs from ${fixed(t[0], 3)} to ${fixed(t[t.length - 1], 3)} s.`;
    return [a, b];
  }
  function check() {
    const r = typed();
    set.disabled = !Array.isArray(r);
    note.classList.toggle('range-error', !Array.isArray(r));
    if (!Array.isArray(r)) return (note.textContent = r);
    // The frames the range holds (a range past the ends ends at them: state/playhead.js).
    const c = capture();
    const t = c.time;
    let i0 = indexAtTime(t, r[0]);
    if (t[i0] < r[0]) i0++;
    const i1 = indexAtTime(t, r[1]);
    const frame = (i) => c.frame?.[i] ?? i + 1;
    note.textContent = i1 >= i0 ? `${plural(i1 - i0 + 1, 'frame')}: ${frame(i0)}–${frame(i1)}` : 'No frame in this range.';
  }
  const fill = () => {
    const [a, b] = playhead.range ?? timeSpan(capture()?.time);
    from.value = fixed(a, 3, '', '');
    to.value = fixed(b, 3, '', '');
    check();
  };
  const close = (focus = false) => {
    if (form.hidden) return;
    form.hidden = true;
    button.setAttribute('aria-expanded', 'false');
    if (focus) button.focus();
  };
  button.addEventListener('click', () => {
    if (!form.hidden) return close();
    fill();
    form.hidden = false;
    button.setAttribute('aria-expanded', 'true');
    // At the button, inside the transport's width (on a phone the button is at the left).
    const room = form.offsetParent?.clientWidth ?? window.innerWidth;
    form.style.left = `${Math.max(12, Math.min(button.offsetLeft, room - form.offsetWidth - 12))}px`;
    from.focus();
    from.select();
  });
  form.addEventListener('input', check);
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    const r = typed();
    if (!Array.isArray(r)) return;
    playhead.setRange(r);
    close(true);
  });
  whole.addEventListener('click', () => {
    playhead.setRange(null);
    close(true);
  });
  form.addEventListener('keydown', (e) => {
    if (e.key !== 'Escape') return;
    e.stopPropagation();
    close(true);
  });
  document.addEventListener('pointerdown', (e) => {
    if (!form.contains(e.target) && !button.contains(e.target)) close();
  });

  return {
    button,
    form,
    // The button says the range it holds; an open form follows a range set elsewhere (a drag).
    show(range) {
      const text = range && `Range ${fixed(range[0], 3)}–${fixed(range[1], 3)} s`;
      button.classList.toggle('on', !!range);
      button.setAttribute('aria-label', text || 'Range');
      button.title = range ? `${text}: type another` : 'Type a range, in seconds';
      if (!form.hidden && !form.contains(document.activeElement)) fill();
    },
    enable(on) {
      button.disabled = !on;
      if (!on) close();
    },
  };
}

// One closure: the buttons, the timeline and the time readout all follow the same playhead
// state and capture; the timeline's scrubbing is the function above.
export function createTransport(root, { store, playhead }) {
  const $ = (sel) => root.querySelector(sel);
  const playBtn = $('#play');
  const backBtn = $('#step-back');
  const fwdBtn = $('#step-forward');
  const speedSel = $('#speed');
  const loopBtn = $('#loop');
  const timeOut = $('#time-now');
  const timeEnd = $('#time-end');
  const frameOut = $('#frame-now');
  const frameEnd = $('#frame-end');
  // Frame numbers that are not 1..n (a trimmed export starts at 982) read as the number and its
  // place among the capture's frames, "frame 982 (1 of 15)", the count the title gives; else
  // "frame 105 / 1617".
  const frameOf = frameEnd.parentElement;
  const frameCounted = $('#frame-index').parentElement;
  const frameIndex = $('#frame-index');
  const frameCount = $('#frame-count');
  let numbered = false; // frame numbers other than 1..n
  const track = $('#timeline');
  const fill = $('#timeline-fill');
  const rail = $('#timeline-rail'); // the knob's: moved by its share of the track's width
  const band = $('#timeline-range');
  const gapBox = document.createElement('div');
  gapBox.className = 'timeline-gaps';
  fill.after(gapBox);

  const range = createRangeForm(playhead, () => model?.capture ?? null);
  track.before(range.button);
  root.append(range.form);

  for (const s of SPEEDS) speedOption(speedSel, s);
  speedSel.value = '1';

  let model = null;
  const span = () => timeSpan(model?.capture.time);
  const frac = (t) => {
    const [a, b] = span();
    return Math.min(1, Math.max(0, (t - a) / (b - a)));
  };

  playBtn.addEventListener('click', () => playhead.toggle());
  backBtn.addEventListener('click', () => playhead.step(-1));
  fwdBtn.addEventListener('click', () => playhead.step(1));
  speedSel.addEventListener('change', () => playhead.setSpeed(Number(speedSel.value)));
  loopBtn.addEventListener('click', () => playhead.setLoop(!playhead.loop));

  installScrub(track, playhead, span, () => model !== null);

  function showPosition(index, t) {
    if (!model?.capture.time.length) return;
    const f = frac(t);
    fill.style.transform = `scaleX(${f.toFixed(5)})`;
    rail.style.transform = `translateX(${(f * 100).toFixed(3)}%)`;
  }

  function showTime(index) {
    const capture = model?.capture;
    if (!capture?.time.length) return;
    timeOut.textContent = fmtTime(capture.time[index]);
    frameOut.textContent = String(capture.frame?.[index] ?? index + 1);
    if (numbered) frameIndex.textContent = String(index + 1);
    track.setAttribute('aria-valuenow', capture.time[index].toFixed(3));
    track.setAttribute('aria-valuetext', `${fmtTime(capture.time[index])} seconds, frame ${frameOut.textContent}`);
  }

  function showState(s) {
    playBtn.classList.toggle('playing', s.playing);
    playBtn.setAttribute('aria-label', s.playing ? 'Pause' : 'Play');
    playBtn.title = s.playing ? 'Pause (Space)' : 'Play (Space)';
    if (Number(speedSel.value) !== s.speed) {
      if (![...speedSel.options].some((o) => Number(o.value) === s.speed)) speedOption(speedSel, s.speed);
      speedSel.value = String(s.speed);
    }
    loopBtn.setAttribute('aria-pressed', String(s.loop));
    loopBtn.classList.toggle('on', s.loop);
    if (s.range) {
      const a = frac(s.range[0]);
      const b = frac(s.range[1]);
      band.hidden = false;
      band.style.left = `${a * 100}%`;
      band.style.width = `${(b - a) * 100}%`;
    } else band.hidden = true;
    loopBtn.title = s.range ? 'Loop the zoomed range' : 'Loop the whole capture';
    range.show(s.range);
  }

  const refreshGaps = () => model && showGaps(gapBox, model, gapItems(model, store.settings.follow, store.isVisible), frac);

  store.on('capture', (m) => {
    model = m;
    const t = m.capture.time;
    const n = t.length;
    timeEnd.textContent = n ? fmtTime(t[n - 1]) : '—';
    frameEnd.textContent = n ? String(m.capture.frame?.[n - 1] ?? n) : '—';
    const f = m.capture.frame;
    numbered = !!(n && f?.length === n && (f[0] !== 1 || f[n - 1] !== n));
    frameOf.hidden = numbered;
    frameCounted.hidden = !numbered;
    frameCount.textContent = String(n);
    track.setAttribute('aria-valuemin', n ? t[0].toFixed(3) : '0');
    track.setAttribute('aria-valuemax', n ? t[n - 1].toFixed(3) : '0');
    root.classList.toggle('single-frame', n < 2);
    range.enable(n >= 2);
    showPosition(playhead.index, playhead.time);
    showTime(playhead.index);
    showState(playhead.state());
  });
  store.on('visible', refreshGaps);
  store.on('settings', (_, key) => key === 'follow' && refreshGaps());
  playhead.on('time', showPosition);
  onReadout(playhead, showTime);
  playhead.on('state', showState);
}
