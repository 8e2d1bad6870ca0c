// The page-world dispatcher (a content script with world: 'MAIN', run at
// document_start): the one script of the extension that sends events to
// the page, so that they carry the package's marker where the page's own
// scripts can read it. An event that a script of the isolated world (the
// other content scripts) dispatches is the same DOM event, but a property it
// defines on it lives on that world's wrapper only: the page would read
// `fingerMouse` as undefined and `isFingerMouseEvent(e)` as false. Sent
// from here, the events are the page world's own objects, marked as the
// package marks them (js/click_model.js, mark()).
//
// It is fed by the isolated content script (page_driver.js), one way only:
// each command is a `finger-mouse-extension` CustomEvent on the document
// whose detail is a JSON string (a string crosses the worlds as it is):
//
//   {op: 'move', x, y}               the cursor is at client (x, y)
//   {op: 'perform', gesture, x, y}   a dwell's gesture, as the extension's
//                                    ClickWindow (Rust) chose it
//   {op: 'leave', x, y}              the pointer left the page (or paused)
//                                    at (x, y): a held drag is released
//                                    there, then the leave events
//
// This script has no extension API (MAIN-world scripts get none) and sends
// nothing back, so a page that dispatches such commands itself can only
// make this script send events into the page, which its own scripts could
// send (and mark) anyway: nothing reaches the extension, its click window,
// its settings or any other tab. docs/extension.md, "Which world sends the
// events".
//
// The click model is the package's, inlined by scripts/extension.mjs at the
// line below (a MAIN-world content script is a classic script, and the
// page's CSP may forbid loading a module from the extension).

(() => {
  // @inline js/click_model.js

  const model = new ClickModel();
  const COMMAND = 'finger-mouse-extension';

  const run = (c) => {
    if (c.op === 'move') {
      model.move(c.x, c.y);
    } else if (c.op === 'perform') {
      const el = elementAt(c.x, c.y) ?? model.hover;
      if (el) model.perform(c.gesture, el, c.x, c.y);
    } else if (c.op === 'leave') {
      if (model.pressed && model.hover) model.perform('release', model.hover, c.x, c.y);
      model.leave();
    }
  };

  // Captured on the window before any page script runs (document_start).
  window.addEventListener(
    COMMAND,
    (e) => {
      if (typeof e.detail !== 'string') return;
      let c;
      try {
        c = JSON.parse(e.detail);
      } catch {
        return;
      }
      if (c === null || typeof c !== 'object') return;
      if (!(Number.isFinite(c.x) && Number.isFinite(c.y))) return;
      if (c.op === 'perform' && !['click', 'double-click', 'right-click', 'press', 'release'].includes(c.gesture)) return;
      run(c);
    },
    true,
  );
})();
