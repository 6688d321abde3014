// Readouts follow the real playhead (web/app/state/playhead.js): every frame while paused, at most
// every READOUT_MS while playing, and the last frame once playback stops. The animation clock is
// driven by hand (requestAnimationFrame and performance.now are the test's).
import { afterEach, beforeEach, describe, expect, test, vi } from 'vitest';
import { createPlayhead } from '../../web/app/state/playhead.js';
import { READOUT_MS, onReadout } from '../../web/app/state/readout.js';

let now = 0;
let queued = [];
beforeEach(() => {
  now = 0;
  queued = [];
  vi.stubGlobal('requestAnimationFrame', (f) => queued.push(f));
  vi.stubGlobal('cancelAnimationFrame', () => (queued = []));
  vi.spyOn(performance, 'now').mockImplementation(() => now);
});
afterEach(() => vi.unstubAllGlobals() && vi.restoreAllMocks());

// Runs animation frames every `ms` of the clock for `total` ms.
function runFrames(ms, total) {
  for (let t = 0; t < total; t += ms) {
    now += ms;
    const due = queued;
    queued = [];
    for (const f of due) f(now);
  }
}

describe('onReadout', () => {
  const times = Float64Array.from({ length: 3001 }, (_, k) => k / 300); // 10 s at 300 Hz

  test('paused: every seek is shown', () => {
    const playhead = createPlayhead();
    playhead.setTimebase(times);
    const shown = [];
    onReadout(playhead, (i) => shown.push(i));
    playhead.seek(1);
    playhead.seek(1.5);
    playhead.step(1);
    expect(shown).toEqual([300, 450, 451]);
  });

  test('playing: at most one every READOUT_MS, and the frame it stopped on when paused', () => {
    const playhead = createPlayhead();
    playhead.setTimebase(times);
    const shown = [];
    onReadout(playhead, (i, t) => shown.push({ i, t, at: now }));
    playhead.play();
    runFrames(16, 2000); // 60 fps for 2 s: about 125 'time' events
    const whilePlaying = shown.length;
    expect(whilePlaying).toBeGreaterThanOrEqual(2000 / READOUT_MS - 2);
    expect(whilePlaying).toBeLessThanOrEqual(2000 / READOUT_MS + 2);
    for (let k = 1; k < shown.length; k++) expect(shown[k].at - shown[k - 1].at).toBeGreaterThanOrEqual(READOUT_MS);
    playhead.pause();
    expect(shown.length).toBe(whilePlaying + 1);
    expect(shown.at(-1).i).toBe(playhead.index); // the readout ends on the frame shown
    expect(playhead.index).toBeGreaterThan(300);
  });
});
