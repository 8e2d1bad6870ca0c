//! Centring the estimate on a motion-blur smear (part of the estimate
//! stage, described at [`Tracker::track`](super::Tracker::track)).

use crate::num::clamp;
use crate::tracking::constants::SMEAR_KEEP;
use crate::tracking::length;
use crate::tracking::tracker::Match;
use glam::Vec2;

/// The most steps the walk along a smear takes each way.
const SMEAR_STEPS: i32 = 16;

/// The shift that centres the estimate `at` on the motion-blur smear it
/// lies on, or `None` when it is not on one.
///
/// It is on one when the prior predicts a move (`motion`, px this frame)
/// of more than half a window (`side`, the window's mean side) and the
/// estimate matches, but below `accept_above`: the tip smeared along its
/// motion is about as good a match anywhere along it. The walk goes
/// forwards and backwards along `motion` in quarter-window steps while
/// `rho_at` keeps [`SMEAR_KEEP`] of `at.rho` (at most the predicted move,
/// and [`SMEAR_STEPS`] steps, each way); the shift is to the middle of that
/// stretch, at most half the predicted move: the middle of the exposure,
/// which is where the tip is.
pub(super) fn smear_shift(
    at: Match,
    motion: Vec2,
    side: f32,
    accept_above: f32,
    mut rho_at: impl FnMut(Vec2) -> f32,
) -> Option<Vec2> {
    let speed = length(motion);
    if !(speed > 0.5 * side && at.rho > 0.0 && at.rho < accept_above) {
        return None;
    }
    let u = motion / speed;
    let step = 0.25 * side;
    let reach = (libm::ceilf(speed / step) as i32).min(SMEAR_STEPS);
    let keep = SMEAR_KEEP * at.rho;
    let mut extent = [0i32; 2];
    for (e, sign) in extent.iter_mut().zip([1.0f32, -1.0]) {
        for k in 1..=reach {
            let d = sign * k as f32 * step;
            if rho_at(at.position + d * u) < keep {
                break;
            }
            *e = k;
        }
    }
    let half = 0.5 * speed;
    let shift = clamp(0.5 * (extent[0] - extent[1]) as f32 * step, -half, half);
    (shift != 0.0).then_some(shift * u)
}

#[cfg(test)]
mod tests {
    use super::*;

    const SIDE: f32 = 16.0;

    /// A smear along x from `from` to `to`, ρ = 0.5 on it and 0.1 off it.
    fn smear(from: f32, to: f32) -> impl FnMut(Vec2) -> f32 {
        move |p: Vec2| if p.x >= from && p.x <= to { 0.5 } else { 0.1 }
    }

    fn at(x: f32) -> Match {
        Match {
            position: Vec2::new(x, 30.0),
            rho: 0.5,
        }
    }

    #[test]
    fn the_estimate_moves_to_the_middle_of_the_smear() {
        // Moving right by 24 px; the smear reaches 12 px ahead, 4 behind:
        // three quarter-window steps forwards, one back.
        let shift = smear_shift(
            at(100.0),
            Vec2::new(24.0, 0.0),
            SIDE,
            0.7,
            smear(96.0, 112.0),
        );
        assert_eq!(shift, Some(Vec2::new(4.0, 0.0)));
        // Moving left: the same smear is behind, and the shift is back.
        let shift = smear_shift(
            at(100.0),
            Vec2::new(-24.0, 0.0),
            SIDE,
            0.7,
            smear(96.0, 112.0),
        );
        assert_eq!(shift, Some(Vec2::new(4.0, 0.0)));
    }

    #[test]
    fn the_shift_is_at_most_half_the_predicted_move() {
        // The smear runs 40 px ahead, but the prior predicts 10 px.
        let shift = smear_shift(at(100.0), Vec2::new(0.0, 10.0), SIDE, 0.7, |p: Vec2| {
            if p.y >= 30.0 && p.y <= 70.0 { 0.5 } else { 0.1 }
        });
        assert_eq!(shift, Some(Vec2::new(0.0, 5.0)));
    }

    #[test]
    fn no_shift_off_a_smear() {
        let motion = Vec2::new(24.0, 0.0);
        // Centred already.
        assert_eq!(
            smear_shift(at(100.0), motion, SIDE, 0.7, smear(92.0, 108.0)),
            None
        );
        // Slow: less than half a window this frame.
        assert_eq!(
            smear_shift(
                at(100.0),
                Vec2::new(7.0, 0.0),
                SIDE,
                0.7,
                smear(96.0, 112.0)
            ),
            None
        );
        // A good match is no smear, and ρ = 0 is no match.
        let good = Match {
            rho: 0.8,
            ..at(100.0)
        };
        assert_eq!(
            smear_shift(good, motion, SIDE, 0.7, smear(96.0, 112.0)),
            None
        );
        let none = Match {
            rho: 0.0,
            ..at(100.0)
        };
        assert_eq!(smear_shift(none, motion, SIDE, 0.7, |_| 0.0), None);
    }

    #[test]
    fn the_walk_stops_at_its_step_limit() {
        // 40 steps' worth of predicted motion, a smear without end: the
        // walk takes 16 steps forwards (and finds nothing behind).
        let mut looked = 0;
        let shift = smear_shift(at(0.0), Vec2::new(160.0, 0.0), SIDE, 0.7, |p: Vec2| {
            looked += 1;
            if p.x >= 0.0 { 0.5 } else { 0.1 }
        });
        assert_eq!(looked, SMEAR_STEPS + 1);
        assert_eq!(shift, Some(Vec2::new(0.5 * 16.0 * 4.0, 0.0)));
    }
}
