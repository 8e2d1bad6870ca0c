//! What the package's two WebAssembly modules share at the JavaScript
//! boundary: `convert` (JavaScript values to numbers, sizes and boxes, and
//! the messages that name a bad one) and `rgba` (frame arguments). The main
//! module (crates/wasm: the tracker, the pointer, the page's helpers) and
//! the scenes module (crates/wasm-scenes: the synthetic scenes for the demo
//! and the tests) both check their arguments with these, so that a bad
//! argument reads the same from either.
//!
//! No `#[wasm_bindgen]` export lives here: a module links only the
//! functions it calls.

pub mod convert;
pub mod rgba;
