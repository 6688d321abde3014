// Drag and drop anywhere on the page: the overlay shows while files are dragged over it, and the
// first dropped file is handed to onFile.
export function installDrop(overlay, onFile) {
  let dragDepth = 0;
  const hasFiles = (e) => [...(e.dataTransfer?.types ?? [])].includes('Files');
  window.addEventListener('dragenter', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    dragDepth++;
    overlay.hidden = false;
  });
  window.addEventListener('dragover', (e) => {
    if (!hasFiles(e)) return;
    e.preventDefault();
    e.dataTransfer.dropEffect = 'copy';
  });
  window.addEventListener('dragleave', (e) => {
    if (!hasFiles(e)) return;
    dragDepth = Math.max(0, dragDepth - 1);
    if (dragDepth === 0) overlay.hidden = true;
  });
  window.addEventListener('drop', (e) => {
    const taken = e.defaultPrevented; // by a drop target of its own (a mesh on a body's row)
    e.preventDefault();
    dragDepth = 0;
    overlay.hidden = true;
    if (taken) return;
    const file = e.dataTransfer?.files?.[0];
    if (file) onFile(file);
  });
}

// The Open file button and its hidden file input.
export function installFilePicker(button, input, onFile) {
  button.addEventListener('click', () => input.click());
  input.addEventListener('change', () => {
    const file = input.files?.[0];
    if (file) onFile(file);
    input.value = '';
  });
}
