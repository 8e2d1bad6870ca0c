// The extension's "go" toolbar (issue 29): back, forward, reload, the
// previous and next tab, zoom out and in, to the top of the page, and pause
// (Resume while paused: the one button a dwell presses then), each a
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
  ['pause', 'Pause'],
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
      if (action === 'pause') b.setAttribute('aria-pressed', 'false');
      b.addEventListener('click', () => go(action));
      el.append(b);
    }
    container.append(el);
    this.element = el;
  }

  /**
   * Shows whether the pointer is paused: the pause button says Resume (and is pressed) while it is.
   * @param {boolean} paused
   */
  showPaused(paused) {
    const b = /** @type {HTMLElement | null} */ (this.element.querySelector('[data-go=pause]'));
    if (!b || b.getAttribute('aria-pressed') === String(paused)) return;
    b.textContent = paused ? 'Resume' : 'Pause';
    b.setAttribute('aria-pressed', String(paused));
  }

  /** Each button's action and client box, for fm-cursor (tests and debugging). */
  boxes() {
    return [...this.element.querySelectorAll('button')].map((b) => {
      const r = b.getBoundingClientRect();
      return { action: /** @type {HTMLElement} */ (b).dataset.go, x: r.x, y: r.y, width: r.width, height: r.height };
    });
  }
}
