// One camera frame's work that needs no DOM: the marker finder or the
// tracker, then the Rust Pointer. FingerMouse runs it on the page's main
// thread (`worker: false`) or in its Worker (js/worker.js); either way the
// caller reads the pixels (js/capture.js) and gets back the frame's state,
// which the main thread applies to the DOM (js/controller.js: the cursor,
// hit testing, the events). Private to the package.
//
// The state a frame produces is a small plain object (it is posted from the
// Worker as it is): a Rust object stepped beside the pointer adds itself in
// #point() and its result as one more field there.

import { HandTracker } from './core.js';

/** @import { Box, Gestures, HandTracker as HandTrackerType, Pointer, PointerState, Tracker, TrackerOptions } from './index.js' */
/** @import { Thumb } from './options.js' */

/**
 * Writes the frame (or only `region` of it, for `tracker`) into `dest`;
 * resolves to false when nothing could be written.
 * @typedef {(dest: Uint8Array, region: Box | null, tracker: Tracker | HandTrackerType | null) => Promise<boolean>} Read
 */

/**
 * A frame's state: the tip, the pointer's state, the pinch's (with the
 * page's actions, `step`), the loop's state and the figures; in a Worker
 * also its arrival (`t0`), the reader, the tracker's values and the calls
 * applied. Plain data (a Worker posts it as it is).
 * @typedef {object} FrameState
 * @property {{ x: number, y: number } | null} tip
 * @property {PointerState} pointer
 * @property {{ phase: import('./index.js').GesturePhase, frozen: boolean, button: boolean, ratio: number, thumb: { x: number, y: number } | null, step: ReturnType<typeof gestureStep> } | null} gesture
 * @property {'searching' | 'tracking' | 'lost'} trackingState
 * @property {number} confidence
 * @property {number} nEff
 * @property {number} readMs
 * @property {number} trackMs
 * @property {number} width
 * @property {number} height
 * @property {number} [presentedFrames]
 * @property {number} [mediaTime]
 * @property {number} [t0]
 * @property {'videoframe' | 'canvas'} [reader]
 * @property {(import('./mirror.js').Snapshot & { id: number, kind: 'tracker' | 'hand' }) | null} [tracker]
 * @property {number} [calls]
 * @property {CalibrationState | null} [calibration]
 */

/**
 * What the calibration of `init=auto` saw in a frame while searching
 * (src/tracking/calibration.rs): its verdict, the circle to hold the tape
 * in (null until asked for), and the mask of the tape's colour, RGBA of
 * `width × height` (the same array each frame on this thread).
 * @typedef {import('./extras.js').CalibrationVerdict & { circle: import('./extras.js').CalibrationCircle | null, mask: { width: number, height: number, data: Uint8ClampedArray } }} CalibrationState
 */

/** The mask's colour over the picture, 0xRRGGBBAA: cyan, which red, skin and clothes are not. */
const MASK_RGBA = 0x00e5ffb0;

/** What starts a tracker on the next frame. @typedef {{ kind: 'auto' } | { kind: 'at', x: number, y: number } | { kind: 'box' | 'carried', box: Box }} Pending */
import { Calibration, MarkerFinder } from './extras.js';
import { gestureStep } from './gesture_driver.js';
import { mirrorValues } from './mirror.js';

/**
 * The tracker as the main thread sees it from a Worker: the values its
 * mirror names (js/mirror.js), plain, with the tracker's number and kind,
 * and the particles when asked for.
 * @param {Tracker | HandTracker} t
 * @param {number} id
 * @param {boolean} withParticles
 */
function trackerState(t, id, withParticles) {
  /** @type {'hand' | 'tracker'} */
  const kind = t instanceof HandTracker ? 'hand' : 'tracker';
  return { ...mirrorValues(kind, t), id, kind, particles: withParticles && kind === 'tracker' ? /** @type {Tracker} */ (t).particles() : null };
}

/**
 * The finder, the tracker and the pointer of one FingerMouse, and what a
 * frame does with them. `emit(type, detail)` hears 'found', 'lost', 'error'
 * (non-fatal: a resolution change, a failed start or frame) and 'searching'
 * (the loop went back to searching), in the order they happen.
 */
export class FrameStep {
  #emit;
  /** @type {Uint8Array | null} */
  #view = null;
  /** @type {Box} */
  #region = { x: 0, y: 0, width: 0, height: 0 };
  #trackerId = 0;
  /** The Rust Pointer this step updates. */
  pointer;
  /** The tracker options new trackers get. */
  trackerOptions;
  /** @type {MarkerFinder | null} */
  finder = null;
  /** Whether the view is safe to start on by itself (init=auto). @type {Calibration | null} */
  calibration = null;
  /** What the calibration saw in the last frame searched (null while tracking). @type {CalibrationState | null} */
  #calibrated = null;
  /** The index marker's colour: 'red', 'blue', 'green', 'R,G,B' or a range. @type {any} */
  marker = 'red';
  /** @type {Tracker | HandTrackerType | null} */
  tracker = null;
  /** What starts a tracker on the next frame, or null. @type {Pending | null} */
  pending = null;
  width = 0;
  height = 0;
  /** The thumb's marker ({color, box}: a HandTracker tracks both; null: one marker). @type {Thumb | null} */
  thumb = null;
  /** The Rust Gestures stepped beside the pointer (null without a thumb; its owner's, like the pointer). @type {Gestures | null} */
  gestures = null;

  /**
   * `hand`: `{ thumb, gestures }` for two markers, and `marker`, the
   * index marker's colour (default 'red').
   * @param {Pointer} pointer
   * @param {TrackerOptions} trackerOptions
   * @param {'auto' | 'manual'} init
   * @param {(type: string, detail?: any) => void} emit
   * @param {{ thumb?: Thumb | null, gestures?: Gestures | null, marker?: any }} [hand]
   */
  constructor(pointer, trackerOptions, init, emit, hand = {}) {
    this.pointer = pointer;
    this.trackerOptions = trackerOptions;
    this.thumb = hand.thumb ?? null;
    this.gestures = hand.gestures ?? null;
    this.marker = hand.marker ?? 'red';
    this.pending = init === 'auto' ? { kind: 'auto' } : null;
    this.#emit = emit;
  }

  /** 'searching', 'tracking' or 'lost': where the loop is when nothing holds it. @returns {'searching' | 'tracking' | 'lost'} */
  get trackingState() {
    return this.tracker && !this.pending ? (this.tracker.lost ? 'lost' : 'tracking') : 'searching';
  }

  /** Starts searching for the marker again. */
  reacquire() {
    this.pending = { kind: 'auto' };
    this.calibration?.reset();
    this.drop();
  }

  initAt(x, y) {
    this.pending = { kind: 'at', x, y };
  }

  initBox(box) {
    this.pending = { kind: 'box', box: { ...box } };
  }

  /** New tracker options (checked by the caller): a new tracker starts where the tip is. */
  setTrackerOptions(options) {
    this.trackerOptions = options;
    if (this.tracker) this.pending = { kind: 'box', box: this.tracker.window };
  }

  /** The frame size became `w × h`: a new finder, no tracker, the pointer told. */
  resize(w, h) {
    this.width = w;
    this.height = h;
    this.drop();
    this.#finders(w, h);
    this.pointer.setCameraSize(w, h);
  }

  /** A new finder and calibration for `w × h` frames of the marker's colour. */
  #finders(w, h) {
    this.finder?.free();
    this.calibration?.free();
    this.finder = null;
    this.calibration = null;
    this.finder = new MarkerFinder(w, h, this.marker);
    this.calibration = new Calibration(w, h, this.marker);
    this.#calibrated = null;
  }

  drop() {
    this.tracker?.free();
    this.tracker = null;
    this.#view = null;
  }

  /** Frees the finder and the tracker (the pointer is its owner's). */
  free() {
    this.drop();
    this.finder?.free();
    this.finder = null;
    this.calibration?.free();
    this.calibration = null;
  }

  /** The tracker as plain values for a Worker's message (null when there is none). */
  trackerState(withParticles) {
    return this.tracker ? trackerState(this.tracker, this.#trackerId, withParticles) : null;
  }

  /**
   * One frame of `w × h` px that arrived at `t0` (ms): `read(dest, region,
   * tracker)` writes it (or its region) into `dest` and resolves to false
   * when nothing could be written. Resolves to the frame's state, or null
   * when no frame event follows (nothing read, or `halted()` once read: the
   * pointer waits).
   */
  async step(w, h, read, t0, halted) {
    try {
      if (w !== this.width || h !== this.height) this.#resized(w, h);
      const t = await this.#track(read);
      if (!t || halted()) return null;
      return { ...this.#point(t, t0), calibration: this.pending?.kind === 'auto' ? this.#calibrated : null };
    } catch (e) {
      this.#emit('error', { code: 'tracker', fatal: false, message: `Tracking failed on a frame: ${/** @type {Error} */ (e).message}.`, error: e });
      this.drop();
      this.pending = null;
      this.#emit('searching');
      return null;
    }
  }

  /** The camera changed its resolution: the window carried over when tracking (Rust scales it), a search otherwise. */
  #resized(w, h) {
    const first = this.width === 0;
    const from = `${this.width}×${this.height}`;
    const carried = this.tracker && !this.pending && !this.tracker.lost ? this.tracker.windowIn(w, h) : null;
    this.resize(w, h);
    if (first) return;
    this.pending = carried ? { kind: 'carried', box: carried } : { kind: 'auto' };
    this.#emit('searching');
    this.#emit('error', {
      code: 'resolution-changed',
      fatal: false,
      message: carried
        ? `The camera changed its resolution from ${from} to ${w}×${h}: tracking goes on from the same place.`
        : `The camera changed its resolution from ${from} to ${w}×${h}: tracking restarted and is looking for the marker.`,
    });
  }

  /** Reads the frame and searches or tracks in it: `{readMs, trackMs}` from the start, or null when nothing was read. */
  async #track(read) {
    const start = performance.now();
    const tracker = this.tracker;
    if (this.pending || !tracker) {
      // Searching or (re)starting: the frame goes to the finder's buffer.
      const finder = /** @type {MarkerFinder} */ (this.finder);
      if (!(await read(finder.frameBuffer(), null, null)) || finder !== this.finder) return null;
      const tRead = performance.now();
      this.#start(this.pending);
      return { readMs: tRead - start, trackMs: performance.now() - tRead };
    }
    if (!this.#view || this.#view.byteLength === 0) this.#view = tracker.frameBuffer();
    // Only the pixels the tracker reads next (the whole frame while it searches).
    const ok = await read(this.#view, tracker.nextRegion(this.#region), tracker);
    // Re-acquired, re-initialised or stopped while the frame was copied.
    if (!ok || tracker !== this.tracker || this.pending) return null;
    const tRead = performance.now();
    const wasLost = tracker.lost;
    tracker.trackBuffer();
    const trackMs = performance.now() - tRead;
    const lost = tracker.lost;
    if (lost !== wasLost) this.#emit(lost ? 'lost' : 'found', { x: tracker.x, y: tracker.y, reacquired: tracker.reacquired });
    return { readMs: tRead - start, trackMs };
  }

  /** Finds the marker (or takes the box) in the finder's buffer and starts a tracker. */
  #start(pending) {
    const finder = /** @type {MarkerFinder} */ (this.finder);
    /** @type {Box | null} */
    let box = null;
    if (pending?.kind === 'box') box = pending.box;
    // The window carried over to a new resolution: its reference model is
    // taken from this frame, so snap it to the marker under its centre (the
    // tip has moved since the last estimate); the window itself if none.
    else if (pending?.kind === 'carried') box = finder.findAt(pending.box.x + pending.box.width / 2, pending.box.y + pending.box.height / 2) ?? pending.box;
    else if (pending?.kind === 'at') box = finder.findAt(pending.x, pending.y);
    else if (pending?.kind === 'auto') box = this.#calibrate();
    if (pending?.kind !== 'auto') this.pending = null;
    if (!box) {
      if (pending?.kind === 'at') this.#emit('error', { code: 'tracker', fatal: false, message: 'No marker was found at that point.' });
      return;
    }
    this.pending = null;
    this.drop();
    // A box drawn round a tape of another colour: later searches look for that colour.
    const learnt = pending?.kind === 'box' ? finder.learntColor(box) : null;
    const thumb = this.thumb;
    const tracker = thumb
      ? new HandTracker(finder.frameBuffer(), this.width, this.height, box, thumb.box ?? null, this.trackerOptions, { thumbColor: thumb.color })
      : finder.startTracker(box, this.trackerOptions);
    this.tracker = tracker;
    // A thumb box is where the thumb is on the first frame only.
    if (thumb?.box) this.thumb = { color: thumb.color };
    this.#trackerId++;
    if (learnt) {
      this.marker = learnt;
      this.#finders(this.width, this.height);
    }
    this.#emit('found', { x: tracker.x, y: tracker.y, box, reacquired: false });
  }

  /**
   * init=auto: the calibration looks at the frame in the finder's buffer;
   * the window to start on when it is safe (one region of the tape's
   * colour that moved, or the tape held in the circle), else null.
   * @returns {Box | null}
   */
  #calibrate() {
    const cal = /** @type {Calibration} */ (this.calibration);
    const v = cal.see(/** @type {MarkerFinder} */ (this.finder));
    let mask = this.#calibrated?.mask;
    if (!mask) {
      const [width, height] = [cal.maskWidth, cal.maskHeight];
      mask = { width, height, data: new Uint8ClampedArray(width * height * 4) };
    }
    cal.maskInto(mask.data, MASK_RGBA);
    this.#calibrated = { ...v, circle: cal.circle, mask };
    if (v.kind !== 'clear' && v.kind !== 'held') return null;
    cal.reset();
    return v.box;
  }

  /**
   * The pointer's update from the frame's tip: the frame's state. With two
   * markers the Rust Gestures update the pointer (and freeze it while a
   * pinch closes), and the frame's `gesture` says what they decided, with
   * the page's actions (`step`, js/gesture_driver.js) as plain data.
   */
  #point({ readMs, trackMs }, t0) {
    const tr = this.tracker;
    const tip = tr && !tr.lost ? { x: tr.x, y: tr.y } : null;
    const [x, y] = tip ? [tip.x, tip.y] : [NaN, NaN];
    // The thumb's tip and the markers' sizes, with two markers (a HandTracker).
    const hand = tr && 'thumbX' in tr ? tr : null;
    const g = this.gestures?.update(this.pointer, x, y, hand?.thumbX ?? NaN, hand?.thumbY ?? NaN, hand?.indexSize ?? 0, hand?.thumbSize ?? 0, t0);
    const s = g ? g.pointer : this.pointer.update(x, y, t0);
    const gesture = g
      ? {
          phase: g.phase,
          frozen: g.frozen,
          button: g.button,
          ratio: g.ratio,
          thumb: hand && Number.isFinite(hand.thumbX) ? { x: hand.thumbX, y: hand.thumbY } : null,
          step: gestureStep(g),
        }
      : null;
    return {
      tip,
      pointer: s,
      gesture,
      trackingState: this.trackingState,
      confidence: tr ? tr.confidence : 0,
      nEff: tr ? tr.nEff : 0,
      readMs,
      trackMs,
      width: this.width,
      height: this.height,
    };
  }
}
