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
//! The core is plain Rust and knows nothing of JavaScript; the binding crate
//! (`crates/wasm`) is the only one that does.
//!
//! ```
//! use finger_mouse_scenes::Scene;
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
//! The crate is two layers and a few helpers:
//!
//! * [`tracking`]: the colour model, the priors, the particle filter, mean
//!   shift, the [`Tracker`] over them, and the marker finder;
//! * [`pointer`](mod@pointer): the fingertip's estimate to a cursor on the page.
//!
//! Beside them: [`frame`] (the borrowed RGBA image and the window),
//! [`error`], [`y4m`] (reading and writing clips), [`fitts`] (scoring the
//! practice task), [`reconnect`] (when the page tries a camera that went
//! away again) and [`num`] (numeric helpers that cannot panic). The
//! synthetic world the tests and tools run on (scenes with exact truth) is
//! the `finger-mouse-scenes` crate (`crates/scenes`); the JavaScript binding
//! and the native tools are crates of their own (`crates/wasm`,
//! `crates/tools`); `ARCHITECTURE.md` follows one frame through all of
//! them.
#![forbid(unsafe_code)]

pub mod error;
pub mod fitts;
pub mod frame;
pub mod keyboard;
mod limits;
pub mod num;
pub mod pointer;
pub mod reconnect;
mod rect;
pub mod tracking;
pub mod y4m;

pub use error::Error;
pub use frame::{Frame, Rect};
/// The vector types of the public signatures (positions, velocities,
/// displacements), so that callers need not depend on glam themselves.
pub use glam::{DVec2, Vec2};
pub use pointer::{
    AccelerationConfig, ClickSource, DwellConfig, GestureConfig, GesturePhase, GestureState,
    Gestures, HandTips, Mapping, OneEuroConfig, OneEuroFilter, Pointer, PointerConfig,
    PointerState, PointerStatus, Region,
};
pub use tracking::{
    Estimate, HandConfig, HandEstimate, HandTracker, History, Method, Particle, Tracker,
    TrackerConfig,
};
