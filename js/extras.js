// The page bindings of src/wasm.rs ("---- page bindings ----"): MarkerFinder
// (automatic and click initialisation, src/detect.rs) and FittsSession (the
// Fitts' law statistics, src/fitts.rs). Environment-neutral: js/index.js and
// js/node.js both re-export them.

import * as glue from '../pkg/finger_mouse.js';

function requireInit(what) {
  try {
    glue.wasmMemory();
  } catch {
    throw new Error(
      `finger-mouse is not initialised: call \`await init()\` (the package's default export) before ${what}`,
    );
  }
}

/** Finds the red marker in a frame; see index.d.ts. */
export class MarkerFinder extends glue.MarkerFinder {
  constructor(width, height, color) {
    requireInit('new MarkerFinder()');
    super(width, height, color);
  }
}

/** Fitts' law statistics of one sequence of selections; see index.d.ts. */
export class FittsSession extends glue.FittsSession {
  constructor(width) {
    requireInit('new FittsSession()');
    super(width);
  }
}
