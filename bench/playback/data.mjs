// The captures the playback benchmark opens, written into build/bench/ (never git): a 10-body
// 6D capture from `sixdof synth`, a 50-body one, and a 200-marker 3D capture written here (names
// in groups by prefix, smooth motion, a few gaps), in the layout QTM writes.
import { execFileSync } from 'node:child_process';
import { createWriteStream, existsSync, mkdirSync } from 'node:fs';
import { join } from 'node:path';

const GROUPS = ['L_', 'R_', 'Head', 'Spine_', 'Tool'];

// A 3D export with `markers` markers over `seconds` at `hz`; resolves when written.
export function writeMarkers(file, { markers = 200, seconds = 20, hz = 100 } = {}) {
  const frames = seconds * hz;
  const names = Array.from({ length: markers }, (_, m) => `${GROUPS[m % GROUPS.length]}${Math.floor(m / GROUPS.length)}`);
  const out = createWriteStream(file);
  const keys = [
    ['NO_OF_FRAMES', frames], ['NO_OF_CAMERAS', 12], ['NO_OF_MARKERS', markers], ['FREQUENCY', hz],
    ['NO_OF_ANALOG', 0], ['ANALOG_FREQUENCY', 0], ['DESCRIPTION', '--'],
    ['TIME_STAMP', '2024-05-12, 10:21:33.118\t8802.15546300'], ['DATA_INCLUDED', '3D'],
    ['MARKER_NAMES', names.join('\t')],
  ];
  out.write(keys.map(([k, v]) => `${k}\t${v}\r\n`).join(''));
  out.write(['Frame', 'Time', ...names.flatMap((n) => [`${n} X`, `${n} Y`, `${n} Z`])].join('\t') + '\r\n');
  for (let f = 0; f < frames; f++) {
    const t = f / hz;
    const row = [f + 1, t.toFixed(5)];
    for (let m = 0; m < markers; m++) {
      if ((m * 7 + Math.floor(t * 2)) % 97 === 0) { row.push('', '', ''); continue; } // a gap
      const a = t * (0.5 + (m % 7) * 0.1) + m;
      row.push((Math.cos(a) * (300 + m * 4)).toFixed(3), (Math.sin(a) * (300 + m * 4)).toFixed(3), (900 + Math.sin(a * 1.7) * 200 + (m % 20) * 30).toFixed(3));
    }
    out.write(row.join('\t') + '\r\n');
  }
  return new Promise((ok, fail) => out.end((e) => (e ? fail(e) : ok())));
}

// Paths of the benchmark's captures under root/build/bench, made when missing.
export async function benchCaptures(root, { cli = join(root, 'build/native/sixdof'), bigMb = 200 } = {}) {
  const dir = join(root, 'build/bench');
  mkdirSync(dir, { recursive: true });
  const big = join(dir, `synth-10-bodies-${bigMb}MB.tsv`);
  const many = join(dir, 'synth-50-bodies-10MB.tsv');
  const markers = join(dir, 'markers-200.tsv');
  if (!existsSync(big)) execFileSync(cli, ['synth', '-o', big, '--bodies', '10', '--mb', String(bigMb)]);
  if (!existsSync(many)) execFileSync(cli, ['synth', '-o', many, '--bodies', '50', '--mb', '10']);
  if (!existsSync(markers)) await writeMarkers(markers);
  return { big, many, markers };
}
