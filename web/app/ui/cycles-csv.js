// The cycles as CSV (issue 27), both tidy and each number as its shortest round-trip text (empty
// for NaN), as ui/csv.js writes the frames:
//   cycleTableCsv: the cycle table, a row per cycle and plotted series (a row per cycle when none
//     is plotted): trial,cycle,context,start,end,duration,stance_percent,swing_percent,
//     cycles_per_min,cadence_steps_per_min,series,unit,min,max,range,min_at_percent,max_at_percent,
//     then the series' value at each event of the cycle (state/cycles.js table's `at`): for strides
//     at_foot_strike,at_opposite_foot_off,at_opposite_foot_strike,at_foot_off; for cycles by name
//     at_start (empty where the cycle has no such event)
//   cycleCurvesCsv: every plotted series over 0-100 % of each cycle, as `sixdof cycles` writes it:
//     trial,file,context,cycle,percent,series,value, 101 points a cycle, each side's cycles 1..n
//     then its "mean" and "sd"; a compared trial's after, as its own trial, and then the grand
//     mean across both trials' means (state/cycles.js grandMean) as the trial "grand mean", its
//     file empty, its "mean" and "sd" rows.
import { field, num } from './csv.js';

// A series' name in the CSVs: its item, its plot's title and its own label ("Force plate 1
// Force Z"), each part once.
export function seriesName(group, label) {
  const parts = [group.item?.label, group.title, label].filter(Boolean);
  return parts.filter((p, i) => parts.indexOf(p) === i).join(' ');
}

const TABLE_HEADER = 'trial,cycle,context,start,end,duration,stance_percent,swing_percent,cycles_per_min,cadence_steps_per_min,series,unit,min,max,range,min_at_percent,max_at_percent';

// An event column's name, its label's words: 'at_opposite_foot_off'.
const atColumn = (a) => (a.key === 'start' ? 'at_start' : `at_${a.label.replace(/ /g, '_')}`);

// table: state/cycles.js table()'s; groups: the plot groups it was made over (for the names).
export function cycleTableCsv(table, trial, groups = []) {
  const byId = new Map(groups.map((g) => [g.id, g]));
  const at = table.at ?? [];
  const out = [[TABLE_HEADER, ...at.map(atColumn)].join(',')];
  const opt = (v) => (v == null ? '' : num(v));
  for (const c of table.cycles) {
    const lead = [field(trial), c.number, c.context, num(c.start), num(c.end), num(c.duration), opt(c.stance), opt(c.swing), num(c.perMinute), opt(c.cadence)].join(',');
    if (!c.series.length) out.push(`${lead},,,,,,,${','.repeat(at.length)}`);
    for (const s of c.series) {
      const name = seriesName(byId.get(s.group) ?? { item: { label: s.item }, title: s.title }, s.label);
      out.push([lead, field(name), field(s.unit), num(s.min), num(s.max), num(s.range), num(s.minAt), num(s.maxAt), ...at.map((a) => opt(s.at?.[a.key]))].join(','));
    }
  }
  return out.join('\n') + '\n';
}

const SIDES = ['Left', 'Right', 'General'];

// results: state/cycles.js normalised() of each plotted group; fileName(k): model file k's name.
// A compared trial's curves (each result's `compared`) follow, under its own name and files, then
// the grand mean of both (each result's `grand`).
export function cycleCurvesCsv(results, trial, fileName) {
  const out = ['trial,file,context,cycle,percent,series,value'];
  const rows = (lead, cycle, name, values) => {
    for (let p = 0; p < values.length; p++) out.push(`${lead},${cycle},${p},${name},${num(values[p])}`);
  };
  const trialRows = (list, name, fileOf) => {
    for (const context of SIDES) {
      for (const { group, series } of list) {
        for (const s of series) {
          const side = s.sides.find((x) => x.context === context);
          if (!side) continue;
          const lead = `${field(name)},${field(fileOf(s.file))},${context}`;
          const label = field(seriesName(group, s.label));
          side.curves.forEach((c, i) => rows(lead, i + 1, label, c));
          rows(lead, 'mean', label, side.mean);
          rows(lead, 'sd', label, side.sd);
        }
      }
    }
  };
  trialRows(results, trial, fileName);
  const compared = results.filter((r) => r.compared);
  if (compared.length) trialRows(compared.map((r) => ({ group: r.group, series: r.compared.series })), compared[0].compared.name, (k) => compared[0].compared.files[k] ?? '');
  for (const context of SIDES) {
    for (const { group, grand } of results) {
      for (const s of grand ?? []) {
        const side = s.sides.find((x) => x.context === context);
        if (!side) continue;
        const lead = `grand mean,,${context}`;
        const label = field(seriesName(group, s.label));
        rows(lead, 'mean', label, side.mean);
        rows(lead, 'sd', label, side.sd);
      }
    }
  }
  return out.join('\n') + '\n';
}
