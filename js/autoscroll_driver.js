// The autoscroll's page side (browsers only; private to the package): the
// click window's Scroll action and the scroll zones. Every decision (when a
// scroll begins and ends, how fast it goes, which dwell it takes, the zones)
// is the Rust Autoscroll's (src/pointer/autoscroll.rs), FingerMouse's own
// or, in the extension, the service worker's (extension/page_driver.js's
// RemoteScroller); this module only finds what to scroll and sends the
// wheel events there, through the page's ClickModel (js/click_model.js):
// a wheel event (deltaMode 0, page px) and, unless the page cancels it (a
// synthetic wheel event never scrolls by itself), scrollBy on the nearest
// element that can scroll that way, else the document's scrolling element.
//
// What is scrolled: during a scroll begun by a dwell, the element under the
// cursor when it began, at the origin (the scroll stays on it, as a real
// wheel's scroll latches on one scroller); in a scroll zone, the element
// under the cursor.

/** @import { ClickModel } from './click_model.js' */

/**
 * What decides the scrolling: the Rust Autoscroll's interface, whose
 * `dwell` may answer later (a remote one).
 * @typedef {object} Scroller
 * @property {boolean} scrolling
 * @property {number | undefined} originX
 * @property {number | undefined} originY
 * @property {number} stepX
 * @property {number} stepY
 * @property {(x: number, y: number, tMs: number) => void} begin
 * @property {(x: number, y: number, tMs: number, height: number, onWindow: boolean) => boolean} update
 * @property {(x: number, y: number, onWindow: boolean) => boolean | Promise<boolean>} dwell
 * @property {() => boolean} cancel
 */

/** Where the wheel events go: a ClickModel, or a stand-in with its wheel (the extension's page world). */
/** @typedef {Pick<ClickModel, 'wheel'>} WheelPage */

/** The scrolling of one marker on the page: a Scroller's steps as wheel events. */
export class AutoscrollDriver {
  #scroller;
  #page;
  #emit;
  /** The element under the cursor where the running scroll began. @type {Element | null} */
  #element = null;

  /**
   * @param {Scroller} scroller
   * @param {WheelPage} page
   * @param {(type: string, detail: any) => void} emit  hears 'scroll', each step
   */
  constructor(scroller, page, emit) {
    this.#scroller = scroller;
    this.#page = page;
    this.#emit = emit;
  }

  /** Whether a scroll runs. */
  get scrolling() {
    return this.#scroller.scrolling;
  }

  /**
   * A dwell made the click window's 'scroll' gesture over `el` at (x, y),
   * at `t` (ms): the scroll begins there, on `el`.
   * @param {Element | null} el
   * @param {number} x
   * @param {number} y
   * @param {number} t
   */
  begin(el, x, y, t) {
    this.#scroller.begin(x, y, t);
    this.#element = el;
  }

  /**
   * A dwell completed at (x, y): whether the scroll takes it (a promise
   * for a remote scroller), so that nothing else acts on it.
   * @param {number} x
   * @param {number} y
   * @param {boolean} onWindow
   */
  dwell(x, y, onWindow) {
    return this.#scroller.dwell(x, y, onWindow);
  }

  /**
   * One frame: the cursor at (x, y) (NaN: not seen) over `el`, over the
   * click window or not, at `t` (ms); the step, if any, goes to the page.
   * @param {number} x
   * @param {number} y
   * @param {Element | null} el
   * @param {boolean} onWindow
   * @param {number} t
   */
  frame(x, y, el, onWindow, t) {
    const s = this.#scroller;
    const was = s.scrolling;
    const origin = was ? { x: /** @type {number} */ (s.originX), y: /** @type {number} */ (s.originY) } : null;
    if (!s.update(x, y, t, innerHeight, onWindow)) return;
    const [dx, dy] = [s.stepX, s.stepY];
    // A running scroll stays on the element it began over; a zone's on what is under the cursor.
    const at = origin ?? { x, y };
    const on = origin ? (this.#element?.isConnected ? this.#element : null) ?? document.elementFromPoint(at.x, at.y) : el;
    if (!on) return;
    this.#page.wheel(on, at.x, at.y, dy, dx);
    this.#emit('scroll', { x: at.x, y: at.y, deltaX: dx, deltaY: dy, element: on, source: origin ? 'dwell' : 'edge' });
  }

  /** Ends a running scroll (a pause, a stop). */
  cancel() {
    this.#scroller.cancel();
    this.#element = null;
  }
}
