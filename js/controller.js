// FingerMouse: the embeddable controller (browsers only).
//
//   import init, { FingerMouse } from 'finger-mouse';
//   const fm = await FingerMouse.start();            // camera, auto-init, cursor
//   fm.addEventListener('click', (e) => …);
//   fm.stop();
//
// One frame's way (ARCHITECTURE.md): camera → a VideoFrame → only the region
// the tracker reads next, copied into the wasm frame buffer (js/capture.js)
// → MarkerFinder.find (searching) or Tracker.trackBuffer (tracking) →
// Pointer.update (js/frame_step.js) → the on-page cursor and DOM pointer
// events (dwell click) → a `frame` event. Every decision (where the tip is,
// whether it is lost, where the cursor goes, when a dwell clicks, which
// gesture it makes) is made in Rust; this module moves pixels, and
// js/click_model.js sends the DOM events.
//
// Where it runs (`worker` option): in a Worker (js/worker.js, fed by
// js/frame_source.js through js/worker_loop.js), which reads, tracks and
// updates the pointer, so that only the DOM work is left on the main thread;
// or all on the main thread, frames scheduled by requestVideoFrameCallback.
//
// The frame source is pluggable: a camera (getUserMedia), a given
// MediaStream or <video>, or the demo: a synthetic Scene rendered into a
// canvas whose captureStream() feeds the very same <video> pipeline.

import init from './index.js';
import { Gestures, HandTracker, Pointer } from './core.js';
import { ClickWindow, MarkerFinder, Reconnect } from './extras.js';
import { FrameReader } from './capture.js';
import { FrameStep } from './frame_step.js';
import { workerFrames } from './frame_source.js';
import { WorkerLoop } from './worker_loop.js';
import { ClickModel, GuardKeys, elementAt, targetFinder } from './click_model.js';
import { ClickWindowView } from './click_window_view.js';
import { applyGesture, gestureActs, gestureStep } from './gesture_driver.js';

export { CONFIRM_TARGETS, DEFAULT_TARGETS, elementAt, isFingerMouseEvent } from './click_model.js';

/** Error codes of `error` events and of rejected `start()` promises. */
export const ERROR_CODES = Object.freeze([
  'permission-denied',
  'no-camera',
  'camera-busy',
  'track-ended',
  'resolution-changed',
  'unsupported',
  'tracker',
  'invalid-option',
]);

/** The keys of FingerMouse.start()'s options (anything else is a typo). */
const OPTION_KEYS = new Set([
  'video', 'stream', 'canvas', 'demo', 'camera', 'width', 'height', 'mirror', 'init', 'tracker', 'pointer',
  'cursor', 'dispatch', 'reader', 'reconnect', 'wasm', 'source', 'noVideoFrameCallback',
  'targets', 'confirm', 'click', 'clickWindow', 'dwellWhilePaused', 'messages', 'signal', 'worker', 'thumb', 'clicks', 'gestures',
  'startTimeoutMs',
]);

const DEFAULT_TRACKER = Object.freeze({ method: 'adaptive', particles: 50 });
/** How long start() waits for the source's first picture before it gives up, ms (`startTimeoutMs`). */
const START_TIMEOUT_MS = 10000;
const TRACK_ENDED = 'The camera stopped (unplugged or taken by another program).';
const LATENCY_SAMPLES = 600;

/** An Error with a `code` from ERROR_CODES. */
export class FingerMouseError extends Error {
  constructor(code, message, cause) {
    super(message, cause ? { cause } : undefined);
    this.name = 'FingerMouseError';
    this.code = code;
  }
}

/** Maps a getUserMedia rejection onto a code and a message a person can act on. */
export function cameraError(e) {
  const name = e?.name ?? '';
  if (name === 'NotAllowedError' || name === 'SecurityError' || name === 'PermissionDeniedError') {
    return new FingerMouseError(
      'permission-denied',
      'The browser was not allowed to use the camera.',
      e,
    );
  }
  if (name === 'NotFoundError' || name === 'DevicesNotFoundError' || name === 'OverconstrainedError') {
    return new FingerMouseError(
      'no-camera',
      name === 'OverconstrainedError'
        ? 'The chosen camera cannot deliver the requested picture.'
        : 'No camera was found.',
      e,
    );
  }
  if (name === 'NotReadableError' || name === 'TrackStartError' || name === 'AbortError') {
    return new FingerMouseError(
      'camera-busy',
      'The camera is busy: another program or tab may be using it.',
      e,
    );
  }
  if (name === 'TypeError' && !navigator.mediaDevices) {
    return new FingerMouseError('unsupported', 'This browser offers no camera here (a secure https:// or localhost page is needed).', e);
  }
  return new FingerMouseError('camera-busy', `The camera could not be started (${name || e}).`, e);
}

const quantile = (sorted, q) => (sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : NaN);

/** The synthetic demo: a Scene played into a canvas at its frame rate, as a MediaStream. */
class DemoSource {
  /** Loads the scenes module (finger-mouse/scenes; only the demo needs it) and starts the demo. */
  static async open(name, width, height, seed, stamp) {
    const scenes = await import('./scenes.js');
    await scenes.default();
    return new DemoSource(new scenes.Scene(name, seed, width, height), stamp);
  }

  constructor(scene, stamp) {
    this.scene = scene;
    this.stamp = stamp;
    this.canvas = document.createElement('canvas');
    this.canvas.width = this.scene.width;
    this.canvas.height = this.scene.height;
    this.ctx = this.canvas.getContext('2d');
    this.image = new ImageData(this.scene.width, this.scene.height);
    this.index = 0;
    this.stream = this.canvas.captureStream(this.scene.fps);
    this.draw();
    this.timer = setInterval(() => this.draw(), 1000 / this.scene.fps);
  }

  draw() {
    this.scene.renderInto(this.index, this.image.data, this.stamp);
    this.ctx.putImageData(this.image, 0, 0);
    this.shown = this.index;
    this.index = (this.index + 1) % this.scene.len;
  }

  /** The true tip of the frame last drawn (for tests and the overlay). */
  truth() {
    return this.scene.truth(this.shown);
  }

  stop() {
    clearInterval(this.timer);
    for (const t of this.stream.getTracks()) t.stop();
    this.scene.free();
  }
}

/**
 * The controller: an EventTarget emitting `frame`, `click`, `lost`, `found`,
 * `state` and `error` (CustomEvents; the payload is `event.detail`).
 */
export class FingerMouse extends EventTarget {
  /**
   * Checks every option, then opens the source and starts the loop; see
   * controller.d.ts for the options. Rejects before the camera opens on a
   * bad option; a failure after it opened (or an abort of `signal`) stops
   * what was opened.
   */
  static async start(options = {}) {
    if (typeof document === 'undefined') {
      throw new FingerMouseError('unsupported', 'FingerMouse needs a browser (a document, a camera or a stream, and the DOM to send pointer events to); in Node, use Tracker and Pointer directly.');
    }
    const fm = new FingerMouse(options);
    const signal = options?.signal;
    if (signal?.aborted) throw signal.reason;
    const abort = () => fm.stop();
    signal?.addEventListener('abort', abort, { once: true });
    try {
      await fm.#open();
    } catch (e) {
      signal?.removeEventListener('abort', abort);
      fm.stop();
      fm.#state = 'error';
      throw fm.#localise(e);
    }
    if (signal?.aborted) {
      fm.stop();
      throw signal.reason;
    }
    return fm;
  }

  #o;
  #video;
  #ownVideo = false;
  #stream = null;
  #ownStream = false;
  #demo = null;
  #canvas;
  #ctx;
  #capture = null;
  #width = 0;
  #height = 0;
  // The per-frame work: a FrameStep here (`worker: false`, or 'auto' where
  // a Worker cannot run), or a WorkerLoop whose FrameStep is in the Worker.
  #step = null;
  #worker = null;
  #pointer;
  // The thumb's marker ({color, box} or null: one marker) and the gestures
  // (Rust Gestures, null without a thumb).
  #thumb = null;
  #gestures = null;
  // Where the page last put the cursor (the last state applied).
  #shown = null;
  #cursor = null;
  #ring = null;
  #ownCursor = false;
  #model = new ClickModel();
  #actions = null;
  #window = null;
  // What a dwell or a pinch acts on, what needs a second dwell, and the
  // resume control while paused: finders (el) => element | null.
  #findTarget;
  #findPinchTarget;
  #findGuarded;
  #findResume = null;
  #guardKeys = new GuardKeys();
  // The target a pinch's press went to (on the page or to `click`), or
  // null: its release goes where the press went, or nowhere.
  #pinchTarget = null;
  #state = 'starting';
  #trackerOptions;
  #callback = 0;
  #raf = 0;
  #lastMediaTime = -1;
  #frames = 0;
  #fpsFrames = 0;
  #fpsSince = 0;
  #fps = 0;
  #latency = new Float64Array(LATENCY_SAMPLES);
  #latencyCount = 0;
  #trackMs = new Float64Array(LATENCY_SAMPLES);
  #reader = typeof VideoFrame === 'function' ? 'videoframe' : 'canvas';
  #readMs = new Float64Array(LATENCY_SAMPLES);
  #driveMs = new Float64Array(LATENCY_SAMPLES);
  #stopped = false;
  // Resolved by stop(): whatever start() waits for gives way to it.
  #onStop = () => {};
  #untilStopped = new Promise((resolve) => (this.#onStop = resolve));
  #startTimeoutMs = 0;
  #inFrame = false;
  // Why the pointer is paused: by pause(), while the page is hidden, while
  // the camera is being reopened. The pointer is paused while any holds.
  #userPaused = false;
  #hidden = false;
  #retrying = false;
  #reconnect = null;
  #constraints = null;
  #retryTimer = 0;
  #onResize = () => this.#pointer?.setPageSize(Math.max(1, innerWidth), Math.max(1, innerHeight));
  #onEnded = () => this.#trackEnded();
  #onVisibility = () => this.#visibility();

  constructor(options = {}) {
    super();
    if (options === null || typeof options !== 'object') throw invalid('options', 'must be an object');
    for (const k of Object.keys(options)) {
      if (OPTION_KEYS.has(k)) continue;
      const hint = k === 'dwell' ? ': dwell is a pointer option, e.g. pointer: { dwell: false }' : `; the options are ${[...OPTION_KEYS].filter((o) => o !== 'noVideoFrameCallback').join(', ')}`;
      throw invalid(k, `is not an option of FingerMouse.start()${hint}`);
    }
    this.#o = { init: 'auto', dispatch: true, ...options };
    this.#trackerOptions = { ...DEFAULT_TRACKER, ...(options.tracker ?? {}) };
    if (options.reader === 'canvas') this.#reader = 'canvas';
    const o = this.#o;
    if (o.init !== 'auto' && o.init !== 'manual') throw invalid('init', "must be 'auto' or 'manual'");
    this.#findTarget = targetFinder(o.targets);
    // A pinch is a deliberate press, as a mouse button's: it acts anywhere
    // unless the host narrowed `targets` (the default targets keep a dwell,
    // which comes by itself, off what cannot be clicked).
    this.#findPinchTarget = o.targets === undefined || o.targets === null ? (el) => el : this.#findTarget;
    this.#findGuarded = targetFinder(o.confirm, 'confirm', null);
    if (o.click !== undefined && typeof o.click !== 'function') throw invalid('click', 'must be a function (detail) => void');
    if (o.dwellWhilePaused !== undefined) {
      if (typeof o.dwellWhilePaused !== 'string') throw invalid('dwellWhilePaused', 'must be a CSS selector string');
      this.#findResume = targetFinder(o.dwellWhilePaused, 'dwellWhilePaused');
    }
    if (o.messages !== undefined && (o.messages === null || typeof o.messages !== 'object')) throw invalid('messages', 'must be an object of error code → text or (error) => text');
    for (const [code, m] of Object.entries(o.messages ?? {})) {
      if (!ERROR_CODES.includes(code)) throw invalid(`messages.${code}`, `is not an error code; the codes are ${ERROR_CODES.join(', ')}`);
      if (typeof m !== 'string' && typeof m !== 'function') throw invalid(`messages.${code}`, 'must be a string or a function (error) => string');
    }
    if (o.signal !== undefined && !(o.signal instanceof AbortSignal)) throw invalid('signal', 'must be an AbortSignal');
    if (![undefined, 'auto', true, false].includes(o.worker)) throw invalid('worker', "must be 'auto', true or false");
    const timeout = o.startTimeoutMs ?? START_TIMEOUT_MS;
    if (typeof timeout !== 'number' || !(timeout > 0 && timeout <= 600000)) throw invalid('startTimeoutMs', 'must be a time in ms greater than 0 and at most 600000');
    this.#startTimeoutMs = timeout;
    this.#thumb = thumbOption(o.thumb, o.clicks, o.gestures);
  }

  // ---- public surface ----

  /** 'starting' | 'searching' | 'tracking' | 'lost' | 'paused' | 'reconnecting' | 'stopped' | 'error'. */
  get state() {
    return this.#state;
  }
  /** Where the frames come from: 'camera' | 'demo' | 'stream' | 'video'. */
  get source() {
    return this.#demo ? 'demo' : this.#o.source ?? 'camera';
  }
  /** The <video> the frames come from. */
  get video() {
    return this.#video;
  }
  /** The MediaStream playing (camera or demo). */
  get stream() {
    return this.#stream;
  }
  /** Camera frame size, px. */
  get width() {
    return this.#width;
  }
  get height() {
    return this.#height;
  }
  /**
   * The wasm Tracker (null while searching): read particles(), window,
   * nEff…; in a Worker, a read-only view of the Worker's (its last frame).
   */
  get tracker() {
    return this.#step?.tracker ?? this.#worker?.tracker ?? null;
  }
  /** Whether the frames are tracked in a Worker (the `worker` option, settled by start()). */
  get worker() {
    return this.#worker !== null;
  }
  /** The wasm Pointer (in a Worker: a view whose calls go to the Worker's, see controller.d.ts). */
  get pointer() {
    return this.#pointer;
  }
  /** The wasm Gestures (null without a thumb). */
  get gestures() {
    return this.#gestures;
  }
  /** The dwell action state (Rust ClickWindow): `action`, `pressed`, `choose(name)`. */
  get actions() {
    return this.#actions;
  }
  /** The on-screen click window's element (null without `clickWindow`). */
  get clickWindow() {
    return this.#window?.element ?? null;
  }
  /** The on-page cursor element (null when `cursor: false`). */
  get cursor() {
    return this.#cursor;
  }
  /** Whether pause() paused the pointer (the state may be 'reconnecting' meanwhile). */
  get paused() {
    return this.#userPaused;
  }
  /** Whether the page is hidden: the loop and the pointer wait until it is shown. */
  get hidden() {
    return this.#hidden;
  }
  /** Camera frames per second, measured over the last second. */
  get fps() {
    return this.#fps;
  }
  /** Whether the demo's truth is known: `{x, y}` of the frame last drawn, or null. */
  demoTruth() {
    return this.#demo ? this.#demo.truth() : null;
  }
  /** The tracker options in use. */
  get trackerOptions() {
    return { ...this.#trackerOptions };
  }

  /**
   * Milliseconds from the frame's arrival (when the <video> presented it,
   * `presentationTime` of requestVideoFrameCallback; in a Worker fed by a
   * MediaStreamTrackProcessor, when the Worker read it) to the
   * pointer update applied on the main thread (the cursor moved and the DOM
   * events sent) over the last frames, and the parts:
   * `{count, median, p95, trackMedian, trackP95, readMedian, driveMedian}`.
   */
  latency() {
    const n = Math.min(this.#latencyCount, LATENCY_SAMPLES);
    const a = Array.from(this.#latency.subarray(0, n)).sort((x, y) => x - y);
    const sorted = (b) => Array.from(b.subarray(0, n)).sort((x, y) => x - y);
    const t = sorted(this.#trackMs);
    const r = sorted(this.#readMs);
    const d = sorted(this.#driveMs);
    return {
      count: n,
      median: quantile(a, 0.5),
      p95: quantile(a, 0.95),
      trackMedian: quantile(t, 0.5),
      trackP95: quantile(t, 0.95),
      readMedian: quantile(r, 0.5),
      driveMedian: quantile(d, 0.5),
    };
  }

  /** Starts searching for the marker again (automatic initialisation on the next frames). */
  reacquire() {
    this.#core?.reacquire();
    // While the camera is being reopened the state stays 'reconnecting'; the
    // search starts with the first frame of the new stream.
    if (!this.#retrying) this.#setState('searching');
  }

  /** Initialises on the marker at (or near) camera pixel (x, y), on the next frame. */
  initAt(x, y) {
    this.#core?.initAt(x, y);
  }

  /** Initialises on the box `{x, y, width, height}` (camera px), on the next frame. */
  initBox(box) {
    this.#core?.initBox(box);
  }

  /** Changes tracker options (method, particles, …): a new tracker starts where the tip is. */
  setTrackerOptions(options) {
    const next = { ...this.#trackerOptions, ...options };
    // Checked now, so that a bad option throws here and not in the loop.
    checkTracker(next);
    this.#trackerOptions = next;
    this.#core?.setTrackerOptions(next);
  }

  /** Changes pointer options (see PointerOptions); camera size and page size are kept. */
  setPointerOptions(options) {
    this.#pointer.setOptions(options);
  }

  /**
   * Pauses the pointer (the tracker goes on, so the overlay still follows).
   * With `dwellWhilePaused`, the cursor still moves and dwells, but a dwell
   * clicks only on that control, so that it can resume by dwell alone.
   */
  pause() {
    if (this.#stopped || this.#state === 'error') return;
    this.#userPaused = true;
    this.#leave();
    this.#syncPointer();
    if (!this.#retrying) this.#setState('paused');
  }

  resume() {
    if (!this.#userPaused || this.#stopped) return;
    this.#userPaused = false;
    this.#syncPointer();
    if (!this.#retrying && this.#state !== 'error') this.#setState(this.#trackingState());
  }

  /** Stops the loop and releases the camera (and the demo, cursor, wasm objects). */
  stop() {
    if (this.#stopped) return;
    this.#stopped = true;
    this.#onStop();
    this.#teardown();
    this.#setState('stopped');
  }

  /**
   * Releases whatever is open: the loop, the camera's tracks, the demo, the
   * video and cursor made here, the Worker and the wasm objects. Each part
   * is let go once (so a start() that finds itself stopped after an await
   * calls it again for what opened meanwhile).
   */
  #teardown() {
    this.#cancelLoop();
    this.#cancelRetry();
    this.#reconnect?.free();
    this.#reconnect = null;
    removeEventListener('resize', this.#onResize);
    document.removeEventListener('visibilitychange', this.#onVisibility);
    this.#leave();
    this.#window?.remove();
    this.#window = null;
    this.#actions?.free();
    this.#actions = null;
    this.#release();
    this.#demo?.stop();
    this.#demo = null;
    if (this.#ownVideo) this.#video?.remove();
    else if (this.#video && this.#ownStream) this.#video.srcObject = null;
    if (this.#ownCursor) this.#cursor?.remove();
    this.#worker?.stop();
    this.#step?.free();
    this.#step = null;
    // Freed, not dropped: a call on them says they were freed.
    this.#pointer?.free();
    this.#gestures?.free();
  }

  /** `using fm = await FingerMouse.start()`: stop() at the end of the block. */
  [Symbol.dispose ?? Symbol.for('Symbol.dispose')]() {
    this.stop();
  }

  /** `await using fm = …`: stop() at the end of the block. */
  async [Symbol.asyncDispose ?? Symbol.for('Symbol.asyncDispose')]() {
    this.stop();
  }

  // ---- opening ----

  async #open() {
    await init(this.#o.wasm);
    const o = this.#o;
    const w = o.width ?? 640;
    const h = o.height ?? 480;
    // Everything is checked before the camera opens, so that a bad option
    // rejects at once and leaves nothing open.
    this.#check(w, h);
    this.#video = o.video instanceof HTMLVideoElement ? o.video : null;
    try {
      if (o.demo || o.source === 'demo') {
        const d = typeof o.demo === 'object' ? o.demo : {};
        this.#demo = await DemoSource.open(d.scene ?? '518', d.width ?? w, d.height ?? h, d.seed ?? 1, d.stamp ?? false);
        this.#stream = this.#demo.stream;
        this.#ownStream = true;
      } else if (o.video instanceof MediaStream || o.stream instanceof MediaStream) {
        this.#stream = o.stream ?? o.video;
      } else if (this.#video && !o.camera && (this.#video.srcObject || this.#video.src)) {
        this.#stream = this.#video.srcObject instanceof MediaStream ? this.#video.srcObject : null;
      } else {
        if (!navigator.mediaDevices?.getUserMedia) throw cameraError(new TypeError('no mediaDevices'));
        const cam = o.camera ?? {};
        const video = { width: { ideal: cam.width ?? w }, height: { ideal: cam.height ?? h } };
        if (cam.deviceId) video.deviceId = { exact: cam.deviceId };
        else video.facingMode = cam.facingMode ?? 'user';
        const constraints = { video, audio: false };
        try {
          this.#stream = await navigator.mediaDevices.getUserMedia(constraints);
        } catch (e) {
          throw cameraError(e);
        }
        this.#ownStream = true;
        // Kept for reopening the camera when its track ends.
        this.#constraints = constraints;
      }
      if (this.#stopped) throw o.signal?.reason ?? new FingerMouseError('camera-busy', 'Stopped while starting.');
      if (!this.#video) {
        this.#video = document.createElement('video');
        this.#ownVideo = true;
      }
      const v = this.#video;
      v.muted = true;
      v.playsInline = true;
      v.setAttribute('playsinline', '');
      if (this.#stream) v.srcObject = this.#stream;
      for (const t of this.#stream?.getVideoTracks() ?? []) t.addEventListener('ended', this.#onEnded);
      await this.#playing();
      if (this.#stopped) throw o.signal?.reason ?? new FingerMouseError('camera-busy', 'Stopped while starting.');
      await this.#begin();
    } catch (e) {
      // Whatever opened is closed again: tracks, demo, video, cursor (also
      // what opened after a stop() that came while this waited).
      this.stop();
      this.#teardown();
      this.#state = 'error';
      if (e === o.signal?.reason || e instanceof FingerMouseError) throw e;
      throw cameraError(e);
    }
  }

  /** Checks every option (throws a FingerMouseError 'invalid-option' naming it), and makes the pointer and the click window. */
  #check(w, h) {
    const o = this.#o;
    for (const [k, v] of [['width', w], ['height', h]]) {
      if (!Number.isInteger(v) || v < 2 || v > 8192) throw invalid(k, 'must be a whole number of pixels from 2 to 8192');
    }
    if (o.video !== undefined && !(o.video instanceof HTMLVideoElement || o.video instanceof MediaStream)) throw invalid('video', 'must be an HTMLVideoElement or a MediaStream');
    if (o.stream !== undefined && !(o.stream instanceof MediaStream)) throw invalid('stream', 'must be a MediaStream');
    if (o.cursor !== undefined && o.cursor !== false && !(o.cursor instanceof HTMLElement)) throw invalid('cursor', 'must be an HTMLElement or false');
    if (o.canvas !== undefined && !(o.canvas instanceof HTMLCanvasElement)) throw invalid('canvas', 'must be an HTMLCanvasElement');
    checkDemo(o.demo);
    if (o.worker === true && !workerFrames()) throw new FingerMouseError('unsupported', 'worker: true, but this browser cannot track in a Worker (it needs Worker and VideoFrame); leave `worker` out to track on the main thread here.');
    const wrap = (name, make) => {
      try {
        return make();
      } catch (e) {
        throw new FingerMouseError('invalid-option', `${name}: ${e.message}`, e);
      }
    };
    wrap('tracker', () => checkTracker(this.#trackerOptions));
    this.#reconnect = o.reconnect === false ? null : wrap('reconnect', () => new Reconnect(o.reconnect));
    const cw = o.clickWindow;
    this.#actions = wrap('clickWindow', () => new ClickWindow(typeof cw === 'object' && cw !== null ? { sticky: cw.sticky ?? false } : undefined));
    if (cw !== undefined && typeof cw !== 'boolean' && (cw === null || typeof cw !== 'object')) throw invalid('clickWindow', 'must be true, false or { sticky, container }');
    if (cw?.container !== undefined && !(cw.container instanceof HTMLElement)) throw invalid('clickWindow.container', 'must be an HTMLElement');
    // Every pointer setting not given here or in `pointer` is the core's
    // default (PointerConfig::new: no averaging, no dead zone, the tuned
    // one-euro filter), dwell clicking aside: on, with its defaults, unless
    // `pointer: { dwell: false }`. Mirroring is settled once the source is
    // known (#begin).
    if (this.#thumb) {
      wrap('thumb', () => checkHand(this.#trackerOptions, this.#thumb));
      this.#gestures = wrap('gestures', () => new Gestures({ ...(o.gestures ?? {}), clicks: o.clicks ?? 'pinch' }));
    }
    this.#pointer = wrap('pointer', () => new Pointer({
      dwell: true,
      ...(o.pointer ?? {}),
      pageWidth: Math.max(1, innerWidth),
      pageHeight: Math.max(1, innerHeight),
    }));
  }

  /** The source plays: the pointer, the cursor, the click window, the Worker (or the step here) and the loop. */
  async #begin() {
    const o = this.#o;
    this.#width = this.#video.videoWidth;
    this.#height = this.#video.videoHeight;
    if (o.pointer?.mirror === undefined) this.#pointer.setOptions({ mirror: o.mirror ?? this.#isUserFacing() });
    this.#pointer.setCameraSize(this.#width, this.#height);
    this.#hidden = document.visibilityState === 'hidden';
    this.#syncPointer();
    await this.#startStep();
    addEventListener('resize', this.#onResize);
    document.addEventListener('visibilitychange', this.#onVisibility);
    this.#makeCursor();
    if (o.clickWindow) this.#window = new ClickWindowView(this.#actions, o.clickWindow.container);
    this.#setState('searching');
    this.#fpsSince = performance.now();
    this.#loop();
  }

  /**
   * The per-frame work: in a Worker (`worker` true, or 'auto' where
   * supported: a Worker that fails to start then leaves it here), or here.
   */
  async #startStep() {
    const o = this.#o;
    const onEvent = (type, detail) => this.#stepEvent(type, detail);
    if (o.worker !== false && workerFrames()) {
      try {
        const loop = await WorkerLoop.start({
          wasm: o.wasm,
          pointer: this.#pointer,
          thumb: this.#thumb,
          gestures: this.#gestures,
          trackerOptions: this.#trackerOptions,
          init: o.init,
          reader: this.#reader,
          onEvent,
          onState: (s, time) => this.#applied(s, time),
        });
        if (this.#stopped) {
          loop.stop();
          throw o.signal?.reason ?? new FingerMouseError('camera-busy', 'Stopped while starting.');
        }
        this.#worker = loop;
        this.#pointer = loop.pointer;
        if (loop.gestures) this.#gestures = loop.gestures;
        return;
      } catch (e) {
        if (this.#stopped) throw e;
        if (o.worker === true) throw new FingerMouseError('unsupported', `worker: true, but ${e.message}.`, e);
      }
    }
    this.#canvas = o.canvas ?? document.createElement('canvas');
    this.#ctx = this.#canvas.getContext('2d', { willReadFrequently: true, alpha: false });
    this.#capture = new FrameReader(this.#ctx, this.#reader);
    this.#step = new FrameStep(this.#pointer, this.#trackerOptions, o.init, onEvent, { thumb: this.#thumb, gestures: this.#gestures });
    this.#step.resize(this.#width, this.#height);
  }

  /** An error with the host's own text for its code (the `messages` option), if it gave one. */
  #localise(e) {
    const m = this.#o?.messages?.[e?.code];
    if (m === undefined || !(e instanceof Error)) return e;
    const text = typeof m === 'function' ? m(e) : m;
    if (typeof text === 'string') e.message = text;
    return e;
  }

  /** Whether the camera faces the user (mirror by default then). */
  #isUserFacing() {
    if (this.#demo) return false;
    const s = this.#stream?.getVideoTracks()[0]?.getSettings?.() ?? {};
    return s.facingMode ? s.facingMode === 'user' : true;
  }

  #makeCursor() {
    if (this.#o.cursor === false) return;
    if (this.#o.cursor instanceof HTMLElement) {
      this.#cursor = this.#o.cursor;
    } else {
      const c = document.createElement('div');
      c.className = 'fm-cursor';
      c.setAttribute('aria-hidden', 'true');
      Object.assign(c.style, {
        position: 'fixed', left: '0', top: '0', width: '28px', height: '28px', margin: '-14px 0 0 -14px',
        borderRadius: '50%', border: '3px solid #fff', boxShadow: '0 0 0 3px #000', background: 'rgba(255,0,80,.35)',
        pointerEvents: 'none', zIndex: '2147483647',
      });
      document.body.append(c);
      this.#cursor = c;
      this.#ownCursor = true;
    }
    this.#cursor.style.pointerEvents = 'none';
    this.#ring = this.#cursor.querySelector('.fm-dwell');
  }

  // ---- the loop ----

  /** The per-frame work's owner: the FrameStep here, or the WorkerLoop. */
  get #core() {
    return this.#step ?? this.#worker;
  }

  /**
   * Asks for the next frame, unless one is asked for or being handled, or
   * the loop is halted (stopped, failed, page hidden, camera being
   * reopened). requestVideoFrameCallback calls back once, for the newest
   * frame: frames presented while the loop was halted are never handled.
   * A Worker fed by a MediaStreamTrackProcessor needs none of this: it
   * reads the track's frames itself until #cancelLoop().
   */
  #loop() {
    if (this.#stopped || this.#hidden || this.#retrying || this.#state === 'error') return;
    if (this.#worker?.attach(this.#stream)) return;
    if (this.#callback || this.#raf || this.#inFrame) return;
    const v = this.#video;
    const handle = (presented, mediaTime, arrived) => {
      this.#inFrame = true;
      this.#frame(presented, mediaTime, arrived).finally(() => {
        this.#inFrame = false;
        this.#loop();
      });
    };
    if (typeof v.requestVideoFrameCallback === 'function' && !this.#o.noVideoFrameCallback) {
      this.#callback = v.requestVideoFrameCallback((_now, meta) => {
        this.#callback = 0;
        // The frame arrived when the video submitted it for composition;
        // the callback comes at the next rendering step.
        const now = performance.now();
        const presented = meta.presentationTime;
        handle(meta.presentedFrames, meta.mediaTime, Number.isFinite(presented) && presented <= now ? presented : now);
      });
    } else {
      this.#raf = requestAnimationFrame(() => {
        this.#raf = 0;
        // Only new frames: currentTime moves when the video presents one.
        if (v.currentTime !== this.#lastMediaTime) {
          this.#lastMediaTime = v.currentTime;
          handle(++this.#frames, v.currentTime, performance.now());
        } else {
          this.#loop();
        }
      });
    }
  }

  /** How frames are read: 'videoframe' (VideoFrame.copyTo) or 'canvas'. */
  get reader() {
    return this.#worker?.reader ?? this.#capture?.kind ?? this.#reader;
  }

  #cancelLoop() {
    if (this.#callback) this.#video?.cancelVideoFrameCallback?.(this.#callback);
    if (this.#raf) cancelAnimationFrame(this.#raf);
    this.#callback = this.#raf = 0;
    this.#worker?.detach();
  }

  /** The video's current frame, which arrived at `t0`: to the Worker, or read and tracked here (js/frame_step.js). */
  async #frame(presentedFrames, mediaTime, t0) {
    const v = this.#video;
    const [w, h] = [v.videoWidth, v.videoHeight];
    if (!w || !h) return;
    if (this.#worker) {
      await this.#worker.frame(v, t0, presentedFrames, mediaTime);
      return;
    }
    const read = (dest, region, tracker) => this.#capture.read(v, dest, w, h, region, tracker);
    const s = await this.#step.step(w, h, read, t0, () => this.#stopped || this.#hidden || this.#retrying);
    if (s) this.#applied({ ...s, presentedFrames, mediaTime }, t0);
  }

  /** What the per-frame step said: its events, in the controller's terms. */
  #stepEvent(type, detail) {
    if (this.#stopped || this.#retrying) return;
    if (type === 'searching') {
      this.#setState('searching');
      return;
    }
    this.#emit(type, detail);
    if ((type === 'found' || type === 'lost') && !this.#userPaused) this.#setState(type === 'lost' ? 'lost' : 'tracking');
  }

  /**
   * A frame's state (from the step here or from the Worker), which arrived
   * at `t0` (ms, this thread's clock), applied: the cursor and the DOM
   * events, the latency figures, the `frame` event.
   */
  #applied(s, t0) {
    // Stopped, hidden or the camera gone meanwhile: the pointer waits (it
    // is paused) and no frame event is sent.
    if (this.#stopped || this.#hidden || this.#retrying) return;
    this.#width = s.width;
    this.#height = s.height;
    const p = s.pointer;
    const g = s.gesture;
    const tPointer = performance.now();
    // Two markers: the gestures (Rust, beside the pointer) froze or moved
    // the cursor; js/gesture_driver.js's step says what to send.
    this.#drive(p, g ? g.step : null);
    this.#shown = { x: p.x, y: p.y };
    // A click just sent may have stopped this controller (a Stop button).
    if (this.#stopped) return;
    const t1 = performance.now();
    const i = this.#latencyCount++ % LATENCY_SAMPLES;
    this.#readMs[i] = s.readMs;
    this.#driveMs[i] = t1 - tPointer;
    this.#latency[i] = t1 - t0;
    this.#trackMs[i] = s.trackMs;
    this.#fpsFrames++;
    if (t1 - this.#fpsSince >= 1000) {
      this.#fps = (this.#fpsFrames * 1000) / (t1 - this.#fpsSince);
      this.#fpsFrames = 0;
      this.#fpsSince = t1;
    }
    this.#emit('frame', {
      tip: s.tip,
      pointer: { x: p.x, y: p.y, status: p.status, dwellProgress: p.dwellProgress, click: p.click },
      gesture: g ? { phase: g.phase, frozen: g.frozen, button: g.button, ratio: g.ratio, thumb: g.thumb } : null,
      state: this.#state,
      confidence: s.confidence,
      nEff: s.nEff,
      presentedFrames: s.presentedFrames,
      mediaTime: s.mediaTime,
      trackMs: s.trackMs,
      latencyMs: t1 - t0,
      width: s.width,
      height: s.height,
      time: t0,
    });
  }

  /** Moves the cursor; sends hover, move and dwell gesture events through the click model. */
  #drive(s, gesture = null) {
    const c = this.#cursor;
    if (c) {
      c.style.transform = `translate(${s.x}px, ${s.y}px)`;
      c.style.setProperty('--fm-dwell', String(s.dwellProgress));
      const status = this.#userPaused ? 'paused' : s.status;
      if (c.dataset.status !== status) c.dataset.status = status;
      const a = this.#actions;
      const action = a.pressed ? 'release' : a.armed !== undefined ? 'confirm' : a.action;
      if (c.dataset.action !== action) c.dataset.action = action;
      if (gesture && c.dataset.gesture !== gesture.phase) c.dataset.gesture = gesture.phase;
    }
    if (!this.#o.dispatch) {
      if (s.click) this.#emit('click', { x: s.x, y: s.y, target: null, element: null, action: 'click' });
      if (gesture) this.#gesture(gesture, null);
      return;
    }
    // Paused with `dwellWhilePaused`: the cursor moves and dwells, but only
    // a dwell on the resume control (or within it) clicks, and nothing else
    // hears of the cursor.
    if (this.#userPaused) {
      // A dwell or a quick pinch: either presses the resume control (with
      // clicks: 'pinch' the dwell does not click, and a pinch must).
      if (!s.click && !gesture?.click) return;
      const el = elementAt(s.x, s.y);
      const target = el && this.#findResume(el);
      if (!target) return;
      this.#model.perform('click', el, s.x, s.y);
      this.#emit('click', { x: s.x, y: s.y, target, element: el, action: 'click' });
      return;
    }
    // Hit-tested on every frame the tip is seen, so that a page that
    // changed under a still cursor gets its boundary events (a real mouse
    // does too) and a dwell acts on what is under the cursor now.
    const seen = s.status === 'tracking' || s.status === 'still';
    const el = seen ? this.#model.move(s.x, s.y) : this.#model.hover;
    if (s.click) this.#dwelt(el, s.x, s.y);
    if (gesture) this.#gesture(gesture, el);
    this.#window?.update();
  }

  /**
   * A dwell completed over `el`: the gesture the click window's state
   * (Rust) makes, on a target. Off the targets nothing happens (and a
   * chosen action is kept), except a release, which lands anywhere. On a
   * `confirm` target the first dwell only arms it (a `confirm` event), the
   * next one on it acts.
   */
  #dwelt(el, x, y) {
    const onWindow = Boolean(el && this.#window?.element.contains(el));
    const pressed = this.#actions.pressed;
    const target = el && (onWindow || pressed ? el : this.#findTarget(el));
    if (!target && !pressed) return;
    const guarded = onWindow || pressed ? null : this.#findGuarded(target);
    const action = this.#actions.dwell(onWindow, guarded ? this.#guardKeys.key(guarded) : undefined);
    const detail = { x, y, target, element: el, action };
    if (action === 'confirm') {
      this.#emit('confirm', { x, y, target: guarded, element: el });
      return;
    }
    if (this.#o.click && !onWindow) this.#o.click(detail);
    else if (el) this.#model.perform(action, el, x, y);
    this.#emit('click', detail);
  }

  /**
   * A pinch's press, release, click or wheel (js/gesture_driver.js) on
   * `el` (null: no DOM events), and its `click` or `scroll` event. A click
   * or a press acts anywhere, or only on a target when the host gave
   * `targets`, and goes to the host's `click` instead of the page when it
   * gave one; the release goes where its press went.
   */
  #gesture(a, el) {
    if (!gestureActs(a)) return;
    const host = this.#o.click;
    let action = null;
    let target = null;
    if (!this.#o.dispatch) {
      // No DOM: every pinch is the host's (the `click` event).
      action = a.click ? 'click' : a.press ? 'press' : a.release ? 'release' : null;
    } else if (a.click || a.press) {
      target = el && this.#findPinchTarget(el);
      if (target) action = a.click ? 'click' : 'press';
    } else if (a.release && this.#pinchTarget) {
      target = this.#pinchTarget;
      action = 'release';
    }
    if (a.press) this.#pinchTarget = action ? target : null;
    if (a.release) this.#pinchTarget = null;
    if (el || this.#model.pressed) {
      const own = !host && action !== null;
      applyGesture(this.#model, { ...a, click: own && a.click, press: own && a.press, release: own && action === 'release' }, el);
    }
    if (a.wheelDy !== 0) this.#emit('scroll', { x: a.x, y: a.y, deltaY: a.wheelDy, element: el });
    if (!action) return;
    const detail = { x: a.x, y: a.y, target, element: el, action, source: 'pinch' };
    if (host && this.#o.dispatch) host(detail);
    this.#emit('click', detail);
  }

  /** Lets go of a held drag (dwell or pinch) and leaves the element under the cursor. */
  #leave() {
    this.#pinchTarget = null;
    if ((this.#actions?.cancel() || this.#model.pressed) && this.#model.hover && this.#o.dispatch) {
      const s = this.#pointer.state;
      this.#model.perform('release', this.#model.hover, s.x, s.y);
    }
    this.#model.leave();
  }

  #setState(state) {
    if (state === this.#state) return;
    const from = this.#state;
    this.#state = state;
    this.#emit('state', { state, from });
  }

  #fail(err) {
    if (this.#stopped) return;
    this.#cancelLoop();
    this.#cancelRetry();
    this.#retrying = false;
    this.#setState('error');
    this.#emit('error', { code: err.code, fatal: true, message: err.message, error: err });
  }

  #emit(type, detail) {
    if (type === 'error') {
      const m = this.#o.messages?.[detail.code];
      const text = typeof m === 'function' ? m(detail) : m;
      if (typeof text === 'string') detail = { ...detail, message: text };
    }
    this.dispatchEvent(new CustomEvent(type, { detail }));
  }

  /** The state the loop is in when nothing holds it: searching, tracking or lost. */
  #trackingState() {
    return this.#core?.trackingState ?? 'searching';
  }

  /**
   * Pauses the pointer while pause(), a hidden page or a reopening camera
   * holds it, and resumes it when none does. Pointer.resume() starts the
   * tracking stretch afresh (history, filters, dwell), so the first frame
   * after a gap moves nothing: the cursor does not jump and no dwell click
   * carries over.
   */
  #syncPointer() {
    const p = this.#pointer;
    if (!p) return;
    const hold = (this.#userPaused && !this.#findResume) || this.#hidden || this.#retrying;
    if (hold && !p.paused) p.pause();
    else if (!hold && p.paused) p.resume();
  }

  /**
   * After a gap (a hidden page, a reopened camera): the Worker may have moved
   * its pointer on a frame it tracked before it heard of the gap, whose state
   * the page dropped. The cursor goes on from where the page last showed it.
   */
  #goOnFromShown() {
    if (this.#worker && this.#shown) this.#pointer.recenter(this.#shown.x, this.#shown.y);
  }

  /**
   * Plays the video and waits for its first picture (its size known), for
   * at most `startTimeoutMs`: a source that never delivers a frame rejects
   * ('camera-busy'), and stop() ends the wait at once (the caller then sees
   * `#stopped`).
   */
  async #playing() {
    const v = this.#video;
    let timer = 0;
    let onData = null;
    const shown = new Promise((resolve) => {
      onData = () => v.videoWidth > 0 && resolve();
      v.addEventListener('loadedmetadata', onData);
      v.addEventListener('resize', onData);
      onData();
    });
    const ms = this.#startTimeoutMs;
    const late = new Promise((_, reject) => {
      timer = setTimeout(() => {
        const source = this.#demo ? 'The demo' : this.#ownStream ? 'The camera' : 'The video source';
        reject(new FingerMouseError('camera-busy', `${source} gave no picture within ${ms / 1000} s: another program may be holding the camera, or the stream delivers no frames.`));
      }, ms);
    });
    v.play().catch(() => {});
    try {
      await Promise.race([shown, late, this.#untilStopped]);
    } finally {
      clearTimeout(timer);
      v.removeEventListener('loadedmetadata', onData);
      v.removeEventListener('resize', onData);
    }
  }

  /** Lets go of the stream: listeners off, our own tracks stopped, the video emptied. */
  #release() {
    for (const t of this.#stream?.getVideoTracks() ?? []) t.removeEventListener('ended', this.#onEnded);
    if (this.#ownStream) for (const t of this.#stream?.getTracks() ?? []) t.stop();
  }

  // ---- camera faults: the track ended, the page hidden ----

  /**
   * The camera's track ended (unplugged, taken by another program). A camera
   * this controller opened is asked for again with the same constraints, on
   * the schedule of the Rust Reconnect (`reconnect` option); the last failed
   * try (or a stream that was given) ends in a fatal 'track-ended' error.
   */
  #trackEnded() {
    if (this.#stopped || this.#retrying || this.#state === 'error') return;
    const first = this.#constraints && this.#reconnect ? this.#reconnect.start() : undefined;
    if (first === undefined) {
      this.#fail(new FingerMouseError('track-ended', TRACK_ENDED));
      return;
    }
    this.#retrying = true;
    this.#cancelLoop();
    this.#release();
    this.#stream = null;
    if (this.#video) this.#video.srcObject = null;
    this.#syncPointer();
    this.#setState('reconnecting');
    this.#emit('error', {
      code: 'track-ended',
      fatal: false,
      message: 'The camera stopped (unplugged or taken by another program): trying to reconnect.',
    });
    this.#schedule(first);
  }

  #schedule(delayMs, code) {
    const r = this.#reconnect;
    this.#emit('reconnecting', { attempt: r.attempt, attempts: r.attempts, delayMs, at: performance.now() + delayMs, ...(code ? { code } : {}) });
    this.#retryTimer = setTimeout(() => {
      this.#retryTimer = 0;
      this.#reopen();
    }, delayMs);
  }

  #cancelRetry() {
    if (this.#retryTimer) clearTimeout(this.#retryTimer);
    this.#retryTimer = 0;
  }

  /** One try: getUserMedia with the constraints of the first opening. */
  async #reopen() {
    if (this.#stopped || !this.#retrying) return;
    let stream;
    try {
      stream = await navigator.mediaDevices.getUserMedia(this.#constraints);
    } catch (e) {
      if (this.#stopped || !this.#retrying) return;
      const err = cameraError(e);
      const next = this.#reconnect.failed(err.code);
      if (next === undefined) this.#fail(new FingerMouseError('track-ended', TRACK_ENDED, e));
      else this.#schedule(next, err.code);
      return;
    }
    if (this.#stopped || !this.#retrying) {
      for (const t of stream.getTracks()) t.stop();
      return;
    }
    // The new stream is ours from here: stop() releases it.
    this.#stream = stream;
    this.#ownStream = true;
    for (const t of stream.getVideoTracks()) t.addEventListener('ended', this.#onEnded);
    this.#video.srcObject = stream;
    try {
      await this.#playing();
    } catch (e) {
      // A camera that opened but gives no picture: a failed try.
      if (this.#stopped || this.#stream !== stream) return;
      this.#release();
      this.#stream = null;
      this.#video.srcObject = null;
      const next = this.#reconnect.failed(e.code);
      if (next === undefined) this.#fail(new FingerMouseError('track-ended', TRACK_ENDED, e));
      else this.#schedule(next, e.code);
      return;
    }
    if (this.#stopped || this.#stream !== stream) return;
    const r = this.#reconnect;
    const detail = { attempt: r.attempt, attempts: r.attempts };
    r.succeeded();
    this.#retrying = false;
    this.#goOnFromShown();
    this.#syncPointer();
    this.#fpsFrames = 0;
    this.#fpsSince = performance.now();
    // The same tracker goes on (it searches the frame when the tip is not
    // where it was); a new size carries its window over in #frame.
    this.#setState(this.#userPaused ? 'paused' : this.#trackingState());
    this.#emit('reconnected', detail);
    this.#loop();
  }

  /**
   * The page was hidden or shown. Hidden: the loop stops asking for frames
   * and the pointer pauses (no dwell click can fire on return). Shown: the
   * pointer resumes afresh and the loop asks for the newest frame; no frame
   * of the gap is handled.
   */
  #visibility() {
    const hidden = document.visibilityState === 'hidden';
    if (this.#stopped || hidden === this.#hidden) return;
    this.#hidden = hidden;
    if (!hidden) this.#goOnFromShown();
    this.#syncPointer();
    this.#worker?.hidden(hidden);
    if (hidden) {
      this.#cancelLoop();
    } else {
      this.#fpsFrames = 0;
      this.#fpsSince = performance.now();
    }
    this.#emit('visibility', { hidden });
    if (!hidden) this.#loop();
  }
}

/** The keys of the `demo` option's object. */
const DEMO_KEYS = ['scene', 'width', 'height', 'seed', 'stamp'];

/**
 * Checks the `demo` option's shape: true, false, or an object of DEMO_KEYS
 * with `stamp` a boolean (the scene module checks the scene, size and seed).
 */
function checkDemo(demo) {
  if (demo === undefined || typeof demo === 'boolean') return;
  if (demo === null || typeof demo !== 'object') throw invalid('demo', 'must be true, false or { scene, width, height, seed, stamp }');
  for (const k of Object.keys(demo)) {
    if (!DEMO_KEYS.includes(k)) throw invalid(`demo.${k}`, `is not an option of the demo; they are ${DEMO_KEYS.join(', ')}`);
  }
  if (demo.stamp !== undefined && typeof demo.stamp !== 'boolean') throw invalid('demo.stamp', 'must be true or false');
}

/** A FingerMouseError 'invalid-option' that names the option. */
function invalid(name, text) {
  return new FingerMouseError('invalid-option', `${name} ${text}`);
}

/** Throws the Tracker's own message when `options` would not make a tracker. */
function checkTracker(options) {
  const probe = new MarkerFinder(16, 16);
  try {
    probe.startTracker({ x: 4, y: 4, width: 8, height: 8 }, options).free();
  } finally {
    probe.free();
  }
}

/**
 * The `thumb` option as {color, box} (null: one marker, no gestures),
 * checked with `clicks` and `gestures`: 'blue', 'green', false, or
 * { color: 'blue' | 'green' | 'R,G,B' | {hue, …}, box: {x, y, width, height} }.
 */
function thumbOption(thumb, clicks, gestures) {
  const CLICKS = ['dwell', 'pinch', 'both'];
  if (clicks !== undefined && !CLICKS.includes(clicks)) throw invalid('clicks', "must be 'dwell', 'pinch' or 'both'");
  if (thumb === undefined || thumb === false || thumb === null) {
    if (clicks !== undefined && clicks !== 'dwell') throw invalid('clicks', `= '${clicks}' needs a second marker: give the thumb option too`);
    if (gestures !== undefined) throw invalid('gestures', 'needs a second marker: give the thumb option too');
    return null;
  }
  if (gestures !== undefined && (gestures === null || typeof gestures !== 'object')) throw invalid('gestures', 'must be an object of gesture options');
  if (thumb === true) return { color: 'blue' };
  if (typeof thumb === 'string') return { color: thumb };
  if (typeof thumb !== 'object') throw invalid('thumb', "must be 'blue', 'green', false or { color, box }");
  for (const k of Object.keys(thumb)) if (k !== 'color' && k !== 'box') throw invalid(`thumb.${k}`, 'is not an option of thumb; the options are color, box');
  return { color: thumb.color ?? 'blue', box: thumb.box };
}

/** Throws the HandTracker's own message when the tracker options and thumb would not make one. */
function checkHand(options, thumb) {
  const probe = new MarkerFinder(32, 32);
  try {
    const box = thumb.box ? { x: 0, y: 0, width: 8, height: 8 } : null;
    new HandTracker(probe.frameBuffer(), 32, 32, { x: 16, y: 16, width: 8, height: 8 }, box, options, { thumbColor: thumb.color }).free();
  } finally {
    probe.free();
  }
}

/** The cameras the browser knows (labels appear once permission is given). */
export async function listCameras() {
  if (!navigator.mediaDevices?.enumerateDevices) return [];
  const all = await navigator.mediaDevices.enumerateDevices();
  return all.filter((d) => d.kind === 'videoinput').map((d, i) => ({ deviceId: d.deviceId, label: d.label || `Camera ${i + 1}` }));
}

