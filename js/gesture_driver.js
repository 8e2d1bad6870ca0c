// The pinch gestures' per-frame glue between the Rust objects and the page
// (browsers, and the pure part anywhere): every decision (pinch, freeze,
// click, drag, scroll) is Rust's (Gestures, src/pointer/gestures.rs); this
// module turns one frame's GestureState into the page's mouse events.
//
// Two halves, so that the Rust side can run in a Worker and the DOM side on
// the page:
//
//   gestureStep(state)          pure: a GestureState (what Gestures.update
//                               returns) → the frame's actions, plain data
//                               that postMessage can carry:
//                               { press, release, click, wheelDy, x, y,
//                                 phase, button, frozen }
//   applyGesture(model, a, el)  DOM: those actions through a ClickModel at
//                               the cursor: 'click', 'press', 'release' (the
//                               events of js/click_model.js), and wheel
//                               events on what is under the cursor.
//
// The cursor's own move (hover, pointermove) is the controller's, as with
// one marker; applyGesture runs after it on the same frame, so that a
// release lands where the cursor now is. A press is sent where the cursor is
// frozen (Rust holds it still while a pinch closes), so it lands where the
// user aimed.

/** What applyGesture needs of one frame: plain data (a Worker can post it). */
export function gestureStep(state) {
  const p = state.pointer;
  const press = state.press === true;
  const release = state.release === true;
  return {
    press: press && !release,
    release: release && !press,
    click: press && release,
    wheelDy: Number.isFinite(state.wheelDy) ? state.wheelDy : 0,
    x: p.x,
    y: p.y,
    phase: state.phase,
    button: state.button === true,
    frozen: state.frozen === true,
  };
}

/** Whether a step has anything for the page. */
export function gestureActs(a) {
  return a.press || a.release || a.click || a.wheelDy !== 0;
}

/**
 * Sends one frame's actions through `model` (a ClickModel) on `el`, the
 * element under the cursor (ClickModel.move's result); returns the gesture
 * sent ('click', 'press', 'release', 'scroll' or null) for the controller's
 * events.
 */
export function applyGesture(model, a, el) {
  /** @type {'click' | 'press' | 'release' | 'scroll' | null} */
  let sent = null;
  if (a.click && el) {
    model.perform('click', el, a.x, a.y);
    sent = 'click';
  } else if (a.press && el) {
    model.perform('press', el, a.x, a.y);
    sent = 'press';
  } else if (a.release && model.pressed) {
    // A release lands anywhere (even off the page's elements: on the
    // element the press went to).
    model.perform('release', el ?? model.pressedElement, a.x, a.y);
    sent = 'release';
  }
  if (a.wheelDy !== 0 && el) {
    model.wheel(el, a.x, a.y, a.wheelDy);
    sent ??= 'scroll';
  }
  return sent;
}
