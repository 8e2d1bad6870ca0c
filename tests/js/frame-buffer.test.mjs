// frameBuffer() views that cannot go stale unseen (issue 12, item 7): a view
// held across a memory growth, a reset() to another size, or free() is never
// silently used (trackBuffer() throws, saying why), and writing through it
// never touches another object's memory (crates/wasm/src/frame_buffer.rs
// keeps frame-buffer allocations for frame buffers only). The same for the
// MarkerFinder's frameBuffer() and the Tracker's i420Buffer() (issue 28,
// finding 7).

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

// Issue 28, finding 7: MarkerFinder.frameBuffer() and Tracker.i420Buffer()
// were plain allocations, given back to the allocator by free(): a view kept
// after free() then wrote into whatever was allocated there next (another
// tracker's tables, the allocator's own bookkeeping), which changed its
// estimates and trapped with "memory access out of bounds".

/**
 * Objects made after `makeStale()` made views and freed their owners, each
 * run against a control made the same way before, with the views filled
 * with `byte` before each object's frame is written and after it is read
 * (never between: a stale view may point at another frame buffer, whose
 * owner writes it before every frame, never at anything else): a marker
 * finder, trackers through both paths (one with many particles), a hand
 * tracker, a pointer and gestures. Asserts that every result equals its
 * control's, and so that nothing threw (a trap included).
 */
async function runsBesideStaleViews(makeStale, byte) {
  const { Gestures, HandTracker } = await import('../../js/node.js');
  const build = () => ({
    hand: new HandTracker(smallFrames[0], small.width, small.height, small.initialBox(), null, { seed: 12, particles: 80 }),
    tracker: make(small, 11),
    many: new Tracker(smallFrames[0], small.width, small.height, small.initialBox(), { seed: 13, particles: 3000 }),
    pointer: new Pointer({ cameraWidth: small.width, cameraHeight: small.height }),
    gestures: new Gestures(),
    finder: new MarkerFinder(small.width, small.height),
  });
  const control = build();
  const stale = makeStale();
  // Made right after the owners were freed: their allocations land where
  // the views point, unless that memory is kept for frames.
  const objects = build();
  const dirty = () => stale.forEach((v) => v.byteLength && v.fill(byte));
  const step = (o, i, before) => {
    before();
    o.finder.frameBuffer().set(smallFrames[i]);
    const box = o.finder.find();
    before();
    o.tracker.frameBuffer().set(smallFrames[i]);
    o.tracker.trackBuffer();
    before();
    const many = o.many.track(smallFrames[i]);
    before();
    const h = o.hand.track(smallFrames[i]);
    before();
    const g = o.gestures.update(o.pointer, o.tracker.x, o.tracker.y, o.hand.thumbX, o.hand.thumbY, 18, 18, 33 * i);
    before();
    return { box, estimate: o.tracker.estimate, many, hand: h, thumb: [o.hand.thumbX, o.hand.thumbY], gesture: g, particles: Array.from(o.tracker.particles()) };
  };
  for (let i = 1; i < smallFrames.length; i++) {
    assert.deepEqual(step(objects, i, dirty), step(control, i, () => {}), `frame ${i}`);
  }
  for (const o of [objects, control]) for (const v of Object.values(o)) v.free();
}

test('MarkerFinder.frameBuffer(): a view kept after free() writes into frame-buffer memory only, and never traps', async () => {
  await runsBesideStaleViews(() => {
    const finder = new MarkerFinder(small.width, small.height);
    const view = finder.frameBuffer();
    view.set(smallFrames[0]);
    assert.ok(finder.find(), 'the finder works on its view');
    finder.free();
    assert.throws(() => finder.find(), /this MarkerFinder has been freed/);
    return [view];
  }, 0xa5);
});

test('Tracker.i420Buffer(): a view kept after free() writes into frame-buffer memory only, and never traps', async () => {
  await runsBesideStaleViews(() => {
    // Trackers of several sizes: their I420 buffers are of the sizes of the
    // tables and particles that the objects made next allocate.
    const owners = [24, 40, 64, 352].map((side) => new Tracker(new Uint8Array(side * side * 4), side, side, { x: 4, y: 4, width: 9, height: 9 }, { seed: 1 }));
    const views = owners.map((t) => t.i420Buffer());
    owners.forEach((t, k) => assert.ok(views[k].byteLength >= (t.width * t.height * 3) / 2));
    for (const t of owners) t.free();
    return views;
  }, 0x3c);
});

test('MarkerFinder: one frameBuffer() view until memory grows; find, findAt and startTracker refuse a detached one', () => {
  const finder = new MarkerFinder(small.width, small.height);
  const control = new MarkerFinder(small.width, small.height);
  const view = finder.frameBuffer();
  assert.equal(finder.frameBuffer(), view, 'the same view: calling it before every write allocates nothing');
  view.set(smallFrames[3]);
  const filler = new MarkerFinder(2600, 2600);
  assert.equal(view.byteLength, 0, 'memory grew, so the case was exercised');
  const stale = /MarkerFinder\.(find|findAt|startTracker): the view frameBuffer\(\) last returned is stale: wasm memory grew .* Call finder\.frameBuffer\(\) again/;
  assert.throws(() => finder.find(), stale);
  assert.throws(() => finder.findAt(100, 100), stale);
  assert.throws(() => finder.startTracker(small.initialBox(), { seed: 1 }), stale);
  finder.frameBuffer().set(smallFrames[4]);
  control.frameBuffer().set(smallFrames[4]);
  assert.deepEqual(finder.find(), control.find());
  const a = finder.startTracker(small.initialBox(), { seed: 2 });
  const b = control.startTracker(small.initialBox(), { seed: 2 });
  assert.deepEqual(a.track(smallFrames[5]), b.track(smallFrames[5]));
  for (const o of [finder, control, filler, a, b]) o.free();
});

test('Tracker.writeI420 refuses while the view i420Buffer() last returned is detached', () => {
  const t = make();
  const i420 = t.i420Buffer();
  const filler = new MarkerFinder(2700, 2700);
  assert.equal(i420.byteLength, 0, 'memory grew, so the case was exercised');
  const planes = [0, 16, 16 * 16, 8, 16 * 16 + 8 * 8, 8];
  assert.throws(
    () => t.writeI420(0, 0, 16, 16, ...planes),
    /Tracker\.writeI420: the view i420Buffer\(\) last returned is stale: wasm memory grew .* Call tracker\.i420Buffer\(\) again/,
  );
  const fresh = t.i420Buffer();
  fresh.fill(128, 0, 16 * 16 + 2 * 8 * 8);
  t.writeI420(0, 0, 16, 16, ...planes);
  assert.deepEqual([...t.frameBuffer().subarray(0, 4)], [130, 130, 130, 255], 'mid grey, converted');
  for (const o of [t, filler]) o.free();
});
