// The Info tab: the capture's overview, tracking and residual per item, the force plates'
// contacts (ui/info-contacts.js), parser warnings and every metadata key of the file (the events'
// section, before the warnings, is ui/info-events.js's).
import { el } from '../dom.js';
import { fixed } from '../format.js';
import { createInfoStats } from './info-stats.js';
import { contactsSection } from './info-contacts.js';
import { kindSections } from './info-skel.js';
import { gapsSection } from './info-gaps.js';
import { modelWarnings } from './warnings.js';

// A value with its unit ("0.412 mm", "1.234 s"), kept on one line in a table cell.
const whole = (text) => el('span', 'whole', text);

function table(headers, rows, className = '') {
  const t = el('table', `info-table ${className}`);
  if (headers) {
    const tr = el('tr');
    for (const h of headers) tr.append(el('th', null, h));
    const thead = el('thead');
    thead.append(tr);
    t.append(thead);
  }
  const tb = el('tbody');
  for (const r of rows) {
    const tr = el('tr');
    for (const c of r) {
      if (c instanceof Node) {
        const td = el('td');
        td.append(c);
        tr.append(td);
      } else tr.append(el('td', null, c));
    }
    tb.append(tr);
  }
  t.append(tb);
  return t;
}

function bar(pct) {
  const wrap = el('span', 'track-bar');
  const fill = el('span', 'track-fill');
  fill.style.width = `${Math.max(0, Math.min(100, pct))}%`;
  if (pct < 99.95) wrap.classList.add('partial');
  const text = el('span', 'track-text', `${fixed(pct, 1)}%`);
  wrap.append(fill);
  const box = el('span', 'track-cell');
  box.append(wrap, text);
  return box;
}

export function createInfo(container, { store, playhead }) {
  const stats = playhead ? createInfoStats({ store, playhead }) : null;
  function section(title, content, note) {
    const s = el('section', 'info-section');
    s.append(el('h3', null, title));
    if (note) s.append(el('p', 'info-note', note));
    s.append(content);
    container.append(s);
    return s;
  }

  store.on('capture', (m) => {
    container.replaceChildren();
    const c = m.capture;
    const md = c.metadata ?? {};
    const t = c.time;
    const overview = [
      ['File', m.source?.name ?? '—'],
      ['Kind', c.kind],
      ['Frames', `${m.frames}${Number.isFinite(md.frames) && md.frames >= 0 && md.frames !== m.frames ? ` (the file says ${md.frames})` : ''}`],
      ['Frequency', Number.isFinite(m.frequency) ? `${m.frequency} Hz` : '—'],
      ['Duration', t.length ? `${fixed(m.duration, 3)} s (${fixed(t[0], 3)} – ${fixed(t[t.length - 1], 3)} s)` : '—'],
    ];
    if (Number.isFinite(md.cameras) && md.cameras >= 0) overview.push(['Cameras', String(md.cameras)]);
    if (md.timeStamp?.dateTime) overview.push(['Recorded', md.timeStamp.dateTime]);
    if (md.description && md.description !== '--') overview.push(['Description', md.description]);
    section('Capture', table(null, overview, 'kv'));
    if (stats) container.append(stats.element);

    const bodies = m.items.filter((i) => i.type === 'body');
    if (bodies.length) {
      section(
        'Rigid bodies',
        table(
          ['Body', 'Tracked', 'Residual mean', 'Residual max'],
          bodies.map((b) => [b.label, bar(b.trackedPct), whole(fixed(b.residualMean, 3, ' mm')), whole(fixed(b.residualMax, 3, ' mm'))]),
        ),
      );
    }
    const markers = m.items.filter((i) => i.type === 'marker');
    if (markers.length) {
      section(
        'Markers',
        table(
          ['Marker', 'Tracked', 'Frames'],
          markers.map((mk) => [mk.label, bar(mk.trackedPct), whole(`${mk.tracked} / ${m.frames}`)]),
        ),
      );
    }
    for (const k of kindSections(m, bar)) section(k.title, table(k.headers, k.rows));
    const base = (m.source?.name ?? 'capture').replace(/\.[^.]+$/, '');
    const contacts = contactsSection(m, { seek: (t) => playhead?.seek(t), fileBase: base });
    if (contacts) section(contacts.title, contacts.content, contacts.note).dataset.section = 'contacts';
    const gaps = gapsSection(m);
    if (gaps) section(gaps.title, gaps.content, gaps.note);
    const channels = m.items.filter((i) => i.type === 'channel');
    if (channels.length) {
      section(
        'Channels',
        table(['Channel', 'With values'], channels.map((ch) => [ch.label, bar(ch.trackedPct)])),
      );
    }
    const warnings = modelWarnings(m); // of every file of a measurement, each named
    const named = warnings.some((w) => w.file);
    const row = (w) => [w.code, w.line ? String(w.line) : '—', w.message];
    // The events' section (ui/info-events.js) goes before this one.
    section(
      `Parser warnings (${warnings.length})`,
      warnings.length
        ? table(named ? ['File', 'Code', 'Line', 'Message'] : ['Code', 'Line', 'Message'], warnings.map((w) => (named ? [w.file, ...row(w)] : row(w))), 'warnings')
        : el('p', 'info-ok', m.files?.length > 1 ? 'None: every file read cleanly.' : 'None: the file read cleanly.'),
    ).dataset.section = 'warnings';
    const keys = md.keys ?? [];
    section(
      `Metadata keys (${keys.length})`,
      table(
        ['Line', 'Key', 'Values'],
        keys.map((k) => {
          const vals = el('span', 'values');
          for (const v of k.values ?? []) vals.append(el('span', 'value', v));
          return [String(k.line ?? ''), k.key, vals];
        }),
        'keys',
      ),
    );
  });
}
