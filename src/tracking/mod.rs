//! Tracking: from a frame's pixels to the fingertip's estimate.
//!
//! In the order a frame meets them: [`color`] (the HSV histogram, the
//! Bhattacharyya coefficient and the likelihood), [`motion`] (the priors:
//! general, velocity, adaptive AR), [`particle_filter`] (the SIR filter),
//! [`mean_shift`] (the baseline, and the local search of re-acquisition),
//! [`tracker`] (the one front door over all four methods, with loss and
//! re-acquisition: its `track` is a pipeline of named stages, predict,
//! weigh, re-acquire, estimate, judge, recover and update), and
//! [`marker_finder`] (finding the taped tip with no box drawn). Over two
//! trackers, [`hand`] follows two markers, index and thumb, for pinches.
//!
//! Positions, velocities and displacements are [`glam::Vec2`]s inside; the
//! public structs ([`Estimate`], [`Particle`]) keep their `x`/`y` fields and
//! give them as `position()`.

pub mod calibration;
pub mod color;
pub(crate) mod constants;
pub mod hand;
pub mod marker_finder;
pub mod mean_shift;
pub mod motion;
pub mod particle_filter;
pub mod tracker;

pub use calibration::{Calibration, Circle, Place, TapeColor, Verdict};
pub use hand::{HandConfig, HandEstimate, HandTracker};
pub use marker_finder::{MarkerColor, MarkerFinder, MarkerRegion};
pub use particle_filter::{History, Particle};
pub use tracker::{Estimate, Method, Tracker, TrackerConfig};

use glam::Vec2;

/// `|v|`, by `libm::hypotf`: every length in the tracking layer is taken
/// so, as it was before positions were [`Vec2`]s (glam's `length` squares
/// and takes the root, which rounds differently), so that native and wasm
/// agree.
#[inline]
pub(crate) fn length(v: Vec2) -> f32 {
    libm::hypotf(v.x, v.y)
}
