// The page driver: the one module that touches the page's DOM for the
// pointer. drive(state) takes what the package's Pointer gives per frame,
// {x, y, moved, click, status, dwellProgress} in the page's viewport CSS px,
// and leave() is called when the pointer goes to another tab or stops.
//
// The events are the package's click model (js/click_model.js, ClickModel:
// hit testing through open shadow roots, the pointer and mouse event
// sequence, focus, the default targets), loaded from the extension. Where
// that module is not built into the extension, a dwell only activates the
// interactive element under the cursor (focus, then its click()).

const FALLBACK_TARGETS = 'a[href], button, input, select, textarea, label, summary, [role=button], [role=link], [tabindex]';

async function clickModelDriver() {
  const m = await import('./js/click_model.js');
  const model = new m.ClickModel();
  const isTarget = m.targetTest();
  return {
    drive(s) {
      const seen = s.status === 'tracking' || s.status === 'still';
      const el = seen ? model.move(s.x, s.y) : model.hover;
      if (s.click && el && m.closestComposed(el, isTarget)) model.perform('click', el, s.x, s.y);
    },
    leave: () => model.leave(),
  };
}

function fallbackDriver() {
  return {
    drive(s) {
      if (!s.click) return;
      const target = document.elementFromPoint(s.x, s.y)?.closest(FALLBACK_TARGETS);
      if (!target) return;
      target.focus({ focusVisible: false });
      target.click();
    },
    leave() {},
  };
}

// The build lists js/click_model.js as a web-accessible resource when js/ has it.
const hasClickModel = chrome.runtime
  .getManifest()
  .web_accessible_resources.some((w) => w.resources.includes('js/click_model.js'));
const driver = hasClickModel ? await clickModelDriver() : fallbackDriver();

/** One frame's pointer state: move over, and on a dwell click, the page. */
export function drive(state) {
  driver.drive(state);
}

/** The pointer left this page (another tab, or stopped). */
export function leave() {
  driver.leave();
}
