// A plot's card: a header with the item's swatch and name, the group's title and unit, and a
// legend button per series (click: hide or show it) that shows the series' value at the playhead,
// the y axis' label where the plot is too short to draw it ("no unit in file"), and a remove
// button where the plot can be removed (derived series). A compared trial's series
// (state/compare.js) follow a dashed tag with that trial's name, each button under its own
// series' short label.
import { el } from '../dom.js';
import { reading } from '../format.js';
import { lightInk } from '../theme.js';

// A group's title as its card shows it by default: its title and unit ('' without a title).
export const cardTitle = (group) => (group.title ? group.title + (group.unit ? ` (${group.unit})` : '') : '');

// The heading of a plot of `group` whose card's title is `title`, as one line of text.
export const cardHeading = (group, title = cardTitle(group), gap = ' · ') => [group.item.label, title].filter(Boolean).join(gap);

// A compared trial's part of a legend, its series' buttons to be added: led by a tag of a dashed
// line, as they are drawn, and the trial's name; it wraps as one.
function trialTag(name) {
  const part = el('span', 'legend-compared');
  const tag = el('span', 'legend-trial');
  tag.title = `Dashed: ${name}, the compared trial`;
  tag.append(el('span', 'legend-dash'), el('span', 'legend-trial-name', name));
  part.append(tag);
  return part;
}

// onToggle(k): series k was clicked; returns whether it shows now. onRemove: the remove button's
// action, or null for none. className: another class for the card; title: the title's text
// (default: cardTitle).
export function createCard(group, onToggle, onRemove = null, { className = '', title: titleText = cardTitle(group) } = {}) {
  const card = el('section', className ? `plot-card ${className}` : 'plot-card');
  card.dataset.group = group.id;
  const head = el('header', 'plot-head');
  const swatch = el('span', 'swatch');
  swatch.style.setProperty('--c', group.item.color);
  const name = el('span', 'plot-item', group.item.label);
  name.title = group.item.label;
  const title = el('span', 'plot-title', titleText);
  title.hidden = !title.textContent;
  const axisNote = el('span', 'plot-axis-note'); // the y axis' label where the plot is too short for it
  axisNote.hidden = true;
  const legend = el('span', 'plot-legend');
  let trial = null; // the compared trial whose series go into `box`, after its tag
  let box = legend;
  const values = group.series.map((s, k) => {
    if (s.trial != null && s.trial !== trial) {
      trial = s.trial;
      box = trialTag(trial);
      legend.appendChild(box);
    }
    const b = el('button', 'legend-item');
    b.type = 'button';
    b.style.setProperty('--c', s.color);
    b.style.setProperty('--c-light', lightInk(s.color)); // its name as text on the light theme
    b.title = `Show or hide ${s.label}`;
    b.setAttribute('aria-pressed', 'true');
    const v = el('span', 'legend-value', '—');
    b.append(el('span', 'legend-label', s.short ?? s.label), v);
    b.addEventListener('click', () => {
      const show = onToggle(k);
      if (show != null) b.setAttribute('aria-pressed', String(show));
    });
    box.appendChild(b);
    return v;
  });
  head.append(swatch, name, title, axisNote, legend);
  if (group.item.never) head.insertBefore(el('span', 'plot-note', 'never tracked'), legend);
  if (onRemove) {
    card.classList.add('removable');
    const remove = el('button', 'plot-remove', '×');
    remove.type = 'button';
    remove.title = `Remove ${group.item.label}`;
    remove.setAttribute('aria-label', remove.title);
    remove.addEventListener('click', onRemove);
    head.append(remove);
  }
  const body = el('div', 'plot-body');
  card.append(head, body);

  return {
    el: card,
    body,
    head,
    // The title shown beside the item's name ('' for none).
    title: titleText,
    // The heading as one line of text (for the plots picture).
    heading: cardHeading(group, titleText, '  '),
    // A toggle button in the heading, before the remove button (a view of the card: % cycle,
    // Spectrum), not pressed; `className` its own class beside card-toggle.
    addToggle(className, text, title) {
      const button = el('button', `card-toggle ${className}`, text);
      button.type = 'button';
      button.title = title;
      button.setAttribute('aria-pressed', 'false');
      head.insertBefore(button, head.querySelector('.plot-remove'));
      return button;
    },
    // Says `text` in the header (the axis label the plot has no room for), '' for nothing.
    axisNote(text) {
      if (axisNote.textContent === text) return;
      axisNote.textContent = text;
      axisNote.hidden = !text;
    },
    // Shows series k's value at its sample indexOf(k) (series of several files have their own
    // samples); `hover`: the values under the pointer.
    showEach(indexOf, hover) {
      card.classList.toggle('hovered', hover);
      group.series.forEach((s, k) => {
        const text = reading(s.values[indexOf(k)]);
        if (values[k].textContent !== text) values[k].textContent = text;
      });
    },
  };
}
