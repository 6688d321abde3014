// The plot group of a filled:ITEM SPEC (cpp/include/sixdof/analysis.h): each value column drawn
// twice, its measured samples as a solid line and its filled samples as a dashed, lighter line
// labelled "… filled", so that a filled sample is never drawn as if measured. The 0/1 "filled"
// column itself is not plotted (the CSV export and the API keep it).
import { ANGLE_COLORS, AXIS, paletteColor } from '../theme.js';

const COLORS = [AXIS.x, AXIS.y, AXIS.z, ...ANGLE_COLORS];
export const FILLED_DASH = [5, 4];
const FILLED_ALPHA = 'b3'; // ~70 % opaque


// result: a deriveSeries result of a filled SPEC (its last column the 0/1 flags, its part
// "filled"); index: its place in the store's derived list.
export function filledGroup(result, index) {
  const n = result.columns.length - 1; // the last column: the flags
  const flags = result.values[n];
  const series = [];
  // Statistics take each column whole (ui/info-stats.js), measured and filled samples together.
  const statsSeries = [];
  for (let k = 0; k < n; k++) {
    const v = result.values[k];
    const measured = new Float64Array(v.length);
    const filled = new Float64Array(v.length);
    for (let i = 0; i < v.length; i++) {
      const isFilled = flags[i] === 1;
      measured[i] = isFilled ? NaN : v[i];
      filled[i] = isFilled ? v[i] : NaN;
    }
    const label = result.columnInfo[k].component;
    const color = COLORS[k % COLORS.length];
    series.push({ label, values: measured, color });
    series.push({ label: `${label} filled`, values: filled, color: `${color}${FILLED_ALPHA}`, dash: FILLED_DASH, filled: true });
    statsSeries.push({ label, values: v });
  }
  return {
    id: `derived:${result.spec}`,
    statsSeries,
    quantity: 'derived',
    title: '',
    unit: [...new Set(result.parts.filter((p) => p.unit).map((p) => p.unit))].join(', '),
    spec: result.spec,
    result,
    item: { id: `d${index}`, label: result.label, color: paletteColor(index), file: result.file }, // file: undefined = the time base
    series,
  };
}
