// The page's shortcut keys (www/app.js): the settings panel that turns
// them on or off, remaps them and sets the modifier they need, and the keys
// in words. Which key does what, and the checks of a new mapping, are
// www/shortcuts.js's.

import { DEFAULT_SHORTCUT_KEYS, SHORTCUT_ACTIONS, isShortcutModifier, keyLabel, remapShortcut } from './shortcuts.js';

/** @import { Settings } from './settings.js' */

/** @param {string} id @returns {any} */
const $ = (id) => document.getElementById(id);

/**
 * The key (with its modifier) that does `action` now, or null when shortcuts are off or it has none.
 * @param {Settings} settings
 * @param {string} action
 */
export function shortcutText(settings, action) {
  const k = settings.shortcutKeys[action];
  if (!settings.shortcuts || !k) return null;
  const mod = /** @type {Record<string, string>} */ ({ '': '', 'alt-shift': 'Alt + Shift + ', 'ctrl-alt': 'Ctrl + Alt + ' })[settings.shortcutModifier];
  return `${mod}${keyLabel(k)}`;
}

/**
 * Wires the panel's fields over `settings()` (the page's settings now):
 * every change is checked, kept (`save`), and shown (show()), after which
 * `shown()` lets the page say the keys elsewhere too.
 * @param {{ settings: () => Settings, save: () => void, announce: (text: string) => void, shown: () => void }} p
 */
export function setupShortcutPanel({ settings, save, announce, shown }) {
  /** @param {string} text */
  const error = (text) => ($('key-error').textContent = text);

  /** Shows the keys now mapped: the fields and the key list. */
  const show = () => {
    const s = settings();
    const on = s.shortcuts;
    for (const action of Object.keys(SHORTCUT_ACTIONS)) {
      $(`key-${action}`).value = keyLabel(s.shortcutKeys[action]);
      $(`key-${action}`).disabled = !on;
      $(`kbd-${action}`).textContent = shortcutText(s, action) ?? 'none';
    }
    $('key-modifier').value = s.shortcutModifier;
    $('key-modifier').disabled = !on;
    shown();
  };

  for (const action of Object.keys(SHORTCUT_ACTIONS)) {
    $(`key-${action}`).addEventListener('change', (/** @type {any} */ e) => {
      const s = settings();
      const r = remapShortcut(s.shortcutKeys, action, e.target.value);
      if (r.error) {
        // Refused: the field goes back to the key in use, and the alert says why.
        error(`Not changed: ${r.error}.`);
      } else {
        error('');
        s.shortcutKeys = /** @type {Record<string, string>} */ (r.keys);
        save();
      }
      show();
    });
  }
  $('key-modifier').addEventListener('change', (/** @type {any} */ e) => {
    settings().shortcutModifier = isShortcutModifier(e.target.value) ? e.target.value : '';
    error('');
    save();
    show();
  });
  $('shortcuts').addEventListener('change', show);
  $('keys-reset').addEventListener('click', () => {
    const s = settings();
    s.shortcutKeys = { ...DEFAULT_SHORTCUT_KEYS };
    s.shortcutModifier = '';
    error('');
    save();
    show();
    announce('The shortcut keys are back to Space, R and D.');
  });
  return { show };
}
