// DOM helpers. Text goes in through textContent only: names and values are user text from files.
export const $ = (selector, root = document) => root.querySelector(selector);

export function el(tag, className, text) {
  const e = document.createElement(tag);
  if (className) e.className = className;
  if (text != null) e.textContent = text;
  return e;
}

// A canvas as a PNG Blob.
export const canvasPng = (canvas) =>
  new Promise((ok, fail) => canvas.toBlob((b) => (b ? ok(b) : fail(new Error('The picture could not be encoded.'))), 'image/png'));

// A form field: a <label class="className"> holding its text (a <span class="textClass">) and the
// control, so a click on the text reaches the control.
export function field(text, control, className = null, textClass = null) {
  const label = el('label', className);
  label.append(el('span', textClass, text), control);
  return label;
}
