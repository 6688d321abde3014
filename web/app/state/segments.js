// Segments from markers in the viewer (issue 30): definitions (NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO,
// or a point NAME=SEGMENT@X,Y,Z; cpp/include/sixdof/marker_segments.h) built by the C++
// (segmentsFromMarkers) on the time base's markers and made bodies of the model: the model is
// built again from the files as opened, the time base's capture holding the segments after its
// own bodies and the points (hip joint centres) after its own markers, so every body feature
// (angles, relative, joint, angvel, the plots, Follow, the view from its frame) takes them, and
// the 3D view draws each as a bone (scene/bones.js) between the ends the C++ gives as data (its
// first axis' FROM and TO in the segment's frame), so nothing here reads a definition's text.
//
// The view before the rebuild (plots shown, derived series, time, camera, cycles: what the link
// keeps) is given back after it through `view` ({ save() -> state, restore(state) }: the share
// link's), so adding segments does not reset the page. A comparison open is closed by the new
// model, as by any open.
//
// Events, with their arguments:
//   'change' (state)  the definitions applied changed (a new capture clears them), or their result
import { lowerBodyTemplate, segmentsFromMarkers } from '../../lib/index.js';
import { measurementModel } from './model.js';
import { createHub } from './hub.js';

// The model of `origin`'s files with the time base's capture holding `bodies` and `points` too.
// Each body keeps its `definition` and its `bone` (segmentsFromMarkers: ends in its frame, or null).
export function modelWithSegments(origin, bodies, points) {
  const base = origin.files[origin.base].capture;
  const markers = [...(base.markers ?? []), ...points];
  const capture = { ...base, bodies: [...(base.bodies ?? []), ...bodies], markers };
  const measurement = {
    name: origin.name,
    files: origin.files.map((f) => ({ name: f.name, capture: f.index === origin.base ? capture : f.capture, error: null, source: f.source })),
    notices: origin.notices,
    sampleIndex: (entry, t) => origin.files[entry].sampleAt(t),
  };
  return measurementModel(measurement, origin.source);
}

// Sides and joints of the lower body: the pairs joint:PROXIMAL:DISTAL between adjacent segments of
// a template's names (Pelvis, RThigh, RShank, RFoot, L...), where both are built. The C++ names
// each joint ("Right knee"); here only which pairs are adjacent.
const CHAIN = [['Pelvis', 'Thigh'], ['Thigh', 'Shank'], ['Shank', 'Foot']];
export function adjacentPairs(names) {
  const have = new Set(names);
  const out = [];
  for (const side of ['R', 'L']) {
    for (const [a, b] of CHAIN) {
      const proximal = a === 'Pelvis' ? a : side + a;
      if (have.has(proximal) && have.has(side + b)) out.push({ proximal, distal: side + b });
    }
  }
  return out;
}

// createSegments({ store, playhead, view }): view is read when a rebuild happens (late: the link
// is made after this).
export function createSegments({ store, playhead, view = null }) {
  const hub = createHub();
  let origin = null; // the model as opened (without segments)
  let definitions = []; // applied, or being applied
  let result = { bodies: [], points: [], errors: [], warnings: [] }; // names and sentences of the last build
  let job = Promise.resolve();
  let rebuilding = false; // the model set is this module's own

  store.on('capture', (m) => {
    if (rebuilding) return;
    origin = m;
    definitions = [];
    result = { bodies: [], points: [], errors: [], warnings: [] };
    hub.emit('change', state());
  });

  const state = () => ({ definitions: [...definitions], ...result });

  // Applies `list` (definition texts; [] takes the segments away): resolves to state() once the
  // model holding them is the store's. Calls are answered in the order made.
  function apply(list) {
    const texts = [].concat(list ?? []).map((s) => String(s).trim()).filter(Boolean);
    const from = origin;
    if (!from) return Promise.reject(new Error('Open a capture before adding segments.'));
    definitions = texts;
    const run = job.then(async () => {
      if (origin !== from) return state(); // another capture opened meanwhile
      const r = texts.length ? await segmentsFromMarkers(from.files[from.base].capture, texts) : { bodies: [], points: [], errors: [], warnings: [] };
      if (origin !== from || definitions !== texts) return state();
      const saved = view?.save() ?? null;
      const next = r.bodies.length || r.points.length ? modelWithSegments(from, r.bodies, r.points) : from;
      result = { bodies: r.bodies.map((b) => b.name), points: r.points.map((p) => p.name), errors: r.errors, warnings: r.warnings };
      if (next !== store.model) {
        playhead.setTimebase(next.capture.time);
        rebuilding = true;
        try {
          store.setModel(next);
        } finally {
          rebuilding = false;
        }
        if (saved) view.restore(saved);
      }
      hub.emit('change', state());
      return state();
    });
    job = run.catch(() => null);
    return run;
  }

  return {
    on: hub.on,
    apply,
    // The definitions applied (or being applied) on the open capture, as typed: what a link keeps.
    get definitions() {
      return definitions;
    },
    // { definitions, bodies, points (names built), errors, warnings (the C++'s sentences) }.
    state,
    // The lower-body template for the open capture's time base (web/lib lowerBodyTemplate:
    // { definitions, missing, pelvisWidth, pelvisDepth, hipMethod }; options.hip 'harrington' or
    // 'bell'), or null with nothing open.
    template: (options) => (origin ? lowerBodyTemplate(origin.files[origin.base].capture, options) : Promise.resolve(null)),
    // The joints between adjacent segments built: [{ proximal, distal }].
    joints: () => adjacentPairs(result.bodies),
  };
}
