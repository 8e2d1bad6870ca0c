// The offscreen document (reason USER_MEDIA): the camera and the package's
// FingerMouse (MarkerFinder, Tracker, Pointer, in its Worker; no cursor, no
// DOM events of its own) turn each camera frame into a pointer state in the active tab's
// viewport, CSS px, which goes to the service worker. Nothing of the picture
// leaves this document: only the states below.
//
// The pointer is paused while the active tab cannot be reached (no content
// script there); a new tab resumes it afresh, so no dwell carries over from
// one page to another. While the person paused it, it goes on, its states
// saying 'paused': the page then takes a dwell only on its Resume control.

import { FingerMouse } from '../js/index.js';
import { sentBy } from './senders.js';
import { pointerOptions, soundOf } from './settings.js';

// An offscreen document is never rendered, so neither requestAnimationFrame
// nor requestVideoFrameCallback ever calls back in it: FingerMouse runs in
// its Worker (`worker: true`), which reads the camera track's frames from a
// MediaStreamTrackProcessor, with no rendering at all.

/** @type {import('../js/index.js').FingerMouse | null} */
let fm = null;
let userPaused = false;
let reachable = false;
let placed = false;
let lastX = NaN;
let lastY = NaN;
/** The sound setting in force (JSON), so that only a change of it makes a new one. */
let sound = 'false';

const send = (msg) => chrome.runtime.sendMessage(msg).catch(() => {});

/**
 * The pointer holds while the tab cannot be reached. Paused by the person
 * it goes on (the cursor shows, dwells complete): its states say 'paused',
 * and the page acts on a dwell only on its Resume control.
 */
function hold() {
  if (!fm) return;
  if (!reachable) fm.pause();
  else fm.resume();
}

function onFrame(e) {
  const { pointer, state } = e.detail;
  const moved = pointer.x !== lastX || pointer.y !== lastY;
  lastX = pointer.x;
  lastY = pointer.y;
  send({
    type: 'fm-frame',
    // When the frame's state was sent, ms since the epoch (for the relay's delay).
    sentAt: performance.timeOrigin + performance.now(),
    tracker: state,
    state: {
      x: pointer.x,
      y: pointer.y,
      moved,
      click: pointer.click,
      status: userPaused ? 'paused' : pointer.status,
      dwellProgress: pointer.dwellProgress,
    },
  });
}

/**
 * The pointer's page is the tab's viewport. FingerMouse made it for this
 * document's own viewport, which is 0 × 0: on the first tab's size the
 * cursor goes to the middle (afterwards a new size keeps its place).
 */
function resize({ width, height }) {
  if (!fm) return;
  fm.pointer.setPageSize(width, height);
  if (!placed) fm.pointer.recenter();
  placed = true;
}

/** The camera tracks' readyState, then everything released. */
function stop() {
  const tracks = fm?.stream?.getTracks() ?? [];
  fm?.stop();
  fm = null;
  return { tracks: tracks.map((t) => t.readyState) };
}

chrome.runtime.onMessage.addListener((m, sender, reply) => {
  // Only the service worker's: a content script can send {to: 'offscreen'} too.
  if (m.to !== 'offscreen' || !sentBy(sender, 'service_worker.js', { tabless: true })) return false;
  if (m.type === 'fm-stop') {
    reply(stop());
    return false;
  }
  if (m.type === 'fm-pause') {
    userPaused = m.paused;
  } else if (m.type === 'fm-target') {
    reachable = m.reachable;
    if (m.viewport) resize(m.viewport);
    // A new page: the pointer starts its stretch afresh (no dwell carried over).
    if (reachable && fm) fm.pause();
  } else if (m.type === 'fm-settings') {
    fm?.setPointerOptions(pointerOptions(m.settings));
    const next = JSON.stringify(soundOf(m.settings));
    if (fm && next !== sound) fm.setSound(JSON.parse(next));
    sound = next;
  }
  hold();
  return false;
});

async function main() {
  const config = await chrome.runtime.sendMessage({ type: 'fm-offscreen-ready' });
  userPaused = config.paused;
  reachable = config.reachable;
  try {
    sound = JSON.stringify(soundOf(config.settings));
    fm = await FingerMouse.start({ cursor: false, dispatch: false, worker: true, pointer: pointerOptions(config.settings), sound: JSON.parse(sound) });
  } catch (/** @type {any} */ e) {
    send({ type: 'fm-error', code: e.code ?? 'camera-busy', message: e.message });
    return;
  }
  if (config.viewport) resize(config.viewport);
  fm.addEventListener('frame', onFrame);
  fm.addEventListener('error', (e) => {
    if (e.detail.fatal) send({ type: 'fm-error', code: e.detail.code, message: e.detail.message });
  });
  hold();
  send({ type: 'fm-started' });
}

main();
