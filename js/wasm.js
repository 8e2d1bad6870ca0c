// The main wasm module's loading for browsers and bundlers (js/index.js's
// init and initSync, and the controller's and the Worker's): it fetches
// ../pkg/finger_mouse_bg.wasm next to this module (bundlers such as Vite see
// the `new URL(…, import.meta.url)` and ship the file). Node's is
// js/node.js's.

import glueInit, { initSync as glueInitSync } from '../pkg/finger_mouse.js';
import { loader } from './load.js';

const wasm = loader((source) => glueInit({ module_or_path: source ?? new URL('../pkg/finger_mouse_bg.wasm', import.meta.url) }));

/**
 * Loads and instantiates the wasm module; idempotent (every call returns the
 * same promise, and a failed load can be retried). `source` overrides where
 * the module comes from: a URL, a Response, bytes, or a WebAssembly.Module.
 * @param {import('./index.js').InitSource} [source]
 * @returns {Promise<void>}
 */
export default function init(source) {
  return wasm.init(source);
}

/**
 * Instantiates the module synchronously from its bytes or a WebAssembly.Module.
 * @param {BufferSource | WebAssembly.Module} [bytesOrModule]
 */
export function initSync(bytesOrModule) {
  if (bytesOrModule === undefined) {
    throw new Error('initSync() needs the bytes of finger_mouse_bg.wasm (or a WebAssembly.Module) here; or use `await init()`');
  }
  wasm.initSync(() => glueInitSync({ module: bytesOrModule }));
}
