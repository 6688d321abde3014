// Keyboard shortcuts (SHORTCUTS, also the help's list) and the gestures the help describes. Keys are
// ignored while typing in a text field or choosing in a list, and while a dialog is open.
import { gapItems, gapStartFrom, gapStarts } from '../state/gaps.js';

export const SHORTCUTS = [
  ['Space', 'Play / pause'],
  ['← →', 'Previous / next frame (Shift: 10 frames)'],
  ['Home End', 'First / last frame'],
  ['PageDown PageUp', 'A presenter\'s clicker: play / pause; back to the start (of the range)'],
  ['[ ]', 'Slower / faster'],
  ['L', 'Loop on / off'],
  ['G', 'Next gap (Shift: previous) of the followed item, else of the plotted ones'],
  ['E', 'Add an event at the playhead (named as the last one)'],
  ['Delete Backspace', 'Delete the selected event'],
  ['Ctrl+Z ⌘Z', 'Undo the last edit of the events'],
  ['F', 'Frame the data in the 3D view'],
  ['P', 'Presentation mode on / off (large type, fullscreen)'],
  ['Esc', 'Cancel an open in progress, dismiss a message, leave presentation'],
  ['?', 'This help'],
];

export const GESTURES = [
  ['3D view', 'Drag to orbit, right-drag or two fingers to pan, wheel or pinch to zoom, double-click to frame'],
  ['3D view', 'Point at a body or marker for its name and position; click or tap it to plot it'],
  ['Plot', 'Click to seek, drag or Ctrl+wheel (pinch) to zoom a time range (Loop turns on: playback loops over it), Shift+wheel or a sideways swipe to pan it, double-click to reset'],
  ['Plot', 'Point at it for the time of the values in the headers'],
  ['Plot', 'Shift-drag, or drag with a finger, to scrub'],
  ['Timeline', 'Click or drag to scrub; the red marks are gaps (frames without tracking)'],
  ['Timeline', 'Click an event\'s mark to select it (rename it, set its side, delete it in the bar above); drag it to move it'],
  ['Legend', 'Click a channel name to hide or show it'],
];

const SLIDER_KEYS = new Set(['ArrowLeft', 'ArrowRight', 'ArrowUp', 'ArrowDown', 'Home', 'End', 'PageUp', 'PageDown']);

// Keys a focused control needs for itself: text fields and lists take everything, a range
// slider (the trail length) its arrows.
function typing(target, key) {
  if (!(target instanceof Element)) return false;
  if (target.tagName === 'INPUT' && target.type === 'range') return SLIDER_KEYS.has(key);
  if (target.isContentEditable) return true;
  if (target.tagName === 'TEXTAREA' || target.tagName === 'SELECT') return true;
  if (target.tagName === 'INPUT') {
    const type = target.type;
    return !['checkbox', 'radio', 'button', 'submit', 'reset', 'file'].includes(type);
  }
  return false;
}

// Seeks (paused) to the next (dir > 0) or previous gap start of the items the gaps follow.
function seekGap(store, playhead, dir) {
  const m = store.model;
  if (!m) return;
  const items = gapItems(m, store.settings.follow, store.isVisible);
  const row = gapStartFrom(gapStarts(m, items), playhead.index, dir);
  if (row < 0) return;
  playhead.pause();
  playhead.seekIndex(row);
}

// A list chosen from with the pointer gives the keys back to the page once chosen: otherwise Space
// would open it again and the arrows change it, until the 3D view was clicked. A list reached with
// Tab keeps them (its arrows and letters are how it is used from the keyboard).
function releaseChosenLists() {
  let pointed = null;
  document.addEventListener('pointerdown', (e) => (pointed = e.target instanceof Element ? e.target.closest('select') : null), true);
  document.addEventListener('keydown', () => (pointed = null), true);
  document.addEventListener(
    'change',
    (e) => {
      if (e.target === pointed && document.activeElement === pointed) pointed.blur();
      pointed = null;
    },
    true,
  );
}

// events: ui/event-bar.js's { add, removeSelected, undo } (E, Delete, Ctrl/Cmd+Z), or null.
export function installKeyboard({ playhead, scene, store, onEscape, onHelp, onPresent, events = null }) {
  releaseChosenLists();
  window.addEventListener(
    'keydown',
    (e) => {
      // Ctrl+Z (Cmd+Z) undoes an edit of the events, but never a text field's own typing.
      if (events && (e.ctrlKey || e.metaKey) && !e.altKey && !e.shiftKey && (e.key === 'z' || e.key === 'Z') && !typing(e.target, e.key)) {
        if (events.undo()) {
          e.preventDefault();
          e.stopPropagation();
        }
        return;
      }
      if (e.ctrlKey || e.metaKey || e.altKey || typing(e.target, e.key)) return;
      // A dialog (the help) takes the keys while it is open; Escape closes it natively.
      if (e.target instanceof Element && e.target.closest('dialog') && e.key !== '?') return;
      let handled = true;
      switch (e.key) {
        case 'Escape':
          onEscape?.();
          break;
        case ' ':
        case 'Spacebar':
          if (!e.repeat) playhead.toggle();
          break;
        case 'ArrowRight':
          playhead.step(e.shiftKey ? 10 : 1);
          break;
        case 'ArrowLeft':
          playhead.step(e.shiftKey ? -10 : -1);
          break;
        case 'Home':
          playhead.pause();
          playhead.seekIndex(0);
          break;
        case 'End':
          playhead.pause();
          playhead.seekIndex(playhead.times.length - 1);
          break;
        case 'PageDown': // a clicker's "next"
          if (!e.repeat) playhead.toggle();
          break;
        case 'PageUp': // a clicker's "previous": show it again from the start
          playhead.seek(playhead.range ? playhead.range[0] : playhead.times[0]);
          break;
        case ']':
          playhead.faster();
          break;
        case '[':
          playhead.slower();
          break;
        case 'l':
        case 'L':
          playhead.setLoop(!playhead.loop);
          break;
        case 'f':
        case 'F':
          scene.fit();
          break;
        case 'g':
        case 'G':
          seekGap(store, playhead, e.shiftKey ? -1 : 1);
          break;
        case 'p':
        case 'P':
          onPresent?.();
          break;
        case 'e':
        case 'E':
          if (!events || e.repeat) handled = false;
          else events.add().catch((err) => console.error('[viewer] no event added:', err));
          break;
        case 'Delete':
        case 'Backspace':
          handled = !!events?.removeSelected(); // nothing selected: the key is the page's
          break;
        case '?':
          onHelp?.();
          break;
        default:
          handled = false;
      }
      if (handled) {
        e.preventDefault();
        e.stopPropagation();
      }
    },
    true,
  );
  // A focused button or checkbox would also act on Space when it is released.
  window.addEventListener(
    'keyup',
    (e) => {
      if ((e.key === ' ' || e.key === 'Spacebar') && !typing(e.target, e.key)) e.preventDefault();
    },
    true,
  );
}
