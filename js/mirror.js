// What FingerMouse's Worker mirrors to the page (browsers only; private to
// the package), declared once in MIRRORS: per mirrored object (the
// tracker, the two-marker tracker, the pointer, the gestures), the values
// the Worker posts with each frame's state, the getters the page's own copy
// answers (it checks every call and keeps the settings) and the calls that
// go to both. The Worker's side (mirrorValues) and the page's views are
// made from the table, and so are the views' types (mirror.d.ts, against
// which tsc checks the table).

/** @import { Mirrors, Snapshot } from './mirror.js' */
/** @typedef {typeof import('./mirror.js')} Declared */

/** @type {Mirrors} */
export const MIRRORS = {
  tracker: {
    values: ['x', 'y', 'vx', 'vy', 'lost', 'reacquired', 'confidence', 'nEff', 'window', 'width', 'height', 'method', 'seed', 'particleCount', 'estimate'],
    kept: [],
    calls: [],
  },
  hand: {
    values: ['x', 'y', 'lost', 'reacquired', 'confidence', 'nEff', 'window', 'width', 'height', 'estimate', 'thumbX', 'thumbY', 'thumbLost', 'indexSize', 'thumbSize'],
    kept: [],
    calls: [],
  },
  pointer: {
    values: ['state', 'x', 'y'],
    kept: ['options', 'paused'],
    calls: ['setOptions', 'setPageSize', 'setCameraSize', 'recenter', 'pause', 'resume'],
  },
  gestures: { values: ['phase', 'button'], kept: ['options'], calls: ['setOptions'] },
};

/**
 * The values `MIRRORS[kind]` names, read from `object` (the Worker's side).
 * @param {keyof Mirrors} kind
 * @param {any} object
 * @returns {Snapshot}
 */
export function mirrorValues(kind, object) {
  /** @type {Record<string, unknown>} */
  const out = {};
  for (const f of MIRRORS[kind].values) out[f] = object[f];
  return out;
}

/**
 * The class of a view of the mirrored object `kind`: its values from the
 * last frame's (`last()`; before the first frame, the page's own copy's),
 * objects copied; its kept getters from the page's own copy; its calls on
 * the page's own copy (which throws on a bad one) and then posted to the
 * Worker's. `extra` adds methods over the last frame's values and `post`.
 * @param {keyof Mirrors} kind
 * @param {{ update?: string, extra?: Record<string, (last: any, post: (method: string, args: unknown[]) => void) => unknown> }} [o]
 *   `update`: the words of update()'s error (it throws: the Worker updates the object)
 */
function viewClass(kind, { update, extra = {} } = {}) {
  const { values, kept, calls } = MIRRORS[kind];
  class View {
    /** @type {() => any} */
    #last;
    /** @type {any} */
    #own;
    /** @type {(method: string, args: unknown[]) => void} */
    #post;

    /**
     * @param {() => any} last
     * @param {any} [own]
     * @param {(method: string, args: unknown[]) => void} [post]
     */
    constructor(last, own = null, post = () => {}) {
      this.#last = last;
      this.#own = own;
      this.#post = post;
    }

    static {
      const define = (/** @type {string} */ name, /** @type {PropertyDescriptor} */ d) => Object.defineProperty(this.prototype, name, { ...d, configurable: true });
      for (const f of values) {
        define(f, {
          get: /** @this {View} */ function () {
            const s = this.#last();
            const v = s ? s[f] : this.#own[f];
            return v !== null && typeof v === 'object' ? { ...v } : v;
          },
        });
      }
      for (const f of kept) {
        define(f, {
          get: /** @this {View} */ function () {
            return this.#own[f];
          },
        });
      }
      for (const f of calls) {
        define(f, {
          value: /** @this {View} */ function (/** @type {unknown[]} */ ...args) {
            this.#own[f](...args);
            this.#post(f, args);
          },
          writable: true,
        });
      }
      for (const [f, fn] of Object.entries(extra)) {
        define(f, {
          value: /** @this {View} */ function () {
            return fn(this.#last(), this.#post);
          },
          writable: true,
        });
      }
      if (update) {
        define('update', {
          value() {
            throw new Error(update);
          },
          writable: true,
        });
      }
      define('free', {
        value: /** @this {View} */ function () {
          this.#own?.free();
        },
        writable: true,
      });
    }
  }
  return View;
}

/**
 * The Worker's tracker as the last frame left it (read-only), and
 * `particles()`: the last frame's, sent from the first call on (that call
 * asks for them with `post` and returns an empty array).
 */
export const TrackerView = /** @type {Declared['TrackerView']} */ (/** @type {unknown} */ (viewClass('tracker', {
  extra: {
    particles(/** @type {Snapshot} */ s, post) {
      if (!s.particles) {
        post('particles', []);
        return new Float32Array(0);
      }
      return s.particles.slice();
    },
  },
})));

/** The Worker's HandTracker (two markers) as the last frame left it (read-only). */
export const HandTrackerView = /** @type {Declared['HandTrackerView']} */ (/** @type {unknown} */ (viewClass('hand')));

/** The Worker's Pointer as the page sees it: `state`, `x` and `y` the last frame's. */
export const PointerView = /** @type {Declared['PointerView']} */ (/** @type {unknown} */ (viewClass('pointer', {
  update: "Pointer.update: this pointer is updated in FingerMouse's Worker, from the camera (start FingerMouse with `worker: false` to drive a Pointer of the page's own)",
})));

/** The Worker's Gestures as the page sees it: `phase` and `button` the last frame's. */
export const GesturesView = /** @type {Declared['GesturesView']} */ (/** @type {unknown} */ (viewClass('gestures', {
  update: "Gestures.update: these gestures are updated in FingerMouse's Worker, from the camera (start FingerMouse with `worker: false` to drive a Gestures of the page's own)",
})));
