// The package's JavaScript face over the wasm classes: it re-exports them with
// the two checks wasm-bindgen's glue cannot make with a readable message
// (guard.js, shared with extras.js):
//
//   * using the package before `await init()` (the glue would fail with
//     "Cannot read properties of undefined");
//   * using an object after `free()` (the glue would throw
//     "null pointer passed to rust").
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

/** A fingertip tracker; see index.d.ts. */
export class Tracker extends glue.Tracker {
  static {
    guard(glue.Tracker, 'Tracker');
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

/** A synthetic webcam scene with exact ground truth; see index.d.ts. */
export class Scene extends glue.Scene {
  static {
    guard(glue.Scene, 'Scene');
  }

  constructor(name, seed, width, height) {
    requireInit('new Scene()');
    super(name, seed, width, height);
  }

  /** The names of the scenes. */
  static names() {
    requireInit('Scene.names()');
    return glue.Scene.names();
  }
}

/** The module's WebAssembly.Memory (views of it go stale when it grows). */
export function wasmMemory() {
  requireInit('wasmMemory()');
  return glue.wasmMemory();
}
