// The DOM driver: what the pointer does to the page, frame by frame
// (browsers only; private to the package). It moves the cursor element,
// sends the hover and move events (a ClickModel, js/click_model.js, or
// anything with its move/perform/leave), and turns each dwell and pinch
// into the gesture the Rust objects chose, on a target: `targets`, the
// second dwell of `confirm`, the host's `click` instead of the page's
// events, the click window (js/click_window_view.js), the on-screen
// keyboard (js/keyboard_view.js), and while paused the resume control alone
// (`dwellWhilePaused`). A switch press (js/switch_driver.js) takes the
// dwell's path (switchPress).
//
// Which gesture a dwell makes is the `actions`' answer: the Rust
// ClickWindow (FingerMouse's), or the extension's remote one
// (extension/page_driver.js), whose answer comes later (a promise); the
// dwell logic below is the same for both. Where a frame's state comes from
// (a Worker or not) is none of its business: js/frame_loop.js.

import { ClickModel, elementAt } from './click_model.js';
import { GuardKeys } from './targets.js';
import { ClickWindowView } from './click_window_view.js';
import { applyGesture, gestureActs } from './gesture_driver.js';
import { AutoscrollDriver } from './autoscroll_driver.js';
import { styleCursor } from './cursor_style.js';

/** @import { ClickGesture, FingerMouseClick } from './controller.js' */
/** @import { KeyboardView } from './keyboard_view.js' */
/** @import { PointerState } from './index.js' */
/** @import { gestureStep } from './gesture_driver.js' */
/** @import { Scroller } from './autoscroll_driver.js' */
/** @import { CursorLook } from './cursor_style.js' */
/** @import { DwellSound } from './dwell_sound.js' */

/**
 * Which gesture a dwell makes: the Rust ClickWindow's interface, whose
 * `dwell` may answer later (a remote one).
 * @typedef {object} Actions
 * @property {string} action
 * @property {boolean} pressed
 * @property {unknown} armed
 * @property {(onWindow: boolean, guard?: number) => ClickGesture | Promise<ClickGesture>} dwell
 * @property {(action: any) => boolean} choose
 * @property {() => boolean} cancel
 */

/**
 * Where the cursor's events go: a ClickModel, or a stand-in that sends them
 * elsewhere (the extension's page world).
 * @typedef {Pick<ClickModel, 'move' | 'perform' | 'leave' | 'hover' | 'pressed'>} Page
 */

/**
 * What a dwell or a pinch may act on, as `(el) => target | null`
 * (targetFinder): `target` a dwell's, `pinchTarget` a pinch's, `guarded`
 * what needs a second dwell, `resume` the control a dwell may press while
 * paused (null: none).
 * @typedef {object} Finders
 * @property {(el: Element) => Element | null} target
 * @property {(el: Element) => Element | null} pinchTarget
 * @property {(el: Element) => Element | null} guarded
 * @property {((el: Element) => Element | null) | null} resume
 */

/** A pinch's actions for one frame (js/gesture_driver.js). */
/** @typedef {ReturnType<typeof gestureStep>} GestureActions */

/**
 * Moves `cursor` to the pointer's place and fills its dwell ring
 * (`--fm-dwell`); `data-status` is `status`.
 * @param {HTMLElement} cursor
 * @param {{ x: number, y: number, dwellProgress: number }} s
 * @param {string} status
 */
export function drawCursor(cursor, s, status) {
  cursor.style.transform = `translate(${s.x}px, ${s.y}px)`;
  cursor.style.setProperty('--fm-dwell', String(s.dwellProgress));
  if (cursor.dataset.status !== status) cursor.dataset.status = status;
}

/**
 * The cursor FingerMouse makes when the host gives none: a ring, fixed,
 * above everything, letting every event through; its size, colour and
 * outline are the `cursorStyle` custom properties (js/cursor_style.js).
 */
function defaultCursor() {
  const c = document.createElement('div');
  c.className = 'fm-cursor';
  c.setAttribute('aria-hidden', 'true');
  const size = 'var(--fm-cursor-size, 34px)';
  const outline = 'var(--fm-cursor-outline, 3px)';
  Object.assign(c.style, {
    position: 'fixed', left: '0', top: '0', width: size, height: size, margin: `calc(${size} / -2) 0 0 calc(${size} / -2)`,
    boxSizing: 'border-box', borderRadius: '50%', border: `${outline} solid #fff`, boxShadow: `0 0 0 ${outline} #000`,
    background: 'color-mix(in srgb, var(--fm-cursor-color, #ff0050) 35%, transparent)',
    pointerEvents: 'none', zIndex: '2147483647',
  });
  document.body.append(c);
  return c;
}

/** The pointer on the page: the cursor, the events, the dwell and pinch gestures, the click window. */
export class DomDriver {
  #actions;
  #page;
  #finders;
  #dispatch;
  #click;
  #emit;
  #guardKeys = new GuardKeys();
  /** @type {HTMLElement | null} */
  #cursor = null;
  #ownCursor = false;
  /** @type {ClickWindowView | null} */
  #window = null;
  /** @type {KeyboardView | null} */
  #keyboard = null;
  /** @type {(x: number, y: number, el: Element | null) => Element | null} */
  #windowAt;
  // The target a pinch's press went to (on the page or to `click`), or
  // null: its release goes where the press went, or nowhere.
  /** @type {Element | null} */
  #pinchTarget = null;
  // Dwells answered later (a remote `actions`) are taken one at a time.
  /** @type {Promise<void> | null} */
  #answering = null;
  /** The click window's Scroll and the scroll zones (null: no `scroller`). @type {AutoscrollDriver | null} */
  #scroll = null;
  /** The time of the frame being applied, ms. */
  #t = 0;
  /** The dwell's tick and click (null: silent), and the last frame's dwell progress. @type {DwellSound | null} */
  #sound;
  #progress = 0;
  /** The cursor's look (null: its own CSS). @type {CursorLook | null} */
  #look;

  /**
   * @param {object} o
   * @param {Actions} o.actions  which gesture each dwell makes
   * @param {Finders} o.finders  what a dwell or a pinch may act on
   * @param {Page} [o.page]  where the events go (default: a ClickModel)
   * @param {boolean} [o.dispatch]  send DOM events (default true); false: only the `click` events
   * @param {(detail: FingerMouseClick) => void} [o.click]  called instead of sending a gesture's events
   * @param {(type: string, detail: any) => void} [o.emit]  hears 'click', 'confirm' and 'scroll'
   * @param {(x: number, y: number, el: Element | null) => Element | null} [o.windowAt]  the click window's control at (x, y), over `el` (default: `el` when the window or the keyboard holds it)
   * @param {Scroller} [o.scroller]  the autoscroll (the Rust Autoscroll, or a remote one): the 'scroll' gesture and the scroll zones
   * @param {DwellSound | null} [o.sound]  ticks as a dwell starts and clicks as it fires (closed by remove())
   * @param {CursorLook | null} [o.look]  the cursor's size, colour and contrast
   */
  constructor({ actions, finders, page = new ClickModel(), dispatch = true, click, emit = () => {}, windowAt, scroller, sound = null, look = null }) {
    this.#sound = sound;
    this.#look = look;
    this.#actions = actions;
    this.#finders = finders;
    this.#page = page;
    this.#dispatch = dispatch;
    this.#click = click;
    this.#emit = emit;
    this.#windowAt = windowAt ?? ((_x, _y, el) => (el && (this.#window?.element.contains(el) || this.#keyboard?.element.contains(el)) ? el : null));
    if (scroller) this.#scroll = new AutoscrollDriver(scroller, /** @type {any} */ (page), emit);
  }

  /** The cursor element (null: none). */
  get cursor() {
    return this.#cursor;
  }

  /**
   * A new cursor look (null: the cursor's own CSS) and sound (null: silent;
   * the old one is closed), from now on.
   * @param {{ look?: CursorLook | null, sound?: DwellSound | null }} o
   */
  restyle({ look, sound }) {
    if (look !== undefined) {
      this.#look = look;
      if (this.#cursor) styleCursor(this.#cursor, look);
    }
    if (sound !== undefined) {
      this.#sound?.close();
      this.#sound = sound;
      this.#progress = 0;
    }
  }

  /** The click window's element (null: none). */
  get windowElement() {
    return this.#window?.element ?? null;
  }

  /**
   * The cursor: `given` (an element of the host's), none (false), or one
   * made here (undefined). It lets every event through.
   * @param {HTMLElement | false | undefined} given
   */
  showCursor(given) {
    if (given === false) return;
    this.#ownCursor = !(given instanceof HTMLElement);
    this.#cursor = given instanceof HTMLElement ? given : defaultCursor();
    this.#cursor.style.pointerEvents = 'none';
    if (this.#look) styleCursor(this.#cursor, this.#look);
  }

  /**
   * The click window, in `container` (or fixed at the top right of the page).
   * @param {HTMLElement} [container]
   */
  showWindow(container) {
    this.#window?.remove();
    this.#window = new ClickWindowView(this.#actions, container);
  }

  /** The on-screen keyboard (null: none). */
  get keyboard() {
    return this.#keyboard;
  }

  /**
   * The on-screen keyboard: its keys are pressed as the click window's
   * buttons are (a dwell on one is a plain click), and the click window, if
   * shown, gets a Keyboard button that opens and closes it.
   * @param {KeyboardView} view
   */
  showKeyboard(view) {
    this.#keyboard?.remove();
    this.#keyboard = view;
    this.#window?.addCommand('keyboard', 'Keyboard', () => view.toggle());
  }

  /** Shows the click window's state now (its action, a drag held). */
  updateWindow() {
    this.#window?.update();
  }

  /**
   * One frame's pointer state `s`: the cursor moved, then hover, move and
   * dwell gesture events, and the pinch's (`gesture`: its actions, or null
   * without a thumb). While `paused` only a dwell or a quick pinch on the
   * resume control acts, and nothing else hears of the cursor.
   * @param {PointerState} s
   * @param {GestureActions | null} gesture
   * @param {boolean} paused
   * @param {number} [t]  the frame's time, ms (default: now)
   */
  frame(s, gesture, paused, t = performance.now()) {
    this.#t = t;
    if (this.#sound) {
      // A tick as the ring starts to fill, a click as the dwell fires.
      if (s.click) this.#sound.click();
      else if (s.dwellProgress > 0 && this.#progress === 0) this.#sound.tick();
      this.#progress = s.dwellProgress;
    }
    const c = this.#cursor;
    if (c) {
      drawCursor(c, s, paused ? 'paused' : s.status);
      const a = this.#actions;
      const action = this.#scroll?.scrolling ? 'scrolling' : a.pressed ? 'release' : a.armed !== undefined ? 'confirm' : a.action;
      if (c.dataset.action !== action) c.dataset.action = action;
      if (gesture && c.dataset.gesture !== gesture.phase) c.dataset.gesture = gesture.phase;
    }
    if (!this.#dispatch) {
      if (s.click) this.#emit('click', { x: s.x, y: s.y, target: null, element: null, action: 'click' });
      if (gesture) this.#gesture(gesture, null);
      return;
    }
    if (paused) {
      // A dwell or a quick pinch: either presses the resume control (with
      // clicks: 'pinch' the dwell does not click, and a pinch must).
      if (s.click || gesture?.click) this.#resume(s.x, s.y);
      return;
    }
    // Hit-tested on every frame the tip is seen, so that a page that
    // changed under a still cursor gets its boundary events (a real mouse
    // does too) and a dwell acts on what is under the cursor now.
    const seen = s.status === 'tracking' || s.status === 'still';
    const el = seen ? this.#page.move(s.x, s.y) : this.#page.hover;
    this.#scroll?.frame(seen ? s.x : NaN, seen ? s.y : NaN, el, seen && this.#windowAt(s.x, s.y, el) !== null, t);
    if (s.click) this.#dwell(el, s.x, s.y);
    if (gesture) this.#gesture(gesture, el);
    this.#window?.update();
  }

  /**
   * A switch press (js/switch_driver.js) with the cursor at (x, y): what a
   * dwell completed there does (the click window's action on a target, or
   * the window's button), with `source: 'switch'`; while `paused`, a click
   * on the resume control alone.
   * @param {number} x
   * @param {number} y
   * @param {boolean} paused
   */
  switchPress(x, y, paused) {
    if (!this.#dispatch) {
      this.#emit('click', { x, y, target: null, element: null, action: 'click', source: 'switch' });
      return;
    }
    if (paused) {
      this.#resume(x, y, 'switch');
      return;
    }
    this.#dwell(elementAt(x, y), x, y, 'switch');
    this.#window?.update();
  }

  /**
   * While paused: a click on the resume control at (x, y), if it is there.
   * @param {number} x
   * @param {number} y
   * @param {'switch'} [source]
   */
  #resume(x, y, source) {
    const under = elementAt(x, y);
    // The click window's own control there first (the extension's is in a closed shadow root).
    const el = this.#windowAt(x, y, under) ?? under;
    const target = el && this.#finders.resume?.(el);
    if (!el || !target) return;
    this.#page.perform('click', el, x, y);
    this.#emit('click', { x, y, target, element: el, action: 'click', ...(source && { source }) });
  }

  /**
   * A dwell (or a switch press, `source`) completed over `el` at (x, y),
   * answered at once (the Rust ClickWindow) or, for a remote `actions`, one
   * dwell after the other.
   * @param {Element | null} el
   * @param {number} x
   * @param {number} y
   * @param {'switch'} [source]
   */
  #dwell(el, x, y, source) {
    if (this.#answering) {
      this.#answering = this.#answering.then(() => this.#dwelt(el, x, y, source)).catch(() => {});
      return;
    }
    const answer = this.#dwelt(el, x, y, source);
    if (answer) this.#answering = answer.catch(() => {}).finally(() => (this.#answering = null));
  }

  /**
   * The gesture the click window's state (Rust) makes of a dwell over `el`,
   * on a target. Off the targets nothing happens (and a chosen action is
   * kept), except a release, which lands anywhere. On a `confirm` target
   * the first dwell only arms it (a `confirm` event), the next one on it
   * acts. Returns a promise when the answer comes later.
   * @param {Element | null} el
   * @param {number} x
   * @param {number} y
   * @param {'switch'} [source]
   * @returns {Promise<void> | undefined}
   */
  #dwelt(el, x, y, source) {
    const button = this.#windowAt(x, y, el);
    // A running scroll takes its dwells first (the Rust Autoscroll says which).
    const taken = this.#scroll?.dwell(x, y, button !== null) ?? false;
    if (taken instanceof Promise) return taken.then((t) => (t ? undefined : this.#dwellOn(el, x, y, button, source)));
    return taken ? undefined : this.#dwellOn(el, x, y, button, source);
  }

  /**
   * #dwelt's gesture over `el`, the click window's `button` under the
   * cursor or null; `source` as #dwelt's.
   * @param {Element | null} el
   * @param {number} x
   * @param {number} y
   * @param {Element | null} button
   * @param {'switch'} [source]
   * @returns {Promise<void> | undefined}
   */
  #dwellOn(el, x, y, button, source) {
    const onWindow = button !== null;
    const pressed = this.#actions.pressed;
    // A release, or a scroll's start, lands on anything.
    const anywhere = pressed || (this.#scroll !== null && this.#actions.action === 'scroll');
    const target = onWindow ? button : el && (anywhere ? el : this.#finders.target(el));
    if (!target && !pressed) return;
    const guarded = onWindow || pressed || !target ? null : this.#finders.guarded(target);
    const answer = this.#actions.dwell(onWindow, guarded ? this.#guardKeys.key(guarded) : undefined);
    /** @param {ClickGesture} action */
    const act = (action) => {
      if (action === 'confirm') {
        this.#emit('confirm', { x, y, target: guarded, element: el });
        return;
      }
      if (action === 'scroll') {
        // No button: the scroll begins here, on what is under the cursor.
        this.#scroll?.begin(el, x, y, this.#t);
        return;
      }
      const on = onWindow ? button : el;
      const detail = { x, y, target, element: el, action, ...(source && { source }) };
      if (this.#click && !onWindow) this.#click(detail);
      else if (on) this.#page.perform(action, on, x, y);
      this.#emit('click', detail);
    };
    if (answer instanceof Promise) return answer.then(act);
    act(answer);
    return undefined;
  }

  /**
   * A pinch's press, release, click or wheel (js/gesture_driver.js) on
   * `el` (null: no DOM events), and its `click` or `scroll` event. A click
   * or a press acts anywhere, or only on a target when the host gave
   * `targets`, and goes to the host's `click` instead of the page when it
   * gave one; the release goes where its press went.
   * @param {GestureActions} a
   * @param {Element | null} el
   */
  #gesture(a, el) {
    if (!gestureActs(a)) return;
    const host = this.#click;
    const model = /** @type {ClickModel} */ (this.#page);
    /** @type {'click' | 'press' | 'release' | null} */
    let action = null;
    /** @type {Element | null} */
    let target = null;
    if (!this.#dispatch) {
      // No DOM: every pinch is the host's (the `click` event).
      action = a.click ? 'click' : a.press ? 'press' : a.release ? 'release' : null;
    } else if (a.click || a.press) {
      target = el && this.#finders.pinchTarget(el);
      if (target) action = a.click ? 'click' : 'press';
    } else if (a.release && this.#pinchTarget) {
      target = this.#pinchTarget;
      action = 'release';
    }
    if (a.press) this.#pinchTarget = action ? target : null;
    if (a.release) this.#pinchTarget = null;
    if (el || model.pressed) {
      const own = !host && action !== null;
      applyGesture(model, { ...a, click: own && a.click, press: own && a.press, release: own && action === 'release' }, el);
    }
    if (a.wheelDy !== 0) this.#emit('scroll', { x: a.x, y: a.y, deltaY: a.wheelDy, element: el });
    if (!action) return;
    const detail = { x: a.x, y: a.y, target, element: el, action, source: 'pinch' };
    if (host && this.#dispatch) host(detail);
    this.#emit('click', detail);
  }

  /**
   * The cursor leaves the page (a pause, a stop): a held drag (dwell or
   * pinch) is let go where the pointer is (`at()`, asked only then), then
   * the leave events.
   * @param {() => { x: number, y: number }} at
   */
  leave(at) {
    this.#pinchTarget = null;
    this.#scroll?.cancel();
    const page = this.#page;
    if ((this.#actions.cancel() || page.pressed) && page.hover && this.#dispatch) {
      const { x, y } = at();
      page.perform('release', page.hover, x, y);
    }
    page.leave();
  }

  /** Removes the click window, the keyboard, and the cursor if it was made here; closes the sound. */
  remove() {
    this.#sound?.close();
    this.#sound = null;
    this.#window?.remove();
    this.#window = null;
    this.#keyboard?.remove();
    this.#keyboard = null;
    if (this.#ownCursor) this.#cursor?.remove();
  }
}
