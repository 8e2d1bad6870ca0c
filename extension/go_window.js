// The extension's "go" toolbar (issue 29): back, forward, reload, the
// previous and next tab, zoom out and in, and to the top of the page, each a
// button that a dwell presses as it presses the click window's (a module of
// the content script, inlined into it by the build). It sits under the click
// window, in the cursor's closed shadow root: a page's scripts cannot reach
// it. The browser's part of each action is the service worker's (fm-go);
// "to the top" scrolls this page from here.

/** The actions, in the toolbar's order, with their labels. */
export const GO_ACTIONS = /** @type {const} */ ([
  ['back', 'Back'],
  ['forward', 'Forward'],
  ['reload', 'Reload'],
  ['previous-tab', 'Previous tab'],
  ['next-tab', 'Next tab'],
  ['zoom-out', 'Zoom out'],
  ['zoom-in', 'Zoom in'],
  ['top', 'To the top'],
]);

/** The toolbar, in `container`; `go(action)` does what a button says. */
export class GoWindowView {
  /**
   * @param {HTMLElement} container
   * @param {(action: string) => void} go
   */
  constructor(container, go) {
    const el = document.createElement('div');
    el.className = 'fm-go-window';
    el.setAttribute('role', 'toolbar');
    el.setAttribute('aria-label', 'Go');
    for (const [action, label] of GO_ACTIONS) {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'fm-click-action';
      b.dataset.go = action;
      b.textContent = label;
      b.addEventListener('click', () => go(action));
      el.append(b);
    }
    container.append(el);
    this.element = el;
  }

  /** Each button's action and client box, for fm-cursor (tests and debugging). */
  boxes() {
    return [...this.element.querySelectorAll('button')].map((b) => {
      const r = b.getBoundingClientRect();
      return { action: /** @type {HTMLElement} */ (b).dataset.go, x: r.x, y: r.y, width: r.width, height: r.height };
    });
  }
}
