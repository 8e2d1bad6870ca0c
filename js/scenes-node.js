// finger-mouse/scenes for Node (the "node" export condition): the same Scene
// as js/scenes.js, but init() reads the scenes module's bytes from disk.
//
//   import initScenes, { Scene } from 'finger-mouse/scenes';
//   await initScenes();

import { readFileSync } from 'node:fs';
import { initSync as glueInitSync } from '../pkg/scenes/finger_mouse_scenes.js';
import { loader } from './load.js';

export { Scene } from './scenes.js';

const wasm = loader((source) =>
  glueInitSync({ module: source ?? readFileSync(new URL('../pkg/scenes/finger_mouse_scenes_bg.wasm', import.meta.url)) }),
);

/**
 * Instantiates the scenes module from ../pkg/scenes/finger_mouse_scenes_bg.wasm
 * (or from `source`: bytes or a WebAssembly.Module); idempotent.
 */
export default function init(source) {
  return wasm.init(source);
}
