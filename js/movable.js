// Makes a fixed element movable by dragging a handle of it with a mouse or
// pen, or with the arrow keys on the handle (Shift: further) — not while it
// has the `inline` attribute (laid out by its host), nor by the finger
// cursor's own events. <finger-mouse>'s preview is its handle.

import { isFingerMouseEvent } from './click_model.js';

/**
 * @param {HTMLElement} el
 * @param {HTMLElement} handle
 */
export function movable(el, handle) {
  const move = (/** @type {number} */ dx, /** @type {number} */ dy) => {
    const r = el.getBoundingClientRect();
    const x = Math.min(Math.max(0, r.left + dx), innerWidth - r.width);
    const y = Math.min(Math.max(0, r.top + dy), innerHeight - r.height);
    Object.assign(el.style, { left: `${x}px`, top: `${y}px`, right: 'auto', bottom: 'auto' });
  };
  handle.addEventListener('keydown', (e) => {
    if (el.hasAttribute('inline')) return;
    const step = e.shiftKey ? 50 : 10;
    const d = /** @type {Record<string, [number, number]>} */ ({ ArrowLeft: [-step, 0], ArrowRight: [step, 0], ArrowUp: [0, -step], ArrowDown: [0, step] })[e.key];
    if (!d) return;
    e.preventDefault();
    move(...d);
  });
  handle.addEventListener('pointerdown', (e) => {
    // The finger cursor's own events do not drag the preview.
    if (isFingerMouseEvent(e) || e.button !== 0 || el.hasAttribute('inline')) return;
    let last = [e.clientX, e.clientY];
    const onMove = (/** @type {PointerEvent} */ m) => {
      move(m.clientX - last[0], m.clientY - last[1]);
      last = [m.clientX, m.clientY];
    };
    const onUp = () => {
      removeEventListener('pointermove', onMove);
      removeEventListener('pointerup', onUp);
    };
    addEventListener('pointermove', onMove);
    addEventListener('pointerup', onUp);
  });
}
