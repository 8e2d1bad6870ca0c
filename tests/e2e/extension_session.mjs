// What the browser extension's tests (tests/e2e/extension*.test.mjs) share:
// headless Chromium with the unpacked extension loaded, its service worker,
// waiting for a condition, and the cursor's state on a page, which is read
// from the extension (nothing of it is in the page's DOM).

import { mkdtempSync, rmSync } from 'node:fs';
import http from 'node:http';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { launchChromium } from './browser.mjs';
import { ROOT, clip as writeClip } from './helpers.mjs';

// FINGER_MOUSE_EXTENSION: another unpacked build to test (default: the build's).
export const EXT = process.env.FINGER_MOUSE_EXTENSION ? path.resolve(process.env.FINGER_MOUSE_EXTENSION) : path.join(ROOT, 'dist', 'extension');

/**
 * Headless Chromium (Playwright context) with the extension loaded: {context,
 * sw (its service worker), id (the extension's id)}. `fakeVideo`: the clip
 * the fake camera plays; other options go to launchChromium.
 */
export async function launchExtension({ extraArgs = [], ...options } = {}) {
  const context = await launchChromium({ ...options, extraArgs: ['--headless=new', `--disable-extensions-except=${EXT}`, `--load-extension=${EXT}`, ...extraArgs] });
  const sw = context.serviceWorkers()[0] ?? (await context.waitForEvent('serviceworker'));
  return { context, sw, id: new URL(sw.url()).host };
}

/**
 * What each extension test file starts with: a temporary folder holding
 * the "hold" clip (the tip moves, then rests for 4 s), an HTTP server on
 * 127.0.0.1 answering with `handler(req, res)`, and Chromium with the
 * extension, its fake camera playing the clip. Resolves with {context, sw,
 * id, port, base (the server's http://127.0.0.1:port), openPage(url),
 * openPopup(), close()}; close() ends all three. `clip(tmp)` makes another
 * clip in the folder (its `file` is played instead).
 */
export async function startSession(handler, { viewport, clip = (tmp) => writeClip(tmp, 'hold') } = {}) {
  const tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-extension-'));
  const server = http.createServer(handler);
  let context = null;
  const close = async () => {
    await context?.close();
    if (server.listening) await new Promise((r) => server.close(r));
    rmSync(tmp, { recursive: true, force: true });
  };
  try {
    const played = clip(tmp);
    await new Promise((r) => server.listen(0, '127.0.0.1', r));
    const launched = await launchExtension({ fakeVideo: played.file, viewport });
    context = launched.context;
    const { port } = server.address();
    const base = `http://127.0.0.1:${port}`;
    /** A new tab loaded with `url` (a path: on the server). */
    const openPage = async (url) => {
      const page = await context.newPage();
      await page.goto(url.startsWith('/') ? base + url : url, { waitUntil: 'load' });
      return page;
    };
    /** The popup, opened in a tab of its own (in the background once another tab comes to the front). */
    const openPopup = () => openPage(`chrome-extension://${launched.id}/popup.html`);
    return { ...launched, port, base, openPage, openPopup, close };
  } catch (e) {
    await close();
    throw e;
  }
}

/** Answers a request with the HTML page `body` (not cached), with `headers` too. */
export function sendHtml(res, body, headers = {}) {
  res.writeHead(200, { 'Content-Type': 'text/html; charset=utf-8', 'Cache-Control': 'no-store', ...headers });
  res.end(body);
}

/** Resolves with fn()'s first truthy value, polling every 100 ms; throws "timed out waiting for <what>". */
export async function until(what, fn, timeout = 15000) {
  const end = Date.now() + timeout;
  for (;;) {
    const v = await fn();
    if (v) return v;
    if (Date.now() > end) throw new Error(`timed out waiting for ${what}`);
    await new Promise((r) => setTimeout(r, 100));
  }
}

export const sleep = (ms) => new Promise((r) => setTimeout(r, ms));

/**
 * The cursor's state on `page` as its content script answers the service
 * worker `sw` (fm-cursor): frames drawn on that page, whether the cursor
 * shows, the pointer's status, the relay's median delay (relayMs), how long
 * the page-world script took to attach (attachMs) and whether it is
 * attached, and the click window's action, pressed and clickWindow (shown).
 */
export async function cursorOn(sw, page) {
  const all = await sw.evaluate(() => globalThis.fingerMouse.cursors());
  return all.find((c) => c.href === page.url()) ?? { frames: 0, shown: false, status: null, attached: false };
}

/** Waits until the pointer is on `page`: its page-world script attached and `frames` frames drawn there. */
export const untilAttached = (sw, page, frames = 10) =>
  until(`the pointer on ${page.url()}, its page-world script attached`, async () => {
    const c = await cursorOn(sw, page);
    return c.attached && c.frames >= frames;
  });

/** The service worker's status (globalThis.fingerMouse.status). */
export const statusOf = (sw) => sw.evaluate(() => ({ ...globalThis.fingerMouse.status }));

/**
 * Runs code in the extension's content script on `page` (its isolated
 * world, found through the DevTools protocol): `run(fn, arg)` evaluates
 * `fn(arg)` there and resolves with its (awaited) value. The context is the
 * page's document at the time of the call.
 */
export async function contentScriptOf(context, page, id) {
  const cdp = await context.newCDPSession(page);
  const contexts = [];
  cdp.on('Runtime.executionContextCreated', (e) => contexts.push(e.context));
  await cdp.send('Runtime.enable');
  const world = await until('the content script’s world', () => contexts.find((c) => c.origin === `chrome-extension://${id}` && c.auxData?.type === 'isolated'), 5000);
  return async (fn, arg) => {
    const r = await cdp.send('Runtime.evaluate', { contextId: world.id, expression: `(${fn})(${JSON.stringify(arg)})`, awaitPromise: true, returnByValue: true });
    if (r.exceptionDetails) throw new Error(`in the content script: ${r.exceptionDetails.exception?.description ?? r.exceptionDetails.text}`);
    return r.result.value;
  };
}
