//! # finger-mouse-tools
//!
//! The native side of finger-mouse: the evaluations that the `finger-mouse`
//! command line prints, the accuracy tests assert and the docs' tables come
//! from. The core crate, `finger_mouse`, holds every decision; this crate only
//! measures it (files, clocks, tables), so it is never compiled to wasm.
//!
//! * [`eval`]: the trackers' accuracy and cost on the synthetic scenes.
//! * [`pointer_eval`]: the pointer's jitter, lag, path error and dwell clicks
//!   on the default tracker's output.
//! * [`gesture_eval`]: the pinch gestures (click, drag, scroll) on the
//!   two-marker tracker's output.
//! * [`report`]: the generated tables of `docs/results.md` and the
//!   fingerprint of the code that makes them.

pub mod eval;
pub mod gesture_eval;
pub mod pointer_eval;
pub mod pointing_eval;
pub mod report;
