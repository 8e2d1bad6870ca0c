// The page's shortcut map (www/shortcuts.js): parsing what a person types as
// a key, refusing conflicts, and matching keydowns with and without a
// required modifier (WCAG 2.1.4).

import assert from 'node:assert/strict';
import { test } from 'node:test';
import { DEFAULT_SHORTCUT_KEYS, checkShortcutKeys, keyLabel, parseShortcutKey, remapShortcut, shortcutFor } from '../../www/shortcuts.js';

test('a key is one character, Space, or nothing; letters are stored in lower case', () => {
  assert.deepEqual(parseShortcutKey('R'), { key: 'r' });
  assert.deepEqual(parseShortcutKey(' x '), { key: 'x' });
  assert.deepEqual(parseShortcutKey('Space'), { key: ' ' });
  assert.deepEqual(parseShortcutKey(' '), { key: ' ' });
  assert.deepEqual(parseShortcutKey(''), { key: '' });
  assert.deepEqual(parseShortcutKey('7'), { key: '7' });
  assert.deepEqual(parseShortcutKey('é'), { key: 'é' });
  assert.match(parseShortcutKey('rr').error, /not one key/);
  assert.match(parseShortcutKey('Enter').error, /not one key/);
  assert.match(parseShortcutKey('\t').error, /not a key that types/);
  assert.equal(keyLabel(' '), 'Space');
  assert.equal(keyLabel('r'), 'R');
});

test('a key on two actions is refused, naming both; the map is otherwise kept', () => {
  const r = remapShortcut(DEFAULT_SHORTCUT_KEYS, 'demo', 'R');
  assert.match(r.error, /^R is already the key for "Re-acquire the marker": choose another key for "Start the demo"/);
  assert.equal(r.keys, undefined);
  // Named from the side of the action changed, whichever comes first.
  const g = remapShortcut(DEFAULT_SHORTCUT_KEYS, 'demo', 'g').keys;
  assert.match(remapShortcut(g, 'reacquire', 'G').error, /^G is already the key for "Start the demo": choose another key for "Re-acquire the marker"/);
  assert.match(remapShortcut(g, 'jump', 'j').error, /"jump" is not a shortcut/);
  // The same key again for the same action is no conflict.
  assert.deepEqual(remapShortcut(g, 'demo', 'G').keys, g);
  assert.deepEqual(remapShortcut(DEFAULT_SHORTCUT_KEYS, 'demo', 'g').keys, { pause: ' ', reacquire: 'r', demo: 'g' });
  // Clearing one key frees it for another action.
  const cleared = remapShortcut(DEFAULT_SHORTCUT_KEYS, 'reacquire', '').keys;
  assert.deepEqual(remapShortcut(cleared, 'demo', 'r').keys, { pause: ' ', reacquire: '', demo: 'r' });
  assert.match(checkShortcutKeys({ jump: 'j' }).error, /"jump" is not a shortcut/);
  assert.match(checkShortcutKeys({ pause: 'ab' }).error, /^Pause or resume the pointer: "ab" is not one key/);
  assert.match(checkShortcutKeys(null).error, /must be an object/);
  // A saved map missing an action gets its default.
  assert.deepEqual(checkShortcutKeys({ demo: 'x' }).keys, { pause: ' ', reacquire: 'r', demo: 'x' });
});

const key = (k, code, mods = {}) => ({ key: k, code, altKey: false, ctrlKey: false, metaKey: false, shiftKey: false, ...mods });

test('keydowns: the plain key without a modifier, exactly the modifier asked for with one', () => {
  const keys = { pause: ' ', reacquire: 'r', demo: '' };
  assert.equal(shortcutFor(key('r', 'KeyR'), keys), 'reacquire');
  assert.equal(shortcutFor(key('R', 'KeyR', { shiftKey: true }), keys), 'reacquire');
  assert.equal(shortcutFor(key(' ', 'Space'), keys), 'pause');
  assert.equal(shortcutFor(key('d', 'KeyD'), keys), null, 'no key: no action');
  assert.equal(shortcutFor(key('r', 'KeyR', { ctrlKey: true }), keys), null, 'Ctrl+R is the browser\'s');
  // Alt + Shift required: the plain key does nothing, the chord works,
  // also where Alt changes the character (a Mac's Option+Shift+R).
  assert.equal(shortcutFor(key('r', 'KeyR'), keys, 'alt-shift'), null);
  assert.equal(shortcutFor(key('R', 'KeyR', { altKey: true }), keys, 'alt-shift'), null, 'Alt alone is not Alt + Shift');
  assert.equal(shortcutFor(key('R', 'KeyR', { altKey: true, shiftKey: true }), keys, 'alt-shift'), 'reacquire');
  assert.equal(shortcutFor(key('‰', 'KeyR', { altKey: true, shiftKey: true }), keys, 'alt-shift'), 'reacquire');
  assert.equal(shortcutFor(key('r', 'KeyR', { altKey: true, ctrlKey: true }), keys, 'ctrl-alt'), 'reacquire');
  assert.equal(shortcutFor(key('r', 'KeyR', { altKey: true, ctrlKey: true, metaKey: true }), keys, 'ctrl-alt'), null);
  assert.equal(shortcutFor(key('r', 'KeyR'), keys, 'bogus'), null);
});
