// Types of the finger-mouse package (both entry points: js/index.js for
// browsers and bundlers, js/node.js for Node).
//
//   import init, { Tracker, Pointer } from 'finger-mouse';
//   await init();
//
// The synthetic scenes are a second module: finger-mouse/scenes (scenes.d.ts).
//
// Every function that takes arguments checks them and throws an `Error` whose
// message says what was wrong and what would be right (unknown option keys
// included: `{ partciles: 50 }` throws, naming the known keys). After an error
// the object is unchanged and keeps working. Objects hold wasm memory: call
// `free()` when done (where `Symbol.dispose` exists, `using` works too); a
// freed object throws on every use.

/** RGBA8 pixels, 4 bytes a pixel, rows top to bottom (e.g. `ImageData.data`). */
export type Rgba = Uint8Array | Uint8ClampedArray;

/** A box of whole pixels: `(x, y)` is the top-left pixel. Values are rounded. */
export interface Box {
  x: number;
  y: number;
  width: number;
  height: number;
}

/** Tracking methods: the thesis's adaptive AR prior (default), its first-order
 * velocity prior, the random-walk ("general") particle filter, and mean shift. */
export type Method = 'adaptive' | 'velocity' | 'general' | 'mean-shift';

/** Options of `new Tracker`. Every key is optional. */
export interface TrackerOptions {
  /** Default `'adaptive'`. */
  method?: Method;
  /** Particles N, a whole number from 1 to 100000 (default 50; mean shift ignores it). */
  particles?: number;
  /** σ of the prior's Gaussian, px per frame (default: the method's, 4 for
   * adaptive, 8 for velocity and general). */
  sigma?: number;
  /** λ of the likelihood exp(−λ(1 − ρ)), 0 to 1000 (default 20). */
  lambda?: number;
  /** Resample when N_eff / N falls below this, 0 to 1 (default 0.5). */
  resampleBelow?: number;
  /** Seed of the particle filter's random numbers: a whole number from 0 to
   * 2^53 − 1, or a bigint up to 2^64 − 1. Default: drawn from
   * `crypto.getRandomValues` (read it back from `tracker.seed`); pass one
   * for reproducible runs (tests do). */
  seed?: number | bigint;
  /** Default true: search the whole frame when no particle matches well,
   * take a match after a loss only with skin around it, and centre the
   * estimate on a motion-blur smear. False: the thesis's filters as
   * published. */
  redetect?: boolean;
  /** ρ of the best particle below which re-detection searches, 0 to 1 (default 0.6). */
  searchBelow?: number;
  /** ρ a re-detection candidate needs to be taken, 0 to 1 (default 0.7). */
  acceptAbove?: number;
  /** ρ at the estimate below which a frame counts as a miss, 0 to 1 (default
   * 0.5), for a tip at rest; at speed |v| px/frame it is scaled by
   * s / (s + |v|), s the window's mean side, because motion blur dilutes a
   * fast tip's colours. */
  lostBelow?: number;
  /** Consecutive misses after which the tip is reported lost, 1 to 10000 (default 3). */
  lostAfter?: number;
  /** Iterations of the local colour centroid that refines each matched
   * estimate at full resolution, 0 (off) to 10 (default 3). */
  refine?: number;
  /** Growth of σ with the tip's speed: σ + speedSigma·|v|, 0 to 10 (default 0.15). */
  speedSigma?: number;
  /** Re-detection takes only candidates that skin touches (default true). */
  requireSkin?: boolean;
  /** Rate of the reference model's update on its marker colours, 0 to 1
   * (default 0: off; it gains nothing on the scenes measured, see docs/method.md). */
  modelUpdate?: number;
  /** ρ at the estimate above which the model is updated, 0 to 1 (default 0.9). */
  updateAbove?: number;
  /** Whose past positions feed the prior (default `'estimate'`). */
  history?: 'estimate' | 'particle';
  /** Hue bins of coloured pixels, 1 to 16 (default 10). */
  hueBins?: number;
  /** Saturation bins of coloured pixels, 1 to 16 (default 10). */
  saturationBins?: number;
  /** Brightness bins of uncoloured pixels, 1 to 16 (default 10). */
  valueBins?: number;
  /** Saturation below which a pixel is uncoloured, 0 to 1 (default 0.1). */
  minSaturation?: number;
  /** Value below which a pixel is uncoloured, 0 to 1 (default 0.2). */
  minValue?: number;
  /** Mean-shift parameters (the baseline, and the refinement of re-detection). */
  meanShift?: { maxIterations?: number; epsilon?: number };
}

/** The tracker's answer for one frame. */
export interface Estimate {
  /** Column of the fingertip window's centre, px. */
  x: number;
  /** Row of the fingertip window's centre, px. */
  y: number;
  /** Velocity, px per frame. */
  vx: number;
  vy: number;
  /** Bhattacharyya coefficient ρ at the estimate, 0 to 1. */
  confidence: number;
  /** Effective sample size of the particle filter (mean shift: 1). */
  nEff: number;
  /** The tip is not seen (x, y hold the last good position). */
  lost: boolean;
  /** This frame's position came from a re-detection search. */
  reacquired: boolean;
}

/**
 * A fingertip tracker over frames of one size.
 *
 * Two ways to feed it frames:
 *
 * * **Copying**: `tracker.track(imageData.data)` copies the frame into wasm
 *   memory and returns an `Estimate` object.
 * * **Zero-copy**: write the frame straight into `tracker.frameBuffer()` (a
 *   view of the tracker's own buffer in wasm memory: `view.set(pixels)`,
 *   `videoFrame.copyTo(view)`, `gl.readPixels(…, view)`,
 *   `scene.renderInto(i, view)` of finger-mouse/scenes), then call `tracker.trackBuffer()`,
 *   which returns nothing and allocates nothing; read the estimate from the
 *   getters (`tracker.x`, `tracker.y`, `tracker.confidence`, `tracker.lost`, …).
 *
 * A view goes stale when wasm memory grows (any allocation may grow it, e.g.
 * a new Tracker): its `byteLength` becomes 0 and
 * `view.buffer !== wasmMemory().buffer`; and when `reset()` changes the frame
 * size. Call `tracker.frameBuffer()` before each write: it returns the same
 * view until that one goes stale, so it costs nothing. A stale view is never
 * silently used: `trackBuffer()` throws, saying why, while the view
 * `frameBuffer()` last returned is stale; and its bytes stay frame-buffer
 * memory (after `reset()` or `free()` as well), so writing through it never
 * overwrites another object.
 *
 * ```js
 * tracker.frameBuffer().set(pixels);
 * tracker.trackBuffer();
 * ```
 */
export class Tracker {
  /**
   * Starts tracking the marker inside `box` of the first frame `rgba`
   * (`width × height × 4` bytes).
   */
  constructor(rgba: Rgba, width: number, height: number, box: Box, options?: TrackerOptions);
  /** Tracks into `rgba` (same size as the first frame), copying only `nextRegion()` of it. */
  track(rgba: Rgba): Estimate;
  /**
   * Tracks into the frame written into `frameBuffer()`. Read the getters after.
   * Throws when the view `frameBuffer()` last returned is stale (see the class docs).
   */
  trackBuffer(): void;
  /**
   * Starts again on `rgba` with the marker inside `box`, with the same options
   * (and seed). Pass `width` and `height` to change the frame size (a view of
   * the old frame buffer is then stale: call `frameBuffer()` again). On error
   * the tracker is unchanged.
   */
  reset(rgba: Rgba, box: Box, width?: number, height?: number): void;
  /**
   * The pixels the next `track`/`trackBuffer` reads, `{x, y, width, height}`
   * inside the frame: the whole frame while searching (the first frame,
   * while lost, after a frame whose particles failed), otherwise the box the
   * next frame's particles can reach with their windows. Nothing outside it
   * is read, so a producer may write only this box into `frameBuffer()`
   * (`videoFrame.copyTo(view, { rect, layout })`). Written into `out` when
   * given (no allocation per frame). `track(rgba)` copies only this box.
   */
  nextRegion(out?: Box): Box;
  /**
   * A view of the tracker's I420 buffer in wasm memory (room for a whole
   * frame: `width × height × 3 / 2` bytes and a little; allocated on the
   * first call, which may grow wasm memory): `videoFrame.copyTo(view, { rect })`
   * of an I420 frame's region, then `writeI420`. Make it before each copy:
   * `writeI420` throws while the view it last returned is detached. Its
   * bytes are frame-buffer memory, as `frameBuffer()`'s are.
   */
  i420Buffer(): Uint8Array;
  /**
   * Converts the I420 block in `i420Buffer()` (`width × height` px, even
   * `x` and `y`; the Y, U and V planes' offsets and strides as
   * `copyTo` returned them) into the frame buffer at (`x`, `y`), BT.601
   * limited range, with libyuv's arithmetic (Chromium's own RGBA conversion,
   * to the level). Throws, writing nothing, for a block outside the frame
   * or planes past the buffer.
   */
  writeI420(x: number, y: number, width: number, height: number, yOffset: number, yStride: number, uOffset: number, uStride: number, vOffset: number, vStride: number): void;
  /** `nextRegion()` field by field (no allocation). */
  readonly regionX: number;
  readonly regionY: number;
  readonly regionWidth: number;
  readonly regionHeight: number;
  /** A view of the tracker's frame buffer in wasm memory, the same one until it goes stale (see the class docs). */
  frameBuffer(): Uint8Array;
  /** Byte offset of the frame buffer in `wasmMemory().buffer` (a view made from it by hand is the caller's to check). */
  frameBufferPtr(): number;
  /** `width × height × 4`. */
  readonly frameBufferLength: number;
  /** The particles as a new array of (x, y, weight) triples (empty for mean shift). */
  particles(): Float32Array;
  /** Frame size, px. */
  readonly width: number;
  readonly height: number;
  /** The tracking window (fixed size) centred on the last estimate. */
  readonly window: Box;
  /** The window at the last estimate carried over to a `width × height` frame (the camera changed its resolution); start a new Tracker from it. */
  windowIn(width: number, height: number): Box;
  /** The method's name. */
  readonly method: Method;
  /** Number of particles (0 for mean shift). */
  readonly particleCount: number;
  /** The seed in use (given, or drawn at construction). */
  readonly seed: number;
  /** The last estimate, field by field (no allocation). */
  readonly x: number;
  readonly y: number;
  readonly vx: number;
  readonly vy: number;
  readonly confidence: number;
  readonly nEff: number;
  readonly lost: boolean;
  readonly reacquired: boolean;
  /** The last estimate as a new object. */
  readonly estimate: Estimate;
  /** Releases the wasm memory; any later use throws. Calling it twice is harmless. */
  free(): void;
}

/**
 * One-euro filter parameters (Casiez et al. 2012), on the tip in camera px.
 * The defaults are the pointer's (tuned by the paper's procedure on the
 * pointer evaluation's tune side; docs/results.md, "Pointer").
 */
export interface OneEuroOptions {
  /** Hz, > 0 (default 1). */
  minCutoff?: number;
  /** Per camera px/s, ≥ 0 (default 0.05). */
  beta?: number;
  /** Hz, > 0 (default 1). */
  dCutoff?: number;
}

/** Dwell clicking: a click when the cursor stays within `radius` for `timeMs`. */
export interface DwellOptions {
  /** ms, > 0 (default 1000). */
  timeMs?: number;
  /** Page px, > 0 (default 25). */
  radius?: number;
  /** Least time between clicks, ms (default 500). */
  cooldownMs?: number;
  /** Continuous tracking needed before dwell time counts, ms (default 500). */
  stableMs?: number;
}

/** Pointer acceleration (relative mapping): a logistic gain factor over speed. */
export interface AccelerationOptions {
  /** Default 0.6. */
  slowFactor?: number;
  /** ≥ slowFactor (default 2). */
  fastFactor?: number;
  /** Camera px/s (default 200). */
  midSpeed?: number;
  /** Camera px/s (default 60). */
  speedWidth?: number;
}

/** A rectangle of the camera image, `[x, x + width] × [y, y + height]`, camera px. */
export interface Region {
  x: number;
  y: number;
  width: number;
  height: number;
}

/**
 * Options of `new Pointer` and `setOptions`. Every key is optional. The
 * nested ones take an object (its keys over the defaults, or over the
 * settings in use for `setOptions`), `true` (defaults) or `false`/`null` (off).
 */
export interface PointerOptions {
  /** `'relative'` (like a mouse, as in the thesis; default) or `'absolute'`. */
  mapping?: 'relative' | 'absolute';
  /** Frames averaged, 1 to 64 (default 1: none; the thesis rule as published: 4). */
  averageFrames?: number;
  /** Dead zone, camera px, 0 to 1000 (default 0: none; the thesis rule as published: 1.5). */
  deadZone?: number;
  /** Gain, > 0 to 100 (default 1: the valid region's width maps onto the page's). */
  gain?: number;
  /** Pointer acceleration (default off). */
  acceleration?: AccelerationOptions | boolean | null;
  /** Where the tip must be for the cursor to move (default: the whole frame). */
  validRegion?: Region | false | null;
  /** Camera frame size, px, 2 to 8192 (default 640 × 480). */
  cameraWidth?: number;
  cameraHeight?: number;
  /** Page size, CSS px, 1 to 1000000 (default 1280 × 720). */
  pageWidth?: number;
  pageHeight?: number;
  /** Mirror x (for a user-facing camera; default false). */
  mirror?: boolean;
  /**
   * One-euro smoothing of the tip (default on, with the OneEuroOptions
   * defaults: jitter at rest 0.02 page px RMS with 0.5 frames of lag on the
   * pointer evaluation's held-out scenes). `false`/`null`, with
   * `averageFrames: 4, deadZone: 1.5`: the thesis rule as published.
   */
  oneEuro?: OneEuroOptions | boolean | null;
  /** Dwell clicking (default off). */
  dwell?: DwellOptions | boolean | null;
}

/** Every pointer option as in use (sub-configs that are off are `null`). */
export interface PointerSettings {
  mapping: 'relative' | 'absolute';
  averageFrames: number;
  deadZone: number;
  gain: number;
  acceleration: Required<AccelerationOptions> | null;
  validRegion: Region | null;
  cameraWidth: number;
  cameraHeight: number;
  pageWidth: number;
  pageHeight: number;
  mirror: boolean;
  oneEuro: Required<OneEuroOptions> | null;
  dwell: Required<DwellOptions> | null;
}

/** What the pointer is doing. */
export type PointerStatus = 'tracking' | 'still' | 'lost' | 'paused' | 'outside-region';

/** The result of one `Pointer.update`. */
export interface PointerState {
  /** Cursor, page CSS px, in [0, pageWidth − 1] × [0, pageHeight − 1]. */
  x: number;
  y: number;
  /** Whether this update moved the cursor. */
  moved: boolean;
  /** Dwell progress 0 to 1 (for drawing a ring). */
  dwellProgress: number;
  /** Whether this update is a dwell click (at x, y). */
  click: boolean;
  status: PointerStatus;
}

/** The pointer: fingertip positions (camera px) in, a page cursor and dwell clicks out. */
export class Pointer {
  /** A pointer with `options` over the defaults, its cursor at the page centre. */
  constructor(options?: PointerOptions);
  /** One camera frame: the tip at (tipX, tipY) camera px, NaN for no tip, at `tMs` ms. */
  update(tipX: number, tipY: number, tMs: number): PointerState;
  /** The last update's state. */
  readonly state: PointerState;
  /** Cursor, page CSS px. */
  readonly x: number;
  readonly y: number;
  readonly paused: boolean;
  /** Stops the pointer: nothing moves or clicks until `resume()`. */
  pause(): void;
  resume(): void;
  /** Puts the cursor at the page centre, or at (x, y) page px. */
  recenter(x?: number, y?: number): void;
  /** The page's new size, CSS px (the cursor keeps its relative position). */
  setPageSize(width: number, height: number): void;
  /** The camera's new frame size, px (its resolution changed): the valid
   * region is rescaled with it; on error nothing changes. */
  setCameraSize(width: number, height: number): void;
  /** Changes the options given and keeps the others; on error nothing changes. */
  setOptions(options: PointerOptions): void;
  /** The options in use. */
  readonly options: PointerSettings;
  free(): void;
}

/** The options of `new HandTracker(…, hand)`. */
export interface HandOptions {
  /** The thumb tape's colour: 'blue' (default), 'green', 'R,G,B', or a colour range. */
  thumbColor?: 'blue' | 'green' | string | { hue?: number; hueTolerance?: number; minSaturation?: number; minValue?: number };
  /** How hard each marker is kept off the other's window, in units of λ (0 to 10, default 1). */
  keepApart?: number;
}

/**
 * The index and thumb markers of one hand, with Tracker's conventions
 * (track(rgba), frameBuffer() + trackBuffer(), nextRegion()); the index's
 * estimate through Tracker's getters, the thumb's beside them.
 */
export class HandTracker {
  /** `thumbBox` null: the thumb is found by its colour. `options`: Tracker's, for both markers. */
  constructor(rgba: Uint8Array | Uint8ClampedArray, width: number, height: number, indexBox: Box, thumbBox: Box | null, options?: TrackerOptions, hand?: HandOptions);
  /** Tracks into `rgba` (only the next region is read); returns the index's estimate. */
  track(rgba: Uint8Array | Uint8ClampedArray): Estimate;
  frameBuffer(): Uint8Array;
  frameBufferPtr(): number;
  readonly frameBufferLength: number;
  trackBuffer(): void;
  /** The pixels the next frame's tracking reads (both markers'), written into `out` when given. */
  nextRegion(out?: Box): Box;
  /** `nextRegion()` field by field (no allocation). */
  readonly regionX: number;
  readonly regionY: number;
  readonly regionWidth: number;
  readonly regionHeight: number;
  readonly width: number;
  readonly height: number;
  /** The index's last estimate. */
  readonly x: number;
  readonly y: number;
  readonly confidence: number;
  readonly nEff: number;
  readonly lost: boolean;
  readonly reacquired: boolean;
  readonly estimate: Estimate;
  readonly window: Box;
  windowIn(width: number, height: number): Box;
  /** The thumb, camera px: NaN while lost or not yet found. */
  readonly thumbX: number;
  readonly thumbY: number;
  readonly thumbLost: boolean;
  /**
   * The markers' sizes along the line between their centres, px (taken
   * while both are seen, still and apart; the last taken otherwise): what
   * pinch thresholds are multiples of, the same at every angle.
   */
  readonly indexSize: number;
  readonly thumbSize: number;
  free(): void;
}

/** What clicks: the dwell (one marker), the pinch (index and thumb), or both. */
export type ClickSource = 'dwell' | 'pinch' | 'both';

/**
 * Options of `new Gestures` and `setOptions` (the core's `GestureConfig`).
 * Ratios are the markers' distance over their size (the mean of their
 * sizes along the line between them, `HandTracker.indexSize` and
 * `thumbSize`: about 1 where the tapes touch). Every key is optional; the
 * defaults are in brackets.
 */
export interface GestureOptions {
  /** What clicks ['pinch']; 'dwell': the pinch presses nothing. */
  clicks?: ClickSource;
  /** A pinch starts below this ratio [1.1] (> 0, ≤ 10). */
  pinchEnter?: number;
  /** A pinch ends above this ratio [1.2] (pinchEnter to 10). */
  pinchLeave?: number;
  /** Frames beyond a threshold before the pinch changes [1] (1 to 30). */
  minFrames?: number;
  /** The cursor freezes below this ratio [2.4] (pinchLeave to 20). */
  freezeRatio?: number;
  /** …or when the ratio falls this fast, sizes per second [4]. */
  freezeSpeed?: number;
  /** A freeze no pinch follows ends after this, ms [400] (0 to 10000). */
  freezeMaxMs?: number;
  /** A pinch whose tips move together this many sizes is a drag [0.3] (> 0, ≤ 10). */
  dragStart?: number;
  /** A pinch held this long, ms, then moved up or down, scrolls [330] (0 to 10000). */
  scrollHoldMs?: number;
  /** Wheel px per cursor px [1] (−100 to 100, not 0). */
  scrollGain?: number;
  /** Frames a marker may be missing during a pinch [30] (0 to 300). */
  lostFrames?: number;
}

/**
 * Where a pinch is: none, on (a release now clicks), held still for
 * scrollHoldMs (moved up or down it scrolls, any other way it drags,
 * released it clicks), a drag (button down), a scroll.
 */
export type GesturePhase = 'open' | 'pinched' | 'held' | 'drag' | 'scroll';

/** The result of one `Gestures.update`. */
export interface GestureState {
  /** The pointer's update (as `Pointer.update` returns; `click` is a dwell click). */
  pointer: PointerState;
  phase: GesturePhase;
  /** Whether the cursor was held still (a pinch closing, on, or opening). */
  frozen: boolean;
  /** The button goes down at (pointer.x, pointer.y). */
  press: boolean;
  /** The button goes up there (press and release together: a click). */
  release: boolean;
  /** Whether the button is down after this update. */
  button: boolean;
  /** Vertical hand motion this update while scrolling, camera px. */
  scrollDy: number;
  /** The wheel's deltaY for this update, page px. */
  wheelDy: number;
  /** The markers' distance over their size (NaN without both). */
  ratio: number;
}

/**
 * Pinch, click, drag and scroll from two markers (index and thumb), driving
 * a Pointer: call `update` every camera frame instead of `pointer.update`.
 */
export class Gestures {
  constructor(options?: GestureOptions);
  /** One frame: both markers' centres (camera px, NaN: lost), their sizes (px) and the time. */
  update(pointer: Pointer, indexX: number, indexY: number, thumbX: number, thumbY: number, indexSize: number, thumbSize: number, tMs: number): GestureState;
  readonly phase: GesturePhase;
  /** Whether the button is down (a drag). */
  readonly button: boolean;
  /** Changes the options given and keeps the others; on error nothing changes. */
  setOptions(options: GestureOptions): void;
  readonly options: Required<GestureOptions>;
  free(): void;
}

/** The module's `WebAssembly.Memory` (`frameBuffer()` views are views of its buffer). */
export function wasmMemory(): WebAssembly.Memory;

/** Where `init` may load the module from (browser entry); Node reads it from disk by default. */
export type InitSource = string | URL | Request | Response | BufferSource | WebAssembly.Module;

/**
 * Loads and instantiates the wasm module. Idempotent: call it as often as
 * you like; every class needs it to have resolved first. In browsers it
 * fetches `pkg/finger_mouse_bg.wasm` next to the package's module; in Node
 * it reads the file.
 */
export default function init(source?: InitSource): Promise<void>;

/** Instantiates the module synchronously from its bytes or a compiled module
 * (in Node the bytes are optional: they are read from disk). */
export function initSync(bytesOrModule?: BufferSource | WebAssembly.Module): void;

// The page bindings and the controller (js/extras.js, js/controller.js).
export * from './controller.js';
