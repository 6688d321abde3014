// A local file's identity for share links: SHA-256 of the whole file up to 64 MiB; above that, of
// the first and last MiB plus the size (a GB would take seconds). Without crypto.subtle (a
// plain-http host) FNV-1a of the same bytes. The first 128 bits (FNV: 64), in hex.
const FULL_HASH_LIMIT = 64 * 1024 * 1024;
const MIB = 1024 * 1024;

function hex(buf, bytes = 16) {
  return [...new Uint8Array(buf).slice(0, bytes)].map((b) => b.toString(16).padStart(2, '0')).join('');
}

function fnv1a(bytes) {
  // Two independent 32-bit FNV-1a lanes (different offsets) make 64 bits; enough to tell files apart.
  let a = 0x811c9dc5;
  let b = 0x01000193 ^ 0x5bd1e995;
  for (let i = 0; i < bytes.length; i++) {
    a = Math.imul(a ^ bytes[i], 0x01000193);
    b = Math.imul(b ^ bytes[i], 0x01000193) ^ (b >>> 13);
  }
  return (a >>> 0).toString(16).padStart(8, '0') + (b >>> 0).toString(16).padStart(8, '0');
}

// 's256:<hex>' (whole file), 'q256:<hex>' (first + last MiB + size) or 'fnv:<hex>'.
export async function fileHash(blob) {
  const whole = blob.size <= FULL_HASH_LIMIT;
  let bytes;
  if (whole) bytes = new Uint8Array(await blob.arrayBuffer());
  else {
    const head = new Uint8Array(await blob.slice(0, MIB).arrayBuffer());
    const tail = new Uint8Array(await blob.slice(blob.size - MIB).arrayBuffer());
    const size = new TextEncoder().encode(String(blob.size));
    bytes = new Uint8Array(head.length + tail.length + size.length);
    bytes.set(head, 0);
    bytes.set(tail, head.length);
    bytes.set(size, head.length + tail.length);
  }
  if (globalThis.crypto?.subtle) return `${whole ? 's256' : 'q256'}:${hex(await crypto.subtle.digest('SHA-256', bytes))}`;
  return `fnv:${fnv1a(bytes)}`;
}
