// The share link's plots over % of cycle (pct=) and what a cycle is (cycby=), state/link/codec.js:
// written and read back, group ids with ':' and '.' and names with ',' or '&' intact; a link
// without them reads as before; a malformed one is left out, not an exception.
import { describe, expect, it } from 'vitest';
import { asksForView, formatLink, parseLink } from '../../web/app/state/link/codec.js';

describe('pct= and cycby=', () => {
  it('round-trip plot group ids and an event name', () => {
    const v = { t: 1.5, pct: ['p0:force', 'f2.p0:force', 'derived:speed:R_heel_B'], cycby: 'Hit, left & right' };
    const text = formatLink(v);
    expect(text).toContain('pct=p0%3Aforce,f2.p0%3Aforce,');
    expect(parseLink(`#${text}`)).toEqual(v);
    expect(asksForView(parseLink('#pct=p0%3Aforce'))).toBe(true);
  });

  it('are absent from a link that has none, and an old link reads as before', () => {
    expect(formatLink({ t: 2, pct: [], cycby: '' })).toBe('t=2');
    const old = parseLink('#t=2&show=p0f');
    expect('pct' in old || 'cycby' in old).toBe(false);
    expect(parseLink('#pct=p0%3Aforce,%E0%A4%A,&t=1')).toEqual({ t: 1, pct: ['p0:force'] });
  });
});
