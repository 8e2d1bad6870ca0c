// Issue 28, finding 8: a JavaScript exception thrown while the binding reads
// an options object (a throwing getter, a Proxy whose traps throw, a revoked
// Proxy) used to pass through wasm with the object borrowed, so that every
// later call failed with "recursive use of an object detected". It is now an
// Error naming the option (crates/wasm-convert reads every value through
// calls that catch), and the object goes on working. Every class that takes
// options, each way of giving them.

import assert from 'node:assert/strict';
import { test } from 'node:test';
import init, { ClickWindow, Gestures, HandTracker, MarkerFinder, Pointer, Reconnect, Switch, Tracker } from '../../js/node.js';
import initScenes, { Scene } from '../../js/scenes-node.js';

await init();
await initScenes();

const scene = new Scene('518', 1);
const frames = [0, 1, 2, 3].map((i) => scene.render(i));
const { width: W, height: H } = scene;
const box = scene.initialBox();

/** Values that throw when the binding reads them, by how they throw. */
function hostile(key) {
  const boom = () => {
    throw new Error('boom');
  };
  const revocable = Proxy.revocable({}, {});
  revocable.revoke();
  return {
    'a throwing getter': Object.defineProperty({}, key, { get: boom, enumerable: true }),
    'a Proxy whose get throws': new Proxy({ [key]: 1 }, { get: (t, k) => (k === key ? boom() : Reflect.get(t, k)) }),
    'a Proxy whose ownKeys throws': new Proxy({}, { ownKeys: boom }),
    'a Proxy whose getOwnPropertyDescriptor throws': new Proxy({ [key]: 1 }, { getOwnPropertyDescriptor: boom }),
    'a revoked Proxy': revocable.proxy,
    'a thrown symbol': Object.defineProperty({}, key, {
      get() {
        throw Symbol('odd');
      },
      enumerable: true,
    }),
  };
}

/**
 * An Error (not the thrown value itself) whose message says that `names`
 * (one of them: the object, or its key) could not be read.
 */
function readError(...names) {
  return (e) => {
    assert.ok(e instanceof Error, `an Error, not ${typeof e}: ${String(e)}`);
    assert.notEqual(e.message, 'boom', 'not the raw exception');
    assert.doesNotMatch(e.message, /recursive use/);
    const alternatives = names.map((n) => n.replace(/[.]/g, '\\.')).join('|');
    assert.match(e.message, new RegExp(`^(${alternatives}) could not be read: (reading it|listing its keys) threw .+; it must be (a )?plain`), e.message);
    return true;
  };
}

/**
 * Each hostile value (throwing for its key `key`) passed as `call(wrap(v))`;
 * the Error names the object (`name`, as messages call it: `options`,
 * `dwell`) or the key (alone for top-level options, `name.key` nested);
 * then `works(how)` must still run.
 */
function refusesAndGoesOn(name, key, call, works, wrap = (v) => v) {
  const keyName = ['options', 'hand', 'clickWindow', 'reconnect'].includes(name) && wrap(0) === 0 ? key : `${name}.${key}`;
  // A box's keys are read, never listed: a Proxy's key traps do not run.
  const listed = !/box$/i.test(name);
  for (const [how, value] of Object.entries(hostile(key))) {
    if (!listed && /ownKeys|getOwnPropertyDescriptor/.test(how)) continue;
    assert.throws(() => call(wrap(value)), readError(name, keyName), `${name}: ${how}`);
    works(how);
  }
}

test('Tracker: options (and meanShift) that throw while read are an Error, and nothing is left borrowed', () => {
  const make = (options) => new Tracker(frames[0], W, H, box, options);
  refusesAndGoesOn('options', 'particles', make, () => make({ seed: 1 }).free());
  refusesAndGoesOn('meanShift', 'maxIterations', make, () => make({ seed: 1 }).free(), (v) => ({ meanShift: v }));
  const finder = new MarkerFinder(W, H);
  finder.frameBuffer().set(frames[0]);
  refusesAndGoesOn('options', 'particles', (o) => finder.startTracker(box, o), () => assert.ok(finder.find()));
  // A box is read the same way.
  refusesAndGoesOn('box', 'x', (b) => new Tracker(frames[0], W, H, b), () => make({ seed: 2 }).free());
  const t = make({ seed: 3 });
  refusesAndGoesOn('box', 'x', (b) => t.reset(frames[1], b), () => assert.equal(t.track(frames[2]).lost, false));
  for (const o of [finder, t]) o.free();
});

test('HandTracker: options and hand (thumbColor too) that throw while read', () => {
  const make = (options, hand) => new HandTracker(frames[0], W, H, box, null, options, hand);
  const works = () => make({ seed: 1 }, { keepApart: 1 }).free();
  refusesAndGoesOn('options', 'particles', (o) => make(o), works);
  refusesAndGoesOn('hand', 'keepApart', (h) => make({ seed: 1 }, h), works);
  refusesAndGoesOn('thumbColor', 'hue', (h) => make({ seed: 1 }, h), works, (v) => ({ thumbColor: v }));
  refusesAndGoesOn('indexBox', 'x', (b) => new HandTracker(frames[0], W, H, b, null), works);
});

test('MarkerFinder: a color that throws while read', () => {
  refusesAndGoesOn('color', 'hue', (c) => new MarkerFinder(W, H, c), () => new MarkerFinder(W, H, { hue: 0 }).free());
});

test('Pointer: new Pointer and setOptions (nested dwell, validRegion) that throw while read leave the pointer usable', () => {
  refusesAndGoesOn('options', 'gain', (o) => new Pointer(o), () => new Pointer({ gain: 2 }).free());
  const p = new Pointer({ cameraWidth: W, cameraHeight: H });
  let t = 0;
  const works = (how) => {
    assert.equal(p.options.gain, 1, `${how}: nothing changed`);
    p.setOptions({ gain: 1 });
    assert.equal(typeof p.update(100, 100, (t += 33)).x, 'number', how);
  };
  refusesAndGoesOn('options', 'gain', (o) => p.setOptions(o), works);
  refusesAndGoesOn('dwell', 'timeMs', (o) => p.setOptions(o), works, (v) => ({ dwell: v }));
  refusesAndGoesOn('validRegion', 'x', (o) => p.setOptions(o), works, (v) => ({ validRegion: v }));
  p.free();
});

test('Gestures: new Gestures and setOptions that throw while read leave the gestures usable', () => {
  refusesAndGoesOn('options', 'pinchEnter', (o) => new Gestures(o), () => new Gestures({ pinchEnter: 1 }).free());
  const g = new Gestures();
  const p = new Pointer();
  let t = 0;
  refusesAndGoesOn('options', 'pinchEnter', (o) => g.setOptions(o), (how) => {
    assert.equal(g.options.pinchEnter, new Gestures().options.pinchEnter, `${how}: nothing changed`);
    assert.equal(g.update(p, 100, 100, 200, 200, 18, 18, (t += 33)).phase, 'open', how);
  });
  for (const o of [g, p]) o.free();
});

test('ClickWindow and Reconnect: options that throw while read', () => {
  refusesAndGoesOn('clickWindow', 'sticky', (o) => new ClickWindow(o), () => assert.equal(new ClickWindow({ sticky: true }).sticky, true));
  refusesAndGoesOn('reconnect', 'attempts', (o) => new Reconnect(o), () => assert.equal(new Reconnect({ attempts: 2 }).attempts, 2));
});

test('Switch: options, and its keys array, that throw while read', () => {
  refusesAndGoesOn('switch', 'debounceMs', (o) => new Switch(o), () => assert.equal(new Switch({ debounceMs: 0 }).debounceMs, 0));
  const boom = () => {
    throw new Error('boom');
  };
  const keys = Object.defineProperty(['Space'], 0, { get: boom });
  assert.throws(() => new Switch({ keys }), /^Error: switch\.keys\[0\] could not be read: reading it threw "boom"; it must be plain values$/);
  assert.throws(() => new Switch({ keys: new Proxy(['Space'], { get: boom }) }), readError('switch.keys'));
  assert.deepEqual(new Switch({ keys: ['F13'] }).keys, ['F13']);
});

test('a getter that re-enters the object it configures is refused, and the object goes on', () => {
  const p = new Pointer();
  const sneaky = {
    get gain() {
      p.update(1, 1, 1);
      return 3;
    },
  };
  assert.throws(() => p.setOptions(sneaky), /^Error: gain could not be read: reading it threw "recursive use of an object detected/);
  p.setOptions({ gain: 2 });
  assert.equal(p.options.gain, 2);
  const freeing = {
    get gain() {
      p.free();
      return 3;
    },
  };
  assert.throws(() => p.setOptions(freeing), /^Error: gain could not be read: reading it threw "Pointer.free: called while a call of \(or with\) this Pointer runs/);
  assert.equal(p.options.gain, 2, 'the pointer was not freed while it was being configured');
  p.free();
});
