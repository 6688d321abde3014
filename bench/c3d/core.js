// The C3D benchmark (issue 29), for Node and the page alike: one synthetic trial of 100 markers,
// written as a float (Intel) C3D and as the QTM 3D TSV of the same values, read by
//   c3d    parseCapture on the C3D's bytes (the C++ reader in wasm, the arrays copied out once),
//   tsv    parseCapture on the TSV's bytes (the TSV reader, the same arrays),
//   js     a plain JS DataView loop over the C3D's frames, the layout taken from its header,
//          into the same arrays (each marker's x, y, z as Float64Array, tracked as Uint8Array),
//   open   (the page only) openCapture on the C3D as a Blob (made once, outside the times, as a
//          dropped File is): the Worker, the transfer back, with its stages (ParseStats),
//   base   (with --baseline REV) the same through REV's web/lib, alternating with open,
//   floor  the same arrays allocated fresh and written once (fill), with no reading at all,
// alternating their order run by run. Medians; the ratios are of medians. Never passes or fails.

const MARKERS = 100;
const RATE = 200;
const BLOCK = 512;

// The value of marker p, coordinate k, at frame f: smooth, and a multiple of 1/8 mm, so a float32
// holds it exactly and the TSV's three decimals write it exactly: both files hold the same numbers.
const value = (p, k, f) => Math.round(8 * (1000 * Math.sin(0.001 * f * (1 + (p % 7)) + k + p) + 200 * k + 1200)) / 8;

// Frames for about `mb` MB of C3D (16 bytes a marker a frame); the header's int16 frame count
// caps it at 65,535 (about 105 MB).
export const framesFor = (mb) => Math.min(65535, Math.round((mb * 1e6) / (16 * MARKERS)));

// An Intel float C3D: the header, one parameter block (POINT:USED, SCALE -1, RATE, DATA_START,
// FRAMES, UNITS, LABELS), then the frames (x, y, z, residual 0 per marker).
export function synthC3d(frames) {
  const params = [];
  const text = (s) => [...s].map((c) => c.charCodeAt(0));
  const group = (name, id) => params.push([name.length, -id & 0xff, ...text(name), 0, 0, 0]); // link, no description
  const param = (name, id, type, dims, data) => params.push([name.length, id, ...text(name), 0, 0, type & 0xff, dims.length, ...dims, ...data, 0]);
  const i16 = (v) => [v & 0xff, (v >> 8) & 0xff];
  const f32 = (v) => [...new Uint8Array(Float32Array.of(v).buffer)];
  const labels = Array.from({ length: MARKERS }, (_, p) => `M${String(p + 1).padStart(3, '0')}`);
  const dataBlock = 4;
  group('POINT', 1);
  param('USED', 1, 2, [], i16(MARKERS));
  param('SCALE', 1, 4, [], f32(-1));
  param('RATE', 1, 4, [], f32(RATE));
  param('DATA_START', 1, 2, [], i16(dataBlock));
  param('FRAMES', 1, 2, [], i16(frames));
  param('UNITS', 1, -1, [2], text('mm'));
  param('LABELS', 1, -1, [4, MARKERS], labels.flatMap(text));
  // Each record's link: the bytes from the link itself to the next record.
  const records = params.map((r, i) => {
    const head = 2 + r[0];
    const link = i === params.length - 1 ? 0 : r.length - head;
    return [...r.slice(0, head), ...i16(link), ...r.slice(head + 2)];
  });
  const paramBytes = [1, 0x50, dataBlock - 2, 84, ...records.flat()];
  if (paramBytes.length > (dataBlock - 2) * BLOCK) throw new Error('synthC3d: the parameters outgrew their blocks');
  const bytes = new Uint8Array((dataBlock - 1) * BLOCK + Math.ceil((frames * MARKERS * 16) / BLOCK) * BLOCK);
  const head = new DataView(bytes.buffer);
  bytes[0] = 2;
  bytes[1] = 0x50;
  head.setUint16(2, MARKERS, true);
  head.setUint16(4, 0, true); // analog samples per frame
  head.setUint16(6, 1, true);
  head.setUint16(8, frames, true);
  head.setUint16(10, 0, true);
  head.setFloat32(12, -1, true);
  head.setUint16(16, dataBlock, true);
  head.setUint16(18, 0, true);
  head.setFloat32(20, RATE, true);
  bytes.set(paramBytes, BLOCK);
  const data = new Float32Array(bytes.buffer, (dataBlock - 1) * BLOCK, frames * MARKERS * 4);
  for (let f = 0, i = 0; f < frames; f++) {
    for (let p = 0; p < MARKERS; p++, i += 4) {
      data[i] = value(p, 0, f);
      data[i + 1] = value(p, 1, f);
      data[i + 2] = value(p, 2, f);
    }
  }
  return bytes;
}

// The QTM 3D TSV of the same trial (the key block QTM writes, three decimals), as UTF-8 bytes.
export function synthTsv(frames) {
  const names = Array.from({ length: MARKERS }, (_, p) => `M${String(p + 1).padStart(3, '0')}`);
  const lines = [
    `NO_OF_FRAMES\t${frames}`, 'NO_OF_CAMERAS\t8', `NO_OF_MARKERS\t${MARKERS}`, `FREQUENCY\t${RATE}`, 'NO_OF_ANALOG\t0',
    'ANALOG_FREQUENCY\t0', 'DESCRIPTION\t--', 'TIME_STAMP\t2026-12-25, 12:00:00.000\t100.0', 'DATA_INCLUDED\t3D',
    `MARKER_NAMES\t${names.join('\t')}`, ['Frame', 'Time', ...names.flatMap((n) => [`${n} X`, `${n} Y`, `${n} Z`])].join('\t'),
  ];
  const chunks = [new TextEncoder().encode(`${lines.join('\n')}\n`)];
  const encoder = new TextEncoder();
  let block = [];
  for (let f = 0; f < frames; f++) {
    const row = [String(f + 1), (f / RATE).toFixed(5)];
    for (let p = 0; p < MARKERS; p++) for (let k = 0; k < 3; k++) row.push(value(p, k, f).toFixed(3));
    block.push(row.join('\t'));
    if (block.length === 1000 || f === frames - 1) {
      chunks.push(encoder.encode(`${block.join('\n')}\n`));
      block = [];
    }
  }
  const out = new Uint8Array(chunks.reduce((n, c) => n + c.length, 0));
  chunks.reduce((at, c) => (out.set(c, at), at + c.length), 0);
  return out;
}

// The arrays a 3D capture of `frames` frames holds: frame, time, and per marker x, y, z, tracked.
function emptyArrays(frames) {
  return {
    frame: new Int32Array(frames),
    time: new Float64Array(frames),
    markers: Array.from({ length: MARKERS }, () => ({ x: new Float64Array(frames), y: new Float64Array(frames), z: new Float64Array(frames), tracked: new Uint8Array(frames) })),
  };
}

// A plain JS reader of a float Intel C3D's points: the layout from the header (points, analog
// words per frame, first and last frame, data block, rate), the frames read with a DataView, an
// invalid point (a negative fourth word) a gap.
export function dataViewRead(bytes) {
  const v = new DataView(bytes.buffer, bytes.byteOffset, bytes.byteLength);
  const points = v.getUint16(2, true);
  const analog = v.getUint16(4, true);
  const frames = v.getUint16(8, true) - v.getUint16(6, true) + 1;
  let at = (v.getUint16(16, true) - 1) * BLOCK;
  const rate = v.getFloat32(20, true);
  const out = emptyArrays(frames);
  for (let f = 0; f < frames; f++) {
    out.frame[f] = f + 1;
    out.time[f] = f / rate;
    for (let p = 0; p < points; p++, at += 16) {
      const m = out.markers[p];
      if (v.getFloat32(at + 12, true) < 0) {
        m.x[f] = m.y[f] = m.z[f] = NaN;
        continue;
      }
      m.x[f] = v.getFloat32(at, true);
      m.y[f] = v.getFloat32(at + 4, true);
      m.z[f] = v.getFloat32(at + 8, true);
      m.tracked[f] = 1;
    }
    at += analog * 4;
  }
  return out;
}

function floor(frames) {
  const out = emptyArrays(frames);
  out.frame.fill(1);
  out.time.fill(1);
  for (const m of out.markers) for (const a of [m.x, m.y, m.z, m.tracked]) a.fill(1);
  return out;
}

const median = (xs) => [...xs].sort((a, b) => a - b)[xs.length >> 1];

// The stages of an open (ParseStats, from the Worker and the page), ms.
const STAGES = ['startMs', 'loadMs', 'readMs', 'feedMs', 'buildMs', 'receiptMs'];

// api: { parseCapture[, openCapture[, openBaseline]] } of web/lib (openBaseline: another
// revision's openCapture). gc: a full collection between runs, where the
// host has one, so that one side's garbage is not collected in another's time.
export async function runC3dBench(api, { mb = 100, runs = 5, now = () => performance.now(), gc = globalThis.gc } = {}) {
  const frames = framesFor(mb);
  const c3d = synthC3d(frames);
  const tsv = synthTsv(frames);
  const sides = ['c3d', 'tsv', 'js', ...(api.openCapture ? ['open'] : []), ...(api.openBaseline ? ['base'] : []), 'floor'];
  const t = Object.fromEntries(sides.map((s) => [s, []]));
  const stages = { open: [], base: [] };
  const blob = api.openCapture ? new Blob([c3d]) : null;
  let check = null;
  for (let r = 0; r < runs; r++) {
    for (const side of r % 2 ? [...sides].reverse() : sides) {
      if (gc) gc();
      const t0 = now();
      let out;
      if (side === 'c3d') out = await api.parseCapture(c3d);
      else if (side === 'tsv') out = await api.parseCapture(tsv);
      else if (side === 'open' || side === 'base') {
        const open = side === 'open' ? api.openCapture : api.openBaseline;
        out = await open(blob, { onStats: (s) => stages[side].push(s) });
      }
      else if (side === 'js') out = dataViewRead(c3d);
      else out = floor(frames);
      t[side].push(now() - t0);
      // The three readers read the same numbers: one marker's z in the last frame.
      if (side !== 'floor' && r === 0) {
        const z = out.markers[MARKERS - 1].z[frames - 1];
        if (check === null) check = z;
        else if (z !== check) throw new Error(`${side} read ${z}, another reader ${check}`);
      }
      out = null;
    }
  }
  const m = Object.fromEntries(sides.map((s) => [s, median(t[s])]));
  const stageMedians = (list) => Object.fromEntries(STAGES.filter((k) => list.length && list[0][k] !== undefined).map((k) => [k, median(list.map((s) => s[k]))]));
  return { frames, markers: MARKERS, c3dBytes: c3d.length, tsvBytes: tsv.length, runs, ms: m,
    stages: { open: stageMedians(stages.open), base: stageMedians(stages.base) } };
}

export function formatC3dResult(where, r) {
  const ms = (v) => `${v.toFixed(1)} ms`;
  const x = (a, b) => `${(a / b).toFixed(2)}x`;
  const mbs = (bytes, v) => `${(bytes / 1e3 / v).toFixed(0)} MB/s`;
  const { ms: m } = r;
  const lines = [
    `${where}: ${r.markers} markers x ${r.frames} frames; C3D ${(r.c3dBytes / 1e6).toFixed(1)} MB, TSV ${(r.tsvBytes / 1e6).toFixed(1)} MB; medians of ${r.runs} runs`,
    `  C3D parseCapture (wasm)       ${ms(m.c3d)}  ${mbs(r.c3dBytes, m.c3d)} of C3D, ${x(m.c3d, m.floor)} the floor`,
    `  TSV parseCapture, same data   ${ms(m.tsv)}  ${mbs(r.tsvBytes, m.tsv)} of TSV, ${x(m.tsv, m.c3d)} the C3D's time`,
    `  plain JS DataView loop        ${ms(m.js)}  ${x(m.js, m.c3d)} the C3D's time, ${x(m.js, m.floor)} the floor`,
  ];
  const stages = (st) => Object.entries(st).map(([k, v]) => `${k.replace('Ms', '')} ${v.toFixed(0)}`).join(', ');
  if (m.open !== undefined) {
    lines.push(`  C3D openCapture (Worker, Blob) ${ms(m.open)}  ${x(m.open, m.floor)} the floor, ${x(m.open, m.c3d)} parseCapture`);
    lines.push(`    stages (medians, ms): ${stages(r.stages.open)}`);
  }
  if (m.base !== undefined) {
    lines.push(`  the same, baseline ${r.baseline}  ${ms(m.base)}  ${x(m.base, m.floor)} the floor; this tree ${x(m.open, m.base)} the baseline`);
    lines.push(`    stages (medians, ms): ${stages(r.stages.base)}`);
  }
  lines.push(`  floor (the arrays written once) ${ms(m.floor)}`);
  return lines.join('\n');
}
