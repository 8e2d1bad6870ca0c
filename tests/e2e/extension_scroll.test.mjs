// The extension's click window Scroll (issue 29): a dwell on Scroll, then
// on the page, then the finger below that origin scrolls the long page
// down and above it back up. With the absolute mapping, unmirrored (the
// camera's picture is the page), a first session reads where the click
// window's Scroll button is; the clip is then rendered for it (`finger-mouse
// synth --path`) and a second session plays it through the fake camera.
// The page logs the wheel events it gets (marked as the cursor's, from the
// page world) and where it stood after each. Nothing calls the extension's
// API to choose or to scroll.

import assert from 'node:assert/strict';
import path from 'node:path';
import { test } from 'node:test';
import { cursorOn, sendHtml, startSession, until, untilAttached } from './extension_session.mjs';
import { pathClip } from './helpers.mjs';

const VIEWPORT = { width: 800, height: 600 };
const CAMERA = { width: 640, height: 480 };
const PAGE = `<!doctype html><html lang="en"><meta charset="utf-8"><title>long</title>
<style>body { margin: 0; height: 8000px; background: linear-gradient(#fff, #8ac); }</style>
<script>
  window.__wheels = [];
  document.addEventListener('wheel', (e) => {
    const marked = Object.getOwnPropertyDescriptor(e, 'fingerMouse')?.value === true;
    queueMicrotask(() => window.__wheels.push({ deltaY: e.deltaY, deltaMode: e.deltaMode, x: e.clientX, y: e.clientY, marked, scrollY, t: performance.now() }));
  }, true);
</script><p>a long page</p></html>`;

const handler = (req, res) => sendHtml(res, PAGE);

/** The extension's settings: the absolute mapping, unmirrored, a 800 ms dwell. */
async function settings(sw) {
  await sw.evaluate(async () => {
    const { settings = {} } = await chrome.storage.local.get('settings');
    await chrome.storage.local.set({ settings: { ...settings, mapping: 'absolute', mirror: false, dwellTime: 800 } });
  });
}

test('the extension’s click window: Scroll, then the finger below and above the origin scrolls the page down and back up', { timeout: 240_000 }, async (t) => {
  let button;
  const first = await startSession(handler, { viewport: VIEWPORT });
  try {
    await settings(first.sw);
    const page = await first.openPage('/');
    await page.bringToFront();
    await first.sw.evaluate(() => globalThis.fingerMouse.start());
    await untilAttached(first.sw, page);
    button = await until('the click window', async () => (await cursorOn(first.sw, page)).windowButtons?.find((b) => b.action === 'scroll'));
  } finally {
    await first.close();
  }
  const scroll = { x: button.x + button.width / 2, y: button.y + button.height / 2 };
  const origin = { x: 400, y: 300 };
  const steps = [
    [{ x: 300, y: 450 }, 0, 15],
    [{ x: 360, y: 400 }, 15, 30],
    [scroll, 30, 60],
    [origin, 30, 50],
    [{ x: origin.x, y: origin.y + 160 }, 15, 45],
    [{ x: origin.x, y: origin.y - 160 }, 20, 30],
    [origin, 15, 60],
  ];

  const second = await startSession(handler, {
    viewport: VIEWPORT,
    clip: (tmp) => ({
      file: pathClip(path.join(tmp, 'scroll.y4m'), steps.map(([at, frames, hold]) => ({ at, frames, hold })), { camera: CAMERA, viewport: VIEWPORT }),
    }),
  });
  try {
    await settings(second.sw);
    const page = await second.openPage('/');
    await page.bringToFront();
    await second.sw.evaluate(() => globalThis.fingerMouse.start());
    // Down, then up.
    await until(
      'the page to scroll down and back up',
      () => page.evaluate(() => {
        const w = window.__wheels;
        const i = w.findIndex((e) => e.deltaY < 0);
        // …and the finger back at the origin: no wheel event for a second.
        return i > 0 && w.length - i > 5 && performance.now() - w.at(-1).t > 1000;
      }),
      90_000,
    );
    await until('the scroll to end at the origin', async () => !(await second.sw.evaluate(() => globalThis.fingerMouse.scrolling)), 5000);
    const wheels = await page.evaluate(() => window.__wheels);
    const firstUp = wheels.findIndex((w) => w.deltaY < 0);
    const up = wheels.slice(firstUp);
    const down = wheels.slice(0, firstUp);
    assert.ok(down.length > 10 && down.every((w) => w.deltaY > 0), 'down first');
    assert.ok(up.every((w) => w.deltaY < 0), 'then up');
    assert.deepEqual(wheels.filter((w) => !w.marked || w.deltaMode !== 0), [], 'every one marked for the page, in px');
    for (const w of wheels) assert.ok(Math.hypot(w.x - origin.x, w.y - origin.y) < 40, `at the origin: ${w.x}, ${w.y}`);
    const deepest = Math.max(...wheels.map((w) => w.scrollY));
    const last = wheels.at(-1).scrollY;
    assert.ok(deepest > 500, `the page scrolled down: to ${deepest} px`);
    assert.ok(last < deepest - 300, `and back up: ${deepest} → ${last} px`);
    t.diagnostic(`extension: ${down.length} wheel events down to ${deepest} px, ${up.length} up to ${last} px`);
  } finally {
    await second.close();
  }
});
