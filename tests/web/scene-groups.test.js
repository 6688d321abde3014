// Marker colour groups by name (scene/markers.js) and mesh= link entries (scene/mesh.js): plain
// functions of names, checked against groups written out by hand.
import { describe, expect, it } from 'vitest';
import { groupKey, markerGroups, markerPrefix } from '../../web/app/theme.js';
import { parseMeshLinks } from '../../web/app/scene/mesh.js';

describe('marker groups', () => {
  it('takes the text before a separator, else a side letter, else the leading word, else the name', () => {
    expect(['L_KNEE', 'R-ANKLE', 'Spine.T10', 'HeadFront', 'Head2', 'RWristOut', 'LShoulderTop', 'LASI', 'wand'].map((n) => groupKey(n))).toEqual(['L', 'R', 'Spine', 'Head', 'Head', 'R', 'L', 'LASI', 'wand']);
  });
  it('groups left and right by colour under a prefix every name shares (Q_LShoulderTop), never taking a side for one', () => {
    const names = ['Q_LShoulderTop', 'Q_LElbowOut', 'Q_RShoulderTop', 'Q_RElbowOut', 'Q_HeadFront', 'Q_HeadL'];
    expect(markerPrefix(names)).toBe('Q_');
    const g = markerGroups(names);
    expect(g.map((x) => x.key)).toEqual(['L', 'L', 'R', 'R', 'Head', 'Head']);
    expect(new Set(g.map((x) => x.color)).size).toBe(3);
    expect(markerPrefix(['L_KNEE', 'L_ANKLE'])).toBe('');
    expect(markerGroups(['L_KNEE', 'L_ANKLE']).map((x) => x.key)).toEqual(['L', 'L']);
    expect(markerPrefix(['Q_LKnee', 'LKnee'])).toBe('');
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
