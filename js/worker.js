// FingerMouse's Worker (`worker: true`, or 'auto' where supported): its own
// wasm instance, and per camera frame the region read into the tracker's
// frame buffer, the finder or the tracker, and the Rust Pointer
// (js/frame_step.js). The page's main thread (js/worker_loop.js) keeps only
// the DOM work. Private to the package; started as
// `new Worker(new URL('./worker.js', import.meta.url), { type: 'module' })`.
//
// The messages (all small plain objects; VideoFrames are transferred, and
// every frame is closed here):
//
//   page → worker  init {wasm, pointer, paused, tracker, init, marker, reader, timeOrigin}
//                  frame {frame, t0, presentedFrames, mediaTime}   one VideoFrame (t0: page clock)
//                  hidden {hidden}       frames are closed unread while hidden
//                  call {object, method, args}   a call on the step's Rust object
//                                        `object` ('pointer'; checked on the page first)
//                  step {method, args}   reacquire, initAt, initBox, setTrackerOptions
//                  particles             the tracker's particles go with each state from now on
//                  stop                  every frame held is closed, then 'stopped' and the end
//   worker → page  ready {timeOrigin} | failed {message} | stopped
//                  event {name, detail}  FrameStep's found, lost, error, searching
//                  frame {state}         a frame's state (state.t0: its arrival, worker
//                                        clock); one per frame posted (null: no frame event)

import init from './wasm.js';
import { Gestures, Pointer } from './core.js';
import { FrameReader } from './capture.js';
import { FrameStep } from './frame_step.js';

/** @type {FrameStep | null} */
let step = null;
/** @type {FrameReader | null} */
let reader = null;
let hidden = false;
let stopped = false;
let particles = false;
let busy = false;
// The page's performance.timeOrigin: its clock to this one's.
let pageOrigin = performance.timeOrigin;

const emit = (name, detail) => postMessage({ type: 'event', name, detail });
const halted = () => hidden || stopped;

/** How many of the page's `call` messages have been applied. */
let calls = 0;

/**
 * Tracks one frame; resolves to its state (null: no frame event). The frame is closed.
 * @param {VideoFrame} frame
 * @param {number} t0
 * @param {number} presentedFrames
 * @param {number} mediaTime
 */
async function handle(frame, t0, presentedFrames, mediaTime) {
  /** @type {import('./frame_step.js').FrameState | null} */
  let state = null;
  // The page's calls applied before this frame's work began: a state made
  // before a call (a recenter, a pause) is not shown after it.
  const applied = calls;
  try {
    if (step && reader && !halted() && !busy) {
      busy = true;
      const [s, r] = [step, reader];
      const { width, height } = frame.visibleRect ?? { width: frame.displayWidth, height: frame.displayHeight };
      /** @type {import('./frame_step.js').Read} */
      const read = (dest, region, tracker) => r.read(frame, dest, width, height, region, tracker);
      state = await s.step(width, height, read, t0, halted);
      if (state) Object.assign(state, { t0, presentedFrames, mediaTime, reader: r.kind, tracker: s.trackerState(particles), calls: applied });
    }
  } finally {
    busy = false;
    frame.close();
    // A stop that came while this frame was read: the Worker ends now.
    if (stopped) finish();
  }
  return state;
}

async function start(m) {
  try {
    pageOrigin = m.timeOrigin;
    await init(m.wasm);
    const pointer = new Pointer(m.pointer);
    if (m.paused) pointer.pause();
    const ctx = typeof OffscreenCanvas === 'function' ? new OffscreenCanvas(1, 1).getContext('2d', { willReadFrequently: true, alpha: false }) : null;
    reader = new FrameReader(ctx, ctx ? m.reader : 'videoframe');
    // Two markers: the Gestures live here with the Pointer they update.
    const gestures = m.gestures ? new Gestures(m.gestures) : null;
    step = new FrameStep(pointer, m.tracker, m.init, emit, { thumb: m.thumb, gestures, marker: m.marker });
    postMessage({ type: 'ready', timeOrigin: performance.timeOrigin });
  } catch (e) {
    postMessage({ type: 'failed', message: /** @type {Error} */ (e)?.message ?? String(e) });
  }
}

/**
 * Stops: no more frames are handled, and the Worker ends once no VideoFrame
 * is left open here (at once, or when the frame being read is closed), after
 * saying 'stopped'; a frame posted meanwhile is closed unread.
 */
function stop() {
  stopped = true;
  if (!busy) finish();
}

let finished = false;

function finish() {
  if (finished) return;
  finished = true;
  step?.free();
  step?.pointer.free();
  step?.gestures?.free();
  step = null;
  reader = null;
  postMessage({ type: 'stopped' });
  close();
}

/** The page's messages (js/worker_loop.js); `call` and `step` name a method of the step's. */
self.onmessage = (/** @type {MessageEvent<any>} */ { data: m }) => {
  if (m.type === 'init') start(m);
  else if (m.type === 'frame') {
    const t0 = m.t0 + pageOrigin - performance.timeOrigin;
    if (!step || stopped) m.frame.close();
    else handle(m.frame, t0, m.presentedFrames, m.mediaTime).then((state) => postMessage({ type: 'frame', state }));
  } else if (m.type === 'hidden') hidden = m.hidden;
  else if (m.type === 'call') {
    /** @type {any} */ (step)?.[m.object][m.method](...m.args);
    calls++;
  }
  else if (m.type === 'step') /** @type {any} */ (step)?.[m.method](...m.args);
  else if (m.type === 'particles') particles = true;
  else if (m.type === 'stop') stop();
};
