// A synthetic force file for the force-plate tests (Vitest's plate-load.test.js and the e2e
// forceplates.test.mjs): QTM's force TSV layout, one plate, written here so that its truth is known.

// A one-plate force file, 1000 Hz, 1 s, plate 600 x 400 mm about (300, 0, 0): Force_Z = offset +
// sign * 800 sin over 0.2-0.6 s (+ a small alternating noise), COP along x over the contact, and
// `wild` mm in COP_X at the contact's first six samples (two or three of them loaded) and everywhere
// outside it (an unzeroed plate's COP of noise). `name`: the plate's, as the file gives it.
export function plateFile({ coordinates = 'local', offset = -56, sign = 1, wild = -12000, name = 'Synthetic' } = {}) {
  const head = [
    'NO_OF_SAMPLES\t1000', 'FREQUENCY\t1000', 'TIME_STAMP\t2026-03-12, 10:21:33.418\t86432.5', 'FIRST_SAMPLE\t1',
    `DESCRIPTION\tForce data in ${coordinates === 'lab' ? 'world (lab)' : 'local (force plate)'} coordinates`, 'DATA_INCLUDED\tForce',
    'FORCE_PLATE_TYPE\tKistler', 'FORCE_PLATE_MODEL\t9281E', `FORCE_PLATE_NAME\t${name}`,
    ...[['POSX_POSY', 600, -200], ['NEGX_POSY', 0, -200], ['NEGX_NEGY', 0, 200], ['POSX_NEGY', 600, 200]].flatMap(([n, x, y]) => [
      `FORCE_PLATE_CORNER_${n}_X\t${x}`, `FORCE_PLATE_CORNER_${n}_Y\t${y}`, `FORCE_PLATE_CORNER_${n}_Z\t0`,
    ]),
    'FORCE_PLATE_LENGTH\t600', 'FORCE_PLATE_WIDTH\t400',
    'SAMPLE\tTIME\tForce_X\tForce_Y\tForce_Z\tMoment_X\tMoment_Y\tMoment_Z\tCOP_X\tCOP_Y\tCOP_Z',
  ];
  const rows = [];
  for (let i = 0; i < 1000; i++) {
    const t = i / 1000;
    const on = t >= 0.2 && t < 0.6;
    const load = on ? 800 * Math.sin((Math.PI * (t - 0.2)) / 0.4) : 0;
    const fz = offset + sign * load + (i % 2 ? 3 : -3);
    const copX = on && i >= 206 ? -200 + 1000 * (t - 0.2) : wild;
    rows.push([i + 1, t.toFixed(5), 0.5, 0.2, fz.toFixed(6), 0, 0, 0, copX.toFixed(6), 10, 0].join('\t'));
  }
  return new TextEncoder().encode([...head, ...rows, ''].join('\n'));
}
