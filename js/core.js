// The package's JavaScript face over the wasm classes: it re-exports them with
// the two checks wasm-bindgen's glue cannot make with a readable message
// (guard.js, shared with extras.js):
//
//   * using the package before `await init()` (the glue would fail with
//     "Cannot read properties of undefined");
//   * using an object after `free()` (the glue would throw
//     "null pointer passed to rust");
//
// and, for the Tracker's zero-copy path, views that cannot go stale unseen
// (frameBufferChecks below).
//
// The synthetic scenes are a second wasm module (finger-mouse/scenes,
// js/scenes.js), which only the demo and the tests load.
//
// The guards are installed in each class's static block, so that a bundler
// keeps them with the class (the package declares sideEffects: false).
//
// Everything else (argument checks, messages, the work itself) is Rust:
// crates/wasm (the binding) over the core crate. Environment-specific start-up lives in
// index.js (browsers, bundlers) and node.js (Node); a later controller
// (FingerMouse) lives in controller.js.

import * as glue from '../pkg/finger_mouse.js';

import { DETACHED, guard, requireInit, staleView } from './guard.js';

const VIEW = Symbol('the frameBuffer() view last handed out');
const STALE = Symbol('why that view no longer is the frame buffer');
const I420 = Symbol('the i420Buffer() view last handed out');

/**
 * `frameBuffer()` hands out one view per frame buffer, made again only when
 * it stopped being the frame buffer (so calling it before every write costs
 * nothing); `trackBuffer()` refuses to run while the view last handed out is
 * stale, since a frame written into it did not reach the tracker:
 *
 *   * wasm memory grew (any allocation may grow it): the view is detached;
 *   * `reset()` changed the frame size: the view has the old length, or
 *     points at an allocation the tracker gave up (crates/wasm/src/
 *     frame_buffer.rs keeps such allocations for frame buffers only, so the
 *     write went nowhere harmful).
 *
 * `writeI420()` refuses in the same way to convert while the view
 * `i420Buffer()` last returned is detached (its bytes are frame-buffer memory
 * too, crates/wasm/src/frame_buffer.rs).
 *
 * Installed on the glue's prototype (after guard()), so that trackers made by
 * `MarkerFinder.startTracker` get it too. A view made by hand from
 * `frameBufferPtr()` is the caller's to check.
 */
function frameBufferChecks(cls) {
  const proto = cls.prototype;
  const { frameBuffer, frameBufferPtr, trackBuffer, reset, free, i420Buffer, writeI420 } = proto;
  proto.frameBuffer = function () {
    const view = this[VIEW];
    if (view && view.byteLength !== 0 && !this[STALE]) return view;
    this[VIEW] = frameBuffer.call(this);
    this[STALE] = null;
    return this[VIEW];
  };
  proto.frameBufferPtr = function () {
    this[VIEW] = null;
    return frameBufferPtr.call(this);
  };
  proto.trackBuffer = function () {
    const view = this[VIEW];
    if (view && (view.byteLength === 0 || this[STALE])) {
      throw staleView('Tracker', 'trackBuffer', 'tracker', 'frameBuffer', this[STALE] ?? `${DETACHED} the tracker`);
    }
    trackBuffer.call(this);
  };
  if (i420Buffer) {
    proto.i420Buffer = function () {
      this[I420] = i420Buffer.call(this);
      return this[I420];
    };
    proto.writeI420 = function (...args) {
      if (this[I420]?.byteLength === 0) throw staleView('Tracker', 'writeI420', 'tracker', 'i420Buffer', `${DETACHED} the tracker`);
      writeI420.apply(this, args);
    };
  }
  if (reset) proto.reset = function (...args) {
    const view = this[VIEW];
    reset.apply(this, args);
    if (view && view.byteLength !== 0 && (view.byteLength !== this.frameBufferLength || view.byteOffset !== frameBufferPtr.call(this))) {
      this[STALE] = `reset() made the frame buffer ${this.width}×${this.height} (${this.frameBufferLength} bytes), and the view is of the old one (${view.byteLength} bytes)`;
    }
  };
  proto.free = function () {
    this[VIEW] = this[I420] = null;
    free.call(this);
  };
  // track(rgba): only the region the tracker reads next, copied row by row
  // into the frame buffer, as the binding's own track() does, but here: one
  // TypedArray.set a row and no call into wasm per row measured 5–16 µs a
  // frame faster (352×240 to 1920×1080, Node 20) than the binding's
  // subarray + copy_to a row. Anything but a frame of the right length goes
  // to the binding, which throws the readable error.
  //
  // nextRegion(out?): that region as {x, y, width, height}, written into
  // `out` when given (no allocation per frame), for the zero-copy path.
  const { track } = proto;
  proto.track = function (rgba) {
    const len = this.frameBufferLength;
    // ArrayBuffer.isView first: it never throws (a revoked Proxy makes
    // instanceof throw); anything else goes to the binding's typed error.
    if (!(ArrayBuffer.isView(rgba) && (rgba instanceof Uint8Array || rgba instanceof Uint8ClampedArray) && rgba.length === len)) return track.call(this, rgba);
    copyRows(this.frameBuffer(), rgba, this.regionX, this.regionY, this.regionWidth, this.regionHeight, this.width);
    trackBuffer.call(this);
    return this.estimate;
  };
  proto.nextRegion = function (/** @type {any} */ out = {}) {
    if (out === null || typeof out !== 'object') {
      throw new Error(`${cls.name}.nextRegion: out must be an object to write {x, y, width, height} into, not ${out === null ? 'null' : typeof out}`);
    }
    out.x = this.regionX;
    out.y = this.regionY;
    out.width = this.regionWidth;
    out.height = this.regionHeight;
    return out;
  };
  if (Symbol.dispose) proto[Symbol.dispose] = proto.free;
}

/** Copies the rows of the box (x, y, w, h) of a `width`-wide RGBA frame from `src` to the same place in `dest`. */
function copyRows(dest, src, x, y, w, h, width) {
  const stride = width * 4;
  if (w === width) {
    dest.set(src.subarray(y * stride, (y + h) * stride), y * stride);
    return;
  }
  const row = w * 4;
  for (let at = y * stride + x * 4, end = at + h * stride; at < end; at += stride) {
    dest.set(src.subarray(at, at + row), at);
  }
}

/** A fingertip tracker; see index.d.ts. */
export class Tracker extends glue.Tracker {
  static {
    guard(glue.Tracker, 'Tracker');
    frameBufferChecks(glue.Tracker);
  }

  constructor(rgba, width, height, box, options) {
    requireInit('new Tracker()');
    super(rgba, width, height, box, options);
  }
}

/** The pointer (fingertip in, cursor and dwell clicks out); see index.d.ts. */
export class Pointer extends glue.Pointer {
  static {
    guard(glue.Pointer, 'Pointer');
  }

  constructor(options) {
    requireInit('new Pointer()');
    super(options);
  }
}

/** The index and thumb markers of one hand (Tracker's conventions); see index.d.ts. */
export class HandTracker extends glue.HandTracker {
  static {
    guard(glue.HandTracker, 'HandTracker');
    frameBufferChecks(glue.HandTracker);
  }

  constructor(rgba, width, height, indexBox, thumbBox, options, hand) {
    requireInit('new HandTracker()');
    super(rgba, width, height, indexBox, thumbBox, options, hand);
  }
}

/** Pinch, click, drag and scroll from two markers, driving a Pointer; see index.d.ts. */
export class Gestures extends glue.Gestures {
  static {
    guard(glue.Gestures, 'Gestures');
  }

  constructor(options) {
    requireInit('new Gestures()');
    super(options);
  }
}

/** The module's WebAssembly.Memory (views of it go stale when it grows). */
export function wasmMemory() {
  requireInit('wasmMemory()');
  return glue.wasmMemory();
}
