// Vite: web/ is the root (web/index.html), public/ is served as-is (the demo capture),
// the build goes to dist/ with relative URLs so it works under any sub-path.
import { createHash } from 'node:crypto';
import { readdirSync, readFileSync, writeFileSync } from 'node:fs';
import { join, relative, sep } from 'node:path';
import { fileURLToPath } from 'node:url';

const here = (p) => fileURLToPath(new URL(p, import.meta.url));

// The page's Content-Security-Policy, put in the built index.html only (the dev server needs
// inline scripts and a websocket for hot reload).
const CSP =
  "default-src 'self'; script-src 'self' 'wasm-unsafe-eval'; worker-src 'self' blob:; " +
  "connect-src 'self' http: https:; img-src 'self' data: blob:; style-src 'self' 'unsafe-inline'; " +
  "media-src 'self' blob:; object-src 'none'; base-uri 'none'; form-action 'none'";

function filesUnder(dir) {
  return readdirSync(dir, { withFileTypes: true }).flatMap((e) => (e.isDirectory() ? filesUnder(join(dir, e.name)) : [join(dir, e.name)]));
}

// Writes dist/sw.js from web/sw.js: the list of every built file (relative, so the worker works
// under any sub-path) and a hash of their contents as the cache version. A new deploy with any
// changed byte gets a new cache; the old one is deleted when the new worker activates.
function serviceWorker() {
  let outDir;
  return {
    name: 'sixdof-service-worker',
    apply: 'build',
    configResolved(config) {
      outDir = config.build.outDir;
    },
    transformIndexHtml: {
      order: 'post',
      handler: () => [{ tag: 'meta', attrs: { 'http-equiv': 'Content-Security-Policy', content: CSP }, injectTo: 'head-prepend' }],
    },
    closeBundle() {
      const files = filesUnder(outDir)
        .map((f) => relative(outDir, f).split(sep).join('/'))
        .filter((f) => f !== 'sw.js' && !f.endsWith('.map'))
        .sort();
      const hash = createHash('sha256');
      for (const f of files) hash.update(f).update(readFileSync(join(outDir, f)));
      const list = ['./', ...files.map((f) => `./${f}`)];
      const src = readFileSync(here('./web/sw.js'), 'utf8')
        .replace('__SIXDOF_VERSION__', hash.digest('hex').slice(0, 16))
        .replace('__SIXDOF_FILES__', JSON.stringify(list));
      writeFileSync(join(outDir, 'sw.js'), src);
    },
  };
}

export default {
  root: here('./web'),
  publicDir: here('./public'),
  base: './',
  plugins: [serviceWorker()],
  appType: 'mpa', // a static viewer: unknown paths are 404s, not index.html
  build: {
    outDir: here('./dist'),
    emptyOutDir: true,
    target: 'es2022',
    chunkSizeWarningLimit: 1000,
  },
  worker: { format: 'es' },
  server: { host: '127.0.0.1', port: 5173, strictPort: false, fs: { allow: [here('.')] } },
  preview: { host: '127.0.0.1', port: 4173 },
  // The parser's wasm is fetched by web/lib at run time; do not pre-bundle it.
  optimizeDeps: {
    include: [
      'three',
      'three/examples/jsm/controls/OrbitControls.js',
      'three/examples/jsm/lines/LineSegments2.js',
      'three/examples/jsm/lines/LineSegmentsGeometry.js',
      'three/examples/jsm/lines/LineMaterial.js',
      'uplot',
      'mediabunny',
    ],
  },
};
