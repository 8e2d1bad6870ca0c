// While a FingerMouse runs on a page, the page's root element says so:
// `<html data-finger-mouse="N">`, N the pointers running. The browser
// extension reads it and stands back on such a page, so that one pointer
// moves at a time; it comes back when the attribute goes. A page may set the
// attribute itself to keep the extension off.

const ATTRIBUTE = 'data-finger-mouse';

/**
 * Counts one more pointer running on `doc`'s page; the returned function
 * counts it out again (once, however often it is called).
 * @param {Document} doc
 * @returns {() => void}
 */
export function announcePointer(doc) {
  const root = doc.documentElement;
  const count = () => Number.parseInt(root.getAttribute(ATTRIBUTE) ?? '0', 10) || 0;
  root.setAttribute(ATTRIBUTE, String(count() + 1));
  let done = false;
  return () => {
    if (done) return;
    done = true;
    const left = count() - 1;
    if (left > 0) root.setAttribute(ATTRIBUTE, String(left));
    else root.removeAttribute(ATTRIBUTE);
  };
}
