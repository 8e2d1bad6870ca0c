//! [`Estimate`]: the tracker's answer for one frame.

use glam::Vec2;

/// The tracker's answer for one frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Estimate {
    /// Column of the fingertip window's centre (px).
    pub x: f32,
    /// Row of the fingertip window's centre (px).
    pub y: f32,
    /// Horizontal velocity, px per frame.
    pub vx: f32,
    /// Vertical velocity, px per frame.
    pub vy: f32,
    /// Bhattacharyya coefficient ρ between the reference and the window at
    /// the estimate (0–1).
    pub confidence: f32,
    /// Effective sample size of the particle filter (mean shift: 1).
    pub n_eff: f32,
    /// The tip is not seen: for `lost_after` frames the estimate's
    /// `confidence` stayed below `lost_below` (or, after a miss, matched
    /// with no skin around the window). `x, y` then hold the last good
    /// position.
    pub lost: bool,
    /// This frame's position came from a re-acquisition search.
    pub reacquired: bool,
}

impl Estimate {
    /// The window centre `(x, y)`.
    #[inline]
    pub fn position(&self) -> Vec2 {
        Vec2::new(self.x, self.y)
    }

    /// The velocity `(vx, vy)`, px per frame.
    #[inline]
    pub fn velocity(&self) -> Vec2 {
        Vec2::new(self.vx, self.vy)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn position_and_velocity_are_the_fields() {
        let e = Estimate {
            x: 1.0,
            y: 2.0,
            vx: -3.0,
            vy: 4.0,
            confidence: 0.9,
            n_eff: 50.0,
            lost: false,
            reacquired: false,
        };
        assert_eq!(e.position(), Vec2::new(1.0, 2.0));
        assert_eq!(e.velocity(), Vec2::new(-3.0, 4.0));
    }
}
