// Every message is taken only from the sender that has a reason to send it
// (issue 28, finding 4). The extension's own content script on a page, run
// through the DevTools protocol as a compromised or driven one would be,
// sends what the popup, the offscreen document and the service worker send:
//
//   - stopped: fm-start and the camera tab's fm-camera-granted open no
//     camera; the offscreen document's messages do nothing; the settings in
//     chrome.storage.local cannot be written;
//   - running (dwell clicking off, so that no click is the pointer's own):
//     a forged fm-frame with click: true clicks nothing; fm-error, fm-stop
//     and fm-pause stop and pause nothing; the offscreen document's own
//     commands ({to: 'offscreen', …}: stop, pause, no target, settings that
//     turn a short dwell on) change nothing there; a forged fm-status does
//     not reach the popup's text;
//
// and the popup, the real sender, still stops the pointer.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { contentScriptOf, cursorOn, sendHtml, sleep, startSession, statusOf, until, untilAttached } from './extension_session.mjs';

const VIEWPORT = { width: 800, height: 600 };
// A button that fills the viewport: any click the extension makes lands on it.
const PAGE = `<!doctype html><html lang="en"><meta charset="utf-8"><title>senders</title>
<button id="big" style="position: fixed; inset: 0; width: 100%; height: 100%">senders</button>
<script>
  window.__clicks = 0;
  document.getElementById('big').addEventListener('click', () => window.__clicks++);
</script></html>`;

let session;
let context;
let sw;
let id;
let page;
let popup;
let inContent;

before(async () => {
  session = await startSession((_req, res) => sendHtml(res, PAGE), { viewport: VIEWPORT });
  ({ context, sw, id } = session);
  await sw.evaluate(() => chrome.storage.local.set({ settings: { dwell: false } }));
  popup = await session.openPopup();
  page = await session.openPage('/');
  await page.bringToFront();
  inContent = await contentScriptOf(context, page, id);
});

after(() => session?.close());

/** Sends each message from the content script; resolves with the answers (or the errors' text). */
const sendFromContent = (messages) =>
  inContent((ms) => Promise.all(ms.map((m) => chrome.runtime.sendMessage(m).then((a) => a ?? null, (e) => String(e)))), messages);
const offscreenDocuments = () => sw.evaluate(() => chrome.runtime.getContexts({ contextTypes: ['OFFSCREEN_DOCUMENT'] }).then((c) => c.length));
const settings = () => sw.evaluate(() => chrome.storage.local.get('settings').then((s) => s.settings));

test('stopped: a content script cannot open the camera, pass for the offscreen document, or write the settings', async () => {
  const answers = await sendFromContent([
    { type: 'fm-start' },
    { type: 'fm-camera-granted' },
    { type: 'fm-offscreen-ready' },
    { type: 'fm-started' },
    { type: 'fm-status' },
  ]);
  await sleep(1500);
  assert.equal(await offscreenDocuments(), 0, 'no camera opened');
  assert.equal((await statusOf(sw)).phase, 'stopped');
  assert.deepEqual(answers.map((a) => a?.error), ['fm-start', 'fm-camera-granted', 'fm-offscreen-ready', 'fm-started', 'fm-status'].map((t) => `${t} is not taken from ${page.url()}`));
  const stored = await inContent(() => chrome.storage.local.set({ settings: { dwell: true, dwellTime: 300 } }).then(() => 'written', (e) => String(e)));
  assert.match(stored, /not allowed|access/i, stored);
  assert.deepEqual(await settings(), { dwell: false });
});

test('running: a content script cannot click, stop, pause or blind the pointer, nor change the offscreen document’s settings', async () => {
  await sw.evaluate(() => globalThis.fingerMouse.start());
  await until('the pointer to start', async () => (await statusOf(sw)).phase === 'on');
  await untilAttached(sw, page);
  const forged = { x: 400, y: 300, moved: false, click: true, status: 'tracking', dwellProgress: 1 };
  await sendFromContent([
    ...Array.from({ length: 5 }, () => ({ type: 'fm-frame', state: forged, tracker: 'tracking', sentAt: Date.now() })),
    { type: 'fm-error', code: 'camera-busy', message: 'forged' },
    { type: 'fm-pause', paused: true },
    { type: 'fm-stop' },
    { type: 'fm-status', status: { phase: 'error', message: 'forged' } },
    { to: 'offscreen', type: 'fm-pause', paused: true },
    { to: 'offscreen', type: 'fm-target', reachable: false },
    { to: 'offscreen', type: 'fm-settings', settings: { dwell: true, dwellTime: 300, mapping: 'relative', mirror: true } },
    { to: 'offscreen', type: 'fm-stop' },
  ]);
  // A whole loop of the clip (200 frames, its 4 s rest included): long enough
  // for a 300 ms dwell, had the forged settings been taken.
  const from = (await statusOf(sw)).frames;
  const onPage = (await cursorOn(sw, page)).frames;
  await until('a loop of the clip', async () => (await statusOf(sw)).frames >= from + 200, 20000);
  const s = await statusOf(sw);
  assert.equal(s.phase, 'on', 'not stopped');
  assert.equal(s.paused, false, 'not paused');
  assert.equal(s.reachable, true);
  const c = await cursorOn(sw, page);
  assert.ok(c.frames >= onPage + 150, `the page still gets frames (${c.frames - onPage})`);
  assert.notEqual(c.status, 'paused', 'the offscreen document not paused');
  assert.equal(await page.evaluate(() => window.__clicks), 0, 'no click');
  assert.equal(await offscreenDocuments(), 1);
  assert.doesNotMatch(await popup.locator('#state').textContent(), /forged/, 'the popup says what the service worker says');
  // The popup, the real sender, stops it.
  await popup.getByRole('button', { name: /^Stop/ }).click();
  await until('the pointer to stop', async () => (await statusOf(sw)).phase === 'stopped');
  assert.equal(await offscreenDocuments(), 0);
});
