// What the browser extension's tests (tests/e2e/extension*.test.mjs) share:
// headless Chromium with the unpacked extension loaded, its service worker,
// waiting for a condition, and the cursor's state on a page, which is read
// from the extension (nothing of it is in the page's DOM).

import { closeSync, mkdtempSync, openSync, readFileSync, rmSync, writeSync } from 'node:fs';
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

/**
 * `src` (YUV4MPEG2, C420) played once for each shift [dx, dy] of `shifts`,
 * one after the other, every frame's picture moved by that many px (even,
 * so that the chroma planes move by whole samples), the edges repeated,
 * written to `out`: the tip rests where each shift puts it in turn.
 */
export function shiftClip(src, out, shifts) {
  const data = readFileSync(src);
  const headerEnd = data.indexOf(0x0a);
  const header = data.subarray(0, headerEnd).toString();
  const w = Number(/ W(\d+)/.exec(header)[1]);
  const h = Number(/ H(\d+)/.exec(header)[1]);
  const frameBytes = w * h * 1.5;
  const fd = openSync(out, 'w');
  writeSync(fd, data.subarray(0, headerEnd + 1));
  for (const [dx, dy] of shifts) {
    const planes = [
      [w, h, dx, dy],
      [w / 2, h / 2, dx / 2, dy / 2],
      [w / 2, h / 2, dx / 2, dy / 2],
    ];
    let at = headerEnd + 1;
    while (at < data.length) {
      const mark = data.indexOf(0x0a, at);
      writeSync(fd, data.subarray(at, mark + 1));
      at = mark + 1;
      const frame = Buffer.alloc(frameBytes);
      let offset = 0;
      for (const [pw, ph, sx, sy] of planes) {
        for (let y = 0; y < ph; y++) {
          const from = Math.min(ph - 1, Math.max(0, y - sy));
          for (let x = 0; x < pw; x++) {
            const fx = Math.min(pw - 1, Math.max(0, x - sx));
            frame[offset + y * pw + x] = data[at + offset + from * pw + fx];
          }
        }
        offset += pw * ph;
      }
      writeSync(fd, frame);
      at += frameBytes;
    }
  }
  closeSync(fd);
}

/**
 * Where the cursor rests on `page` (its moves the same to a pixel over a
 * second), in the page's CSS px; the page keeps its last pointermove's
 * place in window.__at.
 */
export async function restingAt(page) {
  return until(
    'the cursor to rest',
    async () => {
      const a = await page.evaluate(() => window.__at);
      await sleep(1000);
      const b = await page.evaluate(() => window.__at);
      return a && b && Math.hypot(a.x - b.x, a.y - b.y) < 1 ? b : null;
    },
    30000,
  );
}

/** The extension's settings with the absolute mapping (and everything else as by default), and `more`. */
export async function absoluteMapping(sw, more = {}) {
  await sw.evaluate(async (m) => {
    const { settings = {} } = await chrome.storage.local.get('settings');
    await chrome.storage.local.set({ settings: { ...settings, mapping: 'absolute', ...m } });
  }, more);
}

/**
 * The shift [dx, dy] (camera px, even) that moves the "hold" clip's tip
 * from where it rests on the page (`rest`, CSS px) to the middle of `box`
 * (client px), with the absolute mapping of a mirrored 640 × 480 camera
 * over a page of `viewport`: (W − 1) / (w − 1) camera px a page px, the x
 * against the camera's.
 */
export function shiftOnto(rest, box, viewport) {
  const [w, h] = [640, 480];
  const even = (v) => 2 * Math.round(v / 2);
  const target = { x: box.x + box.width / 2, y: box.y + box.height / 2 };
  return [even((-(target.x - rest.x) * (w - 1)) / (viewport.width - 1)), even(((target.y - rest.y) * (h - 1)) / (viewport.height - 1))];
}
