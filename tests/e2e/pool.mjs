// Browser contexts kept between tests: a test's context.close() hands its context and first page
// back, cleaned, and the next test asking for a context with the same options gets them. A page
// loaded in a context that already loaded the viewer takes about half the CPU of one in a new
// context (measured: 2.8-3.4 CPU s against 5.4-6.5, the demo to ready plus 3 s, from a new
// context; the renderer process, the HTTP cache and V8's code cache are kept), and the browser
// tests are CPU-bound on 2 cores.
//
// What a test may change is undone before its context is reused, or the context is not reused:
//   - the page's listeners and routes, the context's routes, permissions, offline, cookies;
//   - the origin's localStorage, sessionStorage, IndexedDB and Cache Storage;
//   - extra pages (closed), then the page goes to about:blank; the next test's viewport is set on
//     its page (contexts are kept by the options a page cannot change: touch, scale, ...), and
//     every kept context accepts downloads (a test that asks for none makes none);
//   - init scripts, exposed functions and emulated media cannot be undone: a context that had any
//     is closed for real.
// Service workers would outlive a cleaning, so a context is pooled only when it blocks them: a
// test that gives no serviceWorkers option gets 'block' (none of those needs one), and one that
// asks for 'allow' (the offline tests) gets a context of its own, closed for real.
import { inspect } from 'node:util';

const MAX_IDLE = 4; // contexts kept while no test uses them (each holds a renderer process)
const DEFAULT_VIEWPORT = { width: 1280, height: 720 }; // Playwright's, where a test gives none
const RESET_MS = 15_000;

function withTimeout(promise, ms) {
  let timer;
  return Promise.race([
    promise.finally(() => clearTimeout(timer)),
    new Promise((_, fail) => {
      timer = setTimeout(() => fail(new Error(`context reset timed out after ${ms / 1000} s`)), ms);
    }),
  ]);
}

const CLEAR_STORAGE = async () => {
  localStorage.clear();
  sessionStorage.clear();
  if (indexedDB.databases) for (const d of await indexedDB.databases()) indexedDB.deleteDatabase(d.name);
  if (self.caches) for (const k of await caches.keys()) await caches.delete(k);
};

// A pool over `browser`; pool.browser is what tests get as ctx.browser. pool.stats() says how
// many contexts were made and how many reused.
export function contextPool(browser) {
  const idle = []; // { key, context, page }
  let made = 0;
  let reused = 0;

  async function reallyClose(entry) {
    await entry.context.close().catch(() => {});
  }

  // Cleans `entry` for the next test; false when it cannot be reused.
  async function reset(entry) {
    const { context, page, options } = entry;
    if (entry.tainted || entry.closed || page.isClosed()) return false;
    for (const p of context.pages()) if (p !== page) await p.close();
    page.removeAllListeners();
    for (const type of context.eventNames()) if (type !== 'close') context.removeAllListeners(type);
    await page.unrouteAll({ behavior: 'ignoreErrors' });
    await context.unrouteAll({ behavior: 'ignoreErrors' });
    await context.clearPermissions();
    await context.setOffline(false);
    await context.clearCookies();
    if (/^https?:/.test(page.url())) await page.evaluate(CLEAR_STORAGE);
    await page.goto('about:blank');
    return true;
  }

  async function release(entry) {
    let ok = false;
    try {
      ok = await withTimeout(reset(entry), RESET_MS);
    } catch {
      ok = false;
    }
    if (!ok) return reallyClose(entry);
    idle.push(entry);
    while (idle.length > MAX_IDLE) await reallyClose(idle.shift());
  }

  // The facade a test sees: the real context, but close() gives it back, newPage() gives the kept
  // page first, and what cannot be undone marks it.
  function facade(entry) {
    let handedOut = false;
    entry.facade = new Proxy(entry.context, {
      get(target, prop) {
        if (prop === 'close') return () => (entry.released ? Promise.resolve() : ((entry.released = true), release(entry)));
        if (prop === 'newPage') {
          return async () => {
            if (!handedOut && !entry.page.isClosed()) {
              handedOut = true;
              return taintingPage(entry);
            }
            const page = await target.newPage(); // at the context's first viewport: this test's
            await page.setViewportSize(entry.viewport);
            return page;
          };
        }
        if (prop === 'addInitScript' || prop === 'exposeBinding' || prop === 'exposeFunction') entry.tainted = true;
        const v = Reflect.get(target, prop, target);
        return typeof v === 'function' ? v.bind(target) : v;
      },
    });
    return entry.facade;
  }

  // The kept page as a test sees it: page.context() is the facade (its pages get the test's
  // viewport, its close() gives it back).
  function taintingPage(entry) {
    return new Proxy(entry.page, {
      get(target, prop) {
        if (prop === 'addInitScript' || prop === 'exposeBinding' || prop === 'exposeFunction' || prop === 'emulateMedia') entry.tainted = true;
        if (prop === 'context') return () => entry.facade;
        const v = Reflect.get(target, prop, target);
        return typeof v === 'function' ? v.bind(target) : v;
      },
    });
  }

  const pooled = {
    async newContext(options = {}) {
      if (options.serviceWorkers === 'allow') return browser.newContext(options);
      // Contexts differ by what a page cannot change (touch, scale, downloads...); the viewport is
      // set on the kept page as each test asks (Playwright's default 1280x720 where it does not).
      const { viewport = DEFAULT_VIEWPORT, ...rest } = options;
      const opts = { acceptDownloads: true, ...rest, serviceWorkers: 'block' };
      const key = inspect(opts, { sorted: true, depth: 5 });
      const i = idle.findIndex((e) => e.key === key);
      let entry;
      if (i >= 0) {
        entry = idle.splice(i, 1)[0];
        entry.released = false;
        reused++;
      } else {
        const context = await browser.newContext({ ...opts, viewport });
        const page = await context.newPage();
        entry = { key, context, page, options: opts, tainted: false, closed: false, released: false };
        context.once('close', () => {
          entry.closed = true;
        });
        made++;
      }
      entry.viewport = viewport;
      await entry.page.setViewportSize(viewport);
      return facade(entry);
    },
  };

  return {
    browser: new Proxy(browser, {
      get(target, prop) {
        if (prop === 'newContext') return pooled.newContext;
        const v = Reflect.get(target, prop, target);
        return typeof v === 'function' ? v.bind(target) : v;
      },
    }),
    stats: () => ({ made, reused }),
    async close() {
      while (idle.length) await reallyClose(idle.shift());
    },
  };
}
