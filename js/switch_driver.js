// The switch on the page (browsers only; private to the package): the
// keys and gamepad buttons of a switch interface or foot pedal, read here
// and judged by the Rust Switch (src/pointer/switch.rs: which key, the
// press edge, the debounce). A press that clicks calls `press()`, which the
// controller sends down the dwell's own path (DomDriver.switchPress), so
// that the click window's action (double, right, a drag's press and
// release) is the switch's too.
//
// A key is the switch's only when it is not typed into a text field and not
// pressed with Ctrl, Alt or Meta; the switch's keys are kept from the page
// (their default action and the page's listeners: a Space that would
// scroll, press a focused button or pause the page's own pointer does
// none of that). Synthetic key events (the page's own, not the person's)
// are never the switch.

/** @import { Switch } from './extras.js' */

/** The input types a key types into (the rest, buttons, boxes and ranges, take no text). */
const TEXT_INPUTS = new Set(['text', 'search', 'email', 'url', 'tel', 'password', 'number', 'date', 'datetime-local', 'month', 'time', 'week']);

/**
 * Whether a key pressed with the focus on `el` (the event's composed
 * target) types into it: a text input, a textarea, a select, or
 * contenteditable.
 * @param {EventTarget | undefined} el
 */
export function typingInto(el) {
  if (el instanceof HTMLInputElement) return TEXT_INPUTS.has(el.type);
  return el instanceof HTMLTextAreaElement || el instanceof HTMLSelectElement || (el instanceof HTMLElement && el.isContentEditable);
}

/**
 * A gamepad's buttons held, one bit a button (bit i: button i; the first 32),
 * 0 for no pad or one that went away.
 * @param {Gamepad | null | undefined} pad
 */
export function gamepadBits(pad) {
  if (!pad?.connected) return 0;
  let bits = 0;
  const buttons = pad.buttons;
  for (let b = 0; b < buttons.length && b < 32; b++) if (buttons[b].pressed) bits |= 1 << b;
  return bits >>> 0;
}

/** The keys and gamepads of a Switch, while attached. */
export class SwitchDriver {
  #switch;
  #press;
  /** @param {KeyboardEvent} e */
  #onKey = (e) => {
    if (!e.isTrusted) return;
    const typing = typingInto(e.composedPath()[0]);
    const modified = e.ctrlKey || e.altKey || e.metaKey;
    if (e.type === 'keyup') {
      if (!this.#switch.takes(e.code, typing, modified)) return;
    } else {
      const press = this.#switch.keyDown(e.code, e.repeat, typing, modified, e.timeStamp);
      if (press === 'page') return;
      if (press === 'click') this.#press();
    }
    e.preventDefault();
    e.stopPropagation();
  };
  /** Which gamepad slots had a pad at the last poll, one bit a slot. */
  #pads = 0;

  /**
   * @param {Switch} sw  which presses click
   * @param {() => void} press  a press that clicks
   */
  constructor(sw, press) {
    this.#switch = sw;
    this.#press = press;
  }

  /** Listens for the switch's keys (first of all the page's listeners: on the window, capturing). */
  attach() {
    addEventListener('keydown', this.#onKey, true);
    addEventListener('keyup', this.#onKey, true);
  }

  /** Stops listening. */
  detach() {
    removeEventListener('keydown', this.#onKey, true);
    removeEventListener('keyup', this.#onKey, true);
  }

  /**
   * One frame's poll of the gamepads (none, or no Gamepad API: nothing):
   * each pad's buttons as bits, a press edge clicks. Allocates nothing
   * beyond the array the browser's getGamepads() returns.
   * @param {number} tMs
   */
  poll(tMs) {
    if (!this.#switch.gamepad || typeof navigator.getGamepads !== 'function') return;
    const pads = navigator.getGamepads();
    let seen = 0;
    for (let i = 0; i < pads.length && i < 4; i++) {
      const pad = pads[i];
      if (!pad?.connected) continue;
      seen |= 1 << i;
      if (this.#switch.gamepadButtons(i, gamepadBits(pad), tMs)) this.#press();
    }
    const gone = this.#pads & ~seen;
    for (let i = 0; i < 4; i++) if (gone & (1 << i)) this.#switch.gamepadGone(i);
    this.#pads = seen;
  }
}
