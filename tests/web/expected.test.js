// The expectations written next to the fixtures (tests/data/*/expected.json, from
// make_fixtures.py's independent reference reader), checked through the JS API: captures for the
// fixtures, and for the malformed files a CaptureError with the code, line, column and byte
// offset of the problem, or the capture with the warning.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { CaptureError, parseCapture } from '../../web/lib/index.js';
import { dataDir, readBytes } from './helpers.js';

const load = (dir) => JSON.parse(readFileSync(join(dataDir, dir, 'expected.json'), 'utf8'));
const count = (t) => t.reduce((n, v) => n + v, 0);

describe('fixtures/expected.json', () => {
  for (const row of load('fixtures')) {
    it(row.file, async () => {
      const c = await parseCapture(readBytes(join(dataDir, 'fixtures', row.file)));
      expect(c.kind).toBe(row.kind);
      expect(c.frame.length).toBe(row.frames);
      expect(c.time.length).toBe(row.frames);
      expect(c.frame[0]).toBe(row.first_frame);
      expect(c.frame[c.frame.length - 1]).toBe(row.last_frame);
      // expected.json writes times with 5 decimals, as QTM does; computed times have more.
      expect(c.time[0]).toBeCloseTo(row.time_first, 5);
      expect(c.time[c.time.length - 1]).toBeCloseTo(row.time_last, 5);
      // The fixture's generator writes each EVENT line's name, frame and time; what the name
      // means (context, role) is the C++'s, checked in events.test.js.
      expect(c.events.map(({ name, frame, time }) => ({ name, frame, time }))).toEqual(row.events);
      expect(c.events.every((e) => e.source === 'file')).toBe(true);
      if (row.bodies) {
        expect(c.bodies.map((b) => b.name)).toEqual(row.bodies.map((b) => b.name));
        row.bodies.forEach((want, i) => {
          const b = c.bodies[i];
          expect(b.angles.names).toEqual(want.angle_names);
          expect(count(b.tracked), b.name).toBe(want.tracked);
          const untracked = [];
          b.tracked.forEach((t, f) => t || untracked.push(c.frame[f]));
          expect(untracked, b.name).toEqual(want.untracked_frames);
          for (const arrays of [b.x, b.y, b.z, b.residual, ...b.angles.values]) {
            expect(arrays.length).toBe(row.frames);
          }
          expect(b.rotation.length).toBe(9 * row.frames);
        });
      }
      if (row.markers) {
        expect(c.markers.map((m) => m.name)).toEqual(row.markers.map((m) => m.name));
        row.markers.forEach((want, i) => {
          expect(count(c.markers[i].tracked), want.name).toBe(want.tracked);
        });
      }
      if (row.channels) {
        expect(c.channels.map((ch) => ch.name)).toEqual(row.channels);
        for (const ch of c.channels) expect(ch.values.length).toBe(row.frames);
      }
      if (row.nan_counts) {
        for (const [name, n] of Object.entries(row.nan_counts)) {
          const ch = c.channels.find((x) => x.name === name);
          expect(ch.values.filter(Number.isNaN).length, name).toBe(n);
        }
      }
    });
  }
});

describe('malformed/expected.json', () => {
  for (const row of load('malformed')) {
    // { result: 'error' | 'warning' | 'ok', code }, or the older { code: 'error BINARY' }.
    const [what, code] = row.result ? [row.result, row.code] : row.code.split(' ');
    it(`${row.file}: ${what} ${code || ''}`, async () => {
      const bytes = readBytes(join(dataDir, 'malformed', row.file));
      expect(bytes.length).toBe(row.bytes);
      if (what === 'error') {
        const e = await parseCapture(bytes).then(
          () => null,
          (err) => err,
        );
        expect(e).toBeInstanceOf(CaptureError);
        expect(e).toBeInstanceOf(Error);
        expect(e.name).toBe('CaptureError');
        // As tests/cpp/reader_malformed_test.cpp reads the table: a line or column of 0 there
        // means "not about one line / field" and is not checked; the offset always is.
        expect({ code: e.code, offset: e.offset }).toEqual({ code, offset: row.offset });
        if (row.line > 0) expect(e.line, 'line').toBe(row.line);
        if (row.column > 0) expect(e.column, 'column').toBe(row.column);
        expect(e.message).toMatch(/\.$/);
        return;
      }
      const c = await parseCapture(bytes);
      if (row.frames !== undefined) expect(c.frame.length).toBe(row.frames);
      if (row.tracked) {
        const items = [...c.bodies, ...c.markers];
        for (const [name, n] of Object.entries(row.tracked)) {
          expect(count(items.find((x) => x.name === name).tracked), name).toBe(n);
        }
      }
      if (what === 'warning') {
        const w = c.warnings.find((x) => x.code === code);
        expect(w, `warning ${code} in ${JSON.stringify(c.warnings)}`).toBeDefined();
        expect(w.line).toBe(row.line);
        expect(typeof w.message).toBe('string');
      }
    });
  }
});
