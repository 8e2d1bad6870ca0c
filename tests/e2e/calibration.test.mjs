// The start a person can trust (issue 26, item 4), in the browser: the fake
// camera plays a facing scene of the tune side whose person wears a shirt
// of the tape's red, with lipstick and a red mug in view (reach/red, seed
// 1), and the page is opened with ?start&init=auto. The calibration must
// not start by itself: it says plainly that something in view is close to
// the tape's colour and which tape will work better, shows the circle to
// hold the tape in, and draws the mask of what it takes for the tape over
// the picture. (The page starting by itself on a neutral view is
// facing.test.mjs.)

import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { pathToFileURL } from 'node:url';
import { after, before, test } from 'node:test';
import { launchChromium, watchPage } from './browser.mjs';
import { serve } from '../../scripts/serve.mjs';
import { ONE_FILE, ROOT, clip as writeClip, problems } from './helpers.mjs';

let tmp;
let clip;
let server;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-calibration-'));
  clip = writeClip(tmp, 'reach/red', { seed: 1, stamp: false });
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
});

after(async () => {
  await server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** An init script: each frame event's tip and calibration, in window.__calibration. */
function recordCalibration() {
  window.__calibration = [];
  addEventListener('fingermouse:frame', (e) => {
    const c = e.detail.calibration;
    window.__calibration.push({ tip: e.detail.tip, kind: c?.kind ?? null, suggest: c?.suggest ?? null, also: c?.also ?? null, circle: c?.circle ?? null, mask: c ? [c.mask.width, c.mask.height] : null });
  });
}

/**
 * Opens `url` (the page, with ?start&init=auto) on the red clip and checks
 * what the calibration does; `shot` names its screenshot, or null.
 * @param {string} url
 * @param {string | null} shot
 * @param {boolean} worker  whether the page tracks in a Worker
 */
async function calibrates(url, shot, worker) {
  const context = await launchChromium({ fakeVideo: clip.file, viewport: { width: 1280, height: 800 } });
  try {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.addInitScript(recordCalibration);
    await page.goto(url, { waitUntil: 'load' });
    await page.waitForFunction(() => window.__calibration.length >= 60, null, { timeout: 30000, polling: 100 });
    const frames = await page.evaluate(() => window.__calibration);
    assert.equal(await page.evaluate(() => globalThis.fingerMouse.worker), worker, 'where it tracks');
    assert.deepEqual(frames.filter((f) => f.tip), [], 'no tip: the tracker never started by itself');
    const tooClose = frames.filter((f) => f.kind === 'tooClose');
    assert.ok(tooClose.length >= frames.length / 2, `${tooClose.length} of ${frames.length} frames say too close`);
    assert.deepEqual([tooClose[0].suggest, tooClose[0].also], ['blue', 'green']);
    assert.deepEqual(tooClose[0].mask, [160, 120]);
    const circle = frames.at(-1).circle;
    assert.ok(circle && circle.radius === 18, `the circle: ${JSON.stringify(circle)}`);
    // What the element says (its live status, in its shadow root).
    const status = () => page.evaluate(() => document.getElementById('fm')?.shadowRoot?.querySelector('[part=status]')?.textContent ?? '');
    await page.waitForFunction(() => /close to the tape's colour/.test(document.getElementById('fm')?.shadowRoot?.querySelector('[part=status]')?.textContent ?? ''), null, { timeout: 10000, polling: 100 });
    const said = await status();
    assert.match(said, /^Something in view \((lower|middle) (left|middle|right)\) is close to the tape's colour: blue or green tape will work better\. Hold the tape still in the circle for a moment\.$/);
    // The overlay: the mask's cyan over the shirt, and the circle's white ring.
    const drawn = await page.evaluate(({ x, y, radius }) => {
      const c = /** @type {HTMLCanvasElement} */ (document.getElementById('overlay'));
      const px = c.getContext('2d').getImageData(0, 0, c.width, c.height).data;
      let mask = 0;
      for (let i = 0; i < px.length; i += 4) mask += px[i] < 60 && px[i + 1] > 180 && px[i + 2] > 200 && px[i + 3] > 100 ? 1 : 0;
      let ring = 0;
      for (let a = 0; a < 360; a += 5) {
        const [rx, ry] = [Math.round(x + radius * Math.cos((a * Math.PI) / 180)), Math.round(y + radius * Math.sin((a * Math.PI) / 180))];
        const i = (ry * c.width + rx) * 4;
        ring += px[i] > 200 && px[i + 1] > 200 && px[i + 2] > 200 && px[i + 3] > 200 ? 1 : 0;
      }
      return { mask, ring, size: [c.width, c.height] };
    }, circle);
    assert.deepEqual(drawn.size, [640, 480]);
    assert.ok(drawn.mask > 640 * 480 * 0.05, `${drawn.mask} mask pixels drawn`);
    assert.ok(drawn.ring >= 20, `${drawn.ring} of 72 points of the circle drawn white`);
    assert.deepEqual(problems(log), []);
    if (shot) {
      // For a person to look at, in target/screenshots/.
      mkdirSync(path.join(ROOT, 'target', 'screenshots'), { recursive: true });
      await page.locator('#fm').screenshot({ path: path.join(ROOT, 'target', 'screenshots', shot) });
    }
  } finally {
    await context.close();
  }
}

test('a red shirt in view, the page in one file (tracking on the main thread): no start by itself, the too-close message, the circle and the mask', async () => {
  await calibrates(`${pathToFileURL(ONE_FILE).href}?start&init=auto`, 'calibration.png', false);
});

test('a red shirt in view, the page served (tracking in its Worker): the same', async () => {
  await calibrates(new URL('?start&init=auto', server.url).href, null, true);
});
