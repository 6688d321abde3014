// Video of the 3D view at capture time: output frame k shows the capture at t0 + k/fps, drawn by
// scene.videoFrames with the time and the names burned in, encoded by WebCodecs (VideoEncoder,
// through mediabunny's CanvasSource) and muxed by mediabunny. WebM/VP9, or MP4/H.264 where the
// browser encodes it. A range of d seconds gives a video of d seconds, however slow the drawing.
import { BufferTarget, CanvasSource, Mp4OutputFormat, Output, QUALITY_HIGH, WebMOutputFormat, canEncodeVideo } from 'mediabunny';
import { LABEL_MAX_EM, LABEL_MAX_SHARE, placeLabel } from '../scene/labels.js';
import { nearestSample } from '../../lib/nearest.js';

export const VIDEO_FORMATS = {
  webm: { label: 'WebM · VP9', codec: 'vp9', ext: 'webm', mime: 'video/webm', container: () => new WebMOutputFormat() },
  mp4: { label: 'MP4 · H.264', codec: 'avc', ext: 'mp4', mime: 'video/mp4', container: () => new Mp4OutputFormat({ fastStart: 'in-memory' }) },
};

const FONT = 'system-ui, -apple-system, "Segoe UI", Roboto, sans-serif';
const MONO = 'ui-monospace, "DejaVu Sans Mono", Menlo, Consolas, monospace';
const BASE_HEIGHT = 720; // names and time at their on-screen size in a 720-line video, larger above

// The formats this browser encodes at width x height, in VIDEO_FORMATS order.
export async function encodableFormats(width, height) {
  const out = [];
  for (const [key, f] of Object.entries(VIDEO_FORMATS)) {
    if (await canEncodeVideo(f.codec, { width, height, bitrate: QUALITY_HIGH }).catch(() => false)) out.push(key);
  }
  return out;
}

// Frames in `seconds` at `fps`: at least one.
export const frameCount = (seconds, fps) => Math.max(1, Math.round(seconds * fps));

const abortError = () => new DOMException('The video export was cancelled.', 'AbortError');
const nextTask = () => (globalThis.scheduler?.yield ? globalThis.scheduler.yield() : new Promise((ok) => setTimeout(ok, 0)));

// `text`, or its longest start that fits in `max` px with an ellipsis after it, as the view's CSS
// cuts a long name (text-overflow: ellipsis).
export function fitText(g, text, max) {
  if (g.measureText(text).width <= max) return text;
  const chars = Array.from(text); // code points: never half an emoji
  let lo = 0, hi = chars.length; // the longest start that fits is lo of them
  while (lo < hi) {
    const mid = (lo + hi + 1) >> 1;
    if (g.measureText(`${chars.slice(0, mid).join('')}…`).width <= max) lo = mid;
    else hi = mid - 1;
  }
  return `${chars.slice(0, lo).join('')}…`;
}

// One name at its label's place: a body in a pill of its colour, others as shadowed text.
// placed: boxes of the names drawn so far (scene/labels.js's placeLabel decides which name shows, and where).
function drawName(g, n, s, placed, keepOff = []) {
  const size = n.fontSize * s;
  g.font = `${n.fontWeight} ${size.toFixed(1)}px ${FONT}`;
  const pill = n.kind === 'body';
  const text = fitText(g, n.text, Math.min(LABEL_MAX_EM * size, LABEL_MAX_SHARE * g.canvas.width) - (pill ? 24 * s : 0));
  const tw = g.measureText(text).width;
  const bw = pill ? tw + 24 * s : tw;
  const bh = pill ? size * 1.3 + 10 * s : size * 1.3;
  const left = n.x + n.dx * s + n.anchor[0] * bw;
  const top = placeLabel(n, left, n.y + n.dy * s + n.anchor[1] * bh, bw, bh, g.canvas.width, g.canvas.height, placed, n.background ? keepOff : []);
  if (top === null) return;
  g.textBaseline = 'middle';
  if (pill) {
    g.beginPath();
    g.roundRect(left, top, bw, bh, bh / 2);
    g.fillStyle = 'rgba(11, 15, 20, 0.82)';
    g.fill();
    g.setLineDash(n.stale ? [5 * s, 4 * s] : []);
    g.lineWidth = 2 * s;
    g.strokeStyle = n.border;
    g.stroke();
    g.setLineDash([]);
    g.fillStyle = n.color;
    g.fillText(text, left + 12 * s, top + bh / 2);
    return;
  }
  g.shadowColor = 'rgba(0, 0, 0, 0.95)';
  g.shadowBlur = 4 * s;
  g.fillStyle = n.color;
  g.fillText(text, left, top + bh / 2);
  g.shadowBlur = 0;
  g.shadowColor = 'transparent';
}

// The time at the bottom left and the file's name at the top left, on dark plates.
function drawCaptions(g, { height, s, time, title }) {
  const plate = (text, font, x, y, color) => {
    g.font = font;
    const w = g.measureText(text).width;
    const h = Number.parseFloat(font.match(/([\d.]+)px/)[1]) * 1.5;
    g.fillStyle = 'rgba(11, 15, 20, 0.75)';
    g.beginPath();
    g.roundRect(x, y, w + 20 * s, h, 6 * s);
    g.fill();
    g.fillStyle = color;
    g.textBaseline = 'middle';
    g.fillText(text, x + 10 * s, y + h / 2);
  };
  const m = 14 * s;
  plate(`t = ${time.toFixed(3)} s`, `600 ${(20 * s).toFixed(1)}px ${MONO}`, m, height - m - 30 * s, '#eef3f8');
  if (title) plate(title, `600 ${(15 * s).toFixed(1)}px ${FONT}`, m, m, '#a3b3c4');
}

// Encodes frames t0 + k/fps (k < frameCount(t1 - t0, fps)) of the capture `times` at width x
// height into a Blob of `format` (a VIDEO_FORMATS key). onProgress(done, total) after each frame;
// an aborted `signal` stops it (AbortError) and leaves nothing behind.
export async function encodeVideo(scene, times, { t0, t1, width, height, fps, format = 'webm', title = '', onProgress, signal }) {
  const f = VIDEO_FORMATS[format];
  if (!f) throw new Error(`Unknown video format ${format}.`);
  if (typeof VideoEncoder !== 'function') throw new Error('This browser cannot encode video frames (no WebCodecs).');
  const frames = scene.videoFrames(width, height);
  const out = document.createElement('canvas');
  out.width = width;
  out.height = height;
  const g = out.getContext('2d');
  const output = new Output({ format: f.container(), target: new BufferTarget() });
  const source = new CanvasSource(out, { codec: f.codec, bitrate: QUALITY_HIGH, keyFrameInterval: 2, latencyMode: 'realtime' });
  output.addVideoTrack(source, { frameRate: fps });
  const total = frameCount(t1 - t0, fps);
  const s = Math.max(1, height / BASE_HEIGHT);
  let started = false;
  try {
    await output.start();
    started = true;
    frames.begin(out); // the view shows each frame as it is encoded
    for (let k = 0; k < total; k++) {
      if (signal?.aborted) throw abortError();
      const i = nearestSample(times, t0 + k / fps); // the frame whose time is nearest
      const names = frames.draw(i);
      g.drawImage(frames.canvas, 0, 0, width, height);
      const placed = [];
      for (const n of names) if (!n.background) drawName(g, n, s, placed);
      for (const n of names) if (n.background) drawName(g, n, s, placed, names.keepOff);
      drawCaptions(g, { height, s, time: times[i], title });
      await source.add(k / fps, 1 / fps);
      onProgress?.(k + 1, total);
      await nextTask(); // let the page paint the progress and hear Cancel
    }
    frames.end();
    if (signal?.aborted) throw abortError();
    await output.finalize();
  } catch (err) {
    frames.end();
    if (started) await output.cancel().catch(() => {});
    throw err;
  }
  return new Blob([output.target.buffer], { type: f.mime });
}
