// window.viewer: the page's scripting surface for scripts and tests. It reads and drives the same
// store, playhead and views as the page does; nothing here is a second path.
import { round } from './format.js';
import { statsFor } from './ui/info-stats.js';

// An event as the API gives it (state/events.js): its file by name, the pending group marked.
const eventOut = (m, pending) => (e) => ({ id: e.id, name: e.name, context: e.context, role: e.role, time: e.time, frame: e.frame, source: e.source, file: m?.files[e.file]?.name ?? null, pending });

export function createViewerApi({ store, playhead, scene, plots, opener, comparison, compareUi, urlState, exporter, notice, deriver, presentation, custom, cycles = null, events, eventBar, segments = null }) {
  // One file's kind, frames, rate and items ({ name, tracked }).
  function fileSummary(m, f) {
    return {
      name: f.name,
      kind: f.kind,
      frames: f.frames,
      frequency: Number.isFinite(f.frequency) ? f.frequency : null,
      items: m.items.filter((it) => it.file === f.index).map((it) => ({ name: it.name, tracked: it.tracked })),
    };
  }

  // The first open file's summary, and `files`: every open file's, in the order given.
  function summary() {
    const m = store.model;
    if (!m) return null;
    const files = m.files.map((f) => fileSummary(m, f));
    const { name, ...first } = files[0];
    return { ...first, files, comparison: compared() };
  }

  // The compared capture's summary (as summary(), with its name), or null (state/compare.js).
  function compared() {
    const c = comparison?.model;
    if (!c) return null;
    const files = c.files.map((f) => fileSummary(c, f));
    return { ...files[0], name: comparison.current.name, files };
  }

  return {
    // Opens a File, Blob or URL (an array of them: one measurement) through the same funnel as
    // the page; resolves to summary(), rejects with the error the page shows.
    load: (src) => opener.open(src).then(summary),
    // Where an item ('b0' body, 'm3' marker; 'f2.b0' in a measurement's file 2) is drawn in the
    // 3D view now, in client pixels, or null.
    screenPoint: (id) => scene.screenPoint(id),
    // Opens a second capture (or an array: a measurement) to compare: align 'start' (default),
    // { event: NAME } or { offset: s } (compared time = time - offset); resolves to summary().
    // Its ghosts' screenPoint ids are 'cmp:<id>' (the compared file's item ids).
    compare: (src, { align } = {}) => compareUi.open(src, { align }).then(summary),
    // The comparison: { name, align, offset, matched, unmatched, differences } or null;
    // differences over the selected range (or all): [{ item, quantity, series, unit, mean, max, frames }].
    comparison: () => comparison?.describe(playhead.range) ?? null,
    setCompareOffset: (s) => comparison?.setOffset(s),
    closeComparison: () => comparison?.close(),
    // The drawn plots' series by group id: [{ label, dash }] (dash: a compared series').
    plotSeries: () => plots.series(),
    // The 3D view (scene/index.js): what it draws (programs, draw calls, glyphs, marker colours,
    // trail segments), the screen's up in world coordinates, a body's glyph, a mesh on a body.
    sceneStats: () => scene.stats?.() ?? null,
    cameraUp: () => scene.cameraUp?.() ?? null,
    setGlyph: (body, kind) => scene.setGlyph?.(body, kind) ?? false,
    attachMesh: (body, url) => scene.attachMesh(body, url),
    // The 3D view seen from a body's or segment's frame (its name or id; null: the lab); false for
    // no such item. trailPath(id): item id's trail drawn now (scene/trails.js trailPath), or null.
    setReferenceFrame: (body) => scene.setReferenceFrame?.(body) ?? false,
    trailPath: (id) => scene.trailPath?.(id) ?? null,
    // Where a point [x, y, z] in mm, in the view's frame (the lab's or the reference body's), is
    // drawn now, in client pixels, or null.
    projectPoint: (p) => scene.projectPoint?.(p) ?? null,
    summary,
    // The cycles (state/cycles.js) of the events on the timeline (detected contacts not yet accepted
    // included): resolves to { by ('' : strides), error (why there are none, or null), choices,
    // percent (the plot groups shown over % of cycle), cycles: the cycle table's rows [{ number,
    // context, start, end, middle, duration, stance, swing, perMinute, cadence, series: [{ group,
    // label, unit, min, max, range, minAt, maxAt }] }], drawn: what each % plot draws [{ group,
    // series, sides: [{ context, cycles, mean, sd, curves }], compared: a compared trial's { name,
    // error, sides } }] (arrays as plain arrays) }.
    async cycles() {
      if (!cycles || !store.model) return null;
      const table = await cycles.table(plots.groups());
      const plain = (a) => Array.from(a);
      const plainSide = (s) => ({ context: s.context, cycles: s.cycles.map(({ start, end, middle }) => ({ start, end, middle })), mean: plain(s.mean), sd: plain(s.sd), curves: s.curves.map(plain) });
      const drawn = plots.cycleDrawn().map((d) => ({
        ...d,
        sides: d.sides.map(plainSide),
        ...(d.compared ? { compared: { ...d.compared, sides: d.compared.sides.map(plainSide) } } : {}),
      }));
      return { by: table.by, error: table.error, choices: cycles.choices(), percent: cycles.percent, cycles: table.cycles, drawn };
    },
    // Cycles from one event named `name` to the next of its side ('': strides, the default);
    // resolves as cycles().
    setCycleBy: (name) => cycles?.setBy(name).then(() => null),
    // Shows plot group `id` (viewer.plotSeries()'s keys) over % of cycle (on) or time.
    setCyclePlot: (id, on) => cycles?.setPercent(id, !!on),
    seek: (seconds) => playhead.seek(seconds),
    play: () => playhead.play(),
    pause: () => playhead.pause(),
    setRange: (t0, t1) => playhead.setRange(t0 == null ? null : [Number(t0), Number(t1)]),
    setSpeed: (s) => playhead.setSpeed(s),
    setLoop: (on) => playhead.setLoop(on),
    // Shows or hides one plot group ("position", "angles", ...) of the item with that label.
    setVisible(label, quantity, on) {
      const g = store.model?.groups.find((x) => x.item.label === label && x.quantity === quantity);
      if (g) store.setVisible(g.id, on);
      return !!g;
    },
    // Adds the derived series of a SPEC ("velocity:aircraft", "distance:P:Q"; cpp/include/sixdof/
    // analysis.h) as the Add form does: resolves to { spec, label, columns, values, warnings },
    // rejects with the error whose sentence the page shows (the capture stays open).
    derive: (spec) => deriver.add(spec),
    // Statistics over the selected range (or the whole capture) of a derived series (by SPEC or
    // label) or a file's plot group (by group id, or item label and quantity): resolves to
    // { title, unit, range, frames, series: [{ label, min, max, mean, sd, ... }] } or null.
    stats: (key, quantity) => statsFor({ store, playhead }, key, quantity),
    // A custom plot of several series ([{ item, component } | { derived, component }], as
    // plots/custom-series.js reads them): resolves to its card's id; removePlot(id) removes it.
    addPlot: (series) => custom.add(series),
    removePlot: (id) => custom.remove(id),
    // Removes a derived series' plot; false when that SPEC is not shown.
    removeDerived: (spec) => deriver.remove(spec),
    // The address of the current view (what Copy link copies).
    link: () => urlState.link,
    // Runs an Export menu entry ('csv', 'scene-png', 'plots-png', 'webm', ...): a download.
    exportAs: (name) => exporter.run(name),
    // The events (state/events.js): { events: the accepted ones by time, pending: the force plates'
    // contacts waiting as a group, warnings: what detection could not find, edited, selected },
    // each event { id, name, context, role, time, frame, source, file (its file's name), pending }.
    events: () => ({
      events: events.events.map(eventOut(store.model, false)),
      pending: events.pending.map(eventOut(store.model, true)),
      warnings: [...events.warnings],
      edited: events.edited,
      discarded: events.discarded, // the detected group was discarded (a link keeps it)
      selected: events.selected,
    }),
    // Adds an event ({ name, time (s), context? }: Left, Right, General; else what the name says);
    // resolves to it, rejects with the sentence ("An event needs a name.").
    addEvent: async ({ name, time, context } = {}) => eventOut(store.model, false)(await events.add({ name, time: Number(time), context })),
    // Changes an event's { time, name, context }; resolves to it, or null for no such event.
    updateEvent: async (id, changes) => {
      const e = await events.update(id, changes ?? {});
      return e && eventOut(store.model, events.pending.includes(e))(e);
    },
    removeEvent: (id) => events.remove(id),
    // The pending group accepted into the list, or discarded; each returns how many events.
    acceptEvents: () => eventBar.accept(),
    discardEvents: () => eventBar.discard(),
    undoEvent: () => eventBar.undo(),
    // Presentation mode on or off (no fullscreen: that needs a click or key); returns it.
    setPresentation: (on) => presentation.set(on),
    // 'dark' or 'light'; false for another name.
    setTheme: (name) => presentation.setTheme(name),
    // Segments from markers (state/segments.js): setSegments(definitions) resolves to segments()
    // once they are bodies of the model: { definitions, bodies, points (the names built), errors,
    // warnings }; segmentTemplate({ hip: 'harrington' | 'bell' }) to the lower-body template's
    // { definitions, missing, hipMethod, ... }.
    segments: () => segments?.state() ?? null,
    setSegments: (definitions) => segments.apply(definitions),
    segmentTemplate: (options) => segments.template(options),
    state() {
      const m = store.model;
      const i = playhead.index;
      const cam = store.camera;
      return {
        state: document.body.dataset.state,
        time: playhead.time,
        frame: m ? (m.capture.frame?.[i] ?? i + 1) : null,
        index: i,
        playing: playhead.playing,
        speed: playhead.speed,
        loop: playhead.loop,
        range: playhead.range,
        visible: store.visibleSummary(),
        plots: plots.count,
        derived: store.derived.map((d) => d.spec),
        referenceFrame: scene.referenceFrame ?? null,
        customPlots: custom.list,
        // The accepted events ({ name, context, time, frame, source }) and how many wait.
        events: events.events.map((e) => ({ name: e.name, context: e.context, time: e.time, frame: e.frame, source: e.source })),
        pendingEvents: events.pending.length,
        // The direction of progression the markers give ({ x, y, name, treadmill }), or null.
        progression: events.progression && { x: events.progression.x, y: events.progression.y, name: events.progression.name, treadmill: events.progression.treadmill },
        error: notice.error,
        presentation: presentation.on,
        theme: presentation.theme,
        camera: cam ? { position: cam.position.map((v) => round(v, 1)), target: cam.target.map((v) => round(v, 1)) } : null,
      };
    },
  };
}
