// The page bindings of crates/wasm: MarkerFinder (automatic and click
// initialisation, src/tracking/marker_finder.rs), FittsSession (the
// Fitts' law statistics, src/fitts.rs) and Reconnect (when to try a camera
// that went away again, src/reconnect.rs). Environment-neutral: js/index.js and
// js/node.js both re-export them.

import * as glue from '../pkg/finger_mouse.js';
import { guard, requireInit } from './guard.js';

/** Finds the red marker in a frame; see index.d.ts. */
export class MarkerFinder extends glue.MarkerFinder {
  static {
    guard(glue.MarkerFinder, 'MarkerFinder');
  }

  constructor(width, height, color) {
    requireInit('new MarkerFinder()');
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
