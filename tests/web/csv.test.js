// The CSV export (web/app/ui/csv.js) through the real wasm: the wide layout against the TSV's own
// columns, cell for cell (a 6D file's X..Rot[8], a 3D file's X Y Z and Type), a CSV of derived
// series alone without the empty item columns of the tidy layout, the wide layout's events column
// and the events' own CSV (`sixdof events`' columns; its rows against the CLI's are e2e's).
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { describe, expect, it } from 'vitest';
import { deriveSeries, parseCapture } from '../../web/lib/index.js';
import { buildModel } from '../../web/app/state/model.js';
import { captureCsv, eventsCsv } from '../../web/app/ui/csv.js';
import { dataDir, parseCsv, root } from './helpers.js';

const DEMO = join(root, 'public/demo/gimbal-aircraft_6D.tsv');
const MARKERS = join(dataDir, 'samples/qtm-3d-2016-dynamic.tsv');
const TYPED = join(dataDir, 'samples/qtm-3d-2024-file-version-2.tsv');

async function open(path) {
  const capture = await parseCapture(new Uint8Array(readFileSync(path)));
  return buildModel(capture, { name: path });
}

// The TSV's column header and data rows, as the file writes them.
function tsv(path) {
  const lines = readFileSync(path, 'latin1').split(/\r?\n/);
  const at = lines.findIndex((l) => l.startsWith('Frame\t'));
  return { header: lines[at].split('\t'), rows: lines.slice(at + 1).filter((l) => l !== '').map((l) => l.split('\t')) };
}

const all = () => true;

// Every cell of `wide` against the file column `columnOf(name)` gives it: the same number, or empty
// where the file has a gap (`gap(row, k)`); text columns (Type) as written. Returns the count.
function expectFileColumns(wide, file, columnOf, gap) {
  const [header, ...rows] = wide;
  expect(header.slice(0, 2)).toEqual(['time', 'frame']);
  expect(rows.length).toBe(file.rows.length);
  let cells = 0;
  header.slice(2).forEach((name, j) => {
    const k = columnOf(name);
    expect(k, name).toBeGreaterThan(1);
    rows.forEach((r, i) => {
      const want = file.rows[i][k];
      const got = r[j + 2];
      if (got === '') expect(gap(file.rows[i], k), `${name}, row ${i + 1}: empty, the file has ${want}`).toBe(true);
      else if (Number.isNaN(Number(want))) expect(got).toBe(want);
      else expect(Number(got), `${name}, row ${i + 1}`).toBeCloseTo(Number(want), 9);
      cells++;
    });
  });
  rows.forEach((r, i) => expect([Number(r[0]), Number(r[1])]).toEqual([Number(file.rows[i][1]), Number(file.rows[i][0])]));
  return cells;
}

describe('the wide CSV', () => {
  it("of a 6D file: a column per body and coordinate, each equal to the file's own (X .. Rot[8])", async () => {
    const model = await open(DEMO);
    const wide = parseCsv(captureCsv(model, all, null, [], 'wide'));
    const names = model.items.map((it) => it.label);
    const parts = ['x (mm)', 'y (mm)', 'z (mm)', 'Roll (deg)', 'Pitch (deg)', 'Yaw (deg)', 'residual (mm)', ...Array.from({ length: 9 }, (_, k) => `rot${k}`)];
    expect(wide[0]).toEqual(['time', 'frame', ...names.flatMap((n) => parts.map((p) => `${n} ${p}`))]);
    expect(wide[0]).toContain('aircraft x (mm)');
    // The file: "<body> X", then Y Z Roll Pitch Yaw Residual Rot[0] .. Rot[8] in that order.
    const file = tsv(DEMO);
    const columnOf = (name) => {
      const body = names.find((n) => name.startsWith(`${n} `));
      return file.header.indexOf(`${body} X`) + parts.indexOf(name.slice(body.length + 1));
    };
    // An untracked frame: the body's whole row of zeros in the file, empty cells here.
    const starts = names.map((n) => file.header.indexOf(`${n} X`));
    const gap = (row, k) => {
      const first = Math.max(...starts.filter((s) => s <= k));
      return row.slice(first, first + 16).every((v) => Number(v) === 0);
    };
    const cells = expectFileColumns(wide, file, columnOf, gap);
    expect(cells).toBe(4800 * 32);
  });

  it("of a 3D file: x y z per marker, equal to the file's, empty where the file has a gap (0 0 0)", async () => {
    const model = await open(MARKERS);
    const wide = parseCsv(captureCsv(model, all, null, [], 'wide'));
    expect(wide[0].slice(2, 5)).toEqual(['L_HEAD x (mm)', 'L_HEAD y (mm)', 'L_HEAD z (mm)']);
    expect(wide[0].length).toBe(2 + 53 * 3);
    const file = tsv(MARKERS);
    const columnOf = (name) => file.header.indexOf(name.replace(/ ([xyz]) \(mm\)$/, (_, a) => ` ${a.toUpperCase()}`));
    const gap = (row, k) => {
      const first = k - ((k - 2) % 3);
      return row.slice(first, first + 3).every((v) => Number(v) === 0);
    };
    expect(wide.some((r) => r.includes(''))).toBe(true); // the file's gaps are there
    expectFileColumns(wide, file, columnOf, gap);
  });

  it("of a 3D file with Type columns: each marker's type as the file writes it; a range's frames only", async () => {
    const model = await open(TYPED);
    const wide = parseCsv(captureCsv(model, all, null, [], 'wide'));
    expect(wide[0].slice(2, 6)).toEqual(['RWristOut x (mm)', 'RWristOut y (mm)', 'RWristOut z (mm)', 'RWristOut type']);
    const file = tsv(TYPED);
    const columnOf = (name) => file.header.indexOf(name.replace(/ ([xyz]) \(mm\)$/, (_, a) => ` ${a.toUpperCase()}`).replace(/ type$/, ' Type'));
    expectFileColumns(wide, file, columnOf, (row, k) => row[k] === '' || Number(row[k]) === 0);

    const t = model.capture.time;
    const part = parseCsv(captureCsv(model, all, [t[10], t[19]], [], 'wide'));
    expect(part.slice(1).map((r) => Number(r[1]))).toEqual(Array.from(model.capture.frame.slice(10, 20)));
  });

  it('shows only the visible groups: a body with its position alone has three columns', async () => {
    const model = await open(DEMO);
    const wide = parseCsv(captureCsv(model, (id) => id === 'b1:position', null, [], 'wide'));
    expect(wide[0]).toEqual(['time', 'frame', 'aircraft x (mm)', 'aircraft y (mm)', 'aircraft z (mm)']);
  });
});

describe('a CSV of derived series alone', () => {
  it('has the time, the frame and the derived columns, no empty item columns, in both layouts', async () => {
    for (const [path, spec, named] of [[DEMO, 'speed:aircraft', 'speed:aircraft (mm/s)'], [MARKERS, 'distance:L_HEAD:R_HEAD', 'distance:L_HEAD:R_HEAD (mm)']]) {
      const model = await open(path);
      const d = await deriveSeries(model.capture, spec);
      const none = () => false;
      const tidy = parseCsv(captureCsv(model, none, null, [d]));
      expect(tidy[0]).toEqual(['frame', 'time', spec]);
      const wide = parseCsv(captureCsv(model, none, null, [d], 'wide'));
      expect(wide[0]).toEqual(['time', 'frame', named]);
      for (const rows of [tidy, wide]) {
        expect(rows.length).toBe(1 + model.capture.time.length);
        expect(rows.every((r) => r.length === 3)).toBe(true);
      }
      const k = model.capture.time.length >> 1;
      expect(Number(tidy[1 + k][2])).toBe(d.values[0][k]);
      expect(Number(wide[1 + k][2])).toBe(d.values[0][k]);
    }
  });

  it('beside shown items keeps the tidy layout: a row per item and frame, the derived values on each', async () => {
    const model = await open(DEMO);
    const d = await deriveSeries(model.capture, 'speed:aircraft');
    const tidy = parseCsv(captureCsv(model, (id) => id === 'b0:position', null, [d]));
    expect(tidy[0]).toEqual(['frame', 'time', 'body', 'x', 'y', 'z', 'speed:aircraft']);
    expect(tidy.length).toBe(1 + 4800);
    expect(tidy[1][2]).toBe('gimbal');
  });
});

describe('events in the CSV', () => {
  it("the wide layout ends in the names of the events at each frame, ';'-joined in time order", async () => {
    const model = await open(DEMO);
    const t = model.capture.time;
    const dt = t[1] - t[0];
    const events = [
      { name: 'Hit', time: t[10] + 0.4 * dt }, // nearest frame 10
      { name: 'Land, "hard"', time: t[10] - 0.3 * dt }, // frame 10 too, before Hit
      { name: 'Start', time: t[0] - 0.4 * dt }, // half a frame before the first: the first
      { name: 'Later', time: t[t.length - 1] + 2 * dt }, // past the end: at no frame
    ];
    const wide = parseCsv(captureCsv(model, all, null, [], 'wide', events));
    const col = wide[0].length - 1;
    expect(wide[0][col]).toBe('events');
    expect(wide[11][col]).toBe('Land, "hard";Hit'); // row 11: frame 10 (the header is row 0)
    expect(wide[1][col]).toBe('Start');
    expect(wide.slice(1).filter((r) => r[col] !== '').length).toBe(2);
    // Without events, and in the tidy layout (`sixdof convert`'s columns), no such column.
    expect(parseCsv(captureCsv(model, all, null, [], 'wide'))[0]).not.toContain('events');
    expect(parseCsv(captureCsv(model, all, null, [], 'tidy', events))[0]).not.toContain('events');
  });

  it("the events' CSV: `sixdof events`' columns, by time (ties in the order given), shortest exact times, names quoted", async () => {
    const model = await open(DEMO);
    const name = model.files[0].name;
    const list = [
      { name: 'b', context: 'Right', time: 0.1 + 0.2, frame: 31, source: 'user', file: 0 },
      { name: 'a "quoted", name', context: 'Left', time: 0.25, frame: 26, source: 'file', file: 0 },
      { name: 'c', context: 'General', time: 0.1 + 0.2, frame: 31, source: 'detected', file: 0 },
    ];
    expect(eventsCsv(model, list)).toBe(
      'name,context,time,frame,source,file\n' +
        `"a ""quoted"", name",Left,0.25,26,file,${name}\n` +
        `b,Right,0.30000000000000004,31,user,${name}\n` +
        `c,General,0.30000000000000004,31,detected,${name}\n`,
    );
    expect(eventsCsv(model, [])).toBe('name,context,time,frame,source,file\n');
  });
});
