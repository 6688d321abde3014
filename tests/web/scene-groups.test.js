// Marker colour groups by name (scene/markers.js) and mesh= link entries (scene/mesh.js): plain
// functions of names, checked against groups written out by hand.
import { describe, expect, it } from 'vitest';
import { groupKey, markerGroups } from '../../web/app/theme.js';
import { parseMeshLinks } from '../../web/app/scene/mesh.js';

describe('marker groups', () => {
  it('takes the text before a separator, else the leading word, else the name', () => {
    expect(['L_KNEE', 'R-ANKLE', 'Spine.T10', 'HeadFront', 'Head2', 'RWristOut', 'LASI', 'wand'].map(groupKey)).toEqual(['L', 'R', 'Spine', 'Head', 'Head', 'RWrist', 'LASI', 'wand']);
  });
  it('gives names of one group one colour and every group its own', () => {
    const names = ['L_KNEE', 'L_ANKLE', 'R_KNEE', 'R_ANKLE', 'HeadFront', 'HeadBack', 'Wand'];
    const c = markerGroups(names).map((g) => g.color);
    expect(c[0]).toBe(c[1]);
    expect(c[2]).toBe(c[3]);
    expect(c[4]).toBe(c[5]);
    expect(new Set([c[0], c[2], c[4], c[6]]).size).toBe(4);
  });
  it('keeps colours distinct past the palette', () => {
    const names = Array.from({ length: 20 }, (_, k) => `G${k}_a`);
    expect(new Set(markerGroups(names).map((g) => g.color)).size).toBe(20);
  });
});

describe('mesh links', () => {
  it('splits BODY:URL at the first colon and drops entries without both', () => {
    expect(parseMeshLinks(['drone:https://x.org/a.glb', 'nourl:', ':https://x.org/b.stl', 'plain'])).toEqual([{ body: 'drone', url: 'https://x.org/a.glb' }]);
  });
});
