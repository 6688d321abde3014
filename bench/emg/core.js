// The EMG benchmark (issue 28), for Node and the page alike: the linear envelope (emg:CHANNEL:
// mean removed, 20-450 Hz band-pass, rectified, 6 Hz low-pass) of 16 channels at 2 kHz for 10
// minutes (19.2 M samples) by deriveSeries on the wasm, beside the floor: each channel copied
// once (into the module) and its result array written once, fresh (sliced out). Medians; never
// passes or fails.

const HZ = 2000;

// An analog capture of `channels` channels of `seconds` s: noise bursts on a quiet floor.
export function synthEmg(channels = 16, seconds = 600) {
  const n = Math.round(seconds * HZ);
  const time = Float64Array.from({ length: n }, (_, k) => k / HZ);
  let s = 1;
  const noise = () => (s = (s * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5;
  const list = Array.from({ length: channels }, (_, c) => {
    const values = new Float64Array(n);
    for (let k = 0; k < n; k++) values[k] = 0.01 + ((k + 400 * c) % 2000 < 800 ? 0.4 : 0.004) * noise();
    return { name: `EMG ${c + 1}`, values };
  });
  return {
    kind: 'analog', metadata: { frequency: HZ }, events: [], warnings: [], frame: Int32Array.from(time, (_, k) => k + 1), time,
    bodies: [], markers: [], channels: list, segments: [], skeletonName: '', forcePlates: [], typeNames: [],
  };
}

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

export async function runEmgBench(api, { channels = 16, seconds = 600, runs = 5, now = () => performance.now() } = {}) {
  const capture = synthEmg(channels, seconds);
  const specs = capture.channels.map((c) => `emg:${c.name}`);
  const t = { api: [], floor: [] };
  let check = 0;
  for (let r = 0; r < runs; r++) {
    for (const side of r % 2 ? ['floor', 'api'] : ['api', 'floor']) {
      const t0 = now();
      if (side === 'api') {
        const results = await api.deriveSeries(capture, specs);
        check = results[0].values[0][HZ];
      } else {
        for (const c of capture.channels) {
          const into = new Float64Array(c.values.length);
          into.set(c.values);
          check += into.slice()[0];
        }
      }
      t[side].push(now() - t0);
    }
  }
  return {
    channels, seconds, samples: channels * capture.time.length, api: median(t.api), floor: median(t.floor),
    above: median(t.api.map((w, i) => w - t.floor[i])), check,
  };
}

export function formatEmgResult(where, r) {
  const ms = (v) => v.toFixed(0);
  return [
    `${where}: envelope of ${r.channels} channels x ${r.seconds} s at 2 kHz (${(r.samples / 1e6).toFixed(1)} M samples), medians`,
    `  deriveSeries ${ms(r.api)} ms, floor (each channel copied in, its result written once) ${ms(r.floor)} ms, above the floor ${ms(r.above)} ms`,
  ].join('\n');
}
