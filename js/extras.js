// The page bindings of crates/wasm: MarkerFinder (automatic and click
// initialisation, src/tracking/marker_finder.rs), Calibration (whether
// init=auto may start, src/tracking/calibration.rs), FittsSession (the
// Fitts' law statistics, src/fitts.rs), Reconnect (when to try a camera
// that went away again, src/reconnect.rs), ClickWindow and Switch (which
// key and gamepad presses click, src/pointer/switch.rs). Environment-neutral: js/index.js and
// js/node.js both re-export them.

import * as glue from '../pkg/finger_mouse.js';
import { DETACHED, guard, requireInit, staleView } from './guard.js';

const VIEW = Symbol('the frameBuffer() view last handed out');

/**
 * The finder's `frameBuffer()` as the Tracker's (core.js): one view, made
 * again only once wasm memory grew and detached it; `find()`, `findAt()` and
 * `startTracker()` refuse to read the buffer while the view last handed out
 * is detached, since a frame written into it did not reach the finder. Its
 * bytes are frame-buffer memory (crates/wasm/src/frame_buffer.rs), so a view
 * kept after `free()` never writes into another object.
 */
function finderBufferChecks(cls) {
  const proto = cls.prototype;
  const { frameBuffer, free } = proto;
  proto.frameBuffer = function () {
    const view = this[VIEW];
    if (view && view.byteLength !== 0) return view;
    this[VIEW] = frameBuffer.call(this);
    return this[VIEW];
  };
  for (const key of ['find', 'findAt', 'learntColor', 'startTracker']) {
    const read = proto[key];
    proto[key] = function (...args) {
      if (this[VIEW]?.byteLength === 0) throw staleView('MarkerFinder', key, 'finder', 'frameBuffer', `${DETACHED} the finder`);
      return read.apply(this, args);
    };
  }
  proto.free = function () {
    this[VIEW] = null;
    free.call(this);
  };
  if (Symbol.dispose) proto[Symbol.dispose] = proto.free;
}

/** Finds the red marker in a frame; see index.d.ts. */
export class MarkerFinder extends glue.MarkerFinder {
  static {
    guard(glue.MarkerFinder, 'MarkerFinder');
    finderBufferChecks(glue.MarkerFinder);
  }

  constructor(width, height, color) {
    requireInit('new MarkerFinder()');
    super(width, height, color);
  }
}

/** Whether the view is safe to start on by itself, the circle, the mask (src/tracking/calibration.rs); see extras.d.ts. */
export class Calibration extends glue.Calibration {
  static {
    guard(glue.Calibration, 'Calibration');
  }

  constructor(width, height, color) {
    requireInit('new Calibration()');
    super(width, height, color);
  }
}

/** Fitts' law statistics of one sequence of selections; see index.d.ts. */
export class FittsSession extends glue.FittsSession {
  static {
    guard(glue.FittsSession, 'FittsSession');
  }

  constructor(width) {
    requireInit('new FittsSession()');
    super(width);
  }
}

/** When to try a camera whose track ended again; see controller.d.ts. */
export class Reconnect extends glue.Reconnect {
  static {
    guard(glue.Reconnect, 'Reconnect');
  }

  constructor(config) {
    requireInit('new Reconnect()');
    super(config);
  }
}

/** Which gesture each dwell makes, as chosen in the click window; see controller.d.ts. */
export class ClickWindow extends glue.ClickWindow {
  static {
    guard(glue.ClickWindow, 'ClickWindow');
  }

  constructor(options) {
    requireInit('new ClickWindow()');
    super(options);
  }
}

/** Which key and gamepad button presses click (src/pointer/switch.rs); see extras.d.ts. */
export class Switch extends glue.Switch {
  static {
    guard(glue.Switch, 'Switch');
  }

  constructor(options) {
    requireInit('new Switch()');
    super(options);
  }
}

/** Scrolling with one marker (the click window's Scroll) and the scroll zones; see extras.d.ts. */
export class Autoscroll extends glue.Autoscroll {
  static {
    guard(glue.Autoscroll, 'Autoscroll');
  }

  constructor(options) {
    requireInit('new Autoscroll()');
    super(options);
  }
}

/** The on-screen keyboard's keys, shift, caps and layers (src/keyboard/); see extras.d.ts. */
export class Keyboard extends glue.Keyboard {
  static {
    guard(glue.Keyboard, 'Keyboard');
  }

  constructor() {
    requireInit('new Keyboard()');
    super();
  }
}

/** Words and their counts for the keyboard's word prediction (src/keyboard/word_list.rs); see extras.d.ts. */
export class WordList extends glue.WordList {
  static {
    guard(glue.WordList, 'WordList');
  }

  constructor(text) {
    requireInit('new WordList()');
    super(text);
  }
}
