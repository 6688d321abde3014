// What a capture was opened from: a URL (string or URL), or a local File/Blob the user gave.
export const isUrl = (source) => typeof source === 'string' || source instanceof URL;

export const isLocalFile = (source) => !!source && typeof source === 'object' && !(source instanceof URL) && 'size' in source;

// A URL as an absolute address (relative to this page); a File or Blob as it is.
export const absolute = (source) => (isUrl(source) ? new URL(String(source), location.href).href : source);

// The name to show for a source: a file's name, else the last part of a URL's path.
export function sourceName(source) {
  if (source && typeof source === 'object' && 'name' in source && source.name) return String(source.name);
  if (isUrl(source)) {
    try {
      const u = new URL(String(source), location.href);
      const last = u.pathname.split('/').filter(Boolean).pop();
      return last ? decodeURIComponent(last) : u.host || String(source);
    } catch {
      return String(source);
    }
  }
  return 'capture';
}

// The name to show while a source opens: a file's (a list of one: its file's), else "N files".
export function openingName(source) {
  if (!Array.isArray(source)) return sourceName(source);
  return source.length === 1 ? sourceName(source[0]) : `${source.length} files`;
}
