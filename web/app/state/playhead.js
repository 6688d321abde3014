// The one playhead: the current time and frame, play/pause, speed and the loop range, and the
// real-time clock. The scene, every plot, the timeline and the URL listen to it; nothing else moves time.
import { createHub } from './hub.js';

const STALL_MS = 4000;

export const SPEEDS = [0.1, 0.25, 0.5, 0.75, 1, 1.5, 2, 3, 4];

// The last index whose time is <= t (0 when t is before the first frame).
export function indexAtTime(times, t) {
  let lo = 0;
  let hi = times.length - 1;
  if (hi < 0) return 0;
  if (!(t > times[0])) return 0;
  if (t >= times[hi]) return hi;
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (times[mid] <= t) lo = mid;
    else hi = mid - 1;
  }
  return lo;
}

// One closure on purpose: every method reads and writes the same few variables
// (times, index, time, playing, speed, loop, range, the clock's anchor), which parts would share.
// Events, with their arguments:
//   'time'  (index, time)                   the current frame changed or was seeked
//   'state' ({playing, speed, loop, range}) play/pause, speed, loop or range changed
export function createPlayhead() {
  const hub = createHub();
  let times = new Float64Array(0);
  let index = 0;
  let time = 0;
  let playing = false;
  let speed = 1;
  let loop = false;
  let range = null; // [t0, t1] or null for the whole capture
  // Setting a range turns the loop on (playback loops over the range, as the help says); the
  // loop as it was comes back when the range is cleared, unless the user chose one meanwhile.
  let loopBeforeRange = null;
  let raf = 0;
  let last = 0;

  const first = () => (times.length ? times[0] : 0);
  const lastTime = () => (times.length ? times[times.length - 1] : 0);
  const bounds = () => (range ? range : [first(), lastTime()]);
  const stateObject = () => ({ playing, speed, loop, range: range ? [...range] : null });
  const emitState = () => hub.emit('state', stateObject());

  function setTime(t, { fromClock = false } = {}) {
    if (!times.length) return;
    const clamped = Math.min(Math.max(t, first()), lastTime());
    time = Number.isFinite(clamped) ? clamped : first();
    const next = indexAtTime(times, time);
    const changed = next !== index;
    index = next;
    if (!fromClock && playing) anchor();
    if (changed || !fromClock) hub.emit('time', index, time);
  }

  // Real time from the wall clock, not from summed frame intervals: a slow frame (a busy
  // machine, software WebGL, the first frame that draws trails) skips ahead instead of slowing
  // the capture down. A tab coming back into view, or a stall longer than STALL_MS (a frozen
  // page), re-anchors instead of jumping.
  let anchorWall = 0;
  let hiddenSince = false; // the tab was hidden since the last frame (no frames were drawn)
  if (typeof document !== 'undefined') {
    document.addEventListener('visibilitychange', () => {
      if (document.hidden) hiddenSince = true;
    });
  }
  let anchorTime = 0;
  function anchor(now = performance.now()) {
    anchorWall = now;
    anchorTime = time;
  }

  function tick(now) {
    raf = 0;
    if (!playing) return;
    if (now - last > STALL_MS || hiddenSince) anchor(now - 16);
    hiddenSince = false;
    last = now;
    const [t0, t1] = bounds();
    // max: the first frame's timestamp can be a few ms before play() (the frame began earlier).
    let t = anchorTime + (Math.max(0, now - anchorWall) / 1000) * speed;
    if (t > t1) {
      if (loop && t1 > t0) {
        t = t0 + ((t - t0) % (t1 - t0));
        setTime(t, { fromClock: true });
        anchor(now);
      } else {
        setTime(t1, { fromClock: true });
        pause();
        return;
      }
    } else setTime(t, { fromClock: true });
    raf = requestAnimationFrame(tick);
  }

  function play() {
    if (playing || times.length < 2) return;
    const [t0, t1] = bounds();
    if (time >= t1 || time < t0) setTime(t0);
    playing = true;
    last = performance.now();
    anchor(last);
    raf = requestAnimationFrame(tick);
    emitState();
  }

  function pause() {
    if (!playing) return;
    playing = false;
    if (raf) cancelAnimationFrame(raf);
    raf = 0;
    emitState();
  }

  function setSpeed(s) {
    const v = Math.min(4, Math.max(0.1, Number(s) || 1));
    if (v === speed) return;
    if (playing) anchor();
    speed = v;
    emitState();
  }

  return {
    on: hub.on,
    // A new capture: a new time base, back to the first frame, paused.
    setTimebase(newTimes) {
      pause();
      times = newTimes;
      if (range && loopBeforeRange !== null) loop = loopBeforeRange;
      range = null;
      loopBeforeRange = null;
      index = 0;
      time = first();
      hub.emit('time', index, time);
      emitState();
    },
    seek: (t) => setTime(Number(t)),
    seekIndex(i) {
      if (!times.length) return;
      const k = Math.min(Math.max(Math.round(i), 0), times.length - 1);
      setTime(times[k]);
      if (index !== k) {
        // Equal times (a file with repeated Time values): the index still moves.
        index = k;
        hub.emit('time', index, time);
      }
    },
    step(n) {
      pause();
      this.seekIndex(index + n);
    },
    play,
    pause,
    toggle: () => (playing ? pause() : play()),
    setSpeed,
    faster() {
      setSpeed(SPEEDS.find((s) => s > speed + 1e-9) ?? SPEEDS[SPEEDS.length - 1]);
    },
    slower() {
      setSpeed([...SPEEDS].reverse().find((s) => s < speed - 1e-9) ?? SPEEDS[0]);
    },
    setLoop(on) {
      loop = !!on;
      loopBeforeRange = null;
      emitState();
    },
    // The range that playback loops over and the plots show; null for the whole capture. A range
    // turns the loop on; clearing it gives the loop back as it was before (or as the user set it).
    // keepLoop: a range that replaces a range leaves Loop as it is (a wheel's zoom or pan). A range
    // chosen anew (a drag on a plot, one typed in the transport) holds the playhead: one outside it
    // moves to its start. A range past the capture's ends (typed, or from a link) ends at them.
    setRange(r, { keepLoop = false } = {}) {
      if (r && times.length) r = [Math.max(r[0], first()), Math.min(r[1], lastTime())];
      if (r && !(r[1] > r[0])) r = null;
      const full = r && r[0] <= first() && r[1] >= lastTime();
      const next = r && !full ? [r[0], r[1]] : null;
      if (next) {
        if (loopBeforeRange === null) loopBeforeRange = loop;
        if (!(keepLoop && range)) loop = true;
      } else if (range && loopBeforeRange !== null) {
        loop = loopBeforeRange;
        loopBeforeRange = null;
      }
      range = next;
      if (next && !keepLoop && !(time >= next[0] && time <= next[1])) setTime(next[0]);
      emitState();
    },
    get index() {
      return index;
    },
    get time() {
      return time;
    },
    get playing() {
      return playing;
    },
    get speed() {
      return speed;
    },
    get loop() {
      return loop;
    },
    get range() {
      return range ? [...range] : null;
    },
    get times() {
      return times;
    },
    bounds,
    state: stateObject,
  };
}
