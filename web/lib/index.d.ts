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
  /** The words of marker Type columns ("Measured", "Gap-filled", ...). */
  typeNames: string[];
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
  | 'TOO_MANY_COLUMNS' | 'CANCELLED' | 'BAD_URL' | 'HTTP' | 'NETWORK' | 'TOO_LARGE' | 'READ'
  | 'LOAD' | 'WORKER' | 'OUT_OF_MEMORY' | 'INTERNAL';

/** Every failure of the API. line, column (1-based field) and offset are 0 where they do not apply. */
export class CaptureError extends Error {
  readonly name: 'CaptureError' | 'AbortError';
  readonly code: CaptureErrorCode | string;
  readonly line: number;
  readonly column: number;
  readonly offset: number;
  /** The HTTP status, for code 'HTTP'. */
  readonly status?: number;
}

/** Parses bytes already in memory, in the calling thread. */
export function parseCapture(bytes: Uint8Array | ArrayBuffer, options?: ParseOptions): Promise<Capture>;

/**
 * Streams a File, a Blob or an http(s) URL through the parser in a module Worker (in the calling
 * thread where there is no Worker, as in Node) and resolves with the capture, its arrays
 * transferred from the Worker.
 */
export function openCapture(source: Blob | string | URL, options?: OpenOptions): Promise<Capture>;
