// A link's view applied to the viewer once its capture is open: applyState sets a parsed state
// (codec.js) through the playhead, the store, the deriver, the custom plots and the comparison;
// createRestore waits for the capture a link names (for a local file, until that file is given).
import { bytes } from '../../format.js';
import { isFrameItem } from '../model.js';
import { isLocalFile } from '../source.js';

// A link's derived SPECs, each on its own (one that does not fit the file leaves the others),
// and one notice for all that failed once every one is answered.
function addDerived(specs, { store, deriver, notice }) {
  const model = store.model;
  const asked = deriver.addAll(specs, { reveal: false, notify: false }).map((p, i) => p.then(() => null, (e) => ({ spec: specs[i], e })));
  Promise.all(asked).then((answers) => {
    const failed = answers.filter(Boolean);
    if (store.model !== model) return; // another capture opened meanwhile
    if (failed.length === 1) notice.show(`Could not add “${failed[0].spec}”`, failed[0].e?.message ?? String(failed[0].e), 'error');
    else if (failed.length) {
      notice.show(`Could not add ${failed.length} derived series from the link`, failed.map(({ spec, e }) => `“${spec}”: ${e?.message ?? e}`).join('\n'), 'error');
    }
  });
}

// A link's comparison: fetched and aligned (compare.open(src, { align }) is ui/compare.js's,
// which says what failed), or, for local files, a notice asking for them.
function applyCompare(v, { compare, notice }) {
  if (v.cmp) compare.open(v.cmp.length === 1 ? v.cmp[0] : v.cmp, { align: v.align }).catch(() => null);
  else if (v.cmpFile) notice.show(`This link compared ${v.cmpFile.join(', ')}`, 'Drop that file with Shift held to compare it again.', 'info');
}

// Sets the open capture's view to state `v`. deps: { store, playhead, deriver, notice, custom
// (plots/custom.js: restore(token lists)) or null, compare ({ open }) or null, presentShow (what
// presentation shows large: ui/present.js setShow) or null, cycles (state/cycles.js) or null,
// events (state/events.js) or null, segments (state/segments.js) or null }.
//
// A link's segments (seg=) first: they make a new model (state/segments.js), on which the rest
// of the view (plots of the segments, a joint's SPEC) is then set.
export function applyState(v, deps) {
  const { store, playhead, custom, compare, presentShow, segments } = deps;
  const wanted = v.seg ?? [];
  if (segments && store.model && JSON.stringify(wanted) !== JSON.stringify(segments.definitions)) {
    const model = store.model;
    segments.apply(wanted).then(
      (r) => {
        if (r.errors.length) deps.notice.show('Some segments of the link could not be built', r.errors.join(' '), 'error');
        const same = (a, b) => JSON.stringify(a) === JSON.stringify(b);
        if (same(r.definitions, wanted) && same(r.definitions, segments.definitions)) applyState({ ...v, seg: r.definitions }, deps); // not if asked again since
      },
      (err) => {
        if (store.model === model) deps.notice.show('The link\'s segments could not be built', err?.message ?? String(err), 'error');
      },
    );
    return;
  }
  const m = store.model;
  if (v.speed) playhead.setSpeed(v.speed);
  playhead.setRange(v.range ?? null); // a range turns the loop on: the link's loop after it
  playhead.setLoop(!!v.loop);
  if (v.t != null) {
    playhead.seek(v.t);
    // Once more after the views have applied the new range (uPlot sets its scales after
    // setData returns), so the plot cursors are drawn at the time under the new scale.
    requestAnimationFrame(() => playhead.time === v.t && playhead.seek(v.t));
  }
  if (v.show) {
    const key = (item, quantity) => `${item}\n${quantity}`;
    const shown = new Set(v.show.map((g) => key(g.item, g.quantity)));
    const on = (g) => shown.has(key(g.item.id, g.quantity));
    store.setVisible(m.groups.filter((g) => !on(g)).map((g) => g.id), false);
    store.setVisible(m.groups.filter(on).map((g) => g.id), true);
  }
  if (v.cam) store.setCamera(v.cam, 'url');
  if (v.mesh) store.set('meshLinks', v.mesh);
  if (v.ref) store.set('referenceFrame', m.items.find((it) => isFrameItem(it) && it.name === v.ref)?.id ?? '');
  if (v.trail != null) store.set('trailSeconds', v.trail);
  if (v.derived?.length) addDerived(v.derived, deps);
  if (v.plots) custom?.restore(v.plots);
  if (v.present) presentShow?.(v.present); // after show=: a plot group it names is shown
  if (compare) applyCompare(v, deps);
  if (v.events || v.discarded) deps.events?.restore(v.events ?? null, { discarded: !!v.discarded }).catch((err) => console.error('[viewer] the link\'s events could not be restored:', err));
  if (deps.cycles && ('pct' in v || 'cycby' in v)) {
    // Plot groups not made yet (a derived series still deriving) take % of cycle when they are.
    deps.cycles.setBy(v.cycby ?? '');
    for (const id of deps.cycles.percent) if (!v.pct?.includes(id)) deps.cycles.setPercent(id, false);
    for (const id of v.pct ?? []) deps.cycles.setPercent(id, true);
  }
}

const describeFile = (f) => `${f.name} (${bytes(f.size)})`;
// A link's files: "walk_01.tsv (30 kB)", or with a measurement's others "walk_01.tsv (30 kB)
// and 5 more files"; and what to drop.
const describeLink = (f) => (f.with?.length ? `${describeFile(f)} and ${f.with.length} more file${f.with.length > 1 ? 's' : ''}` : describeFile(f));
const dropWhat = (f) => (f.with?.length ? `Drop the ${f.with.length + 1} files together (${[f.name, ...f.with].join(', ')}) to restore the view.` : 'Drop that file to restore the view.');

// Answers link `initial` (parsed, or null when it asks for no view) on the captures that open:
// applied on the first from a URL (a link of a URL opens that URL first), or for a local file's
// link on that file once dropped (same size and hash), the address held until then (address:
// current.js createAddress). apply(v): applyState with the viewer's parts. Returns { pending }.
//
// Listener order does not matter here: the 'capture' listener only queues the answer as a
// microtask. store.setModel calls every 'capture' listener synchronously, so the microtask runs
// once all of them have built for the new capture, whether registered before or after this one,
// and the link's view and notice are the last word on it.
export function createRestore({ store, notice, initial, apply, address }) {
  let pending = initial; // the view a link asks for, waiting for its capture
  let opened = 0;

  function answer(model) {
    opened++;
    if (store.model !== model) return; // another capture opened in the same turn: answered on that one
    const local = isLocalFile(model.source.source);
    if (pending?.file && opened > 1 && !local) {
      // Another URL was opened instead of the link's file: the link is answered.
      pending = null;
      address.release();
    }
    if (!local) {
      if (pending && !pending.file) {
        const v = pending;
        pending = null;
        apply(v);
      } else if (pending?.file) {
        notice.show(`This link is for ${describeLink(pending.file)}`, dropWhat(pending.file), 'info');
      }
      return;
    }
    const want = pending?.file ? pending : null;
    if (!want) return;
    // A measurement's link answered by some of its files: said, and the link waits for them all.
    const names = new Set((model.source.sources ?? [model.source]).map((x) => x.name));
    const missing = (want.file.with ?? []).filter((n) => !names.has(n));
    const first = model.source.sources?.[0].name ?? model.source.name;
    if (missing.length && first === want.file.name) {
      notice.show(`This link is for ${describeLink(want.file)}`, `${dropWhat(want.file)} Missing: ${missing.join(', ')}.`, 'info');
      return;
    }
    address
      .identify(model)
      .then((id) => {
        if (store.model !== model || pending !== want) return;
        pending = null;
        address.release();
        if (id.size === want.file.size && (!want.file.hash || id.hash === want.file.hash)) {
          apply(want);
          notice.hide();
        } else {
          notice.show('This is not the file of the link', `The link is for ${describeLink(want.file)}; this is ${describeFile(id)}. Its view was not restored.`, 'info');
        }
      })
      .catch(() => null); // said by address.identify
  }

  store.on('capture', (model) =>
    queueMicrotask(() => {
      try {
        answer(model);
      } catch (err) {
        console.error('[viewer] the link could not be applied:', err);
      }
    }),
  );

  return {
    get pending() {
      return pending;
    },
  };
}
