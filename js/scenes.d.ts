// Types of finger-mouse/scenes (js/scenes.js for browsers and bundlers,
// js/scenes-node.js for Node): the synthetic webcam scenes, a wasm module of
// their own (pkg/scenes/finger_mouse_scenes_bg.wasm) that only the demo and
// the tests load.
//
//   import initScenes, { Scene } from 'finger-mouse/scenes';
//   await initScenes();
//   const scene = new Scene('518', 1, 640, 480);
//   scene.renderInto(0, tracker.frameBuffer());
//
// Arguments are checked as in the main module; a freed Scene throws on every use.

import type { Box, InitSource, Rgba } from './index.js';

/** Names of the synthetic scenes. */
export type SceneName =
  | '518'
  | 'osu'
  | 'circle-fast'
  | 'jump'
  | 'exit-reenter'
  | 'distractor'
  | 'blur-noise-jpeg'
  | 'blur-fast'
  | 'white-balance'
  | 'hold'
  | (string & {});

/** A synthetic webcam scene with exact ground truth (the Rust tests' scenes). */
export class Scene {
  /** Scene `name` with noise seed `seed` (default 1), at its own size (352 × 240) or `width × height`. */
  constructor(name: SceneName, seed?: number | bigint, width?: number, height?: number);
  /** The names of the scenes. */
  static names(): string[];
  /** Number of frames. */
  readonly len: number;
  readonly width: number;
  readonly height: number;
  /** Frames per second. */
  readonly fps: number;
  /** The true fingertip position in frame `i`, or null when it is not in view. */
  truth(i: number): { x: number; y: number } | null;
  /** The box to start a tracker with. */
  initialBox(): Box;
  /**
   * Renders frame `i` into `rgba` (`width × height × 4` bytes), e.g. a
   * tracker's `frameBuffer()` (one copy: this module has its own memory).
   * With `stamp` true, the frame's index is written into its top-left
   * corner: a row of 12 blocks, `max(2, floor(width / 80))` px square,
   * white, black, then the index's 10 bits (least significant first, white
   * for 1).
   */
  renderInto(i: number, rgba: Rgba, stamp?: boolean): void;
  /** Renders frame `i` into a new array (for `new ImageData(…)`). */
  render(i: number): Uint8ClampedArray;
  free(): void;
}

/**
 * Loads and instantiates the scenes module (idempotent). In browsers it
 * fetches `pkg/scenes/finger_mouse_scenes_bg.wasm` next to the package's
 * module; in Node it reads the file.
 */
export default function init(source?: InitSource): Promise<void>;
