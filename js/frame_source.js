// Where a Worker's camera frames come from, none of which needs the page to
// render (browsers only; private to the package):
//
//   'processor'  a MediaStreamTrackProcessor on a clone of the camera's video
//                track (Chromium has it in the window): its `readable` is
//                transferred to the Worker, which reads each VideoFrame as it
//                arrives, whatever the page's main thread is doing.
//   'frames'     elsewhere: a VideoFrame made from the <video> on each
//                requestVideoFrameCallback and transferred to the Worker.

/** 'processor', 'frames', or null where a Worker cannot track (no Worker or no VideoFrame). */
export function workerFrames() {
  if (typeof Worker !== 'function' || typeof VideoFrame !== 'function') return null;
  return typeof MediaStreamTrackProcessor === 'function' ? 'processor' : 'frames';
}

/**
 * The frames of `stream`'s video track as a transferable ReadableStream of
 * VideoFrames, read from a clone of the track (so that letting go of it
 * never ends a track the host gave): `{readable, stop}`, where `stop()` ends
 * the clone. Null when there is no track or no MediaStreamTrackProcessor.
 */
export function trackFrames(stream) {
  const track = stream?.getVideoTracks()[0];
  if (!track || track.readyState === 'ended' || typeof MediaStreamTrackProcessor !== 'function') return null;
  const clone = track.clone();
  // maxBufferSize 1: a frame that waits while the Worker is busy is
  // replaced by the next one, so the newest frame is the one handled.
  const { readable } = new MediaStreamTrackProcessor({ track: clone, maxBufferSize: 1 });
  return { readable, stop: () => clone.stop() };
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
