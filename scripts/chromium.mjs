// The one way the tests and the benchmark start Debian's Chromium through playwright-core: the
// same quiet flags everywhere, plus the caller's (software WebGL for the viewer, --headless=new).
export const CHROMIUM = '/usr/bin/chromium';

// No sandbox (containers), nothing fetched or synced in the background, no first-run dialogs.
export const QUIET_ARGS = ['--no-sandbox', '--disable-background-networking', '--disable-component-update', '--disable-sync', '--no-first-run'];

// WebGL on the CPU (SwiftShader), for machines without a GPU.
export const SOFTWARE_WEBGL_ARGS = ['--use-angle=swiftshader', '--enable-unsafe-swiftshader'];

// The page composited on the CPU (the WebGL canvas still drawn by SwiftShader), for the e2e tests:
// with GPU compositing every page composited through SwiftShader, about 1.5 CPU s more per page
// load, and an open page cost 0.2 CPU s a second doing nothing (0.03 without). The benchmarks
// keep the default, to stay comparable with their earlier figures.
export const SOFTWARE_COMPOSITING_ARGS = ['--disable-gpu-compositing'];

// A headless Chromium with QUIET_ARGS and `args`; other options go to playwright's launch().
export async function launchChromium({ args = [], ...options } = {}) {
  const { chromium } = await import('playwright-core');
  return chromium.launch({ executablePath: CHROMIUM, args: [...QUIET_ARGS, ...args], ...options });
}
