// The gestures from JavaScript (Node, js/ over the built pkg/): Gestures
// driving a Pointer through a constructed pinch and gesture_driver.js's pure
// step, and HandTracker on a frame drawn by hand (a red and a blue square).

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { Gestures, HandTracker, Pointer } from '../../js/node.js';
import { gestureActs, gestureStep } from '../../js/gesture_driver.js';

test('a quick pinch through Gestures is one click at the cursor, and the step says so', async () => {
  await init();
  const pointer = new Pointer({ cameraWidth: 640, cameraHeight: 480, dwell: false });
  const gestures = new Gestures({ clicks: 'pinch' });
  const steps = [];
  let t = 0;
  for (const gap of [60, 60, 40, 10, 10, 40, 60, 60]) {
    const g = gestures.update(pointer, 300, 200, 300 + gap, 200, 20, 20, t);
    steps.push(gestureStep(g));
    t += 33;
  }
  const acting = steps.filter(gestureActs);
  assert.equal(acting.length, 1);
  assert.deepEqual([acting[0].click, acting[0].press, acting[0].release], [true, false, false]);
  assert.equal(acting[0].x, pointer.x);
  // postMessage-able: plain data only.
  assert.deepEqual(structuredClone(acting[0]), acting[0]);
  assert.throws(() => new Gestures({ clicks: 'tap' }), /clicks = "tap".*'dwell', 'pinch' or 'both'/);
  assert.throws(() => gestures.update({}, 0, 0, 0, 0, 1, 1, 0));
  gestures.free();
  pointer.free();
});

test('HandTracker finds a thumb of its colour and keeps Tracker\'s conventions', async () => {
  await init();
  const [w, h] = [160, 120];
  const frame = new Uint8ClampedArray(w * h * 4);
  const square = (x0, y0, rgb) => {
    for (let y = y0; y < y0 + 12; y++) for (let x = x0; x < x0 + 12; x++) frame.set([...rgb, 255], (y * w + x) * 4);
  };
  for (let i = 0; i < w * h; i++) frame.set([200, 170, 140, 255], i * 4); // skin-ish background
  square(40, 40, [220, 30, 30]);
  square(90, 70, [30, 72, 190]);
  const hand = new HandTracker(frame, w, h, { x: 39, y: 39, width: 14, height: 14 }, null, { seed: 1 }, { thumbColor: 'blue' });
  for (let i = 0; i < 5; i++) hand.track(frame);
  assert.ok(Math.abs(hand.x - 45.5) < 2 && Math.abs(hand.y - 45.5) < 2, `${hand.x}, ${hand.y}`);
  assert.ok(!hand.thumbLost, 'the blue square is found');
  assert.ok(Math.abs(hand.thumbX - 95.5) < 3 && Math.abs(hand.thumbY - 75.5) < 3, `${hand.thumbX}, ${hand.thumbY}`);
  const r = hand.nextRegion();
  assert.ok(r.width > 0 && r.height > 0);
  hand.frameBuffer().set(frame);
  hand.trackBuffer();
  assert.throws(() => new HandTracker(frame, w, h, { x: 39, y: 39, width: 14, height: 14 }, null, {}, { thumbColor: 'purple' }), /purple/);
  hand.free();
  assert.throws(() => hand.x, /freed|free/);
});
