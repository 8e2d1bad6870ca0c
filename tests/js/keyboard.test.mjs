// The keyboard's classes through the package's Node entry (issue 29): the
// shipped English word list reads and predicts, a Keyboard's presses answer
// with the events' fields, and bad arguments and freed objects throw
// Errors that say what was wrong.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import init, { Keyboard, WordList } from '../../js/node.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

test('the shipped English list reads and completes words, the most frequent first', async () => {
  await init();
  const list = new WordList(readFileSync(path.join(ROOT, 'words/en.txt'), 'utf8'));
  assert.equal(list.size, 20000);
  assert.deepEqual(list.predict('', 3).map((s) => s.word), ['you', 'i', 'the']);
  const are = list.predict('you a', 3).find((s) => s.word === 'are');
  assert.deepEqual(are, { word: 'are', insert: 're ' });
  // Case-blind, the letters typed kept.
  assert.equal(list.predict('Wat', 1)[0].insert, list.predict('wat', 1)[0].insert);
  assert.throws(() => list.predict('a', 11), /count = 11 is not allowed: it must be a whole number from 0 to 10/);
  assert.throws(() => new WordList('the\n'), /word list line 1 is not allowed: it has no count/);
  list.free();
  assert.throws(() => list.predict('a', 1), /freed/);
});

test('a Keyboard answers each press with what the page sends', async () => {
  await init();
  const k = new Keyboard();
  const labels = Array.from({ length: k.keyCount }, (_, i) => k.label(i));
  const at = (label) => labels.indexOf(label);
  assert.equal(k.rows().length, k.keyCount);
  assert.deepEqual(k.press(at('q')), { key: 'q', code: 'KeyQ', inputType: 'insertText', data: 'q', move: null });
  assert.equal(k.press(at('⇧')).inputType, null);
  assert.equal(k.press(at('q')).data, 'Q');
  assert.deepEqual(k.press(at('⌫')), { key: 'Backspace', code: 'Backspace', inputType: 'deleteContentBackward', data: null, move: null });
  assert.equal(k.press(at('↑')).move, 'up');
  assert.equal(k.press(at('⏎')).inputType, 'insertLineBreak');
  k.press(at('123'));
  assert.equal(k.layer, 'symbols');
  assert.equal(k.label(0), '1');
  assert.throws(() => k.press(k.keyCount), /key = \d+ is not allowed: it must be the index of a key shown/);
  assert.equal(Keyboard.placement(500, 540, 600, 300), 'top');
  assert.equal(Keyboard.caretAfter('ab\ncd', 4, 'up'), 1);
  assert.throws(() => Keyboard.caretAfter('ab', 0, 'in'), /arrow = "in" is not allowed/);
  k.free();
  assert.throws(() => k.press(0), /freed/);
});
