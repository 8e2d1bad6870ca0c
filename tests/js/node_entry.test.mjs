// The Node entry (js/node.js) exports what the browser entry exports, the
// controller included, and FingerMouse.start() says plainly that it needs a
// browser (issue 13, item 6).

import assert from 'node:assert/strict';
import { test } from 'node:test';
import * as browser from '../../js/index.js';
import * as node from '../../js/node.js';

test('js/node.js and js/index.js export the same names', () => {
  assert.deepEqual(Object.keys(node).sort(), Object.keys(browser).sort());
  for (const name of ['FingerMouse', 'FingerMouseError', 'ERROR_CODES', 'isFingerMouseEvent', 'listCameras', 'ClickWindow', 'DEFAULT_TARGETS']) {
    assert.ok(name in node, name);
  }
});

test('FingerMouse.start() in Node rejects with an unsupported FingerMouseError that says it needs a browser', async () => {
  await assert.rejects(node.FingerMouse.start(), (e) => {
    assert.ok(e instanceof node.FingerMouseError);
    assert.equal(e.code, 'unsupported');
    assert.match(e.message, /^FingerMouse needs a browser/);
    return true;
  });
});

test('ClickWindow: the dwell actions by name, and bad names and options named', async () => {
  await node.default();
  const w = new node.ClickWindow();
  assert.deepEqual([w.action, w.sticky, w.pressed], ['click', false, false]);
  assert.equal(w.choose('drag'), true);
  assert.equal(w.dwell(false), 'press');
  assert.equal(w.choose('right-click'), false, 'no change while the button is held');
  assert.equal(w.dwell(true), 'release');
  assert.equal(w.action, 'click');
  assert.throws(() => w.choose('triple'), /action = "triple" is not allowed: it must be 'click', 'double-click', 'right-click', 'drag' or 'scroll'/);
  assert.throws(() => new node.ClickWindow({ stiky: true }), /unknown option 'clickWindow\.stiky': did you mean 'sticky'\?/);
  assert.equal(new node.ClickWindow({ sticky: true }).sticky, true);
  w.free();
  assert.throws(() => w.dwell(false), /ClickWindow.dwell: this ClickWindow has been freed/);
});

test('Switch: presses by name, a held key and a debounce, a gamepad press edge, bad options named, and a freed one', async () => {
  await node.default();
  const s = new node.Switch({ keys: ['Space', 'F13'], debounceMs: 300 });
  assert.deepEqual([s.keys, s.gamepad, s.debounceMs], [['Space', 'F13'], true, 300]);
  assert.equal(s.keyDown('F13', false, false, false, 1000), 'click');
  assert.equal(s.keyDown('F13', true, false, false, 2000), 'taken', 'the held key repeating');
  assert.equal(s.keyDown('Space', false, false, false, 1200), 'taken', 'within the debounce');
  assert.equal(s.keyDown('Space', false, true, false, 5000), 'page', 'typed into a field');
  assert.equal(s.keyDown('Space', false, false, true, 5000), 'page', 'with Ctrl, Alt or Meta');
  assert.equal(s.keyDown('Enter', false, false, false, 5000), 'page', 'not one of the keys');
  assert.equal(s.takes('Space', false, false), true);
  assert.equal(s.gamepadButtons(0, 0b10, 6000), true);
  assert.equal(s.gamepadButtons(0, 0b10, 7000), false, 'held');
  s.gamepadGone(0);
  assert.equal(s.gamepadButtons(0, 0b10, 8000), true);
  assert.equal(new node.Switch({ keys: 'any' }).keyDown('KeyQ', false, false, false, 0), 'click');
  assert.throws(() => new node.Switch({ keys: [] }), /switch\.keys = \[\] is not allowed/);
  assert.throws(() => new node.Switch({ pedal: 1 }), /unknown option 'switch\.pedal'/);
  assert.throws(() => s.gamepadButtons(7, 1, 0), /pad = 7 is not allowed: it must be a whole number from 0 to 3/);
  s.free();
  assert.throws(() => s.keyDown('Space', false, false, false, 0), /Switch.keyDown: this Switch has been freed/);
});
