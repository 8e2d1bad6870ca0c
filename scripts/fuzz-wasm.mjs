// Random calls across the package's wasm API (issue 28): every exported
// class of finger-mouse (Tracker, HandTracker, MarkerFinder, Calibration, Pointer,
// Gestures, ClickWindow, Autoscroll, FittsSession, Reconnect, Switch) and of finger-mouse/scenes
// (Scene), every method and accessor their prototypes have, in a random
// order, with random arguments: plausible ones (frames of the right length
// with a marker in them, boxes inside the frame, the options each class
// knows with values near and far from their ranges) and hostile ones (NaN,
// ±Infinity, negative and huge numbers, wrong types, buffers of wrong
// lengths, views of wasm memory, getters and Proxies that throw, objects
// already freed, calls re-entering from a getter). Seeded, so that a run
// can be repeated call for call.
//
//   node scripts/fuzz-wasm.mjs [--calls N] [--seed S] [--quiet]
//
// Prints the calls made, calls per second, and what they ended in: returned,
// a typed error (an Error thrown by the package, counted by kind), a panic
// (console_error_panic_hook's "panicked at"), a trap (a
// WebAssembly.RuntimeError) or a poisoned object (wasm-bindgen's "recursive
// use of an object detected": an exception passed through wasm while the
// object was borrowed) or any other exception through wasm (thrown by
// JavaScript that wasm called). Exits with status 1 on any of those four,
// printing the first few with the call that made them. `npm test`'s
// js step runs a short run (tests/js/fuzz.test.mjs); docs/development.md
// has the long run's command and result.

import { performance } from 'node:perf_hooks';
import { pathToFileURL } from 'node:url';

const USAGE = 'usage: node scripts/fuzz-wasm.mjs [--calls N] [--seed S] [--quiet]';

/** sfc32 (a small fast counter-based generator), seeded from one number. */
function rng(seed) {
  let a = 0x9e3779b9;
  let b = 0x243f6a88;
  let c = 0xb7e15162;
  let d = seed >>> 0;
  const next = () => {
    a >>>= 0;
    b >>>= 0;
    c >>>= 0;
    d >>>= 0;
    let t = (a + b) | 0;
    a = b ^ (b >>> 9);
    b = (c + (c << 3)) | 0;
    c = (c << 21) | (c >>> 11);
    d = (d + 1) | 0;
    t = (t + d) | 0;
    c = (c + t) | 0;
    return (t >>> 0) / 4294967296;
  };
  for (let i = 0; i < 16; i++) next();
  return next;
}

/** The fuzzer over the package's modules `fm` (finger-mouse) and `scenes` (finger-mouse/scenes). */
export class Fuzz {
  constructor(fm, scenes, seed) {
    this.fm = fm;
    this.scenes = scenes;
    this.random = rng(seed);
    /** Live objects by class name, and freed ones (all classes). */
    this.live = new Map();
    this.freed = [];
    this.counts = { calls: 0, returned: 0, typed: new Map(), panics: 0, traps: 0, poisoned: 0, throughWasm: 0, harness: 0, other: new Map() };
    this.failures = [];
    this.called = new Map();
    this.panicked = false;
    this.options = new Map();
    this.classes = {
      Tracker: fm.Tracker,
      HandTracker: fm.HandTracker,
      MarkerFinder: fm.MarkerFinder,
      Calibration: fm.Calibration,
      Pointer: fm.Pointer,
      Gestures: fm.Gestures,
      ClickWindow: fm.ClickWindow,
      Autoscroll: fm.Autoscroll,
      FittsSession: fm.FittsSession,
      Reconnect: fm.Reconnect,
      Switch: fm.Switch,
      Keyboard: fm.Keyboard,
      WordList: fm.WordList,
      Scene: scenes.Scene,
    };
    for (const name of Object.keys(this.classes)) this.live.set(name, []);
    this.discoverOptions();
  }

  // ---- random values ------------------------------------------------------

  int(lo, hi) {
    return lo + Math.floor(this.random() * (hi - lo + 1));
  }

  chance(p) {
    return this.random() < p;
  }

  pick(list) {
    return list[Math.floor(this.random() * list.length)];
  }

  /** A number: mostly in `lo..hi`, sometimes one of the edge values. */
  number(lo = -10, hi = 10) {
    if (this.chance(0.7)) return lo + this.random() * (hi - lo);
    if (this.chance(0.5)) return Math.round(lo + this.random() * (hi - lo));
    return this.pick([0, -0, 1, -1, 0.5, NaN, Infinity, -Infinity, 1e300, -1e300, 2 ** 31, 2 ** 32, 2 ** 53, 2 ** 53 + 2, -(2 ** 31), Number.MIN_VALUE, Number.EPSILON, 255, 256, 8192, 8193, 65535, 1e-9, 1e9]);
  }

  /** Something that is not what was asked for. */
  wrong(depth = 0) {
    const kinds = [
      () => undefined,
      () => null,
      () => true,
      () => false,
      () => this.pick(['', 'x', '64', 'NaN', 'adaptive', 'relative', 'pinch', 'blue', 'click', '518', '1,2,3']),
      () => this.number(-1e6, 1e6),
      () => BigInt(this.int(-5, 2 ** 30)),
      () => Symbol('fuzz'),
      () => () => 1,
      () => [],
      () => [1, 2, 3],
      () => ({}),
      () => new Uint8Array(this.int(0, 64)),
      () => new Float32Array(this.int(0, 16)),
      () => this.hostile(),
      () => this.anyObject(),
      () => (depth < 2 ? { x: this.wrong(depth + 1), y: 1, width: this.wrong(depth + 1), height: 5 } : 0),
    ];
    return this.pick(kinds)();
  }

  /** A value whose reading throws, or re-enters the API. */
  hostile() {
    const boom = () => {
      throw new Error('fuzz');
    };
    const revocable = Proxy.revocable({}, {});
    revocable.revoke();
    const reenter = () => {
      // A call on some object from inside a read: a getter that frees, or
      // uses, what is being configured.
      const o = this.anyObject();
      if (o && this.chance(0.5)) this.release(o);
      else this.callOn(o, true);
      return 1;
    };
    return this.pick([
      () => Object.defineProperty({}, this.pick(['x', 'gain', 'particles', 'sticky', 'attempts', 'hue', 'pinchEnter', 'keepApart']), { get: boom, enumerable: true }),
      () => new Proxy({}, { ownKeys: boom }),
      () => new Proxy({ x: 1 }, { get: boom }),
      () => new Proxy({ x: 1 }, { getOwnPropertyDescriptor: boom }),
      () => new Proxy(new Uint8Array(this.int(0, 64)), {}),
      () => revocable.proxy,
      () => Object.defineProperty({}, this.pick(['x', 'gain', 'dwell', 'seed', 'width']), { get: reenter, enumerable: true }),
      () => ({ valueOf: boom }),
      () => ({ valueOf: reenter }),
    ])();
  }

  /** A live or freed object of any class, or nothing. */
  anyObject() {
    if (this.freed.length && this.chance(0.2)) return this.pick(this.freed);
    const name = this.pick(Object.keys(this.classes));
    const list = this.live.get(name);
    return list.length ? this.pick(list) : undefined;
  }

  /** A frame side: mostly small, sometimes not a side at all, rarely large. */
  side() {
    if (this.chance(0.85)) return this.int(4, 64);
    if (this.chance(0.6)) return this.int(65, 360);
    if (this.chance(0.9)) return this.pick([0, -1, 1, 2, 3, NaN, Infinity, 1.5, 8193, 1e9, '64', undefined, null]);
    return this.int(1000, 2000);
  }

  /**
   * An RGBA frame of `w × h` (usually the right length, with a red and
   * sometimes a blue square on skin or desk), or a wrong one.
   */
  frame(w, h) {
    const ok = Number.isInteger(w) && Number.isInteger(h) && w > 0 && h > 0 && w * h <= 4e6;
    if (!ok || this.chance(0.08)) return this.chance(0.5) ? this.wrong() : new Uint8Array(this.int(0, 4096));
    const len = w * h * 4;
    if (this.chance(0.05)) return new Uint8Array(len + this.pick([-4, -1, 1, 4]));
    const px = this.chance(0.2) ? new Uint8ClampedArray(len) : new Uint8Array(len);
    const bg = this.chance(0.5) ? [205, 150, 125] : [225, 215, 195];
    const noise = this.chance(0.5) ? this.int(0, 40) : 0;
    for (let i = 0; i < len; i += 4) {
      px[i] = bg[0] + ((this.random() - 0.5) * noise) | 0;
      px[i + 1] = bg[1];
      px[i + 2] = bg[2];
      px[i + 3] = 255;
    }
    const square = (rgb) => {
      const s = this.int(2, Math.max(2, Math.min(w, h) >> 1));
      const x0 = this.int(0, Math.max(0, w - s));
      const y0 = this.int(0, Math.max(0, h - s));
      for (let y = y0; y < Math.min(h, y0 + s); y++) {
        for (let x = x0; x < Math.min(w, x0 + s); x++) px.set(rgb, (y * w + x) * 4);
      }
    };
    if (this.chance(0.8)) square([200, 25, 35]);
    if (this.chance(0.4)) square([30, 72, 190]);
    if (this.chance(0.05)) {
      // A view of wasm memory: another object's frame buffer.
      const t = this.pick(this.live.get('Tracker').concat(this.live.get('MarkerFinder')));
      try {
        const view = t?.frameBuffer();
        if (view && view.length === len) {
          view.set(px);
          return view;
        }
      } catch {
        // a freed or stale one: the frame as it is
      }
    }
    return px;
  }

  /** A box `{x, y, width, height}` in a `w × h` frame, or a wrong one. */
  box(w, h) {
    if (this.chance(0.1)) return this.wrong();
    const fw = Number.isFinite(w) ? w : 64;
    const fh = Number.isFinite(h) ? h : 64;
    const bw = this.chance(0.9) ? this.int(1, Math.max(1, fw)) : this.number(-100, 10000);
    const bh = this.chance(0.9) ? this.int(1, Math.max(1, fh)) : this.number(-100, 10000);
    const b = {
      x: this.chance(0.9) ? this.int(-2, Math.max(0, fw - 1)) : this.number(-1e4, 1e4),
      y: this.chance(0.9) ? this.int(-2, Math.max(0, fh - 1)) : this.number(-1e4, 1e4),
      width: bw,
      height: bh,
    };
    if (this.chance(0.05)) delete b[this.pick(['x', 'y', 'width', 'height'])];
    if (this.chance(0.05)) b[this.pick(['x', 'y', 'width', 'height'])] = this.wrong();
    return b;
  }

  // ---- the options each class knows ---------------------------------------

  /**
   * The keys of every options object, as the binding names them: taken
   * from its own "unknown option" message (which lists the known keys), so
   * that a key added to a table is fuzzed without a change here.
   */
  discoverOptions() {
    const { fm } = this;
    const probe = (make) => {
      try {
        make({ zzzUnknown: 1 });
      } catch (e) {
        const m = /the known (?:options|keys of \S+) are (.*)$/.exec(e.message);
        if (m) return m[1].split(', ');
      }
      return [];
    };
    const frame = new Uint8Array(16 * 16 * 4);
    const tables = {
      tracker: (o) => new fm.Tracker(frame, 16, 16, { x: 4, y: 4, width: 6, height: 6 }, o),
      hand: (o) => new fm.HandTracker(frame, 16, 16, { x: 4, y: 4, width: 6, height: 6 }, null, {}, o),
      color: (o) => new fm.MarkerFinder(16, 16, o),
      pointer: (o) => new fm.Pointer(o),
      gestures: (o) => new fm.Gestures(o),
      clickWindow: (o) => new fm.ClickWindow(o),
      scroll: (o) => new fm.Autoscroll(o),
      reconnect: (o) => new fm.Reconnect(o),
      switch: (o) => new fm.Switch(o),
    };
    for (const [name, make] of Object.entries(tables)) {
      const keys = probe(make);
      const nested = {};
      for (const k of keys) {
        const sub = probe((o) => make({ [k]: o }));
        if (sub.length) nested[k] = sub;
      }
      this.options.set(name, { keys, nested });
    }
  }

  /** A value for the option `key`: plausible for its name, or any. */
  optionValue(key) {
    if (this.chance(0.15)) return this.wrong();
    const enums = {
      method: ['adaptive', 'velocity', 'general', 'mean-shift', 'particle', 'x'],
      history: ['estimate', 'particle', 'x'],
      mapping: ['relative', 'absolute', 'x'],
      clicks: ['dwell', 'pinch', 'both', 'x'],
      thumbColor: ['blue', 'green', '30,72,190', 'red', '1,2', '999,0,0'],
      keys: ['any', ['Space'], ['Enter', 'F13'], [], ['Sp ace'], ['Space', 5], Array.from({ length: 17 }, (_, i) => `F${i}`), 'Space'],
    };
    if (enums[key]) return this.pick(enums[key]);
    if (/^(redetect|requireSkin|mirror|sticky|gamepad)$/.test(key)) return this.chance(0.9) ? this.chance(0.5) : this.wrong();
    if (key === 'seed') return this.chance(0.8) ? this.int(0, 2 ** 31) : this.pick([-1, 2 ** 53, 2 ** 64, BigInt(this.int(0, 1e9)), 2n ** 64n, -1n, 0.5]);
    if (/Bins$/.test(key)) return this.int(-1, 20);
    if (/^(particles)$/.test(key)) return this.chance(0.9) ? this.int(0, 400) : this.number(-1, 2e5);
    if (/Frames|After|attempts|refine|maxIterations|averageFrames/.test(key)) return this.chance(0.8) ? this.int(-1, 70) : this.number(-10, 1e6);
    if (/camera(Width|Height)/.test(key)) return this.chance(0.8) ? this.int(1, 2000) : this.number(-10, 1e5);
    if (/page(Width|Height)/.test(key)) return this.number(-10, 5000);
    if (/Ms$/.test(key)) return this.number(-100, 12000);
    return this.number(-2, 30);
  }

  /** An options object of the table `name`, or a wrong one. */
  optionsFor(name, depth = 0) {
    if (this.chance(0.08)) return this.chance(0.5) ? undefined : this.wrong();
    const table = this.options.get(name);
    if (!table) return undefined;
    const o = {};
    for (let n = this.int(0, 4); n > 0; n--) {
      const key = this.pick(table.keys);
      if (table.nested[key] && depth < 2 && this.chance(0.7)) {
        const sub = this.chance(0.2) ? this.pick([true, false, null]) : {};
        if (typeof sub === 'object' && sub) for (let m = this.int(0, 4); m > 0; m--) sub[this.pick(table.nested[key])] = this.optionValue(this.pick(table.nested[key]));
        o[key] = sub;
      } else {
        o[key] = this.optionValue(key);
      }
    }
    if (this.chance(0.03)) o[this.pick(['partciles', 'Gain', 'zzz'])] = 1;
    return o;
  }

  // ---- objects, methods, calls --------------------------------------------

  /** A new object of class `name` from random arguments (it may throw). */
  make(name) {
    const { fm, scenes } = this;
    // Half the trackers from arguments that are all well formed (a frame
    // of 16 to 64 px a side, boxes inside it, no options), so that their
    // methods get called as often as the others'.
    const sane = this.chance(0.5);
    const w = sane ? this.int(16, 64) : this.side();
    const h = sane ? this.int(16, 64) : this.chance(0.9) ? this.side() : w;
    const box = () => (sane ? { x: this.int(0, w - 8), y: this.int(0, h - 8), width: this.int(3, 8), height: this.int(3, 8) } : this.box(w, h));
    const frame = () => {
      if (!sane) return this.frame(w, h);
      let px;
      do px = this.frame(w, h);
      while (!ArrayBuffer.isView(px) || px.length !== w * h * 4);
      return px;
    };
    switch (name) {
      case 'Tracker':
        return new fm.Tracker(frame(), w, h, box(), sane ? { seed: this.int(0, 1e6) } : this.optionsFor('tracker'));
      case 'HandTracker':
        return new fm.HandTracker(frame(), w, h, box(), this.chance(0.5) ? null : box(), sane ? { seed: this.int(0, 1e6) } : this.optionsFor('tracker'), sane ? undefined : this.optionsFor('hand'));
      case 'MarkerFinder':
        return new fm.MarkerFinder(w, h, this.chance(0.7) ? undefined : this.optionsFor('color'));
      case 'Calibration': {
        const color = this.chance(0.6) ? undefined : this.chance(0.5) ? this.pick(['red', 'blue', 'green', '200,30,40', 'purple', '1,2']) : this.optionsFor('color');
        return new fm.Calibration(w, h, color);
      }
      case 'Pointer':
        return new fm.Pointer(this.optionsFor('pointer'));
      case 'Gestures':
        return new fm.Gestures(this.optionsFor('gestures'));
      case 'ClickWindow':
        return new fm.ClickWindow(this.optionsFor('clickWindow'));
      case 'Autoscroll':
        return new fm.Autoscroll(this.optionsFor('scroll'));
      case 'FittsSession':
        return new fm.FittsSession(this.chance(0.9) ? this.number(-5, 100) : this.wrong());
      case 'Reconnect':
        return new fm.Reconnect(this.optionsFor('reconnect'));
      case 'Switch':
        return new fm.Switch(this.optionsFor('switch'));
      case 'Keyboard':
        return new fm.Keyboard();
      case 'WordList': {
        const words = ['the', 'they', 'there', 'watch', 'water', 'über', "it's", 'x'.repeat(this.int(60, 70))];
        const line = () => (this.chance(0.9) ? `${this.pick(words)} ${this.int(0, 1e6)}` : this.pick(['#', '', 'the', 'a -1', 'a 1 2', 'b 99999999999999999999999']));
        return new fm.WordList(this.chance(0.9) ? Array.from({ length: this.int(0, 12) }, line).join('\n') : this.wrong());
      }
      case 'Scene': {
        const names = scenes.Scene.names();
        const sceneName = this.chance(0.9) ? this.pick(names) : this.wrong();
        const seed = this.chance(0.8) ? this.int(0, 1000) : this.optionValue('seed');
        // Scenes are drawn at their own size (352×240) or a random one.
        return this.chance(0.7) ? new scenes.Scene(sceneName, seed) : new scenes.Scene(sceneName, seed, this.chance(0.8) ? this.int(200, 360) : w, this.chance(0.8) ? this.int(150, 240) : h);
      }
      default:
        throw new Error(`no maker for ${name}`);
    }
  }

  /** The methods and accessors of an object's class (prototype chain up to Object), by name. */
  members(o) {
    const out = new Map();
    for (let p = Object.getPrototypeOf(o); p && p !== Object.prototype; p = Object.getPrototypeOf(p)) {
      for (const key of Object.getOwnPropertyNames(p)) {
        if (key === 'constructor' || key.startsWith('__') || out.has(key)) continue;
        const d = Object.getOwnPropertyDescriptor(p, key);
        out.set(key, d.get ? 'get' : typeof d.value === 'function' ? 'method' : 'value');
      }
    }
    return out;
  }

  /** Arguments for `o.key(…)`: plausible for the method, or random. */
  args(o, key) {
    if (this.chance(0.1)) return Array.from({ length: this.int(0, 10) }, () => (this.chance(0.5) ? this.number(-1e3, 1e3) : this.wrong()));
    const w = peek(o, 'width');
    const h = peek(o, 'height');
    const len = peek(o, 'len');
    switch (key) {
      case 'track':
        return [this.frame(w, h)];
      case 'reset':
        if (this.chance(0.7)) return [this.frame(w, h), this.box(w, h)];
        {
          const nw = this.side();
          const nh = this.side();
          return [this.frame(nw, nh), this.box(nw, nh), nw, nh];
        }
      case 'writeI420': {
        const bw = this.int(0, Math.max(0, (w | 0) + 2));
        const bh = this.int(0, Math.max(0, (h | 0) + 2));
        const y = bw * bh;
        const c = Math.ceil(bw / 2) * Math.ceil(bh / 2);
        const planes = [0, bw, y, Math.ceil(bw / 2), y + c, Math.ceil(bw / 2)];
        const args = [this.int(0, 4) * 2, this.int(0, 4) * 2, bw, bh, ...planes];
        if (this.chance(0.3)) args[this.int(0, 9)] = this.number(-1e10, 1e10);
        return args;
      }
      case 'windowIn':
        return [this.side(), this.side()];
      case 'findAt':
        return [this.number(-10, (w | 0) + 10), this.number(-10, (h | 0) + 10)];
      case 'startTracker':
        return [this.box(w, h), this.optionsFor('tracker')];
      case 'learntColor':
        return [this.box(w, h)];
      case 'begin':
        return [this.number(-50, 2000), this.number(-50, 2000), this.clock()];
      case 'update':
        if (o instanceof this.fm.Autoscroll) return [this.chance(0.1) ? NaN : this.number(-50, 2000), this.number(-50, 2000), this.clock(), this.number(-10, 2000), this.chance(0.9) ? this.chance(0.2) : this.wrong()];
        if (o instanceof this.fm.Gestures) {
          const p = this.chance(0.9) ? this.pick(this.live.get('Pointer')) ?? this.anyObject() : this.wrong();
          const n = () => (this.chance(0.1) ? NaN : this.number(-50, 700));
          return [p, n(), n(), n(), n(), this.number(-5, 60), this.number(-5, 60), this.clock()];
        }
        return [this.chance(0.1) ? NaN : this.number(-50, 700), this.chance(0.1) ? NaN : this.number(-50, 500), this.clock()];
      case 'recenter':
        return this.chance(0.3) ? [] : [this.number(-100, 3000), this.number(-100, 3000)];
      case 'setPageSize':
      case 'setCameraSize':
        return [this.chance(0.9) ? this.number(-10, 4000) : this.wrong(), this.chance(0.9) ? this.number(-10, 4000) : this.wrong()];
      case 'setOptions':
        return [this.optionsFor(o instanceof this.fm.Pointer ? 'pointer' : 'gestures')];
      case 'choose':
        return [this.chance(0.9) ? this.pick(['click', 'double-click', 'right-click', 'drag', 'scroll', 'press', 'x']) : this.wrong()];
      case 'dwell':
        if (o instanceof this.fm.Autoscroll) return [this.number(-50, 2000), this.number(-50, 2000), this.chance(0.9) ? this.chance(0.2) : this.wrong()];
        return [this.chance(0.9) ? this.chance(0.5) : this.wrong()];
      case 'addTrial':
        return [...Array.from({ length: 7 }, () => this.number(-100, 1500)), this.chance(0.8) ? this.pick(['dwell', 'pinch', 'mouse', undefined]) : this.wrong()];
      case 'isHit':
        return Array.from({ length: 4 }, () => this.number(-100, 1500));
      case 'count':
      case 'summary':
        return [this.chance(0.8) ? this.pick(['dwell', 'pinch', 'mouse', undefined]) : this.wrong()];
      case 'failed':
        return [this.chance(0.9) ? this.pick(['no-camera', 'camera-busy', 'track-ended', 'permission-denied', 'x']) : this.wrong()];
      case 'truth':
      case 'render':
        return [this.chance(0.9) ? this.int(-2, (len | 0) + 2) : this.wrong()];
      case 'renderInto': {
        const owner = this.chance(0.3) ? this.pick(this.live.get('Tracker').concat(this.live.get('HandTracker'))) : undefined;
        let view;
        try {
          view = owner?.frameBuffer();
        } catch {
          // freed from inside an earlier call: no view
        }
        return [this.chance(0.9) ? this.int(-1, (len | 0) + 1) : this.wrong(), view ?? this.frame(w, h), this.chance(0.8) ? undefined : this.chance(0.5) ? this.chance(0.5) : this.wrong()];
      }
      case 'keyDown':
      case 'takes': {
        const code = this.chance(0.9) ? this.pick(['Space', 'Enter', 'NumpadEnter', 'KeyA', 'F13', '', 'Sp ace']) : this.wrong();
        const flag = () => (this.chance(0.95) ? this.chance(0.3) : this.wrong());
        return key === 'takes' ? [code, flag(), flag()] : [code, flag(), flag(), flag(), this.clock()];
      }
      case 'gamepadButtons':
        return [this.chance(0.9) ? this.int(-1, 4) : this.wrong(), this.chance(0.9) ? this.int(0, 0xffff) : this.number(-1e10, 1e10), this.clock()];
      case 'gamepadGone':
        return [this.chance(0.9) ? this.int(-1, 4) : this.wrong()];
      case 'nextRegion':
        return this.chance(0.5) ? [] : [{}];
      case 'press':
      case 'label':
      case 'kind':
        return [this.chance(0.9) ? this.int(-2, (peek(o, 'keyCount') | 0) + 2) : this.wrong()];
      case 'predict':
        return [this.chance(0.9) ? this.pick(['', 'th', 'my wa', 'The', 'Üb', 'x'.repeat(80), 'a b ']) : this.wrong(), this.chance(0.9) ? this.int(-1, 12) : this.wrong()];
      case 'see':
        return [this.chance(0.9) ? this.pick(this.live.get('MarkerFinder')) ?? this.anyObject() : this.wrong()];
      case 'maskInto': {
        const n = (peek(o, 'maskWidth') | 0) * (peek(o, 'maskHeight') | 0) * 4;
        const out = this.chance(0.8) ? new Uint8ClampedArray(n) : this.chance(0.5) ? new Uint8ClampedArray(this.int(0, n + 8)) : this.wrong();
        return [out, this.chance(0.8) ? this.int(0, 0xffffffff) : this.chance(0.5) ? this.number(-1e10, 1e10) : this.wrong()];
      }
      default:
        return [];
    }
  }

  /** A time, ms: mostly rising by a frame, sometimes anything. */
  clock() {
    this.t = (this.t ?? 0) + (this.chance(0.95) ? 33 : this.number(-1e4, 1e4));
    return this.chance(0.98) ? this.t : this.number(-1e15, 1e15);
  }

  /** Runs `fn`, classifying how it ended. */
  attempt(what, fn) {
    this.counts.calls++;
    this.depth = (this.depth ?? 0) + 1;
    try {
      const out = fn();
      if (this.panicked) this.fail('panic', what, null);
      else this.counts.returned++;
      return out;
    } catch (e) {
      if (this.panicked) this.fail('panic', what, e);
      else if (e instanceof WebAssembly.RuntimeError) this.fail('trap', what, e);
      // wasm-bindgen's own errors, raw (a typed error may quote one: a
      // getter that re-entered the object being configured).
      else if (e instanceof Error && /^(recursive use of an object|attempted to take ownership|null pointer passed to rust)/.test(e.message)) this.fail('poisoned', what, e);
      // A call made from inside another (a getter that wasm called) is
      // caught here, inside that getter: it does not pass through wasm.
      else if (this.depth === 1 && throughWasm(e)) this.fail('through wasm', what, e);
      else if (e instanceof Error && !(e instanceof TypeError || e instanceof RangeError)) this.tally(this.counts.typed, kind(e.message));
      else this.tally(this.counts.other, `${e?.constructor?.name ?? typeof e}: ${kind(String(e?.message ?? e))}`);
      return undefined;
    } finally {
      this.panicked = false;
      this.depth--;
    }
  }

  tally(map, key) {
    map.set(key, (map.get(key) ?? 0) + 1);
  }

  fail(how, what, e) {
    this.counts[{ panic: 'panics', trap: 'traps', poisoned: 'poisoned', 'through wasm': 'throughWasm', harness: 'harness' }[how]]++;
    if (this.failures.length < 10) this.failures.push({ how, call: this.counts.calls, what, error: String(e?.stack ?? e) });
  }

  /** One random call on `o` (any of its methods or accessors), or a free(). */
  callOn(o, nested = false) {
    if (!o) return;
    const members = [...this.members(o)];
    const [key, kindOf] = this.pick(members);
    const cls = o.constructor?.name ?? '?';
    this.tally(this.called, `${cls}.${key}`);
    if (key === 'free') {
      this.release(o);
      return;
    }
    const what = `${cls}.${key}`;
    if (kindOf === 'get') {
      this.attempt(what, () => o[key]);
      return;
    }
    if (kindOf !== 'method') return;
    const args = nested ? [] : this.args(o, key);
    this.attempt(`${what}(${args.map(describe).join(', ')})`, () => o[key](...args));
  }

  /** Frees `o` (which may already be freed, or be in a call: re-entered). */
  release(o) {
    this.attempt(`${o.constructor?.name}.free()`, () => o.free());
    for (const list of this.live.values()) {
      const i = list.indexOf(o);
      if (i >= 0 && o.__wbg_ptr === 0) {
        list.splice(i, 1);
        this.freed.push(o);
        if (this.freed.length > 50) this.freed.shift();
      }
    }
  }

  /**
   * One step: make an object (of a class with fewer than six alive; a Scene
   * one time in five, as it costs most to make), free one, call on a freed
   * one, call a static function, or, most often, call a method or accessor
   * of a live object of a class chosen at random among those alive.
   */
  step() {
    const names = Object.keys(this.classes);
    const alive = names.filter((n) => this.live.get(n).length > 0);
    const r = this.random();
    if (alive.length === 0 || r < 0.04) {
      const name = this.pick(names);
      const list = this.live.get(name);
      if (list.length >= 6 || (name === 'Scene' && !this.chance(0.2))) return this.callOn(this.anyObject());
      this.tally(this.called, `new ${name}`);
      const o = this.attempt(`new ${name}`, () => this.make(name));
      if (o) list.push(o);
    } else if (r < 0.06) {
      this.release(this.pick(this.live.get(this.pick(alive))));
    } else if (r < 0.07 && this.freed.length) {
      this.callOn(this.pick(this.freed));
    } else if (r < 0.075) {
      this.statics();
    } else {
      this.callOn(this.pick(this.live.get(this.pick(alive))));
    }
  }

  /** The static functions: Scene.names, FittsSession.sequence / layout, wasmMemory. */
  statics() {
    const { fm, scenes } = this;
    const which = this.pick(['names', 'sequence', 'layout', 'wasmMemory']);
    this.tally(this.called, which);
    const n = () => (this.chance(0.8) ? this.int(-2, 40) : this.number(-1e10, 1e10));
    if (which === 'names') this.attempt('Scene.names()', () => scenes.Scene.names());
    if (which === 'sequence') this.attempt('FittsSession.sequence', () => fm.FittsSession.sequence(n()));
    if (which === 'layout') this.attempt('FittsSession.layout', () => fm.FittsSession.layout(n(), this.number(-1e3, 1e3), this.number(-1e3, 1e3), this.number(-1e3, 1e3)));
    if (which === 'wasmMemory') this.attempt('wasmMemory()', () => fm.wasmMemory());
  }

  /** Runs `calls` calls; returns the summary. */
  run(calls) {
    const start = performance.now();
    while (this.counts.calls < calls) {
      try {
        this.step();
      } catch (e) {
        // The fuzzer's own slip (a value it looked at threw outside a
        // call it made): counted, so that a long run is not lost to it.
        this.fail('harness', 'the fuzzer', e);
      }
    }
    const seconds = (performance.now() - start) / 1000;
    for (const list of this.live.values()) for (const o of list.splice(0)) this.attempt('free', () => o.free());
    return { ...this.counts, seconds, perSecond: this.counts.calls / seconds, failures: this.failures, called: this.called };
  }
}

/**
 * Whether `e` was thrown by JavaScript that wasm called (an import on a
 * caller's value) and so passed through wasm's frames, which it leaves
 * unfinished: after some two hundred of them the module traps. The
 * binding's own errors are made in wasm too (`__wbg_Error_…`), but thrown
 * by the glue once wasm has returned.
 */
function throughWasm(e) {
  const stack = typeof e?.stack === 'string' ? e.stack : '';
  if (!/wasm-function\[/.test(stack)) return false;
  const first = stack.split('\n').find((l) => /^\s+at /.test(l)) ?? '';
  return !/__wbg_Error_/.test(first);
}

/** `o[key]`, or undefined when reading it throws (a freed object). */
function peek(o, key) {
  try {
    return o[key];
  } catch {
    return undefined;
  }
}

/** The kind of an error message: its words up to the first value, briefly. */
function kind(message) {
  const m = String(message);
  const patterns = [
    [/ is not allowed: /, 'value not allowed'],
    [/^unknown option/, 'unknown option'],
    [/ is missing/, 'missing key'],
    [/ could not be read: /, 'could not be read'],
    [/has been freed/, 'used after free()'],
    [/an object passed to it has been freed/, 'freed argument'],
    [/ last returned is stale/, 'stale view'],
    [/ has \d+ bytes but a /, 'frame of the wrong length'],
    [/ must be a Uint8Array/, 'not a frame'],
    [/ must be an object/, 'not an object'],
    [/negative width or height|box|window/i, 'bad box'],
    [/writeI420/, 'writeI420 block'],
    [/addTrial/, 'addTrial'],
    [/frame size|frame of \d+×\d+|dimensions|px from 1 to 8192/i, 'frame size'],
    [/free: called while/, 'free() from inside a call'],
    [/expected instance of/, 'wrong class'],
    [/^fuzz$/, "the caller's own exception (a valueOf, before wasm)"],
  ];
  for (const [re, name] of patterns) if (re.test(m)) return name;
  return m.replace(/[0-9.]+/g, 'N').slice(0, 60);
}

/** A short description of an argument, for the failures' list. */
function describe(v) {
  if (typeof v === 'symbol') return 'Symbol()';
  if (typeof v === 'bigint') return `${v}n`;
  if (typeof v === 'function') return 'function';
  if (ArrayBuffer.isView(v)) return `${v.constructor.name}(${v.length})`;
  if (v && typeof v === 'object') {
    try {
      return JSON.stringify(v, (k, x) => (typeof x === 'bigint' ? `${x}n` : ArrayBuffer.isView(x) ? `${x.constructor.name}(${x.length})` : x)).slice(0, 120);
    } catch {
      return 'a hostile object';
    }
  }
  return String(v);
}

/** Loads the package from js/ (after `npm run build`) and runs `calls` seeded calls. */
export async function fuzz({ calls = 20_000, seed = 1 } = {}) {
  const fm = await import('../js/node.js');
  const scenes = await import('../js/scenes-node.js');
  await fm.default();
  await scenes.default();
  const f = new Fuzz(fm, scenes, seed);
  // console_error_panic_hook reports a panic with console.error before the
  // trap: count it.
  const error = console.error;
  console.error = (...args) => {
    if (args.some((a) => /panicked at/.test(String(a)))) f.panicked = true;
    else error(...args);
  };
  try {
    return f.run(calls);
  } finally {
    console.error = error;
  }
}

function parse(argv) {
  const o = { calls: 20_000, seed: 1, quiet: false };
  for (let i = 0; i < argv.length; i++) {
    const a = argv[i];
    if (a === '--calls' || a === '--seed') {
      const n = Number(argv[++i]);
      if (!Number.isInteger(n) || n < 0) throw new Error(`${a} needs a whole number\n${USAGE}`);
      o[a.slice(2)] = n;
    } else if (a === '--quiet') o.quiet = true;
    else throw new Error(`unknown argument ${a}\n${USAGE}`);
  }
  return o;
}

/** The summary as text. */
export function report(s, seed) {
  const lines = [
    `fuzz-wasm: seed ${seed}: ${s.calls.toLocaleString('en')} calls in ${s.seconds.toFixed(1)} s (${Math.round(s.perSecond).toLocaleString('en')} calls/s)`,
    `  returned ${s.returned.toLocaleString('en')}; panics ${s.panics}, traps ${s.traps}, poisoned objects ${s.poisoned}, exceptions through wasm ${s.throughWasm} (and the fuzzer's own slips ${s.harness})`,
    '  typed errors by kind:',
    ...[...s.typed].sort((a, b) => b[1] - a[1]).map(([k, n]) => `    ${n.toLocaleString('en').padStart(12)}  ${k}`),
    '  JavaScript TypeErrors and RangeErrors (argument coercion in the glue, before wasm):',
    ...[...s.other].sort((a, b) => b[1] - a[1]).map(([k, n]) => `    ${n.toLocaleString('en').padStart(12)}  ${k}`),
    `  members called: ${s.called.size}`,
  ];
  for (const f of s.failures) lines.push(`  FAILED (${f.how}) at call ${f.call}: ${f.what}\n    ${f.error.split('\n').slice(0, 4).join('\n    ')}`);
  return lines.join('\n');
}

if (import.meta.url === pathToFileURL(process.argv[1] ?? '').href) {
  const o = parse(process.argv.slice(2));
  const s = await fuzz(o);
  if (!o.quiet || s.failures.length) console.log(report(s, o.seed));
  process.exit(s.panics + s.traps + s.poisoned + s.throughWasm > 0 ? 1 : 0);
}
