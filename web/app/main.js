// Sixdof Viewer: constructs the store, the playhead and the views, wires them to the page, opens
// the first capture (a link's, ?url= or the demo). The views talk only through store and playhead.
import { createViewerApi } from './api.js';
import { $ } from './dom.js';
import { createCustomPlots } from './plots/custom.js';
import { createPlots } from './plots/index.js';
import { createScene } from './scene/index.js';
import { createDeriver } from './state/derived.js';
import { createEmgOnsets } from './state/emg-onsets.js';
import { createEvents } from './state/events.js';
import { createCycles } from './state/cycles.js';
import { createSegments } from './state/segments.js';
import { createPlayhead } from './state/playhead.js';
import { createStore } from './state/store.js';
import { createComparison } from './state/compare.js';
import { createShareLink } from './state/link/index.js';
import { createCompareUi } from './ui/compare.js';
import { createInfoCompare } from './ui/info-compare.js';
import { createChannelList } from './ui/channels.js';
import { installDrop, installFilePicker } from './ui/drop.js';
import { createExport } from './ui/export.js';
import { createFileInfo } from './ui/file-info.js';
import { createHelp } from './ui/help.js';
import { createAngleConvention } from './ui/angle-convention.js';
import { createInfo } from './ui/info.js';
import { createInfoFiles } from './ui/info-files.js';
import { createInfoCycles } from './ui/info-cycles.js';
import { createInfoEvents } from './ui/info-events.js';
import { createEventBar } from './ui/event-bar.js';
import { createTimelineEvents } from './ui/timeline-events.js';
import { installKeyboard } from './ui/keyboard.js';
import { createNotice } from './ui/notice.js';
import { createOpener, isCancel } from './ui/open.js';
import { createPickActions } from './ui/pick-actions.js';
import { createPresentation } from './ui/present.js';
import { createProgress } from './ui/progress.js';
import { installShare } from './ui/share.js';
import { createTabs } from './ui/tabs.js';
import { createToast } from './ui/toast.js';
import { createTransport } from './ui/transport.js';
import { createRangeSnap } from './ui/range-snap.js';
import { createViewTools } from './ui/view-tools.js';
import { createWarnings } from './ui/warnings.js';

const DEMO_URL = './demo/gimbal-aircraft_6D.tsv';

const store = createStore();
const playhead = createPlayhead();
const notice = createNotice($('#notice'));
const progress = createProgress($('#progress'));
const toast = createToast($('#toast'));

const comparison = createComparison({ store }); // a second trial compared (state/compare.js)
const viewportNote = $('#viewport-note');
const scene = createScene($('#viewport'), {
  store,
  playhead,
  comparison,
  onNotice: (text) => {
    viewportNote.textContent = text;
    viewportNote.hidden = false;
  },
});
const deriver = createDeriver({ store, notice });
const events = createEvents({ store }); // the open model's events: its files', detected, the user's (state/events.js)
createEmgOnsets({ store, events, warn: (text) => notice.show('No EMG onsets', text, 'info') }); // an envelope's onsets offered as detected events
const cycles = createCycles({ store, events, comparison }); // cycles between those events, series over % of cycle (state/cycles.js)
// Segments from markers as bodies of the model (state/segments.js): the view before a rebuild given
// back after it through the share link's (made below).
const segments = createSegments({ store, playhead, view: { save: () => urlState.saveView(), restore: (v) => urlState.restoreView(v) } });
const custom = createCustomPlots({ store, notice, deriver }); // plots the user builds (Channels: New plot…)
// The share link, made before the views on purpose: it acts on a capture after every listener
// (state/link/), so where it is made does not matter. compareUi and presentation: made below, called later.
const compareLink = { state: comparison, open: (src, o) => compareUi.open(src, o) };
const urlState = createShareLink({ store, playhead, notice, deriver, events, demoUrl: DEMO_URL, presenting: () => presentation.on && presentation.show, presentShow: (show) => presentation.setShow(show), custom, compare: compareLink, cycles, segments });
const plots = createPlots($('#panel-plots'), { store, playhead, events, comparison, angleConvention: createAngleConvention({ store, deriver }), custom, cycles });
const attachMesh = (id, file) => scene.attachMesh(id, file).catch((err) => (notice.show('No mesh attached', err.message, 'error'), Promise.reject(err)));
createChannelList($('#panel-channels'), { store, deriver, custom, segments, attachMesh: scene.available ? attachMesh : null });
createInfo($('#panel-info'), { store, playhead });
createInfoFiles($('#panel-info'), { store });
createInfoCompare($('#panel-info'), { store, playhead, comparison });
createInfoCycles($('#panel-info'), { store, cycles, plots });
createTransport($('#transport'), { store, playhead });
createRangeSnap($('#transport .range-form'), { playhead, cycles, events }); // the Range form's Snap row: a cycle, or the nearest events
createTimelineEvents($('#timeline-events'), { store, playhead, events });
const eventBar = createEventBar($('#transport'), { after: $('#timeline'), store, playhead, events }); // Add event, the pending group, the selected event
createInfoEvents($('#panel-info'), { store, playhead, events, actions: eventBar });
const viewTools = createViewTools({ store, scene, notice });
events.on('progression', (p) => viewTools.setProgression(p)); // Side and Front follow the walk
createPickActions($('#viewport'), { store, scene, deriver }); // distance and reference frame from a click in 3D
createFileInfo({ store });
createWarnings({ store, notice, tab: $('#tab-info') });
createTabs({ store, hint: $('#plot-hint') });
const presentation = createPresentation({
  button: $('#present-button'),
  themeButton: $('#theme-button'),
  focus: $('#present-focus'),
  plots,
  store,
  tools: { follow: $('#follow').closest('label'), more: $('#tool-more'), menu: $('#tool-more-menu'), close: viewTools.closeMenu },
  panel: $('#panel-plots'),
  cue: $('#more-below'),
  onChange: () => urlState.update(),
});
if (urlState.presentRequested) presentation.set(true); // a link cannot go fullscreen: no gesture
const exporter = createExport({ button: $('#export-button'), menu: $('#export-menu'), store, playhead, scene, plots, toast, notice, cycles, events });
installShare($('#share-button'), { urlState, toast });

// ?maxBytes=N lowers the size limit (never raises it past web/lib's default): for tests, and
// for a page that wants to refuse big files early.
const maxBytesParam = Number(new URLSearchParams(location.search).get('maxBytes'));
const opener = createOpener({
  maxBytes: maxBytesParam > 0 && maxBytesParam < 1.5e9 ? maxBytesParam : undefined,
  hasCapture: () => store.model !== null,
  notice,
  progress,
  onModel(model) {
    // Nothing to draw in 3D (analog, force, analysis exports): the plots take the whole page.
    // Set before the views build, so the 3D view frames the data at its real size.
    document.body.classList.toggle('no-3d', !model.has3d);
    // A new time base first, so no view sees an index past the new capture's end.
    playhead.setTimebase(model.capture.time);
    store.setModel(model);
  },
});
// Every opener funnels into open(); a failure is shown by the funnel, so callers may ignore it.
const open = (src) => opener.open(src).catch(() => null);
installFilePicker($('#open-button'), $('#file-input'), open);
const compareUi = createCompareUi({ after: $('#open-button'), viewport: $('#viewport'), comparison, store, playhead, notice });
installDrop($('#drop-overlay'), (src, how) => (how?.compare ? compareUi.open(src).catch(() => null) : open(src)));

const help = createHelp({ dialog: $('#help-dialog'), tasks: $('#help-tasks'), table: $('#help-keys'), button: $('#help-button'), close: $('#help-close') });
installKeyboard({
  playhead,
  scene,
  store,
  onEscape: () => {
    if (document.body.dataset.state === 'loading') opener.cancel();
    else if (exporter.closeMenu() || viewTools.closeMenu()) return; // an open menu first: Esc then leaves presentation
    else if (events.selected !== null) events.select(null); // a selected event: Esc lets it go
    else if (!notice.text && presentation.on) presentation.set(false);
    else notice.hide();
  },
  onHelp: help.toggle,
  onPresent: presentation.toggle,
  events: eventBar,
});

window.viewer = createViewerApi({ store, playhead, scene, plots, opener, comparison, compareUi, urlState, exporter, notice, deriver, presentation, custom, cycles, events, eventBar, segments });

const first = urlState.initialSource();
opener.open(first).catch((err) => {
  // A ?url= link that cannot be opened still leaves a working viewer: the demo opens behind the
  // message, and the address keeps the link, so a reload tries it again.
  const fromQuery = [].concat(first).includes(new URLSearchParams(location.search).get('url'));
  if (fromQuery && !store.model && !isCancel(err)) opener.open(DEMO_URL, { quiet: true }).catch(() => null);
});

// Offline: the service worker (dist/sw.js, written by vite.config.js) in built pages on http(s).
if (import.meta.env.PROD && 'serviceWorker' in navigator && /^https?:$/.test(location.protocol)) {
  navigator.serviceWorker.register('./sw.js').catch((err) => console.warn('[viewer] no offline support:', err));
}
