// The click model: what the finger-mouse cursor sends to the page, as a
// mouse would (the Pointer Events and UI Events specifications), browsers
// only. Which gesture a dwell makes is decided in Rust (ClickWindow,
// src/pointer/click_window.rs); this module decides which element gets it
// and sends the events:
//
//   arrival   pointerout, pointerleave…, mouseout, mouseleave… (the element
//             left), then pointerover, pointerenter…, mouseover, mouseenter…
//             (enter events on every ancestor newly under the cursor,
//             outermost first; leave events innermost first)
//   moving    pointermove (button −1), mousemove (button 0); buttons 0, or
//             1 while a drag holds the button
//   click     pointerdown (button 0, buttons 1), mousedown, focus moved as a
//             real click moves it, pointerup (buttons 0), mouseup, click
//   double    click twice (detail 1, 2), then dblclick
//   right     pointerdown/mousedown (button 2, buttons 2), focus,
//             contextmenu, pointerup, mouseup, auxclick
//   drag      press: pointerdown, mousedown, focus; release on a later
//             dwell: pointerup, mouseup, then click on the nearest common
//             ancestor of where it was pressed and released
//
// Every event is a PointerEvent (pointer*, click, auxclick, contextmenu) or
// a MouseEvent (mouse*, dblclick) with pointerId 1, pointerType 'mouse',
// isPrimary true, clientX/Y at the cursor, and carries the marker that
// isFingerMouseEvent(e) reads. A cancelled pointerdown suppresses mousedown
// and mouseup (the click still comes); a cancelled mousedown keeps focus
// where it is. Hit testing goes through open shadow roots (a closed one
// stops at its host). The browser's own activation behaviour does the
// rest: a label's click toggles and focuses its control, a link follows.
// What synthetic events cannot do (open a native <select> picker, type,
// start a native HTML drag and drop) is done as far as it can be: a dwell
// on a <select> focuses it and steps to its next option (input and change
// events); a text field is focused, ready for an on-screen keyboard.
//
// The pinch (js/gesture_driver.js) holds the button down across moves, which
// a dwell drag does too: while it is down, a press on an <input type=range>
// sets its value from the cursor's place along it (right to left in an rtl
// one, snapped to its step), as a real press on its track does, and so does each
// move (input events; change on the release); a press elsewhere starts a
// text selection at the caret under the cursor (unless the pointerdown or
// mousedown was cancelled or the text is user-select: none) and each move
// extends it. wheel(el, x, y, deltaY, deltaX) sends a WheelEvent and, unless
// it is cancelled, scrolls the nearest element under the cursor that can
// scroll that way (else the page), as a wheel does.

/** What a real click can focus (disabled controls excepted). */
const FOCUSABLE = [
  'a[href]',
  'area[href]',
  'button',
  'input:not([type=hidden])',
  'select',
  'textarea',
  'iframe',
  'summary',
  '[tabindex]',
  '[contenteditable]:not([contenteditable=false])',
  'audio[controls]',
  'video[controls]',
].join(', ');

/** The mouse's pointerId in Chromium and Firefox: capture calls on it do not throw. */
const POINTER_ID = 1;

/**
 * Whether an event says it was sent by a FingerMouse cursor rather than the
 * mouse: an untrusted event (`isTrusted` false) with the cursor's own
 * `fingerMouse` property. A hint, not proof: any script of the page can
 * make such an event too. A property inherited from a prototype
 * (`Event.prototype.fingerMouse = true`) does not count, and a real mouse's
 * events are trusted, so they never pass.
 */
export function isFingerMouseEvent(e) {
  if (e === null || typeof e !== 'object' || e.isTrusted !== false) return false;
  return Object.getOwnPropertyDescriptor(e, 'fingerMouse')?.value === true;
}

/** The deepest element at client (x, y), through open shadow roots; null off the page. */
export function elementAt(x, y, root = document) {
  let el = root.elementFromPoint(x, y);
  while (el?.shadowRoot) {
    const inner = el.shadowRoot.elementFromPoint(x, y);
    if (!inner || inner === el) break;
    el = inner;
  }
  return el;
}

/** The parent in the composed (flat) tree: the slot, the parent, or the shadow host. */
function parentOf(n) {
  return n.assignedSlot ?? n.parentElement ?? (n.parentNode instanceof ShadowRoot ? n.parentNode.host : null);
}

/** `el` and its composed ancestors, innermost first. */
function ancestors(el) {
  const a = [];
  for (let n = el; n; n = parentOf(n)) a.push(n);
  return a;
}

/** The first of `el` and its composed ancestors that passes `test`, or null. */
export function closestComposed(el, test) {
  for (let n = el; n; n = parentOf(n)) if (test(n)) return n;
  return null;
}

/** The element that has focus, inside shadow roots too. */
function deepActive() {
  let a = document.activeElement;
  while (a?.shadowRoot?.activeElement) a = a.shadowRoot.activeElement;
  return a;
}

const focusable = (n) => (n.matches(FOCUSABLE) && !n.matches(':disabled')) || n.shadowRoot?.delegatesFocus === true;

/** Marks an event as the cursor's (isFingerMouseEvent). */
function mark(e) {
  Object.defineProperty(e, 'fingerMouse', { value: true });
  return e;
}

/**
 * The DOM side of the cursor: hover and move events as it goes, and the
 * events of each gesture (the names ClickWindow.dwell returns) on an element.
 */
export class ClickModel {
  #hoverClass;
  /** @type {Element | null} */
  #hover = null;
  // The hovered element and its composed ancestors when it was entered.
  /** @type {Element[]} */
  #chain = [];
  #x = NaN;
  #y = NaN;
  #buttons = 0;
  // Where a drag pressed, and whether its mouse events were suppressed.
  /** @type {Element | null} */
  #pressed = null;
  #mouseEvents = true;
  // While the button is down: the range input it moves, or where a text
  // selection started.
  /** @type {HTMLInputElement | null} */
  #range = null;
  #rangeFrom = '';
  /** @type {{ node: Node, offset: number } | null} */
  #selectFrom = null;

  /**
   * `hoverClass`: the class the hovered element gets (default 'fm-hover',
   * the stand-in for `:hover`); null: none (the page sees no class).
   */
  /** @param {{ hoverClass?: string | null }} [options] */
  constructor({ hoverClass = 'fm-hover' } = {}) {
    this.#hoverClass = hoverClass;
  }

  /** The element under the cursor at the last move(), or null. */
  get hover() {
    return this.#hover;
  }

  /** Whether a drag holds the button. */
  get pressed() {
    return this.#pressed !== null;
  }

  /** The element a held button was pressed on, or null. */
  get pressedElement() {
    return this.#pressed;
  }

  /**
   * The cursor is at client (x, y): boundary events when the element under
   * it changed (the page may have changed under a still cursor), move events
   * when it moved. Returns the element under it.
   */
  move(x, y) {
    const el = elementAt(x, y);
    if (el !== this.#hover) this.#enter(el, x, y);
    if (el && (x !== this.#x || y !== this.#y) && !Number.isNaN(this.#x)) {
      const b = this.#buttons;
      this.#pointer(el, 'pointermove', x, y, { button: -1, buttons: b });
      if (this.#mouseEvents || !b) this.#mouse(el, 'mousemove', x, y, { button: 0, buttons: b });
      if (this.#pressed) this.#dragTo(x, y);
    }
    this.#x = x;
    this.#y = y;
    return el;
  }

  /** The cursor left the page (stopped): leave events on what it was over. */
  leave() {
    if (this.#hover) this.#enter(null, this.#x, this.#y);
    this.#x = this.#y = NaN;
  }

  /** Sends `gesture` ('click', 'double-click', 'right-click', 'press', 'release') to `el` at (x, y). */
  perform(gesture, el, x, y) {
    if (gesture === 'release') return this.#release(el, x, y);
    if (gesture === 'press') return this.#press(el, x, y, 0, 1);
    if (gesture === 'right-click') {
      this.#press(el, x, y, 2, 1);
      this.#pointer(el, 'contextmenu', x, y, { button: 2, buttons: 2, detail: 0 });
      this.#up(el, x, y, 2, 1);
      this.#pointer(el, 'auxclick', x, y, { button: 2, buttons: 0, detail: 1 });
      return;
    }
    const clicks = gesture === 'double-click' ? 2 : 1;
    for (let detail = 1; detail <= clicks; detail++) {
      this.#press(el, x, y, 0, detail);
      this.#up(el, x, y, 0, detail);
      this.#click(el, x, y, detail);
    }
    if (clicks === 2) this.#mouse(el, 'dblclick', x, y, { button: 0, buttons: 0, detail: 2 });
  }

  #press(el, x, y, button, detail) {
    const buttons = button === 2 ? 2 : 1;
    const down = this.#pointer(el, 'pointerdown', x, y, { button, buttons, detail: 0 });
    this.#mouseEvents = !down.defaultPrevented;
    let focus = true;
    if (this.#mouseEvents) focus = !this.#mouse(el, 'mousedown', x, y, { button, buttons, detail }).defaultPrevented;
    if (focus) this.#focus(el);
    this.#buttons = buttons;
    if (button === 0 && detail === 1) this.#pressed = el;
    if (button === 0 && focus) this.#startDrag(el, x, y);
  }

  /**
   * Sends a wheel event (deltaY, and deltaX if given, page px, deltaMode 0)
   * to `el` at (x, y) and, unless it is cancelled, scrolls the nearest
   * element there that can scroll that way (else the page). Returns what
   * scrolled, or null.
   */
  wheel(el, x, y, deltaY, deltaX = 0) {
    const e = new WheelEvent('wheel', { ...init('wheel', x, y, { button: 0, buttons: this.#buttons }), deltaX, deltaY, deltaZ: 0, deltaMode: 0 });
    el.dispatchEvent(mark(e));
    if (e.defaultPrevented) return null;
    const s = closestComposed(el, (n) => canScroll(n, deltaY) || canScrollX(n, deltaX)) ?? document.scrollingElement;
    s?.scrollBy({ top: deltaY, left: deltaX, behavior: 'instant' });
    return s ?? null;
  }

  /** The button went down on `el` (not cancelled): a range takes the value at x, else a text selection starts. */
  #startDrag(el, x, y) {
    const range = closestComposed(el, isRange);
    if (range) {
      this.#range = range;
      this.#rangeFrom = range.value;
      setRange(range, x);
      return;
    }
    const caret = caretAt(x, y);
    if (!caret || getComputedStyle(el).userSelect === 'none') return;
    this.#selectFrom = caret;
    getSelection()?.collapse(caret.node, caret.offset);
  }

  /** A move with the button down: the range follows x, or the selection extends to the caret. */
  #dragTo(x, y) {
    if (this.#range) {
      setRange(this.#range, x);
      return;
    }
    const from = this.#selectFrom;
    const to = from && caretAt(x, y);
    if (to) getSelection()?.setBaseAndExtent(from.node, from.offset, to.node, to.offset);
  }

  #up(el, x, y, button, detail) {
    this.#buttons = 0;
    this.#pointer(el, 'pointerup', x, y, { button, buttons: 0, detail: 0 });
    if (this.#mouseEvents) this.#mouse(el, 'mouseup', x, y, { button, buttons: 0, detail });
    this.#mouseEvents = true;
    this.#pressed = null;
    const range = this.#range;
    if (range && range.value !== this.#rangeFrom) range.dispatchEvent(mark(new Event('change', { bubbles: true })));
    this.#range = null;
    this.#selectFrom = null;
  }

  #release(el, x, y) {
    const from = this.#pressed;
    this.#up(el, x, y, 0, 1);
    // The click goes to the nearest common ancestor of press and release.
    const up = new Set(ancestors(el));
    const target = from?.isConnected ? closestComposed(from, (n) => up.has(n)) : el;
    if (target) this.#click(target, x, y, 1);
  }

  /** The click, and for a <select> (which no synthetic click opens) a step to its next option. */
  #click(el, x, y, detail) {
    const click = this.#pointer(el, 'click', x, y, { button: 0, buttons: 0, detail });
    const select = closestComposed(el, (n) => n instanceof HTMLSelectElement);
    if (!click.defaultPrevented && select && !select.multiple && select.size <= 1 && !select.disabled) stepSelect(select);
  }

  /** Focus as a real press moves it: the nearest focusable composed ancestor, else none. */
  #focus(el) {
    const f = closestComposed(el, focusable);
    if (f) {
      if (deepActive() !== f) f.focus({ focusVisible: false });
    } else {
      /** @type {HTMLElement | null} */ (deepActive())?.blur?.();
    }
  }

  /** Leaves the hovered element for `el` (or null). */
  #enter(el, x, y) {
    const from = this.#hover;
    const next = el ? ancestors(el) : [];
    const keep = new Set(next);
    if (from) {
      if (this.#hoverClass) from.classList.remove(this.#hoverClass);
      const left = this.#chain.filter((n) => !keep.has(n) && n.isConnected);
      const o = { button: -1, buttons: this.#buttons, related: el };
      if (from.isConnected) this.#pointer(from, 'pointerout', x, y, o);
      for (const n of left) this.#pointer(n, 'pointerleave', x, y, o);
      const m = { ...o, button: 0 };
      if (from.isConnected) this.#mouse(from, 'mouseout', x, y, m);
      for (const n of left) this.#mouse(n, 'mouseleave', x, y, m);
    }
    const had = new Set(this.#chain);
    this.#hover = el;
    this.#chain = next;
    if (!el) return;
    const entered = next.filter((n) => !had.has(n)).reverse();
    const o = { button: -1, buttons: this.#buttons, related: from?.isConnected ? from : null };
    this.#pointer(el, 'pointerover', x, y, o);
    for (const n of entered) this.#pointer(n, 'pointerenter', x, y, o);
    const m = { ...o, button: 0 };
    this.#mouse(el, 'mouseover', x, y, m);
    for (const n of entered) this.#mouse(n, 'mouseenter', x, y, m);
    if (this.#hoverClass) el.classList.add(this.#hoverClass);
  }

  #pointer(el, type, x, y, o) {
    const e = new PointerEvent(type, {
      ...init(type, x, y, o),
      pointerId: POINTER_ID,
      pointerType: 'mouse',
      isPrimary: true,
      width: 1,
      height: 1,
      pressure: o.buttons ? 0.5 : 0,
    });
    el.dispatchEvent(mark(e));
    return e;
  }

  #mouse(el, type, x, y, o) {
    const e = new MouseEvent(type, init(type, x, y, o));
    el.dispatchEvent(mark(e));
    return e;
  }
}

/** The fields every event of the cursor shares. Enter and leave events neither bubble nor cross shadow roots. */
function init(type, x, y, o) {
  const boundary = type.endsWith('enter') || type.endsWith('leave');
  return {
    bubbles: !boundary,
    cancelable: !boundary,
    composed: !boundary,
    clientX: x,
    clientY: y,
    screenX: x + (globalThis.screenX ?? 0),
    screenY: y + (globalThis.screenY ?? 0),
    button: o.button,
    buttons: o.buttons,
    detail: o.detail ?? 0,
    relatedTarget: o.related ?? null,
    view: window,
  };
}

/** Whether `n` can scroll vertically by `dy` (not 0; its overflow lets it, and it is not at that end). */
function canScroll(n, dy) {
  if (dy === 0 || !(n instanceof Element) || n.scrollHeight <= n.clientHeight) return false;
  const o = getComputedStyle(n).overflowY;
  if (o !== 'auto' && o !== 'scroll' && o !== 'overlay') return false;
  return dy < 0 ? n.scrollTop > 0 : Math.ceil(n.scrollTop + n.clientHeight) < n.scrollHeight;
}

/** Whether `n` can scroll horizontally by `dx` (not 0; its overflow lets it, and it is not at that end). */
function canScrollX(n, dx) {
  if (dx === 0 || !(n instanceof Element) || n.scrollWidth <= n.clientWidth) return false;
  const o = getComputedStyle(n).overflowX;
  if (o !== 'auto' && o !== 'scroll' && o !== 'overlay') return false;
  return dx < 0 ? Math.abs(n.scrollLeft) > 0 : Math.ceil(Math.abs(n.scrollLeft) + n.clientWidth) < n.scrollWidth;
}

/** The caret position at client (x, y) as {node, offset}, or null. */
function caretAt(x, y) {
  const p = document.caretPositionFromPoint?.(x, y);
  if (p?.offsetNode) return { node: p.offsetNode, offset: p.offset };
  const r = document.caretRangeFromPoint?.(x, y);
  return r ? { node: r.startContainer, offset: r.startOffset } : null;
}

const isRange = (n) => n instanceof HTMLInputElement && n.type === 'range' && !n.disabled;

/**
 * Sets a range input from client x along it (left to right, or right to
 * left in an rtl one), as the browser does for a press on its track; the
 * value snaps to its step. An input event when it changed.
 */
function setRange(input, x) {
  const r = input.getBoundingClientRect();
  if (!(r.width > 0)) return;
  let f = Math.min(1, Math.max(0, (x - r.left) / r.width));
  if (getComputedStyle(input).direction === 'rtl') f = 1 - f;
  const min = Number.parseFloat(input.min);
  const max = Number.parseFloat(input.max);
  const lo = Number.isFinite(min) ? min : 0;
  const hi = Number.isFinite(max) ? max : 100;
  const before = input.value;
  input.value = String(lo + f * Math.max(0, hi - lo));
  if (input.value !== before) input.dispatchEvent(mark(new Event('input', { bubbles: true, composed: true })));
}

/** Selects the next enabled option of `select` (wrapping), with input and change events. */
export function stepSelect(select) {
  const n = select.options.length;
  for (let k = 1; k <= n; k++) {
    const i = (select.selectedIndex + k) % n;
    if (select.options[i].disabled) continue;
    if (i === select.selectedIndex) return;
    select.selectedIndex = i;
    select.dispatchEvent(mark(new Event('input', { bubbles: true, composed: true })));
    select.dispatchEvent(mark(new Event('change', { bubbles: true })));
    return;
  }
}
