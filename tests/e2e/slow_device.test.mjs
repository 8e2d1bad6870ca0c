// A slow device (issue 31): the page under Chrome DevTools Protocol CPU
// throttling (Emulation.setCPUThrottlingRate 4 and 6; it throttles the page,
// never its Worker: Chromium refuses that), tracking in its Worker and, with
// Worker taken away, on the main thread, with headless Chromium's fake
// camera playing the stamped "518" scene at 640×480 and 1280×720. Printed:
// the camera frames delivered (the presentedFrames the frame events span)
// against the frames tracked (the distinct presentedFrames among them), the
// latency, the accuracy, and the main thread's busy time per frame (the
// protocol's TaskDuration over the frames tracked). Asserted: the accuracy,
// each tip against the truth of the clip frame it was tracked in, told by its
// media time (a throttled main thread reads the <video>'s frame stamp late),
// to within a frame: a median within 1 px. The share of tips over 10 px and of frames tracked
// are printed, not asserted: they depend on how busy the shared machine is
// (docs/results.md, "A slow device").

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, framesWithTip, median, problems, quantile, recordFrames } from './helpers.mjs';

/** Frames left out: the first ones carry start-up work. */
const WARM_UP = 30;
const TIPS = 150;

let server;
let tmp;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-slow-'));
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

/** Records each frame event's latencyMs in window.__latency. */
function recordLatency() {
  window.__latency = [];
  addEventListener('fingermouse:frame', (e) => window.__latency.push(e.detail.latencyMs));
}

/** An init script that takes the page's Worker away: FingerMouse's worker 'auto' then tracks on the main thread. */
function noWorker() {
  delete globalThis.Worker;
}

/**
 * How frames are told apart by their media time: the camera's frames come
 * every 1/fps s from some phase, so a frame's index in the stream is
 * `round(mediaTime · fps − phase)`, `phase` the mean fractional part of
 * `mediaTime · fps` over frames seen (taken round the circle, so that a
 * phase near .5 does not split the frames between two indices); the clip
 * frame of stream index 0 is the smallest `stamp − index` over frames read
 * while the page kept up (a stamp is never read early, a busy main thread
 * reads it late), modulo the clip's length `n`.
 */
function streamClock(frames, n, fps = 30) {
  const timed = frames.filter((f) => Number.isFinite(f.mt));
  const angle = Math.atan2(
    timed.reduce((a, f) => a + Math.sin(2 * Math.PI * f.mt * fps), 0),
    timed.reduce((a, f) => a + Math.cos(2 * Math.PI * f.mt * fps), 0),
  );
  const phase = angle / (2 * Math.PI);
  const index = (f) => Math.round(f.mt * fps - phase);
  const d = timed.filter((f) => f.stamp !== null).map((f) => (((f.stamp - index(f)) % n) + n) % n);
  assert.ok(d.length >= 10, `${d.length} stamped frames to tell the stream's offset`);
  const offset = Math.min(...d);
  return (f) => (((index(f) + offset) % n) + n) % n;
}

/**
 * The error (px) of each tip against the truth of the clip frame it was
 * tracked in (`clipFrame`, by its media time), or of a neighbour of it if
 * that is nearer: the fake camera's timestamps tell the frame to within
 * one (runs have shown a whole clip scored one frame off, 4 px at once), so
 * a tip one frame late counts as on time here.
 */
function errorsByMediaTime(frames, truth, clipFrame) {
  const n = truth.length;
  const errors = [];
  for (const f of frames) {
    if (!f.tip || !Number.isFinite(f.mt)) continue;
    const k = clipFrame(f);
    const near = [truth[(k + n - 1) % n], truth[k], truth[(k + 1) % n]].filter(Boolean).map((t) => Math.hypot(f.tip.x - t[0], f.tip.y - t[1]));
    if (near.length) errors.push(Math.min(...near));
  }
  return errors;
}

/** The main thread's task time so far, ms (the protocol's TaskDuration). */
async function taskMs(cdp) {
  const { metrics } = await cdp.send('Performance.getMetrics');
  return 1000 * (metrics.find((m) => m.name === 'TaskDuration')?.value ?? Number.NaN);
}

for (const [size, maxMedianError] of [
  ['640x480', 1],
  ['1280x720', 1],
]) {
  test(`a slow device at ${size}: the page throttled 4× and 6×, in its Worker and on the main thread; frames delivered and tracked, latency and busy time printed; the tips on their frames' truth`, { timeout: 600_000 }, async () => {
    const { file, truth } = clip(size);
    const context = await launchChromium({ fakeVideo: file, viewport: { width: 1280, height: 720 } });
    try {
      for (const rate of [4, 6]) {
        for (const inWorker of [true, false]) {
          const page = await context.newPage();
          const log = watchPage(page);
          const cdp = await context.newCDPSession(page);
          await cdp.send('Performance.enable');
          await page.addInitScript(recordFrames);
          await page.addInitScript(recordLatency);
          if (!inWorker) await page.addInitScript(noWorker);
          await page.goto(new URL(`?start&init=auto&resolution=${size}`, server.url).href, { waitUntil: 'load' });
          // Unthrottled first: the frames' stamps tell the stream's offset;
          // then no more stamps are read, and the page is throttled.
          const clipFrame = streamClock(await framesWithTip(page, WARM_UP, 120_000), truth.length);
          await page.evaluate(() => (window.__stampOff = true));
          await cdp.send('Emulation.setCPUThrottlingRate', { rate });
          const [busyFrom, countFrom] = [await taskMs(cdp), await page.evaluate(() => window.__frames.length)];
          const frames = (await framesWithTip(page, WARM_UP + TIPS, 240_000)).slice(countFrom);
          const busy = (await taskMs(cdp)) - busyFrom;
          const { latencies, worker } = await page.evaluate((from) => ({ latencies: window.__latency.slice(from), worker: globalThis.fingerMouse.worker }), countFrom);
          const presented = frames.map((f) => f.pf);
          const delivered = Math.max(...presented) - Math.min(...presented) + 1;
          const tracked = new Set(presented).size;
          const errors = errorsByMediaTime(frames, truth, clipFrame);
          const off = errors.filter((e) => e > 10).length;
          const mode = worker ? 'Worker' : 'main thread';
          console.log(
            `# ${size}, ${rate}× CPU throttling, ${mode}: ${tracked} of ${delivered} camera frames tracked (${((100 * tracked) / delivered).toFixed(1)} %); ` +
              `latencyMs median ${median(latencies).toFixed(1)}, p95 ${quantile(latencies, 0.95).toFixed(1)}; ` +
              `main thread busy ${(busy / frames.length).toFixed(2)} ms per frame; ` +
              `tip error median ${median(errors).toFixed(2)} px, ${((100 * off) / errors.length).toFixed(1)} % over 10 px, over ${errors.length} tips`,
          );
          await cdp.send('Emulation.setCPUThrottlingRate', { rate: 1 });
          assert.equal(worker, inWorker, "the page tracks in a Worker where it has one (worker: 'auto')");
          assert.ok(errors.length >= TIPS / 2, `${mode}, ${rate}×: ${errors.length} tips scored`);
          assert.ok(median(errors) <= maxMedianError, `${mode}, ${rate}×: median error ${median(errors)} px > ${maxMedianError} px`);
          assert.deepEqual(problems(log), []);
          await page.close();
        }
      }
    } finally {
      await context.close();
    }
  });
}
