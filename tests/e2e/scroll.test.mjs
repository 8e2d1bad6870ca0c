// The click window's Scroll with one marker (issue 29), end to end: the
// fake camera plays a clip rendered for this page (`finger-mouse synth
// --path`), FingerMouse runs with the absolute mapping (the camera's
// picture is the viewport), and the fingertip goes where the page put its
// targets. A first run on the demo lays the page out (where the Scroll
// button and the box are); the clip's waypoints are those places in camera
// px. The tip dwells on Scroll, then on the page, goes below that origin
// (the long page scrolls down), above it (back up), and back to it (the
// scroll ends); then Scroll again, a dwell over the scrollable box, below
// it (the box scrolls, the page does not); with FingerMouse, then through
// <finger-mouse>. The test reads the wheel events
// the page got and where the page and the box stood after each. Nothing
// calls the API to scroll or to aim.

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, pageServer, pathClip, problems } from './helpers.mjs';

const FIXTURES = path.join(ROOT, 'tests/e2e/fixtures');
const VIEWPORT = { width: 1280, height: 720 };
const CAMERA = { width: 640, height: 480 };
let server;
let base;
let tmp;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-scroll-'));
  server = pageServer((url) => {
    if (url === '/') return path.join(FIXTURES, 'scroll.html');
    if (url === '/scroll.js') return path.join(FIXTURES, 'scroll.js');
    if (/^\/(js|pkg)\/[\w./-]+$/.test(url) && !url.includes('..')) return path.join(ROOT, url);
    return null;
  });
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${server.address().port}/`;
});

after(async () => {
  await new Promise((r) => server?.close(r) ?? r());
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** Where the page puts the Scroll button and the box (FingerMouse on the demo: no camera needed); `query`: '?element' for <finger-mouse>. */
async function layout(query) {
  const context = await launchChromium({ viewport: VIEWPORT });
  try {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.goto(`${base}${query ? `${query}&` : '?'}measure`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.__ready, null, { timeout: 30_000 });
    const l = await page.evaluate(() => window.__layout);
    assert.deepEqual(problems(log), []);
    assert.deepEqual(l.viewport, VIEWPORT);
    return l;
  } finally {
    await context.close();
  }
}

const centre = (r) => ({ x: r.x + r.width / 2, y: r.y + r.height / 2 });
/**
 * The clip: the tip's waypoints (viewport px; to each in `frames`, resting
 * `hold` frames), rendered by the CLI on scene 'hold''s look.
 */
const render = (steps) => pathClip(path.join(tmp, 'scroll.y4m'), steps, { camera: CAMERA, viewport: VIEWPORT });

/** Whether the wheel log has gone quiet for `ms` after at least one wheel event in the box. */
const boxDone = (ms) => `(() => { const w = window.__wheels; const last = w.at(-1); return w.some((e) => e.inBox) && last && performance.now() - last.t > ${ms}; })()`;

/** The whole scenario on the page at `query` ('' for FingerMouse, '?element' for <finger-mouse>). */
async function scenario(t, query) {
  const t0 = performance.now();
  const l = await layout(query);
  const scroll = centre(l.scroll);
  const box = centre(l.box);
  // Over the page, off the box and the click window.
  const origin = { x: 700, y: 380 };
  const down = { x: origin.x, y: origin.y + 200 };
  const up = { x: origin.x, y: origin.y - 200 };
  const file = render([
    { at: { x: 640, y: 600 }, hold: 15 },
    // A stroke first: init=auto starts on a marker that moved.
    { at: { x: 560, y: 520 }, frames: 15, hold: 30 },
    { at: scroll, frames: 30, hold: 50 },
    { at: origin, frames: 30, hold: 45 },
    { at: down, frames: 15, hold: 45 },
    { at: up, frames: 20, hold: 30 },
    { at: origin, frames: 15, hold: 45 },
    { at: scroll, frames: 30, hold: 50 },
    { at: box, frames: 30, hold: 45 },
    { at: { x: box.x, y: box.y + 200 }, frames: 15, hold: 45 },
    { at: box, frames: 15, hold: 60 },
  ]);
  t.diagnostic(`laid out and rendered in ${((performance.now() - t0) / 1000).toFixed(1)} s`);
  const context = await launchChromium({ fakeVideo: file, viewport: VIEWPORT });
  try {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.goto(`${base}${query}`, { waitUntil: 'load' });
    await page.waitForFunction(() => window.__ready, null, { timeout: 30_000 });
    // The clip runs about 21 s; the box's scroll ends near its end.
    await page.waitForFunction(boxDone(1500), null, { timeout: 90_000, polling: 100 });
    const wheels = await page.evaluate(() => window.__wheels);
    assert.deepEqual(problems(log), []);

    // The page's phase: every wheel event before the first in the box.
    const firstBox = wheels.findIndex((w) => w.inBox);
    const onPage = wheels.slice(0, firstBox);
    const inBox = wheels.slice(firstBox).filter((w) => w.inBox);
    assert.ok(onPage.length > 10, `wheel events on the page: ${onPage.length}`);
    for (const w of wheels) {
      assert.equal(w.deltaMode, 0, 'pixels');
      assert.equal(w.deltaX, 0, 'the tip goes straight up and down');
    }
    // They are sent where the scroll began.
    for (const w of onPage) assert.ok(Math.hypot(w.x - origin.x, w.y - origin.y) < 40, `at the origin: ${w.x}, ${w.y}`);
    for (const w of inBox) assert.ok(Math.hypot(w.x - box.x, w.y - box.y) < 40, `at the box's origin: ${w.x}, ${w.y}`);
    // Down first, then up: the page went down, then back up.
    const firstUp = onPage.findIndex((w) => w.deltaY < 0);
    assert.ok(firstUp > 5, 'down before up');
    assert.ok(onPage.slice(0, firstUp).every((w) => w.deltaY > 0));
    assert.ok(onPage.slice(firstUp).every((w) => w.deltaY < 0), 'then only up');
    const deepest = Math.max(...onPage.map((w) => w.scrollY));
    const afterUp = onPage.at(-1).scrollY;
    assert.ok(deepest > 800, `the page scrolled down: to ${deepest} px`);
    assert.ok(afterUp < deepest - 500, `and back up: ${deepest} → ${afterUp} px`);
    // Each event scrolled the page by its delta (the page cancels none).
    const down = onPage.slice(1, firstUp);
    const moved = down.reduce((s, w, i) => s + (w.scrollY - onPage[i].scrollY), 0);
    const sent = down.reduce((s, w) => s + w.deltaY, 0);
    assert.ok(Math.abs(moved - sent) <= 1, `scrolled ${moved} px for ${sent} px of wheel`);

    // The box's phase: the box scrolled down, the page stood still.
    assert.ok(inBox.length > 10, `wheel events in the box: ${inBox.length}`);
    assert.ok(inBox.every((w) => w.deltaY > 0), 'the box went down');
    assert.ok(inBox.at(-1).boxTop > 500, `the box scrolled: to ${inBox.at(-1).boxTop} px`);
    assert.ok(inBox.every((w) => w.scrollY === afterUp), 'the page stood still');
    t.diagnostic(`page: ${onPage.length} wheel events, down to ${deepest} px, back up to ${afterUp} px; box: ${inBox.length} events, to ${inBox.at(-1).boxTop} px`);
    const state = await page.evaluate(() => ({ scrolling: window.__fm.autoscroll.scrolling, action: window.__fm.actions.action }));
    assert.deepEqual(state, { scrolling: false, action: 'click' }, 'the scroll ended at the origin; the action is back to click');
  } finally {
    await context.close();
  }
}

test('Scroll: a dwell on it, then the finger below and above the origin scrolls the page down and up, and a box under the cursor', { timeout: 240_000 }, (t) => scenario(t, ''));

test('Scroll through <finger-mouse>: the same, its click window in the page’s container', { timeout: 240_000 }, (t) => scenario(t, '?element'));
