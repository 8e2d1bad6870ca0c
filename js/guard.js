// The two checks wasm-bindgen's glue cannot make with a readable message,
// shared by every class the package exports (core.js, extras.js); private to
// the package (index.js does not re-export this module).

import * as glue from '../pkg/finger_mouse.js';

/** Throws a readable error when the wasm module has not been initialised. */
export function requireInit(what) {
  try {
    glue.wasmMemory();
  } catch {
    throw new Error(
      `finger-mouse is not initialised: call \`await init()\` (the package's default export) before ${what}`,
    );
  }
}

const FREED = /null pointer passed to rust/;

/** Set on an object while one of its own calls runs, or a call it is passed to. */
const BUSY = Symbol('in a call of its own');

/**
 * The package's objects among `args`, each marked busy, with what it was
 * before; null when there are none. An argument that throws when looked at
 * (a Proxy) is none of them.
 */
function heldArgs(/** @type {unknown[]} */ args) {
  /** @type {Array<[any, unknown]> | null} */
  let held = null;
  for (const a of args) {
    if (a === null || typeof a !== 'object') continue;
    let ours = false;
    const o = /** @type {any} */ (a);
    try {
      ours = typeof o.__wbg_ptr === 'number' && o.__wbg_ptr !== 0;
    } catch {
      // not one of the package's objects
    }
    if (ours) {
      (held ??= []).push([o, o[BUSY]]);
      o[BUSY] = true;
    }
  }
  return held;
}

/**
 * Wraps every method and accessor of a glue class so that a call on a freed
 * object (or with a freed object as argument) throws a readable Error, and
 * so that `free()` called from inside one of the object's own calls (a
 * getter of the options it is reading, issue 28) throws instead of
 * detaching the object that Rust still holds.
 */
export function guard(/** @type {{ prototype: any }} */ cls, /** @type {string} */ name) {
  const proto = cls.prototype;
  const freed = (/** @type {string} */ key) =>
    new Error(`${name}.${key}: this ${name} has been freed (free() was called); make a new ${name} to go on`);
  const wrap = (/** @type {string} */ key, /** @type {Function} */ fn) =>
    /** @this {any} */
    function (/** @type {unknown[]} */ ...args) {
      if (this.__wbg_ptr === 0) throw freed(key);
      const busy = this[BUSY];
      this[BUSY] = true;
      /** @type {Array<[any, unknown]> | null} */
      let held = null;
      try {
        // An object passed to the call (Gestures.update's Pointer) is in it
        // too: an argument's valueOf may run before wasm is entered, with
        // the object's address already taken.
        held = heldArgs(args);
        return fn.apply(this, args);
      } catch (e) {
        if (e instanceof Error && FREED.test(e.message)) {
          throw new Error(`${name}.${key}: an object passed to it has been freed (free() was called)`);
        }
        throw e;
      } finally {
        // In reverse, `this` last: it may be among its own arguments.
        if (held) for (let i = held.length - 1; i >= 0; i--) held[i][0][BUSY] = held[i][1];
        this[BUSY] = busy;
      }
    };
  for (const key of Object.getOwnPropertyNames(proto)) {
    if (key === 'constructor' || key === 'free' || key.startsWith('__')) continue;
    const d = /** @type {PropertyDescriptor} */ (Object.getOwnPropertyDescriptor(proto, key));
    if (typeof d.value === 'function') d.value = wrap(key, d.value);
    if (d.get) d.get = wrap(key, d.get);
    if (d.set) d.set = wrap(key, d.set);
    Object.defineProperty(proto, key, d);
  }
  // free() twice, or on a never-constructed object, does nothing.
  const free = proto.free;
  proto.free = function () {
    if (this[BUSY]) {
      throw new Error(`${name}.free: called while a call of (or with) this ${name} runs (from a getter, a valueOf or a Proxy it is reading?); free it once that call has returned`);
    }
    if (this.__wbg_ptr !== 0) free.call(this);
  };
  if (Symbol.dispose) proto[Symbol.dispose] = proto.free;
}

/**
 * Why a view of wasm memory that a call reads was refused: it was detached
 * when wasm memory grew (any allocation may grow it), so what was written
 * into it since never reached the buffer.
 */
export const DETACHED =
  'wasm memory grew (an allocation, such as a new Tracker, grew it) and detached it, so a frame written into it since did not reach';

/**
 * The Error of `name.key` refused because the view `maker()` last returned
 * (a buffer of `owner`, e.g. `tracker`) is stale, for the reason `why`.
 */
export function staleView(name, key, owner, maker, why) {
  return new Error(
    `${name}.${key}: the view ${maker}() last returned is stale: ${why}. ` +
      `Call ${owner}.${maker}() again and write the frame into that view (calling it before every write costs nothing)`,
  );
}
