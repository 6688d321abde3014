// Custom plots' series references and their link text (web/app/plots/custom-series.js): codes of
// every component on real files' models (the real wasm parser, state/model.js), references by id
// or label, and the plot= text read back by the share link's decoder (state/url.js).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { openCaptures, parseCapture } from '../../web/lib/index.js';
import { buildModel, measurementModel } from '../../web/app/state/model.js';
import { decodeView, encodeView } from '../../web/app/state/url.js';
import { componentsOf, findComponent, findItem, parseToken, plotParam, plotParams, seriesToken } from '../../web/app/plots/custom-series.js';
import { dataDir, root } from './helpers.js';

const bytes = (path) => new Uint8Array(readFileSync(path));

describe('custom plot series on real captures', () => {
  let demo;
  let walk;
  beforeAll(async () => {
    const capture = await parseCapture(bytes(join(root, 'public/demo/gimbal-aircraft_6D.tsv')));
    demo = buildModel(capture, { name: 'demo' });
    const dir = join(dataDir, 'measurement');
    const names = ['walk_01.tsv', 'walk_01_s_Walker.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv'];
    const set = await openCaptures(names.map((n) => new File([readFileSync(join(dir, n))], n)));
    walk = measurementModel(set, { name: set.name, source: null, sources: [] });
  });

  it('codes a body as x y z, a0 a1 a2, r, with the labels its cards show', () => {
    const body = findItem(demo, 'aircraft');
    expect(componentsOf(body).map((c) => [c.code, c.label])).toEqual([
      ['x', 'X'], ['y', 'Y'], ['z', 'Z'],
      ...body.groups[1].series.map((s, k) => [`a${k}`, s.label]),
      ['r', 'Residual'],
    ]);
    const c = findComponent(body, body.groups[1].series[2].label.toUpperCase()); // a label, any case
    expect(c.code).toBe('a2');
    expect(c.group.series[c.k].values).toBe(demo.capture.bodies[body.index].angles.values[2]);
  });

  it('codes markers, segments, force plates and channels; finds items by id, label or name', () => {
    const marker = findItem(walk, 'HeadFront');
    expect(marker.id).toBe('m0');
    expect(componentsOf(marker).map((c) => c.code)).toEqual(['x', 'y', 'z']);
    expect(findComponent(marker, 'x').group.series[0].values).toBe(walk.capture.markers[0].x);
    const seg = walk.items.find((it) => it.type === 'segment');
    expect(componentsOf(seg).map((c) => c.code)).toEqual(['x', 'y', 'z', 'a0', 'a1', 'a2']);
    const plate = walk.items.find((it) => it.type === 'plate');
    expect(componentsOf(plate).map((c) => c.code)).toEqual(['fx', 'fy', 'fz', 'mx', 'my', 'mz', 'cx', 'cy', 'cz']);
    expect(findComponent(plate, 'Force Z').code).toBe('fz');
    const channel = findItem(walk, 'FP1 Fz');
    expect(channel.id).toMatch(/^f\d+\.c0$/);
    expect(findItem(walk, channel.id)).toBe(channel);
    expect(componentsOf(channel).map((c) => [c.code, c.label])).toEqual([['v', 'FP1 Fz']]);
    expect(findItem(walk, 'nobody')).toBeNull();
    expect(findComponent(marker, 'a0')).toBeNull();
  });
});

describe('custom plots in the share link', () => {
  const specs = ['speed:aircraft', 'distance:L, hip & knee:R~1@2', 'velocity:Bödy #1:10'];

  it('reads back every token it writes, SPECs with , & ~ @ # and non-ASCII names included', () => {
    const plots = [
      [{ item: 'm0', component: 'x' }, { item: 'f2.b0', component: 'fz' }],
      specs.map((derived, k) => ({ derived, component: k })),
    ];
    const hash = `#${encodeView({ t: 1, plots: plots.map(plotParam) })}`;
    expect(hash).not.toMatch(/[#&](?!t=|plot=)[^&]*=/); // nothing of a SPEC leaks out as a key
    expect(decodeView(hash).plots.map((tokens) => tokens.map(parseToken))).toEqual(plots);
    expect(plotParams(hash).map((tokens) => tokens.map(parseToken))).toEqual(plots);
  });

  it('drops what is not a series (null), never throws', () => {
    for (const bad of ['', 'zz', 'm0', ':x', 'm0:', 'm0:x:y', '%E0%A4%A@0', 'speed%3Aaircraft@', 'speed%3Aaircraft@-1', '<b>:x']) {
      expect(parseToken(bad), bad).toBeNull();
    }
    expect(parseToken('speed%3Aaircraft@1')).toEqual({ derived: 'speed:aircraft', component: 1 });
    expect(plotParams('#t=1&plot=&plot=m0:x,,m1:y')).toEqual([['m0:x', 'm1:y']]);
    expect(plotParams('#t=1')).toEqual([]);
    expect(decodeView('#t=1').plots).toBeUndefined();
  });

  it('writes item tokens as ITEM:CODE and SPECs URI-encoded', () => {
    expect(seriesToken({ item: 'f2.c1', component: 'v' })).toBe('f2.c1:v');
    expect(seriesToken({ derived: 'speed:a~b', component: 0 })).toBe('speed%3Aa%7Eb@0');
  });
});
