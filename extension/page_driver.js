// The page driver (a module of the isolated content script, content.js,
// inlined into it by the build): what the pointer does on this page.
// drive(state) takes what the package's Pointer gives per frame, {x, y,
// moved, click, status, dwellProgress} in the page's viewport CSS px, with
// the click window's state {action, pressed, armed, shown} (armed: a
// submit button waits for its second dwell; shown: dwell clicking is on).
//
// The package's DOM driver (js/dom_driver.js) decides, as it does for
// FingerMouse on a page of its own, and the page-world script
// (page_world.js) dispatches:
//   - every frame the tip is seen: a move, so that the page gets the
//     package's boundary and move events (js/click_model.js, ClickModel);
//   - a dwell on the click window (shown here, in the cursor's closed shadow
//     root) presses the window's button, which chooses the next dwells'
//     action;
//   - a dwell elsewhere, on what the package counts as interactive
//     (DEFAULT_TARGETS, through its targetFinder), or anywhere while a drag
//     holds the button: the service worker's ClickWindow (Rust,
//     src/pointer/click_window.rs, reached by RemoteActions below) says
//     which gesture it makes (click, double click, right click, or a drag's
//     press or release), and the page world performs it. A submit button
//     (CONFIRM_TARGETS) goes with a guard: with "Confirm submit buttons" on,
//     the ClickWindow answers the first dwell on it with 'confirm' (it armed
//     it, and the cursor says "dwell again to confirm") and a second one on
//     the same element with the click.
//
//   - paused, a dwell on the go toolbar's Resume (its Pause button) alone:
//     it resumes; nothing else hears of the cursor;
//   - a switch press (settings.switchClick: a key the service worker's
//     Switch takes, or a gamepad button) acts as a dwell where the cursor is.
//   - the click window's Scroll: the service worker's Autoscroll steps it
//     with every frame (RemoteScroller below), and the page world sends the
//     wheel events and scrolls (js/autoscroll_driver.js decides where).
//
// The commands go to the page-world script on its channel, an event type
// that the service worker chose at random when it injected that script
// (connect(channel)); disconnect() releases a held drag and detaches it.
// Nothing here listens to the page: the commands go one way.

import { elementAt } from '../js/click_model.js';
import { CONFIRM_TARGETS, targetFinder } from '../js/targets.js';
import { DomDriver } from '../js/dom_driver.js';
import { gamepadBits, typingInto } from '../js/switch_driver.js';
import { GoWindowView } from './go_window.js';

/** The page-world script's event type while it is attached, else null. */
/** @type {string | null} */
let channel = null;

/**
 * A command to the page world (page_world.js); the detail is a string, which crosses the worlds.
 * @param {Record<string, unknown>} command
 */
function send(command) {
  if (channel) document.dispatchEvent(new CustomEvent(channel, { detail: JSON.stringify(command) }));
}

/**
 * The service worker's ClickWindow as the DOM driver and the click window
 * see it: its action, whether a drag holds the button and whether a
 * submit button is armed (from the last frame or answer); dwell() and
 * choose() ask the service worker. ClickWindowView calls choose() and
 * then update() at once, so choose() takes the answer it will most likely
 * get (nothing changes while a drag holds the button) until the real one
 * comes.
 */
class RemoteActions {
  action = 'click';
  pressed = false;
  armed = false;
  onchange = () => {};

  /** @param {string} action */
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

  /**
   * The state the service worker says.
   * @param {{ action: string, pressed: boolean, armed: boolean }} a
   */
  set({ action, pressed, armed }) {
    if (action === this.action && pressed === this.pressed && armed === this.armed) return;
    this.action = action;
    this.pressed = pressed;
    this.armed = armed;
    this.onchange();
  }

  /**
   * A dwell completed (on the window or not, on a guarded target or not): the gesture it makes, from the service worker's ClickWindow.
   * @param {boolean} onWindow
   * @param {number} [guard]
   */
  async dwell(onWindow, guard) {
    const a = await chrome.runtime.sendMessage({ type: 'fm-dwell', onWindow, guard });
    if (!a?.gesture) throw new Error(a?.error ?? 'no answer from the service worker');
    this.set(a);
    return a.gesture;
  }

  /** The service worker lets go of a held drag itself (on a pause or a tab change; the next frame's state says so): nothing to do here. */
  cancel() {
    return false;
  }
}

/**
 * The service worker's Autoscroll (the click window's Scroll) as the DOM
 * driver sees it: each frame's step comes with the frame (set()); the
 * service worker begins the scroll itself when its ClickWindow answers a
 * dwell with 'scroll', and lets it go on a pause or a tab change. A dwell
 * while it takes dwells is asked there (fm-scroll-dwell).
 */
class RemoteScroller {
  scrolling = false;
  takesDwells = false;
  /** @type {number | undefined} */
  originX = undefined;
  /** @type {number | undefined} */
  originY = undefined;
  stepX = 0;
  stepY = 0;

  /**
   * The frame's scroll, as the service worker stepped it (null: not loaded yet).
   * @param {{ dx: number, dy: number, scrolling: boolean, takesDwells: boolean, originX?: number, originY?: number } | null | undefined} s
   */
  set(s) {
    const scrolling = Boolean(s?.scrolling) && Number.isFinite(s?.originX) && Number.isFinite(s?.originY);
    this.originX = scrolling ? s?.originX : undefined;
    this.originY = scrolling ? s?.originY : undefined;
    this.scrolling = scrolling;
    this.takesDwells = Boolean(s?.takesDwells);
    this.stepX = Number.isFinite(s?.dx) ? /** @type {number} */ (s?.dx) : 0;
    this.stepY = Number.isFinite(s?.dy) ? /** @type {number} */ (s?.dy) : 0;
  }

  /** Begun by the service worker already. */
  begin() {}

  /** Whether this frame's step scrolls (the service worker's, set() before). */
  update() {
    return this.stepX !== 0 || this.stepY !== 0;
  }

  /**
   * A dwell at (x, y): taken by the scroll or not, as the service worker's Autoscroll says.
   * @param {number} x
   * @param {number} y
   * @param {boolean} onWindow
   * @returns {boolean | Promise<boolean>}
   */
  dwell(x, y, onWindow) {
    if (!this.takesDwells) return false;
    return chrome.runtime.sendMessage({ type: 'fm-scroll-dwell', x, y, onWindow }).then((a) => Boolean(a?.taken), () => false);
  }

  /** The service worker lets go of the scroll itself. */
  cancel() {
    return false;
  }
}

/** The cursor's shadow root, its host and the click window's container, once the cursor is drawn. */
/** @type {{ root: ShadowRoot, host: HTMLElement, container: HTMLElement } | null} */
let ui = null;
/** The go toolbar under the click window (go_window.js), once the cursor is drawn. @type {GoWindowView | null} */
let goWindow = null;
/** Whether `el` is one of the extension's own buttons on the page (the click window's or the go toolbar's). @param {Element} el */
const ownButton = (el) => Boolean(driver.windowElement?.contains(el) || goWindow?.element.contains(el));
/** Where the cursor was last seen, for a held drag's release when it leaves. */
let last = { x: NaN, y: NaN };
let paused = false;
const actions = new RemoteActions();
const scroller = new RemoteScroller();
/** The element the last wheel command was for: a new one latches the page world's wheel target again. @type {Element | null} */
let wheelFor = null;
const findTarget = targetFinder(null);

/**
 * The page world's ClickModel as the DOM driver reaches it: commands on the
 * channel, one way. The hovered element and a held button are the page
 * world's, not known here; a click on the click window's own button is
 * that button's click.
 */
const pageWorldModel = {
  hover: null,
  pressed: false,
  /** @param {number} x @param {number} y */
  move(x, y) {
    last = { x, y };
    send({ op: 'move', x, y });
    return elementAt(x, y);
  },
  /** @param {string} gesture @param {Element} el @param {number} x @param {number} y */
  perform(gesture, el, x, y) {
    if (gesture === 'click' && el instanceof HTMLElement && ownButton(el)) el.click();
    else send({ op: 'perform', gesture, x, y });
  },
  /** @param {Element} el @param {number} x @param {number} y @param {number} dy @param {number} dx */
  wheel(el, x, y, dy, dx) {
    send({ op: 'wheel', x, y, dx, dy, latch: el !== wheelFor });
    wheelFor = el;
    return null;
  },
  leave() {
    wheelFor = null;
    send({ op: 'leave', ...(Number.isFinite(last.x) ? last : {}) });
    last = { x: NaN, y: NaN };
  },
};

const driver = new DomDriver({
  actions,
  page: /** @type {any} */ (pageWorldModel),
  finders: {
    // Our own host (the click window's gaps) is no target.
    target: (el) => (el === ui?.host ? null : findTarget(el)),
    pinchTarget: () => null,
    guarded: targetFinder(CONFIRM_TARGETS, 'confirm', null),
    // While paused: the go toolbar's Resume (its pause button) alone.
    resume: (el) => (goWindow?.element.contains(el) && el.closest('[data-go=pause]')) || null,
  },
  windowAt: (x, y) => windowButtonAt(x, y),
  scroller,
});

/**
 * Puts the click window into `container` (in the cursor's closed shadow root `root`, whose host is `host`);
 * `onArmed(armed)` is told whenever a guarded target's arming changes (from a dwell's answer or a frame), and once now.
 * @param {{ root: ShadowRoot, host: HTMLElement, container: HTMLElement }} parts
 * @param {(armed: boolean) => void} onArmed
 */
export function attachView(parts, onArmed) {
  ui = parts;
  driver.showWindow(parts.container);
  goWindow = new GoWindowView(parts.container, go);
  actions.onchange = () => {
    driver.updateWindow();
    onArmed(actions.armed);
  };
  actions.onchange();
}

/**
 * The page-world script listens on `type` now: the commands go there.
 * @param {string} type
 */
export function connect(type) {
  channel = type;
}

/** Whether the page-world script is attached (connect() was called, and no disconnect() since). */
export const connected = () => channel !== null;

/** The pointer left this page (another tab, or stopped): a held drag is released where it was, and the page-world script detaches. */
export function disconnect() {
  driver.leave(() => last);
  send({ op: 'detach' });
  channel = null;
}

/** The click window's state, for fm-cursor: the action, whether a drag holds the button or a submit button is armed, whether it is shown, its and the go toolbar's buttons. */
export function driverState() {
  return {
    action: ui ? actions.action : null,
    pressed: actions.pressed,
    armed: actions.armed,
    clickWindow: Boolean(ui && !ui.container.hidden),
    goButtons: goWindow && ui && !ui.container.hidden ? goWindow.boxes() : [],
    windowButtons: ui && !ui.container.hidden ? windowBoxes() : [],
  };
}

/** The click window's buttons: each one's action and viewport box (for fm-cursor). */
function windowBoxes() {
  return [...(driver.windowElement?.querySelectorAll('button') ?? [])].map((b) => {
    const r = b.getBoundingClientRect();
    return { action: /** @type {HTMLElement} */ (b).dataset.action, x: r.x, y: r.y, width: r.width, height: r.height };
  });
}

/**
 * The click window's button under client (x, y), or null.
 * @param {number} x
 * @param {number} y
 */
function windowButtonAt(x, y) {
  if (!ui || document.elementFromPoint(x, y) !== ui.host) return null;
  const el = ui.root.elementFromPoint(x, y);
  return el && ownButton(el) ? el.closest('button') : null;
}

/**
 * A go toolbar button pressed (by a dwell, a click or the keyboard): to the
 * top here, the rest by the service worker (the browser's history, tabs and
 * zoom).
 * @param {string} action
 */
function go(action) {
  if (action === 'top') scrollTo({ top: 0, behavior: 'instant' });
  else chrome.runtime.sendMessage({ type: 'fm-go', action: action === 'pause' && paused ? 'resume' : action }).catch(() => {});
}

/** Where the pointer's last frame put the cursor (paused or not): where a switch press clicks. */
let cursorAt = { x: NaN, y: NaN };
/** The switch's keys while it is on (each frame says them), else null. @type {'any' | string[] | null} */
let switchKeys = null;
/** Each gamepad's buttons as last reported, one bit a button. */
const padBits = [0, 0, 0, 0];

/** The service worker's Switch said a press clicks: the cursor's place gets it, as a dwell there would. @param {any} answer */
function switchAnswer(answer) {
  if (answer?.click && channel && Number.isFinite(cursorAt.x)) driver.switchPress(cursorAt.x, cursorAt.y, paused);
}

/**
 * A key on this page: the switch's (one of its keys, not typed into a text
 * field, no Ctrl, Alt or Meta) is kept from the page at once, and its
 * keydown goes to the service worker's Switch, which says whether it
 * clicks (the press edge, the debounce). Synthetic events are the page's.
 * @param {KeyboardEvent} e
 */
function onKey(e) {
  const keys = switchKeys;
  if (!keys || !channel || !e.isTrusted) return;
  const typing = typingInto(e.composedPath()[0]);
  const modified = e.ctrlKey || e.altKey || e.metaKey;
  if (typing || modified || !(keys === 'any' || keys.includes(e.code))) return;
  e.preventDefault();
  e.stopPropagation();
  if (e.type !== 'keydown') return;
  chrome.runtime.sendMessage({ type: 'fm-switch', code: e.code, repeat: e.repeat, typing, modified }).then(switchAnswer, () => {});
}
addEventListener('keydown', onKey, true);
addEventListener('keyup', onKey, true);

/** The gamepads' buttons, polled each frame; a change goes to the service worker's Switch (its press edge clicks). */
function pollPads() {
  if (!switchKeys || typeof navigator.getGamepads !== 'function') return;
  const pads = navigator.getGamepads();
  for (let i = 0; i < 4; i++) {
    const bits = gamepadBits(pads[i]);
    if (bits === padBits[i]) continue;
    padBits[i] = bits;
    chrome.runtime.sendMessage({ type: 'fm-switch', pad: i, buttons: bits }).then(switchAnswer, () => {});
  }
}

/**
 * One frame's pointer state: move over, and on a dwell click, the page (once the page-world script is attached).
 * @param {any} state
 */
export function drive(state) {
  scroller.set(state.scroll);
  if (state.actions) {
    actions.set(state.actions);
    if (ui && ui.container.hidden === state.actions.shown) ui.container.hidden = !state.actions.shown;
  }
  switchKeys = state.switchKeys ?? null;
  cursorAt = { x: state.x, y: state.y };
  if (!channel) return;
  const nowPaused = state.status === 'paused';
  // Paused (the go toolbar's Pause, the popup, a keyboard command): a held
  // drag is let go, and a dwell acts only on Resume.
  if (nowPaused && !paused) driver.leave(() => last);
  if (nowPaused !== paused) goWindow?.showPaused(nowPaused);
  paused = nowPaused;
  driver.frame(state, null, paused);
  pollPads();
}
