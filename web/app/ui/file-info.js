// The top bar's file name and one-line description, and the page title, for the open capture
// (a measurement: its base name, its number of files and items, its time base's rate).
import { $, el } from '../dom.js';
import { plural } from '../format.js';

// The description's parts ('6D', '2 bodies', '300 Hz', ...).
export function describeParts(model) {
  const c = model.capture;
  const set = model.files.length > 1; // a measurement: its kinds are in the Info tab
  const parts = set ? [plural(model.files.length, 'file')] : [c.kind];
  const count = (key) => model.files.reduce((n, f) => n + (f.capture[key]?.length ?? 0), 0);
  if (count('bodies')) parts.push(plural(count('bodies'), 'body', 'bodies'));
  if (count('markers')) parts.push(plural(count('markers'), 'marker'));
  if (count('segments')) parts.push(plural(count('segments'), 'segment'));
  if (count('channels')) parts.push(plural(count('channels'), 'channel'));
  if (Number.isFinite(model.frequency)) parts.push(`${model.frequency} Hz`);
  if (!set) parts.push(plural(model.frames, 'frame'));
  parts.push(`${model.duration.toFixed(1)} s`);
  return parts;
}

export const describe = (model) => describeParts(model).join(' · ');

export function createFileInfo({ store }) {
  const name = $('#file-name');
  const meta = $('#file-meta');
  store.on('capture', (model) => {
    name.textContent = model.source.name;
    name.title = model.source.name;
    // A part each, kept whole: a bar with no room wraps the line between parts, never inside one.
    meta.replaceChildren(...describeParts(model).flatMap((p, k) => [...(k ? [' · '] : []), el('span', 'meta-part', p)]));
    document.title = `${model.source.name} — Sixdof Viewer`;
  });
}
