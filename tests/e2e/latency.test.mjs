// The page's latency at two camera sizes (issue 12): headless Chromium's fake
// camera plays the "518" scene at 640×480 and at 1280×720 (stamped clips
// from the CLI), and the `latencyMs` of the frame events (from the frame's
// arrival to the pointer update applied on the main thread) is printed,
// median and p95, with how frames were read: for the page opened with
// ?start&init=auto&resolution=WxH (in its Worker), and for FingerMouse
// started with `worker: false` and `worker: true`, where the frames per
// second are also printed with the main thread kept busy 30 ms of every
// 50 ms. No timing is asserted (the machine is shared); what is asserted is
// that the page ran at the size asked for and tracked as accurately there as
// the camera test does (each tip against its own frame's truth), and that
// the Worker tracks the same frames as the main thread to within 0.1 px.

import assert from 'node:assert/strict';
import { execFileSync } from 'node:child_process';
import { mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { startController } from './controller_page.mjs';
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

/** Records each frame event's latencyMs and trackMs in window.__latency. */
function recordLatency() {
  window.__latency = [];
  addEventListener('fingermouse:frame', (e) => window.__latency.push([e.detail.latencyMs, e.detail.trackMs]));
}

/** An init script that takes the page's Worker away: FingerMouse's worker 'auto' then tracks on the main thread. */
function noWorker() {
  delete globalThis.Worker;
}

for (const [size, maxMedianError] of [
  ['640x480', 1],
  ['1280x720', 2],
]) {
  test(`latency at ${size}: ?resolution=${size} runs at that size, in its Worker and (Worker taken away) on the main thread; median and p95 latencyMs printed; tracking as accurate`, async () => {
    const { file, truth } = clip(size);
    const context = await launchChromium({ fakeVideo: file, viewport: { width: 1280, height: 720 } });
    try {
      for (const inWorker of [true, false]) await pageLatency(context, size, truth, maxMedianError, inWorker);
    } finally {
      await context.close();
    }
  });
}

/** The page at `size` (in its Worker, or with Worker taken away): latency printed, tips checked. */
async function pageLatency(context, size, truth, maxMedianError, inWorker) {
  const page = await context.newPage();
  const log = watchPage(page);
  await page.addInitScript(recordFrames);
  await page.addInitScript(recordLatency);
  if (!inWorker) await page.addInitScript(noWorker);
  await page.goto(new URL(`?start&init=auto&resolution=${size}`, server.url).href, { waitUntil: 'load' });
  const frames = await framesWithTip(page, TIPS, 60000);
  const [w, h] = size.split('x').map(Number);
  assert.ok(frames.every((f) => f.w === w && f.h === h), `the page ran at ${size}`);
  assert.equal(await page.locator('#resolution').inputValue(), size, 'the menu shows the size asked for');
  const { latency, reader, split, worker } = await page.evaluate(() => ({
    latency: window.__latency,
    reader: globalThis.fingerMouse.reader,
    split: globalThis.fingerMouse.latency(),
    worker: globalThis.fingerMouse.worker,
  }));
  const ms = latency.slice(WARM_UP).map(([l]) => l);
  const track = latency.slice(WARM_UP).map(([, t]) => t);
  const { errors } = errorsByFrame(frames, truth);
  console.log(
    `# the page at ${size} (${worker ? 'Worker' : 'main thread'}, ${reader}): latencyMs median ${median(ms).toFixed(2)}, p95 ${quantile(ms, 0.95).toFixed(2)} over ${ms.length} frames ` +
      `(medians of the parts: reading ${split.readMedian.toFixed(2)}, tracking ${median(track).toFixed(2)}, the pointer ${split.driveMedian.toFixed(2)} ms); ` +
      `tip error median ${median(errors).toFixed(2)} px over ${errors.length} tips`,
  );
  assert.equal(worker, inWorker, "the page tracks in a Worker where it has one (worker: 'auto')");
  assert.ok(errors.length >= TIPS / 2, `${errors.length} tips scored`);
  assert.ok(median(errors) <= maxMedianError, `median error ${median(errors)} px > ${maxMedianError} px`);
  assert.deepEqual(problems(log), []);
  await page.close();
}

/**
 * Frame events per second over `ms`, then the same while the main thread
 * is busy 30 ms of every 50 ms: `{idle, busy}`, each `{events, frames}`:
 * events/s on the main thread, and frames/s tracked (distinct
 * presentedFrames among them; in a Worker, a frame tracked while the main
 * thread was busy still arrives, later).
 */
async function framesPerSecond(page, ms) {
  return page.evaluate(async (ms) => {
    const count = async () => {
      const from = window.__latency.length;
      const pf = new Set();
      const on = (e) => pf.add(e.detail.presentedFrames);
      addEventListener('fingermouse:frame', on);
      await new Promise((r) => setTimeout(r, ms));
      removeEventListener('fingermouse:frame', on);
      return { events: ((window.__latency.length - from) * 1000) / ms, frames: (pf.size * 1000) / ms };
    };
    const idle = await count();
    const busy = setInterval(() => {
      const end = performance.now() + 30;
      while (performance.now() < end);
    }, 50);
    const loaded = await count();
    clearInterval(busy);
    return { idle, busy: loaded };
  }, ms);
}

for (const size of ['640x480', '1280x720']) {
  test(`latency at ${size} on the main thread and in the Worker: median and p95 latencyMs, frames/s with a busy main thread, tips on the truth`, async () => {
    const { file, truth } = clip(size);
    const [width, height] = size.split('x').map(Number);
    const context = await launchChromium({ fakeVideo: file, viewport: { width: 1280, height: 720 } });
    try {
      for (const worker of [false, true]) {
        const page = await context.newPage();
        const log = watchPage(page);
        await page.addInitScript(recordFrames);
        await page.addInitScript(recordLatency);
        await page.goto(server.url, { waitUntil: 'load' });
        assert.equal((await startController(page, { worker, width, height })).ok, true);
        const frames = await framesWithTip(page, TIPS, 60000);
        const { latency, reader, inWorker, split } = await page.evaluate(() => ({
          latency: window.__latency,
          reader: globalThis.__fm.reader,
          inWorker: globalThis.__fm.worker,
          split: globalThis.__fm.latency(),
        }));
        const fps = await framesPerSecond(page, 4000);
        await page.evaluate(() => globalThis.__fm.stop());
        const ms = latency.slice(WARM_UP).map(([l]) => l);
        const { errors, unknown } = errorsByFrame(frames, truth);
        const mode = worker ? 'Worker' : 'main thread';
        console.log(
          `# ${size}, ${mode} (${reader}): latencyMs median ${median(ms).toFixed(2)}, p95 ${quantile(ms, 0.95).toFixed(2)} over ${ms.length} frames ` +
            `(medians of the parts: reading ${split.readMedian.toFixed(2)}, tracking ${split.trackMedian.toFixed(2)}, the pointer's DOM work ${split.driveMedian.toFixed(2)} ms); ` +
            `frame events/s ${fps.idle.events.toFixed(1)} idle, ${fps.busy.events.toFixed(1)} with the main thread busy 30 of every 50 ms ` +
            `(frames tracked/s ${fps.idle.frames.toFixed(1)} → ${fps.busy.frames.toFixed(1)}); tip error median ${median(errors).toFixed(2)} px over ${errors.length} tips (${unknown} unstamped)`,
        );
        assert.equal(inWorker, worker, `worker: ${worker}`);
        assert.ok(errors.length >= TIPS / 2, `${mode}: ${errors.length} tips scored`);
        assert.ok(median(errors) <= 2, `${mode}: median error ${median(errors)} px > 2 px`);
        assert.deepEqual(problems(log), []);
        await page.close();
      }
    } finally {
      await context.close();
    }
  });
}

/**
 * The "518" scene, 640×480, written frame by frame into a
 * MediaStreamTrackGenerator and tracked by FingerMouse (`worker` as given,
 * init on the scene's first box, a fixed seed): the next frame is written
 * once the last one's frame event came (or after 2 s: a frame the loop
 * missed). Returns each written frame's tip (null: none) and truth.
 */
async function trackWritten(page, worker, n) {
  return page.evaluate(
    async ({ worker, n }) => {
      const base = new URL('js/', location.href).href;
      const { default: init, FingerMouse } = await import(`${base}index.js`);
      const { default: initScenes, Scene } = await import(`${base}scenes.js`);
      await init();
      await initScenes();
      const [w, h] = [640, 480];
      const scene = new Scene('518', 1, w, h);
      const generator = new MediaStreamTrackGenerator({ kind: 'video' });
      const writer = generator.writable.getWriter();
      const write = (i) => writer.write(new VideoFrame(scene.render(i), { format: 'RGBA', codedWidth: w, codedHeight: h, timestamp: i * 33333 }));
      // Frame 0 until the loop runs (no tracker yet: init 'manual', nothing to start).
      let events = [];
      let wake = null;
      const starting = setInterval(() => write(0), 50);
      write(0);
      const fm = await FingerMouse.start({ stream: new MediaStream([generator]), worker, init: 'manual', tracker: { seed: 3 }, cursor: false, dispatch: false, reconnect: false });
      fm.addEventListener('frame', (e) => {
        events.push(e.detail);
        wake?.();
      });
      while (events.length === 0) await new Promise((r) => setTimeout(r, 20));
      clearInterval(starting);
      await new Promise((r) => setTimeout(r, 200));
      const out = [];
      let missed = 0;
      fm.initBox(scene.initialBox());
      for (let i = 1; i <= n; i++) {
        events = [];
        const got = new Promise((r) => {
          wake = r;
          setTimeout(r, 2000);
        });
        write(i);
        await got;
        if (events.length === 0) missed++;
        const t = scene.truth(i);
        out.push({ tip: events[0]?.tip ?? null, truth: t ? [t.x, t.y] : null, frames: events.length });
        // requestVideoFrameCallback is asked for again after the event.
        await new Promise((r) => setTimeout(r, 15));
      }
      const inWorker = fm.worker;
      fm.stop();
      generator.stop();
      scene.free();
      return { out, missed, inWorker };
    },
    { worker, n },
  );
}

test('the same frames, tracked on the main thread and in the Worker: the same tips within 0.1 px, each on its frame\'s truth', async () => {
  const context = await launchChromium({ viewport: { width: 1280, height: 720 } });
  try {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.goto(server.url, { waitUntil: 'load' });
    const N = 120;
    const main = await trackWritten(page, false, N);
    const inWorker = await trackWritten(page, true, N);
    assert.equal(main.inWorker, false);
    assert.equal(inWorker.inWorker, true);
    let worst = 0;
    let both = 0;
    const errors = [];
    for (let i = 0; i < N; i++) {
      const [a, b] = [main.out[i], inWorker.out[i]];
      assert.equal(a.frames, 1, `main thread: frame ${i + 1} gave ${a.frames} frame events`);
      assert.equal(b.frames, 1, `Worker: frame ${i + 1} gave ${b.frames} frame events`);
      assert.equal(Boolean(a.tip), Boolean(b.tip), `frame ${i + 1}: a tip on one side only`);
      if (!a.tip) continue;
      both++;
      worst = Math.max(worst, Math.hypot(a.tip.x - b.tip.x, a.tip.y - b.tip.y));
      if (b.truth) errors.push(Math.hypot(b.tip.x - b.truth[0], b.tip.y - b.truth[1]));
    }
    console.log(
      `# the same ${N} frames: ${both} tips on both threads, largest difference ${worst.toFixed(4)} px; ` +
        `the Worker's tips against each frame's truth: median ${median(errors).toFixed(2)} px, largest ${Math.max(...errors).toFixed(2)} px`,
    );
    assert.ok(both >= N * 0.9, `${both} tips`);
    assert.ok(worst <= 0.1, `tips ${worst} px apart`);
    assert.ok(median(errors) <= 1, `median error ${median(errors)} px`);
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});

/**
 * In the page: the "518" scene at 640×480 as I420 VideoFrames (what cameras
 * deliver), read by js/capture.js's FrameReader either whole or only
 * `tracker.nextRegion()` of each, into two trackers with the same seed.
 * Returns, per reader kind, the largest tip difference and how many frames
 * read a region only.
 */
async function regionAgainstWhole(page) {
  return page.evaluate(async () => {
    const base = new URL('js/', location.href).href;
    const { default: init, Tracker } = await import(`${base}index.js`);
    const { default: initScenes, Scene } = await import(`${base}scenes.js`);
    const { FrameReader } = await import(`${base}capture.js`);
    await init();
    await initScenes();
    const [w, h] = [640, 480];
    const scene = new Scene('518', 1, w, h);
    const i420 = (rgba, i) => {
      const data = new Uint8Array((w * h * 3) / 2);
      const u = w * h;
      const v = u + u / 4;
      for (let y = 0; y < h; y++) {
        for (let x = 0; x < w; x++) {
          const p = (y * w + x) * 4;
          const [r, g, b] = [rgba[p], rgba[p + 1], rgba[p + 2]];
          data[y * w + x] = 16 + (65.738 * r + 129.057 * g + 25.064 * b) / 256;
          if (x % 2 === 0 && y % 2 === 0) {
            const c = (y / 2) * (w / 2) + x / 2;
            data[u + c] = 128 + (-37.945 * r - 74.494 * g + 112.439 * b) / 256;
            data[v + c] = 128 + (112.439 * r - 94.154 * g - 18.285 * b) / 256;
          }
        }
      }
      // BT.601 limited range, as the conversion above (and as a camera frame without a colour space is taken).
      const colorSpace = { matrix: 'smpte170m', primaries: 'smpte170m', transfer: 'smpte170m', fullRange: false };
      return new VideoFrame(data, { format: 'I420', codedWidth: w, codedHeight: h, timestamp: i * 33333, colorSpace });
    };
    const frames = Array.from({ length: 80 }, (_, i) => i420(scene.render(i), i));
    const out = {};
    // 'i420': the region read as I420 and converted in Rust (the tracker is
    // passed), against the browser's RGBA conversion of the whole frame.
    for (const way of ['videoframe', 'canvas', 'i420']) {
      const kind = way === 'canvas' ? 'canvas' : 'videoframe';
      const canvas = new OffscreenCanvas(w, h);
      const reader = new FrameReader(canvas.getContext('2d', { willReadFrequently: true }), kind);
      const first = new Uint8Array(w * h * 4);
      await reader.read(frames[0], first, w, h);
      const whole = new Tracker(first, w, h, scene.initialBox(), { seed: 3 });
      const part = new Tracker(first, w, h, scene.initialBox(), { seed: 3 });
      const box = {};
      let worst = 0;
      let regions = 0;
      // How many frames went the I420 way (writeI420 called).
      let converted = 0;
      const writeI420 = part.writeI420;
      part.writeI420 = (...args) => (converted++, writeI420.apply(part, args));
      for (let i = 1; i < frames.length; i++) {
        await reader.read(frames[i], whole.frameBuffer(), w, h);
        const r = part.nextRegion(box);
        if (r.width * r.height < w * h) regions++;
        await reader.read(frames[i], part.frameBuffer(), w, h, r, way === 'i420' ? part : null);
        whole.trackBuffer();
        part.trackBuffer();
        worst = Math.max(worst, Math.hypot(whole.x - part.x, whole.y - part.y));
      }
      out[way] = { worst, regions, converted, frames: frames.length - 1, kept: reader.kind === kind };
      whole.free();
      part.free();
    }
    for (const f of frames) f.close();
    scene.free();
    return out;
  });
}

test('region reads track as full-frame reads do: the same tips within 0.1 px, VideoFrame.copyTo (RGBA, and I420 converted in Rust) and the canvas', async () => {
  const context = await launchChromium({ viewport: { width: 1280, height: 720 } });
  try {
    const page = await context.newPage();
    await page.goto(server.url, { waitUntil: 'load' });
    const result = await regionAgainstWhole(page);
    for (const [kind, r] of Object.entries(result)) {
      console.log(
        `# ${kind}: region reads against whole-frame reads, largest tip difference ${r.worst.toFixed(4)} px; ` +
          `${r.regions} of ${r.frames} frames read a region only, ${r.converted} converted from I420 in Rust`,
      );
      assert.ok(r.kept, `the ${kind} reader kept to its way`);
      assert.equal(r.converted > r.frames / 2, kind === 'i420', `${kind}: ${r.converted} frames converted from I420 in Rust`);
      assert.ok(r.worst <= 0.1, `${kind}: tips ${r.worst} px apart`);
      assert.ok(r.regions > r.frames / 2, `${kind}: only ${r.regions} frames read a region`);
    }
  } finally {
    await context.close();
  }
});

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
