//! [`HandConfig`]: everything a [`HandTracker`](super::HandTracker) can be
//! told.

use crate::error::{Error, check_range};
use crate::tracking::{MarkerColor, TrackerConfig};

/// Seed of the thumb's particle filter by default (the index keeps
/// [`TrackerConfig::default`]'s, so that one marker tracks as [`Tracker`]
/// does).
///
/// [`Tracker`]: crate::Tracker
pub const THUMB_SEED: u64 = 0x7407_b5ee;

/// Everything a [`HandTracker`](super::HandTracker) can be told.
/// `HandConfig::default()`: both markers tracked by the default tracker
/// (the thumb's filter with its own seed), the thumb's tape blue, and the
/// markers kept apart with the weight the tune side chose
/// (`docs/method.md`).
///
/// ```
/// use finger_mouse::tracking::MarkerColor;
/// use finger_mouse::HandConfig;
/// let c = HandConfig { thumb_color: MarkerColor::GREEN, ..HandConfig::default() };
/// assert!(c.validate().is_ok());
/// assert_ne!(c.index.seed, c.thumb.seed);
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandConfig {
    /// The index fingertip's tracker (the pointer).
    pub index: TrackerConfig,
    /// The thumb tip's tracker.
    pub thumb: TrackerConfig,
    /// The thumb tape's colour, by which the thumb is found when no box is
    /// given (default [`MarkerColor::BLUE`]). A box given for the thumb
    /// makes its reference model the box's histogram, whatever this says.
    pub thumb_color: MarkerColor,
    /// How hard each marker's particles are kept off the other's window, in
    /// units of λ (0–10, default 1): a particle whose window overlaps the
    /// other's by more than 35 % loses up to `keep_apart · λ` of its
    /// log-likelihood, and a re-acquisition there is refused. Only a
    /// marker that is seen (not lost) keeps the other off.
    pub keep_apart: f32,
    /// While the thumb has never been found, it is looked for on every
    /// `find_thumb_every`-th frame (1–1000, default 8: within 0.27 s at
    /// 30 fps). The marker finder reads the whole frame (at 640×480, 24–30
    /// times the cost of the index's own tracking: docs/results.md), and
    /// [`HandTracker::next_region`](super::HandTracker::next_region) is the
    /// whole frame only before the frames it runs on.
    pub find_thumb_every: u32,
}

impl Default for HandConfig {
    fn default() -> Self {
        HandConfig {
            index: TrackerConfig::default(),
            thumb: TrackerConfig {
                seed: THUMB_SEED,
                ..TrackerConfig::default()
            },
            thumb_color: MarkerColor::BLUE,
            keep_apart: 1.0,
            find_thumb_every: 8,
        }
    }
}

impl HandConfig {
    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`TrackerConfig::validate`]'s for each tracker,
    /// [`MarkerColor::validate`]'s, and [`Error::InvalidParameter`] for
    /// `keepApart` outside 0–10 or `findThumbEvery` outside 1–1000.
    pub fn validate(&self) -> Result<(), Error> {
        self.index.validate()?;
        self.thumb.validate()?;
        self.thumb_color.validate()?;
        check_range(
            "keepApart",
            self.keep_apart,
            0.0,
            10.0,
            "a number from 0 to 10",
        )?;
        if !(1..=1000).contains(&self.find_thumb_every) {
            return Err(Error::InvalidParameter {
                name: "findThumbEvery",
                expected: "a whole number from 1 to 1000",
                value: self.find_thumb_every.to_string(),
            });
        }
        Ok(())
    }
}
