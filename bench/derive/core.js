// The derive benchmark's body, for Node and the page alike: a synthetic capture, velocity,
// acceleration and angular velocity of every body through deriveSeries (the C++ analysis in wasm,
// a SPEC a call and as one list)
// and the same written straightforwardly in JS, alternating, and the floor (the output arrays
// allocated and written once). Returns medians in ms; never passes or fails.

// 300 Hz, bodies turning and moving smoothly, a gap of 5 frames every 1000 (as `sixdof derive --bench`).
export function synthCapture(frames, bodies) {
  const time = new Float64Array(frames);
  for (let k = 0; k < frames; k++) time[k] = k / 300;
  const list = [];
  for (let b = 0; b < bodies; b++) {
    const x = new Float64Array(frames), y = new Float64Array(frames), z = new Float64Array(frames);
    const rotation = new Float64Array(9 * frames);
    const tracked = new Uint8Array(frames);
    for (let k = 0; k < frames; k++) {
      if (k % 1000 < 5) {
        x[k] = y[k] = z[k] = NaN;
        rotation.fill(NaN, 9 * k, 9 * k + 9);
        continue;
      }
      tracked[k] = 1;
      const t = time[k] + 0.1 * b;
      const yaw = 0.7 * t, pitch = 0.3 * Math.sin(t);
      const cy = Math.cos(yaw), sy = Math.sin(yaw), cp = Math.cos(pitch), sp = Math.sin(pitch);
      rotation.set([cy * cp, sy * cp, -sp, -sy, cy, 0, cy * sp, sy * sp, cp], 9 * k); // Rz Ry, column-major
      x[k] = 1000 * Math.sin(0.5 * t);
      y[k] = 800 * Math.cos(0.3 * t);
      z[k] = 200 * t;
    }
    const nan = () => new Float64Array(frames).fill(NaN);
    list.push({ name: `body ${b}`, x, y, z, residual: nan(), angles: { names: ['Roll', 'Pitch', 'Yaw'], values: [nan(), nan(), nan()] }, rotation, tracked });
  }
  const frame = Int32Array.from({ length: frames }, (_, k) => k + 1);
  return { kind: '6D', metadata: { frequency: 300 }, frame, time, bodies: list, markers: [], channels: [] };
}

// ---- The same in plain JS ----------------------------------------------------------------------

function defined(tr, x, y, z, t, k) {
  return tr[k] && Number.isFinite(x[k]) && Number.isFinite(y[k]) && Number.isFinite(z[k]) && Number.isFinite(t[k]);
}

// Central differences on the real time base (the parabola through three samples), NaN at the
// edges of each tracked stretch: velocity, or acceleration with `second`.
export function jsDifferences(b, t, second) {
  const n = t.length;
  const out = [new Float64Array(n), new Float64Array(n), new Float64Array(n)];
  const p = [b.x, b.y, b.z];
  for (let k = 0; k < n; k++) {
    const ok = k > 0 && k < n - 1 && defined(b.tracked, b.x, b.y, b.z, t, k - 1) && defined(b.tracked, b.x, b.y, b.z, t, k) &&
      defined(b.tracked, b.x, b.y, b.z, t, k + 1);
    const h1 = ok ? t[k] - t[k - 1] : 0, h2 = ok ? t[k + 1] - t[k] : 0;
    for (let i = 0; i < 3; i++) {
      if (!(h1 > 0 && h2 > 0)) {
        out[i][k] = NaN;
        continue;
      }
      const d1 = (p[i][k] - p[i][k - 1]) / h1, d2 = (p[i][k + 1] - p[i][k]) / h2;
      out[i][k] = second ? (2 * (d2 - d1)) / (h1 + h2) : (h2 * d1 + h1 * d2) / (h1 + h2);
    }
  }
  return out;
}

// Unit quaternion (w, x, y, z) of a column-major rotation matrix (Shepperd's method).
function quaternion(r, o, q, at) {
  const m00 = r[o], m10 = r[o + 1], m20 = r[o + 2], m01 = r[o + 3], m11 = r[o + 4], m21 = r[o + 5], m02 = r[o + 6], m12 = r[o + 7], m22 = r[o + 8];
  const tr = m00 + m11 + m22;
  let w, x, y, z;
  if (tr > 0) {
    const s = 2 * Math.sqrt(tr + 1);
    w = 0.25 * s; x = (m21 - m12) / s; y = (m02 - m20) / s; z = (m10 - m01) / s;
  } else if (m00 > m11 && m00 > m22) {
    const s = 2 * Math.sqrt(1 + m00 - m11 - m22);
    w = (m21 - m12) / s; x = 0.25 * s; y = (m01 + m10) / s; z = (m02 + m20) / s;
  } else if (m11 > m22) {
    const s = 2 * Math.sqrt(1 + m11 - m00 - m22);
    w = (m02 - m20) / s; x = (m01 + m10) / s; y = 0.25 * s; z = (m12 + m21) / s;
  } else {
    const s = 2 * Math.sqrt(1 + m22 - m00 - m11);
    w = (m10 - m01) / s; x = (m02 + m20) / s; y = (m12 + m21) / s; z = 0.25 * s;
  }
  q[at] = w; q[at + 1] = x; q[at + 2] = y; q[at + 3] = z;
}

// Global angular velocity (deg/s): the rotation vector of q_k+1 conj(q_k-1) over t_k+1 - t_k-1.
export function jsAngularVelocity(b, t) {
  const n = t.length;
  const q = new Float64Array(4 * n);
  for (let k = 0; k < n; k++) {
    if (b.tracked[k]) quaternion(b.rotation, 9 * k, q, 4 * k);
    else q.fill(NaN, 4 * k, 4 * k + 4);
  }
  const out = [new Float64Array(n), new Float64Array(n), new Float64Array(n)];
  const deg = 180 / Math.PI;
  for (let k = 0; k < n; k++) {
    const a = 4 * (k - 1), c = 4 * (k + 1), dt = t[k + 1] - t[k - 1];
    if (k === 0 || k === n - 1 || !b.tracked[k - 1] || !b.tracked[k + 1] || !(dt > 0)) {
      out[0][k] = out[1][k] = out[2][k] = NaN;
      continue;
    }
    // q = q_c * conj(q_a)
    const aw = q[a], ax = -q[a + 1], ay = -q[a + 2], az = -q[a + 3];
    const cw = q[c], cx = q[c + 1], cy = q[c + 2], cz = q[c + 3];
    let w = cw * aw - cx * ax - cy * ay - cz * az;
    let x = cw * ax + cx * aw + cy * az - cz * ay;
    let y = cw * ay - cx * az + cy * aw + cz * ax;
    let z = cw * az + cx * ay - cy * ax + cz * aw;
    if (w < 0) { w = -w; x = -x; y = -y; z = -z; }
    const s = Math.hypot(x, y, z);
    const f = s > 1e-12 ? (2 * Math.atan2(s, w)) / s : 2;
    out[0][k] = (f * x * deg) / dt;
    out[1][k] = (f * y * deg) / dt;
    out[2][k] = (f * z * deg) / dt;
  }
  return out;
}

// ---- Runs ---------------------------------------------------------------------------------------

const median = (xs) => {
  const s = [...xs].sort((a, b) => a - b);
  return s.length % 2 ? s[(s.length - 1) / 2] : (s[s.length / 2 - 1] + s[s.length / 2]) / 2;
};

// Each run: every body's velocity, acceleration and global angular velocity, by each side: the
// wasm a SPEC a call (as the viewer's Add does) and as one list of the 30 SPECs (a link's).
// `cpu`, where given, is an async clock of CPU ms (Chromium: the renderer's, from /proc), which a
// loaded machine disturbs far less than the wall clock.
export async function runDeriveBench(deriveSeries, capture, runs, now = () => performance.now(), cpu = null) {
  const bodies = capture.bodies;
  const n = capture.time.length;
  const times = { wasm: [], list: [], js: [], floor: [] };
  const cpus = { wasm: [], list: [], js: [], floor: [] };
  const specs = bodies.flatMap((b) => [`velocity:${b.name}`, `acceleration:${b.name}`, `angvel:${b.name}`]);
  let check = 0;
  // Every side keeps what it made until it ends, as a caller keeps its results: an array dropped
  // at once lets the next reuse its pages, which no caller holding 90 columns would see.
  let kept = [];
  const sides = {
    async wasm() {
      for (const s of specs) kept.push(await deriveSeries(capture, s));
    },
    async list() {
      kept.push(...(await deriveSeries(capture, specs)));
    },
    async js() {
      for (const b of bodies) {
        kept.push(
          { values: jsDifferences(b, capture.time, false) },
          { values: jsDifferences(b, capture.time, true) },
          { values: jsAngularVelocity(b, capture.time) },
        );
      }
    },
    async floor() {
      for (let i = 0; i < 9 * bodies.length; i++) kept.push({ values: [new Float64Array(n).fill(i)] });
    },
  };
  const drop = () => {
    for (const r of kept) check += r.values[0][n >> 1];
    kept = [];
    globalThis.gc?.(); // (--expose-gc) the next side starts with them freed, not with a collection due
  };
  for (let r = 0; r < runs; r++) {
    for (const side of r % 2 ? ['js', 'list', 'wasm', 'floor'] : ['wasm', 'list', 'js', 'floor']) {
      const c0 = cpu && (await cpu());
      const t0 = now();
      await sides[side]();
      times[side].push(now() - t0);
      if (cpu) cpus[side].push((await cpu()) - c0);
      drop();
    }
  }
  // Agreement where both are defined (the JS side does not project matrices onto rotations).
  const b = bodies[0];
  const w = (await deriveSeries(capture, `angvel:${b.name}`)).values, j = jsAngularVelocity(b, capture.time);
  const v = (await deriveSeries(capture, `velocity:${b.name}`)).values, jv = jsDifferences(b, capture.time, false);
  let maxDiff = 0;
  for (let k = 0; k < n; k++) {
    for (let i = 0; i < 3; i++) {
      if (Number.isFinite(w[i][k]) && Number.isFinite(j[i][k])) maxDiff = Math.max(maxDiff, Math.abs(w[i][k] - j[i][k]));
      if (Number.isFinite(v[i][k]) && Number.isFinite(jv[i][k])) maxDiff = Math.max(maxDiff, Math.abs(v[i][k] - jv[i][k]));
    }
  }
  const stats = (t) => {
    const above = (side) => median(side.map((w, i) => w - t.floor[i]));
    return { wasm: median(t.wasm), list: median(t.list), js: median(t.js), floor: median(t.floor), above: above(t.wasm), listAbove: above(t.list) };
  };
  return { frames: n, bodies: bodies.length, runs, ...stats(times), cpu: cpu ? stats(cpus) : null, maxDiff, check: Number.isFinite(check) };
}

// Above the floor: the median over runs of (wasm - floor) in the same run. CPU: Node's own, or
// the renderer's in Chromium.
export function formatDeriveResult(where, r) {
  const ms = (v) => v.toFixed(0).padStart(7);
  const lines = (t, unit) => [
    `  deriveSeries, a SPEC a call ${ms(t.wasm)} ms${unit}`,
    `  deriveSeries, one list      ${ms(t.list)} ms${unit}`,
    `  plain JS                    ${ms(t.js)} ms${unit}   wasm/JS ${(t.wasm / t.js).toFixed(2)}, list/JS ${(t.list / t.js).toFixed(2)}`,
    `  floor (outputs written)     ${ms(t.floor)} ms${unit}`,
    `  above the floor: a SPEC a call ${ms(t.above)} ms${unit}, one list ${ms(t.listAbove)} ms${unit}`,
  ];
  return [
    `${where}: velocity, acceleration, angular velocity of ${r.bodies} bodies x ${r.frames} frames, medians of ${r.runs} runs`,
    ...lines(r, ''),
    ...(r.cpu ? lines(r.cpu, ' CPU') : []),
    `  largest difference wasm - JS where both defined: ${r.maxDiff.toExponential(2)}`,
  ].join('\n');
}
