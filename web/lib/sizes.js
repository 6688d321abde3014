// Byte sizes as text, in decimal units (as file managers and browsers show sizes), in two forms:
// formatBytes for sentences (the reader's errors), fixedBytes for figures that change in place
// (the viewer's progress, a link's list of files).

const UNITS = ['bytes', 'kB', 'MB', 'GB', 'TB'];

// Three significant digits: 1500000000 -> "1.5 GB", 999 -> "999 bytes".
export function formatBytes(n) {
  let i = 0;
  let v = n;
  while (v >= 1000 && i < UNITS.length - 1) {
    v /= 1000;
    i += 1;
  }
  return i === 0 ? `${n} bytes` : `${Number(v.toPrecision(3))} ${UNITS[i]}`;
}

// Decimals fixed per unit: "1.50 GB", "1.5 MB", "30 kB", "12 B"; '' for anything that is not a size.
export function fixedBytes(n) {
  if (!(n >= 0)) return '';
  if (n >= 1e9) return `${(n / 1e9).toFixed(2)} GB`;
  if (n >= 1e6) return `${(n / 1e6).toFixed(1)} MB`;
  if (n >= 1e3) return `${(n / 1e3).toFixed(0)} kB`;
  return `${n} B`;
}
