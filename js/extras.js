// The page bindings of src/wasm.rs ("---- page bindings ----"): MarkerFinder
// (automatic and click initialisation, src/detect.rs) and FittsSession (the
// Fitts' law statistics, src/fitts.rs). Environment-neutral: js/index.js and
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
