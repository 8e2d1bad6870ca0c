// FingerMouse: the embeddable controller (browsers only).
//
//   import init, { FingerMouse } from 'finger-mouse';
//   const fm = await FingerMouse.start();            // camera, auto-init, cursor
//   fm.addEventListener('click', (e) => …);
//   fm.stop();
//
// A thin coordinator of four parts with one job each: js/options.js (checks
// and defaults), js/source.js (camera, demo, stream or <video>, the start
// timeout, reconnection, visibility), js/frame_loop.js (frames to pointer
// states, in a Worker or here) and js/dom_driver.js (the cursor, the events,
// dwell and pinch gestures, the click window), with js/switch_driver.js
// (the switch's keys and gamepads) when a switch clicks. This file holds the state and
// the events, and what one part's news means for the others; every decision
// is made in Rust. While it runs, the page's <html data-finger-mouse> says so
// (js/presence.js). The public surface's types and docs: controller.d.ts.

import init from './wasm.js';
import { ERROR_CODES, FingerMouseError, cameraError, hostText } from './errors.js';
import { checkTracker, cursorStyleOption, makeParts, readOptions, soundOption } from './options.js';
import { Source, stoppedWhileStarting } from './source.js';
export { listCameras } from './source.js';
import { FrameLoop, FrameStats, frameDetail } from './frame_loop.js';
import { DomDriver } from './dom_driver.js';
import { SwitchDriver } from './switch_driver.js';
import { DwellSound } from './dwell_sound.js';
import { KeyboardView } from './keyboard_view.js';
import { announcePointer } from './presence.js';

export { elementAt, isFingerMouseEvent } from './click_model.js';
export { CONFIRM_TARGETS, DEFAULT_TARGETS } from './targets.js';
export { ERROR_CODES, FingerMouseError, cameraError };

/** @import { FingerMouse as Declared, FingerMouseOptions, FingerMouseState } from './controller.js' */
/** @import { Box, Gestures, Pointer, PointerOptions, TrackerOptions } from './index.js' */
/** @import { Autoscroll, ClickWindow } from './extras.js' */
/** @import { FrameState } from './frame_step.js' */

/** What the class declares (its disposal keys aside, whose computed names TypeScript cannot follow). @typedef {Omit<Declared, typeof Symbol.dispose | typeof Symbol.asyncDispose>} Checked */

/** @implements {Checked} */
export class FingerMouse extends EventTarget {
  /** Checks every option, then opens the source and starts; a failure (or an abort) stops what opened. @param {FingerMouseOptions} [options] */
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
      // The host's own text for its code (`messages`), if it gave one.
      const text = e instanceof Error ? hostText(fm.#o.messages, e) : undefined;
      if (text !== undefined) /** @type {Error} */ (e).message = text;
      throw e;
    }
    if (signal?.aborted) {
      fm.stop();
      throw signal.reason;
    }
    return fm;
  }

  #read;
  #o;
  #trackerOptions;
  #source;
  /** @type {FrameLoop | null} */ #loop = null;
  /** @type {DomDriver | null} */ #driver = null;
  /** The keyboard's options and state until the driver shows it. @type {ReturnType<typeof makeParts>['keyboard']} */ #keyboardPart = null;
  /** @type {ClickWindow | null} */ #actions = null;
  /** @type {Autoscroll | null} */ #scroller = null;
  /** @type {Pointer | null} */ #pointer = null;
  /** @type {Gestures | null} */ #gestures = null;
  /** The switch's keys and gamepads (`clickBy` with 'switch'), and the Rust Switch that judges them. @type {SwitchDriver | null} */ #switchDriver = null;
  /** @type {import('./extras.js').Switch | null} */ #switch = null;
  #stats = new FrameStats();
  /** @type {FingerMouseState} */ #state = 'starting';
  #width = 0;
  #height = 0;
  /** Where the page last put the cursor (the last state applied). @type {{ x: number, y: number } | null} */
  #shown = null;
  #stopped = false;
  /** pause()'s: the pointer is paused while it (without `dwellWhilePaused`), a hidden page or a reopening camera holds. */
  #userPaused = false;
  /** Resolved by stop(): whatever start() waits for gives way to it. */
  #onStop = () => {};
  #untilStopped = new Promise((resolve) => (this.#onStop = () => resolve(undefined)));
  #onResize = () => this.#pointer?.setPageSize(Math.max(1, innerWidth), Math.max(1, innerHeight));
  /** Counts this pointer out of the page's `data-finger-mouse` (js/presence.js). */ #unannounce = () => {};

  /** @param {FingerMouseOptions} [options] */
  constructor(options = {}) {
    super();
    this.#read = readOptions(options);
    this.#o = this.#read.o;
    this.#trackerOptions = this.#read.trackerOptions;
    this.#source = new Source({ startTimeoutMs: this.#read.startTimeoutMs, untilStopped: this.#untilStopped, hooks: this.#sourceHooks() });
  }

  get state() { return this.#state; }
  get source() { return this.#source.kind(this.#o); }
  get video() { return /** @type {HTMLVideoElement} */ (this.#source.video); }
  get stream() { return this.#source.stream; }
  get width() { return this.#width; }
  get height() { return this.#height; }
  get tracker() { return this.#loop?.tracker ?? null; }
  get worker() { return Boolean(this.#loop?.worker); }
  get pointer() { return /** @type {Pointer} */ (this.#pointer); }
  get gestures() { return this.#gestures; }
  get actions() { return this.#actions; }
  get autoscroll() { return this.#scroller; }
  get clickWindow() { return /** @type {HTMLElement | null} */ (this.#driver?.windowElement ?? null); }
  get cursor() { return this.#driver?.cursor ?? null; }
  get keyboard() { return this.#driver?.keyboard?.element ?? null; }
  get paused() { return this.#userPaused; }
  get hidden() { return this.#source.hidden; }
  get fps() { return this.#stats.fps; }
  get reader() { return this.#loop?.reader ?? this.#read.reader; }
  get trackerOptions() { return { ...this.#trackerOptions }; }
  demoTruth() { return this.#source.demo?.truth() ?? null; }
  latency() { return this.#stats.latency(); }

  reacquire() {
    this.#loop?.reacquire();
    // While the camera is being reopened the state stays 'reconnecting'; the
    // search starts with the first frame of the new stream.
    if (!this.#source.retrying) this.#setState('searching');
  }

  /** @param {number} x @param {number} y */
  initAt(x, y) { this.#loop?.initAt(x, y); }

  /** @param {Box} box */
  initBox(box) { this.#loop?.initBox(box); }

  /** @param {TrackerOptions} options */
  setTrackerOptions(options) {
    const next = { ...this.#trackerOptions, ...options };
    // Checked now, so that a bad option throws here and not in the loop.
    checkTracker(next);
    this.#trackerOptions = next;
    this.#loop?.setTrackerOptions(next);
  }

  /** @param {PointerOptions} options */
  setPointerOptions(options) { this.pointer.setOptions(options); }

  /** @param {import('./controller.js').CursorStyle | null} style */
  setCursorStyle(style) {
    // Checked as the option is (a bad style throws here and changes nothing).
    const look = cursorStyleOption(style);
    this.#read.look = look;
    this.#driver?.restyle({ look });
  }

  /** @param {boolean | { volume?: number }} sound */
  setSound(sound) {
    const s = soundOption(sound);
    this.#read.sound = s;
    this.#driver?.restyle({ sound: s ? new DwellSound(s.volume) : null });
  }

  pause() {
    if (this.#stopped || this.#state === 'error') return;
    this.#userPaused = true;
    this.#leave();
    this.#syncPointer();
    if (!this.#source.retrying) this.#setState('paused');
  }

  resume() {
    if (!this.#userPaused || this.#stopped) return;
    this.#userPaused = false;
    this.#syncPointer();
    if (!this.#source.retrying && this.#state !== 'error') this.#setState((this.#loop?.trackingState ?? 'searching'));
  }

  stop() {
    if (this.#stopped) return;
    this.#stopped = true;
    this.#onStop();
    this.#teardown();
    this.#setState('stopped');
  }

  [Symbol.dispose ?? Symbol.for('Symbol.dispose')]() { this.stop(); }

  async [Symbol.asyncDispose ?? Symbol.for('Symbol.asyncDispose')]() { this.stop(); }

  /** Releases whatever is open, each part once (a start() stopped while it waited calls it again for what opened since). */
  #teardown() {
    this.#unannounce();
    this.#loop?.halt();
    this.#switchDriver?.detach();
    this.#switchDriver = null;
    removeEventListener('resize', this.#onResize);
    this.#leave();
    this.#driver?.remove();
    this.#driver = null;
    this.#keyboardPart?.keyboard.free();
    this.#keyboardPart = null;
    this.#actions?.free();
    this.#actions = null;
    this.#scroller?.free();
    this.#scroller = null;
    this.#source.close();
    this.#loop?.stop();
    // Freed, not dropped: a call on them says they were freed.
    this.#pointer?.free();
    this.#gestures?.free();
    this.#switch?.free();
    this.#switch = null;
  }

  async #open() {
    const o = this.#o;
    await init(o.wasm);
    this.#unannounce = announcePointer(document);
    try {
      // Everything is checked before the camera opens, so that a bad option
      // rejects at once and leaves nothing open.
      const parts = makeParts(o, this.#trackerOptions, this.#read.thumb);
      ({ pointer: this.#pointer, gestures: this.#gestures, actions: this.#actions, switch: this.#switch, scroller: this.#scroller } = parts);
      this.#source.reconnect = parts.reconnect;
      this.#keyboardPart = parts.keyboard;
      const { sound, look } = this.#read;
      this.#driver = new DomDriver({
        actions: parts.actions, finders: this.#read.finders, dispatch: o.dispatch, click: o.click, emit: (t, d) => this.#emit(t, d), scroller: parts.scroller,
        sound: sound ? new DwellSound(sound.volume) : null, look,
      });
      await this.#source.open(o, parts.width, parts.height);
      await this.#begin(parts.pointer, this.#driver);
    } catch (e) {
      // Whatever opened is closed again (also what opened after a stop()
      // that came while this waited).
      this.stop();
      this.#teardown();
      this.#state = 'error';
      if (e === o.signal?.reason || e instanceof FingerMouseError) throw e;
      throw cameraError(e);
    }
  }

  /** The source plays: the pointer's camera size, the frame loop, the cursor and the click window. @param {Pointer} pointer @param {DomDriver} driver */
  async #begin(pointer, driver) {
    const o = this.#o;
    const source = this.#source;
    const video = /** @type {HTMLVideoElement} */ (source.video);
    this.#width = video.videoWidth;
    this.#height = video.videoHeight;
    if (o.pointer?.mirror === undefined) pointer.setOptions({ mirror: o.mirror ?? source.userFacing });
    pointer.setCameraSize(this.#width, this.#height);
    source.readVisibility();
    this.#syncPointer();
    const loop = new FrameLoop({
      video, pointer, gestures: this.#gestures, reader: this.#read.reader, noVideoFrameCallback: o.noVideoFrameCallback,
      stream: () => source.stream,
      idle: () => this.#idle(),
      running: () => !this.#idle() && this.#state !== 'error',
      onState: (s, t0) => this.#applied(s, t0),
    });
    this.#loop = loop;
    await loop.start({
      o, thumb: this.#read.thumb, trackerOptions: this.#trackerOptions, width: this.#width, height: this.#height,
      onEvent: (type, detail) => this.#stepEvent(type, detail),
      stopped: () => this.#stopped,
      reason: () => stoppedWhileStarting(o),
    });
    ({ pointer: this.#pointer, gestures: this.#gestures } = loop);
    addEventListener('resize', this.#onResize);
    source.watchVisibility();
    driver.showCursor(o.cursor);
    if (o.clickWindow) driver.showWindow(typeof o.clickWindow === 'object' ? o.clickWindow.container : undefined);
    if (this.#keyboardPart) {
      driver.showKeyboard(new KeyboardView({ ...this.#keyboardPart, onError: (e) => this.#emit('error', { code: 'word-list', fatal: false, message: e.message }) }));
      this.#keyboardPart = null;
    }
    if (this.#switch) {
      this.#switchDriver = new SwitchDriver(this.#switch, () => this.#switchPress());
      this.#switchDriver.attach();
    }
    this.#setState('searching');
    this.#stats.restart(performance.now());
    loop.run();
  }

  /** @returns {import('./source.js').SourceHooks} what the source's news means here */
  #sourceHooks() {
    return {
      stopped: () => this.#stopped,
      failed: () => this.#state === 'error',
      fail: (err) => this.#fail(err),
      halt: () => this.#loop?.halt(),
      gone: () => {
        this.#syncPointer();
        this.#setState('reconnecting');
        this.#emit('error', { code: 'track-ended', fatal: false, message: 'The camera stopped (unplugged or taken by another program): trying to reconnect.' });
      },
      back: (detail) => {
        this.#goOnFromShown();
        this.#syncPointer();
        this.#stats.restart(performance.now());
        // The same tracker goes on (it searches the frame when the tip is
        // not where it was); a new size carries its window over.
        this.#setState(this.#userPaused ? 'paused' : (this.#loop?.trackingState ?? 'searching'));
        this.#emit('reconnected', detail);
        this.#loop?.run();
      },
      // Hidden: no frames, the pointer paused (no dwell click can fire on
      // return). Shown: the pointer resumes afresh with the newest frame.
      visibility: (hidden) => {
        if (!hidden) this.#goOnFromShown();
        this.#syncPointer();
        this.#loop?.hidden(hidden);
        if (hidden) this.#loop?.halt();
        else this.#stats.restart(performance.now());
        this.#emit('visibility', { hidden });
        if (!hidden) this.#loop?.run();
      },
      emit: (type, detail) => this.#emit(type, detail),
    };
  }

  /** What the per-frame step said (found, lost, error, searching), in the controller's terms. @param {string} type @param {any} [detail] */
  #stepEvent(type, detail) {
    if (this.#stopped || this.#source.retrying) return;
    if (type === 'searching') return this.#setState('searching');
    this.#emit(type, detail);
    if ((type === 'found' || type === 'lost') && !this.#userPaused) this.#setState(type === 'lost' ? 'lost' : 'tracking');
  }

  /**
   * A frame's state, arrived at `t0` (this thread's clock), applied: the DOM
   * work, the figures, the `frame` event (none while the frames wait).
   * @param {FrameState} s @param {number} t0
   */
  #applied(s, t0) {
    if (this.#idle()) return;
    this.#width = s.width;
    this.#height = s.height;
    const p = s.pointer;
    const tPointer = performance.now();
    this.#driver?.frame(p, s.gesture ? s.gesture.step : null, this.#userPaused, t0);
    this.#shown = { x: p.x, y: p.y };
    this.#switchDriver?.poll(t0);
    // A click just sent may have stopped this controller (a Stop button).
    if (this.#stopped) return;
    const t1 = performance.now();
    this.#stats.add(t1 - t0, s.readMs, s.trackMs, t1 - tPointer, t1);
    this.#emit('frame', frameDetail(s, this.#state, t0, t1));
  }

  /** A switch press that clicks: where the page last showed the cursor, down the dwell's path (while paused: the resume control alone). */
  #switchPress() {
    const at = this.#shown;
    if (!at || this.#idle() || this.#state === 'error') return;
    this.#driver?.switchPress(at.x, at.y, this.#userPaused);
  }

  /** Whether frames wait: stopped, the page hidden, the camera being reopened. */
  #idle() {
    return this.#stopped || this.#source.hidden || this.#source.retrying;
  }

  /** @param {FingerMouseState} state */
  #setState(state) {
    if (state === this.#state) return;
    const from = this.#state;
    this.#state = state;
    this.#emit('state', { state, from });
  }

  /** A fatal fault: the loop stops. @param {FingerMouseError} err */
  #fail(err) {
    if (this.#stopped) return;
    this.#loop?.halt();
    this.#source.giveUp();
    this.#setState('error');
    this.#emit('error', { code: err.code, fatal: true, message: err.message, error: err });
  }

  /** An event; an error's message is the host's own text for its code (`messages`), if it gave one. @param {string} type @param {any} detail */
  #emit(type, detail) {
    const text = type === 'error' ? hostText(this.#o.messages, detail) : undefined;
    this.dispatchEvent(new CustomEvent(type, { detail: text === undefined ? detail : { ...detail, message: text } }));
  }

  /** A held drag is let go where the pointer is, and the cursor leaves the page. */
  #leave() {
    this.#driver?.leave(() => this.pointer.state);
  }

  /** The pointer paused while something holds it (#userPaused), else resumed: afresh, so no jump and no dwell carries over. */
  #syncPointer() {
    const p = this.#pointer;
    if (!p) return;
    const hold = (this.#userPaused && !this.#read.finders.resume) || this.#source.hidden || this.#source.retrying;
    if (hold && !p.paused) p.pause();
    else if (!hold && p.paused) p.resume();
  }

  /** After a gap the cursor goes on from where the page last showed it (the Worker may have moved on a frame the page dropped). */
  #goOnFromShown() {
    if (this.#loop?.worker && this.#shown) this.pointer.recenter(this.#shown.x, this.#shown.y);
  }
}
