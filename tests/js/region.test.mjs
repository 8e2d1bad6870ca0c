// Region reads (issue 12, item 2): `track(rgba)` copies only
// `nextRegion()` of the frame, and a zero-copy producer may write only that
// box into `frameBuffer()`. Both must track exactly as full-frame reads do
// on the same clip: the same seed, the same frames, identical estimates,
// on clips with jumps and re-entries (where the region is the whole frame
// while searching) and at two sizes.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { Tracker } from '../../js/node.js';
import initScenes, { Scene } from '../../js/scenes-node.js';

await init();
await initScenes();

/** The estimates of `frames` through `feed(tracker, frame)`, then trackBuffer() or not. */
function run(scene, frames, feed, options) {
  const t = new Tracker(frames[0], scene.width, scene.height, scene.initialBox(), options);
  const out = [];
  const regions = [];
  for (let i = 1; i < frames.length; i++) {
    regions.push(t.regionWidth * t.regionHeight);
    out.push(feed(t, frames[i]));
  }
  t.free();
  return { out, regions };
}

const full = (t, frame) => {
  t.frameBuffer().set(frame);
  t.trackBuffer();
  return t.estimate;
};

/** Only nextRegion() written, row by row, over a buffer filled with 0x55 beforehand: what the rest holds must not matter. */
function regionOnly() {
  const box = {};
  return (t, frame) => {
    const view = t.frameBuffer();
    view.fill(0x55);
    const { x, y, width, height } = t.nextRegion(box);
    const stride = t.width * 4;
    for (let r = y; r < y + height; r++) view.set(frame.subarray(r * stride + x * 4, r * stride + (x + width) * 4), r * stride + x * 4);
    t.trackBuffer();
    return t.estimate;
  };
}

for (const [name, size] of [
  ['518', [640, 480]],
  ['jump', [352, 240]],
  ['exit-reenter', [352, 240]],
  ['circle-fast', [1280, 720]],
]) {
  test(`${name} at ${size.join('×')}: track(rgba) and region-only writes give the estimates of full-frame reads`, () => {
    const scene = new Scene(name, 2, ...size);
    const frames = Array.from({ length: Math.min(scene.len, 90) }, (_, i) => scene.render(i));
    const area = scene.width * scene.height;
    for (const options of [{ seed: 4 }, { seed: 4, method: 'mean-shift' }]) {
      const want = run(scene, frames, full, options);
      const copied = run(scene, frames, (t, f) => t.track(f), options);
      const written = run(scene, frames, regionOnly(), options);
      assert.deepEqual(copied.out, want.out, `${options.method ?? 'adaptive'}: track(rgba)`);
      assert.deepEqual(written.out, want.out, `${options.method ?? 'adaptive'}: only nextRegion() written`);
      // The case was exercised: most frames read a part of the frame only.
      const partial = want.regions.filter((a) => a < area).length;
      assert.ok(partial > want.regions.length / 2, `${partial} of ${want.regions.length} frames read a region`);
    }
    scene.free();
  });
}

test('nextRegion(): the whole frame on the first frame, inside the frame, written into the object given', () => {
  const scene = new Scene('518', 1);
  const t = new Tracker(scene.render(0), scene.width, scene.height, scene.initialBox(), { seed: 1 });
  assert.deepEqual(t.nextRegion(), { x: 0, y: 0, width: scene.width, height: scene.height });
  t.track(scene.render(1));
  const out = {};
  assert.equal(t.nextRegion(out), out);
  assert.deepEqual(out, { x: t.regionX, y: t.regionY, width: t.regionWidth, height: t.regionHeight });
  assert.ok(out.width < scene.width / 2 && out.height < scene.height / 2, JSON.stringify(out));
  assert.ok(out.x >= 0 && out.y >= 0 && out.x + out.width <= scene.width && out.y + out.height <= scene.height);
  const e = t.estimate;
  assert.ok(e.x > out.x && e.x < out.x + out.width && e.y > out.y && e.y < out.y + out.height, 'the region holds the estimate');
  t.free();
  scene.free();
});

test('writeI420: an I420 block converted into the frame buffer at its place; bad blocks throw and write nothing', () => {
  const scene = new Scene('518', 1);
  const t = new Tracker(scene.render(0), scene.width, scene.height, scene.initialBox(), { seed: 1 });
  const buf = t.i420Buffer();
  assert.ok(buf.length >= (scene.width * scene.height * 3) / 2);
  // A 4×2 block: grey Y 126 (128 in RGB), then red (Y 82, U 90, V 240), U and V at half resolution.
  buf.set([126, 126, 82, 82, 126, 126, 82, 82, 128, 90, 128, 240]);
  t.writeI420(10, 20, 4, 2, 0, 4, 8, 2, 10, 2);
  const view = t.frameBuffer();
  const px = (x, y) => Array.from(view.subarray(((20 + y) * scene.width + 10 + x) * 4, ((20 + y) * scene.width + 11 + x) * 4));
  assert.deepEqual(px(0, 1), [128, 128, 128, 255]);
  assert.deepEqual(px(3, 0), [255, 1, 1, 255], "red, to libyuv's rounding");
  const before = Array.from(view.subarray(0, 64));
  assert.throws(() => t.writeI420(11, 20, 4, 2, 0, 4, 8, 2, 10, 2), /writeI420\(11, 20, 4, 2\) is not allowed: the block must lie inside the 352×240 frame and start on even coordinates/);
  assert.throws(() => t.writeI420(350, 0, 4, 2, 0, 4, 8, 2, 10, 2), /is not allowed/);
  assert.throws(() => t.writeI420(0, 0, 4, 2, 0, 4, 8, 2, buf.length, 2), /a plane reaches past i420Buffer\(\)/);
  assert.deepEqual(Array.from(t.frameBuffer().subarray(0, 64)), before);
  t.free();
  scene.free();
});
