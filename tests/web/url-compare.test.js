// The comparison's part of a share link (web/app/state/link/codec.js), through the link's own
// encodeView/decodeView: every alignment survives, event names with ':' and ',' included.
import { describe, expect, test } from 'vitest';
import { formatLink as encodeView, parseLink as decodeView } from '../../web/app/state/link/codec.js';

const roundTrip = (v) => decodeView(`#${encodeView(v)}`);

describe('comparison in the link', () => {
  const cmp = ['https://lab.example/trials/reach 02.tsv', 'https://lab.example/trials/reach_02_6D.tsv'];
  test('URLs of a compared measurement, in order, aligned by the start (nothing written for it)', () => {
    const hash = encodeView({ cmp, align: 'start' });
    expect(hash).not.toMatch(/align=|cmpoff=/);
    expect(roundTrip({ cmp, align: 'start' })).toEqual({ cmp, align: 'start' });
  });
  test('an event, the compared file\'s own event, a given offset', () => {
    expect(roundTrip({ cmp, align: { event: 'Hit' } }).align).toEqual({ event: 'Hit' });
    expect(roundTrip({ cmp, align: { event: 'Hit: left, 2', compareEvent: 'Hit B' } }).align).toEqual({ event: 'Hit: left, 2', compareEvent: 'Hit B' });
    expect(roundTrip({ cmp, align: { offset: -0.39 } }).align).toEqual({ offset: -0.39 });
  });
  test('a cycle between two events, each file\'s pair, shifted by an offset', () => {
    const align = { events: ['Start', 'Hit,1'], compareEvents: ['S:2', 'H'], offset: 0.125 };
    expect(roundTrip({ cmp, align }).align).toEqual(align);
    expect(roundTrip({ cmp, align: { events: ['Start', 'Hit'] } }).align).toEqual({ events: ['Start', 'Hit'] });
  });
  test('a local compared file is named, with its alignment; malformed align falls back to the start', () => {
    expect(roundTrip({ cmpFile: ['trial 2.tsv'], align: { event: 'Hit' } })).toEqual({ cmpFile: ['trial 2.tsv'], align: { event: 'Hit' } });
    expect(decodeView('#cmp=https://x/a.tsv&align=event:%E0%A4').align).toBe('start');
    expect(decodeView('#cmp=https://x/a.tsv&align=cycle:A').align).toBe('start');
    expect(decodeView('#t=1')).toEqual({ t: 1 });
  });
});
