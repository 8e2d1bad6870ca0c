// FingerMouse's `worker` option in headless Chromium on the fake camera
// (the stamped "518" clip): the Worker is started and ended with the
// controller and leaves no track running; `worker: true` where the browser
// cannot fails with 'unsupported' before the camera opens, and 'auto' then
// tracks on the main thread; without MediaStreamTrackProcessor the Worker is
// fed VideoFrames of the <video>; the one-file page, from file://, tracks on
// the main thread. (latency.test.mjs compares the two threads' tips and
// latency.)

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { pathToFileURL } from 'node:url';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { startController } from './controller_page.mjs';
import { ROOT, clip as writeClip, errorsByFrame, framesWithTip, median, problems, recordFrames } from './helpers.mjs';

let server;
let tmp;
let clip;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-worker-'));
  clip = writeClip(tmp, '518');
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
});

after(async () => {
  await server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** An init script: every clone of a MediaStreamTrack in window.__clones, every getUserMedia call counted. */
function watchTracks() {
  window.__clones = [];
  window.__cameraOpened = 0;
  const clone = MediaStreamTrack.prototype.clone;
  MediaStreamTrack.prototype.clone = function () {
    const t = clone.call(this);
    window.__clones.push(t);
    return t;
  };
  const gum = navigator.mediaDevices.getUserMedia.bind(navigator.mediaDevices);
  navigator.mediaDevices.getUserMedia = (c) => {
    window.__cameraOpened++;
    return gum(c);
  };
}

/** An init script that takes `names` (globals such as MediaStreamTrackProcessor) out of the page. */
function without(names) {
  for (const n of names) delete globalThis[n];
}

/** A page of the site (the app not started) with the init scripts given, FingerMouse's module loaded. */
async function openPage(context, scripts = []) {
  const page = await context.newPage();
  const log = watchPage(page);
  await page.addInitScript(recordFrames);
  await page.addInitScript(watchTracks);
  for (const [fn, arg] of scripts) await page.addInitScript(fn, arg);
  await page.goto(server.url, { waitUntil: 'load' });
  return { page, log };
}

const start = startController;

/** Tips against their frames' truth: `{n, median}`. */
async function scored(page, n = 60) {
  const frames = await framesWithTip(page, n, 30000);
  const { errors } = errorsByFrame(frames, clip.truth);
  return { n: errors.length, median: median(errors) };
}

test('stop() ends the Worker and every track it read (the camera\'s and the clone its MediaStreamTrackProcessor read)', async () => {
  const context = await launchChromium({ fakeVideo: clip.file });
  try {
    const { page, log } = await openPage(context);
    const r = await start(page, { worker: true });
    assert.deepEqual(r, { ok: true, worker: true, reader: 'videoframe' });
    const score = await scored(page);
    console.log(`# in the Worker: ${score.n} tips, median error ${score.median.toFixed(2)} px`);
    assert.ok(score.median <= 1, `median error ${score.median} px`);
    assert.equal(page.workers().length, 1, 'one Worker runs');
    const closed = page.workers()[0].waitForEvent('close');
    const tracks = await page.evaluate(async () => {
      const fm = globalThis.__fm;
      const camera = fm.stream.getTracks();
      fm.stop();
      // A clone is disabled at once and ended a moment later (js/frame_source.js).
      const disabled = window.__clones.map((t) => t.enabled);
      const end = performance.now() + 1000;
      while (window.__clones.some((t) => t.readyState !== 'ended') && performance.now() < end) await new Promise((r) => setTimeout(r, 10));
      return { camera: camera.map((t) => t.readyState), clones: window.__clones.map((t) => t.readyState), disabled, state: fm.state };
    });
    await closed;
    assert.equal(page.workers().length, 0, 'no Worker is left');
    assert.equal(tracks.state, 'stopped');
    assert.deepEqual(tracks.camera, ['ended']);
    assert.ok(tracks.clones.length >= 1, 'the processor read a clone');
    assert.deepEqual(new Set(tracks.disabled), new Set([false]), 'every clone is disabled at once');
    assert.deepEqual(new Set(tracks.clones), new Set(['ended']), 'every clone ended');
    assert.deepEqual(problems(log), []);

    // The main thread's loop starts no Worker, and stop() ends the camera too.
    const main = await openPage(context);
    assert.deepEqual(await start(main.page, { worker: false }), { ok: true, worker: false, reader: 'videoframe' });
    await scored(main.page, 30);
    assert.equal(main.page.workers().length, 0);
    const after = await main.page.evaluate(() => {
      const camera = globalThis.__fm.stream.getTracks();
      globalThis.__fm.stop();
      return camera.map((t) => t.readyState);
    });
    assert.deepEqual(after, ['ended']);
    assert.deepEqual(problems(main.log), []);
  } finally {
    await context.close();
  }
});

test("worker: true without Worker or VideoFrame rejects with 'unsupported' before the camera opens; 'auto' tracks on the main thread", async () => {
  const context = await launchChromium({ fakeVideo: clip.file });
  try {
    for (const missing of [['Worker'], ['VideoFrame', 'MediaStreamTrackProcessor']]) {
      const { page, log } = await openPage(context, [[without, missing]]);
      const refused = await start(page, { worker: true });
      assert.equal(refused.ok, false, `without ${missing}`);
      assert.equal(refused.code, 'unsupported');
      assert.match(refused.message, /^worker: true, but this browser cannot track in a Worker/);
      assert.equal(await page.evaluate(() => window.__cameraOpened), 0, 'the camera was not opened');
      const auto = await start(page, {});
      assert.equal(auto.ok, true);
      assert.equal(auto.worker, false, `without ${missing}, 'auto' tracks on the main thread`);
      const score = await scored(page, 30);
      console.log(`# without ${missing.join(' and ')}: worker 'auto' on the main thread (${auto.reader}), ${score.n} tips, median error ${score.median.toFixed(2)} px`);
      assert.ok(score.median <= 1, `median error ${score.median} px`);
      assert.equal(page.workers().length, 0);
      await page.evaluate(() => globalThis.__fm.stop());
      assert.deepEqual(problems(log), []);
      await page.close();
    }
  } finally {
    await context.close();
  }
});

test('without MediaStreamTrackProcessor the Worker is sent a VideoFrame of the <video> per frame, and tracks as accurately', async () => {
  const context = await launchChromium({ fakeVideo: clip.file });
  try {
    const { page, log } = await openPage(context, [[without, ['MediaStreamTrackProcessor']]]);
    const r = await start(page, {});
    assert.deepEqual(r, { ok: true, worker: true, reader: 'videoframe' });
    const score = await scored(page);
    const { pause, clones } = await page.evaluate(async () => {
      const fm = globalThis.__fm;
      // pause() and resume() reach the Worker's pointer.
      fm.pause();
      const paused = fm.pointer.paused;
      fm.resume();
      return { pause: [paused, fm.pointer.paused], clones: window.__clones.length };
    });
    console.log(`# the Worker fed VideoFrames of the <video>: ${score.n} tips, median error ${score.median.toFixed(2)} px`);
    assert.ok(score.median <= 1, `median error ${score.median} px`);
    assert.deepEqual(pause, [true, false]);
    assert.equal(clones, 0, 'no processor, no clone');
    assert.equal(page.workers().length, 1);
    const closed = page.workers()[0].waitForEvent('close');
    await page.evaluate(() => globalThis.__fm.stop());
    await closed;
    assert.equal(page.workers().length, 0);
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});

test('the one-file page from file:// tracks on the main thread (its build starts no Worker)', async () => {
  const context = await launchChromium({ fakeVideo: clip.file, viewport: { width: 1280, height: 800 } });
  try {
    const page = await context.newPage();
    const log = watchPage(page);
    await page.addInitScript(recordFrames);
    await page.goto(`${pathToFileURL(path.join(ROOT, 'dist', 'finger-mouse.html')).href}?start&init=auto`, { waitUntil: 'load' });
    await framesWithTip(page, 30);
    assert.equal(await page.evaluate(() => globalThis.fingerMouse.worker), false);
    assert.equal(page.workers().length, 0);
    assert.deepEqual(problems(log), []);
  } finally {
    await context.close();
  }
});
