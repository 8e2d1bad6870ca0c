// "Off on this site" (issue 28): the popup turns the pointer off on the
// active tab's site, kept in chrome.storage.local with the other settings.
// There the pointer pauses and the popup says so: the page gets nothing
// (no page-world script injected, no cursor drawn, no frame sent), across a
// new document of the same site too; another site keeps the pointer; the
// popup turns it back on.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { cursorOn, sendHtml, sleep, startSession, statusOf, until, untilAttached } from './extension_session.mjs';

const VIEWPORT = { width: 800, height: 600 };
// The page counts the listeners registered on its window (the page-world
// script registers one when it is injected) and the events it gets.
const PAGE = (title) => `<!doctype html><html lang="en"><meta charset="utf-8"><title>${title}</title>
<script>
  window.__listeners = 0;
  const add = EventTarget.prototype.addEventListener;
  EventTarget.prototype.addEventListener = function (...a) {
    if (this === window) window.__listeners++;
    return add.apply(this, a);
  };
  window.__events = 0;
  document.addEventListener('pointermove', () => window.__events++, true);
</script><p>${title}</p></html>`;

let session;
let sw;
let popup;
let here;
let elsewhere;
/** The two sites: the same server as 127.0.0.1 and as localhost (two origins). */
let siteA;
let siteB;

before(async () => {
  session = await startSession((req, res) => sendHtml(res, PAGE(req.url.slice(1))), { viewport: VIEWPORT });
  ({ sw } = session);
  siteA = session.base;
  siteB = `http://localhost:${session.port}`;
  popup = await session.openPopup();
  here = await session.openPage('/here');
  elsewhere = await session.openPage(`${siteB}/elsewhere`);
});

after(() => session?.close());

const offBox = () => popup.getByRole('checkbox', { name: /^Off on this site/ });
const state = () => popup.locator('#state').textContent();
/** What `page` got of the extension: listeners on its window, pointer events, and its cursor as the content script tells. */
const got = async (page) => ({ ...(await page.evaluate(() => ({ listeners: window.__listeners, events: window.__events }))), cursor: await cursorOn(sw, page) });

test('the popup turns the pointer off on the active tab’s site; there it pauses and the page gets nothing', async () => {
  await popup.getByRole('button', { name: /^Start/ }).click();
  await here.bringToFront();
  await untilAttached(sw, here);
  await popup.reload();
  assert.equal(await popup.locator('#site-name').textContent(), `(127.0.0.1:${new URL(siteA).port})`);
  assert.equal(await offBox().isChecked(), false);
  await offBox().check();
  await until('the setting to be kept', () => sw.evaluate(async () => (await chrome.storage.local.get('settings')).settings?.offSites));
  assert.deepEqual(await sw.evaluate(async () => (await chrome.storage.local.get('settings')).settings.offSites), [siteA]);
  await until('the pointer to leave the page', async () => !(await cursorOn(sw, here)).attached && !(await cursorOn(sw, here)).shown);
  const s = await statusOf(sw);
  assert.deepEqual([s.phase, s.site, s.off, s.reachable], ['on', siteA, true, false]);
  await until('the popup to say so', async () => /^Off on 127\.0\.0\.1:\d+: the pointer does nothing on this site\. Uncheck "Off on this site" to turn it back on\.$/.test(await state()));
  assert.equal(await here.evaluate(() => document.querySelector('finger-mouse-cursor')), null, 'no cursor drawn');
  const off = await got(here);
  await sleep(1000);
  assert.deepEqual(await got(here), off, 'no frame, no event, no injection');
});

test('another site keeps the pointer; back on the site that is off, and on a new page of it, nothing is injected, drawn or sent', async () => {
  await elsewhere.bringToFront();
  await until('the other site to get frames', async () => (await cursorOn(sw, elsewhere)).frames >= 10);
  assert.equal((await statusOf(sw)).off, false);
  await popup.reload();
  assert.equal(await offBox().isChecked(), false, 'not off on the other site');

  await here.bringToFront();
  await until('the pointer to pause on the site', async () => (await statusOf(sw)).off);
  const before = await got(here);
  await sleep(1000);
  assert.deepEqual(await got(here), before);
  assert.equal(before.listeners, 1, 'one injection, before the site was turned off');
  // A new document of the same site (its content script says fm-ready).
  await here.goto(`${siteA}/again`, { waitUntil: 'load' });
  await sleep(1000);
  const again = await got(here);
  assert.deepEqual([again.listeners, again.events, again.cursor.frames, again.cursor.shown], [0, 0, 0, false]);
  assert.equal((await statusOf(sw)).off, true);
  await popup.reload();
  assert.equal(await offBox().isChecked(), true, 'the popup shows it off here');
  assert.match(await state(), /^Off on 127\.0\.0\.1/);
});

test('the popup turns the site back on: the pointer comes back to it', async () => {
  await offBox().uncheck();
  await untilAttached(sw, here);
  assert.deepEqual(await sw.evaluate(async () => (await chrome.storage.local.get('settings')).settings.offSites), []);
  assert.equal((await statusOf(sw)).off, false);
  await until('the popup to say it is on', async () => /^On: /.test(await state()));
  await until('events on the page', async () => (await got(here)).events > 0);
});
