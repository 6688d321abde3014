// The help dialog: what people do with the viewer and where it is (TASKS), then the keys and
// gestures, a table built from the keyboard's own lists; toggle() opens or closes it (the ? key
// and the ? button).
import { el } from '../dom.js';
import { GESTURES, SHORTCUTS } from './keyboard.js';

// [task, where it is and how]: the names are the page's own buttons and tabs.
export const TASKS = [
  ['Plot any series', 'Channels: tick items or their Position, Angles, Residual chips; New plot… puts any series of any items in one plot. Click a body or marker in the 3D view to plot it.'],
  ['Derived series', 'Channels: Add a derived series: velocity, speed, acceleration, angular velocity, angles in another order, a relative pose, a distance, a three-point angle, a gap-filled position. A body\'s angles plot has its Euler order in its header.'],
  ['Statistics over a range', 'Drag across a plot to select a time range (Loop plays it); Info lists min, max, mean, SD, RMS, the times of min and max and the gaps of the plots shown over it. Double-click a plot for the whole capture again.'],
  ['Compare two trials', 'Compare… beside Open file, or drop the second file with Alt or Shift held: ghosts in 3D, dashed lines in the plots; the bar aligns them by start, an event, a cycle or an offset, and Info gives the differences.'],
  ['Export', 'Export: the range as CSV, the plots or the 3D view as PNG, or a video of the 3D view over the range.'],
  ['Events', 'The flag beside the timeline (E) adds an event at the playhead; click a mark to rename it, set its side or delete it, drag it to move it; Ctrl+Z undoes. The force plates\' foot contacts wait, drawn lighter, for Accept. Info lists every event; Export: CSV · events.'],
  ['Force plates', 'Open the force files with the 3D file (drop or choose them together): the plates are drawn with the ground reaction at the centre of pressure; Channels: Force plates plots force, moment and centre of pressure.'],
  ['Meshes', 'Channels: Mesh… on a body\'s row, or drop a glTF/GLB, OBJ or STL file on the row: it is drawn at the body\'s pose.'],
  ['View from a body', 'Frame in the 3D toolbar, or click a body and Use as reference frame: the rest moves relative to it.'],
  ['Present', 'Present (P): fullscreen and large type; Show picks the 3D view, the 3D view with the plots, or one plot. ◐ switches to the light theme.'],
  ['Share', 'Copy link: a link to this view (time, range, camera, plots, comparison).'],
];

function row(head, text) {
  const tr = el('tr');
  tr.append(head, el('td', null, text));
  return tr;
}

// dialog: the <dialog>; tasks, table: its two tables (TASKS; the keys and gestures).
export function createHelp({ dialog, tasks, table, button, close }) {
  for (const [task, how] of TASKS) tasks.append(row(el('th', null, task), how));
  for (const [keys, what] of [...SHORTCUTS, ...GESTURES]) {
    const k = el('th');
    for (const key of keys.split(' ')) k.append(el(SHORTCUTS.some(([s]) => s === keys) ? 'kbd' : 'span', null, key), ' ');
    table.append(row(k, what));
  }
  const toggle = () => (dialog.open ? dialog.close() : dialog.showModal());
  button.addEventListener('click', toggle);
  close.addEventListener('click', () => dialog.close());
  dialog.addEventListener('click', (e) => {
    if (e.target === dialog) dialog.close(); // a click on the backdrop
  });
  return { toggle };
}
