// The click model's pieces that need no page (Node): isFingerMouseEvent as a
// hint that a prototype cannot forge, the guarded dwell of ClickWindow
// (Rust) through its binding, and GuardKeys.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { ClickWindow, isFingerMouseEvent } from '../../js/node.js';
import { CONFIRM_TARGETS, DEFAULT_TARGETS, GuardKeys } from '../../js/targets.js';

test('isFingerMouseEvent: only an untrusted event\'s own marker counts; a prototype\'s does not', () => {
  const mark = (e) => Object.defineProperty(e, 'fingerMouse', { value: true });
  assert.equal(isFingerMouseEvent(mark(new Event('click'))), true);
  assert.equal(isFingerMouseEvent(new Event('click')), false);
  // A page that sets the marker on every event's prototype makes real
  // clicks look like the cursor's: not any more.
  Event.prototype.fingerMouse = true;
  try {
    assert.equal(new Event('click').fingerMouse, true, 'the prototype does reach the event');
    assert.equal(isFingerMouseEvent(new Event('click')), false);
  } finally {
    delete Event.prototype.fingerMouse;
  }
  // A marker that is not `true`, or an event that says it is trusted.
  assert.equal(isFingerMouseEvent(Object.defineProperty(new Event('click'), 'fingerMouse', { value: 'yes' })), false);
  assert.equal(isFingerMouseEvent({ isTrusted: true, fingerMouse: true }), false);
  for (const v of [null, undefined, 1, 'click', {}]) assert.equal(isFingerMouseEvent(v), false);
});

test('the default targets leave out a negative tabindex and onclick; CONFIRM_TARGETS names submit buttons', () => {
  assert.ok(!DEFAULT_TARGETS.split(', ').includes('[tabindex]'));
  assert.ok(DEFAULT_TARGETS.includes('[tabindex]:not([tabindex^="-"])'));
  assert.ok(!DEFAULT_TARGETS.includes('onclick'));
  for (const s of ['button[type=submit]', 'input[type=submit]', 'input[type=image]']) assert.ok(CONFIRM_TARGETS.includes(s), s);
});

test('ClickWindow.dwell(onWindow, guard): a guarded target acts on the second dwell on it', async () => {
  await init();
  const w = new ClickWindow();
  assert.equal(w.armed, undefined);
  assert.equal(w.dwell(false, 3), 'confirm');
  assert.equal(w.armed, 3);
  assert.equal(w.dwell(false, 3), 'click');
  assert.equal(w.armed, undefined);
  assert.equal(w.dwell(false, 3), 'confirm');
  assert.equal(w.dwell(false), 'click', 'an ordinary target disarms');
  assert.equal(w.dwell(false, 3), 'confirm');
  assert.equal(w.dwell(true), 'click', 'the click window disarms');
  assert.equal(w.dwell(false, 3), 'confirm');
  w.cancel();
  assert.equal(w.armed, undefined, 'cancel() disarms');
  assert.throws(() => w.dwell(false, -1));
  w.free();
});

test('GuardKeys: one key per element, the same every time', () => {
  const keys = new GuardKeys();
  const a = {};
  const b = {};
  assert.equal(keys.key(a), keys.key(a));
  assert.notEqual(keys.key(a), keys.key(b));
  assert.ok(Number.isInteger(keys.key(b)) && keys.key(b) > 0);
});
