#!/usr/bin/env node
// Whether two builds of web/lib give the same bits: node bench/derive/compare.mjs LIB_A LIB_B
// [FILE.tsv...]. Every kinematics SPEC of each body (and marker, up to 20) of each file, and of
// the bench's synthetic capture, through deriveOn with each; prints the SPECs that differ and
// exits 1 if any does.
import { readFileSync } from 'node:fs';
import { resolve } from 'node:path';
import { pathToFileURL } from 'node:url';
import { synthCapture } from './core.js';

const [a, b, ...files] = process.argv.slice(2);
const load = async (dir) => {
  const url = (f) => pathToFileURL(resolve(dir, f)).href;
  const [{ loadModule }, { deriveOn }, { parseCapture }] = await Promise.all([import(url('loader.js')), import(url('derive.js')), import(url('index.js'))]);
  return { module: await loadModule(), deriveOn, parseCapture };
};
const A = await load(a), B = await load(b);
const captures = [['synthetic', synthCapture(200_000, 3)]];
for (const f of files) captures.push([f, await A.parseCapture(readFileSync(f))]);
let specs = 0, differ = 0;
for (const [name, c] of captures) {
  const points = [...c.bodies.map((x) => x.name), ...c.markers.slice(0, 20).map((x) => x.name)];
  const list = [];
  for (const p of points) list.push(`velocity:${p}`, `speed:${p}`, `acceleration:${p}`, `velocity:${p}:8`, `acceleration:${p}:8`);
  for (const x of c.bodies) list.push(`angvel:${x.name}`, `angvel:${x.name}:local`, `angles:${x.name}`);
  for (const spec of list) {
    const ra = A.deriveOn(A.module, c, spec), rb = B.deriveOn(B.module, c, spec);
    specs++;
    const same = ra.values.length === rb.values.length &&
      ra.values.every((v, i) => Buffer.compare(Buffer.from(v.buffer), Buffer.from(rb.values[i].buffer)) === 0);
    if (!same) {
      differ++;
      console.log(`${name}: ${spec} differs`);
    }
  }
}
console.log(`${specs} SPECs, ${differ} differ`);
process.exitCode = differ ? 1 : 0;
