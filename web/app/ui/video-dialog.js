// The video export dialog (#video-dialog in index.html): size, frame rate and format for the
// range (or the whole capture), then a progress bar with Cancel while ui/video.js encodes; the
// finished file is handed to save(blob, ext). Closing the dialog cancels a running export.
// The encoder and muxer (ui/video.js, mediabunny) load when the dialog first opens.

// Whether this browser can encode frames itself (else export.js records the canvas in real time).
export const canEncodeFrames = () => typeof VideoEncoder === 'function' && typeof VideoFrame === 'function';

let loading = null;
const loadVideo = () => (loading ??= import('./video.js'));

const even = (n) => Math.max(2, 2 * Math.floor(n / 2)); // H.264 and VP9 want even sizes

// dialog: the <dialog>; title(): the file's name for the caption; save(blob, ext): the download.
// One closure: the controls, the loaded encoder and the running job are shared by describe(),
// fillFormats(), run() and the listeners; the encoding itself is in ui/video.js.
export function createVideoDialog({ dialog, store, playhead, scene, title, save }) {
  const $ = (sel) => dialog.querySelector(sel);
  const form = $('form');
  const size = $('[name=size]');
  const fps = $('[name=fps]');
  const format = $('[name=format]');
  const what = $('.video-what');
  const bar = $('progress');
  const status = $('.video-status');
  const start = $('.video-start');
  const cancel = $('.video-cancel');
  let job = null; // { controller } while encoding
  let video = null; // ui/video.js once loaded

  const viewSize = () => [even(scene.canvas.clientWidth), even(scene.canvas.clientHeight)];
  const chosenSize = () => (size.value === 'view' ? viewSize() : size.value.split('x').map(Number));

  function describe() {
    const [t0, t1] = playhead.bounds();
    const n = video.frameCount(t1 - t0, Number(fps.value));
    const [w, h] = chosenSize();
    const range = playhead.range ? 'The range' : 'The whole capture';
    what.textContent = `${range} ${t0.toFixed(2)}–${t1.toFixed(2)} s: ${(t1 - t0).toFixed(2)} s of video, ${n} frames of ${w} × ${h}.`;
  }

  async function fillFormats() {
    const [w, h] = chosenSize();
    const ok = await video.encodableFormats(w, h);
    const was = format.value;
    format.replaceChildren(
      ...ok.map((k) => {
        const o = document.createElement('option');
        o.value = k;
        o.textContent = video.VIDEO_FORMATS[k].label;
        return o;
      }),
    );
    if (ok.includes(was)) format.value = was;
    start.disabled = !ok.length;
    if (!ok.length) status.textContent = `This browser encodes neither VP9 nor H.264 at ${w} × ${h}.`;
  }

  function setRunning(on) {
    for (const c of [size, fps, format, start]) c.disabled = on;
    bar.hidden = !on;
    cancel.textContent = on ? 'Stop' : 'Close';
  }

  async function run() {
    const [t0, t1] = playhead.bounds();
    const [width, height] = chosenSize();
    const controller = new AbortController();
    job = { controller };
    setRunning(true);
    bar.value = 0;
    status.textContent = 'Preparing…';
    const key = format.value;
    const shown = playhead.time;
    const wasPlaying = playhead.playing;
    playhead.pause();
    try {
      const blob = await video.encodeVideo(scene, store.model.capture.time, {
        t0,
        t1,
        width,
        height,
        fps: Number(fps.value),
        format: key,
        title: title(),
        signal: controller.signal,
        onProgress(done, total) {
          bar.value = done / total;
          status.textContent = `Frame ${done} of ${total}`;
        },
      });
      status.textContent = `Done: ${(blob.size / 1e6).toFixed(1)} MB.`;
      save(blob, video.VIDEO_FORMATS[key].ext);
    } catch (err) {
      status.textContent = err?.name === 'AbortError' ? 'Stopped: no file was made.' : `Failed: ${err?.message ?? err}`;
    } finally {
      job = null;
      setRunning(false);
      playhead.seek(shown);
      if (wasPlaying) playhead.play();
    }
  }

  size.addEventListener('change', () => {
    describe();
    fillFormats();
  });
  fps.addEventListener('change', describe);
  form.addEventListener('submit', (e) => {
    e.preventDefault();
    if (!job && store.model) run();
  });
  cancel.addEventListener('click', () => (job ? job.controller.abort() : dialog.close()));
  dialog.addEventListener('close', () => job?.controller.abort());

  return {
    async open() {
      if (!scene.available) throw new Error('The video needs the 3D view, which needs WebGL2.');
      video ??= await loadVideo();
      const [vw, vh] = viewSize();
      size.querySelector('[value=view]').textContent = `View size, ${vw} × ${vh}`;
      status.textContent = '';
      setRunning(false);
      describe();
      dialog.showModal();
      return fillFormats();
    },
    get running() {
      return !!job;
    },
  };
}
