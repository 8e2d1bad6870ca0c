// The browser extension (dist/extension/, built by scripts/extension.mjs)
// loaded unpacked into headless Chromium, the fake camera playing the
// "hold" scene (the tip moves, then rests for 4 s). Each step goes on from
// the one before, in one browser, as a person would use it:
//
//   1. the popup (opened in a tab) starts the pointer; the popup's own tab
//      is an extension page, where no content script runs: paused, and the
//      popup says so
//   2. a page of the test's own: the cursor is drawn and a dwell clicks its
//      button; on a page that imports the package's isFingerMouseEvent, the
//      click window's other actions (double click chosen with the keyboard,
//      right click, a drag of a range slider) with their exact events, each
//      of which the page's own script tells from a real one; the pointer
//      stays through pushState, a hash change and replaceState
//   3. a second tab, brought to the front, takes the pointer over: only it
//      gets frames, the first tab's cursor is hidden; a navigation in it
//      keeps the pointer; a browser page (chrome://version) pauses it
//   4. Pause / Resume, the settings kept in chrome.storage, the keyboard
//      commands, a service worker stopped and started again
//   5. Stop: the camera tracks end and the offscreen document closes
//
// and, in a second browser whose camera is behind the permission prompt,
// the tab that asks for the camera.
//
// Which tab gets frames is read from the extension: each tab's content
// script answers the service worker with the frames it drew
// (extension_session.mjs, cursorOn), nothing of which is in the page; the
// service worker's state from globalThis.fingerMouse. What a page can see
// of the extension and do with it: extension_page.test.mjs.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import { createRequire } from 'node:module';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { watchPage } from './browser.mjs';
import { EXT, cursorOn, launchExtension, sendHtml, startSession, statusOf, until } from './extension_session.mjs';
import { ROOT, problems } from './helpers.mjs';

const AXE = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const VIEWPORT = { width: 1024, height: 640 };

// A button that fills the viewport: wherever the relative cursor rests, a
// dwell lands on it. Every click it gets is recorded with its isTrusted.
const PAGE = (title) => `<!doctype html><html lang="en"><meta charset="utf-8"><title>${title}</title>
<button id="big">${title}</button>
<script>
  document.body.style.margin = '0';
  document.getElementById('big').style.cssText = 'position: fixed; inset: 0; width: 100%; height: 100%; font-size: 2rem;';
  window.__clicks = [];
  window.__events = [];
  for (const type of ['pointerover', 'pointerenter', 'pointermove', 'pointerdown', 'pointerup', 'mouseover', 'mousemove', 'mousedown', 'mouseup', 'click']) {
    document.addEventListener(type, (e) => window.__events.push(type), true);
  }
  document.getElementById('big').addEventListener('click', (e) => window.__clicks.push({ trusted: e.isTrusted, x: e.clientX, y: e.clientY }));
</script></html>`;

// A page that imports the package's isFingerMouseEvent (served from js/) and
// records every event of the click model with what it says; `?range`: a
// range slider fills the viewport instead of a button.
const TYPES = ['pointerdown', 'mousedown', 'pointerup', 'mouseup', 'click', 'dblclick', 'contextmenu', 'auxclick', 'input', 'change', 'pointermove'];
const KINDS = (range) => `<!doctype html><html lang="en"><meta charset="utf-8"><title>kinds</title>
${range ? '<input id="big" type="range" min="0" max="1000" step="1" value="0" aria-label="Level">' : '<button id="big">kinds</button>'}
<script type="module">
  import { isFingerMouseEvent } from '/click_model.js';
  document.body.style.margin = '0';
  const big = document.getElementById('big');
  big.style.cssText = 'position: fixed; inset: 0; width: 100%; height: 100%; margin: 0; font-size: 2rem;';
  window.__log = [];
  for (const type of ${JSON.stringify(TYPES)}) {
    document.addEventListener(type, (e) => window.__log.push({
      type, fm: isFingerMouseEvent(e), button: e.button, buttons: e.buttons, detail: e.detail, x: e.clientX, value: big.value ?? null,
    }), true);
  }
  window.__ready = true;
</script></html>`;

let session;
let base;
let context;
let sw;
let id;
let popup;
const pages = {};
const logs = [];

before(async () => {
  session = await startSession(
    (req, res) => {
      if (req.url === '/click_model.js') {
        res.writeHead(200, { 'Content-Type': 'text/javascript', 'Cache-Control': 'no-store' });
        return res.end(readFileSync(path.join(ROOT, 'js/click_model.js')));
      }
      if (req.url.startsWith('/kinds')) return sendHtml(res, KINDS(req.url.includes('range')), { 'Content-Security-Policy': "default-src 'none'; script-src 'self' 'unsafe-inline'" });
      // A strict CSP, as many sites send: nothing may load or apply but the
      // page's own inline script (its styles are set through the CSSOM). The
      // cursor's style must not be refused.
      return sendHtml(res, PAGE(req.url.slice(1) || 'home'), { 'Content-Security-Policy': "default-src 'none'; script-src 'unsafe-inline'" });
    },
    { viewport: VIEWPORT },
  );
  ({ context, sw, id, base } = session);
});

after(() => session?.close());

const status = () => statusOf(sw);
const offscreenDocuments = () => sw.evaluate(() => chrome.runtime.getContexts({ contextTypes: ['OFFSCREEN_DOCUMENT'] }).then((c) => c.length));
const cursor = (page) => cursorOn(sw, page);
async function openPage(name) {
  const page = await context.newPage();
  logs.push(watchPage(page));
  await page.goto(`${base}/${name}`, { waitUntil: 'load' });
  pages[name] = page;
  return page;
}

test('the manifest asks for no more than it needs, and its CSP allows nothing remote', () => {
  const m = JSON.parse(readFileSync(path.join(EXT, 'manifest.json'), 'utf8'));
  assert.equal(m.manifest_version, 3);
  assert.deepEqual(m.permissions, ['offscreen', 'scripting', 'storage']);
  assert.deepEqual(m.host_permissions, ['<all_urls>']);
  assert.equal(m.web_accessible_resources, undefined);
  assert.equal(m.content_security_policy.extension_pages, "script-src 'self' 'wasm-unsafe-eval'; object-src 'self'");
  assert.deepEqual(Object.keys(m.commands).sort(), ['pause', 'toggle']);
});

test('the popup starts the pointer; on its own extension page the pointer pauses and the popup says why', async () => {
  popup = await context.newPage();
  const log = watchPage(popup);
  logs.push(log);
  await popup.goto(`chrome-extension://${id}/popup.html`);
  const start = popup.getByRole('button', { name: /^Start/ });
  const stop = popup.getByRole('button', { name: /^Stop/ });
  assert.equal(await stop.isDisabled(), true);
  await start.focus();
  await popup.keyboard.press('Enter');
  await until('the camera to start', async () => (await status()).phase === 'on');
  assert.equal(await offscreenDocuments(), 1);
  // The popup's tab is the active tab and no content script runs there.
  const s = await status();
  assert.equal(s.reachable, false);
  await until('the popup to say the pointer is paused here', async () => /^Paused on this page/.test(await popup.locator('#state').textContent()));
  // Start turned disabled, so the focus went to Stop, not to the page.
  assert.equal(await popup.evaluate(() => document.activeElement?.id), 'stop');
  assert.match(await popup.locator('#keys').textContent(), /Alt\+Shift\+M starts or stops, Alt\+Shift\+K pauses/);
  // The popup's own preview of the camera.
  await until('the preview to play', () => popup.evaluate(() => document.getElementById('preview').videoWidth > 0));
  // Every enabled control is reached with Tab, in order, and axe finds nothing at any impact.
  const order = [];
  const expected = ['pause', 'dwell', 'dwell-time', 'dwell-radius', 'dwell-cooldown', 'sound', 'cursor-size', 'cursor-color', 'cursor-contrast', 'confirm-submit', 'switch-click', 'mapping', 'mirror'];
  for (let i = 0; i < expected.length; i++) {
    await popup.keyboard.press('Tab');
    order.push(await popup.evaluate(() => document.activeElement?.id));
  }
  // ("Off on this site" is disabled: the active tab is the popup's own; the volume, with the sound off.)
  assert.deepEqual(order, expected, 'Tab from Stop (Start is disabled)');
  await popup.evaluate(AXE);
  const violations = await popup.evaluate(async () => (await globalThis.axe.run(document)).violations.map((v) => `${v.id}: ${v.help}`));
  assert.deepEqual(violations, []);
  assert.deepEqual(problems(log), []);
});

test('on a page of its own, the cursor follows the frames and a dwell clicks the button under it', async () => {
  const a = await openPage('first');
  await a.bringToFront();
  await until('the first page to get frames', async () => (await cursor(a)).frames >= 10);
  const s = await status();
  assert.equal(s.reachable, true);
  assert.deepEqual(s.viewport, VIEWPORT);
  await until('a dwell click on the button', () => a.evaluate(() => window.__clicks.length > 0), 20000);
  const [click] = await a.evaluate(() => window.__clicks);
  assert.equal(click.trusted, false, 'the click is the extension’s, not the browser’s');
  const events = await a.evaluate(() => window.__events);
  const upTo = events.slice(0, events.indexOf('click') + 1);
  // The package's click model: hover first, then a press and release as a mouse makes them.
  assert.ok(upTo.includes('pointerover') && upTo.includes('mouseover'), upTo.join(' '));
  assert.deepEqual(upTo.filter((t) => /down|up|click/.test(t)), ['pointerdown', 'mousedown', 'pointerup', 'mouseup', 'click']);
  assert.ok(click.x >= 0 && click.x < s.viewport.width && click.y >= 0 && click.y < s.viewport.height, `click at ${click.x}, ${click.y}`);
  assert.notDeepEqual([click.x, click.y], [0, 0], 'clientX/Y at the cursor, not the 0, 0 of element.click()');
  assert.match(await popup.locator('#state').textContent(), /^On: (following the fingertip|looking|the marker)/);
});

test('the pointer stays through history.pushState, a hash change and history.replaceState: frames keep coming, a dwell still clicks', async () => {
  // Chromium sends tabs.onUpdated 'loading' for each of these, though the
  // document and its content script stay (issue 28, finding 1).
  const a = pages.first;
  const navigations = {
    pushState: () => history.pushState({}, '', '/first/pushed'),
    hash: () => {
      location.hash = '#section';
    },
    replaceState: () => history.replaceState({}, '', '/first/replaced'),
  };
  for (const [name, navigate] of Object.entries(navigations)) {
    const from = (await cursor(a)).frames;
    await a.evaluate(navigate);
    await until(`frames after ${name}`, async () => (await cursor(a)).frames >= from + 30);
  }
  assert.equal(new URL(a.url()).pathname, '/first/replaced');
  const clicks = await a.evaluate(() => window.__clicks.length);
  await until('a dwell click after them', () => a.evaluate((n) => window.__clicks.length > n, clicks), 20000);
  assert.equal((await status()).reachable, true);
});

const actions = () => sw.evaluate(() => ({ ...globalThis.fingerMouse.actions }));
const log = (page) => page.evaluate(() => window.__log);
/** The events of the click model (not the moves), as `type:button:buttons:detail`. */
const sequence = (events) => events.filter((e) => e.type !== 'pointermove').map((e) => `${e.type}:${e.button ?? ''}:${e.buttons ?? ''}:${e.detail ?? ''}`);

test('the click window: a double click chosen with the keyboard, then a right click, as a mouse makes them, each event marked for the page', async () => {
  const k = await openPage('kinds');
  await k.waitForFunction(() => window.__ready === true);
  await k.bringToFront();
  await until('the kinds page to get frames', async () => (await cursor(k)).frames >= 10);
  // The click window is on the page, keyboard operable: Tab from the page's
  // button reaches its buttons (Click, then Double click); Enter chooses.
  await k.locator('#big').focus();
  await k.keyboard.press('Tab');
  await k.keyboard.press('Tab');
  await k.keyboard.press('Enter');
  await until('double click to be chosen', async () => (await actions()).action === 'double-click');
  assert.equal((await cursor(k)).action, 'double-click', 'the click window shows it');
  await k.evaluate(() => (window.__log = []));
  await until('a double click', async () => (await log(k)).some((e) => e.type === 'dblclick'), 20000);
  const dbl = await log(k);
  const upTo = dbl.slice(0, dbl.findIndex((e) => e.type === 'dblclick') + 1);
  assert.deepEqual(sequence(upTo), [
    'pointerdown:0:1:0', 'mousedown:0:1:1', 'pointerup:0:0:0', 'mouseup:0:0:1', 'click:0:0:1',
    'pointerdown:0:1:0', 'mousedown:0:1:2', 'pointerup:0:0:0', 'mouseup:0:0:2', 'click:0:0:2', 'dblclick:0:0:2',
  ]);
  // isFingerMouseEvent, the package's, called by the page's own script: true on every one.
  assert.deepEqual(upTo.filter((e) => !e.fm), [], 'every event is marked for the page world');
  assert.equal((await actions()).action, 'click', 'not sticky: back to a plain click');

  // A right click (chosen through the service worker's ClickWindow, as the window's button does).
  await sw.evaluate(() => globalThis.fingerMouse.choose('right-click'));
  await k.evaluate(() => (window.__log = []));
  await until('a right click', async () => (await log(k)).some((e) => e.type === 'auxclick'), 20000);
  const right = await log(k);
  const r = right.slice(0, right.findIndex((e) => e.type === 'auxclick') + 1);
  assert.deepEqual(sequence(r), ['pointerdown:2:2:0', 'mousedown:2:2:1', 'contextmenu:2:2:0', 'pointerup:2:0:0', 'mouseup:2:0:1', 'auxclick:2:0:1']);
  assert.deepEqual(r.filter((e) => !e.fm), []);

  // A page cannot use the page-world script's commands to reach the
  // extension: a forged press goes no further than its own page.
  await k.evaluate(() => document.dispatchEvent(new CustomEvent('finger-mouse-extension', { detail: JSON.stringify({ op: 'perform', gesture: 'press', x: 5, y: 5 }) })));
  assert.deepEqual(await actions(), { action: 'click', pressed: false, armed: false }, 'the extension’s click window is untouched');
});

test('the click window: a drag presses a range slider on one dwell, moves it, and releases it on the next', async () => {
  const k = pages.kinds;
  await k.goto(`${base}/kinds?range`, { waitUntil: 'load' });
  await k.waitForFunction(() => window.__ready === true);
  await until('the range page to get frames', async () => (await cursor(k)).frames >= 10);
  await sw.evaluate(() => globalThis.fingerMouse.choose('drag'));
  await k.evaluate(() => (window.__log = []));
  await until('the press', async () => (await actions()).pressed, 20000);
  assert.equal((await cursor(k)).pressed, true, 'the click window shows the held button');
  await until('the release', async () => (await log(k)).some((e) => e.type === 'pointerup'), 20000);
  await until('the click after it', async () => (await log(k)).some((e) => e.type === 'click'), 2000);
  const events = await log(k);
  const kinds = sequence(events).filter((t) => !/^(input|change)/.test(t));
  assert.deepEqual(kinds, ['pointerdown:0:1:0', 'mousedown:0:1:1', 'pointerup:0:0:0', 'mouseup:0:0:1', 'click:0:0:1']);
  // While held, the moves carry the button (buttons 1).
  const down = events.findIndex((e) => e.type === 'pointerdown');
  const up = events.findIndex((e) => e.type === 'pointerup');
  assert.ok(events.slice(down, up).filter((e) => e.type === 'pointermove').every((e) => e.buttons === 1));
  // The slider follows the cursor: its value is the release's place along
  // it (0 to 1000 across the viewport), with input events as it moved and
  // a change on the release when it changed.
  const release = events[up];
  const value = Number(await k.evaluate(() => document.getElementById('big').value));
  const expected = Math.round((release.x / VIEWPORT.width) * 1000);
  assert.ok(Math.abs(value - expected) <= 1, `value ${value}, cursor at ${release.x} px: ${expected}`);
  if (value !== 0) {
    assert.ok(events.some((e) => e.type === 'input' && e.fm), 'input events, marked');
    assert.deepEqual(events.filter((e) => e.type === 'change').map((e) => [Number(e.value), e.fm]), [[value, true]]);
  }
  assert.deepEqual(events.filter((e) => !e.fm), []);
  assert.deepEqual(await actions(), { action: 'click', pressed: false, armed: false });
  console.log(`# drag of a range slider: pressed at ${events[down].x.toFixed(0)} px, released at ${release.x.toFixed(0)} px: value ${value}`);
  await pages.first.bringToFront();
  await until('the first page to get frames again', async () => (await cursor(pages.first)).shown);
});

test('a second tab takes the pointer over when it becomes active, and keeps it across a navigation', async () => {
  const a = pages.first;
  const b = await openPage('second');
  await b.bringToFront();
  await until('the second page to get frames', async () => (await cursor(b)).frames >= 10);
  const before = await cursor(a);
  assert.equal(before.shown, false, 'the first tab’s cursor is hidden');
  await until('70 more frames on the second page', async () => (await cursor(b)).frames >= 80);
  const { relayMs, attachMs } = await cursor(b);
  console.log(`# relay from the offscreen document to the active tab's content script: median ${relayMs.toFixed(2)} ms over the last 64 frames`);
  console.log(`# the page-world script attached (fm-attach, executeScript, the answer) in ${attachMs.toFixed(1)} ms`);
  const later = await cursor(a);
  assert.equal(later.frames, before.frames, 'the first tab gets no frames once the second is active');
  // A navigation in the active tab: the new page's content script takes over.
  await b.goto(`${base}/third`, { waitUntil: 'load' });
  await until('the navigated page to get frames', async () => (await cursor(b)).frames >= 10);
  assert.equal(await b.title(), 'third');
  await until('the page-world script to attach to the new document', async () => (await cursor(b)).attached);
  // And back to the first tab: it gets the frames again.
  await a.bringToFront();
  await until('the first page to get frames again', async () => (await cursor(a)).frames > later.frames + 10);
  const back = await cursor(b);
  await new Promise((r) => setTimeout(r, 500));
  assert.equal((await cursor(b)).frames, back.frames, 'the second tab gets no frames once the first is active again');
  assert.equal((await cursor(b)).shown, false);
});

test('on a browser page (chrome://version) the pointer pauses and the popup says so; the next page resumes it', async () => {
  const a = pages.first;
  const browserPage = await context.newPage();
  await browserPage.goto('chrome://version');
  await browserPage.bringToFront();
  await until('the pointer to pause on the browser page', async () => !(await status()).reachable);
  await until('the popup to say so', async () => /^Paused on this page/.test(await popup.locator('#state').textContent()));
  assert.equal((await cursor(a)).shown, false);
  await browserPage.close();
  await a.bringToFront();
  const from = (await cursor(a)).frames;
  await until('the first page to get frames again', async () => (await cursor(a)).frames >= from + 10);
  assert.equal((await status()).reachable, true);
});

test('Pause in the popup holds the pointer on the page until Resume; the settings are kept in chrome.storage', async () => {
  const a = pages.first;
  const pause = popup.getByRole('button', { name: 'Pause' });
  await pause.click();
  assert.equal(await popup.getByRole('button', { name: 'Resume' }).getAttribute('aria-pressed'), 'true');
  await until('the cursor to show paused', async () => (await cursor(a)).status === 'paused');
  const held = await cursor(a);
  await until('10 more frames, all paused', async () => {
    const c = await cursor(a);
    assert.equal(c.status, 'paused');
    return c.frames >= held.frames + 10;
  });
  assert.match(await popup.locator('#state').textContent(), /^Paused: press Resume/);
  await popup.getByRole('button', { name: 'Resume' }).click();
  await until('the cursor to move again', async () => (await cursor(a)).status !== 'paused');
  // Settings: what the popup changes is kept, checked, and reaches the form again.
  await popup.locator('#dwell-time').fill('2000');
  await popup.locator('#dwell-time').dispatchEvent('change');
  await popup.getByLabel('Mapping').selectOption('absolute');
  await until('the settings to be kept', () =>
    sw.evaluate(async () => {
      const { settings } = await chrome.storage.local.get('settings');
      return settings?.dwellTime === 2000 && settings.mapping === 'absolute';
    }),
  );
  const clickWindow = async () => (await cursor(a)).clickWindow;
  assert.equal(await clickWindow(), true, 'the click window shows with dwell on');
  await popup.getByLabel('Click by holding still').uncheck();
  await until('the dwell time to be disabled with dwell off', () => popup.locator('#dwell-time').isDisabled());
  await until('the click window to hide with dwell off', async () => (await clickWindow()) === false);
  // The running pointer gets the change: with dwell off, no dwell ring
  // fills over a whole loop of the clip (200 frames, the 120-frame rest
  // included); with it on again, one does.
  const lastState = () => sw.evaluate(() => globalThis.fingerMouse.lastState);
  await new Promise((r) => setTimeout(r, 300));
  const from = (await status()).frames;
  while ((await status()).frames < from + 200) {
    assert.equal((await lastState()).dwellProgress, 0, 'no dwell progress with dwell off');
    await new Promise((r) => setTimeout(r, 30));
  }
  await popup.reload();
  assert.equal(await popup.locator('#dwell-time').inputValue(), '2000');
  assert.equal(await popup.getByLabel('Click by holding still').isChecked(), false);
  assert.equal(await popup.getByLabel('Mapping').inputValue(), 'absolute');
  await popup.getByLabel('Click by holding still').check();
  await popup.getByLabel('Mapping').selectOption('relative');
  await until('dwell progress again with dwell on', async () => (await lastState()).dwellProgress > 0, 20000);
  assert.equal(await clickWindow(), true, 'and the click window again');
});

test('the keyboard commands: toggle stops and starts, pause pauses and resumes', async () => {
  // Headless Chromium cannot press an extension's shortcut; the commands'
  // handler is called as chrome.commands.onCommand calls it (the keys bound
  // are checked in the popup test).
  const command = (name) => sw.evaluate((n) => globalThis.fingerMouse.command(n), name);
  await command('pause');
  assert.equal((await status()).paused, true);
  await until('the cursor to show paused', async () => (await cursor(pages.first)).status === 'paused');
  await command('pause');
  assert.equal((await status()).paused, false);
  await command('toggle');
  assert.equal((await status()).phase, 'stopped');
  assert.equal(await offscreenDocuments(), 0);
  const stopped = await cursor(pages.first);
  assert.equal(stopped.shown, false, 'stopped: no cursor');
  await command('toggle');
  await until('the pointer to start again', async () => (await status()).phase === 'on');
  await until('the first page to get frames again', async () => (await cursor(pages.first)).frames >= stopped.frames + 10 && (await status()).reachable);
});

test('a service worker that Chromium stops and starts again takes the pointer up where it was', async () => {
  const a = pages.first;
  await sw.evaluate(() => {
    globalThis.oldWorker = true;
  });
  const cdp = await context.newCDPSession(a);
  await cdp.send('ServiceWorker.enable');
  await cdp.send('ServiceWorker.stopAllWorkers');
  await cdp.detach();
  // The offscreen document's next frame wakes a new service worker, which
  // reads chrome.storage.session and follows the active tab again.
  sw = await until('a new service worker', async () => {
    for (const w of context.serviceWorkers()) {
      if (await w.evaluate(() => globalThis.oldWorker !== true && globalThis.fingerMouse.status.phase === 'on').catch(() => false)) return w;
    }
    return null;
  });
  const from = (await cursor(a)).frames;
  const moves = () => a.evaluate(() => window.__events.filter((t) => t === 'pointermove').length);
  const movedBefore = await moves();
  await until('the page to get frames from the new worker', async () => (await cursor(a)).frames >= from + 10);
  assert.equal((await status()).reachable, true);
  // The content script kept its page-world script's channel: the page still gets the moves.
  assert.equal((await cursor(a)).attached, true);
  await until('moves on the page from the new worker', async () => (await moves()) > movedBefore + 5);
});

test('Stop ends the camera tracks and closes the offscreen document', async () => {
  const a = pages.first;
  // Pressed in the popup's tab without bringing it to the front: the first
  // page stays the active one, with its cursor shown until Stop.
  assert.equal((await cursor(a)).shown, true);
  await popup.getByRole('button', { name: /^Stop/ }).click();
  await until('the pointer to stop', async () => (await status()).phase === 'stopped');
  const stopped = await sw.evaluate(() => globalThis.fingerMouse.lastStop);
  assert.ok(stopped.tracks.length >= 1, 'the offscreen document had a camera track');
  assert.deepEqual(stopped.tracks, stopped.tracks.map(() => 'ended'));
  assert.equal(await offscreenDocuments(), 0);
  const gone = await cursor(a);
  assert.equal(gone.shown, false, 'the cursor is gone from the page');
  assert.equal(gone.attached, false, 'the page-world script detached');
  assert.equal(await a.evaluate(() => document.querySelector('finger-mouse-cursor')), null, 'the cursor’s host removed');
  await new Promise((r) => setTimeout(r, 500));
  assert.equal((await cursor(a)).frames, gone.frames, 'no frames after Stop');
  assert.equal(await popup.locator('#state').textContent(), 'Stopped.');
  assert.equal(await popup.evaluate(() => document.activeElement?.id), 'start');
  for (const log of logs) assert.deepEqual(problems(log), []);
});

test('without the camera permission, Start opens a tab that asks for it, and the pointer starts once it is given', async () => {
  // A second browser whose fake camera is behind the permission prompt
  // (no --use-fake-ui-for-media-stream): the offscreen document cannot ask.
  const { context: ctx, sw: worker, id: otherId } = await launchExtension({ viewport: VIEWPORT, extraArgs: ['--use-fake-device-for-media-stream'] });
  try {
    const origin = `chrome-extension://${otherId}`;
    const phase = () => worker.evaluate(() => globalThis.fingerMouse.status.phase);
    const p = await ctx.newPage();
    await p.goto(`${origin}/popup.html`);
    const asked = ctx.waitForEvent('page', (pg) => pg.url() === `${origin}/camera.html`);
    await p.getByRole('button', { name: /^Start/ }).click();
    const camera = await asked;
    await until('the permission phase', async () => (await phase()) === 'permission');
    assert.match(await p.locator('#state').textContent(), /needs the camera: allow it in the tab that opened/);
    // (Playwright cannot name an extension's origin: the grant is for every origin.)
    const closed = camera.waitForEvent('close');
    await ctx.grantPermissions(['camera']);
    // The tab's first request may still be waiting on the prompt, which the
    // grant answers; else the button asks again. Either way the tab closes.
    if (!camera.isClosed()) await camera.getByRole('button', { name: 'Allow the camera' }).click().catch(() => {});
    await closed;
    await until('the pointer to start', async () => (await phase()) === 'on');
  } finally {
    await ctx.close();
  }
});
