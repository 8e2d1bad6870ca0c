// frameBuffer() views that cannot go stale unseen (issue 12, item 7): a view
// held across a memory growth, a reset() to another size, or free() is never
// silently used (trackBuffer() throws, saying why), and writing through it
// never touches another object's memory (crates/wasm/src/frame_buffer.rs
// keeps frame-buffer allocations for frame buffers only).

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { MarkerFinder, Pointer, Tracker, wasmMemory } from '../../js/node.js';
import initScenes, { Scene } from '../../js/scenes-node.js';

await init();
await initScenes();

const small = new Scene('518', 1);
const large = new Scene('518', 1, 640, 480);
const smallFrames = Array.from({ length: 30 }, (_, i) => small.render(i));

const make = (scene = small, seed = 3) => new Tracker(scene.render(0), scene.width, scene.height, scene.initialBox(), { seed });

/** Tracks frames 1..29 of the small scene through the zero-copy path, calling `before(i)` before each write. */
function run(tracker, before = () => {}) {
  const out = [];
  for (let i = 1; i < smallFrames.length; i++) {
    before(i);
    tracker.frameBuffer().set(smallFrames[i]);
    tracker.trackBuffer();
    out.push(tracker.estimate);
  }
  return out;
}

test('frameBuffer() returns one view until it goes stale, then a new one', () => {
  const t = make();
  const view = t.frameBuffer();
  assert.equal(t.frameBuffer(), view, 'the same view: calling it before every write allocates nothing');
  assert.equal(view.byteOffset, t.frameBufferPtr());
  const before = wasmMemory().buffer.byteLength;
  const filler = new MarkerFinder(2000, 2000);
  assert.ok(wasmMemory().buffer.byteLength > before, 'memory grew, so the case was exercised');
  assert.equal(view.byteLength, 0, 'the old view is detached');
  const fresh = t.frameBuffer();
  assert.notEqual(fresh, view);
  assert.equal(fresh.buffer, wasmMemory().buffer);
  assert.equal(fresh.byteLength, t.frameBufferLength);
  filler.free();
  t.free();
});

test('after memory grows, trackBuffer() refuses the detached view until frameBuffer() is called again', () => {
  const t = make();
  const control = make();
  const view = t.frameBuffer();
  view.set(smallFrames[1]);
  t.trackBuffer();
  const filler = new MarkerFinder(2500, 2500);
  assert.equal(view.byteLength, 0);
  assert.throws(() => view.set(smallFrames[2]), TypeError, 'TypedArray.set refuses a detached view');
  view[0] = 1; // an element write is silently dropped
  assert.throws(
    () => t.trackBuffer(),
    /Tracker.trackBuffer: the view frameBuffer\(\) last returned is stale: wasm memory grew .* Call tracker.frameBuffer\(\) again/,
  );
  // The tracker is unchanged by the refused call and goes on.
  control.track(smallFrames[1]);
  t.frameBuffer().set(smallFrames[2]);
  t.trackBuffer();
  assert.deepEqual(t.estimate, control.track(smallFrames[2]));
  for (const o of [t, control, filler]) o.free();
});

test('reset() to another size: the old view is refused, and writing through it touches no other object', () => {
  const t = make();
  const old = t.frameBuffer();
  t.reset(large.render(0), large.initialBox(), large.width, large.height);
  assert.throws(() => t.trackBuffer(), /stale: reset\(\) made the frame buffer 640×480 \(1228800 bytes\), and the view is of the old one \(337920 bytes\)/);
  // Objects made after the reset, written over through the stale view before
  // every frame, track exactly as a control that nothing writes over.
  const pointer = new Pointer({ cameraWidth: 352, cameraHeight: 240 });
  const other = make(small, 5);
  const control = make(small, 5);
  const garbage = () => old.byteLength && old.fill(0xff);
  const got = run(other, (i) => {
    garbage();
    pointer.update(smallFrames.length - i, 100, 33 * i);
  });
  assert.deepEqual(got, run(control));
  assert.equal(pointer.options.cameraWidth, 352);
  // The new view works.
  large.renderInto(1, t.frameBuffer());
  t.trackBuffer();
  assert.ok(!t.lost);
  // Back to the smaller size: the allocation is kept, the view is made anew.
  const big = t.frameBuffer();
  t.reset(small.render(0), small.initialBox(), small.width, small.height);
  assert.throws(() => t.trackBuffer(), /stale: reset\(\) made the frame buffer 352×240/);
  const again = t.frameBuffer();
  assert.equal(again.byteOffset, big.byteOffset, 'a smaller frame keeps the allocation');
  assert.equal(again.byteLength, 352 * 240 * 4);
  for (const o of [t, pointer, other, control]) o.free();
});

test('free(): a view still held points at frame-buffer memory only', () => {
  const t = make();
  const old = t.frameBuffer();
  t.free();
  assert.throws(() => t.trackBuffer(), /this Tracker has been freed/);
  const pointer = new Pointer();
  const next = make(small, 6);
  const control = make(small, 6);
  // The freed frame buffer went to the pool that only frame buffers are
  // taken from (the last given up first): the next tracker's is that one.
  assert.equal(next.frameBuffer().byteOffset, old.byteOffset);
  const got = run(next, () => old.byteLength && old.fill(0x7f));
  assert.deepEqual(got, run(control));
  for (const o of [pointer, next, control]) o.free();
});

test('a view made by hand from frameBufferPtr() is the caller\'s: trackBuffer() does not judge it', () => {
  const t = make();
  const control = make();
  t.frameBuffer();
  const ptr = t.frameBufferPtr();
  new MarkerFinder(2200, 2200).free(); // grows memory: the view frameBuffer() made is detached
  new Uint8Array(wasmMemory().buffer, ptr, t.frameBufferLength).set(smallFrames[1]);
  t.trackBuffer();
  assert.deepEqual(t.estimate, control.track(smallFrames[1]));
  for (const o of [t, control]) o.free();
});
