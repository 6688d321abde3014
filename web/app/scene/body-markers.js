// A rigid body's own markers, and the size of a glyph that fits them. The model does not link a
// 6D body to the markers of a 3D file; QTM names a rigid body's markers after it ('Drone - 1',
// 'Drone_2'), and otherwise its markers are those that stay at one distance from the body's
// origin, within reach of it, while both are tracked. A glyph sized from them neither hides them
// (the default cube) nor dwarfs them (a quadcopter ten times their span).

const SAMPLES = 400; // body samples looked at, spread over the capture
const MIN_SHARED = 10; // samples where both are tracked, for a marker found by distance
const RIGID_MM = 5; // how far a marker's distance from the origin may vary (p10 to p90), at least
const RIGID_SHARE = 0.05; // ... or this share of that distance

// Whether marker `name` is named after body `body`: it starts with the body's name, followed by
// nothing or anything but a letter ('Drone - 1', 'Drone2', not 'Drones' or 'DroneElCapitan').
export function namedAfter(name, body) {
  const n = String(name ?? '').toLowerCase();
  const b = String(body ?? '').trim().toLowerCase();
  return !!b && n.startsWith(b) && !/\p{L}/u.test(n.charAt(b.length));
}

function quantile(sorted, q) {
  return sorted[Math.min(sorted.length - 1, Math.max(0, Math.round(q * (sorted.length - 1))))];
}

// The distances from the body's origin of one marker at the sampled body samples where both are
// tracked, sorted (mm). marker.at(j): the marker's sample at the body's sample j, or -1.
function distances(body, marker) {
  const out = [];
  const n = body.x.length;
  const step = Math.max(1, Math.floor(n / SAMPLES));
  for (let j = 0; j < n; j += step) {
    if (!body.tracked[j]) continue;
    const k = marker.at(j);
    if (k < 0 || !marker.tracked[k]) continue;
    const d = Math.hypot(marker.x[k] - body.x[j], marker.y[k] - body.y[j], marker.z[k] - body.z[j]);
    if (Number.isFinite(d)) out.push(d);
  }
  return out.sort((a, b) => a - b);
}

// body: { name, x, y, z, tracked }; markers: [{ name, x, y, z, tracked, at(j) }]; reach (mm): how
// far from the origin a marker found by distance may be. Returns { markers: indices into
// `markers`, radius: the largest median distance of them from the origin (mm), or 0 when none }.
export function ownMarkers(body, markers, reach) {
  const named = markers.map((m, i) => (namedAfter(m.name, body.name) ? i : -1)).filter((i) => i >= 0);
  const found = [];
  let radius = 0;
  markers.forEach((m, i) => {
    if (named.length && !named.includes(i)) return;
    const d = distances(body, m);
    if (!d.length) return;
    const median = quantile(d, 0.5);
    const rigid = d.length >= MIN_SHARED && median <= reach && quantile(d, 0.9) - quantile(d, 0.1) <= Math.max(RIGID_MM, RIGID_SHARE * median);
    if (!named.length && !rigid) return;
    found.push(i);
    radius = Math.max(radius, median);
  });
  return { markers: found, radius };
}
