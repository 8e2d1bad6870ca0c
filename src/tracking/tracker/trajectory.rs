//! [`Trajectory`]: the estimated trajectory that feeds the motion prior.

use crate::tracking::motion::MAX_ORDER;
use glam::Vec2;

/// The last estimates `x̂_{t−1}, x̂_{t−2}, …`, most recent first, as many as
/// the longest prior uses ([`MAX_ORDER`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Trajectory {
    positions: [Vec2; MAX_ORDER],
    len: usize,
}

impl Trajectory {
    /// A trajectory that has just started at `start`.
    pub(super) fn starting_at(start: Vec2) -> Self {
        Trajectory {
            positions: [start; MAX_ORDER],
            len: 1,
        }
    }

    /// The estimates, most recent first (never empty).
    pub(super) fn as_slice(&self) -> &[Vec2] {
        &self.positions[..self.len]
    }

    /// The most recent estimate.
    pub(super) fn latest(&self) -> Vec2 {
        self.positions[0]
    }

    /// Adds this frame's estimate, forgetting the oldest beyond
    /// [`MAX_ORDER`].
    pub(super) fn push(&mut self, position: Vec2) {
        self.positions.copy_within(0..MAX_ORDER - 1, 1);
        self.positions[0] = position;
        self.len = (self.len + 1).min(MAX_ORDER);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn most_recent_first_and_no_longer_than_the_longest_prior() {
        let mut t = Trajectory::starting_at(Vec2::new(1.0, 1.0));
        assert_eq!(t.as_slice(), &[Vec2::new(1.0, 1.0)]);
        for k in 2..=6 {
            t.push(Vec2::new(k as f32, 1.0));
            assert_eq!(t.latest(), Vec2::new(k as f32, 1.0));
            assert_eq!(t.as_slice().len(), k.min(MAX_ORDER));
        }
        let xs: Vec<f32> = t.as_slice().iter().map(|p| p.x).collect();
        assert_eq!(xs, [6.0, 5.0, 4.0, 3.0]);
        let restarted = Trajectory::starting_at(Vec2::new(9.0, 9.0));
        assert_eq!(restarted.as_slice(), &[Vec2::new(9.0, 9.0)]);
    }
}
