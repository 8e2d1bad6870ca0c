// finger-mouse for browsers and bundlers (the package's default export
// condition). Start with:
//
//   import init, { Tracker, Pointer } from 'finger-mouse';
//   import initScenes, { Scene } from 'finger-mouse/scenes';   // a module of its own
//   await init();
//
// init() fetches ../pkg/finger_mouse_bg.wasm next to this module (bundlers
// such as Vite see the `new URL(…, import.meta.url)` and ship the file).

import glueInit, { initSync as glueInitSync } from '../pkg/finger_mouse.js';
import { loader } from './load.js';

export * from './core.js';
export * from './extras.js';
export * from './controller.js';
export * from './element.js';

const wasm = loader((source) => glueInit({ module_or_path: source ?? new URL('../pkg/finger_mouse_bg.wasm', import.meta.url) }));

/**
 * Loads and instantiates the wasm module; idempotent (every call returns the
 * same promise, and a failed load can be retried). `source` overrides where
 * the module comes from: a URL, a Response, bytes, or a WebAssembly.Module.
 */
export default function init(source) {
  return wasm.init(source);
}

/** Instantiates the module synchronously from its bytes or a WebAssembly.Module. */
export function initSync(bytesOrModule) {
  if (bytesOrModule === undefined) {
    throw new Error('initSync() needs the bytes of finger_mouse_bg.wasm (or a WebAssembly.Module) here; or use `await init()`');
  }
  wasm.initSync(() => glueInitSync({ module: bytesOrModule }));
}
