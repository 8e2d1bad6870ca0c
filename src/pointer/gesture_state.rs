//! [`HandTips`], what the gestures take per frame, and [`GestureState`] and
//! [`GesturePhase`], what they report.

use super::PointerState;

/// One frame of both markers, as the two-marker tracker estimates them
/// (camera px): what [`Gestures::update`](crate::pointer::Gestures::update)
/// takes.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct HandTips {
    /// The index marker's centre; `None` while it is lost.
    pub index: Option<(f32, f32)>,
    /// The thumb marker's centre; `None` while it is lost or never found.
    pub thumb: Option<(f32, f32)>,
    /// The index marker's size along the line between the two markers'
    /// centres, camera px (the two-marker tracker's
    /// [`HandEstimate::index_size`](crate::HandEstimate::index_size)).
    pub index_size: f32,
    /// The thumb marker's size along that line, camera px.
    pub thumb_size: f32,
}

impl HandTips {
    /// The distance between the markers' centres over their size along the
    /// line between them (the mean of the sizes that are finite and
    /// positive, at least 1 px): about 1 where the tapes touch, at any
    /// angle; `None` without both centres (or with a non-finite one).
    pub fn ratio(&self) -> Option<f32> {
        let (i, t) = (self.index?, self.thumb?);
        let d = glam::Vec2::new(i.0 - t.0, i.1 - t.1).length();
        let size = self.size();
        let r = d / size;
        r.is_finite().then_some(r)
    }

    /// The size the ratio divides by (see [`Self::ratio`]).
    pub fn size(&self) -> f32 {
        let sizes = [self.index_size, self.thumb_size]
            .map(|s| if s.is_finite() && s > 0.0 { s } else { 0.0 });
        let n = sizes.iter().filter(|&&s| s > 0.0).count().max(1) as f32;
        ((sizes[0] + sizes[1]) / n).max(1.0)
    }
}

/// Where a pinch is in its life.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum GesturePhase {
    /// No pinch.
    Open,
    /// A pinch, not yet a drag or a scroll: the button is not down yet. A
    /// release now is a click.
    Pinched,
    /// A pinch held still for `scroll_hold_ms`: the button is not down yet.
    /// Moved up or down it scrolls, moved any other way it drags, released
    /// it clicks.
    Held,
    /// A pinch that moved: the button is down, the cursor follows.
    Drag,
    /// A pinch held still and then moved up or down: wheel events, the
    /// cursor frozen.
    Scroll,
}

/// What one [`Gestures::update`](crate::pointer::Gestures::update) reports.
///
/// `press` and `release` are the button's edges at the cursor
/// (`pointer.x`, `pointer.y`): both in one update is a click (press, then
/// release, at the same point).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct GestureState {
    /// The pointer's update (its dwell click dropped when dwell does not
    /// click, see [`ClickSource`](crate::pointer::ClickSource)).
    pub pointer: PointerState,
    /// The pinch's phase after this update.
    pub phase: GesturePhase,
    /// Whether the cursor was held still this update (a pinch closing, on,
    /// or opening).
    pub frozen: bool,
    /// The button goes down this update.
    pub press: bool,
    /// The button goes up this update.
    pub release: bool,
    /// Whether the button is down after this update.
    pub button: bool,
    /// Vertical scroll this update, camera px of hand motion (0 unless
    /// scrolling).
    pub scroll_dy: f32,
    /// The wheel's `deltaY` for this update, page px: `scroll_dy` times the
    /// pointer's page px per camera px times `scroll_gain`.
    pub wheel_dy: f32,
    /// The markers' distance over their size, NaN without both.
    pub ratio: f32,
}

impl GestureState {
    /// Whether a pinch is on (any phase but [`GesturePhase::Open`]).
    pub fn pinched(&self) -> bool {
        self.phase != GesturePhase::Open
    }

    /// Whether this update is a click (press and release together).
    pub fn click(&self) -> bool {
        self.press && self.release
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn ratio_is_distance_over_mean_size() {
        let mut t = HandTips {
            index: Some((0.0, 0.0)),
            thumb: Some((30.0, 40.0)),
            index_size: 20.0,
            thumb_size: 30.0,
        };
        assert_eq!(t.ratio(), Some(2.0));
        t.thumb_size = f32::NAN; // one size: that one
        assert_eq!(t.ratio(), Some(2.5));
        t.index_size = 0.0; // none: 1 px
        assert_eq!(t.ratio(), Some(50.0));
        t.thumb = None;
        assert_eq!(t.ratio(), None);
        t.thumb = Some((f32::INFINITY, 0.0));
        assert_eq!(t.ratio(), None);
    }
}
