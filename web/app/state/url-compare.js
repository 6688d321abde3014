// The comparison's part of a share link (state/url.js): what is compared and how it is aligned.
//   &cmp=https://host/trial2.tsv   the compared capture's URL; a measurement: one cmp= per file
//   &cmpfile=trial2.tsv            or a local file's name (it cannot be fetched: the link asks for it)
//   &align=event:Hit[:Hit2]        aligned by an event (the compared file's own name after a second ':')
//   &align=cycle:Start,Hit[:A,B]   a cycle between two events (each file's own pair after ':')
//   &cmpoff=0.39                   the offset, s (alone: a given offset; with a cycle: its shift)
// Event names are URI-encoded inside align= (they may hold ':' or ','), so it is read raw.
import { round } from '../format.js';
import { rawParams } from './hash.js';
import { isUrl } from './source.js';

const enc = encodeURIComponent;

// { cmp: [href...] | cmpFile: [name...], align } of the open comparison, or {} with none.
export function compareView(comparison) {
  const c = comparison?.current;
  if (!c) return {};
  const v = { align: c.align };
  if (c.sources.every((s) => isUrl(s))) v.cmp = c.sources.map(String);
  else v.cmpFile = c.sources.map((s) => s?.name ?? 'file');
  return v;
}

// The link parameters of compareView's result, in order.
export function encodeCompare(v) {
  const p = [];
  for (const src of v.cmp ?? []) p.push(`cmp=${enc(src).replace(/%3A/gi, ':').replace(/%2F/gi, '/')}`);
  for (const name of v.cmpFile ?? []) p.push(`cmpfile=${enc(name)}`);
  const a = v.align;
  if (!a || a === 'start' || !(v.cmp || v.cmpFile)) return p;
  if (Array.isArray(a.events)) {
    const own = a.compareEvents ? `:${a.compareEvents.map(enc).join(',')}` : '';
    p.push(`align=cycle:${a.events.map(enc).join(',')}${own}`);
  } else if (a.event != null) {
    p.push(`align=event:${enc(a.event)}${a.compareEvent != null && a.compareEvent !== a.event ? `:${enc(a.compareEvent)}` : ''}`);
  }
  if ('offset' in a && Number.isFinite(a.offset)) p.push(`cmpoff=${round(a.offset, 4)}`);
  return p;
}

// The align rule of a link (as state/compare.js alignment() takes it), 'start' without one.
function decodeAlign(hash, q) {
  const off = Number(q.get('cmpoff'));
  const offset = q.has('cmpoff') && Number.isFinite(off) ? { offset: off } : {};
  const [a] = rawParams(hash, 'align');
  try {
    const [how, mine, theirs] = (a ?? '').split(':');
    const names = (s) => s.split(',').map(decodeURIComponent);
    if (how === 'event' && mine) return { event: decodeURIComponent(mine), ...(theirs ? { compareEvent: decodeURIComponent(theirs) } : {}) };
    if (how === 'cycle' && names(mine ?? '').length === 2) {
      return { events: names(mine), ...(theirs && names(theirs).length === 2 ? { compareEvents: names(theirs) } : {}), ...offset };
    }
  } catch {
    // a malformed %-sequence: aligned as the offset says, else by the start
  }
  return 'offset' in offset ? offset : 'start';
}

// { cmp, cmpFile, align } of a link's hash (q: its URLSearchParams); {} when it compares nothing.
export function decodeCompare(hash, q) {
  const v = {};
  const cmp = q.getAll('cmp').filter(Boolean);
  const files = q.getAll('cmpfile').filter(Boolean);
  if (cmp.length) v.cmp = cmp;
  else if (files.length) v.cmpFile = files;
  else return v;
  v.align = decodeAlign(hash, q);
  return v;
}

// Restores a link's comparison once its capture is open: fetched and aligned (open(src, { align })
// is ui/compare.js's, which says what failed), or, for local files, a notice asking for them.
export function applyCompare(v, { open, notice }) {
  if (v.cmp) open(v.cmp.length === 1 ? v.cmp[0] : v.cmp, { align: v.align }).catch(() => null);
  else if (v.cmpFile) {
    notice.show(`This link compared ${v.cmpFile.join(', ')}`, 'Drop that file with Shift held to compare it again.', 'info');
  }
}
