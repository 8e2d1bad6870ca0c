// The one way the package's entry points load a wasm module (js/index.js and
// js/node.js for the main module, js/scenes.js and js/scenes-node.js for the
// scenes): idempotent, and retryable after a failed load. Private to the
// package.

/**
 * `{ init, initSync }` over `instantiate(source)`, which may return a
 * promise or throw: `init(source)` runs it once and returns the same promise
 * on every call (a failed load can be retried); `initSync(instantiateSync)`
 * runs `instantiateSync()` unless the module is loaded or loading.
 */
export function loader(instantiate) {
  let ready;
  return {
    init(source) {
      ready ??= new Promise((resolve) => resolve(instantiate(source))).then(
        () => undefined,
        (e) => {
          ready = undefined;
          throw e;
        },
      );
      return ready;
    },
    initSync(instantiateSync) {
      if (ready) return;
      instantiateSync();
      ready = Promise.resolve();
    },
  };
}
