// The series a custom plot holds, as references and as share-link text. A reference is
// { item, component } (an item's id or label, and a component code or label: 'x', 'a0', 'r',
// 'v', 'fz' or 'X', 'Roll') or { derived, component } (a derived series' SPEC and its column,
// by index or label). Pure: resolving needs only the model (state/model.js). The link text of
// references is the share link's (state/link/codec.js), re-exported here for the plots.
import { QUANTITY_CODES } from '../state/link/codec.js';

export { parseToken, plotParam, plotParams, seriesToken } from '../state/link/codec.js';

const XYZ = ['X', 'Y', 'Z'];

const isXyz = (g) => g.series.length === 3 && g.series.every((s, k) => s.label === XYZ[k]);

// The code of series k of group g: x y z for an X Y Z group (prefixed by its quantity's letter,
// none for position), the letter alone for a one-series group, else the letter and k.
export function componentCode(g, k) {
  const prefix = g.quantity === 'position' ? '' : (QUANTITY_CODES[g.quantity] ?? g.quantity);
  if (isXyz(g)) return `${prefix}${XYZ[k].toLowerCase()}`;
  if (g.series.length === 1) return prefix || 'v';
  return `${prefix}${k}`;
}

// Every component of an item: [{ code, label, group, k }]; label as a legend says it ("X",
// "Roll", "Residual", "Force X").
export function componentsOf(item) {
  return item.groups.flatMap((g) =>
    g.series.map((s, k) => ({
      code: componentCode(g, k),
      label: g.quantity === 'position' || g.quantity === 'angles' || g.series.length === 1 || !g.title ? s.label : `${g.title} ${s.label}`,
      group: g,
      k,
    })),
  );
}

// The model's item for a reference's `item`: by id, then display label, then the file's name.
export function findItem(model, ref) {
  const key = String(ref ?? '');
  return model.items.find((it) => it.id === key) ?? model.items.find((it) => it.label === key) ?? model.items.find((it) => it.name === key) ?? null;
}

// The component of `item` that `component` names (a code, else a label, case-insensitive), or null.
export function findComponent(item, component) {
  const all = componentsOf(item);
  const key = String(component ?? '').trim();
  const low = key.toLowerCase();
  return all.find((c) => c.code === key) ?? all.find((c) => c.label.toLowerCase() === low) ?? null;
}

// The column of a derived result that `component` names (an index, else a column label as the
// derived card shows it, via labelOf), or -1.
export function findColumn(result, component, labelOf) {
  if (component == null || component === '') return result.columns.length ? 0 : -1;
  const n = Number(component);
  if (Number.isInteger(n) && String(component).trim() !== '') return n >= 0 && n < result.columns.length ? n : -1;
  const low = String(component).toLowerCase();
  return result.columns.findIndex((c) => labelOf(c).toLowerCase() === low || c.toLowerCase() === low);
}
