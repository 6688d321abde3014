// CSV in the tidy long layout of `sixdof convert`: frame,time,body,x,y,z,<angles>,residual,rot0..8;
// frame,time,marker,x,y,z[,type]; frame,time,<channels>. Each double as its shortest round-trip
// text (-0 stays "-0"), empty for NaN; only the visible plot groups' columns and items. Derived
// series follow as columns named as `sixdof derive` names them, their frame's values on each row
// (one row per frame, with an empty item name, where no item is shown).
const num = (v) => (Number.isNaN(v) ? '' : Object.is(v, -0) ? '-0' : String(v));
const field = (s) => (/[",\r\n]/.test(s) ? `"${String(s).replace(/"/g, '""')}"` : String(s));

// Frame indices inside [t0, t1] (all frames without a range).
function frameSpan(times, range) {
  let a = 0;
  let b = times.length;
  if (range) {
    while (a < b && times[a] < range[0]) a++;
    while (b > a && times[b - 1] > range[1]) b--;
  }
  return [a, b];
}

// The derived columns: header names, and the cells of frame i (each led by a comma).
function derivedColumns(derived) {
  const cols = derived.flatMap((d) => d.columns.map((name, k) => ({ name, values: d.values[k] })));
  return {
    any: cols.length > 0,
    header: cols.map((c) => field(c.name)),
    cells: (i) => cols.map((c) => `,${num(c.values[i])}`).join(''),
  };
}

function bodyRows(c, model, isVisible, shown, span, extra, out) {
  const items = model.items.filter((it) => it.type === 'body');
  const rows = items.filter((it) => it.groups.some((g) => isVisible(g.id)));
  const cols = ['position', 'angles', 'residual'].filter((q) => rows.some((it) => shown(it, q)));
  const header = ['frame', 'time', 'body'];
  if (cols.includes('position')) header.push('x', 'y', 'z');
  if (cols.includes('angles')) header.push(...c.bodies[0].angles.names.map(field));
  if (cols.includes('residual')) header.push('residual');
  if (cols.includes('angles')) for (let k = 0; k < 9; k++) header.push(`rot${k}`);
  out.push([...header, ...extra.header].join(','));
  const list = rows.length || !extra.any ? rows : [null];
  for (let i = span[0]; i < span[1]; i++) {
    for (const it of list) {
      if (!it) {
        out.push(`${c.frame[i]},${num(c.time[i])},${extra.cells(i)}`);
        continue;
      }
      const body = c.bodies[it.index];
      let r = `${c.frame[i]},${num(c.time[i])},${field(body.name)}`;
      const cell = (q, v) => (r += `,${shown(it, q) ? num(v) : ''}`);
      if (cols.includes('position')) [body.x, body.y, body.z].forEach((arr) => cell('position', arr[i]));
      if (cols.includes('angles')) body.angles.values.forEach((arr) => cell('angles', arr[i]));
      if (cols.includes('residual')) cell('residual', body.residual[i]);
      if (cols.includes('angles')) for (let k = 0; k < 9; k++) cell('angles', body.rotation[i * 9 + k]);
      out.push(r + extra.cells(i));
    }
  }
}

function markerRows(c, model, shown, span, extra, out) {
  const rows = model.items.filter((it) => it.type === 'marker' && shown(it, 'position'));
  const types = c.markers.some((m) => m.type);
  out.push(['frame', 'time', 'marker', 'x', 'y', 'z', ...(types ? ['type'] : []), ...extra.header].join(','));
  const list = rows.length || !extra.any ? rows : [null];
  for (let i = span[0]; i < span[1]; i++) {
    for (const it of list) {
      if (!it) {
        out.push(`${c.frame[i]},${num(c.time[i])},,,,${types ? ',' : ''}${extra.cells(i)}`);
        continue;
      }
      const m = c.markers[it.index];
      let r = `${c.frame[i]},${num(c.time[i])},${field(m.name)},${num(m.x[i])},${num(m.y[i])},${num(m.z[i])}`;
      if (types) r += `,${m.type && m.type[i] < c.typeNames.length ? field(c.typeNames[m.type[i]]) : ''}`;
      out.push(r + extra.cells(i));
    }
  }
}

// One file's CSV. model: { capture, items } (a single file's model, or one file of a measurement:
// measurementCsvs); derived: the store's derived series (deriveSeries results) on that file.
export function captureCsv(model, isVisible, range, derived = []) {
  const c = model.capture;
  const span = frameSpan(c.time, range);
  const out = [];
  const shown = (item, q) => item.groups.some((g) => g.quantity === q && isVisible(g.id));
  const extra = derivedColumns(derived);
  if (model.items.some((it) => it.type === 'body')) bodyRows(c, model, isVisible, shown, span, extra, out);
  else if (model.items.some((it) => it.type === 'marker')) markerRows(c, model, shown, span, extra, out);
  else {
    // Channel items, and the file channels of shown segment and plate groups (model-kinds.js).
    const cols = model.items.flatMap((it) =>
      it.type === 'channel' ? (shown(it, 'values') ? [it.index] : []) : it.groups.flatMap((g) => (g.channels && isVisible(g.id) ? g.channels : [])),
    );
    out.push(['frame', 'time', ...cols.map((k) => field(c.channels[k].name)), ...extra.header].join(','));
    for (let i = span[0]; i < span[1]; i++) {
      out.push([`${c.frame[i]},${num(c.time[i])}`, ...cols.map((k) => num(c.channels[k].values[i]))].join(',') + extra.cells(i));
    }
  }
  return out.join('\n') + '\n';
}

// A measurement's CSVs: one per file with a shown item or a derived series, each as that file
// exported alone (its own rows, rate and frame numbers; the range on the shared time), its
// derived series beside it. [{ file (model.files entry), text }]
export function measurementCsvs(model, isVisible, range, derived = []) {
  return model.files.flatMap((f) => {
    const items = model.items.filter((it) => it.file === f.index);
    const own = derived.filter((d) => (d.file ?? model.base) === f.index);
    if (!own.length && !items.some((it) => it.groups.some((g) => isVisible(g.id)))) return [];
    return [{ file: f, text: captureCsv({ capture: f.capture, items }, isVisible, range, own) }];
  });
}
