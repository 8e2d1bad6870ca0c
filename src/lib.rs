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
//!
//! ```
//! use finger_mouse::synth::Scene;
//! use finger_mouse::{Frame, Pointer, PointerConfig, Tracker, TrackerConfig};
//!
//! // A synthetic webcam clip with exact truth: the digits "518" written slowly.
//! let scene = Scene::named("518", 1).unwrap();
//! let (w, h) = (scene.width(), scene.height());
//! let mut rgba = vec![0u8; (w * h * 4) as usize];
//! scene.render_mut(0, &mut rgba).unwrap();
//!
//! // Start from the hand-drawn box of frame 0, as the thesis does.
//! let first = Frame::new(&rgba, w, h).unwrap();
//! let mut tracker = Tracker::new(&first, scene.initial_box(), TrackerConfig::default()).unwrap();
//! let mut pointer = Pointer::new(PointerConfig::new(w, h, 1280.0, 720.0)).unwrap();
//!
//! for i in 1..60 {
//!     scene.render_mut(i, &mut rgba).unwrap();
//!     let e = tracker.track(&Frame::new(&rgba, w, h).unwrap()).unwrap();
//!     let (tx, ty) = scene.truth(i).unwrap();
//!     assert!((e.x - tx).hypot(e.y - ty) < 5.0);
//!     let cursor = pointer.update((!e.lost).then_some((e.x, e.y)), i as f64 * 1000.0 / 30.0);
//!     assert!(cursor.x.is_finite() && cursor.y.is_finite());
//! }
//! ```
//!
//! The modules, in the order a frame meets them: [`frame`], [`color`],
//! [`motion`], [`particle_filter`], [`mean_shift`], [`tracker`] (with
//! [`detect`] to start without a box), then [`cursor`]. [`synth`] and
//! [`y4m`] make and read clips; `eval` and `pointer_eval` (native only)
//! measure; [`fitts`] scores the practice task; [`reconnect`] decides when
//! the page tries a camera that went away again.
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
pub mod reconnect;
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
