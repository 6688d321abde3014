// Drag and drop anywhere on the page: the overlay shows while files are dragged over it. One
// dropped file is handed to onFile as it is; several files, or a folder (read through
// webkitGetAsEntry where the browser has it; its .tsv and .c3d files, in name order), as an array.
// onFile's second argument: { compare } (Alt or Shift held: open it to compare, ui/compare.js).
const TSV = /\.(tsv|c3d)$/i;

// Every file under a FileSystemEntry (a folder read in batches, as readEntries gives them).
async function entryFiles(entry) {
  if (entry.isFile) return [await new Promise((ok, fail) => entry.file(ok, fail))];
  if (!entry.isDirectory) return [];
  const reader = entry.createReader();
  const out = [];
  for (;;) {
    const batch = await new Promise((ok, fail) => reader.readEntries(ok, fail));
    if (!batch.length) break;
    for (const e of batch) out.push(...(await entryFiles(e)));
  }
  return out;
}

// The dropped files: a single File, an array of Files, or null for none.
async function droppedFiles(dataTransfer) {
  const files = [...(dataTransfer?.files ?? [])];
  const entries = [...(dataTransfer?.items ?? [])]
    .filter((it) => it.kind === 'file' && typeof it.webkitGetAsEntry === 'function')
    .map((it) => it.webkitGetAsEntry())
    .filter(Boolean);
  if (entries.some((e) => e.isDirectory)) {
    const all = [];
    for (const e of entries) {
      const found = await entryFiles(e);
      all.push(...(e.isDirectory ? found.filter((f) => TSV.test(f.name)).sort((a, b) => a.name.localeCompare(b.name)) : found));
    }
    return all.length ? all : null;
  }
  if (files.length > 1) return files;
  return files[0] ?? null;
}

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
    droppedFiles(e.dataTransfer)
      .then((f) => f && onFile(f, { compare: e.altKey || e.shiftKey }))
      .catch((err) => console.warn('[viewer] could not read the dropped folder:', err));
  });
}

// The Open file button and its hidden file input (several files chosen: one array).
export function installFilePicker(button, input, onFile) {
  button.addEventListener('click', () => input.click());
  input.addEventListener('change', () => {
    const files = [...(input.files ?? [])];
    if (files.length) onFile(files.length > 1 ? files : files[0]);
    input.value = '';
  });
}
