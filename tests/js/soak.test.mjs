// Soak test (issue 6): 100 000 frames through the zero-copy path of the wasm
// tracker (frame written into frameBuffer(), then trackBuffer(), estimate
// read through the getters) and Pointer.update per frame. After a warm-up of
// 1 000 frames the wasm memory must not grow at all (nothing in the hot path
// allocates, and nothing leaks), and every estimate must stay finite.
//
// Rendering a 352×240 scene frame costs more than tracking it, so 60
// consecutive frames of the "518" scene are rendered once and played
// forwards then backwards (a continuous back-and-forth motion, as in
// scripts/bench-wasm.mjs); each is copied into the frame buffer with
// TypedArray.set, as a camera loop would.
//
// Prints frames per second and the memory size (test diagnostics).

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { Pointer, Tracker, wasmMemory } from '../../js/node.js';
import initScenes, { Scene } from '../../js/scenes-node.js';

const FRAMES = 100_000;
const WARM_UP = 1_000;
const CLIP = 60;

test(`soak: ${FRAMES} frames through frameBuffer()/trackBuffer() and Pointer.update; wasm memory flat after ${WARM_UP}`, async (t) => {
  await init();
  await initScenes();
  const scene = new Scene('518', 1);
  const { width: w, height: h } = scene;
  const first = 40;
  const frames = Array.from({ length: CLIP }, (_, i) => scene.render(first + i));
  const order = [...Array(CLIP).keys(), ...[...Array(CLIP).keys()].reverse()];
  const ib = scene.initialBox();
  const truth = scene.truth(first);
  const box = {
    x: Math.round(truth.x - (ib.width - 1) / 2),
    y: Math.round(truth.y - (ib.height - 1) / 2),
    width: ib.width,
    height: ib.height,
  };
  scene.free();
  const tracker = new Tracker(frames[0], w, h, box, { seed: 6 });
  const pointer = new Pointer({ cameraWidth: w, cameraHeight: h, pageWidth: 1280, pageHeight: 720, dwell: true, oneEuro: true });
  let view = tracker.frameBuffer();
  let warm = 0;
  let lost = 0;
  let moved = 0;
  let bad = null;
  const start = performance.now();
  let warmAt = start;
  for (let i = 1; i <= FRAMES; i++) {
    if (view.byteLength === 0) view = tracker.frameBuffer();
    view.set(frames[order[i % order.length]]);
    tracker.trackBuffer();
    const { x, y } = tracker;
    const finite = [x, y, tracker.vx, tracker.vy, tracker.confidence, tracker.nEff].every(Number.isFinite);
    if (tracker.lost) lost++;
    const s = pointer.update(tracker.lost ? NaN : x, tracker.lost ? NaN : y, i * (1000 / 30));
    if (s.moved) moved++;
    if (bad === null && !(finite && Number.isFinite(s.x) && Number.isFinite(s.y))) bad = i;
    if (i === WARM_UP) {
      warm = wasmMemory().buffer.byteLength;
      warmAt = performance.now();
    }
  }
  const end = performance.now();
  const bytes = wasmMemory().buffer.byteLength;
  const fps = ((FRAMES - WARM_UP) / (end - warmAt)) * 1000;
  const summary =
    `soak: ${FRAMES} frames of ${w}×${h} in ${((end - start) / 1000).toFixed(1)} s, ` +
    `${Math.round(fps)} frames/s after warm-up (trackBuffer + view.set + Pointer.update); ` +
    `wasm memory ${warm} bytes after ${WARM_UP} frames, ${bytes} bytes after ${FRAMES}; ` +
    `lost on ${lost} frames, cursor moved on ${moved}`;
  t.diagnostic(summary);
  assert.equal(bad, null, `a non-finite estimate or cursor at frame ${bad}`);
  assert.equal(bytes, warm, 'wasm memory grew after the warm-up');
  assert.ok(lost < FRAMES / 100, `lost on ${lost} frames of a clean back-and-forth clip`);
  tracker.free();
  pointer.free();
});
