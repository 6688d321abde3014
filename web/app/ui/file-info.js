// The top bar's file name and one-line description, and the page title, for the open capture.
import { $ } from '../dom.js';
import { plural } from '../format.js';

export function describe(model) {
  const c = model.capture;
  const parts = [c.kind];
  if (c.bodies?.length) parts.push(plural(c.bodies.length, 'body', 'bodies'));
  if (c.markers?.length) parts.push(plural(c.markers.length, 'marker'));
  if (c.segments?.length) parts.push(plural(c.segments.length, 'segment'));
  if (c.channels?.length) parts.push(plural(c.channels.length, 'channel'));
  if (Number.isFinite(model.frequency)) parts.push(`${model.frequency} Hz`);
  parts.push(plural(model.frames, 'frame'));
  parts.push(`${model.duration.toFixed(1)} s`);
  return parts.join(' · ');
}

export function createFileInfo({ store }) {
  const name = $('#file-name');
  const meta = $('#file-meta');
  store.on('capture', (model) => {
    name.textContent = model.source.name;
    name.title = model.source.name;
    meta.textContent = describe(model);
    document.title = `${model.source.name} — Sixdof Viewer`;
  });
}
