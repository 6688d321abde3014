// Vitest runs the JS API against the real wasm build (never a mock) in Node 20. The global setup
// builds web/lib/wasm when stale and the native CLI the tests compare against.
import { availableParallelism } from 'node:os';

export default {
  test: {
    include: ['tests/web/**/*.test.js'],
    globalSetup: ['tests/web/global-setup.js'],
    // At least two files at once: much of a file's time is spent waiting on its Worker, servers
    // or Chromium, so on two cores a second worker fills the idle one (Vitest's own default is
    // one fewer than the cores).
    maxWorkers: Math.max(2, availableParallelism() - 1),
    testTimeout: 60_000,
    hookTimeout: 300_000,
  },
};
