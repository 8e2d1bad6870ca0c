// What a dwell or a pinch may act on (browsers only): the default targets
// (what a mouse user can click), a form's submit buttons (what the
// extension asks a second dwell for), the finders a `targets`-like option
// makes (a CSS selector or a predicate, tested on the element under the
// cursor and its composed ancestors), and the keys ClickWindow.dwell names
// guarded targets by. The events sent to them: js/click_model.js.

import { closestComposed } from './click_model.js';

/**
 * What a dwell may act on by default: what a mouse user can click. Searched
 * on the element under the cursor and its composed ancestors; an `onclick`
 * handler counts only on the element under the cursor itself (a handler on
 * `body` or a page's `<main>` would make the whole page a target), and a
 * negative `tabindex` (focusable by script, not by the user) not at all.
 */
export const DEFAULT_TARGETS = [
  'a[href]',
  'area[href]',
  'button',
  'input',
  'select',
  'textarea',
  'label',
  'summary',
  '[role=button]',
  '[role=link]',
  '[role=checkbox]',
  '[role=radio]',
  '[role=switch]',
  '[role=tab]',
  '[role=menuitem]',
  '[role=option]',
  '[tabindex]:not([tabindex^="-"])',
  '[contenteditable]:not([contenteditable=false])',
].join(', ');

/**
 * The controls whose action cannot be taken back, which the `confirm` option
 * of the extension guards by default: a form's submit buttons.
 */
export const CONFIRM_TARGETS = [
  'button[type=submit]',
  'form button:not([type])',
  'button[form]:not([type])',
  'input[type=submit]',
  'input[type=image]',
].join(', ');

/** Whether the element itself has a click handler (an `onclick` attribute or property). */
const hasOwnClick = (n) => n.hasAttribute?.('onclick') || typeof n.onclick === 'function';

/**
 * Turns a `targets`-like option (a CSS selector, a predicate on an element,
 * or null/undefined for `fallback`) into a finder `(el) => target | null`:
 * the nearest of `el` and its composed ancestors that matches. The default
 * (`fallback` DEFAULT_TARGETS) also takes `el` itself when it has its own
 * click handler. `fallback` null: no element matches. Throws a TypeError
 * naming the option.
 * @param {unknown} targets
 * @param {string} [name]
 * @param {string | null} [fallback]
 * @returns {(el: Element) => Element | null}
 */
export function targetFinder(targets, name = 'targets', fallback = DEFAULT_TARGETS) {
  if (targets === undefined || targets === null) {
    if (fallback === null) return () => null;
    const isDefault = fallback === DEFAULT_TARGETS;
    return (el) => closestComposed(el, (n) => n.matches(fallback)) ?? (isDefault && hasOwnClick(el) ? el : null);
  }
  if (typeof targets === 'function') return (el) => closestComposed(el, (n) => Boolean(targets(n)));
  if (typeof targets === 'string') {
    try {
      document.createDocumentFragment().querySelector(targets);
    } catch {
      throw new TypeError(`${name} = ${JSON.stringify(targets)} is not a valid CSS selector`);
    }
    return (el) => closestComposed(el, (n) => n.matches(targets));
  }
  throw new TypeError(`${name} must be a CSS selector string or a function (element) => boolean, not ${typeof targets}`);
}

/**
 * The keys `ClickWindow.dwell(onWindow, guard)` names guarded targets by:
 * one small whole number per element, kept only while the element lives.
 */
export class GuardKeys {
  #keys = new WeakMap();
  #next = 1;

  /** The key of `el` (the same one every time). */
  key(el) {
    let k = this.#keys.get(el);
    if (k === undefined) {
      k = this.#next;
      this.#next = (this.#next % 0xffffffff) + 1;
      this.#keys.set(el, k);
    }
    return k;
  }
}

