// No JavaScript exception passes through wasm (issue 28, found by
// scripts/fuzz-wasm.mjs): an exception thrown by JavaScript that wasm
// called leaves the Rust frames it crosses unfinished, and after some two
// hundred of them the module trapped ("table index is out of bounds"). A
// frame argument is now read through the typed arrays' own getters
// (crates/wasm-convert/src/rgba.rs), so a Proxy of a Uint8Array, or an
// array whose own properties throw or lie, is refused with an Error before
// anything of it is read; and an object passed to a call cannot be freed
// from inside that call (js/guard.js).

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { Gestures, HandTracker, Pointer, Tracker, wasmMemory } from '../../js/node.js';
import initScenes, { Scene } from '../../js/scenes-node.js';

await init();
await initScenes();

const scene = new Scene('518', 1);
const { width: W, height: H } = scene;
const box = scene.initialBox();
const frames = [0, 1, 2, 3, 4].map((i) => scene.render(i));

/** Frame arguments that are not what they say they are. */
function impostors() {
  return {
    'a Proxy of a Uint8Array': new Proxy(new Uint8Array(W * H * 4), {}),
    'a Proxy of a Uint8ClampedArray': new Proxy(frames[0], {}),
    'a revoked Proxy': (() => {
      const r = Proxy.revocable(new Uint8Array(4), {});
      r.revoke();
      return r.proxy;
    })(),
    'a Float32Array posing as a Uint8Array': Object.setPrototypeOf(new Float32Array(W * H), Uint8Array.prototype),
    'an object with Uint8Array.prototype': Object.create(Uint8Array.prototype),
    'a DataView': new DataView(new ArrayBuffer(W * H * 4)),
  };
}

const refused = /^Error: rgba must be a Uint8Array or Uint8ClampedArray of RGBA pixels/;

test('frames that are not typed arrays are refused before they are read, however often', () => {
  const t = new Tracker(frames[0], W, H, box, { seed: 1 });
  const hand = new HandTracker(frames[0], W, H, box, null, { seed: 2 });
  const s = new Scene('osu', 1);
  for (let round = 0; round < 60; round++) {
    for (const [what, rgba] of Object.entries(impostors())) {
      assert.throws(() => new Tracker(rgba, W, H, box), refused, what);
      assert.throws(() => new HandTracker(rgba, W, H, box, null), refused, what);
      assert.throws(() => t.reset(rgba, box), refused, what);
      assert.throws(() => t.track(rgba), refused, what);
      assert.throws(() => hand.track(rgba), refused, what);
      assert.throws(() => s.renderInto(0, rgba), refused, what);
    }
  }
  // 2,520 refusals later the module is whole: the same run as a fresh tracker's.
  const fresh = new Tracker(frames[0], W, H, box, { seed: 1 });
  for (const f of frames.slice(1)) assert.deepEqual(t.track(f), fresh.track(f));
  assert.equal(typeof new Pointer().update(1, 2, 3).x, 'number');
  for (const o of [t, hand, s, fresh]) o.free();
});

test("a frame's own buffer, byteOffset and length properties are not believed, nor run", () => {
  // Properties of its own that throw: never read.
  const boom = () => {
    throw new Error('boom');
  };
  const throwing = new Uint8Array(frames[0]);
  for (const key of ['length', 'buffer', 'byteOffset', 'byteLength']) Object.defineProperty(throwing, key, { get: boom });
  const t = new Tracker(throwing, W, H, box, { seed: 5 });
  const u = new Tracker(frames[0], W, H, box, { seed: 5 });
  assert.deepEqual(t.track(frames[1]), u.track(frames[1]));
  for (const o of [t, u]) o.free();
  // They claim a stretch of wasm memory; the frame's own bytes are read.
  const liar = new Uint8Array(frames[0]);
  Object.defineProperty(liar, 'buffer', { value: wasmMemory().buffer });
  Object.defineProperty(liar, 'byteOffset', { value: 0 });
  const a = new Tracker(liar, W, H, box, { seed: 3 });
  const b = new Tracker(frames[0], W, H, box, { seed: 3 });
  for (const f of frames.slice(1)) assert.deepEqual(a.track(f), b.track(f));
  // Rendered into, the frame itself gets the pixels, and wasm memory none.
  const s = new Scene('518', 1);
  const before = new Uint8Array(wasmMemory().buffer, 0, liar.length).slice();
  s.renderInto(2, liar);
  assert.deepEqual(new Uint8ClampedArray(liar), frames[2]);
  assert.deepEqual(new Uint8Array(wasmMemory().buffer, 0, liar.length), before);
  for (const o of [a, b, s]) o.free();
});

test('an object passed to a call cannot be freed from inside it (a valueOf of another argument)', () => {
  const g = new Gestures();
  const p = new Pointer();
  for (let i = 0; i < 300; i++) {
    const sneaky = {
      valueOf() {
        p.free();
        return 100;
      },
    };
    assert.throws(() => g.update(p, sneaky, 100, 130, 100, 18, 18, 33 * i), /^Error: Pointer\.free: called while a call of \(or with\) this Pointer runs/);
  }
  assert.equal(g.update(p, 100, 100, 130, 100, 18, 18, 1e4).phase, 'open');
  assert.equal(typeof p.x, 'number', 'the pointer is alive');
  for (const o of [g, p]) o.free();
});

test('Tracker.nextRegion(out) refuses an out that is not an object, with an Error', () => {
  const t = new Tracker(frames[0], W, H, box, { seed: 4 });
  for (const out of [1, 'x', true, null]) {
    assert.throws(() => t.nextRegion(out), /^Error: Tracker\.nextRegion: out must be an object/);
  }
  const out = {};
  assert.equal(t.nextRegion(out), out);
  t.free();
});
