// Where a Worker's camera frames come from, none of which needs the page to
// render (browsers only; private to the package):
//
//   'processor'  a MediaStreamTrackProcessor on a clone of the camera's video
//                track (Chromium has it in the window): the page reads each
//                VideoFrame as it arrives, with no rendering, and transfers
//                it to the Worker (js/worker_loop.js).
//   'frames'     elsewhere: a VideoFrame made from the <video> on each
//                requestVideoFrameCallback and transferred to the Worker.

/** How long a processor's track is disabled before it is ended (trackFrames' stop). */
const STOP_AFTER_DISABLE_MS = 50;

/** 'processor', 'frames', or null where a Worker cannot track (no Worker or no VideoFrame). */
export function workerFrames() {
  if (typeof Worker !== 'function' || typeof VideoFrame !== 'function') return null;
  return typeof MediaStreamTrackProcessor === 'function' ? 'processor' : 'frames';
}

/**
 * The frames of `stream`'s video track as a ReadableStream of VideoFrames,
 * read from a clone of the track (so that letting go of it
 * never ends a track the host gave): `{readable, stop}`, where `stop()` ends
 * the clone (a moment later, which ends the readable). Null when there is no track or no MediaStreamTrackProcessor.
 */
export function trackFrames(stream) {
  const track = stream?.getVideoTracks()[0];
  if (!track || track.readyState === 'ended' || typeof MediaStreamTrackProcessor !== 'function') return null;
  const clone = track.clone();
  // maxBufferSize 1: a frame that waits while the Worker is busy is
  // replaced by the next one, so the newest frame is the one handled.
  const { readable } = new MediaStreamTrackProcessor({ track: clone, maxBufferSize: 1 });
  // Disabled first and ended a moment later: a processor whose live track
  // is ended drops a frame it holds unclosed (Chromium then warns "A
  // VideoFrame was garbage collected without being closed"); once
  // disabled it holds none.
  const stop = () => {
    if (clone.readyState === 'ended' || !clone.enabled) return;
    clone.enabled = false;
    setTimeout(() => clone.stop(), STOP_AFTER_DISABLE_MS);
  };
  return { readable, stop };
}

/**
 * `FingerMouse.start`'s `wasm` option as the Worker can be given it (a URL
 * made absolute, bytes, or a compiled module); undefined for what cannot be
 * posted (a Response, a promise), where the Worker loads the package's own
 * file.
 */
export function postableWasm(source) {
  if (source === undefined || source instanceof WebAssembly.Module || source instanceof ArrayBuffer || ArrayBuffer.isView(source)) return source;
  if (typeof source === 'string' || source instanceof URL) return new URL(source, location.href).href;
  return undefined;
}
