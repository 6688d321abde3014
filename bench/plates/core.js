// The force-plate benchmark (issue 28), for Node and the page alike: plateContacts' per-contact
// figures for an hour of 4-plate data at 1000 Hz (4 x 3.6 M samples of Force_Z, running-like
// contacts of 0.25 s every 0.7 s on each plate, about 20,500 in all), beside the floor: each
// plate's force and time copied once into arrays allocated before the runs, the copy the API
// makes into the wasm heap (grown by its first run and reused after). Medians; never passes or
// fails.

const HZ = 1000;
const SECONDS = 3600;
const PLATES = 4;

// One plate's capture: its vertical force in lab axes (a load reads negative) over a 15 N
// offset with noise, and the time base (shared by the four plates: one clock).
function synthPlate(time, index) {
  const n = time.length;
  const fz = new Float64Array(n);
  let s = index + 1;
  const noise = () => ((s = (s * 1103515245 + 12345) % 2147483648) / 2147483648 - 0.5) * 4;
  const shift = index * 0.17;
  for (let k = 0; k < n; k++) {
    const phase = ((time[k] + shift) % 0.7) / 0.25; // a 0.25 s contact every 0.7 s
    const load = phase < 1 ? 1800 * Math.sin(Math.PI * phase) + 600 * Math.exp(-(((phase - 0.12) / 0.03) ** 2)) : 0;
    fz[k] = 15 - load + noise();
  }
  return {
    kind: 'force', metadata: {}, events: [], warnings: [], frame: Int32Array.from(time, (_, k) => k + 1), time, bodies: [], markers: [],
    channels: [{ name: 'Force_Z', values: fz }], segments: [], skeletonName: '', typeNames: [],
    forcePlates: [{ name: `Plate ${index + 1}`, coordinates: 'lab', corners: [], force: [-1, -1, 0], moment: [-1, -1, -1], cop: [-1, -1, -1] }],
  };
}

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

export async function runPlatesBench(api, { runs = 5, seconds = SECONDS, now = () => performance.now() } = {}) {
  const time = Float64Array.from({ length: seconds * HZ }, (_, k) => k / HZ);
  const captures = Array.from({ length: PLATES }, (_, i) => synthPlate(time, i));
  const into = captures.map((c) => [new Float64Array(c.time.length), new Float64Array(c.time.length)]);
  for (const pair of into) pair.forEach((a) => a.fill(0)); // touched: the heap's pages are, after a first run
  const t = { api: [], floor: [] };
  let contacts = 0;
  for (let r = 0; r < runs; r++) {
    for (const side of r % 2 ? ['floor', 'api'] : ['api', 'floor']) {
      const t0 = now();
      if (side === 'api') {
        const res = await api.plateContacts(captures);
        contacts = res.plates.reduce((n, p) => n + p.contacts.length, 0);
      } else {
        captures.forEach((c, i) => {
          into[i][0].set(c.time);
          into[i][1].set(c.channels[0].values);
        });
      }
      t[side].push(now() - t0);
    }
  }
  const above = median(t.api.map((w, i) => w - t.floor[i]));
  return { seconds, plates: PLATES, samples: time.length, contacts, api: median(t.api), floor: median(t.floor), above };
}

export function formatPlatesResult(where, r) {
  const ms = (v) => v.toFixed(1);
  return [
    `${where}: ${r.plates} plates x ${r.seconds} s at ${HZ} Hz (${r.samples} samples each), ${r.contacts} contacts, medians`,
    `  plateContacts ${ms(r.api)} ms, floor (each plate's force and time copied once) ${ms(r.floor)} ms, above the floor ${ms(r.above)} ms`,
  ].join('\n');
}
