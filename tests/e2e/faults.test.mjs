// Camera faults in the page, end to end in headless Chromium: no camera,
// camera busy, the track ending (reconnected automatically, or every try
// failing, or the page stopped during a try), the tab hidden and shown
// again, and the resolution changing mid-stream (a canvas stream in place of
// the camera). (Permission denied is tested in app.test.mjs.)
//
// One Chromium with the fake camera serves every test but "no camera", which
// launches one without a fake device; each test has its own page.

import assert from 'node:assert/strict';
import { mkdtempSync, rmSync } from 'node:fs';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, clip, errorsByFrame, framesWithTip, median, problems, recordFrames, truthOf } from './helpers.mjs';

const VIEWPORT = { width: 1280, height: 720 };

let server;
let tmp;
let clip518;
let context;

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-faults-'));
  clip518 = clip(tmp, '518');
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
  context = await launchChromium({ fakeVideo: clip518.file, viewport: VIEWPORT });
});

after(async () => {
  await context?.close();
  await server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** A page of `ctx` on `rel`, recording frames and the controller's fault events. */
async function open(rel, { ctx = context, initScript } = {}) {
  const page = await ctx.newPage();
  const log = watchPage(page);
  if (initScript) await page.addInitScript(initScript);
  await page.addInitScript(recordFrames);
  await page.addInitScript(() => {
    // The controller's events, and what the live region said.
    window.__events = [];
    const seen = new WeakSet();
    const hook = () => {
      const fm = globalThis.fingerMouse;
      if (fm && !seen.has(fm)) {
        seen.add(fm);
        for (const type of ['state', 'error', 'reconnecting', 'reconnected', 'visibility']) {
          fm.addEventListener(type, (e) => window.__events.push({ type, t: performance.now(), ...e.detail, error: undefined }));
        }
      }
      requestAnimationFrame(hook);
    };
    requestAnimationFrame(hook);
    window.__live = [];
    addEventListener('DOMContentLoaded', () => {
      new MutationObserver(() => {
        const t = document.getElementById('live').textContent;
        if (t) window.__live.push(t);
      }).observe(document.getElementById('live'), { childList: true, characterData: true, subtree: true });
    });
  });
  await page.goto(new URL(rel, server.url).href, { waitUntil: 'load' });
  return { page, log, done: () => page.close() };
}

const events = (page, type) => page.evaluate((t) => window.__events.filter((e) => e.type === t), type);

/** Ends the camera's video track for real, as unplugging does (a stopped track fires no 'ended' itself). */
const endTrack = (page) =>
  page.evaluate(() => {
    const track = globalThis.fingerMouse.stream.getVideoTracks()[0];
    track.stop();
    track.dispatchEvent(new Event('ended'));
    window.__endedAt = performance.now();
    return track.readyState;
  });

/** The message's buttons that are shown, and which element has the focus. */
const messageState = (page) =>
  page.evaluate(() => ({
    text: document.getElementById('message-text').textContent,
    shown: !document.getElementById('message').hidden,
    buttons: [...document.querySelectorAll('#message button')].filter((b) => !b.hidden).map((b) => b.id),
    focus: document.activeElement?.id,
    error: document.body.dataset.error,
  }));

test('no camera: Start camera with no video device says so and offers Retry and the demo', async () => {
  // A real "no camera": Chromium without the fake device (the container has
  // none), the permission prompt accepted.
  const ctx = await launchChromium({ extraArgs: ['--use-fake-ui-for-media-stream'], viewport: VIEWPORT });
  try {
    const { page, log } = await open('', { ctx });
    await page.locator('#btn-start').click();
    await page.locator('#message').waitFor({ state: 'visible', timeout: 10000 });
    const m = await messageState(page);
    assert.match(m.text, /No camera was found\. Plug one in and retry, or try the demo\./);
    assert.equal(m.error, 'no-camera');
    assert.deepEqual(m.buttons, ['msg-retry', 'msg-camera', 'msg-demo', 'msg-close']);
    assert.equal(m.focus, 'msg-demo');
    assert.equal(await page.locator('#st-state').textContent(), 'idle');
    assert.deepEqual(problems(log), []);
  } finally {
    await ctx.close();
  }
});

test('camera busy: NotReadableError says another program may have it, with Retry and the demo; Retry works once it is free', async () => {
  // getUserMedia fails as a camera held by another program fails, once.
  const { page, log, done } = await open('', {
    initScript: () => {
      const real = navigator.mediaDevices.getUserMedia.bind(navigator.mediaDevices);
      let busy = true;
      navigator.mediaDevices.getUserMedia = (c) => {
        if (!busy) return real(c);
        busy = false;
        return Promise.reject(new DOMException('Could not start video source', 'NotReadableError'));
      };
    },
  });
  try {
    await page.locator('#btn-start').click();
    await page.locator('#message').waitFor({ state: 'visible', timeout: 10000 });
    const m = await messageState(page);
    assert.match(m.text, /The camera is busy: another program or tab may be using it\./);
    assert.equal(m.error, 'camera-busy');
    assert.deepEqual(m.buttons, ['msg-retry', 'msg-camera', 'msg-demo', 'msg-close']);
    assert.equal(m.focus, 'msg-demo');
    await page.locator('#msg-retry').click();
    await framesWithTip(page, 10);
    assert.equal(await page.evaluate(() => globalThis.fingerMouse.source), 'camera');
    assert.equal((await messageState(page)).shown, false);
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('track ended: the page says so, reconnects after 0.5 s and goes on tracking with the same tracker, the pointer not jumping', async () => {
  const { page, log, done } = await open('?start&init=auto');
  try {
    await framesWithTip(page, 40);
    const before = await page.evaluate(() => {
      window.__tracker = globalThis.fingerMouse.tracker;
      window.__video = globalThis.fingerMouse.video;
      window.__oldStream = globalThis.fingerMouse.stream;
      return window.__frames.length;
    });
    assert.equal(await endTrack(page), 'ended');
    // At once: the state, the message and the announcement of try 1.
    await page.waitForFunction(() => document.body.dataset.reconnect === '1/4', null, { timeout: 2000 });
    const during = await messageState(page);
    assert.ok(during.shown);
    assert.match(during.text, /The camera stopped \(unplugged or taken by another program\)\. Reconnecting: try 1 of 4\./);
    assert.deepEqual(during.buttons, ['msg-close'], 'no Retry while the page retries');
    assert.equal(await page.locator('#st-state').textContent(), 'reconnecting');
    assert.equal(await page.evaluate(() => globalThis.fingerMouse.pointer.paused), true, 'the pointer waits');
    const [nonFatal] = (await events(page, 'error')).filter((e) => e.code === 'track-ended');
    assert.equal(nonFatal.fatal, false);
    const [first] = await events(page, 'reconnecting');
    assert.equal(first.attempt, 1);
    assert.equal(first.attempts, 4);
    assert.equal(first.delayMs, 500);

    // Back within the first try: the same tracker, the same video element, a new stream.
    await page.waitForFunction(() => window.__events.some((e) => e.type === 'reconnected'), null, { timeout: 5000 });
    const back = await page.evaluate(() => {
      const fm = globalThis.fingerMouse;
      const r = window.__events.find((e) => e.type === 'reconnected');
      return {
        attempt: r.attempt,
        after: r.t - window.__endedAt,
        sameTracker: fm.tracker === window.__tracker,
        sameVideo: fm.video === window.__video && fm.video.srcObject === fm.stream,
        newStream: fm.stream !== window.__oldStream,
        oldTracks: window.__oldStream.getTracks().map((t) => t.readyState),
        live: window.__live.join(' | '),
      };
    });
    console.log(`# track ended → reconnected on try ${back.attempt} after ${back.after.toFixed(0)} ms`);
    assert.equal(back.attempt, 1);
    assert.ok(back.after >= 500, 'not before the first delay');
    assert.ok(back.sameTracker && back.sameVideo && back.newStream, JSON.stringify(back));
    assert.deepEqual(back.oldTracks, ['ended']);
    assert.match(back.live, /The camera stopped\. Reconnecting: try 1 of 4 in 0\.5 seconds\./);

    // Tracking goes on: tips after the gap follow the clip's truth.
    await page.waitForFunction((n) => window.__frames.slice(n).filter((f) => f.tip).length >= 60, before, { timeout: 15000, polling: 100 });
    const frames = await page.evaluate(() => window.__frames);
    // The first frame after the gap (at least the 0.5 s before the first try).
    const gapEnd = frames.findIndex((f, i) => i >= before && f.t - frames[i - 1].t > 400);
    assert.ok(gapEnd >= before, 'a frame after the gap');
    const pre = frames[gapEnd - 1];
    const post = frames[gapEnd];
    // The pointer treats the gap as an interruption: the first frame after it moves nothing.
    assert.ok(Math.hypot(post.pointer.x - pre.pointer.x, post.pointer.y - pre.pointer.y) < 0.5, `jumped from ${JSON.stringify(pre.pointer)} to ${JSON.stringify(post.pointer)}`);
    const { errors, unknown } = errorsByFrame(frames.slice(gapEnd), clip518.truth);
    console.log(`# after reconnecting: ${errors.length} tips, median error ${median(errors).toFixed(2)} px (each against its own frame's truth)`);
    assert.equal(unknown, 0, 'every tracked frame carries its stamp');
    assert.ok(median(errors) <= 1, `median error ${median(errors)} px`);
    assert.equal(await page.locator('#st-state').textContent(), 'tracking');
    assert.equal((await messageState(page)).shown, false);
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('track ended and every try fails: four tries at 0.5, 1, 2, 4 s, then the fatal message with Retry (focused) and the demo', async () => {
  const { page, log, done } = await open('?start&init=auto');
  try {
    await framesWithTip(page, 10);
    // From now on the camera is gone.
    await page.evaluate(() => {
      window.__calls = 0;
      navigator.mediaDevices.getUserMedia = () => {
        window.__calls++;
        return Promise.reject(new DOMException('Requested device not found', 'NotFoundError'));
      };
    });
    await endTrack(page);
    await page.waitForFunction(() => document.body.dataset.error === 'track-ended' && globalThis.fingerMouse.state === 'error', null, { timeout: 12000, polling: 100 });
    const r = await page.evaluate(() => ({
      tries: window.__events.filter((e) => e.type === 'reconnecting').map((e) => [e.attempt, e.delayMs, e.code ?? null]),
      fatal: window.__events.filter((e) => e.type === 'error' && e.fatal).map((e) => e.code),
      calls: window.__calls,
      took: performance.now() - window.__endedAt,
    }));
    console.log(`# every try failed: ${r.calls} tries, fatal after ${r.took.toFixed(0)} ms`);
    assert.deepEqual(r.tries, [[1, 500, null], [2, 1000, 'no-camera'], [3, 2000, 'no-camera'], [4, 4000, 'no-camera']]);
    assert.equal(r.calls, 4);
    assert.deepEqual(r.fatal, ['track-ended']);
    assert.ok(r.took >= 7500, `gave up after ${r.took} ms`);
    const m = await messageState(page);
    assert.match(m.text, /The camera stopped \(unplugged or taken by another program\)\. Retry, pick another camera, or try the demo\./);
    assert.ok(m.buttons.includes('msg-retry') && m.buttons.includes('msg-demo'), m.buttons.join());
    assert.equal(m.focus, 'msg-retry');
    // No try after the last.
    await page.waitForTimeout(600);
    assert.equal(await page.evaluate(() => window.__calls), 4);
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('stopping during a try cancels it: the stream it opens is closed, no try follows', async () => {
  const { page, log, done } = await open('?start&init=auto');
  try {
    await framesWithTip(page, 10);
    // Each try takes 400 ms to open the camera, and we keep what it opens.
    await page.evaluate(() => {
      const real = navigator.mediaDevices.getUserMedia.bind(navigator.mediaDevices);
      window.__opened = [];
      window.__calls = 0;
      navigator.mediaDevices.getUserMedia = async (c) => {
        window.__calls++;
        await new Promise((r) => setTimeout(r, 400));
        const s = await real(c);
        window.__opened.push(s);
        return s;
      };
    });
    await endTrack(page);
    await page.waitForFunction(() => window.__calls === 1, null, { timeout: 3000, polling: 20 });
    await page.locator('#btn-stop').click(); // while getUserMedia is under way
    await page.waitForFunction(() => window.__opened.length === 1, null, { timeout: 3000, polling: 50 });
    await page.waitForTimeout(1200);
    const r = await page.evaluate(() => ({
      calls: window.__calls,
      tracks: window.__opened.flatMap((s) => s.getTracks().map((t) => t.readyState)),
      state: document.getElementById('st-state').textContent,
      reconnected: window.__events.some((e) => e.type === 'reconnected'),
      video: document.getElementById('fm').shadowRoot.querySelector('video').srcObject,
    }));
    assert.equal(r.calls, 1);
    assert.deepEqual(r.tracks, ['ended'], 'the stream opened after stop() was closed');
    assert.equal(r.state, 'stopped');
    assert.equal(r.reconnected, false);
    assert.equal(r.video, null);
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('tab hidden and shown again: no frames while hidden, no burst after, the pointer does not jump, tracking resumes', async () => {
  // Headless Chromium keeps every page visible: a second page brought to
  // the front, a second tab activated in the same window (CDP
  // Target.activateTarget), CDP Emulation.setFocusEmulationEnabled,
  // Browser.setWindowBounds 'minimized' and Page.setWebLifecycleState
  // 'frozen' → 'active' all left document.visibilityState 'visible' (tried
  // with Chromium 156). So the test overrides document.visibilityState and
  // document.hidden and dispatches 'visibilitychange', as a hidden tab does;
  // the browser meanwhile goes on presenting camera frames, which is the
  // harder case (a really hidden tab would also throttle them).
  const { page, log, done } = await open('?start&init=auto', {
    initScript: () => {
      let state = 'visible';
      Object.defineProperty(document, 'visibilityState', { configurable: true, get: () => state });
      Object.defineProperty(document, 'hidden', { configurable: true, get: () => state === 'hidden' });
      window.__setVisibility = (s) => {
        state = s;
        window.__visibilityAt = performance.now();
        document.dispatchEvent(new Event('visibilitychange'));
      };
    },
  });
  try {
    await framesWithTip(page, 40);
    await page.waitForFunction(() => globalThis.fingerMouse.state === 'tracking');
    const hidden = await page.evaluate(() => {
      window.__setVisibility('hidden');
      return { n: window.__frames.length, at: window.__visibilityAt, paused: globalThis.fingerMouse.pointer.paused };
    });
    assert.equal(hidden.paused, true, 'the pointer pauses with the page');
    await page.waitForTimeout(800);
    const whileHidden = await page.evaluate((n) => window.__frames.slice(n).length, hidden.n);
    assert.equal(whileHidden, 0, 'no frame handled while hidden');

    const shownAt = await page.evaluate(() => {
      window.__setVisibility('visible');
      return window.__visibilityAt;
    });
    await page.waitForFunction((n) => window.__frames.length > n, hidden.n, { timeout: 1000, polling: 20 });
    await page.waitForTimeout(1500);
    const r = await page.evaluate(({ n, at }) => {
      const f = window.__frames;
      return {
        pre: f[n - 1],
        after: f.slice(n),
        fps: globalThis.fingerMouse.fps,
        state: globalThis.fingerMouse.state,
        pausedNow: globalThis.fingerMouse.pointer.paused,
        at,
      };
    }, { n: hidden.n, at: shownAt });
    const first = r.after[0];
    const within200 = r.after.filter((f) => f.t - r.at <= 200).length;
    console.log(`# shown again: first frame after ${(first.t - r.at).toFixed(0)} ms, ${within200} frames in the first 200 ms, ${r.after.length} in 1.5 s`);
    assert.ok(first.t - r.at <= 1000, 'frames resume within 1 s');
    // The fake camera plays 30 fps: at most 6 frames in 200 ms (+1 at the edge); a burst of stale frames would be more.
    assert.ok(within200 <= 7, `${within200} frames in the first 200 ms`);
    assert.ok(r.after.length >= 20 && r.after.length <= 55, `${r.after.length} frames in the 1.5 s after showing`);
    // The gap is an interruption: the first frame after it does not move the pointer.
    assert.ok(Math.hypot(first.pointer.x - r.pre.pointer.x, first.pointer.y - r.pre.pointer.y) < 0.5, `jumped from ${JSON.stringify(r.pre.pointer)} to ${JSON.stringify(first.pointer)}`);
    assert.equal(r.pausedNow, false);
    assert.equal(r.state, 'tracking');
    assert.ok(r.after.slice(-10).every((f) => f.tip), 'tips again');
    const vis = (await events(page, 'visibility')).map((e) => e.hidden);
    assert.deepEqual(vis, [true, false]);
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('resolution changed mid-stream (640×480 → 1280×960 → 320×240): a note, tracking goes on from the same place, tips on the truth, the pointer not jumping', async () => {
  // Chromium's fake camera cannot change its resolution, so getUserMedia
  // hands out a canvas's stream instead: the fake camera (the 518 clip at
  // 640×480) plays in a detached <video>, and each of its frames is drawn,
  // scaled, into a canvas of the size __setCameraSize() asks for. The size
  // changes just before a draw, so no blank canvas is ever captured.
  const { page, log, done } = await open('?start&init=auto', {
    initScript: () => {
      const real = navigator.mediaDevices.getUserMedia.bind(navigator.mediaDevices);
      navigator.mediaDevices.getUserMedia = async (c) => {
        const cam = await real(c);
        const video = document.createElement('video');
        video.muted = true;
        video.srcObject = cam;
        await video.play();
        const canvas = document.createElement('canvas');
        canvas.width = 640;
        canvas.height = 480;
        const ctx = canvas.getContext('2d', { alpha: false });
        let next = null;
        const draw = () => {
          if (next) {
            [canvas.width, canvas.height] = next;
            next = null;
          }
          ctx.drawImage(video, 0, 0, canvas.width, canvas.height);
          video.requestVideoFrameCallback(draw);
        };
        video.requestVideoFrameCallback(draw);
        window.__setCameraSize = (w, h) => {
          next = [w, h];
        };
        const out = canvas.captureStream(30);
        out.getVideoTracks()[0].addEventListener('ended', () => cam.getTracks().forEach((t) => t.stop()));
        return out;
      };
    },
  });
  try {
    await framesWithTip(page, 40);
    await page.waitForFunction(() => globalThis.fingerMouse.state === 'tracking');
    // A valid region (the centre 80 %, in camera px) that must follow the frame.
    await page.selectOption('#region', '80');
    const [w0, h0] = [640, 480];
    for (const [w, h] of [[1280, 960], [320, 240]]) {
      const n = await page.evaluate(([w, h]) => {
        window.__events.length = 0;
        window.__setCameraSize(w, h);
        return window.__frames.length;
      }, [w, h]);
      // 60 tips at the new size.
      await page.waitForFunction(
        ([n, w]) => window.__frames.slice(n).filter((f) => f.w === w && f.tip).length >= 90,
        [n, w],
        { timeout: 8000, polling: 100 },
      );
      const r = await page.evaluate(() => ({
        frames: window.__frames,
        events: window.__events,
        state: globalThis.fingerMouse.state,
        region: globalThis.fingerMouse.pointer.options.validRegion,
        reader: globalThis.fingerMouse.reader,
        message: {
          text: document.getElementById('message-text').textContent,
          shown: !document.getElementById('message').hidden,
          buttons: [...document.querySelectorAll('#message button')].filter((b) => !b.hidden).map((b) => b.id),
          error: document.body.dataset.error,
        },
      }));
      const from = `${r.frames[n - 1].w}×${r.frames[n - 1].h}`;
      // The first frame at the new size, and the one before it.
      const at = r.frames.findIndex((f, i) => i >= n && f.w === w);
      assert.ok(at >= n, 'a frame at the new size');
      assert.ok(r.frames.slice(at).every((f) => f.w === w && f.h === h), 'every frame after it at the new size');
      const pre = r.frames[at - 1];
      const post = r.frames[at];
      // The note, not a fatal message.
      const errs = r.events.filter((e) => e.type === 'error');
      assert.deepEqual(errs.map((e) => [e.code, e.fatal]), [['resolution-changed', false]]);
      const note = `The camera changed its resolution from ${from} to ${w}×${h}: tracking goes on from the same place.`;
      assert.equal(errs[0].message, note);
      assert.ok(r.message.shown);
      assert.equal(r.message.text, note);
      assert.equal(r.message.error, 'resolution-changed');
      assert.ok(!r.message.buttons.includes('msg-retry'), r.message.buttons.join());
      assert.equal(r.state, 'tracking');
      const region = { x: 0.1 * w, y: 0.1 * h, width: 0.8 * w, height: 0.8 * h };
      for (const k of Object.keys(region)) assert.ok(Math.abs(r.region[k] - region[k]) < 0.01, `validRegion ${JSON.stringify(r.region)}`);
      // No search from scratch: the tracker starts from the window carried over.
      const states = r.events.filter((e) => e.type === 'state').map((e) => e.state);
      assert.deepEqual(states, ['searching', 'tracking']);
      const refound = r.frames.slice(at).findIndex((f) => f.tip && f.state === 'tracking');
      assert.ok(refound >= 0 && refound <= 3, `tip found again ${refound} frames after the change`);
      // The tips at the new size, back in the clip's 640×480 (pixel centres at integers).
      const back = (p) => ({ x: ((p.x + 0.5) * w0) / w - 0.5, y: ((p.y + 0.5) * h0) / h - 0.5 });
      const tips = r.frames.slice(at).filter((f) => f.tip);
      const { errors, unknown } = errorsByFrame(tips, clip518.truth, back);
      const first = errorsByFrame(tips.slice(0, 5), clip518.truth, back).errors;
      assert.equal(unknown, 0, 'every tracked frame carries its stamp');
      // The pointer (page px) across the change, and page px per clip px of
      // tip motion before and after it (the relative mapping scales with the
      // frame, so that should hold).
      const jump = Math.hypot(post.pointer.x - pre.pointer.x, post.pointer.y - pre.pointer.y);
      const gain = (fs) => {
        let page = 0;
        let tip = 0;
        for (let i = 1; i < fs.length; i++) {
          if (!fs[i].tip || !fs[i - 1].tip) continue;
          page += Math.hypot(fs[i].pointer.x - fs[i - 1].pointer.x, fs[i].pointer.y - fs[i - 1].pointer.y);
          tip += Math.hypot(fs[i].tip.x - fs[i - 1].tip.x, fs[i].tip.y - fs[i - 1].tip.y) * (w0 / fs[i].w);
        }
        return page / tip;
      };
      const gBefore = gain(r.frames.slice(Math.max(n - 90, 0), at));
      const gAfter = gain(r.frames.slice(at));
      // The hand's own motion between those two frames (clip px, from their
      // truth) is no jump: the pointer may follow it.
      const [a, b] = [truthOf(pre, clip518.truth), truthOf(post, clip518.truth)];
      const handMoved = a && b ? Math.hypot(b[0] - a[0], b[1] - a[1]) : 0;
      const allowed = 1 + handMoved * Math.max(gBefore, gAfter);
      console.log(
        `# ${from} → ${w}×${h}: tip found again ${refound} frames after the change, ${tips.length} tips, median error ${median(errors).toFixed(2)} px at 640×480 ` +
          `(first 5: ${median(first).toFixed(2)}), the pointer moved ${jump.toFixed(2)} px across the change (the hand ${handMoved.toFixed(2)} clip px), ` +
          `${gBefore.toFixed(2)} → ${gAfter.toFixed(2)} page px per clip px, reader ${r.reader}`,
      );
      assert.ok(median(errors) <= 1.5, `median error ${median(errors)} px`);
      assert.ok(gAfter >= 0.5 * gBefore && gAfter <= 2 * gBefore, `page px per clip px ${gBefore} → ${gAfter}`);
      assert.ok(jump <= allowed, `the pointer jumped ${jump} px (the hand moved ${handMoved} clip px): ${JSON.stringify(pre.pointer)} → ${JSON.stringify(post.pointer)}`);
    }
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});
