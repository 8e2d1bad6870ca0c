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

import { guard, requireInit } from './guard.js';

const VIEW = Symbol('the frameBuffer() view last handed out');
const STALE = Symbol('why that view no longer is the frame buffer');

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
 * Installed on the glue's prototype (after guard()), so that trackers made by
 * `MarkerFinder.startTracker` get it too. A view made by hand from
 * `frameBufferPtr()` is the caller's to check.
 */
function frameBufferChecks(cls) {
  const proto = cls.prototype;
  const { frameBuffer, frameBufferPtr, trackBuffer, reset, free } = proto;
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
      const why =
        this[STALE] ??
        'wasm memory grew (an allocation, such as a new Tracker, grew it) and detached it, so a frame written into it since did not reach the tracker';
      throw new Error(
        `Tracker.trackBuffer: the view frameBuffer() last returned is stale: ${why}. ` +
          'Call tracker.frameBuffer() again and write the frame into that view (calling it before every write costs nothing)',
      );
    }
    trackBuffer.call(this);
  };
  proto.reset = function (...args) {
    const view = this[VIEW];
    reset.apply(this, args);
    if (view && view.byteLength !== 0 && (view.byteLength !== this.frameBufferLength || view.byteOffset !== frameBufferPtr.call(this))) {
      this[STALE] = `reset() made the frame buffer ${this.width}×${this.height} (${this.frameBufferLength} bytes), and the view is of the old one (${view.byteLength} bytes)`;
    }
  };
  proto.free = function () {
    this[VIEW] = null;
    free.call(this);
  };
  if (Symbol.dispose) proto[Symbol.dispose] = proto.free;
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

/** The module's WebAssembly.Memory (views of it go stale when it grows). */
export function wasmMemory() {
  requireInit('wasmMemory()');
  return glue.wasmMemory();
}
