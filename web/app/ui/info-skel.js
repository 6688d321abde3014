// The Info tab's sections of skeleton segments (parent from the naming, tracking) and force plates
// (model, size, coordinates, the share of samples loaded, those drawn with an arrow, and the
// unloaded level it counts from: state/plate-load.js), as { title, headers, rows } for info.js's table.
import { skeletonParents } from '../scene/skeleton.js';
import { LOAD_THRESHOLD_N, plateLoad } from '../state/plate-load.js';
import { el } from '../dom.js';
import { fixed } from '../format.js';

// The Loaded cell: the share as a bar, and under it the level it counts from (a phone has no
// room for a column of its own).
function loaded(c, fp, bar) {
  const load = plateLoad(c, fp);
  const cell = el('span', 'plate-loaded');
  cell.append(bar(load.share), el('span', 'plate-unloaded', `unloaded ${fixed(load.unloaded, 1, '\u00a0N')}`));
  return cell;
}

const COORDINATES = { local: 'plate (local)', lab: 'lab', unknown: 'not said (drawn as local)' };

// m: the model; bar(pct): info.js's tracking bar. Each item is read from its own file's capture (of
// a measurement, the skeleton and force files are not the time base's).
export function kindSections(m, bar) {
  const out = [];
  const captureOf = (item) => m.files?.[item.file]?.capture ?? m.capture;
  const segments = m.items.filter((i) => i.type === 'segment');
  for (const file of new Set(segments.map((s) => s.file))) { // a section a skeleton (a file each)
    const own = segments.filter((s) => s.file === file);
    const c = captureOf(own[0]);
    const parents = skeletonParents(c.segments.map((s) => s.name), c.skeletonName);
    const name = (k) => (k >= 0 ? c.segments[k].name : '—');
    out.push({
      title: c.skeletonName ? `Skeleton ${c.skeletonName}` : 'Skeleton segments',
      headers: ['Segment', 'Parent', 'Tracked'],
      rows: own.map((s) => [s.label, name(parents[s.index]), bar(s.trackedPct)]),
    });
  }
  const plates = m.items.filter((i) => i.type === 'plate');
  if (plates.length) {
    out.push({
      title: 'Force plates',
      headers: ['Plate', 'Model', 'Size', 'Data in', `Loaded (+${LOAD_THRESHOLD_N}\u00a0N)`],
      rows: plates.map((p) => {
        const c = captureOf(p);
        const fp = c.forcePlates[p.index];
        const model = [fp.type, fp.model].filter(Boolean).join(' ') || '—';
        const size = Number.isFinite(fp.length) && Number.isFinite(fp.width) ? el('span', 'whole', `${fixed(fp.length, 0)} × ${fixed(fp.width, 0)} mm`) : '—';
        return [p.label, model, size, COORDINATES[fp.coordinates] ?? fp.coordinates, loaded(c, fp, bar)];
      }),
    });
  }
  return out;
}
