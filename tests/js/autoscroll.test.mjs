// Autoscroll through the package (Node): the click window's Scroll begins
// it, each frame's steps come from the cursor's offset as the core's speed
// curve says, time-based, whatever the frame rate; the end rules; the
// scroll zones; and every bad option is named.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { Autoscroll, ClickWindow } from '../../js/node.js';

/** Frames at `fps` for `ms` from `t0`, the cursor at (x, y): the total scrolled and the time reached. */
function hold(a, x, y, t0, ms, fps, { height = 720, onWindow = false } = {}) {
  let [sx, sy, t] = [0, 0, t0];
  const n = Math.round((ms * fps) / 1000);
  for (let i = 1; i <= n; i++) {
    t = t0 + (i * 1000) / fps;
    if (a.update(x, y, t, height, onWindow)) {
      sx += a.stepX;
      sy += a.stepY;
    }
  }
  return { sx, sy, t };
}

test('the Scroll action begins an autoscroll that goes by the offset, at any frame rate, and ends at the origin', async () => {
  await init();
  const w = new ClickWindow();
  assert.equal(w.choose('scroll'), true);
  assert.equal(w.dwell(true), 'click', 'a dwell on the window itself presses its button');
  assert.equal(w.dwell(false), 'scroll');
  assert.equal(w.action, 'click', 'used: back to click');
  for (const fps of [20, 30, 60]) {
    const a = new Autoscroll();
    a.begin(500, 300, 0);
    assert.deepEqual([a.scrolling, a.takesDwells, a.originX, a.originY], [true, true, 500, 300]);
    // 130 px below, 50 px to the left: (130 − 30) × 8 = 800 px/s down, (50 − 30) × 8 = 160 px/s left, for 2 s.
    const { sx, sy, t } = hold(a, 450, 430, 0, 2000, fps);
    assert.ok(Math.abs(sy - 1600) <= 1 && Math.abs(sx + 320) <= 1, `${fps} fps: ${sx}, ${sy}`);
    // Back within the dead zone for 500 ms ends it; the dwell there is then taken (no click).
    const back = hold(a, 510, 290, t, 600, fps);
    assert.equal(back.sy, 0);
    assert.equal(a.scrolling, false);
    assert.equal(a.originX, undefined);
    assert.equal(a.dwell(510, 290, false), true);
    assert.equal(a.dwell(510, 290, false), false);
    a.free();
  }
});

test('Autoscroll: a dwell beyond the dead zone holds the speed, on the window ends it; the zones scroll after resting', async () => {
  await init();
  const a = new Autoscroll({ edge: 50, edgeMs: 300 });
  assert.equal(a.options.edge, 50);
  a.begin(100, 100, 0);
  assert.equal(a.dwell(100, 300, false), true);
  assert.equal(a.scrolling, true);
  assert.equal(a.dwell(1200, 40, true), false, 'the window button gets its dwell');
  assert.equal(a.scrolling, false);
  // The bottom zone: 40 px deep (y = 719 − 50 + 40) → (40 + 30 − 30) × 8 = 320 px/s, after 300 ms.
  const rest = hold(a, 600, 709, 0, 300, 30);
  assert.equal(rest.sy, 0);
  const zone = hold(a, 600, 709, rest.t, 1000, 30);
  assert.ok(Math.abs(zone.sy - 320) <= 11, `${zone.sy}`);
  assert.equal(hold(a, 600, 709, zone.t, 1000, 30, { onWindow: true }).sy, 0, 'not over the click window');
  assert.equal(a.cancel(), false);
  a.free();
});

test('Autoscroll: every bad option is named, with what it must be', async () => {
  await init();
  const bad = [
    [{ deadZone: -1 }, /deadZone = -1 is not allowed: it must be a distance in page px from 0 to 500/],
    [{ speed: 0 }, /speed = 0 is not allowed/],
    [{ maxSpeed: 30000 }, /maxSpeed = 30000 is not allowed/],
    [{ returnMs: -1 }, /returnMs = -1 is not allowed: it must be a time in ms from 0 to 10000/],
    [{ edge: 'top' }, /edge = "top"/],
    [{ edgeMs: Infinity }, /edgeMs = inf is not allowed/],
    [{ deadzone: 3 }, /unknown option 'deadzone': did you mean 'deadZone'\? the known options are deadZone, speed, maxSpeed, returnMs, edge, edgeMs/],
  ];
  for (const [o, message] of bad) assert.throws(() => new Autoscroll(o), message);
});
