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
