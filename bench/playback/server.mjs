// The viewer served for the benchmark: a vite build in a temporary folder under vite preview
// (or, with dev, the vite dev server), on a free port. Resolves to { url, close() }.
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import { join } from 'node:path';
import { build, createServer, preview } from 'vite';

export async function startViewer(root, { dev = false } = {}) {
  const configFile = join(root, 'vite.config.js');
  if (dev) {
    const server = await createServer({ configFile, logLevel: 'warn', server: { host: '127.0.0.1', port: 0 } });
    await server.listen();
    return { url: server.resolvedUrls.local[0], close: () => server.close() };
  }
  const outDir = mkdtempSync(join(tmpdir(), 'sixdof-bench-'));
  await build({ configFile, logLevel: 'warn', build: { outDir, emptyOutDir: true } });
  const server = await preview({ configFile, logLevel: 'warn', build: { outDir }, preview: { host: '127.0.0.1', port: 0, open: false } });
  return {
    url: server.resolvedUrls.local[0],
    close: async () => {
      await new Promise((ok) => server.httpServer.close(ok));
      rmSync(outDir, { recursive: true, force: true });
    },
  };
}
