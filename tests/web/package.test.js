// The npm package as a user gets it: `npm pack`, then `npm install` of the tarball into an empty
// folder with no network (--offline: the package has no dependencies, so nothing is fetched), then
// parseCapture and deriveSeries in a Node process of that folder, importing 'sixdof-viewer' by name.
// The install pulls no other package, and the numbers are the tree's own.
import { execFileSync } from 'node:child_process';
import { mkdirSync, mkdtempSync, readdirSync, rmSync, writeFileSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { afterAll, beforeAll, describe, expect, it } from 'vitest';
import { deriveSeries, parseCapture } from '../../web/lib/index.js';
import { dataDir, readBytes, root } from './helpers.js';

const fixture = join(dataDir, 'fixtures/6d-file-version-2.tsv'); // one body, Helmet, 10 frames, all tracked

// The child npm and node see none of the npm_* variables `npm test` sets for this process.
const env = Object.fromEntries(Object.entries(process.env).filter(([k]) => !/^npm_/i.test(k)));
const run = (cmd, args, cwd) => execFileSync(cmd, args, { cwd, env, encoding: 'utf8', stdio: ['ignore', 'pipe', 'pipe'] });

// Runs in the install folder: what the package gives, as JSON (NaN as null).
const PROBE = `
import { readFileSync } from 'node:fs';
import { parseCapture, deriveSeries } from 'sixdof-viewer';
const capture = await parseCapture(readFileSync(process.argv[1]));
const body = capture.bodies[0];
const v = await deriveSeries(capture, 'velocity:' + body.name);
const list = (a) => Array.from(a, (x) => (Number.isNaN(x) ? null : x));
console.log(JSON.stringify({
  bodies: capture.bodies.map((b) => b.name),
  time: list(capture.time),
  x: list(body.x),
  columns: v.columns,
  values: v.values.map(list),
}));
`;

let dir;
let app;
let packed; // the file list `npm pack` reports

beforeAll(() => {
  dir = mkdtempSync(join(tmpdir(), 'sixdof-package-'));
  const [info] = JSON.parse(run('npm', ['pack', '--json', '--pack-destination', dir, '--loglevel=error'], root));
  packed = info.files.map((f) => f.path);
  app = join(dir, 'app');
  mkdirSync(app);
  writeFileSync(join(app, 'package.json'), JSON.stringify({ name: 'probe', private: true, type: 'module' }));
  run('npm', ['install', join(dir, info.filename), '--offline', '--no-audit', '--no-fund', '--loglevel=error'], app);
}, 120_000);

afterAll(() => {
  if (dir) rmSync(dir, { recursive: true, force: true });
});

describe('the packed npm package', () => {
  it('holds web/lib with both wasm builds, and nothing of the viewer', () => {
    for (const f of ['sixdof.wasm', 'sixdof.mjs', 'sixdof-scalar.wasm', 'sixdof-scalar.mjs']) {
      expect(packed).toContain(`web/lib/wasm/${f}`);
    }
    expect(packed).toContain('web/lib/index.js');
    expect(packed).toContain('web/lib/index.d.ts');
    expect(packed.filter((f) => !f.startsWith('web/lib/') && !['package.json', 'README.md', 'LICENSE'].includes(f))).toEqual([]);
  });

  it('installs alone: node_modules holds sixdof-viewer and no other package', () => {
    expect(readdirSync(join(app, 'node_modules')).filter((e) => e !== '.package-lock.json')).toEqual(['sixdof-viewer']);
  });

  it("parses and derives in Node, imported by name, with the tree's numbers", async () => {
    const got = JSON.parse(run('node', ['--input-type=module', '-e', PROBE, fixture], app));
    expect(got.bodies).toEqual(['Helmet']);
    expect(got.time).toHaveLength(10);
    expect(got.columns).toEqual(['velocity:Helmet vx', 'velocity:Helmet vy', 'velocity:Helmet vz']);
    // Unfiltered velocity is the central difference, undefined at the two ends.
    const vx = got.values[0];
    expect(vx[0]).toBeNull();
    expect(vx[9]).toBeNull();
    for (let i = 1; i < 9; ++i) {
      const central = (got.x[i + 1] - got.x[i - 1]) / (got.time[i + 1] - got.time[i - 1]);
      expect(vx[i]).toBeCloseTo(central, 6);
      expect(Math.abs(vx[i])).toBeGreaterThan(100); // the fixture's helmet moves at about 0.3 m/s in x
    }
    // The same bits as the API of this tree.
    const capture = await parseCapture(readBytes(fixture));
    const here = await deriveSeries(capture, 'velocity:Helmet');
    expect(got.values).toEqual(here.values.map((a) => Array.from(a, (x) => (Number.isNaN(x) ? null : x))));
  });
});
