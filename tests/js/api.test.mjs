// The JavaScript API straight from the repository's js/ (after the build
// step): errors and their messages, both array types, the zero-copy path
// across a memory growth, particles(), Pointer, Scene (finger-mouse/scenes,
// a module of its own), freed objects, and the shipped types against what the
// modules really export. Stale frameBuffer() views: frame-buffer.test.mjs.

import assert from 'node:assert/strict';
import { readFileSync } from 'node:fs';
import path from 'node:path';
import { test } from 'node:test';
import { fileURLToPath } from 'node:url';
import init, { MarkerFinder, Pointer, Reconnect, Tracker, wasmMemory } from '../../js/node.js';
import initScenes, { Scene } from '../../js/scenes-node.js';

const ROOT = path.resolve(path.dirname(fileURLToPath(import.meta.url)), '../..');

test('classes refuse to work before init(), then init() is idempotent', async () => {
  assert.throws(() => new Tracker(new Uint8Array(64), 4, 4, { x: 0, y: 0, width: 4, height: 4 }), /finger-mouse is not initialised: call `await init\(\)`/);
  assert.throws(() => new Scene('518', 1), /finger-mouse\/scenes is not initialised: call `await init\(\)`/);
  await init();
  await init();
  await initScenes();
  await initScenes();
  assert.ok(wasmMemory() instanceof WebAssembly.Memory);
});

// Runs second, on a young heap, so that each allocation below needs more
// memory than is free (checked: the test fails rather than passing without
// a growth).
test('new Tracker / reset with a view of wasm memory that the call\'s own allocation detaches', async () => {
  await init();
  await initScenes();
  const scene = new Scene('518', 1, 640, 480);
  const { width: w, height: h } = scene;
  const box = scene.initialBox();
  const bytes = () => wasmMemory().buffer.byteLength;
  const grows = (what, fn) => {
    const before = bytes();
    const out = fn();
    assert.ok(bytes() > before, `${what}: wasm memory did not grow, so the case was not exercised`);
    return out;
  };
  const source = new Tracker(scene.render(0), w, h, box, { seed: 4 });
  scene.renderInto(0, source.frameBuffer());
  const copy = scene.render(0);
  // The view of source's frame buffer is detached by the new tracker's own
  // allocation; the frame must still arrive whole.
  let view = source.frameBuffer();
  const fromView = grows('new Tracker', () => new Tracker(view, w, h, box, { seed: 4 }));
  assert.equal(view.byteLength, 0, 'the view was detached by the growth');
  const fromCopy = new Tracker(copy, w, h, box, { seed: 4 });
  for (let i = 1; i < 15; i++) {
    const f = scene.render(i);
    assert.deepEqual(fromView.track(f), fromCopy.track(f), `frame ${i}`);
  }
  // reset: the same, from another tracker's buffer and from its own.
  scene.renderInto(20, source.frameBuffer());
  const frame20 = new Uint8Array(source.frameBuffer());
  // Use up the free memory, so that reset's scratch copy needs more.
  const filler = new MarkerFinder(900, 700);
  view = source.frameBuffer();
  grows('reset', () => fromView.reset(view, box));
  fromCopy.reset(frame20, box);
  for (let i = 21; i < 30; i++) {
    const f = scene.render(i);
    assert.deepEqual(fromView.track(f), fromCopy.track(f), `frame ${i} after reset`);
  }
  fromView.reset(fromView.frameBuffer(), box);
  // renderInto a view of a tracker's frame buffer: from the scenes module's
  // memory into the main module's.
  const other = new Scene('osu', 2, 640, 480);
  other.renderInto(3, fromCopy.frameBuffer());
  assert.deepEqual(new Uint8ClampedArray(fromCopy.frameBuffer()), other.render(3));
  // A detached array (JavaScript's own doing) is refused with a readable Error.
  const gone = new Uint8Array(w * h * 4);
  structuredClone(gone.buffer, { transfer: [gone.buffer] });
  assert.throws(() => new Tracker(gone, w, h, box), /rgba has 0 bytes but a 640×480 frame needs 1228800/);
  for (const o of [source, fromView, fromCopy, scene, other, filler]) o.free();
});

function start(options = { seed: 1 }, Arr = Uint8ClampedArray) {
  const scene = new Scene('518', 1);
  const first = new Arr(scene.render(0).buffer);
  const tracker = new Tracker(first, scene.width, scene.height, scene.initialBox(), options);
  return { scene, tracker, first };
}

const meanError = (scene, estimates) => {
  let sum = 0;
  let n = 0;
  estimates.forEach((e, i) => {
    const t = scene.truth(i + 1);
    if (t) {
      sum += Math.hypot(e.x - t.x, e.y - t.y);
      n++;
    }
  });
  return sum / n;
};

test('tracks a scene within 2 px; Uint8Array and Uint8ClampedArray give the same run', async () => {
  await init();
  const runs = [Uint8ClampedArray, Uint8Array].map((Arr) => {
    const { scene, tracker } = start({ seed: 7 }, Arr);
    const frame = new Arr(scene.width * scene.height * 4);
    const out = [];
    for (let i = 1; i < 120; i++) {
      scene.renderInto(i, frame);
      out.push(tracker.track(frame));
    }
    assert.ok(meanError(scene, out) < 2, `mean error ${meanError(scene, out)}`);
    return out;
  });
  assert.deepEqual(runs[0], runs[1]);
  const e = runs[0].at(-1);
  assert.deepEqual(Object.keys(e).sort(), ['confidence', 'lost', 'nEff', 'reacquired', 'vx', 'vy', 'x', 'y']);
});

test('bad arguments throw Errors that say what to do, and the tracker keeps working', async () => {
  await init();
  const { scene, tracker, first } = start();
  const { width: w, height: h } = scene;
  const box = scene.initialBox();
  const cases = [
    [() => new Tracker(first, w, h, box, { partciles: 50 }), /unknown option 'partciles': did you mean 'particles'\? the known options are method, particles/],
    [() => new Tracker(first, w, h, box, { particles: 'fifty' }), /particles = "fifty" is not allowed: it must be a whole number from 1 to 100000/],
    [() => new Tracker(first, w, h, box, { particles: 0 }), /particles = 0 is not allowed/],
    [() => new Tracker(first, w, h, box, { particles: 1e7 }), /particles = 10000000 is not allowed/],
    [() => new Tracker(first, w, h, box, { method: 'kalman' }), /unknown method 'kalman': use one of adaptive, velocity, general, mean-shift/],
    [() => new Tracker(first, w, h, box, { sigma: Infinity }), /sigma = inf is not allowed/],
    [() => new Tracker(first, w, h, box, 'fast'), /options must be an object/],
    [() => new Tracker(first, w, h, { x: 340, y: 0, width: 18, height: 18 }), /box \{x: 340, y: 0, width: 18, height: 18\} is not inside the 352×240 frame/],
    [() => new Tracker(first, w, h, { x: 0, y: 0, w: 18, h: 18 }), /box.width is missing/],
    [() => new Tracker(first, w, h), /box must be an object \{x, y, width, height\}/],
    [() => new Tracker(first, w + 1, h, box), /rgba has 337920 bytes but a 353×240 frame needs 338880/],
    [() => new Tracker(first, '352', h, box), /width = "352" is not allowed/],
    [() => new Tracker(Array.from(first), w, h, box), /rgba must be a Uint8Array or Uint8ClampedArray/],
    [() => new Tracker(new Float32Array(w * h), w, h, box), /rgba must be a Uint8Array or Uint8ClampedArray .* not an object/],
    [() => tracker.track(new Uint8Array(16)), /rgba has 16 bytes/],
    [() => tracker.reset(first, { x: -1, y: 0, width: 18, height: 18 }), /is not inside/],
    [() => tracker.reset(first, box, 10, 10), /rgba has 337920 bytes but a 10×10 frame needs 400/],
  ];
  for (const [fn, re] of cases) assert.throws(fn, (e) => e instanceof Error && re.test(e.message), String(re));
  const frame = new Uint8ClampedArray(w * h * 4);
  const out = [];
  for (let i = 1; i < 60; i++) {
    scene.renderInto(i, frame);
    out.push(tracker.track(frame));
  }
  assert.ok(meanError(scene, out) < 2);
  // reset to another size works and keeps the options.
  const big = new Scene('518', 1, 640, 480);
  tracker.reset(big.render(0), big.initialBox(), 640, 480);
  assert.equal(tracker.width, 640);
  assert.equal(tracker.seed, 1);
  tracker.track(big.render(1));
  assert.ok(!tracker.lost);
});

test('seed: given seeds reproduce, absent seeds are drawn and reported', async () => {
  await init();
  const run = (options) => {
    const { scene, tracker } = start(options);
    for (let i = 1; i < 20; i++) scene.renderInto(i, tracker.frameBuffer()), tracker.trackBuffer();
    return [tracker.x, tracker.y, tracker.seed];
  };
  assert.deepEqual(run({ seed: 5 }), run({ seed: 5 }));
  assert.deepEqual(run({ seed: 5n }), run({ seed: 5 }));
  const a = run({});
  const b = run({});
  assert.notEqual(a[2], b[2]);
  assert.deepEqual(run({ seed: a[2] }), a);
});

test('zero-copy: frameBuffer() view, trackBuffer(), getters; the view is made again after memory grows', async () => {
  await init();
  const { scene, tracker } = start();
  const copy = start().tracker;
  let view = tracker.frameBuffer();
  assert.equal(view.length, tracker.frameBufferLength);
  assert.equal(view.byteOffset, tracker.frameBufferPtr());
  assert.equal(view.buffer, wasmMemory().buffer);
  const frames = Array.from({ length: 40 }, (_, i) => scene.render(i + 1));
  const grown = [];
  for (let i = 0; i < frames.length; i++) {
    if (i === 20) {
      // Grow wasm memory on purpose: the old view is detached.
      const before = wasmMemory().buffer.byteLength;
      grown.push(new MarkerFinder(2000, 2000));
      assert.ok(wasmMemory().buffer.byteLength > before, 'memory grew');
      assert.equal(view.byteLength, 0);
      assert.notEqual(view.buffer, wasmMemory().buffer);
    }
    if (view.byteLength === 0) view = tracker.frameBuffer();
    view.set(frames[i]);
    assert.equal(tracker.trackBuffer(), undefined);
    const e = copy.track(frames[i]);
    assert.deepEqual(tracker.estimate, e);
    assert.equal(tracker.x, e.x);
    assert.equal(tracker.lost, e.lost);
  }
  // renderInto a frame buffer writes the same bytes as render().
  scene.renderInto(5, tracker.frameBuffer());
  assert.deepEqual(new Uint8ClampedArray(tracker.frameBuffer()), scene.render(5));
  grown[0].free();
});

test('particles(): x, y, weight triples whose weights sum to 1', async () => {
  await init();
  const { scene, tracker } = start({ seed: 3, particles: 120 });
  scene.renderInto(1, tracker.frameBuffer());
  tracker.trackBuffer();
  const p = tracker.particles();
  assert.ok(p instanceof Float32Array);
  assert.equal(p.length, 3 * 120);
  assert.equal(tracker.particleCount, 120);
  let sum = 0;
  for (let i = 0; i < p.length; i += 3) sum += p[i + 2];
  assert.ok(Math.abs(sum - 1) < 1e-4, `weights sum to ${sum}`);
  assert.ok(Math.abs(p[0] - tracker.x) < 40 && Math.abs(p[1] - tracker.y) < 40);
  const ms = start({ method: 'mean-shift' }).tracker;
  assert.equal(ms.particles().length, 0);
  assert.equal(ms.method, 'mean-shift');
});

test('Pointer: options, update with NaN for no tip, setOptions keeps the rest, errors change nothing', async () => {
  await init();
  assert.throws(() => new Pointer({ dwell: { timeMS: 10 } }), /unknown option 'dwell.timeMS': did you mean 'timeMs'\?/);
  assert.throws(() => new Pointer({ gain: 'high' }), /gain = "high" is not allowed/);
  assert.throws(() => new Pointer({ oneEuro: 3 }), /oneEuro = 3 is not allowed: it must be an object, true \(the defaults\), or false \/ null \(off\)/);
  const p = new Pointer({ cameraWidth: 352, cameraHeight: 240, pageWidth: 800, pageHeight: 600, dwell: { timeMs: 300, stableMs: 0 } });
  assert.deepEqual(p.options.dwell, { timeMs: 300, radius: 25, cooldownMs: 500, stableMs: 0 });
  // The default pointer: the one-euro filter, no averaging, no dead zone.
  assert.deepEqual(p.options.oneEuro, { minCutoff: 1, beta: 0.05, dCutoff: 1 });
  assert.equal(p.options.averageFrames, 1);
  assert.equal(p.options.deadZone, 0);
  assert.deepEqual([p.x, p.y], [399.5, 299.5]);
  let s = p.update(100, 100, 0);
  assert.equal(s.status, 'still');
  for (let i = 1; i <= 8; i++) s = p.update(100 + 4 * i, 100, 33 * i);
  assert.equal(s.status, 'tracking');
  assert.ok(p.x > 399.5);
  assert.deepEqual(p.state, s);
  s = p.update(NaN, NaN, 300);
  assert.equal(s.status, 'lost');
  let clicked = false;
  for (let i = 0; i < 30; i++) clicked ||= p.update(150, 100, 333 + 33 * i).click;
  assert.ok(clicked, 'dwell click');
  assert.throws(() => p.setOptions({ gain: 2, deadZone: -1 }), /deadZone = -1 is not allowed/);
  assert.equal(p.options.gain, 1);
  p.setOptions({ gain: 2, dwell: false, oneEuro: true, validRegion: { x: 10, y: 10, width: 300, height: 200 } });
  assert.equal(p.options.gain, 2);
  assert.equal(p.options.dwell, null);
  assert.deepEqual(p.options.oneEuro, { minCutoff: 1, beta: 0.05, dCutoff: 1 });
  assert.equal(p.options.pageWidth, 800);
  assert.equal(p.update(1, 1, 2000).status, 'outside-region');
  p.pause();
  assert.ok(p.paused);
  assert.equal(p.update(100, 100, 2033).status, 'paused');
  p.resume();
  assert.throws(() => p.setPageSize(0, 100), /pageWidth = 0 is not allowed/);
  p.setPageSize(400, 300);
  p.recenter();
  assert.deepEqual([p.x, p.y], [199.5, 149.5]);
  p.recenter(10, 20);
  assert.deepEqual([p.x, p.y], [10, 20]);
  assert.throws(() => p.recenter(NaN, 1), /x = NaN is not allowed/);
  // The camera changes its resolution: the valid region follows the frame.
  const cam = [p.options.cameraWidth, p.options.cameraHeight];
  p.setCameraSize(cam[0] / 2, cam[1] / 2);
  assert.deepEqual(p.options.validRegion, { x: 5, y: 5, width: 150, height: 100 });
  assert.deepEqual([p.options.cameraWidth, p.options.cameraHeight], [cam[0] / 2, cam[1] / 2]);
  assert.throws(() => p.setCameraSize(0, 100), /cameraWidth = 0 is not allowed/);
  assert.equal(p.options.validRegion.width, 150);
});

test('Scene: names, sizes, truth, boxes, rendering, bad arguments', async () => {
  await init();
  assert.ok(Scene.names().includes('518') && Scene.names().length >= 8);
  for (const name of Scene.names()) {
    const s = new Scene(name, 1);
    assert.equal(s.width, 352);
    assert.ok(s.len > 10 && s.fps > 0);
    const b = s.initialBox();
    assert.ok(b.x >= 0 && b.y >= 0 && b.x + b.width <= s.width && b.y + b.height <= s.height, name);
    const t = s.truth(0);
    assert.ok(t && Math.abs(t.x - (b.x + (b.width - 1) / 2)) <= 0.5, name);
    s.free();
  }
  const s = new Scene('518', 1, 640, 480);
  assert.equal(s.height, 480);
  const a = new Uint8Array(640 * 480 * 4);
  s.renderInto(3, a);
  assert.deepEqual(new Uint8ClampedArray(a.buffer), s.render(3));
  assert.throws(() => new Scene('nope'), /unknown scene 'nope': use one of 518, osu/);
  assert.throws(() => s.truth(s.len), new RegExp(`frame = ${s.len} is not allowed: it must be a frame index from 0 to ${s.len - 1}`));
  assert.throws(() => s.renderInto(0, new Uint8Array(4)), /rgba has 4 bytes but a 640×480 frame needs 1228800/);
  const small = start().tracker;
  assert.throws(() => s.renderInto(0, small.frameBuffer()), /rgba has 337920 bytes but a 640×480 frame needs 1228800/);
});

test('freed objects throw a readable Error; free() twice is harmless', async () => {
  await init();
  const { scene, tracker } = start();
  tracker.free();
  tracker.free();
  assert.throws(() => tracker.trackBuffer(), /Tracker.trackBuffer: this Tracker has been freed \(free\(\) was called\)/);
  assert.throws(() => tracker.x, /Tracker.x: this Tracker has been freed/);
  const p = new Pointer();
  p.free();
  assert.throws(() => p.update(1, 1, 0), /Pointer.update: this Pointer has been freed/);
  scene.free();
  assert.throws(() => scene.len, /Scene.len: this Scene has been freed/);
});

/** The members a d.ts class body declares (getters, setters, statics, fields and methods; not the constructor). */
function declaredMembers(body) {
  const names = [...body.replace(/\/\*\*[\s\S]*?\*\//g, '').matchAll(/^\s+(?:static\s+)?(?:readonly\s+)?(?:get\s+|set\s+)?(\w+)\??[(:<]/gm)].map((m) => m[1]);
  return new Set(names.filter((n) => n !== 'constructor'));
}

/** Every `export class` of the package's d.ts files: {name: {file, members}}. */
function declaredClasses() {
  const out = {};
  for (const file of ['index.d.ts', 'extras.d.ts', 'controller.d.ts', 'element.d.ts', 'scenes.d.ts', 'mirror.d.ts']) {
    const dts = readFileSync(path.join(ROOT, 'js', file), 'utf8');
    for (const m of dts.matchAll(/^export class (\w+)[^{]*\{([\s\S]*?)\n\}/gm)) out[m[1]] = { file, members: declaredMembers(m[2]) };
  }
  return out;
}

/** The public members a class has at run time: its prototype's (and, for a wasm class, its glue's), its statics'. */
function runtimeMembers(cls, { glue = false, fields = [] } = {}) {
  const protos = glue ? [cls.prototype, Object.getPrototypeOf(cls.prototype)] : [cls.prototype];
  const statics = [cls, ...(glue ? [Object.getPrototypeOf(cls)] : [])].flatMap((c) => Object.getOwnPropertyNames(c)).filter((k) => !['length', 'name', 'prototype'].includes(k));
  const names = [...protos.flatMap((p) => Object.getOwnPropertyNames(p)), ...statics, ...fields];
  return new Set(names.filter((k) => k !== 'constructor' && !k.startsWith('__')));
}

test('the d.ts files declare exactly what every exported class and view has', async () => {
  await init();
  await initScenes();
  const pkg = await import('../../js/node.js');
  const views = await import('../../js/mirror.js');
  const sceneTypes = readFileSync(path.join(ROOT, 'js/scenes.d.ts'), 'utf8');
  const sceneNames = [...sceneTypes.match(/export type SceneName =([\s\S]*?);/)[1].matchAll(/'([^']+)'/g)].map((m) => m[1]);
  assert.deepEqual(sceneNames, Scene.names(), 'SceneName lists the scenes');
  const declared = declaredClasses();
  // The wasm classes (their JS subclass and the glue), and the controller's
  // own classes, whose base classes' members (EventTarget's, HTMLElement's,
  // Error's) the d.ts repeats only for their types.
  const glue = ['Tracker', 'Pointer', 'HandTracker', 'Gestures', 'MarkerFinder', 'Calibration', 'FittsSession', 'Reconnect', 'ClickWindow', 'Switch', 'Autoscroll', 'Keyboard', 'WordList'];
  const own = {
    FingerMouse: { cls: pkg.FingerMouse, base: ['addEventListener'] },
    FingerMouseError: { cls: pkg.FingerMouseError, fields: Object.keys(new pkg.FingerMouseError('tracker', 'x')).filter((k) => k !== 'name') },
    // In Node the element's base is an empty class; its one public field is `options` (js/element.js).
    FingerMouseElement: { cls: pkg.FingerMouseElement, base: ['addEventListener'], fields: [...readFileSync(path.join(ROOT, 'js/element.js'), 'utf8').matchAll(/^ {2}([a-z]\w*) = /gm)].map((m) => m[1]) },
  };
  assert.deepEqual(Object.keys(declared).sort(), [...glue, ...Object.keys(own), 'Scene'].sort(), 'every exported class is checked here');
  for (const name of glue) assert.deepEqual([...declared[name].members].sort(), [...runtimeMembers(pkg[name], { glue: true })].sort(), name);
  const scene = runtimeMembers(Scene, { glue: true });
  assert.deepEqual([...declared.Scene.members].sort(), [...scene].sort(), 'Scene');
  for (const [name, { cls, base = [], fields = [] }] of Object.entries(own)) {
    const d = [...declared[name].members].filter((m) => !base.includes(m));
    assert.deepEqual(d.sort(), [...runtimeMembers(cls, { fields })].sort(), name);
  }

  // The Worker's views (js/mirror.js): their types are derived from the
  // table in mirror.d.ts, which must be the one the views are made from.
  const mirrorTypes = readFileSync(path.join(ROOT, 'js/mirror.d.ts'), 'utf8');
  const tuple = (t) => [...t.matchAll(/'(\w+)'/g)].map((m) => m[1]);
  const table = {};
  for (const m of mirrorTypes.matchAll(/readonly (\w+): Mirror<\s*readonly \[([^\]]*)\],\s*readonly \[([^\]]*)\],\s*readonly \[([^\]]*)\]\s*>/g)) {
    table[m[1]] = { values: tuple(m[2]), kept: tuple(m[3]), calls: tuple(m[4]) };
  }
  assert.deepEqual(table, JSON.parse(JSON.stringify(views.MIRRORS)), 'mirror.d.ts declares the table js/mirror.js has');
  const VIEWS = { TrackerView: 'tracker', HandTrackerView: 'hand', PointerView: 'pointer', GesturesView: 'gestures' };
  const { Tracker: T, Pointer: P, HandTracker: H, Gestures: G } = pkg;
  const mirrored = { tracker: T, hand: H, pointer: P, gestures: G };
  for (const [view, kind] of Object.entries(VIEWS)) {
    const type = mirrorTypes.match(new RegExp(`export type ${view} = ([\\s\\S]*?);\\n\\n`))[1];
    // Pick<Class, Named<Mirrors['kind']> | 'extra' …> and a type literal's members.
    const picked = tuple(type.match(/Named<Mirrors\['\w+'\]>([^>]*)>/)[1]);
    const literal = type.includes('& {') ? [...declaredMembers(type.slice(type.indexOf('& {') + 3))] : [];
    const { values, kept, calls } = table[kind];
    const d = new Set([...values, ...kept, ...calls, ...picked, ...literal]);
    assert.deepEqual([...d].sort(), [...runtimeMembers(views[view])].sort(), view);
    // What a view mirrors is its class's: every name is a member of it.
    const cls = runtimeMembers(mirrored[kind], { glue: true });
    for (const n of [...values, ...kept, ...calls]) assert.ok(cls.has(n), `${view}: ${n} is not a member of the class it mirrors`);
  }
});

test('windowIn carries the window to another resolution, and tracking goes on from it', async () => {
  await init();
  const small = new Scene('518', 2);
  const large = new Scene('518', 2, 704, 480); // twice the size, the same path
  const t = new Tracker(small.render(0), small.width, small.height, small.initialBox(), { seed: 2 });
  for (let i = 1; i <= 20; i++) t.track(small.render(i));
  const box = t.windowIn(large.width, large.height);
  assert.equal(box.width, 2 * t.window.width);
  const [tx, ty] = [large.truth(20).x, large.truth(20).y];
  const cx = box.x + (box.width - 1) / 2;
  const cy = box.y + (box.height - 1) / 2;
  assert.ok(Math.hypot(cx - tx, cy - ty) < 6, `carried window centre (${cx}, ${cy}) vs truth (${tx}, ${ty})`);
  const u = new Tracker(large.render(20), large.width, large.height, box, { seed: 2 });
  let worst = 0;
  for (let i = 21; i <= 40; i++) {
    const e = u.track(large.render(i));
    const tr = large.truth(i);
    worst = Math.max(worst, Math.hypot(e.x - tr.x, e.y - tr.y));
  }
  assert.ok(worst < 8, `after the switch, worst error ${worst} px`);
  assert.throws(() => t.windowIn(0, 480), /width = 0 is not allowed/);
  for (const o of [t, u, small, large]) o.free();
});

test('Reconnect: the camera reconnection schedule, its errors, and a freed one', async () => {
  await init();
  const r = new Reconnect();
  assert.deepEqual([...r.schedule()], [500, 1000, 2000, 4000]);
  assert.equal(r.start(), 500);
  assert.equal(r.failed('no-camera'), 1000);
  assert.equal(r.attempt, 2);
  assert.throws(() => r.failed(7), /code = 7 is not allowed/);
  assert.equal(r.failed('camera-busy'), 2000);
  assert.equal(r.failed('permission-denied'), undefined, 'a withdrawn permission ends it');
  assert.equal(r.attempt, 0);
  assert.throws(() => new Reconnect({ attemps: 3 }), /unknown option 'reconnect.attemps': did you mean 'attempts'\?/);
  assert.equal(new Reconnect({ attempts: 0 }).start(), undefined);
  r.free();
  assert.throws(() => r.start(), /Reconnect.start: this Reconnect has been freed/);
});
