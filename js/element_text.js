// What <finger-mouse> (js/element.js) says: its status per state, the
// pinch's states in words, the prompt of a guarded control's first dwell,
// and its attributes read as the controller's options.

/** The status's text per state (a host replaces them with `statusText`). */
export const STATUS = Object.freeze({
  idle: 'Pointer off.',
  starting: 'Starting the camera…',
  searching: 'Looking for the marker.',
  tracking: 'Tracking: hold still on something to click it.',
  lost: 'The marker is out of sight.',
  paused: 'Paused: dwell on Resume to go on.',
  reconnecting: 'The camera went away: reconnecting…',
  stopped: 'Pointer off.',
  error: 'The pointer stopped with an error.',
});

/** The pinch's states in words (the `gesture` part, and the status once they hold). */
export const GESTURE_TEXT = Object.freeze({
  open: '',
  closing: 'Pinch closing: the pointer holds still.',
  pinched: 'Pinched: open to click, move to drag.',
  held: 'Held: move up or down to scroll, sideways to drag, open to click.',
  drag: 'Dragging: open your fingers to let go.',
  scroll: 'Scrolling: move up or down, open to stop.',
});

/** What the status says when a dwell armed a guarded control (`confirm`): its name, and what to do. */
/** @param {any} target */
export function confirmText(target) {
  const name = (target?.getAttribute?.('aria-label') || target?.textContent || target?.value || '').trim().replace(/\s+/g, ' ').slice(0, 60);
  return name ? `Dwell on “${name}” again to confirm.` : 'Dwell on it again to confirm.';
}

/** A third of the picture in words, as the person sees it (`mirrored`: the picture flipped). */
/** @param {{ column: number, row: number }} p @param {boolean} mirrored */
function placeText({ column, row }, mirrored) {
  const col = ['left', 'middle', 'right'][mirrored ? 2 - column : column];
  const r = ['upper', 'middle', 'lower'][row];
  return r === 'middle' ? (col === 'middle' ? 'middle' : col) : `${r} ${col}`;
}

/**
 * What the calibration of init=auto says while it searches (the `frame`
 * event's `calibration`), or null when it has nothing to say beyond the
 * state's text.
 * @param {import('./index.js').FingerMouseCalibration | null} c
 * @param {boolean} mirrored
 * @returns {string | null}
 */
export function calibrationText(c, mirrored) {
  if (!c) return null;
  const circle = c.circle ? ' Hold the tape still in the circle for a moment.' : '';
  if (c.kind === 'tooClose' && c.place && c.suggest) {
    const tape = c.also ? `${c.suggest} or ${c.also}` : c.suggest;
    return `Something in view (${placeText(c.place, mirrored)}) is close to the tape's colour: ${tape} tape will work better.${circle}`;
  }
  if (c.kind === 'lookAlikes') return `Other things in view have the tape's colour.${circle}`;
  if (c.kind === 'waiting') return circle ? circle.trim() : 'Marker seen: move your taped finger a little to start.';
  return null;
}

/** `thumb`'s attribute as the controller's option: false (one marker) or its colour. */
/** @param {string | null} value @returns {string | false} */
export function thumbOption(value) {
  if (value === null) return false;
  const v = value.trim().toLowerCase();
  if (v === 'off' || v === 'false' || v === 'none') return false;
  return v || 'blue';
}

/** The attributes of the dwell, its sound and the cursor's look (read by dwellAttributes). */
export const DWELL_ATTRIBUTES = Object.freeze(['dwell-time', 'dwell-radius', 'dwell-cooldown', 'sound', 'cursor-size', 'cursor-color', 'cursor-contrast']);

/**
 * The dwell attributes (`get(name)`: an attribute's value or null) as
 * FingerMouse.start() options, which check them: `dwell-time`,
 * `dwell-radius`, `dwell-cooldown` (ms, page px, ms: `pointer.dwell`),
 * `sound` (empty or 'on', 'off', or a volume from 0 to 1), `cursor-size`
 * ('small', 'medium', 'large', 'x-large' or px), `cursor-color`
 * ('#rrggbb') and `cursor-contrast` ('normal' or 'high'): `cursorStyle`.
 * @param {(name: string) => string | null} get
 * @returns {{ pointer?: { dwell: Record<string, number> }, sound?: boolean | { volume: number }, cursorStyle?: Record<string, string | number> }}
 */
export function dwellAttributes(get) {
  /** @type {ReturnType<typeof dwellAttributes>} */
  const o = {};
  /** @type {Record<string, number>} */
  const dwell = {};
  for (const [name, key] of [['dwell-time', 'timeMs'], ['dwell-radius', 'radius'], ['dwell-cooldown', 'cooldownMs']]) {
    const v = get(name);
    if (v !== null) dwell[key] = v.trim() === '' ? NaN : Number(v);
  }
  if (Object.keys(dwell).length) o.pointer = { dwell };
  const sound = get('sound')?.trim().toLowerCase();
  if (sound !== undefined) o.sound = sound === '' || sound === 'on' ? true : sound === 'off' ? false : { volume: Number(sound) };
  /** @type {Record<string, string | number>} */
  const style = {};
  const size = get('cursor-size')?.trim();
  if (size !== undefined) style.size = /^\d+$/.test(size) ? Number(size) : size;
  const color = get('cursor-color');
  if (color !== null) style.color = color.trim();
  const contrast = get('cursor-contrast');
  if (contrast !== null) style.contrast = contrast.trim();
  if (Object.keys(style).length) o.cursorStyle = style;
  return o;
}

/** Where a phase of the frame event's `gesture` detail is, in the element's words. */
/** @param {{ phase: string, frozen: boolean } | null} g @returns {import('./element.js').FingerMouseElementGesture} */
export function gestureName(g) {
  if (!g) return 'open';
  if (g.phase === 'open') return g.frozen ? 'closing' : 'open';
  return /** @type {import('./element.js').FingerMouseElementGesture} */ (g.phase);
}

