// The on-screen click window (eViacam's and Camera Mouse's): one button per
// dwell action (click, double click, right click, drag, scroll), chosen by dwelling
// on it, or with the mouse or the keyboard. Its state is the Rust
// ClickWindow the controller holds (src/pointer/click_window.rs); this is
// only its view. Browsers only.

/** The actions, in the window's order, with their labels. */
const ACTIONS = [
  ['click', 'Click'],
  ['double-click', 'Double click'],
  ['right-click', 'Right click'],
  ['drag', 'Drag'],
  ['scroll', 'Scroll'],
];

/** The click window's toolbar over a ClickWindow (`actions`). */
export class ClickWindowView {
  /** Renders into `container`, or fixed at the top right of the page when none is given. */
  constructor(actions, container) {
    this.actions = actions;
    const el = document.createElement('div');
    el.className = 'fm-click-window';
    el.setAttribute('role', 'toolbar');
    el.setAttribute('aria-label', 'Click action');
    this.buttons = ACTIONS.map(([action, label]) => {
      const b = document.createElement('button');
      b.type = 'button';
      b.className = 'fm-click-action';
      b.dataset.action = action;
      b.textContent = label;
      b.setAttribute('aria-pressed', 'false');
      b.addEventListener('click', () => {
        actions.choose(action);
        this.update();
      });
      el.append(b);
      return b;
    });
    if (container) {
      container.append(el);
    } else {
      // CSSOM styles (allowed under a CSP without 'unsafe-inline').
      Object.assign(el.style, { position: 'fixed', top: '8px', right: '8px', zIndex: '2147483646', display: 'flex', gap: '6px' });
      for (const b of this.buttons) Object.assign(b.style, { minWidth: '64px', minHeight: '48px', font: 'inherit' });
      document.body.append(el);
    }
    this.element = el;
    this.update();
  }

  /**
   * Adds a button that runs `run` when pressed (a command, not a dwell
   * action: the Keyboard), after the actions.
   * @param {string} name  its `data-command`
   * @param {string} label
   * @param {() => void} run
   */
  addCommand(name, label, run) {
    const b = document.createElement('button');
    b.type = 'button';
    b.className = 'fm-click-command';
    b.dataset.command = name;
    b.textContent = label;
    // A command keeps the focus where it is (in the field the keyboard types into).
    b.addEventListener('mousedown', (e) => e.preventDefault());
    b.addEventListener('click', run);
    if (this.buttons[0]?.style.minWidth) Object.assign(b.style, { minWidth: '64px', minHeight: '48px', font: 'inherit' });
    this.element.append(b);
    return b;
  }

  /** Shows the chosen action (aria-pressed) and whether a drag holds the button (data-pressed). */
  update() {
    const a = this.actions;
    for (const b of this.buttons) {
      const on = String(b.dataset.action === a.action);
      if (b.getAttribute('aria-pressed') !== on) b.setAttribute('aria-pressed', on);
    }
    const pressed = String(a.pressed);
    if (this.element.dataset.pressed !== pressed) this.element.dataset.pressed = pressed;
  }

  remove() {
    this.element.remove();
  }
}
