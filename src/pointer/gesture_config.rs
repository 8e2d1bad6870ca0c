//! [`GestureConfig`]: the thresholds of the two-marker gestures, and
//! [`ClickSource`], what clicks.

use super::check::{check_f32, check_f64};
use crate::error::Error;

/// What makes a click: the dwell (one marker, as before), the pinch (index
/// and thumb markers), or both.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ClickSource {
    /// Dwell clicks only; the pinch presses nothing (`"dwell"`).
    Dwell,
    /// Pinch presses only; the pointer's dwell clicks are dropped
    /// (`"pinch"`, the default).
    #[default]
    Pinch,
    /// Both (`"both"`).
    Both,
}

impl ClickSource {
    /// Whether a pinch presses the button.
    pub fn pinch(self) -> bool {
        self != ClickSource::Dwell
    }

    /// Whether a dwell clicks.
    pub fn dwell(self) -> bool {
        self != ClickSource::Pinch
    }
}

/// The thresholds of the two-marker gestures (see
/// [`Gestures`](crate::pointer::Gestures) for the rules they enter).
///
/// Distances are *ratios*: the distance between the index and thumb markers'
/// centres over the markers' size along the line between them (the mean of
/// the two tapes' sizes along it, camera px, [`HandTips`]), so that the same
/// settings hold at every resolution, every distance from the camera and
/// every angle: tapes that touch read about 1. (Until issue 28 the size was
/// the mean of the two windows' widths, which grow when a tape is seen
/// across a diagonal, so that the same touch read differently at
/// different angles.)
///
/// [`HandTips`]: super::HandTips
///
/// Defaults (tuned on the gesture evaluation's tune side, `finger-mouse
/// eval-gestures --split tune`; docs/results.md, "Gestures"):
/// `pinch_enter = 1.1`, `pinch_leave = 1.2`, `min_frames = 1`,
/// `freeze_ratio = 2.4`, `freeze_speed = 4` sizes/s, `freeze_max_ms = 400`,
/// `drag_start = 0.3`, `scroll_hold_ms = 330`, `scroll_gain = 1`,
/// `lost_frames = 30`, clicks by pinch. With the sizes along the line
/// between the tips, a pinch's frames read at most about 0.97 and a near
/// miss half a tape width apart at least about 1.4, at every angle:
/// `pinch_enter` 1.1 lies in the middle, and `pinch_leave` 1.2 sees the
/// release within 2 frames of the tapes parting (a lower one splits more
/// tight pinches in two). `drag_start` 0.3 lies in the middle of the range that
/// turns no tight click into a drag (one tape sliding behind the other
/// moves both centres) and completes every drag. The sweep:
/// `crates/tools/examples/gesture_sweep.rs`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GestureConfig {
    /// A pinch starts when the ratio is below this (`pinchEnter`, > 0, ≤ 10).
    pub pinch_enter: f32,
    /// A pinch ends when the ratio is above this (`pinchLeave`, at least
    /// `pinchEnter`, ≤ 10): the hysteresis.
    pub pinch_leave: f32,
    /// Consecutive frames beyond a threshold before the pinch state changes
    /// (`minFrames`, 1 to 30).
    pub min_frames: u32,
    /// The cursor freezes when the ratio is below this while no pinch is on
    /// (`freezeRatio`, at least `pinchLeave`, ≤ 20): the markers are closing.
    pub freeze_ratio: f32,
    /// The cursor also freezes when the ratio falls at least this fast,
    /// sizes per second (`freezeSpeed`, > 0, ≤ 1000), while it is below twice
    /// `freezeRatio`.
    pub freeze_speed: f32,
    /// A freeze that no pinch follows lasts at most this long, ms
    /// (`freezeMaxMs`, 0 to 10000): fingers held close without pinching do
    /// not hold the cursor for long.
    pub freeze_max_ms: f64,
    /// A pinch whose index tip moves this far (in marker sizes) from where
    /// the pinch started, before `scroll_hold_ms`, is a drag (`dragStart`,
    /// > 0, ≤ 10).
    pub drag_start: f32,
    /// A pinch held within `drag_start` for this long, ms, scrolls when it
    /// moves (`scrollHoldMs`, 0 to 10000).
    pub scroll_hold_ms: f64,
    /// Wheel page px per page px of the cursor's mapping (`scrollGain`,
    /// −100 to 100, not 0; negative: the page scrolls against the hand).
    pub scroll_gain: f32,
    /// Frames a marker may be missing during a pinch before the pinch is
    /// released (`lostFrames`, 0 to 300): one marker may hide the other for
    /// the whole of a tight pinch.
    pub lost_frames: u32,
    /// What makes a click (`clicks`).
    pub clicks: ClickSource,
}

impl Default for GestureConfig {
    fn default() -> Self {
        GestureConfig {
            pinch_enter: 1.1,
            pinch_leave: 1.2,
            min_frames: 1,
            freeze_ratio: 2.4,
            freeze_speed: 4.0,
            freeze_max_ms: 400.0,
            drag_start: 0.3,
            scroll_hold_ms: 330.0,
            scroll_gain: 1.0,
            lost_frames: 30,
            clicks: ClickSource::Pinch,
        }
    }
}

impl GestureConfig {
    /// Checks every setting; errors name it as JavaScript spells it
    /// (`pinchEnter`, …).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for the first setting that is not finite
    /// or outside the range its field documents (including `pinchLeave`
    /// below `pinchEnter` and `freezeRatio` below `pinchLeave`).
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::pointer::GestureConfig;
    /// let mut c = GestureConfig::default();
    /// assert!(c.validate().is_ok());
    /// c.pinch_leave = c.pinch_enter - 0.1;
    /// assert!(c.validate().unwrap_err().to_string().starts_with("pinchLeave"));
    /// ```
    pub fn validate(&self) -> Result<(), Error> {
        let ratio = |name, v: f32, lo: f32, hi: f32, expected| {
            check_f32(name, v, v > 0.0 && v >= lo && v <= hi, expected)
        };
        ratio(
            "pinchEnter",
            self.pinch_enter,
            0.0,
            10.0,
            "a ratio greater than 0 and at most 10",
        )?;
        ratio(
            "pinchLeave",
            self.pinch_leave,
            self.pinch_enter,
            10.0,
            "a ratio from pinchEnter to 10",
        )?;
        ratio(
            "freezeRatio",
            self.freeze_ratio,
            self.pinch_leave,
            20.0,
            "a ratio from pinchLeave to 20",
        )?;
        ratio(
            "freezeSpeed",
            self.freeze_speed,
            0.0,
            1000.0,
            "a speed in sizes per second greater than 0 and at most 1000",
        )?;
        ratio(
            "dragStart",
            self.drag_start,
            0.0,
            10.0,
            "a ratio greater than 0 and at most 10",
        )?;
        check_frames("minFrames", self.min_frames, 1, 30)?;
        check_frames("lostFrames", self.lost_frames, 0, 300)?;
        const MS: &str = "a time in ms from 0 to 10000";
        let ms = |name, v: f64| check_f64(name, v, (0.0..=10_000.0).contains(&v), MS);
        ms("freezeMaxMs", self.freeze_max_ms)?;
        ms("scrollHoldMs", self.scroll_hold_ms)?;
        let g = self.scroll_gain;
        check_f32(
            "scrollGain",
            g,
            g != 0.0 && (-100.0..=100.0).contains(&g),
            "a number from -100 to 100, not 0",
        )
    }
}

/// A frame count from `lo` to `hi` (1 to 30 or 0 to 300).
fn check_frames(name: &'static str, n: u32, lo: u32, hi: u32) -> Result<(), Error> {
    if (lo..=hi).contains(&n) {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            expected: if lo == 0 {
                "a whole number from 0 to 300"
            } else {
                "a whole number from 1 to 30"
            },
            value: n.to_string(),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn every_bad_setting_is_named() {
        type Edit = fn(&mut GestureConfig);
        let cases: [(&str, Edit); 11] = [
            ("pinchEnter", |c| c.pinch_enter = 0.0),
            ("pinchLeave", |c| c.pinch_leave = 1.0),
            ("freezeRatio", |c| c.freeze_ratio = 1.15),
            ("freezeSpeed", |c| c.freeze_speed = f32::NAN),
            ("dragStart", |c| c.drag_start = -1.0),
            ("minFrames", |c| c.min_frames = 0),
            ("lostFrames", |c| c.lost_frames = 301),
            ("freezeMaxMs", |c| c.freeze_max_ms = -1.0),
            ("scrollHoldMs", |c| c.scroll_hold_ms = f64::INFINITY),
            ("scrollGain", |c| c.scroll_gain = 0.0),
            ("scrollGain", |c| c.scroll_gain = 101.0),
        ];
        for (name, edit) in cases {
            let mut c = GestureConfig::default();
            edit(&mut c);
            let e = c.validate().unwrap_err().to_string();
            assert!(e.starts_with(name), "{name}: {e}");
        }
        let c = GestureConfig {
            scroll_gain: -2.0,
            lost_frames: 0,
            ..GestureConfig::default()
        };
        assert!(c.validate().is_ok());
    }

    #[test]
    fn click_sources() {
        use ClickSource::*;
        assert_eq!(
            [Dwell, Pinch, Both].map(|s| (s.pinch(), s.dwell())),
            [(false, true), (true, false), (true, true)]
        );
    }
}
