// The share link: the view lives in the address bar's hash. codec.js reads and writes its text,
// current.js keeps the view now in the address, restore.js applies a link's view once its
// capture is open. Nothing here depends on the order listeners were registered in (see those two).
import { asksForView, parseLink } from './codec.js';
import { createAddress } from './current.js';
import { applyState, createRestore } from './restore.js';

// deps: { store, playhead, notice, deriver (state/derived.js), demoUrl, presenting () => false or
// Show's choice in presentation ('scene', 'both', { item, quantity }), presentShow(choice) (sets
// it) or null, custom (plots/custom.js: params, on, restore) or null, compare ({ state:
// state/compare.js, open: ui/compare.js open }) or null, cycles (state/cycles.js) or null,
// events (state/events.js) or null, segments (state/segments.js) or null }.
export function createShareLink({ store, playhead, notice, deriver, demoUrl, presenting = () => false, presentShow = null, custom = null, compare = null, cycles = null, events = null, segments = null }) {
  const initial = parseLink(location.hash);
  const address = createAddress({ store, playhead, demoUrl, deriver, presenting, custom, comparison: compare?.state, cycles, events, segments, held: !!initial.file });
  const parts = { store, playhead, deriver, notice, custom, compare: compare && { open: compare.open }, presentShow, cycles, events, segments };
  const apply = (v) => applyState(v, parts);
  const restore = createRestore({ store, notice, initial: asksForView(initial) || initial.file ? initial : null, apply, address });

  // The address edited by hand (replaceState, our own writes, fires no hashchange): on the same
  // capture the new view applies at once, what failed before no longer said; another source or
  // file opens as a link does, by loading the page anew.
  window.addEventListener('hashchange', () => {
    const v = parseLink(location.hash);
    const now = address.state();
    if (!now || restore.pending) return location.reload();
    const same = JSON.stringify(v.src ?? []) === JSON.stringify(now.src ?? []) && (v.file?.name ?? '') === (now.file?.name ?? '');
    if (!same) return location.reload();
    notice.hide();
    apply(v);
  });

  return {
    // What to open first: the link's URL, then ?url=, then the demo; several: an array (one
    // measurement).
    initialSource() {
      if (initial.src) return initial.src.length === 1 ? initial.src[0] : initial.src;
      const urls = new URLSearchParams(location.search).getAll('url').filter(Boolean);
      return urls.length > 1 ? urls : urls[0] || demoUrl;
    },
    // The link asked for presentation mode (#present=1).
    presentRequested: !!initial.present,
    // Writes the address soon (a change the listeners here do not see, as presentation mode).
    update: () => address.schedule(),
    // The view now, as a link keeps it, without what opens files (the capture, a comparison):
    // what state/segments.js gives back to the model it rebuilds (restoreView).
    saveView() {
      const v = address.state();
      if (!v) return null;
      for (const k of ['src', 'file', 'cmp', 'cmpFile', 'align']) delete v[k];
      return v;
    },
    restoreView: (v) => apply(v),
    // The address of the view now (written first).
    get link() {
      address.write();
      return location.href;
    },
  };
}
