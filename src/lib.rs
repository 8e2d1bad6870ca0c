//! # finger-mouse
//!
//! A fingertip tracker that turns a red-taped fingertip seen by a webcam into
//! a pointer. It implements Ting Zhu's 2011 MSc thesis *Color-Based Fingertip
//! Tracking Using Modified Dynamic Model Particle Filtering Method*: a colour
//! histogram particle filter (Bhattacharyya likelihood, λ = 20, after Pérez et
//! al. 2002) whose motion prior is an adaptive high-order autoregressive model
//! with a velocity-mean Gaussian, compared with a first-order PF and with mean
//! shift.
//!
//! The core is plain Rust and knows nothing of JavaScript; `wasm.rs` is the
//! only file that does.
#![deny(missing_docs)]

pub mod color;
pub mod cursor;
pub mod detect;
pub mod error;
#[cfg(not(target_arch = "wasm32"))]
pub mod eval;
pub mod fitts;
pub mod frame;
pub mod mean_shift;
pub mod motion;
mod num;
pub mod particle_filter;
#[cfg(not(target_arch = "wasm32"))]
pub mod pointer_eval;
pub mod synth;
pub mod tracker;
#[cfg(target_arch = "wasm32")]
pub mod wasm;
pub mod y4m;

pub use cursor::{
    AccelerationConfig, DwellConfig, Mapping, OneEuroConfig, OneEuroFilter, Pointer, PointerConfig,
    PointerState, PointerStatus, Region,
};
pub use error::Error;
pub use frame::{Frame, Rect};
pub use particle_filter::{History, Particle};
pub use tracker::{Estimate, Method, Tracker, TrackerConfig};
