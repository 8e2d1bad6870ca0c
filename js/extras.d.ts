// Types of js/extras.js: MarkerFinder, Calibration, FittsSession, Reconnect,
// ClickWindow, Switch, Keyboard and WordList (both entry points; js/controller.d.ts, and so js/index.d.ts,
// re-export them).

import type { Box, Tracker, TrackerOptions } from './index.js';
import type { FingerMouseErrorCode } from './controller.js';

/** Marker colour for `new MarkerFinder` (all 0 to 1; default: red tape). */
export interface MarkerColor {
  hue?: number;
  hueTolerance?: number;
  minSaturation?: number;
  minValue?: number;
}

/** Finds the marker in a frame: automatic and click-to-initialise (src/tracking/marker_finder.rs). */
export class MarkerFinder {
  constructor(width: number, height: number, color?: MarkerColorOption);
  readonly width: number;
  readonly height: number;
  /**
   * A view of the finder's frame buffer in wasm memory, the same one until
   * wasm memory grows and detaches it (byteLength 0; then a new one): call
   * it before each write. `find`, `findAt` and `startTracker` throw while
   * the view it last returned is detached. Its bytes stay frame-buffer
   * memory after `free()`, so a view kept writes into no other object.
   */
  frameBuffer(): Uint8Array;
  /** The largest compact marker region (preferring one that touches skin): the window to track, or null. */
  find(): Box | null;
  /** The marker region at (or within 12 px of) pixel (x, y), or null. */
  findAt(x: number, y: number): Box | null;
  /** The tape's colour learnt from `box` round it, 'R,G,B' (for `new MarkerFinder`), or null when the box holds too little of one colour or it is this finder's already. */
  learntColor(box: Box): string | null;
  /** A new Tracker on the frame in this finder's buffer. */
  startTracker(box: Box, options?: TrackerOptions): Tracker;
  free(): void;
}

/** A marker colour: a preset, a tape's `'R,G,B'`, or a range. */
export type MarkerColorOption = 'red' | 'blue' | 'green' | string | MarkerColor;

/** A third of the picture (unmirrored): column 0 left to 2 right, row 0 top to 2 bottom. */
export interface CalibrationPlace {
  column: 0 | 1 | 2;
  row: 0 | 1 | 2;
}

/** The circle the person is asked to hold the tape in, frame px. */
export interface CalibrationCircle {
  x: number;
  y: number;
  radius: number;
}

/**
 * What a frame says about starting on the tape's colour:
 * - `'none'`: nothing of the colour in view;
 * - `'waiting'`: one region of it, not yet seen moving (lips stay still);
 * - `'clear'`: one region that moved: start on `box`;
 * - `'lookAlikes'`: `count` regions could be the tape (lips, a mug): hold the tape in the circle;
 * - `'tooClose'`: something at `place` is larger than any tape and of its colour (a shirt):
 *   `suggest` (and `also`, when the view holds next to none of it either) will work better;
 * - `'held'`: the tape filled the circle for a moment: start on `box`.
 */
export interface CalibrationVerdict {
  kind: 'none' | 'waiting' | 'clear' | 'lookAlikes' | 'tooClose' | 'held';
  box: Box | null;
  count: number | null;
  place: CalibrationPlace | null;
  suggest: 'red' | 'blue' | 'green' | null;
  also: 'red' | 'blue' | 'green' | null;
}

/**
 * Whether `init=auto` may start by itself (src/tracking/calibration.rs): it
 * looks at the frame in a `MarkerFinder`'s buffer.
 */
export class Calibration {
  constructor(width: number, height: number, color?: MarkerColorOption);
  readonly width: number;
  readonly height: number;
  /** The size of the mask `maskInto` writes (at most 160 columns). */
  readonly maskWidth: number;
  readonly maskHeight: number;
  /** The circle to hold the tape in, once asked for; else null. */
  readonly circle: CalibrationCircle | null;
  /** Looks at the frame in `finder`'s buffer (of this calibration's size). */
  see(finder: MarkerFinder): CalibrationVerdict;
  /** Writes the mask of the frame last seen into `out` (maskWidth × maskHeight × 4 bytes): `rgba` (0xRRGGBBAA) on the tape's colour, transparent elsewhere. */
  maskInto(out: Uint8ClampedArray, rgba: number): void;
  /** Forgets what it saw (no circle). */
  reset(): void;
  free(): void;
}

/** Fitts' law statistics (effective-width method) of one sequence (src/fitts.rs). */
export interface FittsSummary {
  trials: number;
  errors: number;
  errorRate: number;
  movementTimeMs: number;
  width: number;
  amplitude: number;
  id: number;
  sdX: number;
  effectiveWidth: number;
  effectiveAmplitude: number;
  effectiveId: number;
  throughput: number;
}

/** How a practice selection was made: the finger pointer's dwell or pinch, or anything else (the mouse, a touch, a key). */
export type FittsSelectedBy = 'dwell' | 'pinch' | 'mouse';

export class FittsSession {
  /** A session on targets of diameter `width` px. */
  constructor(width: number);
  /** Adds a selection made `by` a dwell, a pinch or the mouse (default 'mouse': anything but the finger pointer); returns whether it hit the target. */
  addTrial(fromX: number, fromY: number, toX: number, toY: number, selectX: number, selectY: number, timeMs: number, by?: FittsSelectedBy): boolean;
  /** Whether (x, y) lies inside the target centred at (toX, toY). */
  isHit(toX: number, toY: number, x: number, y: number): boolean;
  readonly length: number;
  /** Trials made `by` one way (all without it). */
  count(by?: FittsSelectedBy): number;
  readonly width: number;
  clear(): void;
  /** The statistics of every trial, or with `by` of those made that way alone; null before two such trials. */
  summary(by?: FittsSelectedBy): FittsSummary | null;
  /** ISO 9241-411 selection order of n targets (n + 1 entries). */
  static sequence(n: number): Uint32Array;
  /** Target centres [x0, y0, x1, y1, …] on a circle; target 0 at the top, clockwise. */
  static layout(n: number, cx: number, cy: number, diameter: number): Float64Array;
  free(): void;
}

/** `new Reconnect(config)`: the reconnection schedule's parameters (src/reconnect.rs). */
export interface ReconnectOptions {
  /** Delay before the first try, ms (0 to 600000; default 500). */
  firstDelayMs?: number;
  /** Each delay is this many times the one before (1 to 10; default 2). */
  factor?: number;
  /** No delay is longer, ms (firstDelayMs to 600000; default 4000). */
  maxDelayMs?: number;
  /** Tries in all (0 to 100; 0: no reconnection; default 4). */
  attempts?: number;
}

/**
 * When to try a camera whose video track ended again (src/reconnect.rs):
 * 0.5 s, 1 s, 2 s, 4 s by default; a withdrawn permission or a browser
 * without cameras ends it at once. The controller uses one; it is exported
 * for embedders with their own camera code.
 */
export class Reconnect {
  constructor(config?: ReconnectOptions);
  /** The track ended: the delay before try 1 (ms), or undefined when reconnection is off. */
  start(): number | undefined;
  /** The try under way failed with this error code: the delay before the next try (ms), or undefined to give up. */
  failed(code: FingerMouseErrorCode | string): number | undefined;
  /** The camera is back: idle again. */
  succeeded(): void;
  /** The number of the try scheduled or under way (1-based), 0 when idle. */
  readonly attempt: number;
  /** Tries in all. */
  readonly attempts: number;
  /** Every delay of the schedule, in order, ms. */
  schedule(): Float64Array;
  free(): void;
}

/** What a dwell does, as chosen in the click window. */
export type ClickAction = 'click' | 'double-click' | 'right-click' | 'drag' | 'scroll';
/**
 * What one dwell dispatches: an action's gesture, a drag's press and
 * release, 'confirm' (a guarded target armed: nothing is sent, the next
 * dwell on it acts) or 'scroll' (no button: an autoscroll begins there).
 */
export type ClickGesture = 'click' | 'double-click' | 'right-click' | 'press' | 'release' | 'confirm' | 'scroll';

/**
 * Which gesture each dwell makes (src/pointer/click_window.rs): a plain click
 * until another action is chosen; a dwell on the click window itself is a
 * plain click and uses nothing up; a drag presses on one dwell and releases
 * on the next, wherever it is; not sticky (default), a used action returns
 * to 'click'. A guarded target (`guard`, a key the caller keeps per element,
 * such as a form's submit button) acts on the second dwell on it: the first
 * arms it ('confirm'); a dwell elsewhere or cancel() disarms it.
 * FingerMouse holds one (`fm.actions`).
 */
export class ClickWindow {
  constructor(options?: { sticky?: boolean });
  readonly action: ClickAction;
  readonly sticky: boolean;
  /** Whether a drag holds the button (the next dwell releases it). */
  readonly pressed: boolean;
  /** Chooses the next dwells' action; false (nothing changes) while a drag holds the button. */
  choose(action: ClickAction): boolean;
  /** The key of the guarded target the last dwell armed, or undefined. */
  readonly armed: number | undefined;
  /** A dwell completed, on the click window or elsewhere (on a guarded target: its key): its gesture. */
  dwell(onWindow: boolean, guard?: number): ClickGesture;
  /** Lets go of a held button without a dwell and disarms a guarded target; whether a button was held. */
  cancel(): boolean;
  free(): void;
}

/** `new Switch(options)` and FingerMouse's `switch` option: which presses click by switch. */
export interface SwitchOptions {
  /**
   * The switch's keys by `KeyboardEvent.code` (the physical key, whatever
   * the layout): up to 16, such as `['Space', 'Enter', 'F13']`, or `'any'`
   * (default `['Space', 'Enter', 'NumpadEnter']`). A key typed into a text
   * field or pressed with Ctrl, Alt or Meta is never the switch's.
   */
  keys?: 'any' | string[];
  /** Whether a gamepad's buttons (a switch interface or pedal that appears as one) click too (default true). */
  gamepad?: boolean;
  /** The shortest time between two clicks, ms, 0 to 2000 (default 250): a press sooner clicks nothing. */
  debounceMs?: number;
}

/** What a key press is to the switch: a click now, the switch's key that clicks nothing now (held, or within the debounce), or the page's own key. */
export type SwitchPress = 'click' | 'taken' | 'page';

/**
 * Which key and gamepad button presses click (src/pointer/switch.rs): a
 * press edge once (a held key's auto-repeat and a held button never click
 * again), never a key typed into a text field or with Ctrl, Alt or Meta,
 * never two within `debounceMs`. FingerMouse holds one when `clickBy`
 * includes 'switch'.
 */
export class Switch {
  constructor(options?: SwitchOptions);
  readonly keys: 'any' | string[];
  readonly gamepad: boolean;
  readonly debounceMs: number;
  /** Whether the key `code`, pressed while typing into a text field or with a modifier, is the switch's (keep it from the page, its keyup too). */
  takes(code: string, typing: boolean, modified: boolean): boolean;
  /** A key went down at `tMs` (`repeat`: the browser's auto-repeat): what it is to the switch. */
  keyDown(code: string, repeat: boolean, typing: boolean, modified: boolean, tMs: number): SwitchPress;
  /** Gamepad `pad` (0 to 3)'s buttons at `tMs`, bit i for button i: whether a press clicks now. */
  gamepadButtons(pad: number, buttons: number, tMs: number): boolean;
  /** Gamepad `pad` went away: its buttons count as up. */
  gamepadGone(pad: number): void;
  free(): void;
}

/**
 * The options of Autoscroll (FingerMouse's `scroll` option), page CSS px
 * and ms. Defaults: deadZone 30, speed 8, maxSpeed 3000, returnMs 500,
 * edge 0 (no scroll zones), edgeMs 500.
 */
export interface AutoscrollOptions {
  /** Half the side of the square around the origin where nothing scrolls, px (0 to 500). */
  deadZone?: number;
  /** px/s of scrolling per px of offset beyond the dead zone (greater than 0, at most 100). */
  speed?: number;
  /** The fastest scroll on each axis, px/s (greater than 0, at most 20000). */
  maxSpeed?: number;
  /** How long the cursor, back within the dead zone after leaving it, stays there before the scroll ends, ms (0 to 10000). */
  returnMs?: number;
  /** The height of the scroll zones at the viewport's top and bottom edges, px (0 to 500; 0: none). */
  edge?: number;
  /** How long the cursor rests in a zone before it scrolls, ms (0 to 10000). */
  edgeMs?: number;
}

/**
 * Scrolling with one marker (src/pointer/autoscroll.rs), as a mouse's
 * autoscroll: begun where a dwell made the click window's 'scroll' gesture,
 * each frame's update gives the whole px to scroll by (stepX, stepY) from
 * the cursor's offset from that origin, on each axis: nothing within the
 * dead zone, then `speed` px/s per px beyond it, up to `maxSpeed`. It ends
 * when the cursor, having left the dead zone, is back in it for `returnMs`
 * (a dwell that then completes there is taken), on a dwell within the dead
 * zone, on a dwell on the click window, or on cancel(); a dwell beyond the
 * dead zone is taken and holds the speed. With `edge` > 0, while no scroll
 * runs, the cursor resting `edgeMs` in a band at the viewport's top or
 * bottom scrolls that way. FingerMouse holds one (`fm.autoscroll`).
 */
export class Autoscroll {
  constructor(options?: AutoscrollOptions);
  /** The options in force, every key. */
  readonly options: Required<AutoscrollOptions>;
  /** Whether a scroll runs. */
  readonly scrolling: boolean;
  /** Whether dwell() may take a dwell now: a scroll runs, or one just ended by the cursor's return (false: none is taken). */
  readonly takesDwells: boolean;
  /** Where the running scroll began, page px (undefined: none runs). */
  readonly originX: number | undefined;
  readonly originY: number | undefined;
  /** The last update's steps, whole px (right and down positive). */
  readonly stepX: number;
  readonly stepY: number;
  /** Begins a scroll at the cursor (x, y) at tMs. */
  begin(x: number, y: number, tMs: number): void;
  /** One frame: the cursor at (x, y) (NaN: not seen), the viewport `height` px tall, over the click window or not; whether anything scrolls now (stepX, stepY). */
  update(x: number, y: number, tMs: number, height: number, onWindow: boolean): boolean;
  /** A dwell completed at (x, y), on the click window or not: whether the autoscroll takes it (nothing else acts on it). */
  dwell(x: number, y: number, onWindow: boolean): boolean;
  /** Ends a running scroll; whether one ran. */
  cancel(): boolean;
  free(): void;
}

/** What a key of the on-screen keyboard is. */
export type KeyKind = 'char' | 'space' | 'backspace' | 'enter' | 'shift' | 'caps' | 'layer' | 'left' | 'right' | 'up' | 'down';

/** An arrow key's direction. */
export type Arrow = 'left' | 'right' | 'up' | 'down';

/** What a press of a key of the on-screen keyboard sends (`Keyboard.press`). */
export interface KeyPress {
  /** The KeyboardEvent's `key`: the character typed, ' ', or the key's name ('Backspace', 'ArrowLeft', …; '' for the layer key). */
  key: string;
  /** The KeyboardEvent's `code` (the US layout's physical key; '' for the layer key). */
  code: string;
  /** The InputEvent's `inputType`, or null: an arrow or a key that only changes the keyboard. */
  inputType: 'insertText' | 'deleteContentBackward' | 'insertLineBreak' | null;
  /** The character inserted (with 'insertText'), else null. */
  data: string | null;
  /** An arrow's direction, else null. */
  move: Arrow | null;
}

/**
 * The on-screen keyboard's state (src/keyboard/): QWERTY letters with a
 * one-shot shift and caps lock, a second layer of digits and symbols, space,
 * backspace, enter and the arrows on both. Keys go by their index among the
 * keys shown, row by row; `<finger-mouse>` and FingerMouse (`keyboard`) draw
 * it and send the events.
 */
export class Keyboard {
  constructor();
  /** How many keys the layer shown has. */
  readonly keyCount: number;
  /** The row of each key shown, in order. */
  rows(): Uint32Array;
  /** What key `i` is. */
  kind(i: number): KeyKind;
  /** What key `i` shows now (a letter in the case it would type). */
  label(i: number): string;
  readonly layer: 'letters' | 'symbols';
  readonly shift: boolean;
  readonly caps: boolean;
  /** Presses key `i`: what the page sends. */
  press(i: number): KeyPress;
  /** Back to the letters, shift and caps off. */
  reset(): void;
  /** Where a keyboard `height` px tall goes for a field from `top` to `bottom` in a viewport `viewportHeight` px tall: the side that leaves it uncovered (by the field's middle when both or neither do). */
  static placement(top: number, bottom: number, viewportHeight: number, height: number): 'top' | 'bottom';
  /** Where an arrow moves the caret of a plain-text field holding `text` from `caret` (UTF-16 code units, as `selectionStart`). */
  static caretAfter(text: string, caret: number, arrow: Arrow): number;
  free(): void;
}

/** A word that completes the word being typed, and the text choosing it inserts (its letters after those typed, and a space). */
export interface Suggestion {
  word: string;
  insert: string;
}

/**
 * Words and their counts for word prediction (src/keyboard/word_list.rs):
 * one `word count` a line (empty lines and lines starting with # skipped),
 * matched case-blind. Throws on a line that is not `word count`, a word
 * listed twice, or an empty list.
 */
export class WordList {
  constructor(text: string);
  /** The number of words. */
  readonly size: number;
  /** Up to `count` (0 to 10) words completing the word before the caret, given the text `before` it, the most frequent first. */
  predict(before: string, count: number): Suggestion[];
  free(): void;
}
