// Segments from markers (cpp/include/sixdof/marker_segments.h) for captures the JS holds: each
// definition (NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO) built by the C++ over the markers it names,
// copied into this thread's wasm module, as a body a capture can hold: every SPEC that takes a
// body (angles, relative, joint, angvel, velocity) then takes it.
import { specError, withModule } from './derive.js';

const nans = (n) => new Float64Array(n).fill(NaN);

// The views a job gives of the markers it reads, filled from the capture's (they are valid until
// the next call into the module: all filled first).
function fillMarkers(job, capture) {
  for (const v of job._views().markers) {
    const m = capture.markers[v.index];
    v.x.set(m.x);
    v.y.set(m.y);
    v.z.set(m.z);
    v.tracked.set(m.tracked);
  }
}

// Resolves to { bodies, points, errors, warnings }, each definition in order: a body per segment
// definition that gave one ({ name, x, y, z,
// rotation (9 per frame, column-major as a 6D file's Rot[]), tracked, angles: NaN (no convention
// of its own), residual: a cluster's RMS fit (mm; NaN for the others), fitted: true for a
// cluster (NAME=fit:A,B,C...), bone: { from, to } (the first axis' ends, mm in the segment's
// frame, as the C++ gives them; null with no axes), definition: the text as the C++ writes it }), a marker per point
// definition (NAME=SEGMENT@X,Y,Z: { name, x, y, z, tracked, definition }; a hip joint centre), a
// sentence per definition that gave none (a form that does not read, a marker not in the file)
// and per segment with frames where its axes lie along one line. The bodies are the capture's to
// append: `capture.bodies.push(...bodies)`, as `sixdof derive --segment` does.
export async function segmentsFromMarkers(capture, definitions) {
  const list = (Array.isArray(definitions) ? definitions : [definitions]).map(String);
  const n = capture.time.length;
  return withModule((module) => {
    const job = new module._MarkerSegments(list, capture.markers.map((m) => m.name), n);
    try {
      fillMarkers(job, capture);
      const r = job._run();
      const bodies = r.bodies.map((b) => ({
        name: b.name,
        definition: b.definition,
        x: b.x.slice(),
        y: b.y.slice(),
        z: b.z.slice(),
        rotation: b.rotation.slice(),
        tracked: b.tracked.slice(),
        angles: { names: ['', '', ''], values: [nans(n), nans(n), nans(n)] },
        residual: b.residual ? b.residual.slice() : nans(n),
        fitted: Boolean(b.residual),
        bone: b.bone,
      }));
      const points = r.points.map((p) => ({ name: p.name, definition: p.definition, x: p.x.slice(), y: p.y.slice(), z: p.z.slice(), tracked: p.tracked.slice() }));
      return { bodies, points, errors: r.errors, warnings: r.warnings };
    } finally {
      job.delete();
    }
  });
}

// Resolves to { results, errors, warnings }: the SPECs `specs` (joint:RThigh:RShank, ...) on the
// capture with the segments of `definitions` (and its points), built and derived in one wasm job,
// so the bodies are never copied out to JS and back in (segmentsFromMarkers then deriveSeries
// copies each body twice): what a caller that wants the angles and not the segments runs. Each
// result is { spec, name, heading, context, warnings, columns, columnInfo, values }, as
// deriveSeries' of the same SPEC; errors and warnings are segmentsFromMarkers'. A SPEC that does
// not derive throws a CaptureError 'BAD_SPEC', as deriveSeries does.
export async function deriveWithSegments(capture, definitions, specs) {
  const list = (Array.isArray(definitions) ? definitions : [definitions]).map(String);
  const n = capture.time.length;
  const frequency = Number(capture.metadata?.frequency) > 0 ? Number(capture.metadata.frequency) : NaN;
  return withModule((module) => {
    const job = new module._MarkerSegments(list, capture.markers.map((m) => m.name), n);
    try {
      fillMarkers(job, capture);
      const built = job._run();
      const results = [].concat(specs).map((spec) => {
        const r = job._derive(String(spec), frequency);
        if (r.error) throw specError(r.error, String(spec));
        const { values, ...rest } = r;
        return { ...rest, values: values.map((v) => v.slice()) }; // copied before the next call
      });
      return { results, errors: built.errors, warnings: built.warnings };
    } finally {
      job.delete();
    }
  });
}

// Resolves to { definitions, missing, pelvisWidth, pelvisDepth, hipMethod }: the lower body's
// definitions (pelvis, hip joint centres by a regression unless the file has its own, thighs,
// shanks, feet; ISB axes) from the capture's marker names (LASI, L_ASIS, LKNE, LKNM, LANK, LMED,
// LHEE, LTOE, ...), and per segment left out a sentence naming the markers looked for; the
// C++'s lower_body_template, as `sixdof derive --segments lower-body` uses it. options.hip:
// 'harrington' (Harrington et al. 2007, the default) or 'bell' (Bell et al. 1990); hipMethod
// names the one used ("the file's own" where it has HJC markers).
export async function lowerBodyTemplate(capture, { hip = 'harrington' } = {}) {
  return withModule((module) => {
    const job = new module._LowerBody(capture.markers.map((m) => m.name), capture.time.length);
    try {
      fillMarkers(job, capture);
      return job._run(hip === 'bell' ? 'bell' : 'harrington');
    } finally {
      job.delete();
    }
  });
}
