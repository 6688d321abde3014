// The one message line (#notice): a heading and a sentence, as an error, a warning (the file
// opened, but what it shows may mislead) or information. `error` is the text only of an error.
export function createNotice(root) {
  const title = root.querySelector('.notice-title');
  const text = root.querySelector('.notice-text');
  root.querySelector('.notice-close').addEventListener('click', () => (root.hidden = true));
  const shown = () => (root.hidden ? '' : `${title.textContent} ${text.textContent}`.trim());
  return {
    // kind: 'error', 'warning' or 'info'.
    show(heading, sentence, kind = 'error') {
      title.textContent = heading;
      text.textContent = sentence;
      text.hidden = !sentence;
      root.dataset.kind = kind;
      root.hidden = false;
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
