// Pinch gestures end to end (issue 15): a fake camera plays two-marker
// clips written by the CLI (`finger-mouse synth --hand`), FingerMouse runs
// with the thumb on and pinch clicks on a test page of its own
// (tests/e2e/fixtures/gestures.html: a range slider, a box dragged with
// pointer events, a scrollable area), and the test aims the cursor at each
// target (the page pins it there until a pinch closes), then checks the
// exact events the page saw and the end states: the slider dragged to the
// cursor's x, the box moved by the cursor's motion, the area scrolled by
// the wheel events' total, and no press during a scroll.

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, clip, pageServer, problems } from './helpers.mjs';

const FIXTURES = path.join(ROOT, 'tests/e2e/fixtures');
const VIEWPORT = { width: 1280, height: 720 };
let server;
let base;
let tmp;

/** The fixture page at /, the package's js/ and pkg/ under /js/ and /pkg/. */
function fixtureServer() {
  return pageServer((url) => {
    if (url === '/') return path.join(FIXTURES, 'gestures.html');
    if (url === '/gestures.js') return path.join(FIXTURES, 'gestures.js');
    if (/^\/(js|pkg)\/[\w./-]+$/.test(url) && !url.includes('..')) return path.join(ROOT, url);
    return null;
  });
}

/** A two-marker scene at 640×480 as a .y4m clip, through the CLI (no frame stamp). */
const handClip = (name, seed) => clip(tmp, name, { hand: true, seed, stamp: false }).file;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-gestures-'));
  server = fixtureServer();
  await new Promise((r) => server.listen(0, '127.0.0.1', r));
  base = `http://127.0.0.1:${server.address().port}/`;
});

after(async () => {
  await new Promise((r) => server?.close(r) ?? r());
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** The page on a fake camera playing `clip`, FingerMouse tracking. */
async function open(clip, query = '') {
  const context = await launchChromium({ fakeVideo: clip, viewport: VIEWPORT });
  const page = await context.newPage();
  const log = watchPage(page);
  await page.goto(`${base}${query}`, { waitUntil: 'load' });
  await page.waitForFunction(() => window.__ready && window.__fm.state === 'tracking', null, { timeout: 30_000 });
  return { context, page, log };
}

/** Pins the cursor on `id` and waits for the next pinch's `until` gesture on it (from the `from`th gesture on). */
async function pinchOn(page, id, until) {
  const from = await page.evaluate((pinned) => {
    window.__pin(pinned);
    return window.__gestures.length;
  }, id);
  await page.waitForFunction(
    ([n, want]) => window.__gestures.slice(n).some((g) => g.action === want),
    [from, until],
    { timeout: 60_000, polling: 50 },
  );
  await page.evaluate(() => window.__pin(null));
  return page.evaluate((n) => ({ gestures: window.__gestures.slice(n), log: window.__log.slice() }), from);
}

/** Event types with runs of the same type folded into one. */
const folded = (events) => events.map((e) => e.type).filter((t, i, a) => i === 0 || a[i - 1] !== t);

test('a pinch drags the range slider and the box with the exact event sequence', { timeout: 180_000 }, async () => {
  const { context, page, log } = await open(handClip('drag/clean', 1));
  try {
    for (const id of ['slider', 'box']) {
      const before = await page.evaluate(() => window.__log.length);
      const { gestures } = await pinchOn(page, id, 'release');
      const press = gestures.find((g) => g.action === 'press');
      const release = gestures.find((g) => g.action === 'release');
      assert.ok(press && release, `${id}: ${JSON.stringify(gestures)}`);
      assert.equal(press.target, id, `${id}: pressed on it`);
      const events = (await page.evaluate(() => window.__log)).slice(before);
      const down = events.findIndex((e) => e.type === 'pointerdown');
      const seq = folded(events.slice(down));
      const up = seq.indexOf('pointerup');
      // The box's pointerdown handler cancels it, which suppresses the
      // mouse events (Pointer Events, as a real mouse); a range's change
      // comes with the release, before the click (as a real drag of it does).
      const start = id === 'slider' ? ['pointerdown', 'mousedown'] : ['pointerdown'];
      const end = id === 'slider' ? ['pointerup', 'mouseup', 'change', 'click'] : ['pointerup', 'click'];
      assert.deepEqual(seq.slice(0, start.length), start, `${id}: ${seq.join(' ')}`);
      assert.ok(seq.slice(start.length, up).includes('pointermove'), `${id}: moves while pressed: ${seq.join(' ')}`);
      assert.ok(seq.slice(start.length, up).every((t) => t === 'pointermove' || t === 'input'), `${id}: ${seq.join(' ')}`);
      assert.deepEqual(seq.slice(up), end, `${id}: ${seq.join(' ')}`);
      const moves = events.slice(down).filter((e) => e.type === 'pointermove' && events.indexOf(e) < events.findIndex((f) => f.type === 'pointerup'));
      assert.ok(moves.every((e) => e.buttons === 1), `${id}: the button is held`);
      if (id === 'slider') {
        const s = await page.evaluate(() => {
          const el = document.getElementById('slider');
          const r = el.getBoundingClientRect();
          return { value: Number(el.value), left: r.left, width: r.width };
        });
        const want = Math.min(100, Math.max(0, (100 * (release.x - s.left)) / s.width));
        assert.ok(Math.abs(s.value - want) <= 1, `slider at ${s.value}, cursor says ${want}`);
        assert.notEqual(s.value, 50, 'the slider moved');
      } else {
        const b = await page.evaluate(() => ({ left: document.getElementById('box').offsetLeft, top: document.getElementById('box').offsetTop }));
        // The box moved with the cursor from the press to the release.
        assert.ok(Math.abs(b.left - 300 - (release.x - press.x)) <= 1, `box ${b.left}, cursor moved ${release.x - press.x}`);
        assert.ok(Math.abs(b.top - 250 - (release.y - press.y)) <= 1, `box ${b.top}, cursor moved ${release.y - press.y}`);
        assert.ok(Math.hypot(release.x - press.x, release.y - press.y) > 20, 'the drag moved the box');
      }
    }
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});

test('a pinch held still and then moved scrolls the area under the cursor and presses nothing', { timeout: 180_000 }, async () => {
  const { context, page, log } = await open(handClip('scroll/clean', 1));
  try {
    const before = await page.evaluate(() => window.__log.length);
    await pinchOn(page, 'scroller', 'scroll');
    // Until the pinch is over.
    await page.waitForFunction(() => !window.__fm.gestures.button && window.__fm.gestures.phase === 'open', null, { timeout: 30_000 });
    const events = (await page.evaluate(() => window.__log)).slice(before);
    const wheels = events.filter((e) => e.type === 'wheel');
    assert.ok(wheels.length > 3, `wheel events: ${wheels.length}`);
    assert.ok(wheels.every((e) => e.target === 'scroller' || e.target === 'div'), 'on the area');
    const from = events.indexOf(wheels[0]);
    const to = events.indexOf(wheels.at(-1));
    assert.deepEqual(events.slice(from, to + 1).filter((e) => e.type !== 'wheel').map((e) => e.type).filter((t) => t !== 'pointermove'), [], 'nothing but wheels and moves while scrolling');
    const total = wheels.reduce((s, e) => s + e.deltaY, 0);
    const top = await page.evaluate(() => document.getElementById('scroller').scrollTop);
    const max = await page.evaluate(() => { const s = document.getElementById('scroller'); return s.scrollHeight - s.clientHeight; });
    const want = Math.min(max, Math.max(0, total));
    assert.ok(Math.abs(top - want) <= wheels.length, `scrollTop ${top}, wheels total ${total}`);
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});

test('a pinch obeys targets and the host\'s click: off the targets it presses nothing, and click(detail) replaces the events', { timeout: 180_000 }, async () => {
  const { context, page, log } = await open(handClip('drag/clean', 1), '?targets=%23slider&click');
  try {
    // On the box, which is no target: a whole pinch (closed, then open
    // again) sends no press and reaches neither the page nor click().
    const before = await page.evaluate(() => window.__log.length);
    await page.evaluate(() => window.__pin('box'));
    await page.waitForFunction(() => window.__fm.gestures.phase !== 'open', null, { timeout: 60_000, polling: 20 });
    await page.waitForFunction(() => window.__fm.gestures.phase === 'open', null, { timeout: 60_000, polling: 20 });
    await page.evaluate(() => window.__pin(null));
    const onBox = (await page.evaluate(() => window.__log)).slice(before);
    assert.deepEqual(onBox.filter((e) => /down|up|click/.test(e.type)).map((e) => `${e.type}:${e.target}`), [], 'no press, release or click on a non-target');
    assert.deepEqual(await page.evaluate(() => window.__hostClicks), []);
    assert.deepEqual(await page.evaluate(() => [document.getElementById('box').offsetLeft, document.getElementById('box').offsetTop]), [300, 250], 'the box stayed');
    // On the slider, a target: the press and the release go to click(), not to the page.
    const from = await page.evaluate(() => window.__log.length);
    const { gestures } = await pinchOn(page, 'slider', 'release');
    assert.deepEqual(await page.evaluate(() => window.__hostClicks), [{ action: 'press', target: 'slider' }, { action: 'release', target: 'slider' }]);
    assert.ok(gestures.some((g) => g.action === 'press'), JSON.stringify(gestures));
    const onSlider = (await page.evaluate(() => window.__log)).slice(from);
    assert.deepEqual(onSlider.filter((e) => /down|up|click|input|change/.test(e.type)).map((e) => e.type), [], 'the host handles the clicks: no DOM events');
    assert.equal(await page.evaluate(() => Number(document.getElementById('slider').value)), 50, 'the slider did not move');
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});
