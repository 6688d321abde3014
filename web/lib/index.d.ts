// Types of the JS API (web/lib/index.js). A capture is plain data: no handles, nothing to free.

export type Kind = '6D' | '3D' | 'skeleton' | 'analog' | 'force' | 'analysis' | 'eye' | 'unknown';

/** One line of the key block, as in the file (trailing empty values dropped). */
export interface KeyValue {
  key: string;
  values: string[];
  /** 1-based line number. */
  line: number;
}

/** The key block. Counts are -1 and frequencies NaN where the file does not give them. */
export interface Metadata {
  keys: KeyValue[];
  fileVersion: string;
  /** NO_OF_FRAMES as claimed (the frame arrays hold what was read). */
  frames: number;
  cameras: number;
  bodies: number;
  markers: number;
  analog: number;
  /** NO_OF_SAMPLES (analog, force, eye exports), as claimed; -1 where absent. */
  samples: number;
  /** The rows' rate (Hz): FREQUENCY, else CHANNEL_FREQUENCIES where every channel has the same one; else NaN. */
  frequency: number;
  analogFrequency: number;
  description: string;
  timeStamp: { dateTime: string; secondsSinceBoot: number };
  dataIncluded: string;
  bodyNames: string[];
  bodyFilters: string[];
  markerNames: string[];
  trajectoryTypes: string[];
  translationOrigin: string[];
  rotationOrigin: string[];
}

export interface CaptureEvent {
  name: string;
  frame: number;
  time: number;
  /** The side the name says ('RHS', 'Left Foot Off', 'L_FO'), else 'General'. */
  context: 'Left' | 'Right' | 'General';
  /** A foot strike, a foot off, or another event, as the name says. */
  role: 'contact' | 'off' | 'other';
  /** The file's own EVENT line. */
  source: 'file';
}

export interface CaptureWarning {
  /** 'SHORT_ROW', 'FRAME_COUNT_MISMATCH', ... */
  code: string;
  /** 1-based line, 0 where it concerns the whole file. */
  line: number;
  message: string;
}

/** A rigid body. Where tracked[i] is 0, every value of frame i is NaN. Millimetres, degrees. */
export interface Body {
  name: string;
  x: Float64Array;
  y: Float64Array;
  z: Float64Array;
  residual: Float64Array;
  /** The three angles in file order, named as the file names them (e.g. Roll, Pitch, Yaw). */
  angles: { names: [string, string, string]; values: [Float64Array, Float64Array, Float64Array] };
  /**
   * Nine per frame: Rot[0..8] as in the file, column-major (three.js Matrix3.fromArray layout):
   * R = [[r0 r3 r6], [r1 r4 r7], [r2 r5 r8]], p_global = R p_local + t.
   */
  rotation: Float64Array;
  tracked: Uint8Array;
}

export interface Marker {
  name: string;
  x: Float64Array;
  y: Float64Array;
  z: Float64Array;
  /** Per frame, an index into Capture.typeNames; null where the file has no Type column. */
  type: Uint8Array | null;
  tracked: Uint8Array;
}

/** Any other numeric column (analog, force, skeleton, analysis, eye exports). NaN = no value. */
export interface Channel {
  name: string;
  values: Float64Array;
}

/**
 * A skeleton segment: a segment of the header with all of X Y Z QX QY QZ QW. Where tracked[i]
 * is 0 (any of the seven missing), every value of frame i is NaN; the segment's channels keep
 * the values as the file has them.
 */
export interface Segment {
  /** As the header names it (QTM may prefix it with the skeleton's name: 'Q_Hips'). */
  name: string;
  /** mm: the segment's origin in the lab. */
  x: Float64Array;
  y: Float64Array;
  z: Float64Array;
  /**
   * Four per frame: QX QY QZ QW as the file writes them (scalar last), the rotation from segment
   * to lab coordinates (three.js Quaternion.fromArray(quaternion, 4 * i)).
   */
  quaternion: Float64Array;
  tracked: Uint8Array;
  /**
   * Degrees, computed by the C++ analysis as the capture is read: the angles of the quaternion in
   * `sequence` ('XYZ': R = Rx Ry Rz, roll pitch yaw), in sequence order, NaN where untracked; the
   * numbers `sixdof derive FILE angles:SEGMENT:XYZ` writes.
   */
  angles: { sequence: 'XYZ'; values: [Float64Array, Float64Array, Float64Array] };
}

/** The force plate of a force export, from its FORCE_PLATE_* keys; NaN / '' where absent. */
export interface ForcePlate {
  /** FORCE_PLATE_NAME, FORCE_PLATE_TYPE, FORCE_PLATE_MODEL. */
  name: string;
  type: string;
  model: string;
  /**
   * FORCE_PLATE_CORNER_*: [x, y, z] in mm in the lab, in the order QTM names them: POSX_POSY,
   * NEGX_POSY, NEGX_NEGY, POSX_NEGY (+x+y, -x+y, -x-y, +x-y in the plate's axes; z = x × y).
   */
  corners: [[number, number, number], [number, number, number], [number, number, number], [number, number, number]];
  /** FORCE_PLATE_LENGTH (along x) and FORCE_PLATE_WIDTH (along y), mm. */
  length: number;
  width: number;
  /** FORCE_PLATE_OFFSET_X/Y/Z, mm. */
  offset: [number, number, number];
  /**
   * From COORDINATE_SYSTEM, else DESCRIPTION: 'local' (the plate's axes, z down, the force on the
   * plate), 'lab', or 'unknown'.
   */
  coordinates: 'local' | 'lab' | 'unknown';
  /** Indices into Capture.channels of Force_X..Z (N), Moment_X..Z (Nm), COP_X..Z (mm); -1 where absent. */
  force: [number, number, number];
  moment: [number, number, number];
  cop: [number, number, number];
}

export interface Capture {
  kind: Kind;
  metadata: Metadata;
  events: CaptureEvent[];
  warnings: CaptureWarning[];
  /** Frame numbers as in the file. */
  frame: Int32Array;
  /** Seconds: the Time column, else (frame - 1) / FREQUENCY. */
  time: Float64Array;
  bodies: Body[];
  markers: Marker[];
  channels: Channel[];
  /** Skeleton exports: the segments in file order (their channels are in channels too). */
  segments: Segment[];
  /** SKELETON_NAME, else the prefix before '_' all segment names share ('Q' for Q_Hips, Q_Spine); else ''. */
  skeletonName: string;
  /** Force exports: the plate (one per file); other kinds: none. */
  forcePlates: ForcePlate[];
  /** The words of marker Type columns ("Measured", "Gap-filled", ...). */
  typeNames: string[];
  /**
   * A C3D only: this capture is its markers (kind '3D'); its other parts are the captures QTM's TSV
   * exports of those kinds would give: ROTATION segments as bodies ('_6D'), analog channels at
   * their rate ('_a'), one force plate each ('_f_1', ...). Every C3D parameter is a metadata key
   * 'GROUP:NAME'.
   */
  parts?: { suffix: string; capture: Capture }[];
}

export interface Progress {
  bytesDone: number;
  /** The size when known (a File, a Content-Length without compression), else null. */
  bytesTotal: number | null;
}

export interface ParseOptions {
  /** Called at most every 50 ms while bytes are read, and once at the end. */
  onProgress?: (progress: Progress) => void;
  /** Cancels: the promise rejects with a CaptureError of code 'CANCELLED' (name 'AbortError'). */
  signal?: AbortSignal;
}

/** Where a parse spent its time, in ms (a diagnostic for benchmarks; fields may change). */
export interface ParseStats {
  /** Waiting for the next chunk of the input. */
  readMs: number;
  /** In the reader, with the copies of the rows out of the wasm heap. */
  feedMs: number;
  /** The copies out alone (the first write to fresh memory is most of it). */
  copyMs: number;
  /** How many blocks of rows left the wasm heap. */
  blocks: number;
  /** The capture built after the last chunk (a C3D's whole parse with its copies out). */
  buildMs: number;
  /** openCapture in a Worker: from posting the open to the Worker taking it (a fresh Worker's start). */
  startMs?: number;
  /** openCapture in a Worker: instantiating the wasm module there (about 0 in a warm Worker). */
  loadMs?: number;
  /** openCapture in a Worker: from the Worker posting the capture to the page receiving it. */
  receiptMs?: number;
}

export interface OpenOptions extends ParseOptions {
  /** Refuse files or responses larger than this (default 1.5e9 bytes): code 'TOO_LARGE'. */
  maxBytes?: number;
  /** false: parse in the calling thread even where Worker exists (default true). */
  worker?: boolean;
  /** Called once, before the promise resolves, with where the parse spent its time. */
  onStats?: (stats: ParseStats) => void;
}

export type CaptureErrorCode =
  | 'EMPTY_FILE' | 'BINARY' | 'UTF16' | 'LINE_TOO_LONG' | 'NO_DATA' | 'BAD_NUMBER' | 'BAD_HEADER'
  | 'TOO_MANY_COLUMNS' | 'CANCELLED' | 'BAD_URL' | 'HTTP' | 'OFFLINE' | 'NETWORK' | 'TOO_LARGE' | 'READ'
  | 'LOAD' | 'WORKER' | 'OUT_OF_MEMORY' | 'INTERNAL' | 'NONE_OPENED' | 'WRONG_FORMAT' | 'BAD_SPEC'
  | 'CORRUPT';

/** Every failure of the API. line, column (1-based field) and offset are 0 where they do not apply. */
export class CaptureError extends Error {
  readonly name: 'CaptureError' | 'AbortError';
  readonly code: CaptureErrorCode | string;
  readonly line: number;
  readonly column: number;
  readonly offset: number;
  /** The HTTP status, for code 'HTTP'. */
  readonly status?: number;
  /** For 'BAD_SPEC': the C++'s code (UNKNOWN_KIND, NO_ITEM, UNKNOWN_BODY, UNKNOWN_ITEM, BAD_SEQUENCE, BAD_CUTOFF, CUTOFF_TOO_HIGH, BAD_FRAME, BAD_METHOD, BAD_MAX_GAP, BAD_FORM, NO_RATE, BAD_SIZES, BAD_REQUEST). */
  readonly reason?: string;
  /** For 'BAD_SPEC': what the error names ({ name: 'nose' }, { value: 'fast' }, { nyquist: '150' }, ...). */
  readonly fields?: Record<string, string>;
  /** For 'BAD_SPEC': the SPEC it is about. */
  readonly spec?: string;
}

/** Parses bytes already in memory, in the calling thread. */
export function parseCapture(bytes: Uint8Array | ArrayBuffer, options?: ParseOptions): Promise<Capture>;

/**
 * Streams a File, a Blob or an http(s) URL through the parser in a module Worker (in the calling
 * thread where there is no Worker, as in Node) and resolves with the capture, its arrays
 * transferred from the Worker.
 */
export function openCapture(source: Blob | string | URL, options?: OpenOptions): Promise<Capture>;

// ---- A measurement: several exports of one capture (openCaptures, measurement.js) ----

/** One file of openCaptures: a File or an http(s) URL (named by itself), or a name with any source. */
export type MeasurementSource =
  | File
  | string
  | URL
  | { name: string; source: Blob | string | URL | ArrayBuffer | ArrayBufferView };

export interface MeasurementFile {
  /** The File's name, the URL's last path segment, or the name given. */
  name: string;
  /** null where the file did not open. */
  kind: Kind | null;
  /** Rows read (frames, or samples for analog and force files); 0 where the file did not open. */
  frames: number;
  /** Rows per second: FREQUENCY, else CHANNEL_FREQUENCIES when all channels share one; else null. */
  frequency: number | null;
  capture: Capture | null;
  /** Why the file did not open (its line and column for a parse error); null where it opened. */
  error: CaptureError | null;
  /** The name without directory, extension and QTM's suffix (_6D, _s_<skeleton>, _a, _f_<n>, _e). */
  baseName: string;
  /** TIME_STAMP's date and time as written ('' where absent or the file did not open). */
  timeStamp: string;
  /** Index into Measurement.groups (0: the measurement); -1 where the file did not open. */
  group: number;
  /** The first and last value of capture.time (s); null where there are none. */
  start: number | null;
  end: number | null;
  /** The index of the file in the list given (a C3D's parts share theirs). */
  input: number;
}

export interface MeasurementNotice {
  /** 'NOT_IN_MEASUREMENT': files of another base name and TIME_STAMP; 'FILE_FAILED': one file did not open. */
  code: 'NOT_IN_MEASUREMENT' | 'FILE_FAILED';
  files: string[];
  /** One sentence that names the files (a FILE_FAILED one ends with the file's error message). */
  message: string;
}

export interface SampleAt {
  /** Index into the file's arrays (capture.frame, capture.time, every value array). */
  index: number;
  /** capture.frame[index]: the file's own frame or SAMPLE number. */
  frame: number;
  /** capture.time[index]. */
  time: number;
  /** 'before' / 'after': the time is outside the file's first..last time and index is clamped to its end. */
  clamped: 'before' | 'after' | null;
}

export interface Measurement {
  /** The base name of the measurement (the first file of groups[0]). */
  name: string;
  timeStamp: string;
  /** One per file, in the order given. */
  files: MeasurementFile[];
  /**
   * File indices of the files that opened, grouped: same base name (ignoring case) or same
   * TIME_STAMP. groups[0] is the measurement (the largest group; a tie: the earliest file's).
   */
  groups: number[][];
  /** Earliest start and latest end over every file that opened (s). */
  span: { start: number | null; end: number | null };
  notices: MeasurementNotice[];
  /**
   * The sample of each file nearest a capture time t (s), in file order: a tie goes to the
   * earlier sample; outside a file's first..last time the index is clamped and `clamped` says
   * so; null for a file that did not open (and for every file when t is NaN).
   */
  samplesAt(t: number): (SampleAt | null)[];
  /** samplesAt(t)[file].index without allocating; -1 where samplesAt gives null. */
  sampleIndex(file: number, t: number): number;
}

export interface OpenCapturesOptions extends Omit<OpenOptions, 'onProgress'> {
  /** Progress of the file being read (files are read one after another). */
  onProgress?: (progress: Progress & { index: number; name: string }) => void;
}

/** The rejection of openCaptures when no file opened: code 'NONE_OPENED', one error per file. */
export interface MeasurementError extends CaptureError {
  readonly code: 'NONE_OPENED';
  readonly errors: { name: string; error: CaptureError }[];
}

/**
 * Opens the files of one QTM measurement with openCapture, one after another, and groups them.
 * Resolves when at least one opened; rejects with a MeasurementError when none did, with a
 * CaptureError 'CANCELLED' when options.signal aborts, with a TypeError for a file without a name.
 */
export function openCaptures(files: MeasurementSource[], options?: OpenCapturesOptions): Promise<Measurement>;

/** The measurement of one capture openCapture gave: a C3D's parts as its files ('trial.c3d', 'trial_f_1.c3d', ...). */
export function measurementOf(name: string, capture: Capture): Measurement;

/** One C3D part and the TSV export of the same name and kind ('trial_f_1.c3d' and 'trial_f_1.tsv'). */
export interface C3dPair {
  c3d: string;
  tsv: string;
  kind: Kind;
  /**
   * Where the two files differ, as text for people: what ('Frames', 'Samples', 'Rate', 'Time',
   * 'Event time', 'Event', 'Position unit', 'Moment unit', 'Coordinates') and each file's value.
   * Empty where they agree. Events are paired by name, else by side and meaning ('LHS' and
   * 'Left Foot Strike'); times and spans agree within half a sample.
   */
  rows: { what: string; c3d: string; tsv: string }[];
}

/** Where the C3D parts and the TSV exports among a measurement's files disagree (agreement.js). */
export function c3dAgreement(files: { name: string; capture: Capture | null }[]): C3dPair[];

/** A file's base name: 'walk_01_s_Walker.tsv' with kind 'skeleton' -> 'walk_01'. Any suffix where kind is null. */
export function baseName(name: string, kind?: Kind | null): string;

/** An item a SPEC names: its role in the kind ('body', 'a', 'b', 'item', 'p', 'q', 'r', 'channel'), its name, what it is. */
export interface SpecItem {
  role: string;
  name: string;
  /** 'plate': a force plate (grf, freemoment); 'channel': one of Capture.channels (an analog file's), which emg SPECs name. */
  type: 'body' | 'segment' | 'marker' | 'plate' | 'channel';
}

/** A part of a result: columns [first, first + count) share its unit. */
export interface DerivedPart {
  /** 'position', 'angles', 'velocity', 'speed', 'acceleration', 'angular velocity', 'distance', 'angle', 'filled' (the 0/1 flags). */
  name: string;
  /** Its title in a plot of its own, where a result has several parts ('Position', "Angles ZYX (the file's own)"); else ''. */
  title: string;
  /** 'mm', 'deg', 'mm/s', 'mm/s²', 'deg/s'; '' for the flags. */
  unit: string;
  first: number;
  count: number;
}

/** A derived series: the columns of one SPEC, as `sixdof derive` writes them, and what they are. */
export interface DerivedSeries {
  /** The SPEC as given (or as the C++ wrote it from its parts). */
  spec: string;
  /** The SPEC's kind: 'angles', 'relative', 'velocity', 'speed', 'acceleration', 'angvel', 'distance', 'angle3', 'filled'. */
  kind: string;
  /** The items it names, in role order. */
  items: SpecItem[];
  /** The index in items of the item it is about (its colour in the viewer); -1 for distance and angle3. */
  subject: number;
  /** What it is, for a person: "Drone velocity, unfiltered, mm/s". */
  label: string;
  /** The label without its units: "Drone velocity, unfiltered", "B in A, XYZ". */
  heading: string;
  /** Short: "Drone velocity", "B in A", "distance P to Q". */
  name: string;
  /** What a column's series is of beside other series: "Drone" for speed:Drone (its one column says "speed"), else name. */
  of: string;
  /** The angles' sequence ('' where it has none) and where it came from. */
  sequence: string;
  sequenceSource: '' | 'given' | 'file' | 'default' | 'none found';
  /** 'Left' or 'Right' where the result is of one side (a joint its segments' names place: "Right knee"), else ''. */
  context: '' | 'Left' | 'Right';
  parts: DerivedPart[];
  /** Column names, "<spec> <component>" ("velocity:Drone vx"), or the SPEC for one column. */
  columns: string[];
  /** Per column: its short name ('vx', 'X', 'speed'), part and unit. */
  columnInfo: { component: string; part: string; unit: string }[];
  /** One array per column, one value per frame, NaN where undefined. */
  values: Float64Array[];
  /** Full sentences: gimbal lock, degenerate matrices, stretches too short to filter. */
  warnings: string[];
}

/** A SPEC from its parts: its kind, item names in role order, options by name (sequence, cutoff, frame, method, max_gap). */
export interface SpecRequest {
  kind: string;
  items: string[];
  options?: Record<string, string | number>;
}

/** Options of deriveSeries and parseSpec. */
export interface DeriveOptions {
  /** Named in sentences: "which this file (walk.tsv) does not have". */
  fileName?: string;
}

/**
 * Evaluates a SPEC on a capture with the C++ analysis, in the calling thread; copies into the
 * wasm heap only the arrays the SPEC reads, and frees them after. SPECs:
 * angles:BODY[:SEQ], relative:A:B[:SEQ], velocity:ITEM[:HZ], speed:ITEM[:HZ],
 * acceleration:ITEM[:HZ], angvel:BODY[:global|local], distance:P:Q, angle3:P:Q:R,
 * filled:ITEM[:linear|cubic][:MAXGAP_S]
 * (SEQ: one of the 24 of SciPy's as_euler, "XYZ" intrinsic, "xyz" extrinsic; HZ: low-pass cutoff),
 * or the same as a SpecRequest. Rejects with a CaptureError 'BAD_SPEC' whose message names what
 * is wrong and what is valid (an unknown body or sequence, a cutoff at or above half the sampling
 * rate), with its reason and fields; 'LOAD' or 'OUT_OF_MEMORY'; with a TypeError when spec is
 * neither.
 */
export function deriveSeries(capture: Capture, spec: string | SpecRequest, options?: DeriveOptions): Promise<DerivedSeries>;
/**
 * Several SPECs at once: the results in the order given, each the one deriveSeries(capture, spec)
 * gives, to the bit. What they share is read and computed once: the time base, one copy of the
 * arrays SPECs of one item read (velocity and acceleration of a body), and a point's differences
 * for its velocity, speed and acceleration with one cutoff. Rejects as one SPEC does, for the
 * first SPEC that fails, with no result; with a TypeError when an entry is neither.
 */
export function deriveSeries(capture: Capture, specs: (string | SpecRequest)[], options?: DeriveOptions): Promise<DerivedSeries[]>;

/** What a SPEC names on a capture (only its names are read), without computing it; rejects as deriveSeries. */
export function parseSpec(capture: Capture, spec: string | SpecRequest, options?: DeriveOptions): Promise<{ spec: string; kind: string; items: SpecItem[] }>;

/** A kind of the C++'s table (cpp/include/sixdof/spec.h). */
export interface SpecKind {
  name: string;
  /** For a person: 'Velocity', 'Pose of B relative to A'. */
  text: string;
  /** accepts: a body or segment; a body or marker; a force plate (grf, freemoment); a channel (emg). */
  roles: { name: string; text: string; accepts: 'body' | 'point' | 'plate' | 'channel' }[];
  /**
   * In the order a SPEC writes them; implicit: the value written as nothing ('global'; '0' for a
   * cutoff); keyed: written NAME=VALUE (emg's options) rather than by place. 'choice': one of
   * `choices`; 'range': LO-HI (two numbers) or one of `choices`; 'number': 0 or more; 'text': any
   * text without ':' (emg's mvc=, the MVC trial's file).
   */
  options: {
    name: string;
    type: 'sequence' | 'cutoff' | 'frame' | 'method' | 'seconds' | 'wrap' | 'mass' | 'choice' | 'range' | 'number' | 'text';
    text: string;
    defaultText: string;
    choices: { value: string; text: string }[];
    implicit: string | null;
    keyed: boolean;
  }[];
  parts: { name: string; unit: string; bodiesOnly: boolean }[];
  /** The role the result is about, -1 for none. */
  subject: number;
}

/** The SPEC grammar, loaded once: its kinds; format() and parse() are synchronous and throw a CaptureError 'BAD_SPEC'. */
export interface SpecGrammar {
  readonly kinds: SpecKind[];
  kind(name: string): SpecKind | undefined;
  format(request: SpecRequest): string;
  parse(capture: Capture, spec: string, options?: DeriveOptions): { spec: string; kind: string; items: SpecItem[] };
}
export function specGrammar(): Promise<SpecGrammar>;

/** Statistics of one series over a range of frames (analysis::statistics in C++). */
export interface SeriesStatistics {
  /** Defined (finite) values in the range. */
  count: number;
  /** NaN where count is 0; sd is the sample SD (n - 1), 0 for one value. */
  min: number;
  max: number;
  range: number;
  mean: number;
  sd: number;
  rms: number;
  /** Seconds: the first frame where the minimum / maximum is reached; NaN without a time base. */
  timeOfMin: number;
  timeOfMax: number;
  /** count / frames in the range, 0..1. */
  trackedShare: number;
  /** The longest run of missing values, in frames, and in seconds from the last defined time before it to the first after (or the range's edge). */
  longestGap: number;
  longestGapSeconds: number;
}

/**
 * Statistics of each column over frames [begin, end) (default the whole series, clamped), in the
 * wasm module of the calling thread, which gets a copy of just that range. time may be null.
 * Rejects with a CaptureError 'LOAD' or 'OUT_OF_MEMORY'; with a TypeError for columns that are
 * not Float64Arrays of one length.
 */
export function seriesStatistics(
  columns: Float64Array | Float64Array[],
  time?: Float64Array | null,
  range?: { begin?: number; end?: number },
): Promise<SeriesStatistics[]>;

/** An event: the file's own EVENT lines, detected, or added by a user. */
export interface GaitEvent {
  /** As the file names it, or what detection calls it: 'Right Foot Strike', 'Left Foot Off', 'Foot Strike'. */
  name: string;
  context: 'Left' | 'Right' | 'General';
  /** A foot strike or a foot off (what the name says). */
  role: 'contact' | 'off' | 'other';
  /** Seconds, on the time base of the capture it came from. */
  time: number;
  /** The frame (or, for a force file, the sample) number of that capture. */
  frame: number;
  source: 'file' | 'detected' | 'user';
  /** Its capture's index in the list given to detectEvents. */
  file: number;
}

export interface ContactOptions {
  /** N above the plate's unloaded level (found from the data, as is a load's sign); default 20. */
  threshold?: number;
  /** s; shorter loads are noise; default 0.05. */
  minContact?: number;
  /** s; shorter unloaded spells do not end a contact; default 0.05. */
  minFlight?: number;
  /** N of load a contact reaches at its peak; default 100. */
  minPeak?: number;
}

/** The markers marker-based detection uses; any not given is guessed from the names. */
export interface GaitMarkerNames {
  leftHeel?: string;
  rightHeel?: string;
  leftToe?: string;
  rightToe?: string;
  /** Their mean is the pelvis; default: every marker whose name says pelvis (SACR, LASI, R_psis, WaistLBack), else every marker. */
  pelvis?: string[];
}

export interface EventOptions extends ContactOptions {
  /** 'plates' (default), 'markers' (Zeni et al. 2008), or 'auto': the plates where they give a contact, else the markers. */
  from?: 'plates' | 'markers' | 'auto';
  markers?: GaitMarkerNames;
}

/** The horizontal direction of progression marker-based detection found. */
export interface Progression {
  /** A unit vector in the lab's horizontal plane (Z is up). */
  x: number;
  y: number;
  /** The lab axis nearest it: '+X', '-X', '+Y', '-Y'. */
  name: string;
  /** The pelvis stays put: the direction is the axis the heels move along, forward in swing. */
  treadmill: boolean;
  /** Its capture's index in the list given to detectEvents. */
  file: number;
}

/**
 * Foot contacts in time order, as `sixdof events` finds them: from every force plate of
 * `captures` (one capture or a measurement's files; a strike and an off per contact, the side
 * from the foot markers of the first capture with markers nearest the centre of pressure at mid
 * contact, else the plate's name, else General), or with `from: 'markers'` from every capture's
 * heel, toe and pelvis markers (heel strike where the heel is most forward about the pelvis
 * along the direction of progression, toe off where the toe is most backward); a sentence per
 * plate or capture that gives none, or per marker named and not in the file. `progression` is
 * the first marker-detected capture's, else null.
 */
export function detectEvents(
  captures: Capture | Capture[],
  options?: EventOptions,
): Promise<{ events: GaitEvent[]; warnings: string[]; progression: Progression | null }>;

export interface CrossingOptions {
  /** The value crossed; default 0. */
  value?: number;
  /** Give the crossings upwards (default true) and downwards (default true). */
  rising?: boolean;
  falling?: boolean;
  /** s; shorter stretches above are noise; default 0.05. */
  minContact?: number;
  /** s; shorter spells below do not end a stretch; default 0.05. */
  minFlight?: number;
  /** The events' names: risingName (default `name`, else 'Rising'), fallingName (default `${name} end`, else 'Falling'). */
  name?: string;
  risingName?: string;
  fallingName?: string;
  /** The frame number of each sample; default the sample number from 1. */
  frame?: Int32Array;
}

/**
 * Where `values` (on `time`, s) goes above `value` and back to or below it, with the minimum
 * durations of plate contacts; no crossing at the first sample or at a gap's (NaN) edges. Each
 * event's context is what its name says; `error` says why there is none.
 */
export function detectCrossings(
  values: Float64Array,
  time: Float64Array,
  options?: CrossingOptions,
): Promise<{ events: Omit<GaitEvent, 'file'>[]; error: string | null }>;

export interface PlateContactOptions extends ContactOptions {
  /** The quiet window [from, to) s whose mean zeroes each force and moment channel; default: found (the longest stretch within the threshold of the level the plate sits at most, less a tenth at each end). */
  baseline?: [number, number];
  /** kg: figures in body weights too (mass × 9.80665 N). */
  mass?: number;
  /** A quiet-standing range [from, to) s: the body weight is the sum of the plates' mean vertical loads there. */
  standing?: [number, number];
}

/** One contact's figures: the vertical load is the baseline-corrected Force_Z, positive under a foot. */
export interface ContactFigures {
  /** Samples [on, off) above the threshold. */
  on: number;
  off: number;
  /** s: the first sample above, the first back below (the last sample if none). */
  start: number;
  end: number;
  duration: number;
  /** N, and in body weights (NaN without one). */
  peak: number;
  peakBW: number;
  /** s from start. */
  timeToPeak: number;
  /** N·s: trapezoid of the load from start to end. */
  impulse: number;
  /** N: the first local maximum over 10 ms either side reaching a quarter of the peak; the peak where none comes before it. */
  firstPeak: number;
  firstPeakTime: number;
  /** N/s between 20 % and 80 % of the first peak: average (0.6 firstPeak / (t80 - t20), crossings interpolated) and the steepest between samples; NaN where the rise is not sampled. */
  loadingRate: number;
  loadingRateMax: number;
  /** The same in body weights per second (NaN without one). */
  loadingRateBW: number;
  loadingRateMaxBW: number;
}

export interface PlateContacts {
  /** Its capture's index in the list given to plateContacts. */
  file: number;
  name: string;
  /** Each channel's mean over the window (NaN where the file has no such column); null where none could be taken. */
  baseline: { force: [number, number, number]; moment: [number, number, number]; from: number; to: number; found: boolean } | null;
  /** +1 where a load reads above the baseline (local axes, z down), -1 where below (lab axes, z up). */
  sign: 1 | -1;
  /** N: the greatest vertical load anywhere. */
  highest: number;
  contacts: ContactFigures[];
  warnings: string[];
  /** A sentence where no contact was found: no Force_Z, a threshold above every load (naming the highest), ... */
  error: string | null;
  /** Tz (N·m), the plate's free moment on the foot about the upward vertical at the COP (anticlockwise seen from above positive), per sample, NaN where not loaded; `origin` (mm, in the columns' axes) the point the file's moments are taken about, fitted from the file; `error` names the columns it lacks. */
  freeMoment: { values: Float64Array | null; origin: [number, number, number]; residual: number; warnings: string[]; error: string | null };
}

/**
 * The force plates' analysis, as `sixdof contacts` gives it: per plate of `captures` (one
 * capture or a measurement's files) its baseline, contacts and their figures, and its free
 * moment; and the resultant of all the plates (the reaction on the subject, baseline-corrected,
 * in the lab: force N, COP mm weighted by the loaded plates' vertical loads, NaN where none is
 * loaded), which needs them on one time base (else `resultant.error`).
 */
export function plateContacts(
  captures: Capture | Capture[],
  options?: PlateContactOptions,
): Promise<{
  /** N: from mass or standing; null without. */
  weight: number | null;
  weightError: string | null;
  plates: PlateContacts[];
  resultant: { error: string | null; force: [Float64Array, Float64Array, Float64Array] | null; cop: [Float64Array, Float64Array] | null };
}>;

/** emgOnsets' options: the threshold is the baseline's mean + k SD. */
export interface EmgOnsetOptions {
  /** SDs above the baseline's mean (sample SD); default 3. */
  k?: number;
  /** Seconds above the threshold, at least; default 0.025. */
  minTime?: number;
  /** The baseline window in s: [from, to] where both are given; else the quietest `baseline` s (default 0.5). */
  from?: number;
  to?: number;
  baseline?: number;
  /** The events' names: '<name> onset', '<name> offset'; default 'EMG'. */
  name?: string;
  /** The frame number of each sample; default the sample number from 1. */
  frame?: Int32Array;
}

/**
 * Onsets and offsets of an EMG envelope (an `emg:CHANNEL` SPEC's column, on `time` s): where it
 * rises above the baseline's mean + k SD for at least minTime s; an onset at the first sample
 * above, an offset at the first back at or below; `error` says why there is none.
 */
export function emgOnsets(
  envelope: Float64Array,
  time: Float64Array,
  options?: EmgOnsetOptions,
): Promise<{
  events: Omit<GaitEvent, 'file'>[];
  threshold: number;
  baselineMean: number;
  baselineSd: number;
  /** The baseline used, s (the first and last sample's time). */
  baselineFrom: number;
  baselineTo: number;
  error: string | null;
}>;

/**
 * The Welch power spectral density of values [begin, end) at `rate` Hz, as scipy.signal.welch
 * with its defaults (Hann window, nperseg 256 or the range's length if shorter, half overlap,
 * each segment's mean removed, one-sided density), with its mean frequency (sum f P / sum P) and
 * median frequency (the first f where the running sum of P reaches half). `error` (and empty
 * arrays) for fewer than 2 samples or a gap (NaN) in the range.
 */
export function welchSpectrum(
  values: Float64Array,
  options: { rate: number; begin?: number; end?: number; nperseg?: number },
): Promise<{
  /** Hz, 0 to rate / 2 in steps of rate / nperseg. */
  frequency: Float64Array;
  /** The series' unit squared per Hz. */
  power: Float64Array;
  meanFrequency: number;
  medianFrequency: number;
  nperseg: number;
  segments: number;
  warnings: string[];
  error: string | null;
}>;

/**
 * Segments from markers: each definition `NAME=ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO` (points are
 * markers or their mean, `A+B`; the first axis exact, the second made perpendicular, the third
 * completing a right-handed frame) built over the capture's frames, as bodies to append to
 * `capture.bodies` (then `joint:PROXIMAL:DISTAL` and every body SPEC take them). `errors`: a
 * sentence per definition that gave no body; `warnings`: frames whose axes lie along one line.
 * Or a cluster fitted by least squares, `NAME=fit:A,B,C[,...][;ORIGIN;AXIS:FROM>TO;AXIS:FROM>TO]`
 * (three markers present give a pose; `residual` its RMS fit error, mm).
 */
export function segmentsFromMarkers(
  capture: Capture,
  definitions: string | string[],
): Promise<{
  bodies: (Body & {
    definition: string;
    /** A cluster fit (its residual is the fit's). */
    fitted: boolean;
    /** The first axis' FROM and TO points, mm in the segment's frame (the bone drawn); null with no axes. */
    bone: { from: [number, number, number]; to: [number, number, number] } | null;
  })[];
  /** Points fixed in a segment (NAME=SEGMENT@X,Y,Z, mm in its frame): virtual markers, e.g. a hip joint centre. */
  points: (Marker & { definition: string })[];
  errors: string[];
  warnings: string[];
}>;

/**
 * SPECs (`joint:RThigh:RShank`, ...) on the capture with the segments of `definitions`, built and
 * derived in one wasm job: the bodies are never copied out and back in, as segmentsFromMarkers
 * then deriveSeries copies them. Each result as deriveSeries' (its spec, names, columns and
 * values); `errors`/`warnings` as segmentsFromMarkers'. Throws a CaptureError 'BAD_SPEC' for a
 * SPEC that does not derive.
 */
export function deriveWithSegments(
  capture: Capture,
  definitions: string | string[],
  specs: string | string[],
): Promise<{
  results: { spec: string; name: string; heading: string; context: string; warnings: string[]; columns: string[]; columnInfo: { component: string; part: string; unit: string }[]; values: Float64Array[] }[];
  errors: string[];
  warnings: string[];
}>;

/**
 * The lower body's definitions from the capture's marker names (pelvis, hip joint centres by
 * Harrington et al. 2007 or, with `hip: 'bell'`, Bell et al. 1990, unless the file has its own;
 * thighs, shanks, feet; ISB axes), for segmentsFromMarkers; `missing`: per segment left out, the
 * markers looked for; `hipMethod`: the regression used, or "the file's own".
 */
export function lowerBodyTemplate(
  capture: Capture,
  options?: { hip?: 'harrington' | 'bell' },
): Promise<{ definitions: string[]; missing: string[]; pelvisWidth: number; pelvisDepth: number; hipMethod: string }>;

/** What an event's name says, as the file's EVENT lines are read (CaptureEvent's context and role). */
export function eventMeaning(name: string): Promise<{ role: 'contact' | 'off' | 'other'; context: 'Left' | 'Right' | 'General' }>;

export interface GaitCycle {
  start: number;
  end: number;
  /** The middle event's time (a foot off), or null. */
  middle: number | null;
  context: 'Left' | 'Right' | 'General';
}

/**
 * Cycles from each event named `by` to the next of that name and side, as `sixdof cycles`
 * finds them; error says why there is none (no event of that name, or one only).
 */
export function findCycles(
  events: { name: string; time: number; context?: string }[],
  by: string,
  options?: { middle?: string },
): Promise<{ cycles: GaitCycle[]; error: string | null }>;

/**
 * A series over 0-100 % of each cycle at `points` points (default 101), linear in time (NaN
 * where a gap lies between the samples either side), with the mean and sample SD of the cycles
 * at each point and how many cycles are defined there. A list of series on one time base gives
 * a list of results (the time base copied in once).
 */
export interface NormalisedCycles {
  curves: Float64Array[];
  mean: Float64Array;
  sd: Float64Array;
  count: Uint32Array;
  /** Per cycle: the least and greatest finite sample inside it, and where each first occurs (% of the cycle). */
  min: Float64Array;
  max: Float64Array;
  minAt: Float64Array;
  maxAt: Float64Array;
}
export function normaliseCycles(
  values: Float64Array[],
  time: Float64Array,
  cycles: { start: number; end: number }[],
  options?: { points?: number },
): Promise<NormalisedCycles[]>;
export function normaliseCycles(
  values: Float64Array,
  time: Float64Array,
  cycles: { start: number; end: number }[],
  options?: { points?: number },
): Promise<NormalisedCycles>;
