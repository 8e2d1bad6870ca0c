//! [`KeepOut`]: the hook by which a [`HandTracker`] keeps one marker's
//! particles off the other marker's window.
//!
//! [`HandTracker`]: crate::tracking::hand::HandTracker

use super::Tracker;
use crate::frame::Frame;
use crate::tracking::constants::FREE_OVERLAP;
use crate::tracking::tracker::Estimate;
use glam::Vec2;

/// The other marker's window, which this tracker's particles are kept off:
/// a particle's log-likelihood loses `weight · λ · (f − FREE_OVERLAP) /
/// (1 − FREE_OVERLAP)` where the share `f` of its window that overlaps
/// the other's exceeds [`FREE_OVERLAP`] (0 below it), and a
/// re-acquisition find beyond it is refused.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct KeepOut {
    /// The other window's centre.
    pub(crate) centre: Vec2,
    /// The other window's half width and half height.
    pub(crate) half: Vec2,
    /// The penalty's weight, in units of λ (0 turns the penalty off and
    /// keeps only the refusal of finds).
    pub(crate) weight: f32,
}

impl KeepOut {
    /// The share of a window of half size `half` centred at `p` that
    /// overlaps the other window.
    #[inline]
    pub(crate) fn overlap(&self, p: Vec2, half: Vec2) -> f32 {
        let lo = (p - half).max(self.centre - self.half);
        let hi = (p + half).min(self.centre + self.half);
        let side = (hi - lo).max(Vec2::ZERO);
        side.x * side.y / (4.0 * half.x * half.y)
    }

    /// The penalty, in units of λ, of a window of half size `half` at `p`.
    #[inline]
    pub(crate) fn penalty(&self, p: Vec2, half: Vec2) -> f32 {
        let f = self.overlap(p, half);
        if f <= FREE_OVERLAP {
            0.0
        } else {
            self.weight * (f - FREE_OVERLAP) / (1.0 - FREE_OVERLAP)
        }
    }

    /// Whether a window of half size `half` at `p` lies on the other
    /// marker (overlaps it beyond [`FREE_OVERLAP`]).
    #[inline]
    pub(crate) fn claims(&self, p: Vec2, half: Vec2) -> bool {
        self.overlap(p, half) > FREE_OVERLAP
    }
}

impl Tracker {
    /// [`Tracker::track`] with the particles kept off `keep_out` (none:
    /// exactly `track`).
    ///
    /// # Errors
    ///
    /// As [`Tracker::track`].
    pub(crate) fn track_keeping_out(
        &mut self,
        frame: &Frame,
        keep_out: Option<KeepOut>,
    ) -> Result<Estimate, Error> {
        self.keep_out = keep_out;
        let result = self.track(frame);
        self.keep_out = None;
        result
    }

    /// Half the window's size.
    pub(super) fn half_window(&self) -> Vec2 {
        let (w, h) = self.color.window();
        Vec2::new(w as f32, h as f32) * 0.5
    }
}

use crate::error::Error;

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn overlap_and_penalty() {
        let k = KeepOut {
            centre: Vec2::new(10.0, 10.0),
            half: Vec2::splat(9.0),
            weight: 1.0,
        };
        let half = Vec2::splat(9.0);
        assert_eq!(k.overlap(Vec2::new(10.0, 10.0), half), 1.0);
        assert_eq!(k.penalty(Vec2::new(10.0, 10.0), half), 1.0);
        // Touching tips, a tape (16 px) apart: a ninth overlaps, no penalty.
        let touching = Vec2::new(26.0, 10.0);
        assert!((k.overlap(touching, half) - 2.0 / 18.0).abs() < 1e-6);
        assert_eq!(k.penalty(touching, half), 0.0);
        assert!(!k.claims(touching, half));
        assert_eq!(k.overlap(Vec2::new(40.0, 10.0), half), 0.0);
        assert!(k.claims(Vec2::new(14.0, 12.0), half));
    }
}
