// finger-mouse for Node (the package's "node" export condition): the same
// exports as index.js, but init() reads the wasm bytes from disk instead of
// fetching them. FingerMouse is exported too (server-side rendering imports
// it), and FingerMouse.start() rejects there: it needs a browser.
//
//   import init, { Tracker } from 'finger-mouse';
//   await init();

import { readFileSync } from 'node:fs';
import { initSync as glueInitSync } from '../pkg/finger_mouse.js';
import { loader } from './load.js';

export * from './core.js';
export * from './extras.js';
export * from './controller.js';
export * from './element.js';

const file = () => readFileSync(new URL('../pkg/finger_mouse_bg.wasm', import.meta.url));
const wasm = loader((source) => glueInitSync({ module: source ?? file() }));

/**
 * Instantiates the wasm module from ../pkg/finger_mouse_bg.wasm (or from
 * `source`: bytes or a WebAssembly.Module); idempotent.
 */
export default function init(source) {
  return wasm.init(source);
}

/** Instantiates the module synchronously (Node: from disk by default). */
export function initSync(bytesOrModule) {
  wasm.initSync(() => glueInitSync({ module: bytesOrModule ?? file() }));
}
