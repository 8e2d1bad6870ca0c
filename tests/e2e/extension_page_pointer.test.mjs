// One pointer at a time (issue 29): on a page that runs a FingerMouse of its
// own (the package, here playing its demo), the page's root says so
// (<html data-finger-mouse>, js/presence.js) and the extension stands back:
// its cursor and page-world script leave, no frame goes there, the popup
// says why. When the page's pointer stops, the extension comes back.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { cursorOn, sendHtml, sleep, startSession, statusOf, until, untilAttached } from './extension_session.mjs';
import { ROOT } from './helpers.mjs';

const TYPES = { '.js': 'text/javascript', '.wasm': 'application/wasm' };
// The page loads the package as a host would, and starts its pointer on
// window.startOwn() (its demo: no camera of its own).
const PAGE = `<!doctype html><html lang="en"><meta charset="utf-8"><title>own pointer</title>
<script type="module">
  import { FingerMouse } from '/js/index.js';
  window.startOwn = async () => { window.own = await FingerMouse.start({ demo: true, cursor: false }); return window.own.state; };
  window.stopOwn = () => window.own.stop();
</script><p>A page with a pointer of its own</p></html>`;

let session;
let sw;
let popup;
let page;

before(async () => {
  session = await startSession((req, res) => {
    const url = new URL(req.url, 'http://x').pathname;
    if (url.startsWith('/js/') || url.startsWith('/pkg/')) {
      const file = path.join(ROOT, 'dist', path.normalize(url));
      res.writeHead(200, { 'Content-Type': TYPES[path.extname(file)] ?? 'application/octet-stream' });
      res.end(readFileSync(file));
    } else sendHtml(res, PAGE);
  });
  ({ sw } = session);
  popup = await session.openPopup();
  page = await session.openPage('/own');
});

after(() => session?.close());

const state = () => popup.locator('#state').textContent();

test('the extension stands back while the page runs its own FingerMouse, and comes back when it stops', async () => {
  await popup.getByRole('button', { name: /^Start/ }).click();
  await page.bringToFront();
  await untilAttached(sw, page);

  assert.notEqual(await page.evaluate(() => window.startOwn()), 'error');
  assert.equal(await page.evaluate(() => document.documentElement.getAttribute('data-finger-mouse')), '1');
  await until('the extension to stand back', async () => (await statusOf(sw)).pageRuns);
  await until('its cursor to leave the page', async () => {
    const c = await cursorOn(sw, page);
    return !c.shown && !c.attached;
  });
  const s = await statusOf(sw);
  assert.deepEqual([s.phase, s.reachable, s.pageRuns], ['on', false, true]);
  assert.equal(await page.evaluate(() => document.querySelector('finger-mouse-cursor')), null, 'no extension cursor drawn');
  const frames = (await cursorOn(sw, page)).frames;
  await sleep(1000);
  assert.equal((await cursorOn(sw, page)).frames, frames, 'no frame sent while standing back');
  await popup.reload();
  await until('the popup to say why', async () => /^Standing back: this page runs a finger pointer of its own/.test(await state()));

  await page.bringToFront();
  await page.evaluate(() => window.stopOwn());
  assert.equal(await page.evaluate(() => document.documentElement.hasAttribute('data-finger-mouse')), false);
  await untilAttached(sw, page, frames + 10);
  assert.equal((await statusOf(sw)).pageRuns, false);
});
