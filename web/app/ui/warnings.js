// Warnings that change what the user sees (time not increasing, truncated rows, a frame count
// other than the file's): on open, a one-line notice and a badge on the Info tab, whose Parser
// warnings section has the details. Other warnings stay in Info only.
import { el } from '../dom.js';

// The reader's warning codes (cpp/src/errors.cpp) that change what is drawn, with the heading
// the notice gives each.
export const VISIBLE_WARNINGS = {
  TIME_NOT_INCREASING: 'Time goes back in this file: trails and plots may zigzag',
  TRUNCATED_ROW: 'This file is cut short: its last row is incomplete',
  FRAME_COUNT_MISMATCH: 'This file holds a different number of frames than it says',
};

// Every file's warnings of model m, each with `file`: its file's name where m has several (a
// measurement's member cut short is said as well as the time base), else ''.
export function modelWarnings(m) {
  const files = m.files?.length ? m.files : [{ name: '', capture: m.capture }];
  const named = files.length > 1;
  return files.flatMap((f) => (f.capture.warnings ?? []).map((w) => ({ ...w, file: named ? f.name : '' })));
}

// Those of modelWarnings(m) that VISIBLE_WARNINGS lists, in file order.
export const visibleWarnings = (m) => modelWarnings(m).filter((w) => w.code in VISIBLE_WARNINGS);

export function createWarnings({ store, notice, tab }) {
  const badge = el('span', 'tab-badge');
  badge.hidden = true;
  tab.append(badge);

  store.on('capture', (m) => {
    const list = visibleWarnings(m);
    const codes = [...new Set(list.map((w) => w.code))];
    badge.hidden = list.length === 0;
    tab.classList.toggle('warned', list.length > 0);
    if (!list.length) {
      badge.textContent = '';
      tab.removeAttribute('title');
      return;
    }
    badge.textContent = String(list.length);
    tab.title = `${list.length} warning${list.length === 1 ? '' : 's'} that change what you see: details here`;
    const first = list[0];
    const more = codes.length > 1 ? ` (and ${codes.length - 1} more kind${codes.length > 2 ? 's' : ''} of warning)` : '';
    const where = first.file ? `${first.file}: ` : '';
    notice.show(VISIBLE_WARNINGS[first.code] + more, `${where}${first.message} Details in the Info tab.`, 'warning');
  });
}
