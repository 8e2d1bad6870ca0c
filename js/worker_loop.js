// The page's side of FingerMouse's Worker (js/worker.js; browsers only,
// private to the package). The Worker reads, tracks and updates the Rust
// Pointer; this side feeds it frames (js/frame_source.js), forwards the
// controller's calls, and hands each frame's state to the controller, which
// does the DOM work. While the Worker runs, `fm.tracker`, `fm.pointer` and
// `fm.gestures` are views of the Worker's (js/mirror.js): the values of the
// last frame, and the settings kept in a Pointer (and Gestures) of the
// page's own (so that a bad option still throws where it is set, and
// `options` and `paused` are exact at once).

import { postableWasm, trackFrames } from './frame_source.js';
import { GesturesView, HandTrackerView, PointerView, TrackerView } from './mirror.js';

/** @import { Gestures, Pointer, TrackerOptions } from './index.js' */
/** @import { Snapshot } from './mirror.js' */
/** @import { FrameState } from './frame_step.js' */
/** @import { Options, Thumb } from './options.js' */

/**
 * What the frames of a track are while the page reads them: the processor's
 * stream, the clone's stop, and the frame waiting for the Worker.
 * @typedef {{ readable: ReadableStream<VideoFrame>, stop: () => void, detached?: boolean, busy?: boolean, waiting?: { frame: VideoFrame, t0: number, presented: number, close: () => void } | null }} Frames
 */

/**
 * Starts the package's Worker: the one place that names the file, in the
 * form bundlers understand (Vite bundles it as a worker of its own).
 * scripts/single.mjs replaces the expression with null: the one-file page,
 * opened from file://, tracks on the main thread.
 */
function spawn() {
  return new Worker(new URL('./worker.js', import.meta.url), { type: 'module' });
}

/** How long the Worker may take to load its wasm before it counts as failed. */
const READY_MS = 15000;
/**
 * How long a stopping Worker may take to close the frames it holds before it
 * is terminated anyway (it says 'stopped' once it has: a frame being read
 * closes when its read ends, a few ms).
 */
const STOP_MS = 2000;

/**
 * A running Worker. `onEvent(name, detail)` hears FrameStep's events,
 * `onState(state, time)` each frame's state, `time` being the frame's
 * arrival on the page's clock.
 */
export class WorkerLoop {
  #w;
  #offset;
  #onEvent;
  #onState;
  /** The tracker's view and its last frame's values (null while searching). @type {{ values: Snapshot & { id: number, kind: string }, view: import('./mirror.js').TrackerView | import('./mirror.js').HandTrackerView } | null} */
  #tracker = null;
  /** @type {'searching' | 'tracking' | 'lost'} */
  #trackingState = 'searching';
  #reader;
  /** @type {Frames | null} */
  #frames = null;
  /** @type {(() => void)[]} */
  #replies = [];
  #stopped = false;
  /** Frames read from the processor so far (the frame events' presentedFrames). */
  #presented = 0;
  #particles = false;
  /** The `call` messages sent (the Worker echoes how many it had applied with each state). */
  #calls = 0;
  /** The last frame's pointer and gesture values, which the views read. @type {Snapshot | null} */
  #pointerValues = null;
  /** @type {Snapshot | null} */
  #gestureValues = null;
  /** The camera size the page's own pointer was last told. */
  #size = { width: 0, height: 0 };
  #ownPointer;
  /** The PointerView over the page's `pointer`. @type {Pointer} */
  pointer;
  /** The GesturesView over the page's `gestures` (null: one marker). @type {Gestures | null} */
  gestures;

  /**
   * Starts the Worker and loads its wasm: `pointer` is the page's Pointer
   * (its options and pause are the Worker's first), `trackerOptions`,
   * `init` ('auto' | 'manual') and `reader` ('videoframe' | 'canvas') as the
   * controller has them. Rejects with an Error saying why when the Worker
   * cannot start (refused, not found, its wasm not loaded).
   * @param {object} p
   * @param {Options['wasm']} p.wasm
   * @param {Pointer} p.pointer
   * @param {Thumb | null} [p.thumb]
   * @param {Gestures | null} [p.gestures]
   * @param {TrackerOptions} p.trackerOptions
   * @param {'auto' | 'manual'} p.init
   * @param {any} p.marker  the index marker's colour
   * @param {'videoframe' | 'canvas'} p.reader
   * @param {(type: string, detail?: any) => void} p.onEvent
   * @param {(state: FrameState, t0: number) => void} p.onState
   */
  static async start({ wasm, pointer, thumb = null, gestures = null, trackerOptions, init, marker, reader, onEvent, onState }) {
    const w = spawn();
    if (!w) throw new Error('this build of the page runs no Worker');
    try {
      const ready = await new Promise((resolve, reject) => {
        const timer = setTimeout(() => reject(new Error(`the Worker did not start within ${READY_MS / 1000} s`)), READY_MS);
        w.onmessage = ({ data }) => {
          clearTimeout(timer);
          if (data.type === 'ready') resolve(data);
          else reject(new Error(`the Worker could not load the wasm module: ${data.message}`));
        };
        w.onerror = (e) => {
          clearTimeout(timer);
          e.preventDefault?.();
          reject(new Error(`the Worker could not be started${e.message ? `: ${e.message}` : ' (refused or not found)'}`));
        };
        w.postMessage({
          type: 'init',
          wasm: postableWasm(wasm),
          pointer: pointer.options,
          paused: pointer.paused,
          tracker: trackerOptions,
          init,
          marker,
          reader,
          thumb,
          gestures: gestures ? gestures.options : null,
          timeOrigin: performance.timeOrigin,
        });
      });
      return new WorkerLoop(w, ready.timeOrigin, pointer, gestures, reader, onEvent, onState);
    } catch (e) {
      w.terminate();
      throw e;
    }
  }

  constructor(w, workerOrigin, pointer, gestures, reader, onEvent, onState) {
    this.#w = w;
    this.#offset = workerOrigin - performance.timeOrigin;
    this.#reader = reader;
    this.#onEvent = onEvent;
    this.#onState = onState;
    this.#ownPointer = pointer;
    this.pointer = new PointerView(() => this.#pointerValues, pointer, (method, args) => this.call('pointer', method, args));
    this.gestures = gestures ? new GesturesView(() => this.#gestureValues, gestures, (method, args) => this.call('gestures', method, args)) : null;
    w.onmessage = ({ data }) => this.#message(data);
    w.onerror = (e) => {
      e.preventDefault?.();
      this.#onEvent('error', { code: 'tracker', fatal: false, message: `The Worker failed: ${e.message}.` });
    };
  }

  #message(m) {
    if (m.type === 'event') {
      this.#onEvent(m.name, m.detail);
      return;
    }
    if (m.type !== 'frame') return;
    const s = m.state;
    if (s) this.#frame(s);
    this.#replies.shift()?.();
  }

  /** @param {FrameState & { calls: number, reader: 'videoframe' | 'canvas', t0: number }} s */
  #frame(s) {
    // Made before the Worker had applied every call sent so far (a
    // recenter, a pause): a newer state follows; this one would undo the call.
    if (s.calls < this.#calls) return;
    this.#reader = s.reader;
    this.#trackingState = s.trackingState;
    const t = s.tracker;
    if (!t) this.#tracker = null;
    else if (this.#tracker && this.#tracker.values.id === t.id) this.#tracker.values = t;
    else this.#tracker = this.#view(t);
    this.#pointerValues = { state: s.pointer, x: s.pointer.x, y: s.pointer.y };
    if (s.gesture) this.#gestureValues = s.gesture;
    // The Worker's pointer was told of a new camera size; the page's own is told here.
    if (this.#size.width !== s.width || this.#size.height !== s.height) {
      this.#size = { width: s.width, height: s.height };
      this.#ownPointer.setCameraSize(s.width, s.height);
    }
    this.#onState(s, s.t0 + this.#offset);
  }

  /**
   * A view of the Worker's new tracker, whose last frame's values are `values`.
   * @param {Snapshot & { id: number, kind: string }} values
   */
  #view(values) {
    const last = () => entry.values;
    const view = values.kind === 'hand' ? new HandTrackerView(last) : new TrackerView(last, null, () => this.#askParticles());
    const entry = { values, view };
    return entry;
  }

  #askParticles() {
    if (this.#particles) return;
    this.#particles = true;
    this.#w.postMessage({ type: 'particles' });
  }

  #step(method, ...args) {
    this.#w.postMessage({ type: 'step', method, args });
  }

  /** `method(...args)` on the Worker's FrameStep's `object` (its 'pointer', or another Rust object stepped beside it). */
  call(object, method, args) {
    this.#calls++;
    this.#w.postMessage({ type: 'call', object, method, args });
  }

  /** The tracker's view (null while searching). */
  get tracker() {
    return this.#tracker?.view ?? null;
  }

  /** 'searching', 'tracking' or 'lost', as of the last frame (or call). */
  get trackingState() {
    return this.#trackingState;
  }

  /** How the Worker reads frames: 'videoframe' or 'canvas'. */
  get reader() {
    return this.#reader;
  }

  reacquire() {
    this.#tracker = null;
    this.#trackingState = 'searching';
    this.#step('reacquire');
  }

  initAt(x, y) {
    this.#step('initAt', x, y);
  }

  initBox(box) {
    this.#step('initBox', { ...box });
  }

  setTrackerOptions(options) {
    this.#step('setTrackerOptions', options);
  }

  /**
   * Frames of `stream` go to the Worker by themselves from now on (a
   * MediaStreamTrackProcessor read here, each frame transferred to the
   * Worker as soon as it has handled the one before, so that the newest
   * frame is the one tracked): true; false when the caller must send them
   * with frame() (no processor, no stream).
   *
   * The processor's stream is read here rather than transferred to the
   * Worker: a transferred stream drops frames in flight unclosed now and
   * then (Chromium 148 warns "A VideoFrame was garbage collected without
   * being closed", measured by the host test's start/stop loop: every run
   * with a transferred stream, none with this), while every frame read
   * here is closed by the Worker, or here when it is not sent. Reading costs
   * the page a promise and a postMessage per frame.
   */
  attach(stream) {
    if (this.#frames) return true;
    const frames = trackFrames(stream);
    if (!frames) return false;
    this.#frames = frames;
    this.#pump(frames);
    return true;
  }

  /**
   * Reads `frames` to their end, always with a read pending (so that the
   * processor never drops a frame it made, and no frame is left in the
   * stream's queue when the track ends: either would be collected
   * unclosed). Each frame goes to the Worker when it is idle; one that
   * arrives while it is busy waits, replaced (and closed) by a newer one,
   * so that the newest frame is the one tracked; the rest are closed here.
   */
  async #pump(frames) {
    const reader = frames.readable.getReader();
    for (;;) {
      const { value: frame, done } = await reader.read().catch(() => ({ done: true }));
      if (done) break;
      if (frames.detached || this.#stopped) {
        frame.close();
        continue;
      }
      frames.waiting?.close();
      frames.waiting = { frame, t0: performance.now(), presented: ++this.#presented, close: () => frame.close() };
      if (!frames.busy) this.#sendWaiting(frames);
    }
    frames.waiting?.close();
    frames.waiting = null;
  }

  /** The frame waiting in `frames` to the Worker, then the next that came meanwhile. */
  async #sendWaiting(frames) {
    frames.busy = true;
    while (frames.waiting && !frames.detached && !this.#stopped) {
      const { frame, t0, presented } = frames.waiting;
      frames.waiting = null;
      await this.#send(frame, t0, presented, frame.timestamp / 1e6);
    }
    frames.busy = false;
  }

  /** The page stops sending the stream's frames: their track (a clone) is ended, which ends the stream. */
  detach() {
    const frames = this.#frames;
    if (!frames) return;
    this.#frames = null;
    frames.detached = true;
    frames.waiting?.close();
    frames.waiting = null;
    frames.stop();
  }

  /** The page was hidden or shown: frames are dropped unread while it is hidden. */
  hidden(hidden) {
    this.#w.postMessage({ type: 'hidden', hidden });
  }

  /**
   * The <video>'s current frame, arrived at `t0` (page clock), to the
   * Worker; resolves once the Worker has handled it.
   */
  frame(video, t0, presentedFrames, mediaTime) {
    if (this.#stopped) return Promise.resolve();
    let frame;
    try {
      frame = new VideoFrame(video);
    } catch {
      // No frame to make yet (the video has no data).
      return Promise.resolve();
    }
    return this.#send(frame, t0, presentedFrames, mediaTime);
  }

  /** `frame` (a VideoFrame, arrived at `t0`) transferred to the Worker, which closes it; resolves once it has handled it. */
  #send(frame, t0, presentedFrames, mediaTime) {
    const done = new Promise((resolve) => this.#replies.push(() => resolve(undefined)));
    this.#w.postMessage({ type: 'frame', frame, t0, presentedFrames, mediaTime }, [frame]);
    return done;
  }

  /**
   * Ends the Worker (its wasm objects go with it) and the clone of the
   * track. The Worker first closes every VideoFrame it holds (one being
   * read, one posted meanwhile) and then itself; it is terminated only if it
   * has not within STOP_MS. Frames the page still sends are closed here.
   */
  stop() {
    if (this.#stopped) return;
    this.#stopped = true;
    this.detach();
    const w = this.#w;
    const timer = setTimeout(() => w.terminate(), STOP_MS);
    w.onmessage = ({ data }) => {
      if (data.type !== 'stopped') return;
      clearTimeout(timer);
      w.terminate();
    };
    w.postMessage({ type: 'stop' });
    for (const r of this.#replies.splice(0)) r();
  }
}
