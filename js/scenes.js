// finger-mouse/scenes: the synthetic webcam scenes, with exact ground truth
// (the same scenes the Rust tests use), as a second wasm module
// (pkg/scenes/finger_mouse_scenes_bg.wasm, crates/wasm-scenes) that only the
// demo and the tests load, so that the tracker's module does not carry the
// renderer. For browsers and bundlers; Node gets js/scenes-node.js.
//
//   import initScenes, { Scene } from 'finger-mouse/scenes';
//   await initScenes();
//   const scene = new Scene('518', 1, 640, 480);
//   scene.renderInto(i, tracker.frameBuffer());   // then tracker.trackBuffer()
//
// The module has its own memory: rendering into a tracker's frameBuffer() is
// one copy, and the scenes' allocations never grow the tracker's memory.

import glueInit, * as glue from '../pkg/scenes/finger_mouse_scenes.js';
import { guard } from './guard.js';
import { loader } from './load.js';

/** Throws a readable error when the scenes module has not been initialised. */
function requireScenes(what) {
  try {
    glue.Scene.names();
  } catch {
    throw new Error(
      `finger-mouse/scenes is not initialised: call \`await init()\` (finger-mouse/scenes' default export; it is a module of its own) before ${what}`,
    );
  }
}

/** A synthetic webcam scene with exact ground truth; see scenes.d.ts. */
export class Scene extends glue.Scene {
  static {
    guard(glue.Scene, 'Scene');
  }

  constructor(name, seed, width, height) {
    requireScenes('new Scene()');
    super(name, seed, width, height);
  }

  /** The names of the scenes. */
  static names() {
    requireScenes('Scene.names()');
    return glue.Scene.names();
  }
}

const wasm = loader((source) => glueInit({ module_or_path: source ?? new URL('../pkg/scenes/finger_mouse_scenes_bg.wasm', import.meta.url) }));

/**
 * Loads and instantiates the scenes module; idempotent (every call returns the
 * same promise, and a failed load can be retried). `source` overrides where the
 * module comes from: a URL, a Response, bytes, or a WebAssembly.Module.
 */
export default function init(source) {
  return wasm.init(source);
}
