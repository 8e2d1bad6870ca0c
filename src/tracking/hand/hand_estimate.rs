//! [`HandEstimate`]: the [`HandTracker`](super::HandTracker)'s answer for
//! one frame.

use crate::tracking::Estimate;

/// Both tips in one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandEstimate {
    /// The index fingertip (the pointer), as [`Tracker::track`] gives it.
    ///
    /// [`Tracker::track`]: crate::Tracker::track
    pub index: Estimate,
    /// The thumb tip; `None` while the thumb has never been found.
    /// [`Estimate::lost`] while it is hidden or out of view: its `x, y`
    /// then hold its last good position.
    pub thumb: Option<Estimate>,
    /// The index marker's size along the line between the two markers'
    /// centres, camera px ([`Tracker::reach_along`] both ways, taken while
    /// both are seen with their tapes apart; the last taken while one is
    /// not, or they touch; its window's width before the first): the size
    /// a pinch threshold is a multiple of. (The
    /// window's width until issue 28, which grows when a tape is seen
    /// across a diagonal, so that the same touch read differently at
    /// different angles.)
    ///
    /// [`Tracker::reach_along`]: crate::Tracker::reach_along
    pub index_size: f32,
    /// The thumb marker's size along the same line, camera px (0 while the
    /// thumb has never been found).
    pub thumb_size: f32,
}

impl HandEstimate {
    /// The distance between the tips, camera px, when both are seen
    /// (neither lost).
    ///
    /// ```
    /// use finger_mouse::{Estimate, HandEstimate};
    /// let tip = |x: f32, y: f32| Estimate {
    ///     x, y, vx: 0.0, vy: 0.0, confidence: 0.9, n_eff: 50.0, lost: false, reacquired: false,
    /// };
    /// let e = HandEstimate { index: tip(10.0, 10.0), thumb: Some(tip(13.0, 14.0)), index_size: 18.0, thumb_size: 18.0 };
    /// assert_eq!(e.tip_distance(), Some(5.0));
    /// ```
    pub fn tip_distance(&self) -> Option<f32> {
        let thumb = self.thumb.filter(|t| !t.lost)?;
        (!self.index.lost)
            .then(|| crate::tracking::length(self.index.position() - thumb.position()))
    }

    /// Whether one tip is hidden behind the other: exactly one is lost, and
    /// its last good position lies within one window width of the other,
    /// which is seen (a tight pinch seen from the side, where one tape
    /// covers the other).
    ///
    /// ```
    /// use finger_mouse::{Estimate, HandEstimate};
    /// let tip = |x: f32, lost: bool| Estimate {
    ///     x, y: 50.0, vx: 0.0, vy: 0.0, confidence: 0.9, n_eff: 50.0, lost, reacquired: false,
    /// };
    /// let e = |index, thumb| HandEstimate { index, thumb: Some(thumb), index_size: 18.0, thumb_size: 18.0 };
    /// assert!(e(tip(50.0, true), tip(60.0, false)).one_covers_the_other());
    /// assert!(!e(tip(50.0, true), tip(90.0, false)).one_covers_the_other());
    /// assert!(!e(tip(50.0, false), tip(60.0, false)).one_covers_the_other());
    /// ```
    pub fn one_covers_the_other(&self) -> bool {
        let Some(thumb) = self.thumb else {
            return false;
        };
        if self.index.lost == thumb.lost {
            return false;
        }
        let d = crate::tracking::length(self.index.position() - thumb.position());
        d <= self.index_size.max(self.thumb_size)
    }
}
