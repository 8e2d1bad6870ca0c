// The page driver (a module of the isolated content script, content.js,
// inlined into it by the build): what the pointer does on this page.
// drive(state) takes what the package's Pointer gives per frame, {x, y,
// moved, click, status, dwellProgress} in the page's viewport CSS px, with
// the click window's state {action, pressed, armed, shown} (armed: a
// submit button waits for its second dwell; shown: dwell clicking is on).
//
// It decides, and the page-world script (page_world.js) dispatches:
//   - every frame the tip is seen: a move, so that the page gets the
//     package's boundary and move events (js/click_model.js, ClickModel);
//   - a dwell on the click window (shown here, in the cursor's closed shadow
//     root) presses the window's button, which chooses the next dwells'
//     action;
//   - a dwell elsewhere, on what the package counts as interactive
//     (DEFAULT_TARGETS, through its targetFinder), or anywhere while a drag
//     holds the button: the service worker's ClickWindow (Rust,
//     src/pointer/click_window.rs) says which gesture it makes (click,
//     double click, right click, or a drag's press or release), and the
//     page world performs it. A submit button (CONFIRM_TARGETS) goes with a
//     guard, a small number this page keeps for that element: with "Confirm
//     submit buttons" on, the ClickWindow answers the first dwell on it with
//     'confirm' (it armed it, and the cursor says "dwell again to confirm")
//     and a second one on the same element with the click.
//
// The commands go to the page-world script on its channel, an event type
// that the service worker chose at random when it injected that script
// (connect(channel)); disconnect() releases a held drag and detaches it.
// Nothing here listens to the page: the commands go one way.

import { CONFIRM_TARGETS, GuardKeys, elementAt, targetFinder } from './js/click_model.js';
import { ClickWindowView } from './js/click_window_view.js';

const findTarget = targetFinder(null);
const findGuarded = targetFinder(CONFIRM_TARGETS, 'confirm', null);
/** The guard of each submit button dwelt on: the same element, the same small number. */
const guards = new GuardKeys();

/** The page-world script's event type while it is attached, else null. */
let channel = null;

/** A command to the page world (page_world.js); the detail is a string, which crosses the worlds. */
function send(command) {
  if (channel) document.dispatchEvent(new CustomEvent(channel, { detail: JSON.stringify(command) }));
}

/**
 * The service worker's ClickWindow as the view sees it: its action and
 * whether a drag holds the button (from the last frame or answer), and
 * choose(), which asks the service worker. ClickWindowView calls choose()
 * and then update() at once, so choose() takes the answer it will most
 * likely get (nothing changes while a drag holds the button) until the
 * real one comes.
 */
class RemoteActions {
  action = 'click';
  pressed = false;
  armed = false;
  onchange = () => {};

  choose(action) {
    if (this.pressed) return false;
    this.action = action;
    this.onchange();
    chrome.runtime
      .sendMessage({ type: 'fm-choose', action })
      .then((a) => a && this.set(a))
      .catch(() => {});
    return true;
  }

  /** The state the service worker says. */
  set({ action, pressed, armed }) {
    if (action === this.action && pressed === this.pressed && armed === this.armed) return;
    this.action = action;
    this.pressed = pressed;
    this.armed = armed;
    this.onchange();
  }

  /** A dwell completed (on the window or not, on a guarded target or not): the gesture it makes, from the service worker's ClickWindow. */
  async dwell(onWindow, guard) {
    const a = await chrome.runtime.sendMessage({ type: 'fm-dwell', onWindow, guard });
    if (!a?.gesture) throw new Error(a?.error ?? 'no answer from the service worker');
    this.set(a);
    return a.gesture;
  }
}

let ui = null;
let actions = null;
let view = null;
let last = { x: NaN, y: NaN };
let paused = false;
// Dwells are answered one at a time (a new one waits for the answer to the last).
let dwelling = Promise.resolve();

/** Puts the click window into `container` (in the cursor's closed shadow root `root`, whose host is `host`). */
export function attachView({ root, host, container }) {
  ui = { root, host, container };
  actions ??= new RemoteActions();
  view = new ClickWindowView(actions, container);
  actions.onchange = () => view.update();
  actions.onchange();
}

/** The page-world script listens on `type` now: the commands go there. */
export function connect(type) {
  channel = type;
}

/** Whether the page-world script is attached (connect() was called, and no disconnect() since). */
export const connected = () => channel !== null;

/** The pointer left this page (another tab, or stopped): a held drag is released where it was, and the page-world script detaches. */
export function disconnect() {
  leave();
  send({ op: 'detach' });
  channel = null;
}

/** The click window's state, for fm-cursor: the action, whether a drag holds the button or a submit button is armed, whether it is shown. */
export function driverState() {
  return { action: actions?.action ?? null, pressed: actions?.pressed ?? false, armed: actions?.armed ?? false, clickWindow: Boolean(ui && !ui.container.hidden) };
}

/** The click window's button under client (x, y), or null. */
function windowButtonAt(x, y) {
  if (!ui || document.elementFromPoint(x, y) !== ui.host) return null;
  const el = ui.root.elementFromPoint(x, y);
  return el && view.element.contains(el) ? el.closest('button') : null;
}

/** One frame's pointer state: move over, and on a dwell click, the page (once the page-world script is attached). */
export function drive(state) {
  if (state.actions) {
    actions?.set(state.actions);
    if (ui && ui.container.hidden === state.actions.shown) ui.container.hidden = !state.actions.shown;
  }
  if (!channel) return;
  if (state.status === 'paused') {
    // Paused (the popup, a keyboard command): nothing more happens here; a held drag is let go.
    if (!paused) leave();
    paused = true;
    return;
  }
  paused = false;
  const seen = state.status === 'tracking' || state.status === 'still';
  if (seen) {
    last = { x: state.x, y: state.y };
    send({ op: 'move', x: state.x, y: state.y });
  }
  if (state.click) dwelling = dwelling.then(() => dwelt(state.x, state.y)).catch(() => {});
}

async function dwelt(x, y) {
  const button = windowButtonAt(x, y);
  const onWindow = button !== null;
  let target = null;
  if (!onWindow) {
    const el = elementAt(x, y);
    // Our own host (the click window's gaps) is no target.
    target = el && el !== ui?.host ? findTarget(el) : null;
    // The page's non-targets: nothing happens (but a drag's release).
    if (!target && !actions.pressed) return;
  }
  const guarded = target && !actions.pressed ? findGuarded(target) : null;
  const gesture = await actions.dwell(onWindow, guarded ? guards.key(guarded) : undefined);
  // Armed: nothing happens yet; the cursor says "dwell again to confirm".
  if (gesture === 'confirm') return;
  if (onWindow && gesture === 'click') button.click();
  else send({ op: 'perform', gesture, x, y });
}

/** The pointer left this page or paused: a held drag is released where it was, then the leave events. */
function leave() {
  send({ op: 'leave', ...(Number.isFinite(last.x) ? last : {}) });
  last = { x: NaN, y: NaN };
}
