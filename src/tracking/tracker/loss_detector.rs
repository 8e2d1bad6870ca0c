//! [`LossDetector`]: judging each frame's match, and when the tip is lost.

use crate::tracking::tracker::{Match, TrackerConfig};
use glam::Vec2;

/// What loss detection made of a frame's estimate.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Verdict {
    /// The estimate matches the reference: the tip is seen there.
    Hit,
    /// It does not (or, coming out of a miss, no skin touches it).
    Miss,
    /// A confident match with no skin around it while the tip is lost: a
    /// look-alike (a red object on the desk) has captured the particles.
    LookAlike,
}

/// Counts the frames whose estimate does not match the reference, and
/// remembers where the last one that did was.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct LossDetector {
    /// ρ at the estimate below which a frame is a miss, for a tip at rest.
    lost_below: f32,
    /// Misses in a row after which the tip is lost.
    lost_after: u32,
    /// ρ above which a match without skin, while lost, is a look-alike.
    accept_above: f32,
    /// Whether a match coming out of a miss needs skin around it.
    skin_rule: bool,
    misses: u32,
    last_good: Vec2,
}

impl LossDetector {
    /// A detector with `config`'s thresholds for a tip seen at `start`.
    /// The skin rule holds for a particle filter with re-acquisition and
    /// `require_skin` on: while the tip is away the particles wander, and
    /// a red object on the desk would otherwise capture them for good.
    pub(super) fn new(config: &TrackerConfig, start: Vec2) -> Self {
        LossDetector {
            lost_below: config.lost_below,
            lost_after: config.lost_after,
            accept_above: config.accept_above,
            skin_rule: config.redetect && config.require_skin && config.method.is_particle_filter(),
            misses: 0,
            last_good: start,
        }
    }

    /// Judges this frame's estimate `at`, for a tip moving at `speed` px per
    /// frame seen through a window of mean side `side`; `touches_skin` says
    /// whether skin touches the window at `at`, or at the frame's border
    /// the tape is cut by it, its finger beyond (the tracker's
    /// [`ColorModel::skin_or_border`]), asked only when it matters.
    ///
    /// [`ColorModel::skin_or_border`]: super::color_model::ColorModel::skin_or_border
    ///
    /// A hit needs `ρ ≥ lost_below · side / (side + speed)`: motion blur
    /// smears a moving tip over its size plus its speed, which dilutes its
    /// colours. Coming out of a miss, with the skin rule, it also needs
    /// skin around the window. A window that is a `look_alike` (the
    /// tracker's memory of where the tape's colours stay while it is
    /// elsewhere, `look_alikes.rs`) is never a hit, however well it
    /// matches: a miss, and the verdict [`Verdict::LookAlike`].
    pub(super) fn judge(
        &mut self,
        at: Match,
        speed: f32,
        side: f32,
        look_alike: bool,
        touches_skin: impl FnOnce() -> bool,
    ) -> Verdict {
        if look_alike {
            // Where the tape's colours stayed while the tape was elsewhere.
            self.misses = self.misses.saturating_add(1);
            return Verdict::LookAlike;
        }
        let blur = side / (side + speed);
        let hit = at.rho >= self.lost_below * blur
            && (self.misses == 0 || !self.skin_rule || touches_skin());
        if hit {
            return self.found(at.position);
        }
        self.misses = self.misses.saturating_add(1);
        // A confident match without skin, while lost, is a look-alike (a
        // blurred fingertip matches less well, and keeps its skin).
        if self.skin_rule && at.rho >= self.accept_above && self.misses > self.lost_after {
            Verdict::LookAlike
        } else {
            Verdict::Miss
        }
    }

    /// A hit found by re-acquisition, whose match the search has judged
    /// already: the misses end, and `position` is the last good one.
    pub(super) fn found(&mut self, position: Vec2) -> Verdict {
        self.misses = 0;
        self.last_good = position;
        Verdict::Hit
    }

    /// Whether the tip is lost: `lost_after` misses in a row.
    pub(super) fn is_lost(&self) -> bool {
        self.misses >= self.lost_after
    }

    /// The estimate of the last frame that was a hit.
    pub(super) fn last_good(&self) -> Vec2 {
        self.last_good
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::tracker::Method;

    const SIDE: f32 = 14.0;

    fn seen(x: f32, rho: f32) -> Match {
        Match {
            position: Vec2::new(x, 5.0),
            rho,
        }
    }

    fn detector() -> LossDetector {
        LossDetector::new(&TrackerConfig::default(), Vec2::ZERO)
    }

    #[test]
    fn a_match_is_a_hit_and_is_remembered() {
        let mut d = detector();
        let no_skin = || panic!("skin is not asked about without a miss");
        assert_eq!(
            d.judge(seen(3.0, 0.8), 0.0, SIDE, false, no_skin),
            Verdict::Hit
        );
        assert_eq!(d.last_good(), Vec2::new(3.0, 5.0));
        assert_eq!(
            d.judge(seen(4.0, 0.3), 0.0, SIDE, false, || true),
            Verdict::Miss
        );
        assert_eq!(d.last_good(), Vec2::new(3.0, 5.0));
        assert!(!d.is_lost());
    }

    #[test]
    fn a_moving_tip_may_match_less() {
        // lost_below 0.5; at 14 px/frame through a 14 px window, half that.
        let mut d = detector();
        assert_eq!(
            d.judge(seen(0.0, 0.3), 0.0, SIDE, false, || true),
            Verdict::Miss
        );
        let mut d = detector();
        assert_eq!(
            d.judge(seen(0.0, 0.3), 14.0, SIDE, false, || true),
            Verdict::Hit
        );
    }

    #[test]
    fn lost_after_so_many_misses_in_a_row() {
        let mut d = detector();
        for k in 1..=3 {
            assert_eq!(
                d.judge(seen(0.0, 0.1), 0.0, SIDE, false, || true),
                Verdict::Miss
            );
            assert_eq!(d.is_lost(), k >= 3, "after {k} misses");
        }
        // Coming back needs skin around the window.
        assert_eq!(
            d.judge(seen(0.0, 0.9), 0.0, SIDE, false, || false),
            Verdict::LookAlike
        );
        assert!(d.is_lost());
        assert_eq!(
            d.judge(seen(0.0, 0.9), 0.0, SIDE, false, || true),
            Verdict::Hit
        );
        assert!(!d.is_lost());
    }

    #[test]
    fn a_match_on_a_look_alike_is_never_a_hit() {
        let mut d = detector();
        for k in 1..=3 {
            let v = d.judge(seen(9.0, 0.99), 0.0, SIDE, true, || true);
            assert_eq!(v, Verdict::LookAlike);
            assert_eq!(d.is_lost(), k >= 3);
        }
        assert_eq!(d.last_good(), Vec2::ZERO, "not remembered");
    }

    #[test]
    fn a_look_alike_needs_a_confident_match_while_lost() {
        let mut d = detector();
        d.judge(seen(0.0, 0.1), 0.0, SIDE, false, || true);
        // One miss, not yet lost: a skinless match is only a miss.
        assert_eq!(
            d.judge(seen(9.0, 0.9), 0.0, SIDE, false, || false),
            Verdict::Miss
        );
        d.judge(seen(0.0, 0.1), 0.0, SIDE, false, || true);
        // Lost (three misses) and one more: now it is a look-alike, but
        // only if it matches at least accept_above (0.7).
        assert_eq!(
            d.judge(seen(9.0, 0.6), 0.0, SIDE, false, || false),
            Verdict::Miss
        );
        assert_eq!(
            d.judge(seen(9.0, 0.7), 0.0, SIDE, false, || false),
            Verdict::LookAlike
        );
    }

    #[test]
    fn without_the_skin_rule_a_match_is_a_match() {
        for config in [
            TrackerConfig {
                require_skin: false,
                ..TrackerConfig::default()
            },
            TrackerConfig {
                redetect: false,
                ..TrackerConfig::default()
            },
            TrackerConfig::with_method(Method::MeanShift, 1),
        ] {
            let mut d = LossDetector::new(&config, Vec2::ZERO);
            for _ in 0..5 {
                d.judge(seen(0.0, 0.1), 0.0, SIDE, false, || true);
            }
            assert_eq!(
                d.judge(seen(2.0, 0.9), 0.0, SIDE, false, || false),
                Verdict::Hit
            );
            assert_eq!(d.last_good(), Vec2::new(2.0, 5.0));
        }
    }

    #[test]
    fn a_find_of_the_search_is_a_hit_even_while_lost() {
        let mut d = detector();
        for _ in 0..5 {
            d.judge(seen(0.0, 0.05), 0.0, SIDE, false, || true);
        }
        assert!(d.is_lost());
        assert_eq!(d.found(Vec2::new(7.0, 8.0)), Verdict::Hit);
        assert!(!d.is_lost());
        assert_eq!(d.last_good(), Vec2::new(7.0, 8.0));
    }
}
