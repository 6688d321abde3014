// Text for numbers, sizes and lengths, in one place so every panel writes them alike.
// A value that is not a finite number shows as `missing` (an em dash unless said otherwise).

export const round = (v, digits) => Number(Number(v).toFixed(digits));

// v with `digits` decimals and an optional unit suffix ("12.50 mm"), or `missing`.
export function fixed(v, digits, unit = '', missing = '—') {
  return Number.isFinite(v) ? `${v.toFixed(digits)}${unit}` : missing;
}

// A plot reading: fewer decimals as the magnitude grows (1234.5, 123.45, 12.345).
export function reading(v) {
  if (!Number.isFinite(v)) return '—';
  const a = Math.abs(v);
  return v.toFixed(a >= 1000 ? 1 : a >= 100 ? 2 : 3);
}

// Decimal byte sizes with decimals fixed per unit ("1.5 MB"; web/lib/sizes.js, beside the
// reader's own form for sentences); '' for anything that is not a size.
export { fixedBytes as bytes } from '../lib/sizes.js';

// A length given in millimetres, in metres from 1 m up ("500 mm", "2 m").
export const length = (mm) => (mm >= 1000 ? `${mm / 1000} m` : `${mm} mm`);

export const plural = (n, one, many = `${one}s`) => `${n} ${n === 1 ? one : many}`;

// The time axis of a capture, [first, last] in s, never empty (one frame: [t, t + 1]).
export function timeSpan(times) {
  if (!times?.length) return [0, 1];
  const a = times[0];
  const b = times[times.length - 1];
  return [a, b > a ? b : a + 1];
}
