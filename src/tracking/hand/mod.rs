//! Two markers, index and thumb: the [`HandTracker`] runs one colour
//! particle filter per marker, each with its own reference model, prior,
//! loss detection and re-acquisition, and keeps them off each other's
//! window (issue 15; the thesis's future work, ch. 5.2: "tracking
//! multiple fingers in order to realize other mouse events").
//!
//! * [`HandConfig`] (`hand_config.rs`): the two trackers' configurations,
//!   the thumb's colour and how hard they are kept apart.
//! * [`HandTracker`] (`hand_tracker.rs`): the two filters over a frame.
//! * [`HandEstimate`] (`hand_estimate.rs`): both tips and their sizes.

mod hand_config;
mod hand_estimate;
mod hand_tracker;

pub use hand_config::{HandConfig, THUMB_SEED};
pub use hand_estimate::HandEstimate;
pub use hand_tracker::HandTracker;
