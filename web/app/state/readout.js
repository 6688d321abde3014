// Readouts that follow the playhead (legend values, the time and frame, a cycle's %): show(index,
// time) on every 'time' event while paused, at most every `ms` while playing, and once when
// playback stops. Numbers rewritten every frame cannot be read, and on a software rasteriser each
// rewrite repaints its layer, which took about a third of the demo's frame (docs/design-notes.md).
export const READOUT_MS = 100;

export function onReadout(playhead, show, { ms = READOUT_MS, now = () => performance.now() } = {}) {
  let last = -Infinity;
  const offTime = playhead.on('time', (index, time) => {
    if (!playhead.playing) {
      last = -Infinity;
      show(index, time);
      return;
    }
    const t = now();
    if (t - last >= ms) {
      last = t;
      show(index, time);
    }
  });
  const offState = playhead.on('state', (s) => {
    if (!s.playing) show(playhead.index, playhead.time);
  });
  return () => {
    offTime?.();
    offState?.();
  };
}
