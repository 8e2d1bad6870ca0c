// The cursor's look for low vision (private to the package; no DOM but
// styleCursor's element): its size, colour and contrast, checked once here
// for FingerMouse's `cursorStyle` option, the page's settings and the
// extension's, and given to a cursor element as CSS custom properties
// (--fm-cursor-size, --fm-cursor-color, --fm-cursor-outline) that its CSS
// reads: set once, not per frame, and never new DOM.

/** The named sizes, px across. */
export const CURSOR_SIZES = Object.freeze({ small: 24, medium: 36, large: 56, 'x-large': 80 });
/** A size in px: from this… */
export const CURSOR_SIZE_MIN = 12;
/** …to this. */
export const CURSOR_SIZE_MAX = 128;
/** The outline's width, px, for each contrast. */
const OUTLINE = Object.freeze({ normal: 3, high: 6 });

/**
 * The look as a cursor takes it.
 * @typedef {object} CursorLook
 * @property {number | null} size  px across (null: the cursor's own)
 * @property {string | null} color  '#rrggbb' (null: the cursor's own)
 * @property {'normal' | 'high'} contrast
 */

/**
 * Checks `cursorStyle` ({ size, color, contrast }, each optional) and
 * returns its look; throws a TypeError naming the key (`name.size`, …).
 * @param {unknown} style
 * @param {string} [name]  the option's name in messages
 * @returns {CursorLook}
 */
export function cursorLook(style, name = 'cursorStyle') {
  if (style === null || typeof style !== 'object') throw new TypeError(`${name} must be an object { size, color, contrast }`);
  for (const k of Object.keys(style)) {
    if (k !== 'size' && k !== 'color' && k !== 'contrast') throw new TypeError(`${name}.${k} is not a cursor style; they are size, color, contrast`);
  }
  const { size = null, color = null, contrast = 'normal' } = /** @type {Record<string, any>} */ (style);
  const sizes = Object.keys(CURSOR_SIZES).map((s) => `'${s}'`).join(', ');
  /** @type {number | null} */
  let px = null;
  if (size === null) px = null;
  else if (typeof size === 'string' && Object.hasOwn(CURSOR_SIZES, size)) px = CURSOR_SIZES[/** @type {keyof typeof CURSOR_SIZES} */ (size)];
  else if (typeof size === 'number' && Number.isInteger(size) && size >= CURSOR_SIZE_MIN && size <= CURSOR_SIZE_MAX) px = size;
  else throw new TypeError(`${name}.size must be ${sizes} or a whole number of px from ${CURSOR_SIZE_MIN} to ${CURSOR_SIZE_MAX}`);
  if (color !== null && (typeof color !== 'string' || !/^#[0-9a-f]{6}$/i.test(color))) throw new TypeError(`${name}.color must be a colour as '#rrggbb' (such as '#ffcc00')`);
  if (contrast !== 'normal' && contrast !== 'high') throw new TypeError(`${name}.contrast must be 'normal' or 'high'`);
  return { size: px, color: color === null ? null : color.toLowerCase(), contrast };
}

/**
 * The page's and the extension's cursor settings (`cursorSize`, '' for the
 * cursor's own; `cursorColor`, '' likewise; `cursorContrast`) as the
 * `cursorStyle` option, unchecked.
 * @param {{ cursorSize?: unknown, cursorColor?: unknown, cursorContrast?: unknown }} s
 */
export function styleOfSettings(s) {
  return { contrast: s.cursorContrast, ...(s.cursorSize ? { size: s.cursorSize } : {}), ...(s.cursorColor ? { color: s.cursorColor } : {}) };
}

/**
 * Gives `cursor` the look: its custom properties and `data-contrast`
 * (null: none of them, the cursor's own look).
 * @param {HTMLElement} cursor
 * @param {CursorLook | null} look
 */
export function styleCursor(cursor, look) {
  if (!look) {
    for (const p of ['--fm-cursor-size', '--fm-cursor-outline', '--fm-cursor-color']) cursor.style.removeProperty(p);
    delete cursor.dataset.contrast;
    return;
  }
  if (look.size) cursor.style.setProperty('--fm-cursor-size', `${look.size}px`);
  else cursor.style.removeProperty('--fm-cursor-size');
  cursor.style.setProperty('--fm-cursor-outline', `${OUTLINE[look.contrast]}px`);
  if (look.color) cursor.style.setProperty('--fm-cursor-color', look.color);
  else cursor.style.removeProperty('--fm-cursor-color');
  cursor.dataset.contrast = look.contrast;
}
