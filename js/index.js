// finger-mouse for browsers and bundlers (the package's default export
// condition). Start with:
//
//   import init, { Tracker, Pointer } from 'finger-mouse';
//   import initScenes, { Scene } from 'finger-mouse/scenes';   // a module of its own
//   await init();
//
// init() fetches ../pkg/finger_mouse_bg.wasm next to the package's modules
// (js/wasm.js).

export { default, initSync } from './wasm.js';
export * from './core.js';
export * from './extras.js';
export * from './controller.js';
export * from './element.js';
