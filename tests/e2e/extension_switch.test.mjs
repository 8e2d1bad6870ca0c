// Click by switch in the extension (issue 29): with "Click by a switch or
// foot pedal" on and the dwell off, a real key press (Playwright's
// keyboard: the browser's trusted events) on the pointer's page clicks
// where the cursor is, through the service worker's Switch and click
// window; a held key clicks once; the page's own key listeners never hear
// the switch's key, and a key typed into a text field stays the field's.
// The page is one button the size of the viewport, so that the cursor is
// over it wherever the "hold" clip puts it.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { sendHtml, sleep, startSession, statusOf, until, untilAttached } from './extension_session.mjs';

const VIEWPORT = { width: 800, height: 600 };
const PAGE = `<!doctype html><html lang="en"><meta charset="utf-8"><title>switch</title>
<script>
  window.__clicks = 0;
  window.__heard = 0;
  addEventListener('keydown', () => window.__heard++);
</script>
<input id="field" style="position: fixed; left: 0; top: 0; width: 60px; z-index: 1">
<button id="target" style="position: fixed; inset: 0; width: 100%; height: 100%" onclick="window.__clicks++">Target</button>
</html>`;

test('a switch key on the page clicks where the cursor is; the page never hears it; typing stays the field’s', { timeout: 120_000 }, async () => {
  const session = await startSession((req, res) => sendHtml(res, PAGE), { viewport: VIEWPORT });
  try {
    await session.sw.evaluate(async () => {
      await chrome.storage.local.set({ settings: { dwell: false, switchClick: true } });
    });
    const tab = await session.openPage('/');
    await tab.bringToFront();
    await session.sw.evaluate(() => globalThis.fingerMouse.start());
    await untilAttached(session.sw, tab);
    // The dwell is off: the cursor rests, nothing clicks.
    await sleep(2500);
    assert.equal(await tab.evaluate(() => window.__clicks), 0);
    await tab.keyboard.press('Space');
    await until('the switch to click', async () => (await tab.evaluate(() => window.__clicks)) === 1);
    // Held for a second (the browser repeats it): one click more.
    await sleep(400);
    await tab.keyboard.down('Enter');
    await sleep(1000);
    await tab.keyboard.up('Enter');
    await until('the held key’s click', async () => (await tab.evaluate(() => window.__clicks)) === 2);
    await sleep(500);
    assert.equal(await tab.evaluate(() => window.__clicks), 2, 'one click for the held key');
    assert.equal(await tab.evaluate(() => window.__heard), 0, 'the page heard none of the switch’s keys');
    assert.equal((await statusOf(session.sw)).paused, false);
    // Typed into the page's field: the field's, and the page hears it.
    await tab.focus('#field');
    await tab.keyboard.type(' x');
    await sleep(500);
    assert.equal(await tab.evaluate(() => document.getElementById('field').value), ' x');
    assert.equal(await tab.evaluate(() => window.__clicks), 2);
    assert.equal(await tab.evaluate(() => window.__heard), 2);
  } finally {
    await session.close();
  }
});
