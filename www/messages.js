// The page's messages (www/app.js): the message panel with its buttons,
// the countdown to the camera's next try, the announcements for screen
// readers, and the page's own copy for the library's error codes.

/** @param {string} id */
const $ = (id) => /** @type {HTMLElement} */ (document.getElementById(id));

// The page's own copy for the library's error codes: the library's texts are
// neutral (they cannot know this page has a demo or a Re-acquire button).
const AND_THE_DEMO = 'Retry, pick another camera, or try the demo.';
/** @type {Record<string, string | ((e: any) => string)>} */
export const COPY = {
  'permission-denied': 'The browser was not allowed to use the camera. Allow camera access for this page (the camera icon in the address bar), then retry, or try the demo.',
  'no-camera': (e) =>
    e.cause?.name === 'OverconstrainedError'
      ? 'The chosen camera cannot deliver that picture: pick another camera or resolution, or try the demo.'
      : 'No camera was found. Plug one in and retry, or try the demo.',
  'camera-busy': (e) => `${e.message} ${/busy/.test(e.message) ? 'Close it and retry, pick another camera, or try the demo.' : AND_THE_DEMO}`,
  unsupported: (e) => `${e.message} Try the demo.`,
  // The fatal end of the track (the non-fatal notes say what happens next).
  'track-ended': (e) => (e.fatal === false ? e.message : `${e.message} ${AND_THE_DEMO}`),
  tracker: (e) => (e.message.startsWith('No marker') ? 'No red marker there: click on the tape, or drag a box round it.' : `${e.message} Press Re-acquire to start again.`),
};

/** Says `text` in the page's live region (a fresh text node, so that a repeated message is announced too). @param {string} text */
export function announce(text) {
  const live = $('live');
  live.textContent = '';
  requestAnimationFrame(() => (live.textContent = text));
}

/**
 * Shows the message panel with `text` and the buttons asked for.
 * @param {string} text
 * @param {{ retry?: boolean, camera?: boolean, demo?: boolean, close?: boolean }} [buttons]
 */
export function showMessage(text, { retry = true, camera = true, demo = true, close = true } = {}) {
  stopCountdown();
  $('message-text').textContent = text;
  $('msg-retry').hidden = !retry;
  $('msg-camera').hidden = !camera;
  $('msg-demo').hidden = !demo;
  $('msg-close').hidden = !close;
  $('message').hidden = false;
}

export function hideMessage() {
  stopCountdown();
  $('message').hidden = true;
}

// The countdown to the next try to reopen the camera: shown in the message,
// hidden from screen readers (the live region announces each try instead,
// and a changing text in the alert would be read out again and again).
/** @type {ReturnType<typeof setInterval> | 0} */
let countdown = 0;

/** @param {number} at  performance.now() of the next try */
function startCountdown(at) {
  stopCountdown();
  const el = $('message-countdown');
  const tick = () => {
    const s = Math.max(0, (at - performance.now()) / 1000);
    el.textContent = s > 0 ? `Next try in ${s.toFixed(1)} s.` : 'Trying now…';
  };
  tick();
  countdown = setInterval(tick, 100);
}

export function stopCountdown() {
  clearInterval(countdown);
  countdown = 0;
  $('message-countdown').textContent = '';
}

/** The controller's `reconnecting` event: the message, the countdown, the announcement. @param {CustomEvent} e */
export function onReconnecting(e) {
  const { attempt, attempts, delayMs, at } = e.detail;
  const secs = delayMs / 1000;
  const text = `The camera stopped (unplugged or taken by another program). Reconnecting: try ${attempt} of ${attempts}.`;
  showMessage(text, { retry: false, camera: false, demo: false, close: true });
  startCountdown(at);
  document.body.dataset.reconnect = `${attempt}/${attempts}`;
  announce(`The camera stopped. Reconnecting: try ${attempt} of ${attempts} in ${secs} ${secs === 1 ? 'second' : 'seconds'}.`);
}

/** The controller's `reconnected` event. */
export function onReconnected() {
  hideMessage();
  delete document.body.dataset.error;
  document.body.dataset.reconnect = 'done';
  announce('The camera is back: tracking goes on.');
}
