// A link hash's parameters as written (before any %-decoding), for values whose separators
// (',' ':') may also stand encoded inside a name: rawParams('#a=1&b=x%2Cy&b=z', 'b') is
// ['x%2Cy', 'z'].
export const rawParams = (hash, key) =>
  String(hash ?? '')
    .replace(/^#/, '')
    .split('&')
    .filter((kv) => kv.startsWith(`${key}=`))
    .map((kv) => kv.slice(key.length + 1));
