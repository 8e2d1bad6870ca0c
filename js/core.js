// The package's JavaScript face over the wasm classes: it re-exports them and
// adds the two checks wasm-bindgen's glue cannot make with a readable message:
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
// src/wasm.rs over the crate's core. Environment-specific start-up lives in
// index.js (browsers, bundlers) and node.js (Node); a later controller
// (FingerMouse) is meant to live in its own module next to this one.

import * as glue from '../pkg/finger_mouse.js';

/** Throws a readable error when the wasm module has not been initialised. */
function requireInit(what) {
  try {
    glue.wasmMemory();
  } catch {
    throw new Error(
      `finger-mouse is not initialised: call \`await init()\` (the package's default export) before ${what}`,
    );
  }
}

const FREED = /null pointer passed to rust/;

/**
 * Wraps every method and accessor of a glue class so that a call on a freed
 * object (or with a freed object as argument) throws a readable Error.
 */
function guard(cls, name) {
  const proto = cls.prototype;
  const freed = (key) =>
    new Error(`${name}.${key}: this ${name} has been freed (free() was called); make a new ${name} to go on`);
  const wrap = (key, fn) =>
    function (...args) {
      if (this.__wbg_ptr === 0) throw freed(key);
      try {
        return fn.apply(this, args);
      } catch (e) {
        if (e instanceof Error && FREED.test(e.message)) {
          throw new Error(`${name}.${key}: an object passed to it has been freed (free() was called)`);
        }
        throw e;
      }
    };
  for (const key of Object.getOwnPropertyNames(proto)) {
    if (key === 'constructor' || key === 'free' || key.startsWith('__')) continue;
    const d = Object.getOwnPropertyDescriptor(proto, key);
    if (typeof d.value === 'function') d.value = wrap(key, d.value);
    if (d.get) d.get = wrap(key, d.get);
    if (d.set) d.set = wrap(key, d.set);
    Object.defineProperty(proto, key, d);
  }
  // free() twice, or on a never-constructed object, does nothing.
  const free = proto.free;
  proto.free = function () {
    if (this.__wbg_ptr !== 0) free.call(this);
  };
  if (Symbol.dispose) proto[Symbol.dispose] = proto.free;
}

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
