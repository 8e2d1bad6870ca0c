// The page's single-key shortcuts (WCAG 2.1.4, "Character Key Shortcuts"):
// each can be remapped or left without a key, all can be turned off, and a
// modifier can be required. Which keys the page binds is the page's own
// user-interface choice, made on KeyboardEvent key names the core and the
// package never see, so it lives here rather than in Rust; it is plain code
// without the DOM, tested with node --test (tests/js/shortcuts.test.mjs).

/** The page's shortcut actions, with what the settings call them. */
export const SHORTCUT_ACTIONS = Object.freeze({
  pause: 'Pause or resume the pointer',
  reacquire: 'Re-acquire the marker',
  demo: 'Start the demo',
});

/** The keys out of the box. */
export const DEFAULT_SHORTCUT_KEYS = Object.freeze({ pause: ' ', reacquire: 'r', demo: 'd' });

/** The modifiers a shortcut can require: none, Alt + Shift, Ctrl + Alt. */
export const SHORTCUT_MODIFIERS = Object.freeze({ '': 'No other key', 'alt-shift': 'Alt + Shift', 'ctrl-alt': 'Ctrl + Alt' });

/**
 * Reads what a person typed as a key: one character (letters as lower
 * case), 'Space' (or a space) for the space bar, or nothing for no key.
 * Returns `{ key }` (key '' for none) or `{ error }` saying what is allowed.
 */
export function parseShortcutKey(text) {
  const t = String(text ?? '');
  if (t === '') return { key: '' };
  if (t === ' ' || t.trim().toLowerCase() === 'space') return { key: ' ' };
  if (/\p{C}/u.test(t)) return { error: 'that is not a key that types a character: type a letter, digit or sign, or Space' };
  const s = t.trim();
  if ([...s].length !== 1) return { error: `"${t}" is not one key: type a single letter, digit or sign, or Space (empty: no key)` };
  return { key: s.toLowerCase() };
}

/** How a key is shown: 'Space' for the space bar, letters in upper case, '' for none. */
export function keyLabel(key) {
  return key === ' ' ? 'Space' : key.toUpperCase();
}

/**
 * Checks a whole map {action: key} (each key as parseShortcutKey gives it):
 * every action known, every key one character or '' (none), no key on two
 * actions. Returns `{ keys }` (a full map, defaults for missing actions) or
 * `{ error }` naming the conflict.
 */
export function checkShortcutKeys(map) {
  if (map === null || typeof map !== 'object') return { error: 'the shortcut keys must be an object of action → key' };
  const keys = { ...DEFAULT_SHORTCUT_KEYS };
  for (const [action, key] of Object.entries(map)) {
    if (!(action in SHORTCUT_ACTIONS)) return { error: `"${action}" is not a shortcut; they are ${Object.keys(SHORTCUT_ACTIONS).join(', ')}` };
    const p = parseShortcutKey(key);
    if (p.error) return { error: `${SHORTCUT_ACTIONS[action]}: ${p.error}` };
    keys[action] = p.key;
  }
  const owner = new Map();
  for (const [action, key] of Object.entries(keys)) {
    if (!key) continue;
    const other = owner.get(key);
    if (other) return { error: conflict(key, other, action) };
    owner.set(key, action);
  }
  return { keys };
}

/** Sets `action`'s key in `keys` from typed `text`: `{ keys }` (a new map) or `{ error }`, the map unchanged. */
export function remapShortcut(keys, action, text) {
  if (!(action in SHORTCUT_ACTIONS)) return { error: `"${action}" is not a shortcut; they are ${Object.keys(SHORTCUT_ACTIONS).join(', ')}` };
  const p = parseShortcutKey(text);
  if (p.error) return { error: `${SHORTCUT_ACTIONS[action]}: ${p.error}` };
  // The conflict is named from the side of the action being changed.
  const other = p.key && Object.keys(keys).find((a) => a !== action && keys[a] === p.key);
  if (other) return { error: conflict(p.key, other, action) };
  return checkShortcutKeys({ ...keys, [action]: p.key });
}

const conflict = (key, owner, action) =>
  `${keyLabel(key)} is already the key for "${SHORTCUT_ACTIONS[owner]}": choose another key for "${SHORTCUT_ACTIONS[action]}", or clear that one first`;

/** Whether `modifier` is one of SHORTCUT_MODIFIERS' keys. */
export const isShortcutModifier = (modifier) => Object.hasOwn(SHORTCUT_MODIFIERS, modifier);

/**
 * The action a keydown stands for, or null: `e` has key, code, altKey,
 * ctrlKey, metaKey and shiftKey (a KeyboardEvent, or a plain object in
 * tests). The modifiers must be exactly those asked for (Shift free without
 * one). With a modifier the physical key (`code`) is matched too, since
 * Alt changes the character some layouts type (Option+R is ® on a Mac).
 */
export function shortcutFor(e, keys, modifier = '') {
  const want = { '': [false, false], 'alt-shift': [true, false], 'ctrl-alt': [true, true] }[modifier];
  if (!want || e.metaKey || e.altKey !== want[0] || e.ctrlKey !== want[1]) return null;
  if (modifier === 'alt-shift' && !e.shiftKey) return null;
  const typed = e.key === ' ' ? ' ' : String(e.key ?? '').toLowerCase();
  const physical = modifier ? codeKey(e.code) : null;
  for (const [action, key] of Object.entries(keys)) {
    if (key && (key === typed || key === physical)) return action;
  }
  return null;
}

/** The character a physical key types without modifiers on a US layout (KeyR → 'r', Digit1 → '1', Space → ' '), else null. */
function codeKey(code) {
  if (code === 'Space') return ' ';
  const m = /^(?:Key([A-Z])|Digit(\d))$/.exec(code ?? '');
  return m ? (m[1] ?? m[2]).toLowerCase() : null;
}
