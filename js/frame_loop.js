// FingerMouse's frame loop (browsers only; private to the package): where
// each frame is read, tracked and turned into a pointer state, and when the
// next frame is asked for. The per-frame work (js/frame_step.js) runs in a
// Worker (js/worker_loop.js, fed by js/frame_source.js) where the `worker`
// option and the browser let it, else here, scheduled by
// requestVideoFrameCallback (requestAnimationFrame and currentTime where it
// is missing). Either way each frame's state goes to `onState` on this
// thread, where the DOM work is done (js/dom_driver.js).

import { FrameReader } from './capture.js';
import { FrameStep } from './frame_step.js';
import { workerFrames } from './frame_source.js';
import { WorkerLoop } from './worker_loop.js';
import { FingerMouseError } from './errors.js';

/** @import { Gestures, Pointer, TrackerOptions } from './index.js' */
/** @import { Options, Thumb } from './options.js' */
/** @import { FrameState } from './frame_step.js' */

/** How many frames the latency figures keep. */
const SAMPLES = 600;

/**
 * @param {number[]} sorted
 * @param {number} q
 */
const quantile = (sorted, q) => (sorted.length ? sorted[Math.min(sorted.length - 1, Math.floor(q * sorted.length))] : NaN);

/** The figures of the last SAMPLES frames (latency and its parts) and the frame rate. */
export class FrameStats {
  #total = new Float64Array(SAMPLES);
  #track = new Float64Array(SAMPLES);
  #read = new Float64Array(SAMPLES);
  #drive = new Float64Array(SAMPLES);
  #count = 0;
  #fpsFrames = 0;
  #fpsSince = 0;
  /** Frames per second, measured over the last second. */
  fps = 0;

  /**
   * Counting the frame rate afresh from `now` (a start, a gap).
   * @param {number} now
   */
  restart(now) {
    this.#fpsFrames = 0;
    this.#fpsSince = now;
  }

  /**
   * A frame applied at `t1`: its latency, its reading, tracking and DOM times (ms).
   * @param {number} total
   * @param {number} read
   * @param {number} track
   * @param {number} drive
   * @param {number} t1
   */
  add(total, read, track, drive, t1) {
    const i = this.#count++ % SAMPLES;
    this.#read[i] = read;
    this.#drive[i] = drive;
    this.#total[i] = total;
    this.#track[i] = track;
    this.#fpsFrames++;
    if (t1 - this.#fpsSince >= 1000) {
      this.fps = (this.#fpsFrames * 1000) / (t1 - this.#fpsSince);
      this.#fpsFrames = 0;
      this.#fpsSince = t1;
    }
  }

  /** The median and p95 latency and the parts' medians (FingerMouse.latency()). */
  latency() {
    const n = Math.min(this.#count, SAMPLES);
    /** @param {Float64Array} b */
    const sorted = (b) => Array.from(b.subarray(0, n)).sort((x, y) => x - y);
    const a = sorted(this.#total);
    const t = sorted(this.#track);
    return {
      count: n,
      median: quantile(a, 0.5),
      p95: quantile(a, 0.95),
      trackMedian: quantile(t, 0.5),
      trackP95: quantile(t, 0.95),
      readMedian: quantile(sorted(this.#read), 0.5),
      driveMedian: quantile(sorted(this.#drive), 0.5),
    };
  }
}

/**
 * The loop of one FingerMouse. `onEvent(type, detail)` hears FrameStep's
 * events, `onState(state, t0)` each frame's state (t0: its arrival, this
 * thread's clock); `idle()` says the frames wait (stopped, hidden, the
 * camera being reopened), `running()` that the loop may ask for frames.
 */
export class FrameLoop {
  /** @type {FrameStep | null} */
  #step = null;
  /** @type {WorkerLoop | null} */
  #worker = null;
  /** @type {FrameReader | null} */
  #capture = null;
  /** @type {'videoframe' | 'canvas'} */
  #reader;
  #video;
  #stream;
  #noCallback;
  #idle;
  #running;
  #onState;
  #callback = 0;
  #raf = 0;
  #lastMediaTime = -1;
  #frames = 0;
  #inFrame = false;
  /** The pointer the states come from: the page's, or in a Worker its view of the Worker's. */
  pointer;
  /** The gestures beside it (null: one marker), or their view. */
  gestures;

  /**
   * @param {object} p
   * @param {HTMLVideoElement} p.video
   * @param {() => MediaStream | null} p.stream  the stream playing now (a reopened camera's is another)
   * @param {Pointer} p.pointer
   * @param {Gestures | null} p.gestures
   * @param {'videoframe' | 'canvas'} p.reader
   * @param {boolean} [p.noVideoFrameCallback]
   * @param {() => boolean} p.idle
   * @param {() => boolean} p.running
   * @param {(state: FrameState, t0: number) => void} p.onState
   */
  constructor({ video, stream, pointer, gestures, reader, noVideoFrameCallback, idle, running, onState }) {
    this.#video = video;
    this.#stream = stream;
    this.pointer = pointer;
    this.gestures = gestures;
    this.#reader = reader;
    this.#noCallback = Boolean(noVideoFrameCallback);
    this.#idle = idle;
    this.#running = running;
    this.#onState = onState;
  }

  /**
   * Starts the per-frame work: in a Worker (`worker` true, or 'auto' where
   * supported: a Worker that fails to start then leaves it here), or here.
   * Throws when stopped meanwhile (`stopped()`, with `reason()`) or when a
   * Worker was required and did not start.
   * @param {object} p
   * @param {Options} p.o
   * @param {Thumb | null} p.thumb
   * @param {TrackerOptions} p.trackerOptions
   * @param {number} p.width
   * @param {number} p.height
   * @param {(type: string, detail?: any) => void} p.onEvent
   * @param {() => boolean} p.stopped
   * @param {() => unknown} p.reason
   */
  async start({ o, thumb, trackerOptions, width, height, onEvent, stopped, reason }) {
    if (o.worker !== false && workerFrames()) {
      try {
        const loop = await WorkerLoop.start({
          wasm: o.wasm,
          pointer: this.pointer,
          thumb,
          gestures: this.gestures,
          trackerOptions,
          init: o.init ?? 'auto',
          marker: o.marker ?? 'red',
          reader: this.#reader,
          onEvent,
          onState: (s, time) => this.#onState(s, time),
        });
        if (stopped()) {
          loop.stop();
          throw reason();
        }
        this.#worker = loop;
        this.pointer = loop.pointer;
        if (loop.gestures) this.gestures = loop.gestures;
        return;
      } catch (e) {
        if (stopped()) throw e;
        if (o.worker === true) throw new FingerMouseError('unsupported', `worker: true, but ${/** @type {Error} */ (e).message}.`, e);
      }
    }
    const canvas = o.canvas ?? document.createElement('canvas');
    const ctx = /** @type {CanvasRenderingContext2D} */ (canvas.getContext('2d', { willReadFrequently: true, alpha: false }));
    this.#capture = new FrameReader(ctx, this.#reader);
    this.#step = new FrameStep(this.pointer, trackerOptions, o.init ?? 'auto', onEvent, { thumb, gestures: this.gestures, marker: o.marker ?? 'red' });
    this.#step.resize(width, height);
  }

  /** Whether frames are tracked in a Worker. */
  get worker() {
    return this.#worker !== null;
  }

  /** The tracker (null while searching): the step's own, or the view of the Worker's. */
  get tracker() {
    return this.#step?.tracker ?? this.#worker?.tracker ?? null;
  }

  /** How frames are read: 'videoframe' (VideoFrame.copyTo) or 'canvas'. */
  get reader() {
    return this.#worker?.reader ?? this.#capture?.kind ?? this.#reader;
  }

  /** The per-frame work's owner: the FrameStep here, or the WorkerLoop. */
  get #core() {
    return this.#step ?? this.#worker;
  }

  /** 'searching', 'tracking' or 'lost' (searching before the work starts). @returns {'searching' | 'tracking' | 'lost'} */
  get trackingState() {
    return this.#core?.trackingState ?? 'searching';
  }

  reacquire() {
    this.#core?.reacquire();
  }

  /**
   * @param {number} x
   * @param {number} y
   */
  initAt(x, y) {
    this.#core?.initAt(x, y);
  }

  /** @param {import('./index.js').Box} box */
  initBox(box) {
    this.#core?.initBox(box);
  }

  /** @param {TrackerOptions} options */
  setTrackerOptions(options) {
    this.#core?.setTrackerOptions(options);
  }

  /**
   * The page was hidden or shown (the Worker drops frames while hidden).
   * @param {boolean} hidden
   */
  hidden(hidden) {
    this.#worker?.hidden(hidden);
  }

  /**
   * Asks for the next frame, unless one is asked for or being
   * handled, or the loop may not run (stopped, failed, page hidden, camera
   * being reopened). requestVideoFrameCallback calls back once, for the
   * newest frame: frames presented while the loop was halted are never
   * handled. A Worker fed by a MediaStreamTrackProcessor needs none of
   * this: its frames go to it by themselves until halt().
   */
  run() {
    if (!this.#running()) return;
    if (this.#worker?.attach(this.#stream())) return;
    if (this.#callback || this.#raf || this.#inFrame) return;
    const v = this.#video;
    /**
     * @param {number} presented
     * @param {number} mediaTime
     * @param {number} arrived
     */
    const handle = (presented, mediaTime, arrived) => {
      this.#inFrame = true;
      this.#frame(presented, mediaTime, arrived).finally(() => {
        this.#inFrame = false;
        this.run();
      });
    };
    if (typeof v.requestVideoFrameCallback === 'function' && !this.#noCallback) {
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
          this.run();
        }
      });
    }
  }

  /** Stops asking for frames (and a Worker's reading of them). */
  halt() {
    if (this.#callback) this.#video.cancelVideoFrameCallback?.(this.#callback);
    if (this.#raf) cancelAnimationFrame(this.#raf);
    this.#callback = this.#raf = 0;
    this.#worker?.detach();
  }

  /**
   * The video's current frame, which arrived at `t0`: to the Worker, or read and tracked here.
   * @param {number} presentedFrames
   * @param {number} mediaTime
   * @param {number} t0
   */
  async #frame(presentedFrames, mediaTime, t0) {
    const v = this.#video;
    const [w, h] = [v.videoWidth, v.videoHeight];
    if (!w || !h) return;
    if (this.#worker) {
      await this.#worker.frame(v, t0, presentedFrames, mediaTime);
      return;
    }
    const step = /** @type {FrameStep} */ (this.#step);
    const capture = /** @type {FrameReader} */ (this.#capture);
    /** @type {import('./frame_step.js').Read} */
    const read = (dest, region, tracker) => capture.read(v, dest, w, h, region, tracker);
    const s = await step.step(w, h, read, t0, this.#idle);
    if (s) this.#onState({ ...s, presentedFrames, mediaTime }, t0);
  }

  /** Ends the Worker, or frees the step's finder and tracker. */
  stop() {
    this.halt();
    this.#worker?.stop();
    this.#step?.free();
    this.#step = null;
  }
}

/**
 * The `frame` event's detail of a frame's state `s`, which arrived at `t0`
 * and was applied at `t1`, in the controller's state `state`.
 * @param {FrameState} s
 * @param {string} state
 * @param {number} t0
 * @param {number} t1
 */
export function frameDetail(s, state, t0, t1) {
  const p = s.pointer;
  const g = s.gesture;
  return {
    tip: s.tip,
    pointer: { x: p.x, y: p.y, status: p.status, dwellProgress: p.dwellProgress, click: p.click },
    gesture: g ? { phase: g.phase, frozen: g.frozen, button: g.button, ratio: g.ratio, thumb: g.thumb } : null,
    state,
    confidence: s.confidence,
    nEff: s.nEff,
    presentedFrames: s.presentedFrames,
    mediaTime: s.mediaTime,
    trackMs: s.trackMs,
    latencyMs: t1 - t0,
    width: s.width,
    height: s.height,
    time: t0,
    calibration: s.calibration ?? null,
  };
}
