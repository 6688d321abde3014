// detectEvents on the real wasm, against the native CLI (`sixdof events`) on the real running
// trial: the same events, to the bit; the empty plate's sentence; options reach the C++.
import { execFileSync } from 'node:child_process';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { detectEvents, parseCapture } from '../../web/lib/index.js';
import { cliPath, dataDir, readBytes } from './helpers.js';

const base = join(dataDir, 'samples/qtm-running-JDX_S999_run_0021');
const files = [`${base}.tsv`, `${base}_f_1.tsv`, `${base}_f_2.tsv`];
let captures;
beforeAll(async () => {
  captures = await Promise.all(files.map((f) => parseCapture(readBytes(f))));
}, 60_000);

const cli = (...args) =>
  execFileSync(cliPath, ['events', ...files, ...args], { encoding: 'utf8', stdio: ['ignore', 'pipe', 'ignore'] })
    .trim()
    .split('\n')
    .slice(1)
    .map((l) => l.split(','));

describe('detectEvents', () => {
  it("gives the CLI's events for the running trial, to the bit, sides from the foot markers", async () => {
    const { events, warnings } = await detectEvents(captures);
    const want = cli();
    expect(events.length).toBe(want.length);
    expect(events.length).toBeGreaterThan(40);
    events.forEach((e, i) => {
      const [name, context, time, frame, source, file] = want[i];
      expect([e.name, e.context, e.time, e.frame, e.source, files[e.file].split('/').pop()]).toEqual([name, context, Number(time), Number(frame), source, file]);
    });
    expect(new Set(events.map((e) => e.context))).toEqual(new Set(['Left', 'Right']));
    expect(warnings).toHaveLength(1);
    expect(warnings[0]).toMatch(/^The plate 'Left': No load exceeds the threshold of 20 N/);
  });

  it('takes the threshold and minimum peak as the CLI does', async () => {
    const { events } = await detectEvents(captures, { threshold: 400, minPeak: 1500 });
    const want = cli('--force-threshold', '400', '--min-peak', '1500');
    expect(events.map((e) => [e.name, e.time])).toEqual(want.map((w) => [w[0], Number(w[2])]));
    const all = await detectEvents(captures);
    expect(events.length).toBeLessThanOrEqual(all.events.length);
  });

  it('finds nothing without plates, and a force file alone gives its plate as the side', async () => {
    expect(await detectEvents(captures[0])).toEqual({ events: [], warnings: [] });
    const alone = await detectEvents(captures[2]);
    expect(alone.events.length).toBeGreaterThan(40);
    expect(new Set(alone.events.map((e) => e.context))).toEqual(new Set(['Right'])); // no markers: the plate's name
  });
});
