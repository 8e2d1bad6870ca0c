// Where FingerMouse's frames come from (browsers only; private to the
// package): a camera (getUserMedia), a given MediaStream or <video>, or the
// demo (js/demo_source.js), played in one <video>; the wait for its first
// picture (`startTimeoutMs`, or until stopped); a camera whose track ended
// asked for again on the Rust Reconnect's schedule; and whether the page is
// hidden. What the controller does about each (the loop, the pointer, the
// state and the events) it is told through `hooks`.

import { DemoSource } from './demo_source.js';
import { FingerMouseError, cameraError } from './errors.js';

/** @import { Reconnect } from './extras.js' */
/** @import { Options } from './options.js' */

const TRACK_ENDED = 'The camera stopped (unplugged or taken by another program).';

/**
 * What the source tells its controller.
 * @typedef {object} SourceHooks
 * @property {() => boolean} stopped  whether the controller was stopped
 * @property {() => boolean} failed  whether it stopped with an error
 * @property {(err: FingerMouseError) => void} fail  a fatal fault
 * @property {() => void} halt  the frames stop (the camera's track ended, or the page was hidden)
 * @property {() => void} gone  the camera is being reopened (after halt())
 * @property {(detail: { attempt: number, attempts: number }) => void} back  the camera is back
 * @property {(hidden: boolean) => void} visibility  the page was hidden or shown
 * @property {(type: string, detail: any) => void} emit  an event ('reconnecting')
 */

/** The error start() rejects with when it was stopped (or aborted) while it waited. */
export function stoppedWhileStarting(/** @type {Options} */ o) {
  return o.signal?.reason ?? new FingerMouseError('camera-busy', 'Stopped while starting.');
}

export class Source {
  /** @type {HTMLVideoElement | null} */
  video = null;
  /** @type {MediaStream | null} */
  stream = null;
  /** @type {DemoSource | null} */
  demo = null;
  /** Whether the camera is being reopened. */
  retrying = false;
  /** Whether the page is hidden. */
  hidden = false;
  #ownVideo = false;
  #ownStream = false;
  /** The constraints of the camera opened here, for reopening it (null: not a camera of ours). */
  /** @type {MediaStreamConstraints | null} */
  #constraints = null;
  /** The reconnection schedule (null: a camera whose track ends is a fatal fault). */
  /** @type {Reconnect | null} */
  reconnect = null;
  #retryTimer = 0;
  #startTimeoutMs;
  #untilStopped;
  #hooks;
  #onEnded = () => this.#trackEnded();
  #onVisibility = () => this.#visibility();

  /**
   * @param {object} p
   * @param {number} p.startTimeoutMs
   * @param {Promise<void>} p.untilStopped  resolves when the controller stops
   * @param {SourceHooks} p.hooks
   */
  constructor({ startTimeoutMs, untilStopped, hooks }) {
    this.#startTimeoutMs = startTimeoutMs;
    this.#untilStopped = untilStopped;
    this.#hooks = hooks;
  }

  /** Where the frames come from: 'demo', or the `source` option ('camera' by default). */
  kind(/** @type {Options} */ o) {
    return this.demo ? 'demo' : o.source ?? 'camera';
  }

  /**
   * Opens the source the options name at `width × height` (the demo, a
   * stream, a <video> that plays, or the camera) and waits for its first
   * picture. Throws a FingerMouseError (or the abort's reason), leaving
   * what opened to close().
   * @param {Options} o
   * @param {number} width
   * @param {number} height
   */
  async open(o, width, height) {
    const given = o.video instanceof HTMLVideoElement ? o.video : null;
    this.video = given;
    if (o.demo || o.source === 'demo') {
      const d = typeof o.demo === 'object' ? o.demo : {};
      this.demo = await DemoSource.open(d.scene ?? '518', d.width ?? width, d.height ?? height, d.seed ?? 1, d.stamp ?? false);
      this.stream = this.demo.stream;
      this.#ownStream = true;
    } else if (o.video instanceof MediaStream || o.stream instanceof MediaStream) {
      this.stream = o.stream ?? /** @type {MediaStream} */ (o.video);
    } else if (given && !o.camera && (given.srcObject || given.src)) {
      this.stream = given.srcObject instanceof MediaStream ? given.srcObject : null;
    } else {
      if (!navigator.mediaDevices?.getUserMedia) throw cameraError(new TypeError('no mediaDevices'));
      const cam = o.camera ?? {};
      /** @type {MediaTrackConstraints} */
      const video = { width: { ideal: cam.width ?? width }, height: { ideal: cam.height ?? height } };
      if (cam.deviceId) video.deviceId = { exact: cam.deviceId };
      else video.facingMode = cam.facingMode ?? 'user';
      const constraints = { video, audio: false };
      try {
        this.stream = await navigator.mediaDevices.getUserMedia(constraints);
      } catch (e) {
        throw cameraError(e);
      }
      this.#ownStream = true;
      this.#constraints = constraints;
    }
    if (this.#hooks.stopped()) throw stoppedWhileStarting(o);
    if (!this.video) {
      this.video = document.createElement('video');
      this.#ownVideo = true;
    }
    const v = this.video;
    v.muted = true;
    v.playsInline = true;
    v.setAttribute('playsinline', '');
    if (this.stream) v.srcObject = this.stream;
    for (const t of this.stream?.getVideoTracks() ?? []) t.addEventListener('ended', this.#onEnded);
    await this.#playing();
    if (this.#hooks.stopped()) throw stoppedWhileStarting(o);
  }

  /** Whether the camera faces the user (mirror by default then). */
  get userFacing() {
    if (this.demo) return false;
    const s = this.stream?.getVideoTracks()[0]?.getSettings?.() ?? {};
    return s.facingMode ? s.facingMode === 'user' : true;
  }

  /** Reads whether the page is hidden. */
  readVisibility() {
    this.hidden = document.visibilityState === 'hidden';
  }

  /** From now on a hidden or shown page is told (hooks.visibility). */
  watchVisibility() {
    document.addEventListener('visibilitychange', this.#onVisibility);
  }

  /**
   * Plays the video and waits for its first picture (its size known), for
   * at most `startTimeoutMs`: a source that never delivers a frame rejects
   * ('camera-busy'), and a stop ends the wait at once (the caller then
   * sees hooks.stopped()).
   */
  async #playing() {
    const v = /** @type {HTMLVideoElement} */ (this.video);
    let timer = 0;
    /** @type {() => void} */
    let onData = () => {};
    const shown = new Promise((resolve) => {
      onData = () => v.videoWidth > 0 && resolve(undefined);
      v.addEventListener('loadedmetadata', onData);
      v.addEventListener('resize', onData);
      onData();
    });
    const ms = this.#startTimeoutMs;
    const late = new Promise((_, reject) => {
      timer = setTimeout(() => {
        const source = this.demo ? 'The demo' : this.#ownStream ? 'The camera' : 'The video source';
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

  /** Lets go of the stream: listeners off, our own tracks stopped. */
  #release() {
    for (const t of this.stream?.getVideoTracks() ?? []) t.removeEventListener('ended', this.#onEnded);
    if (this.#ownStream) for (const t of this.stream?.getTracks() ?? []) t.stop();
  }

  /**
   * Releases whatever is open: a try scheduled, the camera's tracks, the
   * demo, the video made here (a given one is emptied of our stream). Each
   * part is let go once, so it may be called again for what opened since.
   */
  close() {
    this.#cancelRetry();
    this.reconnect?.free();
    this.reconnect = null;
    document.removeEventListener('visibilitychange', this.#onVisibility);
    this.#release();
    this.demo?.stop();
    this.demo = null;
    if (this.#ownVideo) this.video?.remove();
    else if (this.video && this.#ownStream) this.video.srcObject = null;
  }

  /** No more tries (a fatal fault). */
  giveUp() {
    this.#cancelRetry();
    this.retrying = false;
  }

  // ---- camera faults: the track ended, the page hidden ----

  /**
   * The camera's track ended (unplugged, taken by another program). A camera
   * opened here is asked for again with the same constraints, on the
   * schedule of the Rust Reconnect (`reconnect` option); the last failed
   * try (or a stream that was given) ends in a fatal 'track-ended' error.
   */
  #trackEnded() {
    const h = this.#hooks;
    if (h.stopped() || this.retrying || h.failed()) return;
    const first = this.#constraints && this.reconnect ? this.reconnect.start() : undefined;
    if (first === undefined) {
      h.fail(new FingerMouseError('track-ended', TRACK_ENDED));
      return;
    }
    this.retrying = true;
    h.halt();
    this.#release();
    this.stream = null;
    if (this.video) this.video.srcObject = null;
    h.gone();
    this.#schedule(first);
  }

  /**
   * @param {number} delayMs
   * @param {string} [code]
   */
  #schedule(delayMs, code) {
    const r = /** @type {Reconnect} */ (this.reconnect);
    this.#hooks.emit('reconnecting', { attempt: r.attempt, attempts: r.attempts, delayMs, at: performance.now() + delayMs, ...(code ? { code } : {}) });
    this.#retryTimer = setTimeout(() => {
      this.#retryTimer = 0;
      this.#reopen();
    }, delayMs);
  }

  #cancelRetry() {
    if (this.#retryTimer) clearTimeout(this.#retryTimer);
    this.#retryTimer = 0;
  }

  /**
   * A failed try: the next one scheduled, or the fatal end.
   * @param {string} code
   * @param {unknown} cause
   */
  #failedTry(code, cause) {
    const next = /** @type {Reconnect} */ (this.reconnect).failed(code);
    if (next === undefined) this.#hooks.fail(new FingerMouseError('track-ended', TRACK_ENDED, cause));
    else this.#schedule(next, code);
  }

  /** One try: getUserMedia with the constraints of the first opening. */
  async #reopen() {
    const h = this.#hooks;
    if (h.stopped() || !this.retrying) return;
    let stream;
    try {
      stream = await navigator.mediaDevices.getUserMedia(/** @type {MediaStreamConstraints} */ (this.#constraints));
    } catch (e) {
      if (h.stopped() || !this.retrying) return;
      this.#failedTry(cameraError(e).code, e);
      return;
    }
    if (h.stopped() || !this.retrying) {
      for (const t of stream.getTracks()) t.stop();
      return;
    }
    // The new stream is ours from here: close() releases it.
    const v = /** @type {HTMLVideoElement} */ (this.video);
    this.stream = stream;
    this.#ownStream = true;
    for (const t of stream.getVideoTracks()) t.addEventListener('ended', this.#onEnded);
    v.srcObject = stream;
    try {
      await this.#playing();
    } catch (e) {
      // A camera that opened but gives no picture: a failed try.
      if (h.stopped() || this.stream !== stream) return;
      this.#release();
      this.stream = null;
      v.srcObject = null;
      this.#failedTry(/** @type {FingerMouseError} */ (e).code, e);
      return;
    }
    if (h.stopped() || this.stream !== stream) return;
    const r = /** @type {Reconnect} */ (this.reconnect);
    const detail = { attempt: r.attempt, attempts: r.attempts };
    r.succeeded();
    this.retrying = false;
    h.back(detail);
  }

  /**
   * The page was hidden or shown: the controller halts the frames and
   * pauses the pointer while it is hidden (no frame of the gap is handled).
   */
  #visibility() {
    const hidden = document.visibilityState === 'hidden';
    if (this.#hooks.stopped() || hidden === this.hidden) return;
    this.hidden = hidden;
    this.#hooks.visibility(hidden);
  }
}

/** The cameras the browser knows (labels appear once permission is given). */
export async function listCameras() {
  if (!navigator.mediaDevices?.enumerateDevices) return [];
  const all = await navigator.mediaDevices.enumerateDevices();
  return all.filter((d) => d.kind === 'videoinput').map((d, i) => ({ deviceId: d.deviceId, label: d.label || `Camera ${i + 1}` }));
}
