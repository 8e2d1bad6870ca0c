// The page with two markers (issue 15): the fake camera plays a two-marker
// synthetic clip (`finger-mouse synth --hand click/clean --stamp`: the index
// taped red, the thumb blue, five quick pinches in each 233-frame loop, with
// exact truth of both tips), the page set to a blue thumb and pinch clicks.
// The page finds both markers, draws both on its overlay and shows the
// pinch; pinches select the practice's targets, and the results give the
// pinch its own throughput; with clicks by both, dwell and pinch selections
// of one run get a row each.

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, clip as synthClip, median, problems, recordFrames } from './helpers.mjs';

const VIEWPORT = { width: 1280, height: 720 };
const SCENE = 'click/clean';

let server;
let tmp;
let clip;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-hand-'));
  clip = synthClip(tmp, SCENE, { hand: true });
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
});

after(async () => {
  await server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/**
 * The person aiming: while the fingers are open (the cursor not frozen by a
 * closing pinch), the cursor is put on the practice's highlighted target,
 * or before the practice on the page's heading (plain text, where a pinch
 * clicks nothing). The clip's hand moves on its own; this stands in for
 * the person steering it.
 */
function aim() {
  addEventListener('fingermouse:frame', (e) => {
    const g = e.detail.gesture;
    if (!g || g.phase !== 'open' || g.frozen) return;
    const t = document.querySelector('#fitts-area .target.current') ?? document.querySelector('h1');
    const r = t.getBoundingClientRect();
    globalThis.fingerMouse.pointer.recenter(r.left + r.width / 2, r.top + r.height / 2);
  });
}

/** Records, beside recordFrames' entries (same order), each frame's gesture detail. */
function recordGestures() {
  window.__gestures = [];
  addEventListener('fingermouse:frame', (e) => {
    const g = e.detail.gesture;
    window.__gestures.push(g ? { phase: g.phase, frozen: g.frozen, thumb: g.thumb } : null);
  });
}

/** The page on the clip with `settings` saved, recording frames and gestures, aim() steering. */
async function openPage(settings) {
  const context = await launchChromium({ fakeVideo: clip.file, viewport: VIEWPORT });
  const page = await context.newPage();
  const log = watchPage(page);
  await page.addInitScript((s) => localStorage.setItem('finger-mouse:settings', s), JSON.stringify(settings));
  await page.addInitScript(recordFrames);
  await page.addInitScript(recordGestures);
  await page.addInitScript(aim);
  await page.goto(new URL('?start&init=auto', server.url).href, { waitUntil: 'load' });
  return { context, page, log };
}

/**
 * Runs a 9-target practice with the finger (aim() on the targets); returns
 * the `fingermouse:fitts` detail, the pinch clicks counted, and the results'
 * rows (the newest run's, one per way of selecting) as cell texts.
 */
async function practise(page) {
  await page.waitForFunction(() => window.__gestures.filter((g) => g?.thumb).length >= 10, null, { timeout: 30000, polling: 100 });
  await page.locator('#fitts-count').selectOption('9');
  await page.locator('#fitts-start').click();
  await page.evaluate(() => {
    window.__fitts = null;
    addEventListener('fingermouse:fitts', (e) => (window.__fitts = e.detail));
    window.__pinchClicks = 0;
    document.getElementById('fm').addEventListener('click', (e) => {
      if (e.detail.source === 'pinch') window.__pinchClicks++;
    });
  });
  await page.waitForFunction(() => window.__fitts, null, { timeout: 90000, polling: 200 });
  const { detail, pinchClicks } = await page.evaluate(() => ({ detail: window.__fitts, pinchClicks: window.__pinchClicks }));
  const rows = await page.locator('#fitts-results tr').evaluateAll((trs, n) => trs.slice(0, n).map((tr) => [...tr.cells].map((c) => c.textContent)), Object.keys(detail.by).length);
  return { detail, pinchClicks, rows };
}

test('two markers on the fake camera: both found and drawn, the pinch shown, pinches select the practice targets with a pinch throughput', async () => {
  const { context, page, log } = await openPage({ thumb: 'blue', clicks: 'pinch' });
  try {
    // The settings say it: a blue thumb, pinch clicks (the click-by menu enabled with a thumb).
    assert.deepEqual(await page.evaluate(() => [document.getElementById('thumb').value, document.getElementById('clicks').value, document.getElementById('clicks').disabled]), ['blue', 'pinch', false]);
    // Both markers tracked: 120 frames with both tips, scored against the
    // truth of the frame each came from (its stamp).
    await page.waitForFunction(() => window.__gestures.filter((g) => g?.thumb).length >= 120, null, { timeout: 30000, polling: 100 });
    const { frames, gestures, clicks } = await page.evaluate(() => ({ frames: window.__frames, gestures: window.__gestures, clicks: globalThis.fingerMouse.gestures.options.clicks }));
    assert.equal(clicks, 'pinch');
    assert.equal(frames.length, gestures.length);
    const err = (p, t) => (p && t ? Math.hypot(p.x - t[0], p.y - t[1]) : null);
    const index = [];
    const thumb = [];
    frames.forEach((f, i) => {
      if (f.stamp === null) return;
      const k = f.stamp % clip.truth.length;
      const e1 = err(f.tip, clip.truth[k]);
      const e2 = err(gestures[i]?.thumb, clip.thumb[k]);
      if (e1 !== null) index.push(e1);
      if (e2 !== null) thumb.push(e2);
    });
    const phases = new Set(gestures.filter(Boolean).map((g) => g.phase));
    console.log(`# ${SCENE} on the fake camera: ${index.length} index tips, median error ${median(index).toFixed(2)} px; ${thumb.length} thumb tips, median ${median(thumb).toFixed(2)} px; phases seen: ${[...phases].join(', ')}`);
    assert.ok(index.length >= 100 && thumb.length >= 100, `${index.length} index, ${thumb.length} thumb tips scored`);
    assert.ok(median(index) <= 3, `index median error ${median(index)} px`);
    assert.ok(median(thumb) <= 3, `thumb median error ${median(thumb)} px`);
    assert.ok(phases.has('pinched'), 'a pinch was seen');

    // Both markers on the overlay: the index's window (white) and the thumb's ring (blue, #4d9bff).
    await page.waitForFunction(() => {
      const c = document.getElementById('overlay');
      const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let blue = 0;
      let white = 0;
      for (let i = 0; i < px.length; i += 4) {
        if (px[i + 3] < 200) continue;
        if (Math.abs(px[i] - 77) < 12 && Math.abs(px[i + 1] - 155) < 12 && px[i + 2] > 240) blue++;
        if (px[i] > 245 && px[i + 1] > 245 && px[i + 2] > 245) white++;
      }
      return blue > 30 && white > 30;
    }, null, { timeout: 10000, polling: 100 });
    // The pinch in the state row, and in the element's own line while it holds.
    const states = await page.evaluate(async () => {
      const seen = new Set();
      const el = document.getElementById('st-gesture');
      const parts = new Set();
      const g = document.getElementById('fm').shadowRoot.querySelector('[part=gesture]');
      await new Promise((r) => {
        const t0 = performance.now();
        const tick = () => {
          seen.add(el.textContent);
          if (!g.hidden) parts.add(g.textContent);
          if (performance.now() - t0 > 8000) return r();
          requestAnimationFrame(tick);
        };
        tick();
      });
      return { row: [...seen], parts: [...parts] };
    });
    assert.ok(states.row.includes('open') && states.row.includes('pinched'), `state row: ${states.row}`);
    assert.ok(states.parts.includes('Pinched: open to click, move to drag.'), `element: ${states.parts}`);

    // Practice by pinching: the cursor is on the highlighted target while
    // the fingers are open (aim(), the person aiming), and every pinch
    // selects where the cursor is, frozen while the pinch closes.
    const { detail, pinchClicks, rows } = await practise(page);
    const [row] = rows;
    console.log(`# practice by pinching (${pinchClicks} pinch clicks): ${row.join(' | ')}`);
    assert.equal(row[0], 'finger, pinch');
    assert.equal(row[1], '9');
    assert.equal(rows.length, 1);
    assert.equal(detail.selectedBy, 'pinch');
    assert.equal(detail.by.pinch.trials, 9);
    assert.ok(!detail.by.dwell, 'no dwell selections (clicks: pinch)');
    assert.ok(Number(row[2]) <= 1, `${row[2]} errors`);
    assert.ok(Number(row[7]) > 0, 'a pinch throughput in bits/s');
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});

test('click by both: dwell and pinch selections of one practice get a row and a throughput each', async () => {
  // A short dwell, so that the clip's still moments between pinches dwell-click too.
  const { context, page, log } = await openPage({ thumb: 'blue', clicks: 'both', dwellTime: 200, dwellRadius: 40 });
  try {
    const { detail, pinchClicks, rows } = await practise(page);
    console.log(`# practice by dwell and pinch (${pinchClicks} pinch clicks): ${rows.map((r) => r.join(' | ')).join(' ; ')}`);
    // One row per way, dwell first; the trials of the two make the run's 9.
    assert.deepEqual(rows.map((r) => r[0]), ['finger, dwell', 'finger, pinch']);
    assert.equal(Number(rows[0][1]) + Number(rows[1][1]), 9);
    // Each selection is labelled by its own click, also when one frame sends a
    // dwell's and a pinch's: the pinch trials are the pinch clicks (but the
    // first selection, which starts the clock and is no trial).
    const pinchTrials = Number(rows[1][1]);
    assert.ok(pinchTrials === pinchClicks || pinchTrials === pinchClicks - 1, `${pinchTrials} pinch trials, ${pinchClicks} pinch clicks`);
    assert.deepEqual(Object.keys(detail.by), ['dwell', 'pinch']);
    assert.equal(detail.by.dwell.trials + detail.by.pinch.trials, detail.trials);
    // (Each row's figures are its own ways': a dwell that completes while a
    // pinch closes, the cursor held still, selects just before the pinch
    // does, so this clip's pinch row can be all misses at once after a dwell.
    // The figures are printed, not judged: the clip's timing is not a
    // person's.)
    for (const r of rows) assert.ok(Number.isFinite(Number(r[7])), `${r[0]}: a throughput`);
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});
