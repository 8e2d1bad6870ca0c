// The page's latency at two camera sizes (issue 12): headless Chromium's fake
// camera plays the "518" scene at 640×480 and at 1280×720 (stamped clips
// from the CLI), the page is opened with ?start&init=auto&resolution=WxH, and
// the `latencyMs` of its frame events (from the frame callback to the pointer
// update) is printed, median and p95, with how frames were read. No timing
// is asserted (the machine is shared); what is asserted is that the page ran
// at the size asked for and tracked as accurately there as the camera test
// does (each tip against its own frame's truth).

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, errorsByFrame, framesWithTip, median, problems, quantile, recordFrames } from './helpers.mjs';

/** Frames whose latency is left out: the first ones carry start-up work. */
const WARM_UP = 30;
const TIPS = 180;

let server;
let tmp;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-latency-'));
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
});

after(async () => {
  await server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** The "518" scene at `size` as a stamped .y4m clip with its truth. */
function clip(size) {
  const out = path.join(tmp, `518-${size}.y4m`);
  const truth = path.join(tmp, `518-${size}.json`);
  execFileSync('cargo', ['run', '--release', '--quiet', '--', 'synth', '--scene', '518', '--size', size, '--stamp', '--out', out, '--truth', truth], {
    cwd: ROOT,
    stdio: ['ignore', 'ignore', 'inherit'],
  });
  return { file: out, truth: JSON.parse(readFileSync(truth, 'utf8')).truth };
}

/** Records each frame event's latencyMs and read/track split in window.__latency. */
function recordLatency() {
  window.__latency = [];
  addEventListener('fingermouse:frame', (e) => window.__latency.push(e.detail.latencyMs));
}

for (const [size, maxMedianError] of [
  ['640x480', 1],
  ['1280x720', 2],
]) {
  test(`latency at ${size}: ?resolution=${size} runs at that size; median and p95 latencyMs printed; tracking as accurate`, async () => {
    const { file, truth } = clip(size);
    const context = await launchChromium({ fakeVideo: file, viewport: { width: 1280, height: 720 } });
    try {
      const page = await context.newPage();
      const log = watchPage(page);
      await page.addInitScript(recordFrames);
      await page.addInitScript(recordLatency);
      await page.goto(new URL(`?start&init=auto&resolution=${size}`, server.url).href, { waitUntil: 'load' });
      const frames = await framesWithTip(page, TIPS, 60000);
      const [w, h] = size.split('x').map(Number);
      assert.ok(frames.every((f) => f.w === w && f.h === h), `the page ran at ${size}`);
      assert.equal(await page.locator('#resolution').inputValue(), size, 'the menu shows the size asked for');
      const { latency, reader } = await page.evaluate(() => ({ latency: window.__latency, reader: globalThis.fingerMouse.reader }));
      const ms = latency.slice(WARM_UP);
      const { errors } = errorsByFrame(frames, truth);
      console.log(
        `# ${size} (${reader}): latencyMs median ${median(ms).toFixed(2)}, p95 ${quantile(ms, 0.95).toFixed(2)} over ${ms.length} frames; ` +
          `tip error median ${median(errors).toFixed(2)} px over ${errors.length} tips`,
      );
      assert.ok(errors.length >= TIPS / 2, `${errors.length} tips scored`);
      assert.ok(median(errors) <= maxMedianError, `median error ${median(errors)} px > ${maxMedianError} px`);
      assert.deepEqual(problems(log), []);
    } finally {
      await context.close();
    }
  });
}

test('?resolution= with a bad value says so and keeps the saved size', async () => {
  const context = await launchChromium({ viewport: { width: 1280, height: 720 } });
  try {
    const page = await context.newPage();
    await page.goto(new URL('?resolution=huge', server.url).href, { waitUntil: 'load' });
    await page.locator('#message').waitFor({ state: 'visible', timeout: 10000 });
    assert.match(await page.locator('#message-text').textContent(), /\?resolution=huge is not allowed: it must be WIDTHxHEIGHT/);
    assert.equal(await page.locator('#resolution').inputValue(), '640x480');
  } finally {
    await context.close();
  }
});
