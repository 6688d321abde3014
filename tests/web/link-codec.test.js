// The share link's codec (web/app/state/link/codec.js): every form a link has been written in,
// as the viewer before state/link/ wrote it (the hashes below are that code's output) and as
// README.md's "Copy link" paragraph shows it, read to the state it means; parse → format → parse
// gives the same state for each; and on a real measurement (the real wasm parser, state/model.js,
// the real store) the visible groups written now, force plates included, reopen the same.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { openCaptures } from '../../web/lib/index.js';
import { measurementModel } from '../../web/app/state/model.js';
import { createStore } from '../../web/app/state/store.js';
import { createPlayhead } from '../../web/app/state/playhead.js';
import { QUANTITY_CODES, asksForView, eventToken, formatLink, parseEventToken, parseGroupCode, parseLink } from '../../web/app/state/link/codec.js';
import { createEvents } from '../../web/app/state/events.js';
import { currentState } from '../../web/app/state/link/current.js';
import { applyState } from '../../web/app/state/link/restore.js';
import { componentCode } from '../../web/app/plots/custom-series.js';
import { dataDir } from './helpers.js';

const cmp1 = 'https://lab.example/trial2.tsv';

// [what, hash as written before state/link/, the state it means]
const EARLIER = [
  [
    "README's example: URL, time, range, loop, speed, camera, groups",
    '#src=https://lab.example/walk.tsv&t=3.21&range=1.2,4.5&loop=1&speed=2&cam=1200,-830.5,950,10,20.3,0&show=b0p,b0a,b1p',
    {
      src: ['https://lab.example/walk.tsv'], t: 3.21, range: [1.2, 4.5], loop: true, speed: 2,
      cam: { position: [1200, -830.5, 950], target: [10, 20.3, 0] },
      show: [{ item: 'b0', quantity: 'position' }, { item: 'b0', quantity: 'angles' }, { item: 'b1', quantity: 'position' }],
    },
  ],
  [
    'a measurement from URLs, every group hidden',
    '#src=https://lab.example/set/walk_01.tsv&src=https://lab.example/set/walk_01_6D.tsv&t=0.5&show=',
    { src: ['https://lab.example/set/walk_01.tsv', 'https://lab.example/set/walk_01_6D.tsv'], t: 0.5, show: [] },
  ],
  [
    'a local file: name, size, hash',
    '#file=walk%201.tsv&size=1234&hash=s256:0123456789abcdef0123456789abcdef&t=1',
    { file: { name: 'walk 1.tsv', size: 1234, hash: 's256:0123456789abcdef0123456789abcdef', with: [] }, t: 1 },
  ],
  [
    "a local measurement: the first file and the others' names (with=)",
    '#file=walk_01.tsv&size=30512&hash=q256:00ff&with=walk_01_6D.tsv&with=walk_01_s_Walker.tsv&t=0.5',
    { file: { name: 'walk_01.tsv', size: 30512, hash: 'q256:00ff', with: ['walk_01_6D.tsv', 'walk_01_s_Walker.tsv'] }, t: 0.5 },
  ],
  [
    "derived SPECs, one with ',' '&' and spaces",
    '#t=2.5&derived=speed%3Aaircraft,distance%3Agimbal%3Aaircraft,angles%3AL%2C%20hip%20%26%20knee%3AZYX',
    { t: 2.5, derived: ['speed:aircraft', 'distance:gimbal:aircraft', 'angles:L, hip & knee:ZYX'] },
  ],
  [
    'presentation, meshes, a reference frame',
    '#present=1&mesh=aircraft:https://lab.example/meshes/cube-600mm.stl&mesh=gimbal:https://lab.example/g.glb&ref=Hips',
    { present: true, mesh: ['aircraft:https://lab.example/meshes/cube-600mm.stl', 'gimbal:https://lab.example/g.glb'], ref: 'Hips' },
  ],
  [
    'two custom plots (plot=m0:x as README says it)',
    '#t=1&plot=m0:x,m1:x,m2:x,m3:x&plot=speed%3Aaircraft@0,b1:a2,f1.p0:fz',
    { t: 1, plots: [['m0:x', 'm1:x', 'm2:x', 'm3:x'], ['speed%3Aaircraft@0', 'b1:a2', 'f1.p0:fz']] },
  ],
  ['a comparison aligned by an event (README: cmp=URL&align=event:Hit)', `#cmp=${cmp1}&align=event:Hit`, { cmp: [cmp1], align: { event: 'Hit' } }],
  [
    "a compared measurement aligned by a cycle, each file's pair, shifted (README: align=cycle:Start,Hit, cmpoff=0.39)",
    `#cmp=${cmp1}&cmp=https://lab.example/trial2_6D.tsv&align=cycle:Start,Hit:S%3A2,H%2C1&cmpoff=0.39`,
    { cmp: [cmp1, 'https://lab.example/trial2_6D.tsv'], align: { events: ['Start', 'Hit'], compareEvents: ['S:2', 'H,1'], offset: 0.39 } },
  ],
  [
    "the compared file's own event, names with ':' and spaces",
    `#cmp=${cmp1}&align=event:Hit%3A%20left:Hit%20B`,
    { cmp: [cmp1], align: { event: 'Hit: left', compareEvent: 'Hit B' } },
  ],
  ['a given offset alone', `#cmp=${cmp1}&cmpoff=-0.39`, { cmp: [cmp1], align: { offset: -0.39 } }],
  ['a compared local file, named', '#cmpfile=trial%202.tsv&align=event:Hit', { cmpFile: ['trial 2.tsv'], align: { event: 'Hit' } }],
];

// Force plates' groups were written with the quantity's whole name (the link's table had no
// letter for them); the one table now writes its letter. Both read as the same groups.
const OLD_PLATE_CODES = '#show=p0force,p0moment,p0cop,b0r,c0v,f2.b0p,s0a';
const PLATE_GROUPS = [
  { item: 'p0', quantity: 'force' }, { item: 'p0', quantity: 'moment' }, { item: 'p0', quantity: 'cop' },
  { item: 'b0', quantity: 'residual' }, { item: 'c0', quantity: 'values' }, { item: 'f2.b0', quantity: 'position' }, { item: 's0', quantity: 'angles' },
];

describe('share link codec: every earlier form', () => {
  for (const [what, hash, state] of EARLIER) {
    it(`reads ${what}, and writes it back as it was`, () => {
      expect(parseLink(hash)).toEqual(state);
      expect(`#${formatLink(parseLink(hash))}`).toBe(hash); // a link written now is the same text
      expect(parseLink(formatLink(parseLink(hash)))).toEqual(state); // parse → format → parse
    });
  }

  it("reads force plates' groups by the quantity's name or its letter, and writes the letter", () => {
    expect(parseLink(OLD_PLATE_CODES)).toEqual({ show: PLATE_GROUPS });
    const now = formatLink(parseLink(OLD_PLATE_CODES));
    expect(now).toBe('show=p0f,p0m,p0c,b0r,c0v,f2.b0p,s0a');
    expect(parseLink(now)).toEqual({ show: PLATE_GROUPS });
  });

  it('a show= code that names no group is left out; one of an unknown quantity is kept as written', () => {
    expect(parseGroupCode('b0')).toBeNull();
    expect(parseGroupCode('p')).toBeNull();
    expect(parseGroupCode('<b>p')).toBeNull();
    expect(parseGroupCode('b0q')).toEqual({ item: 'b0', quantity: 'q' });
    expect(parseLink('#show=b0p,,zz,m3a').show).toEqual([{ item: 'b0', quantity: 'position' }, { item: 'm3', quantity: 'angles' }]);
  });

  it('reads nothing it cannot: empty, unknown keys, values that do not parse, malformed %-sequences', () => {
    expect(parseLink('')).toEqual({});
    expect(parseLink('#')).toEqual({});
    expect(parseLink(undefined)).toEqual({});
    expect(parseLink('#foo=1&t=2')).toEqual({ t: 2 });
    expect(parseLink('#t=abc&range=5,1&speed=-1&cam=1,2,3&loop=0&present=0&mesh=&ref=&src=&file=&trail=&trail=-1')).toEqual({});
    expect(parseLink('#trail=abc')).toEqual({});
    expect(parseLink('#derived=%E0%A4&plot=%E0%A4%A@0').derived).toBeUndefined();
    expect(parseLink('#cmp=https://x/a.tsv&align=event:%E0%A4').align).toBe('start');
  });

  it("keeps presentation's Show choice: the 3D view (present=1, as before), both, or a plot group", () => {
    expect(parseLink('#present=both')).toEqual({ present: 'both' });
    expect(parseLink('#present=f1.b0a')).toEqual({ present: { item: 'f1.b0', quantity: 'angles' } });
    expect(parseLink('#present=p0f')).toEqual({ present: { item: 'p0', quantity: 'force' } });
    for (const hash of ['#present=1', '#present=both', '#present=b1a', '#present=f1.p0c']) {
      expect(`#${formatLink(parseLink(hash))}`).toBe(hash);
    }
    expect(formatLink({ present: { item: 'b1', quantity: 'residual' } })).toBe('present=b1r');
    for (const junk of ['#present=0', '#present=yes', '#present=', '#present=<b>1</b>', '#present=b0']) expect(parseLink(junk), junk).toEqual({});
  });

  it('every key of the state survives in one link, in the order the table documents', () => {
    const all = {
      ...EARLIER[0][2], ...EARLIER[4][2], ...EARLIER[5][2], ...EARLIER[6][2], ...EARLIER[8][2],
      show: PLATE_GROUPS, t: 3.21, trail: 6.5, events: [{ name: 'RHS', context: 'Right', source: 'user', time: 1.25 }],
    };
    const text = formatLink(all);
    expect(parseLink(text)).toEqual(all);
    const keys = text.split('&').map((kv) => kv.split('=')[0]);
    expect([...new Set(keys)]).toEqual(['src', 't', 'range', 'loop', 'speed', 'cam', 'show', 'derived', 'present', 'mesh', 'ref', 'trail', 'plot', 'cmp', 'align', 'cmpoff', 'events']);
    const local = formatLink({ ...EARLIER[3][2], t: 1 });
    expect(local.split('&').map((kv) => kv.split('=')[0])).toEqual(['file', 'size', 'hash', 'with', 'with', 't']);
  });
});

describe('share link codec: events', () => {
  // Names a user types (',' ':' '%' '&' '#', other scripts, spaces), times that are no short
  // decimal, a force file's event by its file index, every side and source.
  const LIST = [
    { name: 'Left Foot Strike', context: 'Left', source: 'detected', time: 0.03292, file: 2 },
    { name: 'a,b:c%d&e#f', context: 'General', source: 'user', time: 0.1 + 0.2 },
    { name: 'Fersenkontakt rechts ü', context: 'Right', source: 'file', time: 12.345678901234567 },
    { name: 'x', context: 'Left', source: 'user', time: -0.5 },
    { name: 'tiny', context: 'General', source: 'user', time: 1e-7 },
  ];

  it('round-trips every event to the bit: name, side, source, time, file', () => {
    const text = formatLink({ events: LIST });
    expect(text).toMatch(/^events=[^&#]+$/); // one parameter, nothing that ends it early
    expect(text.split('=')[1].split(',')).toHaveLength(LIST.length);
    expect(parseLink(text)).toEqual({ events: LIST });
    expect(parseLink(text).events.map((e) => e.time)).toEqual(LIST.map((e) => e.time));
    expect(eventToken(LIST[0])).toBe('Left%20Foot%20Strike:L:d:0.03292:2');
    expect(asksForView(parseLink(text))).toBe(true);
  });

  it('an empty events= is an empty list (every event deleted); no events= is none asked for', () => {
    expect(formatLink({ events: [] })).toBe('events=');
    expect(parseLink('#events=')).toEqual({ events: [] });
    expect(parseLink('#t=1')).toEqual({ t: 1 });
    expect(asksForView(parseLink('#events='))).toBe(true);
  });

  it('leaves out a token that does not read, and keeps the others', () => {
    const good = eventToken({ name: 'Hit', context: 'General', source: 'user', time: 2 });
    const bad = ['', 'Hit', 'Hit:X:u:1', 'Hit:L:z:1', 'Hit:L:u:abc', 'Hit:L:u:1:x', '%E0%A4:L:u:1', '%20:L:u:1', 'Hit:L:u:1e999'];
    for (const t of bad) expect(parseEventToken(t), t).toBeNull();
    expect(parseLink(`#events=${[...bad, good].join(',')}`).events).toEqual([{ name: 'Hit', context: 'General', source: 'user', time: 2 }]);
  });
});

describe('share link on a real measurement (bodies, segments, plates, channels)', () => {
  let set;
  let files;
  beforeAll(async () => {
    const dir = join(dataDir, 'measurement');
    const names = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_s_Walker.tsv', 'walk_01_a.tsv', 'walk_01_f_1.tsv'];
    files = names.map((n) => new File([readFileSync(join(dir, n))], n));
    set = await openCaptures(files);
  });
  const open = () => {
    const store = createStore();
    const playhead = createPlayhead();
    const model = measurementModel(set, { name: set.name, source: files[0], sources: files.map((f) => ({ name: f.name, source: f })) });
    playhead.setTimebase(model.capture.time);
    store.setModel(model);
    return { store, playhead };
  };

  it('the one table codes every quantity of the model, and the plot codes use its letters', () => {
    const { store } = open();
    const quantities = new Set(store.model.groups.map((g) => g.quantity));
    expect([...quantities].sort()).toEqual(['angles', 'cop', 'force', 'moment', 'position', 'residual', 'values']);
    for (const g of store.model.groups) {
      expect(QUANTITY_CODES[g.quantity], g.id).toMatch(/^[a-z]$/);
      if (g.quantity !== 'position') expect(componentCode(g, 0).startsWith(QUANTITY_CODES[g.quantity]), g.id).toBe(true);
    }
  });

  it('the groups shown now reopen the same through the link, plates and prefixed files included', () => {
    const a = open();
    const groups = a.store.model.groups;
    const chosen = groups.filter((g, k) => k % 3 === 0 || ['force', 'cop', 'values'].includes(g.quantity)).map((g) => g.id);
    a.store.setVisible(groups.map((g) => g.id), false);
    a.store.setVisible(chosen, true);
    a.playhead.setSpeed(2);
    a.playhead.setRange([0.2, 0.6]);
    a.playhead.seek(0.4);
    a.store.setCamera({ position: [2500, -1800.5, 1200], target: [0, 100, 900] });
    const now = currentState(a.store, a.playhead, { demoHref: '' });
    const text = formatLink(now);
    expect(text).toMatch(/^file=walk_01\.tsv&size=\d+&with=walk_01_6D\.tsv&with=walk_01_s_Walker\.tsv&with=walk_01_a\.tsv&with=walk_01_f_1\.tsv&t=0\.4&range=0\.2,0\.6&loop=1&speed=2&cam=2500,-1800\.5,1200,0,100,900&show=/);
    expect(text).toMatch(/[=,]f\d\.p0f(,|&|$)/); // a plate's force by its letter

    const b = open();
    globalThis.requestAnimationFrame ??= (fn) => setTimeout(fn, 0); // Node has no frames; applyState seeks again in one
    applyState(parseLink(text), { store: b.store, playhead: b.playhead });
    const shown = (s) => s.model.groups.filter((g) => s.isVisible(g.id)).map((g) => g.id);
    expect(shown(b.store)).toEqual(chosen);
    expect(shown(b.store).length).toBeGreaterThan(5);
    expect(currentState(b.store, b.playhead, { demoHref: '' })).toEqual(now); // the same view, key for key
  });

  it('the trail length goes into the link (only when not the default) and comes back from it, off too', () => {
    const a = open();
    expect(formatLink(currentState(a.store, a.playhead, { demoHref: '' }))).not.toMatch(/trail=/);
    // The walk measurement has many markers: it opens with 0.5 s trails, and a link says nothing
    // of that; 3 s there is another length, written.
    expect(a.store.settings.trailSeconds).toBe(0.5);
    for (const seconds of [6.5, 0, 3]) {
      a.store.set('trailSeconds', seconds);
      const text = formatLink(currentState(a.store, a.playhead, { demoHref: '' }));
      expect(text).toMatch(new RegExp(`&trail=${seconds}(&|$)`));
      const b = open();
      applyState(parseLink(text), { store: b.store, playhead: b.playhead });
      expect(b.store.settings.trailSeconds).toBe(seconds);
    }
  });

  it("presentation's Show choice goes into the link and back to the presentation, a plot by its group", () => {
    const a = open();
    const group = a.store.model.groups.find((g) => g.quantity === 'angles');
    const link = (present) => formatLink(currentState(a.store, a.playhead, { demoHref: '', present }));
    expect(link(false)).not.toMatch(/present=/);
    expect(link('scene')).toMatch(/&present=1(&|$)/);
    expect(link('both')).toMatch(/&present=both(&|$)/);
    const text = link({ item: group.item.id, quantity: 'angles' });
    expect(text).toMatch(new RegExp(`&present=${group.item.id.replace('.', '\\.')}a(&|$)`));
    const b = open();
    const asked = [];
    applyState(parseLink(text), { store: b.store, playhead: b.playhead, presentShow: (show) => asked.push(show) });
    expect(asked).toEqual([{ item: group.item.id, quantity: 'angles' }]);
  });

  it('the events go into the link once edited, and a new page restores the same list, frames and files included', async () => {
    const a = open();
    const events = createEvents({ store: a.store });
    a.store.setModel(a.store.model); // the events' listener sees the model open
    await events.detect();
    expect(formatLink(currentState(a.store, a.playhead, { demoHref: '', events }))).not.toMatch(/events=/); // the files' own
    expect(events.pending.length).toBeGreaterThan(0);
    events.accept();
    await events.add({ name: 'Hit, then: stop', time: 0.42, context: 'Left' });
    const text = formatLink(currentState(a.store, a.playhead, { demoHref: '', events }));
    expect(text).toMatch(/&events=[^&]+$/);

    const b = open();
    const again = createEvents({ store: b.store });
    b.store.setModel(b.store.model);
    await again.detect();
    applyState(parseLink(text), { store: b.store, playhead: b.playhead, events: again });
    await new Promise((ok) => again.on('change', ok)); // restore reads each name's meaning first
    const kept = (e) => [e.name, e.context, e.role, e.time, e.frame, e.source, e.file];
    expect(again.events.map(kept)).toEqual(events.events.map(kept));
    expect(again.events.some((e) => e.source === 'detected' && e.file !== b.store.model.base)).toBe(true); // a plate's, its sample number back
    expect(again.pending).toEqual([]); // the contacts the link holds are not offered again
  });

  it("a link written before the plates had a letter opens their groups", () => {
    const b = open();
    const plate = b.store.model.items.find((it) => it.type === 'plate');
    const old = `#show=${plate.id}force,${plate.id}cop`;
    applyState(parseLink(old), { store: b.store, playhead: b.playhead });
    expect(b.store.model.groups.filter((g) => b.store.isVisible(g.id)).map((g) => g.id)).toEqual([`${plate.id}:force`, `${plate.id}:cop`]);
  });
});
