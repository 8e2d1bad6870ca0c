//! `Pinch`: the pinch state with hysteresis, from the ratio of the markers'
//! distance to their size.

use super::GestureConfig;

/// What one ratio did to the pinch state.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum PinchEdge {
    /// Nothing changed.
    None,
    /// The pinch started: the ratio stayed below `pinch_enter` for
    /// `min_frames` frames.
    Enter,
    /// The pinch ended: the ratio stayed above `pinch_leave` for
    /// `min_frames` frames.
    Leave,
}

/// The pinch state with hysteresis: it changes only after `min_frames`
/// consecutive ratios beyond the threshold of the other state (below
/// `pinch_enter` to start, above `pinch_leave` to end).
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Pinch {
    pinched: bool,
    /// Consecutive ratios beyond the other state's threshold.
    count: u32,
}

impl Pinch {
    /// One frame's ratio (finite, ≥ 0).
    pub(super) fn step(&mut self, cfg: &GestureConfig, ratio: f32) -> PinchEdge {
        let beyond = if self.pinched {
            ratio > cfg.pinch_leave
        } else {
            ratio < cfg.pinch_enter
        };
        self.count = if beyond { self.count + 1 } else { 0 };
        if self.count < cfg.min_frames {
            return PinchEdge::None;
        }
        self.count = 0;
        self.pinched = !self.pinched;
        if self.pinched {
            PinchEdge::Enter
        } else {
            PinchEdge::Leave
        }
    }

    /// Back to no pinch.
    pub(super) fn reset(&mut self) {
        *self = Pinch::default();
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn edges(cfg: &GestureConfig, ratios: &[f32]) -> Vec<PinchEdge> {
        let mut p = Pinch::default();
        ratios.iter().map(|&r| p.step(cfg, r)).collect()
    }

    #[test]
    fn hysteresis_and_minimum_frames() {
        use PinchEdge::{Enter as E, Leave as L, None as N};
        let mut cfg = GestureConfig {
            pinch_enter: 1.0,
            pinch_leave: 2.0,
            ..GestureConfig::default()
        };
        // Between the thresholds nothing changes either way.
        assert_eq!(
            edges(&cfg, &[3.0, 1.5, 0.9, 1.5, 1.9, 2.1, 1.5, 0.5]),
            [N, N, E, N, N, L, N, E]
        );
        cfg.min_frames = 2;
        assert_eq!(
            edges(&cfg, &[0.9, 1.5, 0.9, 0.9, 2.5, 1.0, 2.5, 2.5]),
            [N, N, N, E, N, N, N, L]
        );
    }
}
