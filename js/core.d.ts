// Types of js/core.js: the wasm classes as js/index.d.ts declares them (the
// package's modules see them through this file).

export { Gestures, HandTracker, Pointer, Tracker, wasmMemory } from './index.js';
