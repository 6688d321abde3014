// The viewer's events (web/app/state/events.js) on the real wasm: a measurement opens with its
// files' EVENT lines (each name and time once, sides from the C++), its plates' contacts wait as a
// pending group equal to detectEvents', and every edit (add, move, rename, side, delete, accept,
// discard) is undone step by step back to the opened list; a link's list replaces it.
import { readFileSync } from 'node:fs';
import { join } from 'node:path';
import { beforeAll, describe, expect, it } from 'vitest';
import { detectEvents, openCaptures } from '../../web/lib/index.js';
import { measurementModel } from '../../web/app/state/model.js';
import { createStore } from '../../web/app/state/store.js';
import { createEvents } from '../../web/app/state/events.js';
import { currentState } from '../../web/app/state/link/current.js';
import { formatLink, parseLink } from '../../web/app/state/link/codec.js';
import { dataDir } from './helpers.js';

const file = (dir, name) => new File([readFileSync(join(dataDir, dir, name))], name);
const WALK = ['walk_01.tsv', 'walk_01_6D.tsv', 'walk_01_f_1.tsv', 'walk_01_f_2.tsv'];

// currentState's store and playhead for a model, as the page has them (a link's other keys).
const PLAYHEAD = { time: 0, range: null, loop: false, speed: 1 };
function createStoreWith(model) {
  const store = createStore();
  store.setModel(model);
  return store;
}

// Resolves once the store's model has been through detection (a 'change' with pending set, or
// none to find).
async function open(names, dir = 'measurement') {
  const set = await openCaptures(names.map((n) => file(dir, n)));
  const model = measurementModel(set, { name: set.name, source: null, sources: [] });
  const store = createStore();
  const events = createEvents({ store });
  const changes = [];
  events.on('change', (list, pending) => changes.push({ list, pending }));
  store.setModel(model);
  const found = await events.detect(); // the same detection the model's opening began
  return { model, events, changes, found };
}

describe('the events of an open measurement', () => {
  let walk;
  beforeAll(async () => {
    walk = await open(WALK);
  }, 60_000);

  it("opens with the files' EVENT lines once each, their sides read from the names", () => {
    // walk_01.tsv and walk_01_6D.tsv both hold LHS at 0.1 s and RHS at 0.6 s.
    expect(walk.events.events.map((e) => [e.name, e.context, e.role, e.time, e.source])).toEqual([
      ['LHS', 'Left', 'contact', 0.1, 'file'],
      ['RHS', 'Right', 'contact', 0.6, 'file'],
    ]);
    expect(walk.events.edited).toBe(false);
    expect(walk.events.canUndo).toBe(false);
  });

  it("offers the plates' contacts as a pending group, as detectEvents finds them", async () => {
    const direct = await detectEvents(walk.model.files.map((f) => f.capture));
    expect(direct.events.length).toBeGreaterThan(0);
    expect(walk.events.pending.map((e) => [e.name, e.context, e.time, e.file])).toEqual(direct.events.map((e) => [e.name, e.context, e.time, e.file]));
    // The left foot lands on plate 1 at 0.10 s (the generator's heel strike, LHS).
    const left = walk.events.pending.find((e) => e.name === 'Left Foot Strike');
    expect(left.time).toBeGreaterThan(0.09);
    expect(left.time).toBeLessThan(0.12);
    expect(left.role).toBe('contact');
  });
});

describe('editing events', () => {
  it('adds, moves, renames, sets the side, deletes, accepts and undoes each step', async () => {
    const { events, model } = await open(WALK);
    const opened = events.events;
    const pendingCount = events.pending.length;
    expect(pendingCount).toBeGreaterThan(0);

    const a = await events.add({ name: 'RTO', time: 0.4 });
    expect([a.name, a.context, a.role, a.source, a.file]).toEqual(['RTO', 'Right', 'off', 'user', model.base]);
    expect(a.frame).toBe(model.capture.frame[20]); // 0.4 s at 50 Hz from 0 s
    expect(events.events.map((e) => e.name)).toEqual(['LHS', 'RTO', 'RHS']);
    expect(events.edited).toBe(true);

    await events.update(a.id, { time: 0.7 });
    expect(events.events.map((e) => e.name)).toEqual(['LHS', 'RHS', 'RTO']);
    await events.update(a.id, { name: 'Left Foot Off' });
    expect([events.get(a.id).context, events.get(a.id).role]).toEqual(['Left', 'off']);
    await events.update(a.id, { context: 'General' });
    expect(events.get(a.id).context).toBe('General');
    expect(events.remove(a.id)).toBe(true);
    expect(events.accept()).toBe(pendingCount);
    expect(events.pending).toEqual([]);
    expect(events.events.length).toBe(2 + pendingCount);

    // Undo, one step each: accept, delete, side, name, move, add.
    events.undo();
    expect(events.pending.length).toBe(pendingCount);
    events.undo();
    expect(events.get(a.id).context).toBe('General');
    events.undo();
    expect(events.get(a.id).context).toBe('Left');
    events.undo();
    expect(events.get(a.id).name).toBe('RTO');
    events.undo();
    expect(events.get(a.id).time).toBe(0.4);
    events.undo();
    expect(events.events).toEqual(opened);
    expect(events.canUndo).toBe(false);
    expect(events.undo()).toBe(false);
  });

  it('discards the pending group, and refuses an event without a name or a time', async () => {
    const { events } = await open(WALK);
    expect(events.discard()).toBeGreaterThan(0);
    expect(events.pending).toEqual([]);
    await expect(events.add({ name: ' ', time: 0.2 })).rejects.toThrow('An event needs a name.');
    await expect(events.add({ name: 'Hit', time: NaN })).rejects.toThrow('An event needs a time.');
  });

  it('keeps a discard: a detection after it offers none, the link carries it and restores it, undo brings the group back', async () => {
    const { events, model } = await open(WALK);
    const n = events.pending.length;
    events.discard();
    expect([events.discarded, events.edited]).toEqual([true, true]);
    await events.detect(); // a detection that ends after the discard
    expect(events.pending).toEqual([]);
    const link = formatLink(currentState(createStoreWith(model), PLAYHEAD, { demoHref: '', events }));
    expect(link).toMatch(/(^|&)discarded=1(&|$)/);
    events.undo();
    expect([events.discarded, events.pending.length]).toEqual([false, n]);

    // The link's page: the files' own list kept, the group found again and not offered.
    const again = await open(WALK);
    const v = parseLink(`#${link}`);
    expect(v.discarded).toBe(true);
    await again.events.restore(v.events ?? null, { discarded: v.discarded });
    expect([again.events.pending, again.events.discarded, again.events.canUndo]).toEqual([[], true, false]);
    await again.events.detect();
    expect(again.events.pending).toEqual([]);
    expect(again.events.events.map((e) => [e.name, e.time])).toEqual(events.events.map((e) => [e.name, e.time]));
    // A new model offers its contacts again.
    const fresh = await open(WALK);
    expect(fresh.events.pending.length).toBe(n);
  });

  it("a link's list replaces the opened one, not undoable, and the pending contacts it holds are not offered again", async () => {
    const { events } = await open(WALK);
    const first = events.pending[0];
    await events.restore([
      { name: first.name, context: first.context, time: Number(first.time.toFixed(4)), source: 'detected' },
      { name: 'Hit', time: 0.5 },
    ]);
    expect(events.events.map((e) => [e.name, e.context, e.source])).toEqual([
      [first.name, first.context, 'detected'],
      ['Hit', 'General', 'user'],
    ]);
    expect(events.pending.some((e) => e.name === first.name && e.time === first.time)).toBe(false);
    expect(events.canUndo).toBe(false);
    expect(events.edited).toBe(true);
  });
});

describe('selecting and naming', () => {
  it('one event is selected at a time; deleting it, or undoing its adding, lets it go; a new model too', async () => {
    const { events, model } = await open(WALK);
    const said = [];
    events.on('select', (id) => said.push(id));
    const [lhs] = events.events;
    events.select(lhs.id);
    events.select(lhs.id); // already: no second 'select'
    expect([events.selected, said]).toEqual([lhs.id, [lhs.id]]);
    events.select(12345); // no such event: none
    expect(events.selected).toBeNull();
    const a = await events.add({ name: 'Hit', time: 0.3 });
    events.select(a.id);
    events.undo(); // the add undone: the event is gone, and so is the selection
    expect(events.selected).toBeNull();
    const p = events.pending[0];
    events.select(p.id); // a pending one can be selected (and moved, deleted) too
    expect(events.remove(p.id)).toBe(true);
    expect(events.selected).toBeNull();
    events.select(lhs.id);
    events.undo(); // the delete undone: the list changes, the selected event is still there
    expect(events.selected).toBe(lhs.id);
    const store = createStore();
    const other = createEvents({ store });
    other.on('select', (id) => said.push(['other', id]));
    store.setModel(model);
    other.select(other.events[0].id);
    store.setModel(measurementModel(await openCaptures(['walk_01.tsv'].map((n) => file('measurement', n))), { name: 'w', source: null, sources: [] }));
    expect(other.selected).toBeNull();
    expect(said.at(-1)).toEqual(['other', null]);
  });

  it('a new event is named as the last one named (added or renamed), else "Event"', async () => {
    const { events } = await open(['walk_01.tsv']);
    expect(events.nextName).toBe('Event');
    const a = await events.add({ name: events.nextName, time: 0.2 });
    expect(a.name).toBe('Event');
    await events.update(a.id, { name: 'Right Foot Off' });
    expect(events.nextName).toBe('Right Foot Off');
    const b = await events.add({ name: events.nextName, time: 0.3 });
    expect([b.name, b.context, b.role]).toEqual(['Right Foot Off', 'Right', 'off']);
    await events.update(b.id, { time: 0.35 }); // a move says nothing of the name
    expect(events.nextName).toBe('Right Foot Off');
  });

  it("a link's event of a force file gets that file's sample number back", async () => {
    const { events, model } = await open(WALK);
    const p = events.pending.find((e) => e.file !== model.base);
    expect(p).toBeTruthy();
    await events.restore([{ name: p.name, context: p.context, time: p.time, source: 'detected', file: p.file }, { name: 'Hit', time: 0.5, file: 99 }]);
    const [kept, hit] = events.events;
    expect([kept.frame, kept.file]).toEqual([p.frame, p.file]);
    expect([hit.file, hit.frame]).toEqual([model.base, model.capture.frame[25]]); // no such file: the time base's, 0.5 s at 50 Hz
  });
});

describe('a capture without plates', () => {
  it("offers its heel and toe markers' contacts (Zeni) and finds the direction of progression", async () => {
    // walk_01 walks along +X; its own EVENT lines put the heel strikes at 0.10 s (left) and 0.60 s (right).
    const { events } = await open(['walk_01.tsv']);
    const strike = (side) => events.pending.find((e) => e.name === `${side} Foot Strike`);
    expect(strike('Left').time).toBeCloseTo(0.1, 1);
    expect(Math.abs(strike('Left').time - 0.1)).toBeLessThanOrEqual(0.04); // 2 frames at 50 Hz
    expect(Math.abs(strike('Right').time - 0.6)).toBeLessThanOrEqual(0.04);
    expect(events.pending.every((e) => e.source === 'detected')).toBe(true);
    expect(events.progression.name).toBe('+X');
    expect(events.warnings).toEqual([]);
  });

  it('walking along +Y says so; a drone\'s markers give no contacts and no sentence about feet', async () => {
    const walkY = await open(['walk_y.tsv'], 'gait');
    expect(walkY.events.progression.name).toBe('+Y');
    expect(walkY.events.pending.length).toBeGreaterThan(4);
    const drone = await open(['drone_01.tsv'], 'viewer');
    expect(drone.events.pending).toEqual([]);
    expect(drone.events.warnings).toEqual([]);
    expect(drone.events.progression).toBe(null);
  });
});
