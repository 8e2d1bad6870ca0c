//! The synthetic webcam scenes of finger-mouse as their own WebAssembly
//! module, `pkg/scenes/finger_mouse_scenes_bg.wasm` (the package's
//! `finger-mouse/scenes`): the same scenes, with exact ground truth, that the
//! Rust tests use. Only the page's demo and the tests load it; the main
//! module (crates/wasm) holds the tracker, the pointer and the page's
//! helpers, and does not carry the scene renderer.
//!
//! | JavaScript | Rust        | core            |
//! |------------|-------------|-----------------|
//! | `Scene`    | [`JsScene`] | `scenes::Scene` |
//!
//! The two modules have separate memories: a scene renders into any RGBA
//! array, a view of the main module's memory (a tracker's `frameBuffer()`)
//! included, with one copy. Arguments are checked as the main module checks
//! them (crates/wasm-convert); nothing here panics on any input.

mod scene;

pub use scene::JsScene;

use wasm_bindgen::prelude::*;

/// Installs `console_error_panic_hook` once, when the module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

#[cfg(all(test, target_arch = "wasm32"))]
mod tests;
