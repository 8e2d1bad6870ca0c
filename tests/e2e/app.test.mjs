// The page end to end in headless Chromium: a fake camera playing .y4m clips
// written by the CLI from synthetic scenes (with exact truth), the demo, the
// pointer and its dwell click, permission denied, the network log, axe, and
// the latency from the frame's arrival to the pointer update (printed, not asserted).

import assert from 'node:assert/strict';
import { mkdirSync, mkdtempSync, readFileSync, rmSync } from 'node:fs';
import { createRequire } from 'node:module';
import { tmpdir } from 'node:os';
import path from 'node:path';
import { after, before, test } from 'node:test';
import { CSP, serve } from '../../scripts/serve.mjs';
import { launchChromium, watchPage } from './browser.mjs';
import { ROOT, clip as writeClip, errorsByFrame, framesWithTip, median, problems, quantile, recordFrames } from './helpers.mjs';

// Screenshots go to target/screenshots/; UPDATE_SCREENSHOTS=1 writes the
// README's copies in docs/ instead (so that a test run leaves the tree clean).
const DOCS = process.env.UPDATE_SCREENSHOTS === '1'
  ? path.join(ROOT, 'docs')
  : path.join(ROOT, 'target', 'screenshots');
const axeSource = readFileSync(createRequire(import.meta.url).resolve('axe-core/axe.min.js'), 'utf8');
const VIEWPORT = { width: 1280, height: 720 };

let server;
let tmp;
const clips = {};
const requests = [];
const cspHeaders = [];

before(async () => {
  tmp = mkdtempSync(path.join(tmpdir(), 'finger-mouse-e2e-'));
  clips['518'] = writeClip(tmp, '518');
  clips.hold = writeClip(tmp, 'hold');
  server = await serve({ port: 0, root: path.join(ROOT, 'dist'), quiet: true });
  mkdirSync(DOCS, { recursive: true });
});

after(async () => {
  await server?.close();
  if (tmp) rmSync(tmp, { recursive: true, force: true });
});

/** A browser (fake camera playing `video`, or none) and a page on `rel`. */
async function open(rel, { video, extraArgs = [], initScript } = {}) {
  const context = await launchChromium({ fakeVideo: video, extraArgs, viewport: VIEWPORT });
  const page = await context.newPage();
  const log = watchPage(page);
  page.on('response', (r) => {
    if (r.request().resourceType() === 'document') cspHeaders.push(r.headers()['content-security-policy']);
  });
  if (initScript) await page.addInitScript(initScript);
  await page.addInitScript(recordFrames);
  await page.goto(new URL(rel, server.url).href, { waitUntil: 'load' });
  const done = async () => {
    requests.push(...log.requests);
    await context.close();
  };
  return { context, page, log, done };
}

async function axe(page, label) {
  await page.evaluate(axeSource);
  const v = await page.evaluate(async () => {
    const r = await globalThis.axe.run(document, { resultTypes: ['violations'] });
    return r.violations.map((x) => ({ id: x.id, impact: x.impact, help: x.help, nodes: x.nodes.map((n) => n.target.join(' ')) }));
  });
  const bad = v.filter((x) => x.impact === 'serious' || x.impact === 'critical');
  assert.deepEqual(bad, [], `${label}: axe reports ${JSON.stringify(bad, null, 1)}`);
}

test('camera: ?start&init=auto finds the marker, tips follow the truth, the pointer follows the tip (mirrored)', async () => {
  const { page, log, done } = await open('?start&init=auto', { video: clips['518'].file });
  try {
    const frames = await framesWithTip(page, 150);
    const tips = frames.filter((f) => f.tip).map((f) => f.tip);
    // Each tip against the truth of the clip frame it came from (the frame's
    // stamped index), not the nearest point of the whole path.
    const { errors, unknown } = errorsByFrame(frames, clips['518'].truth);
    const med = median(errors);
    console.log(`# 518 on the fake camera: ${tips.length} tips, median error ${med.toFixed(2)} px, p95 ${quantile(errors, 0.95).toFixed(2)} px, ${errors.filter((e) => e > 10).length} tips > 10 px off (each against its own frame's truth)`);
    assert.equal(unknown, 0, 'every tracked frame carries its stamp');
    assert.ok(errors.length >= 100, `${errors.length} tips scored`);
    assert.ok(med <= 1, `median error ${med} px > 1 px`);

    // The pointer moves the way the tip moves; x is mirrored for a camera facing the user.
    const mirror = await page.evaluate(() => globalThis.fingerMouse.pointer.options.mirror);
    assert.equal(mirror, true, 'the fake camera counts as facing the user');
    const withTip = frames.filter((f) => f.tip && f.state === 'tracking');
    let agreeX = 0;
    let countX = 0;
    let agreeY = 0;
    let countY = 0;
    const K = 8;
    for (let i = K; i < withTip.length; i += K) {
      const a = withTip[i - K];
      const b = withTip[i];
      const tdx = (b.tip.x - a.tip.x) * (mirror ? -1 : 1);
      const tdy = b.tip.y - a.tip.y;
      const pdx = b.pointer.x - a.pointer.x;
      const pdy = b.pointer.y - a.pointer.y;
      const edge = (p) => p.x <= 1 || p.y <= 1 || p.x >= 1278 || p.y >= 718;
      if (edge(a.pointer) || edge(b.pointer)) continue;
      if (Math.abs(tdx) > 12) {
        countX++;
        if (Math.sign(pdx) === Math.sign(tdx)) agreeX++;
      }
      if (Math.abs(tdy) > 12) {
        countY++;
        if (Math.sign(pdy) === Math.sign(tdy)) agreeY++;
      }
    }
    console.log(`# pointer direction: x ${agreeX}/${countX}, y ${agreeY}/${countY} windows agree`);
    assert.ok(countX >= 3 && agreeX / countX >= 0.8, `x: ${agreeX}/${countX}`);
    assert.ok(countY >= 3 && agreeY / countY >= 0.8, `y: ${agreeY}/${countY}`);

    // Latency from the frame's arrival to the pointer update, at 640×480 (printed:
    // no timing is asserted in a test).
    const lat = await page.evaluate(() => ({ ...globalThis.fingerMouse.latency(), reader: globalThis.fingerMouse.reader, worker: globalThis.fingerMouse.worker }));
    console.log(
      `# latency frame's arrival → pointer update (640×480, worker ${lat.worker}, ${lat.count} frames, reader ${lat.reader}): ` +
        `median ${lat.median.toFixed(2)} ms, p95 ${lat.p95.toFixed(2)} ms; read ${lat.readMedian.toFixed(2)} ms, ` +
        `track ${lat.trackMedian.toFixed(2)} ms (p95 ${lat.trackP95.toFixed(2)}), pointer+DOM ${lat.driveMedian.toFixed(2)} ms`,
    );
    assert.ok(lat.count > 0 && Number.isFinite(lat.median), `latency measured: ${JSON.stringify(lat)}`);

    await axe(page, 'camera running');
    await page.screenshot({ path: path.join(DOCS, 'screenshot-tracking.png') });
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('dwell: the finger holds still and a dwell click activates a button in the practice area', async () => {
  // Dwell off until the finger is still (so no stray click lands elsewhere first).
  const { page, log, done } = await open('?start&init=auto', {
    video: clips.hold.file,
    initScript: () => localStorage.setItem('finger-mouse:settings', JSON.stringify({ dwell: false })),
  });
  try {
    await framesWithTip(page, 5);
    // Wait for the long hold: the tip within 8 px for 20 frames in a row (the
    // particle filter jitters by a few px on a still tip).
    await page.waitForFunction(
      () => {
        const f = window.__frames.slice(-20);
        if (f.length < 20 || f.some((x) => !x.tip)) return false;
        const xs = f.map((x) => x.tip.x);
        const ys = f.map((x) => x.tip.y);
        return Math.max(...xs) - Math.min(...xs) < 8 && Math.max(...ys) - Math.min(...ys) < 8 && f[0].tip.x > 340;
      },
      null,
      { timeout: 20000, polling: 50 },
    );
    const button = page.locator('#fitts-start');
    await button.scrollIntoViewIfNeeded();
    const box = await button.boundingBox();
    const clicked = await page.evaluate(
      ({ x, y }) =>
        new Promise((resolve) => {
          const fm = globalThis.fingerMouse;
          fm.addEventListener('click', (e) => resolve({ x: e.detail.x, y: e.detail.y, id: e.detail.target?.id ?? null }), { once: true });
          fm.pointer.recenter(x, y);
          fm.setPointerOptions({ dwell: { timeMs: 800, radius: 25 } });
          setTimeout(() => resolve(null), 3500);
        }),
      { x: box.x + box.width / 2, y: box.y + box.height / 2 },
    );
    assert.ok(clicked, 'a dwell click came within 3.5 s');
    assert.equal(clicked.id, 'fitts-start');
    assert.ok(await page.locator('#fitts-area.running').isVisible(), 'the practice started');
    assert.match(await page.locator('#fitts-progress').textContent(), /highlighted circle/);
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('permission denied: a message offers the demo; the demo runs, tracks, and the practice works with the mouse', async () => {
  // No fake-UI flag: the headless browser denies the camera.
  // ?stamp: the demo writes each frame's index into its corner, so that each
  // tip is scored against its own frame's truth.
  const { page, log, done } = await open('?stamp', { extraArgs: ['--use-fake-device-for-media-stream'] });
  try {
    await axe(page, 'first screen');
    await page.locator('#btn-start').click();
    const message = page.locator('#message');
    await message.waitFor({ state: 'visible', timeout: 10000 });
    assert.match(await page.locator('#message-text').textContent(), /not allowed/);
    assert.equal(await page.evaluate(() => document.body.dataset.error), 'permission-denied');
    const demo = page.locator('#msg-demo');
    assert.ok(await demo.isVisible());
    await demo.click();
    await message.waitFor({ state: 'hidden' });

    const frames = await framesWithTip(page, 90);
    // The demo's truth: the same Scene the page plays.
    const truth = await page.evaluate(async () => {
      const { Scene, default: initScenes } = await import(new URL('js/scenes.js', location.href).href);
      await initScenes();
      const s = new Scene('518', 1, 640, 480);
      const t = Array.from({ length: s.len }, (_, i) => s.truth(i)).map((p) => (p ? [p.x, p.y] : null));
      s.free();
      return t;
    });
    // Each tip against the truth of the demo frame it came from (its stamped
    // index; demoTruth() is the frame last drawn, a frame or two ahead of
    // the one the <video> showed), not the nearest point of the path.
    const { errors, unknown } = errorsByFrame(frames, truth);
    const med = median(errors);
    console.log(`# demo: ${errors.length} tips, median error ${med.toFixed(2)} px, p95 ${quantile(errors, 0.95).toFixed(2)} px, ${errors.filter((e) => e > 10).length} tips > 10 px off (each against its own frame's truth)`);
    assert.equal(unknown, 0, 'every tracked demo frame carries its stamp');
    assert.ok(errors.length >= 60, `${errors.length} tips scored`);
    assert.ok(med <= 1, `median error ${med} px > 1 px`);
    assert.equal(await page.locator('#st-state').textContent(), 'tracking');

    // Practice with the mouse: click every highlighted target.
    await page.locator('#fitts-count').selectOption('9');
    await page.locator('#fitts-start').click();
    for (let k = 0; k <= 9; k++) {
      const t = page.locator('.target.current');
      const b = await t.boundingBox();
      await page.mouse.click(b.x + b.width / 2 + ((k * 7) % 9) - 4, b.y + b.height / 2 + ((k * 5) % 7) - 3);
      await page.waitForTimeout(60);
    }
    const row = page.locator('#fitts-results tr').first();
    await row.waitFor();
    const cells = await row.locator('td').allTextContents();
    console.log(`# practice (mouse): ${cells.join(' | ')}`);
    assert.equal(cells[0], 'mouse');
    assert.equal(cells[1], '9');
    assert.equal(cells[2], '0');
    assert.ok(Number(cells[7]) > 0, 'a throughput in bits/s');
    await page.locator('#fitts-start').click();
    await page.locator('#practice').scrollIntoViewIfNeeded();
    await axe(page, 'practice');
    await page.screenshot({ path: path.join(DOCS, 'screenshot-practice.png') });
    assert.deepEqual(problems(log), []);
  } finally {
    await done();
  }
});

test('the whole run asked only its own origin, and every page came with the CSP', () => {
  const origin = new URL(server.url).origin;
  const foreign = requests.filter((u) => !/^(data|blob):/.test(u) && new URL(u).origin !== origin);
  assert.deepEqual(foreign, []);
  assert.ok(requests.length > 0);
  assert.ok(cspHeaders.length >= 3);
  for (const h of cspHeaders) assert.equal(h, CSP);
  const html = readFileSync(path.join(ROOT, 'dist', 'index.html'), 'utf8');
  assert.match(html, /<meta http-equiv="Content-Security-Policy" content="default-src 'self'; script-src 'self' 'wasm-unsafe-eval';/);
});
