// A helper of the browser tests that start FingerMouse themselves (latency,
// worker): in a page of the site whose app is not started.

/**
 * FingerMouse.start(options) in `page` (a page of the site, the app not
 * started: its content is cleared) into a <video> of the page, so that
 * recordFrames() reads the stamps of the frames shown; its frame events are
 * forwarded to the window as the app forwards its own, and it is
 * globalThis.__fm (the app's globalThis.fingerMouse is the app's). Resolves
 * to `{ok: true, worker, reader}`, or `{ok: false, code, message}` when
 * start() rejected.
 */
export function startController(page, options) {
  return page.evaluate(async (o) => {
    const { default: init, FingerMouse } = await import(new URL('js/index.js', location.href).href);
    await init();
    document.body.replaceChildren();
    const video = document.createElement('video');
    document.body.append(video);
    try {
      const fm = await FingerMouse.start({ cursor: false, video, ...o });
      fm.addEventListener('frame', (e) => dispatchEvent(new CustomEvent('fingermouse:frame', { detail: e.detail })));
      globalThis.__fm = fm;
      return { ok: true, worker: fm.worker, reader: fm.reader };
    } catch (e) {
      return { ok: false, code: e.code, message: e.message };
    }
  }, options);
}
