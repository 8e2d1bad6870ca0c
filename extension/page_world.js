// The page-world script: the one part of the extension that sends events to
// the page, so that they carry the package's marker where the page's own
// scripts can read it. An event that a script of the isolated world (the
// content script) dispatches is the same DOM event, but a property it
// defines on it lives on that world's wrapper only: the page would read
// `fingerMouse` as undefined and `isFingerMouseEvent(e)` as false. Sent
// from here, the events are the page world's own objects, marked as the
// package marks them (js/click_model.js).
//
// The service worker injects pageWorld(channel) into the page the pointer
// is on, only while the pointer is there (chrome.scripting.executeScript,
// world 'MAIN', func: pageWorld, args: [channel]); `channel` is an event
// type chosen at random for this injection and given to this page's content
// script only. executeScript sends the function as its source text, so it
// holds everything it uses: the build (scripts/inline.mjs) puts the click
// model's module into it at the @inline-imports line.
//
// It is fed by the content script (page_driver.js), one way only: each
// command is a CustomEvent of type `channel` on the document whose detail
// is a JSON string (a string crosses the worlds as it is):
//
//   {op: 'move', x, y}               the cursor is at client (x, y)
//   {op: 'perform', gesture, x, y}   a dwell's gesture, as the extension's
//                                    ClickWindow (Rust) chose it
//   {op: 'wheel', x, y, dx, dy, latch}
//                                    a scroll's step: a wheel event at
//                                    client (x, y) and, unless cancelled,
//                                    the scroll itself, on the element
//                                    there when `latch` (the scroll's
//                                    first step) and on that one after
//   {op: 'leave', x?, y?}            the pointer paused: a held drag is
//                                    released at (x, y), then the leave
//                                    events
//   {op: 'detach', x?, y?}           the pointer left the page or stopped:
//                                    as leave, then the listener goes and
//                                    the state is forgotten
//
// It keeps nothing on the page (no global, no attribute, no class), has no
// extension API (MAIN-world scripts get none) and sends nothing back; what
// a page can still do with it is in docs/extension.md, "Which world sends
// the events".

import { ClickModel, elementAt } from '../js/click_model.js';

/** Listens for the content script's commands on event type `channel`, until a detach. */
export function pageWorld(channel) {
  'use strict';
  // @inline-imports

  const GESTURES = ['click', 'double-click', 'right-click', 'press', 'release'];
  /** @type {ClickModel | null} */
  let model = new ClickModel({ hoverClass: null });

  const at = (c) => Number.isFinite(c.x) && Number.isFinite(c.y);
  /** The element a scroll's wheel events go to (latched on its first step). */
  /** @type {Element | null} */
  let wheelAt = null;
  const px = (v) => (Number.isFinite(v) ? Math.max(-1e5, Math.min(1e5, v)) : 0);

  /** The pointer leaves the page: a held drag is released where it was, then the leave events. */
  function leaveAt(c) {
    const m = /** @type {ClickModel} */ (model);
    if (m.pressed && m.hover && at(c)) m.perform('release', m.hover, c.x, c.y);
    m.leave();
  }

  /** One command, while attached (listen() checks). */
  function run(c) {
    const m = /** @type {ClickModel} */ (model);
    if (c.op === 'move' && at(c)) {
      m.move(c.x, c.y);
    } else if (c.op === 'perform' && at(c) && GESTURES.includes(c.gesture)) {
      const el = elementAt(c.x, c.y) ?? m.hover;
      if (el) m.perform(c.gesture, el, c.x, c.y);
    } else if (c.op === 'wheel' && at(c)) {
      if (c.latch || !wheelAt?.isConnected) wheelAt = elementAt(c.x, c.y) ?? m.hover;
      if (wheelAt) m.wheel(wheelAt, c.x, c.y, px(c.dy), px(c.dx));
    } else if (c.op === 'leave') {
      leaveAt(c);
    } else if (c.op === 'detach') {
      leaveAt(c);
      removeEventListener(channel, listen, true);
      model = null;
    }
  }

  function listen(e) {
    // After a detach nothing is done, even if a page kept the listener.
    if (!model || typeof e.detail !== 'string') return;
    let c;
    try {
      c = JSON.parse(e.detail);
    } catch {
      return;
    }
    if (c !== null && typeof c === 'object') run(c);
  }

  addEventListener(channel, listen, true);
}
