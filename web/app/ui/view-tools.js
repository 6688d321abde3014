// The 3D view's toolbar: camera views, Follow (a list of the capture's bodies and markers), Trail
// length, Names; and the grid scale badge. They set store settings or ask the scene.
import { $ } from '../dom.js';
import { length } from '../format.js';

export function createViewTools({ store, scene }) {
  document.querySelectorAll('[data-view]').forEach((b) => b.addEventListener('click', () => scene.setView(b.dataset.view)));

  const follow = $('#follow');
  follow.addEventListener('change', () => store.set('follow', follow.value));
  const badge = $('#scale-badge');
  store.on('capture', (model) => {
    follow.replaceChildren();
    const none = document.createElement('option');
    none.value = '';
    none.textContent = '—';
    follow.append(none);
    for (const it of model.items.filter((i) => ['body', 'segment', 'marker'].includes(i.type))) {
      const o = document.createElement('option');
      o.value = it.id;
      o.textContent = it.label;
      follow.append(o);
    }
    follow.value = '';
    follow.disabled = follow.options.length < 2;
    const s = scene.scale;
    badge.textContent = s ? `Grid ${length(s.step)} · bold every ${length(s.major)}` : '';
  });

  const trail = $('#trail');
  const trailOut = $('#trail-value');
  trail.addEventListener('input', () => {
    const v = Number(trail.value);
    trailOut.textContent = v ? `${v} s` : 'off';
    store.set('trailSeconds', v);
  });

  const labels = $('#labels');
  labels.addEventListener('change', () => store.setLabels(labels.checked));
  store.on('capture', () => {
    labels.checked = store.settings.labels;
  });
}
