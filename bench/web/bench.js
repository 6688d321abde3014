// The page side of the benchmark (bench/web/run.mjs drives it through playwright-core). Each
// contestant starts from the same File-like Blob and ends with the same typed arrays in this page:
// frame (Int32Array), time, and per body x, y, z, three angles, residual (Float64Array) and the
// rotation (Float64Array, 9 per frame).
//   ours   openCapture(blob) (and openCapture(file), the same bytes as a File read from disk): Blob.stream() -> wasm reader in a module Worker -> arrays transferred
//   papa   Papa.parse(blob, { worker: true, dynamicTyping: true }) -> rows -> typed arrays
//   d3     blob.text() -> d3.tsvParseRows(text, row => parseFloat...) -> typed arrays
import { tsvParseRows } from 'd3-dsv';
import Papa from 'papaparse';
import papaSource from 'papaparse/papaparse.min.js?raw';
import { openCapture, parseCapture } from '../../web/lib/index.js';
import { compileWasm, loadModule } from '../../web/lib/loader.js';

// Papa's worker mode builds its worker from moduleFactory.toString(), which breaks once a bundler
// has rewritten the module (Papa 5.7 + Vite 8: "reading 'skipEmptyLines'", mholt/PapaParse
// #1122, #1145). Give it the worker an unbundled page would get: the file as shipped.
Papa.BLOB_URL = URL.createObjectURL(new Blob(['self.IS_PAPA_WORKER = true;\n', papaSource], { type: 'text/javascript' }));

const FIELDS = 16; // per body: X Y Z, 3 angles, Residual, Rot[0..8]; then one empty column

let blob = null;
let bytes = null;
let kept = null; // the last result, held so memory can be measured with the arrays alive

async function load(url) {
  blob = null;
  bytes = null;
  kept = null;
  blob = await (await fetch(url)).blob();
  return blob.size;
}

async function loadBytes() {
  bytes = new Uint8Array(await blob.arrayBuffer());
  return bytes.length;
}

function dropBytes() {
  bytes = null;
}

function emptyArrays(frames, bodies) {
  return {
    frame: new Int32Array(frames),
    time: new Float64Array(frames),
    bodies: Array.from({ length: bodies }, () => ({
      x: new Float64Array(frames),
      y: new Float64Array(frames),
      z: new Float64Array(frames),
      angles: [new Float64Array(frames), new Float64Array(frames), new Float64Array(frames)],
      residual: new Float64Array(frames),
      rotation: new Float64Array(9 * frames),
    })),
  };
}

// Fills frame i of `out` from a row of numbers (Papa) or strings (d3, with parseFloat).
function fillRow(out, i, row, num) {
  out.frame[i] = num(row[0]);
  out.time[i] = num(row[1]);
  for (let b = 0; b < out.bodies.length; b++) {
    const o = out.bodies[b];
    const at = 2 + b * (FIELDS + 1);
    o.x[i] = num(row[at]);
    o.y[i] = num(row[at + 1]);
    o.z[i] = num(row[at + 2]);
    o.angles[0][i] = num(row[at + 3]);
    o.angles[1][i] = num(row[at + 4]);
    o.angles[2][i] = num(row[at + 5]);
    o.residual[i] = num(row[at + 6]);
    for (let k = 0; k < 9; k++) o.rotation[9 * i + k] = num(row[at + 7 + k]);
  }
}

function bodiesIn(headerRow) {
  return Math.floor((headerRow.length - 2 + 1) / (FIELDS + 1));
}

// fromDisk: the File that run.mjs put in the page's file input (what a drop or the file chooser
// gives: read from disk by the browser), instead of the Blob fetched into memory.
async function ours(fromDisk = false) {
  let stats = null;
  const source = fromDisk ? document.querySelector('#file').files[0] : blob;
  if (!source) throw new Error('no file in the input');
  const t0 = performance.now();
  const c = await openCapture(source, { onStats: (s) => (stats = s) });
  const ms = performance.now() - t0;
  kept = { frame: c.frame, time: c.time, bodies: c.bodies };
  return { ms, frames: c.frame.length, stats };
}

function papa() {
  return new Promise((resolve, reject) => {
    const t0 = performance.now();
    Papa.parse(blob, {
      worker: true,
      delimiter: '\t',
      dynamicTyping: true,
      skipEmptyLines: true,
      error: reject,
      complete(results) {
        const rows = results.data;
        const h = rows.findIndex((r) => r[0] === 'Frame');
        const n = rows.length - h - 1;
        const out = emptyArrays(n, bodiesIn(rows[h]));
        for (let i = 0; i < n; i++) fillRow(out, i, rows[h + 1 + i], Number);
        const ms = performance.now() - t0;
        kept = out;
        resolve({ ms, frames: n });
      },
    });
  });
}

async function d3() {
  const t0 = performance.now();
  const text = await blob.text();
  let lines = 0;
  for (let at = text.indexOf('\n'); at !== -1; at = text.indexOf('\n', at + 1)) lines++;
  let out = null;
  let i = 0;
  tsvParseRows(text, (row) => {
    if (out) {
      if (row.length > 1) fillRow(out, i++, row, parseFloat);
    } else if (row[0] === 'Frame') {
      out = emptyArrays(lines, bodiesIn(row)); // at most this many rows; trimmed below
    }
    return null; // keep nothing: the typed arrays are the result
  });
  const trimmed = {
    frame: out.frame.slice(0, i),
    time: out.time.slice(0, i),
    bodies: out.bodies.map((o) => ({
      x: o.x.slice(0, i), y: o.y.slice(0, i), z: o.z.slice(0, i),
      angles: o.angles.map((a) => a.slice(0, i)), residual: o.residual.slice(0, i),
      rotation: o.rotation.slice(0, 9 * i),
    })),
  };
  const ms = performance.now() - t0;
  kept = trimmed;
  return { ms, frames: i };
}

// parseCapture on the bytes already in memory, in this thread (the module is warm after run 1).
async function core() {
  const t0 = performance.now();
  const c = await parseCapture(bytes);
  const ms = performance.now() - t0;
  kept = { frame: c.frame, time: c.time, bodies: c.bodies };
  return { ms, frames: c.frame.length, heapBytes: (await loadModule())._heapBytes() };
}

// A fingerprint of the arrays that `kept` holds: every value, in order, hashed (FNV-1a over the
// bytes), so the contestants can be checked to end in identical arrays.
function fingerprint() {
  let h = 0x811c9dc5;
  const eat = (a) => {
    const u8 = new Uint8Array(a.buffer, a.byteOffset, a.byteLength);
    for (let i = 0; i < u8.length; i++) h = Math.imul(h ^ u8[i], 0x01000193);
  };
  eat(kept.frame);
  eat(kept.time);
  for (const b of kept.bodies) {
    for (const a of [b.x, b.y, b.z, ...(Array.isArray(b.angles) ? b.angles : b.angles.values), b.residual, b.rotation]) eat(a);
  }
  return { hash: (h >>> 0).toString(16), frames: kept.frame.length, bodies: kept.bodies.length };
}

function drop() {
  kept = null;
}

// The floor under every contestant: the same arrays, allocated fresh and written once, with no
// parsing at all. On machines where a page fault is expensive this is a large part of a parse.
function floor(frames) {
  const t0 = performance.now();
  const out = emptyArrays(frames, 10);
  out.frame.fill(1);
  out.time.fill(1);
  for (const b of out.bodies) for (const a of [b.x, b.y, b.z, ...b.angles, b.residual, b.rotation]) a.fill(1);
  const ms = performance.now() - t0;
  kept = out;
  return { ms, frames };
}

// How long compiling the .wasm takes in this page (once per page; the first openCapture does it).
async function compile() {
  const t0 = performance.now();
  await compileWasm();
  return performance.now() - t0;
}

window.bench = { load, loadBytes, dropBytes, ours, papa, d3, core, floor, fingerprint, drop, compile };
document.body.dataset.state = 'ready';
