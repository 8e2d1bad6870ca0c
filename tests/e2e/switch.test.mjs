// Click by switch (issue 29): FingerMouse with `clickBy` in headless
// Chromium, the fake camera playing the "hold" clip (the tip moves, then
// rests for 4 s). Once the cursor rests, the test puts a button under it and
// presses a real key (Playwright's keyboard, the browser's own trusted
// events): the switch clicks the button where the cursor is, down the
// dwell's path (the click window's action too), a held key clicks once, a
// key typed into a text field stays the field's, and the page's own key
// listeners (a pause shortcut, as the page's Space) never hear the switch's
// key, so a switch press is never taken for the person taking over. The
// Chromium here has no gamepad: every run is a gamepad-less one.

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { startController } from './controller_page.mjs';
import { ROOT, clip as writeClip, problems } from './helpers.mjs';

let server;
let tmp;
let context;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-switch-'));
  const clip = writeClip(tmp, 'hold');
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
  context = await launchChromium({ fakeVideo: clip.file, viewport: { width: 1000, height: 700 } });
});

after(async () => {
  await context?.close();
  await server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/**
 * A page of the site (the app not started) with FingerMouse started on the
 * camera with `options` (a JS expression), its clicks in window.__clicks,
 * the DOM clicks and context menus on its buttons in window.__dom, and a
 * page listener of its own (window.__shortcut counts the Space keydowns it
 * hears, and pauses the pointer on one, as the page's shortcut does).
 */
async function open(options) {
  const page = await context.newPage();
  const log = watchPage(page);
  await page.goto(server.url, { waitUntil: 'load' });
  const started = await startController(page, options);
  assert.equal(started.ok, true, started.message);
  await page.evaluate(() => {
    window.__clicks = [];
    window.__dom = [];
    window.__shortcut = 0;
    __fm.addEventListener('click', (e) => __clicks.push({ action: e.detail.action, source: e.detail.source ?? null, target: e.detail.target?.id ?? null }));
    for (const type of ['click', 'contextmenu']) document.addEventListener(type, (e) => e.target.id && __dom.push(`${type}:${e.target.id}`));
    addEventListener('keydown', (e) => {
      if (e.key !== ' ') return;
      __shortcut++;
      __fm.pause();
    });
  });
  return { page, log };
}

/** Waits until the cursor rests (moved under 2 px over 600 ms while the tip is seen); its place. */
async function resting(page) {
  const end = Date.now() + 30000;
  let last = null;
  for (;;) {
    const s = await page.evaluate(() => {
      const p = __fm.pointer.state;
      return { x: p.x, y: p.y, seen: p.status === 'tracking' || p.status === 'still' };
    });
    if (last && s.seen && Math.hypot(s.x - last.x, s.y - last.y) < 2) return s;
    if (Date.now() > end) throw new Error('timed out waiting for the cursor to rest');
    last = s.seen ? s : null;
    await page.waitForTimeout(600);
  }
}

/** A 160 × 160 px button `id` centred on (x, y), fixed over the page. */
function putButton(page, id, { x, y }) {
  return page.evaluate(
    ([id, x, y]) => {
      const b = document.createElement('button');
      b.id = id;
      b.textContent = id;
      Object.assign(b.style, { position: 'fixed', left: `${x - 80}px`, top: `${y - 80}px`, width: '160px', height: '160px' });
      document.body.append(b);
    },
    [id, x, y],
  );
}

test('a switch key clicks the button under the resting cursor; the page never hears it, nothing pauses, a held key clicks once', async () => {
  const { page, log } = await open({ clickBy: ['switch'] });
  try {
    const at = await resting(page);
    await putButton(page, 'under', at);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => __clicks.length >= 1, null, { timeout: 5000 });
    assert.deepEqual(await page.evaluate(() => __clicks), [{ action: 'click', source: 'switch', target: 'under' }]);
    assert.deepEqual(await page.evaluate(() => __dom), ['click:under']);
    // Not the page's: its Space listener heard nothing, and the pointer runs.
    assert.equal(await page.evaluate(() => __shortcut), 0);
    assert.deepEqual(await page.evaluate(() => [__fm.paused, __fm.state === 'paused']), [false, false]);
    // Held for a second (the browser repeats the key): one click.
    await page.waitForTimeout(300);
    await page.keyboard.down('Enter');
    await page.waitForTimeout(1000);
    await page.keyboard.up('Enter');
    await page.waitForTimeout(300);
    assert.equal(await page.evaluate(() => __clicks.length), 2);
    // No dwell clicks: the cursor rested on the button for seconds.
    assert.deepEqual(await page.evaluate(() => __clicks.map((c) => c.source)), ['switch', 'switch']);
    // A key typed into a text field is the field's (and the page's).
    await page.evaluate(() => {
      const field = document.createElement('input');
      field.id = 'field';
      document.body.prepend(field);
      field.focus();
    });
    await page.keyboard.type(' a ');
    assert.equal(await page.evaluate(() => document.getElementById('field').value), ' a ');
    assert.equal(await page.evaluate(() => __clicks.length), 2);
    assert.equal(await page.evaluate(() => __shortcut), 2, 'the page heard the spaces typed into its field');
    assert.deepEqual(problems(log), []);
  } finally {
    await page.evaluate(() => __fm?.stop());
    await page.close();
  }
});

test('a switch press takes the click window’s action: a right click chosen by a switch press on its button', async () => {
  const { page, log } = await open({ clickBy: ['dwell', 'switch'], clickWindow: true, pointer: { dwell: { timeMs: 60000 } } });
  try {
    const at = await resting(page);
    // The window's Right click button, moved under the resting cursor.
    await page.evaluate(({ x, y }) => {
      const w = __fm.clickWindow;
      Object.assign(w.style, { top: '0px', right: 'auto', left: '0px' });
      const b = w.querySelector('[data-action=right-click]').getBoundingClientRect();
      Object.assign(w.style, { top: `${y - b.y - b.height / 2}px`, left: `${x - b.x - b.width / 2}px` });
    }, at);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => __fm.actions.action === 'right-click', null, { timeout: 5000 });
    // Then the window out of the way, a button under the cursor, and the switch again.
    await page.evaluate(() => Object.assign(__fm.clickWindow.style, { top: '8px', left: '8px' }));
    await putButton(page, 'menu', at);
    await page.waitForTimeout(400);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => __dom.includes('contextmenu:menu'), null, { timeout: 5000 });
    const clicks = await page.evaluate(() => __clicks);
    assert.deepEqual(clicks.at(-1), { action: 'right-click', source: 'switch', target: 'menu' });
    assert.equal(await page.evaluate(() => __fm.actions.action), 'click', 'not sticky: back to click');
    assert.deepEqual(problems(log), []);
  } finally {
    await page.evaluate(() => __fm?.stop());
    await page.close();
  }
});

test('without clickBy the same key is the page’s: its listener pauses the pointer (the test above can fail)', async () => {
  const { page, log } = await open({});
  try {
    const at = await resting(page);
    await putButton(page, 'under', at);
    await page.keyboard.press('Space');
    await page.waitForFunction(() => __fm.paused, null, { timeout: 5000 });
    assert.equal(await page.evaluate(() => __shortcut), 1);
    assert.deepEqual(await page.evaluate(() => __clicks.filter((c) => c.source === 'switch')), []);
    assert.deepEqual(problems(log), []);
  } finally {
    await page.evaluate(() => __fm?.stop());
    await page.close();
  }
});

test('clickBy and switch are checked before the camera opens, each with its own message', async () => {
  const page = await context.newPage();
  await page.goto(server.url, { waitUntil: 'load' });
  try {
    const refused = async (o) => {
      const r = await startController(page, o);
      assert.equal(r.ok, false, JSON.stringify(o));
      assert.equal(r.code, 'invalid-option');
      return r.message;
    };
    assert.match(await refused({ clickBy: [] }), /clickBy must be 'dwell', 'pinch', 'switch' or a list of them/);
    assert.match(await refused({ clickBy: ['dwell', 'tap'] }), /"tap" is none of them/);
    assert.match(await refused({ clickBy: ['switch', 'switch'] }), /names a way to click twice/);
    assert.match(await refused({ clickBy: ['pinch'] }), /'pinch' needs a second marker/);
    assert.match(await refused({ clickBy: ['dwell'], clicks: 'dwell' }), /give clickBy alone/);
    assert.match(await refused({ clickBy: ['switch'], pointer: { dwell: { timeMs: 500 } } }), /pointer\.dwell.*no 'dwell'/);
    assert.match(await refused({ clickBy: ['dwell'], pointer: { dwell: false } }), /pointer\.dwell.*has 'dwell'/);
    assert.match(await refused({ switch: { keys: ['F13'] } }), /switch needs clickBy to include 'switch'/);
    assert.match(await refused({ clickBy: 'switch', switch: { keys: ['Sp ace'] } }), /switch: switch\.keys: 'Sp ace' is not a key code/);
    assert.match(await refused({ clickBy: 'switch', switch: { debounceMs: -1 } }), /switch\.debounceMs = -1 is not allowed/);
    assert.match(await refused({ clickBy: 'switch', switch: { pedal: true } }), /unknown option 'switch\.pedal'/);
    // Nothing opened the camera meanwhile.
    assert.equal(await page.evaluate(() => globalThis.__fm), undefined);
  } finally {
    await page.close();
  }
});

test('the page: with “Click by a switch or foot pedal too” Space no longer pauses (it is the switch’s); without it Space pauses', async () => {
  for (const on of [true, false]) {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.addInitScript((s) => localStorage.setItem('finger-mouse:settings', s), JSON.stringify({ switch: on }));
    await page.goto(new URL('?start&init=auto', server.url).href, { waitUntil: 'load' });
    try {
      await page.waitForFunction(() => document.getElementById('fm').controller?.state === 'tracking', null, { timeout: 30000 });
      assert.equal(await page.evaluate(() => document.getElementById('fm').getAttribute('click-by')), on ? 'dwell switch' : null);
      await page.keyboard.press('Space');
      if (on) {
        await page.waitForTimeout(1500);
        assert.equal(await page.evaluate(() => document.getElementById('fm').paused), false, 'not paused by the switch’s Space');
      } else {
        await page.waitForFunction(() => document.getElementById('fm').paused, null, { timeout: 5000 });
      }
      assert.deepEqual(problems(log), []);
    } finally {
      await page.evaluate(() => document.getElementById('fm').stop());
      await page.close();
    }
  }
});
