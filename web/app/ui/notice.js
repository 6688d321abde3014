// The one message line (#notice): a heading and a sentence, as an error, a warning (the file
// opened, but what it shows may mislead) or information. `error` is the text only of an error.
// It floats over the workspace below the 3D toolbar (never over its buttons), placed when shown
// and when the window changes size.
const GAP_PX = 8;

// Moves the notice below the 3D toolbar where the toolbar reaches lower than the notice's top
// in the stylesheet (the top bar's height differs by screen and mode).
function place(root) {
  root.style.top = '';
  const tools = document.querySelector('.view-tools');
  if (root.hidden || !tools || tools.offsetParent === null) return;
  const bottom = Math.max(...[...tools.children].filter((c) => c.offsetParent !== null).map((c) => c.getBoundingClientRect().bottom), 0);
  if (bottom + GAP_PX > root.getBoundingClientRect().top) root.style.top = `${Math.round(bottom + GAP_PX)}px`;
}

export function createNotice(root) {
  const title = root.querySelector('.notice-title');
  const text = root.querySelector('.notice-text');
  root.querySelector('.notice-close').addEventListener('click', () => (root.hidden = true));
  const shown = () => (root.hidden ? '' : `${title.textContent} ${text.textContent}`.trim());
  let frame = 0;
  const replace = () => {
    cancelAnimationFrame(frame);
    frame = requestAnimationFrame(() => place(root));
  };
  window.addEventListener('resize', replace);
  const tools = document.querySelector('.view-tools');
  if (tools) new ResizeObserver(replace).observe(tools); // wraps, or grows in presentation
  return {
    // kind: 'error', 'warning' or 'info'.
    show(heading, sentence, kind = 'error') {
      title.textContent = heading;
      text.textContent = sentence;
      text.hidden = !sentence;
      root.dataset.kind = kind;
      root.hidden = false;
      place(root);
    },
    hide() {
      root.hidden = true;
    },
    get text() {
      return shown();
    },
    get error() {
      return root.dataset.kind === 'error' ? shown() : '';
    },
  };
}
