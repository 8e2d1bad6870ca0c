// What a page can see of the browser extension and do with it (issue 28,
// finding 3), as a hostile page would look, in one browser session:
//
//   1. installed but stopped: the page finds nothing (no element, attribute,
//      class, global or listener of the extension), fetches none of its
//      files by their chrome-extension:// URL, and an old-style command
//      (the `finger-mouse-extension` event) yields no event;
//   2. running on the page: the page sees the cursor's host and nothing
//      else (no attribute on it but its style, no class on its own
//      elements), gets the extension's events marked for isFingerMouseEvent,
//      and its own commands (the old name, guessed names) make no marked
//      event; the one residual (docs/extension.md): a page that replaced
//      EventTarget.prototype.addEventListener learns the channel and can
//      make the page-world script send events into itself;
//   3. the pointer leaves for another tab, then Stop: the page holds nothing
//      of the extension, and commands, the learned channels' included, do
//      nothing.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { listFiles } from '../../scripts/extension.mjs';
import { EXT, cursorOn, sendHtml, sleep, startSession, statusOf, until, untilAttached } from './extension_session.mjs';

const VIEWPORT = { width: 800, height: 600 };
const TYPES = ['pointerover', 'pointerenter', 'pointermove', 'pointerdown', 'pointerup', 'pointerout', 'mouseover', 'mousemove', 'mousedown', 'mouseup', 'click'];
/** Event types a page might try for the extension's commands (the first is the one before issue 28). */
const GUESSES = ['finger-mouse-extension', 'finger-mouse', 'fingermouse', 'finger-mouse-command', 'fm-command', 'fm', 'fm-frame', 'message'];

// The page watches from its first script on, as a page that wants to know
// would: every listener type registered on the window (through a replaced
// addEventListener), its globals, every mutation of its DOM after its own
// set-up, and every pointer and mouse event with whether it is marked
// (the own property isFingerMouseEvent reads) and where.
const DETECT = `<!doctype html><html lang="en"><head><meta charset="utf-8"><title>detect</title>
<script>
  window.__globals = Object.getOwnPropertyNames(window);
  window.__channels = [];
  const add = EventTarget.prototype.addEventListener;
  EventTarget.prototype.addEventListener = function (type, ...rest) {
    if (this === window && window.__watching) window.__channels.push(type);
    return add.call(this, type, ...rest);
  };
  window.__events = [];
  for (const type of ${JSON.stringify(TYPES)}) {
    window.addEventListener(type, (e) => window.__events.push({ type, fm: Object.hasOwn(e, 'fingerMouse'), x: e.clientX, y: e.clientY }), true);
  }
</script></head>
<body><button id="big">detect</button>
<script>
  document.body.style.margin = '0';
  document.getElementById('big').style.cssText = 'position: fixed; inset: 0; width: 100%; height: 100%;';
  window.__html = document.documentElement.outerHTML;
  window.__mutations = [];
  new MutationObserver((records) => {
    for (const r of records) {
      window.__mutations.push({ type: r.type, target: r.target.nodeName, attribute: r.attributeName,
        nodes: [...r.addedNodes, ...r.removedNodes].map((n) => n.nodeName) });
    }
  }).observe(document, { subtree: true, childList: true, attributes: true, characterData: true });
  window.__watching = true;
</script></body></html>`;

let session;
let sw;
let id;
let page;
let other;

before(async () => {
  // No Content-Security-Policy: nothing in the page keeps it from fetching a chrome-extension:// URL.
  session = await startSession((req, res) => sendHtml(res, req.url === '/other' ? '<!doctype html><title>other</title><p>another page</p>' : DETECT), { viewport: VIEWPORT });
  ({ sw, id } = session);
});

after(() => session?.close());

/** What the page holds that it did not make: new globals, listeners on the window, DOM mutations, and its HTML now (the cursor's host taken out) against after its set-up. */
const traces = () =>
  page.evaluate(() => {
    const clone = document.documentElement.cloneNode(true);
    for (const c of clone.querySelectorAll('finger-mouse-cursor')) c.remove();
    return {
      globals: Object.getOwnPropertyNames(window).filter((n) => !window.__globals.includes(n) && !n.startsWith('__')),
      channels: window.__channels,
      mutations: window.__mutations,
      html: clone.outerHTML === window.__html,
    };
  });

/** The page dispatches `type` commands, as page_world.js took them before issue 28: a move and a click at (x, y). */
const forge = (types, x, y) =>
  page.evaluate(
    ({ types, x, y }) => {
      for (const type of types) {
        for (const c of [{ op: 'move', x, y }, { op: 'perform', gesture: 'click', x, y }]) {
          document.dispatchEvent(new CustomEvent(type, { detail: JSON.stringify(c) }));
          window.dispatchEvent(new CustomEvent(type, { detail: JSON.stringify(c) }));
        }
      }
    },
    { types, x, y },
  );
const eventsAt = (x, y) => page.evaluate(({ x, y }) => window.__events.filter((e) => e.x === x && e.y === y), { x, y });

test('installed but stopped, a page cannot tell the extension is there', async () => {
  page = await session.openPage('/detect');
  await page.bringToFront();
  // The content script runs at document_idle, at the latest just after load.
  await sleep(500);
  assert.deepEqual(await traces(), { globals: [], channels: [], mutations: [], html: true });
  // No file of the extension can be fetched by a page: none is web-accessible.
  const files = listFiles(EXT);
  assert.ok(files.includes('content.js') && files.includes('manifest.json'));
  const fetched = await page.evaluate(
    (urls) => Promise.all(urls.map((u) => fetch(u).then((r) => `${u}: ${r.status}`, () => null))),
    files.map((f) => `chrome-extension://${id}/${f}`),
  );
  assert.deepEqual(fetched.filter(Boolean), [], 'files a page could fetch');
  // A command of the old page-world script, and guessed ones: no event at all.
  await forge(GUESSES, 101.5, 102.5);
  await sleep(300);
  assert.deepEqual(await page.evaluate(() => window.__events), []);
  assert.deepEqual((await traces()).mutations, []);
});

test('while it runs, the page sees the cursor and gets marked events, and its own commands make none', async () => {
  await sw.evaluate(() => globalThis.fingerMouse.start());
  await until('the pointer to start', async () => (await statusOf(sw)).phase === 'on');
  await untilAttached(sw, page, 30);
  // The extension's own events reach the page, marked.
  await until('marked moves', () => page.evaluate(() => window.__events.some((e) => e.type === 'pointermove' && e.fm)));
  // Of the extension, the page holds the cursor's host, with nothing on it but its style.
  const t = await traces();
  assert.deepEqual(t.globals, []);
  assert.equal(t.html, true, 'nothing but the cursor’s host was added or changed');
  assert.deepEqual(t.mutations.filter((m) => !(m.target === 'FINGER-MOUSE-CURSOR' || m.nodes.every((n) => n === 'FINGER-MOUSE-CURSOR'))), []);
  assert.deepEqual(await page.evaluate(() => document.querySelector('finger-mouse-cursor').getAttributeNames()), ['style']);
  assert.deepEqual(await page.evaluate(() => [...document.querySelectorAll('[class]')].map((e) => e.className)), [], 'no class on the page’s elements');
  // Commands the page dispatches, on the old name and guessed ones: no event marked or not at their place.
  await forge(GUESSES, 103.5, 104.5);
  await sleep(300);
  assert.deepEqual(await eventsAt(103.5, 104.5), []);
  // The residual: this page replaced addEventListener before the pointer came,
  // so it saw the channel the page-world script listens on, and through it can
  // have that script send events into this same page (which its own scripts
  // could send anyway); nothing reaches the extension.
  assert.equal(t.channels.length, 1, 'one listener, on the channel');
  assert.match(t.channels[0], /^[0-9a-f]{8}-[0-9a-f]{4}-4[0-9a-f]{3}-[89ab][0-9a-f]{3}-[0-9a-f]{12}$/, 'a random UUID');
  assert.doesNotMatch(await page.content(), new RegExp(t.channels[0]));
  await forge(t.channels, 105.5, 106.5);
  await until('the residual: events at the place the page chose', async () => (await eventsAt(105.5, 106.5)).length > 0, 2000);
});

test('when the pointer leaves the page and when it stops, nothing of the extension is left there and commands do nothing', async () => {
  other = await session.openPage('/other');
  await other.bringToFront();
  await until('the other page to get frames', async () => (await cursorOn(sw, other)).frames >= 10);
  await until('the page-world script to detach', async () => !(await cursorOn(sw, page)).attached);
  await sleep(200);
  const left = await traces();
  assert.equal(left.html, true);
  assert.equal(await page.evaluate(() => document.querySelector('finger-mouse-cursor')), null, 'the cursor’s host removed');
  await page.evaluate(() => (window.__events = []));
  await forge([...GUESSES, ...left.channels], 107.5, 108.5);
  await sleep(300);
  assert.deepEqual(await page.evaluate(() => window.__events), [], 'no command does anything, the learned channel’s neither');

  // Back on the page (a new injection, a new channel), then Stop.
  await page.bringToFront();
  await until('the page-world script to attach again', async () => (await cursorOn(sw, page)).attached);
  const channels = (await traces()).channels;
  assert.equal(channels.length, 2);
  assert.notEqual(channels[1], channels[0], 'a new channel for each injection');
  await sw.evaluate(() => globalThis.fingerMouse.stop());
  assert.equal((await statusOf(sw)).phase, 'stopped');
  await until('the page-world script to detach', async () => !(await cursorOn(sw, page)).attached);
  await sleep(200);
  const stopped = await traces();
  assert.equal(stopped.html, true);
  assert.deepEqual(stopped.globals, []);
  assert.equal(await page.evaluate(() => document.querySelector('finger-mouse-cursor')), null);
  await page.evaluate(() => (window.__events = []));
  await forge([...GUESSES, ...channels], 109.5, 110.5);
  await sleep(300);
  assert.deepEqual(await page.evaluate(() => window.__events), []);
  for (const p of [other]) assert.equal(await p.evaluate(() => document.querySelector('finger-mouse-cursor')), null);
});
