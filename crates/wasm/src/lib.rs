//! The JavaScript binding (`#[wasm_bindgen]`) of the finger-mouse core: the
//! npm package's WebAssembly module. It also compiles natively, so that
//! `cargo clippy --workspace` sees it, but only means something in wasm32.
//!
//! The binding converts and validates; every decision is made by the core.
//! Its files mirror the core's (in the style of rapier.js), one per
//! JavaScript class, each a newtype over the core's type:
//!
//! | JavaScript     | Rust               | core                                 |
//! |----------------|--------------------|--------------------------------------|
//! | `Tracker`      | [`JsTracker`]      | `tracking::Tracker`                  |
//! | `Pointer`      | [`JsPointer`]      | `pointer::Pointer`                   |
//! | `MarkerFinder` | [`JsMarkerFinder`] | `tracking::MarkerFinder`             |
//! | `Calibration`  | [`JsCalibration`]  | `tracking::Calibration`              |
//! | `FittsSession` | [`JsFittsSession`] | `fitts`                              |
//! | `Reconnect`    | [`JsReconnect`]    | `reconnect::Reconnect`               |
//! | `ClickWindow`  | [`JsClickWindow`]  | `pointer::ClickWindow`               |
//! | `Autoscroll`   | [`JsAutoscroll`]   | `pointer::Autoscroll`                |
//! | `Gestures`     | [`JsGestures`]     | `pointer::Gestures`                  |
//! | `HandTracker`  | [`JsHandTracker`]  | `tracking::HandTracker`              |
//! | `Switch`       | [`JsSwitch`]       | `pointer::Switch`                    |
//! | `Keyboard`     | [`JsKeyboard`]     | `keyboard::Keyboard`, `Placement`    |
//! | `WordList`     | [`JsWordList`]     | `keyboard::WordList`, `Prediction`   |
//!
//! and `options` (options objects read into the core's configs and back,
//! one table per config), over the two modules it shares with the scenes
//! module (crates/wasm-scenes, `finger-mouse/scenes`) in
//! crates/wasm-convert: `convert` (JavaScript values to numbers, sizes and
//! boxes, and the messages that name a bad one) and `rgba` (frame
//! arguments). The package's `js/index.d.ts` documents the classes for
//! JavaScript callers.
//!
//! The synthetic scenes are not here: only the demo and the tests need
//! them, and the renderer was a quarter of this module, so they are a second
//! module that those load.
//!
//! Rules of the boundary:
//!
//! * Every fallible call returns `Result<_, JsError>`, so a bad argument
//!   throws a JavaScript `Error` whose message is the core `Error`'s
//!   `Display` text, or a message from here in the same style
//!   (`name = value is not allowed: it must be …`).
//! * Arguments arrive as `JsValue` / `f64` and are checked here: JavaScript's
//!   own coercions (`"fifty" >>> 0 === 0`) never reach the core.
//! * Options objects are checked for unknown keys (a typo such as `partciles`
//!   throws, naming the known keys).
//! * Nothing here panics on any input: a panic in wasm leaves the module in an
//!   undefined state, so `console_error_panic_hook` only exists to make a bug
//!   readable.
//!
//! The zero-copy hot path: [`JsTracker::frame_buffer`] is a `Uint8Array`
//! view of the tracker's own frame buffer in wasm memory; JavaScript writes a
//! frame there and calls [`JsTracker::track_buffer`], which allocates nothing
//! on either side and returns nothing; the estimate is read through getters
//! (`x`, `y`, `confidence`, `lost`, …). Those views (and the finder's
//! `frameBuffer()` and the tracker's `i420Buffer()`) are made in one place,
//! `frame_buffer::FrameBuffer::view`, the crate's only `unsafe` code, over
//! allocations that only ever hold frames.
//!
//! The binding takes typed arrays and plain objects, which `js-sys` covers;
//! it takes no browser type (the camera, the video and the canvas stay in
//! `js/`), so it does not depend on `web-sys`. Measured: accepting an
//! `ImageData` itself through `web_sys::ImageData` would add 0.2–0.3 KB to
//! the module (wasm-opt -Oz), and its `data()` copies the frame into wasm
//! memory on every call; callers pass `imageData.data` instead.

use finger_mouse_wasm_convert::{convert, rgba};

mod autoscroll;
mod calibration;
mod click_window;
mod fitts_session;
mod frame_buffer;
mod gestures;
mod hand_tracker;
mod i420;
mod keyboard;
mod marker_finder;
mod options;
mod pointer;
mod reconnect;
mod switch;
mod tracker;
mod word_list;

pub use autoscroll::JsAutoscroll;
pub use calibration::JsCalibration;
pub use click_window::JsClickWindow;
pub use fitts_session::JsFittsSession;
pub use gestures::JsGestures;
pub use hand_tracker::JsHandTracker;
pub use keyboard::JsKeyboard;
pub use marker_finder::JsMarkerFinder;
pub use pointer::JsPointer;
pub use reconnect::JsReconnect;
pub use switch::JsSwitch;
pub use tracker::JsTracker;
pub use word_list::JsWordList;

use wasm_bindgen::prelude::*;

/// Installs `console_error_panic_hook` once, when the module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The module's `WebAssembly.Memory`. Views made by `frameBuffer()` are views
/// of `memory().buffer`; when the memory grows that buffer is replaced (the
/// old one is detached and has `byteLength` 0), and views must be made again.
#[wasm_bindgen(js_name = wasmMemory)]
pub fn wasm_memory() -> JsValue {
    wasm_bindgen::memory()
}

#[cfg(all(test, target_arch = "wasm32"))]
mod tests;
