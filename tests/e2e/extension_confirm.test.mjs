// Guarded dwells in the extension (issue 28, finding 6): a submit button
// needs a second dwell. On a form whose submit button (a <button> without a
// type) fills the viewport, so that every dwell of the "hold" clip lands on
// it: the first dwell arms it (no submit; the cursor says "Dwell again to
// confirm", and its live region says it too), the second submits, exactly
// once, and the next dwell arms it again. With "Confirm submit buttons with
// a second dwell" turned off in the popup, a dwell submits at once.

import assert from 'node:assert/strict';
import { after, before, test } from 'node:test';
import { cursorOn, sendHtml, startSession, until, untilAttached } from './extension_session.mjs';

// Wide enough that the click window and the go toolbar, in the top right
// corner, leave the middle where the "hold" clip's cursor rests to the page.
const VIEWPORT = { width: 1280, height: 720 };
const PAGE = `<!doctype html><html lang="en"><meta charset="utf-8"><title>confirm</title>
<form id="form" action="/sent"><button id="send" style="position: fixed; inset: 0; width: 100%; height: 100%">Send</button></form>
<script>
  window.__submits = 0;
  document.getElementById('form').addEventListener('submit', (e) => {
    e.preventDefault();
    window.__submits++;
  });
</script></html>`;

let session;
let sw;
let page;
let popup;

before(async () => {
  session = await startSession((_req, res) => sendHtml(res, PAGE), { viewport: VIEWPORT });
  ({ sw } = session);
  popup = await session.openPopup();
  page = await session.openPage('/');
  await page.bringToFront();
});

after(() => session?.close());

const submits = () => page.evaluate(() => window.__submits);
const armed = async () => (await cursorOn(sw, page)).armed;

test('a submit button needs a second dwell: the first arms it and the cursor says so, the second submits once', async () => {
  assert.equal(await popup.getByLabel('Confirm submit buttons with a second dwell').isChecked(), true, 'on by default');
  await sw.evaluate(() => globalThis.fingerMouse.start());
  await untilAttached(sw, page);
  await until('the first dwell to arm the button', armed, 25000);
  assert.equal(await submits(), 0, 'the first dwell does not submit');
  const c = await cursorOn(sw, page);
  assert.deepEqual(c.confirm, { shown: true, said: 'Dwell again to confirm' });
  await until('the second dwell to submit', async () => (await submits()) > 0, 25000);
  assert.equal(await submits(), 1, 'exactly once');
  assert.equal(await armed(), false, 'disarmed by the click');
  assert.deepEqual((await cursorOn(sw, page)).confirm, { shown: false, said: '' });
  await until('the next dwell to arm it again', armed, 25000);
  assert.equal(await submits(), 1, 'and not submit');
});

test('with "Confirm submit buttons" off in the popup, a dwell submits at once', async () => {
  await popup.getByLabel('Confirm submit buttons with a second dwell').uncheck();
  await until('the setting to be kept', () => sw.evaluate(async () => (await chrome.storage.local.get('settings')).settings?.confirmSubmit === false));
  // The first dwell after the change (the button may be armed from before) submits; so does the next, never armed between.
  const from = await submits();
  await until('a dwell to submit', async () => (await submits()) > from, 25000);
  const first = await submits();
  let seenArmed = false;
  await until(
    'the next dwell to submit too',
    async () => {
      seenArmed ||= await armed();
      return (await submits()) > first;
    },
    25000,
  );
  assert.equal(seenArmed, false, 'never armed with the setting off');
  assert.equal(await submits(), first + 1);
});
