//! The model user: how a simulated person moves a fingertip (or a mouse)
//! to put a cursor on a target, after the stochastic optimised-submovement
//! model (Meyer, Abrams, Kornblum, Wright and Smith 1988, *Psychological
//! Review* 95(3), 340–370).
//!
//! * A movement is a chain of **submovements**, each a straight
//!   minimum-jerk stroke (Flash and Hogan 1985) aimed at the target's
//!   centre from where the person *sees the cursor*, lasting
//!   `T = a + b · √(d / W)` for a distance `d` to a target of width `W`
//!   (the square-root law the model predicts).
//! * Each submovement's endpoint scatters with a standard deviation
//!   proportional to its mean speed, `σ = k · d / T`, along and across the
//!   movement (the model's motor noise), so that fast, long strokes land
//!   wide and short corrections land close.
//! * After a submovement the person waits a **reaction time**, then looks:
//!   a cursor outside the target gets a corrective submovement, one inside
//!   is held still for a dwell (re-checked every reaction time), or
//!   selected by a switch press at once. The first submovement to the next
//!   target starts as soon as the last is selected (the ring shows the next
//!   target in advance).
//! * The hand is never perfectly still: physiological **tremor**, a
//!   first-order autoregressive jitter of the fingertip.
//!
//! The person knows the pointer's gain and direction (page px per camera
//! px, mirrored or not), as someone who has used it for a while does; they
//! do not know its lag or its noise. The parameters are fixed
//! ([`ModelUser::DEFAULT`]), chosen once so that a switch-clicked cursor
//! with no camera in between gives a mouse-like throughput (4–5 bits/s,
//! the range Soukoreff and MacKenzie 2004 report for a mouse), and never
//! tuned on the camera's results.

use rand::rngs::Xoshiro256PlusPlus;
use rand_distr::{Distribution, StandardNormal};

/// The model user's fixed parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModelUser {
    /// The wait after a submovement (or a selection) before the person
    /// acts on what they see, ms.
    pub reaction_ms: f64,
    /// `a` of a submovement's duration `a + b · √(d / W)`, ms.
    pub submovement_base_ms: f64,
    /// `b` of that duration, ms.
    pub submovement_slope_ms: f64,
    /// `k` of the endpoint scatter `σ = k · d / T`, s: page px of standard
    /// deviation per page px / s of mean speed.
    pub noise_per_speed_s: f64,
    /// Standard deviation of the fingertip's tremor, camera px.
    pub tremor_px: f64,
    /// How much of the tremor carries from one frame to the next (the
    /// coefficient of its first-order autoregression, 0 to 1).
    pub tremor_memory: f64,
}

impl ModelUser {
    /// The parameters every figure uses.
    pub const DEFAULT: ModelUser = ModelUser {
        reaction_ms: 200.0,
        submovement_base_ms: 150.0,
        submovement_slope_ms: 110.0,
        noise_per_speed_s: 0.03,
        tremor_px: 0.3,
        tremor_memory: 0.7,
    };

    /// The duration of a submovement of `distance` to a target of `width`
    /// (page px), ms.
    pub fn submovement_ms(&self, distance: f64, width: f64) -> f64 {
        self.submovement_base_ms + self.submovement_slope_ms * (distance / width).sqrt()
    }

    /// The planned end of a submovement from `cursor` to `target` (page
    /// px) lasting `ms`: the target's centre, scattered by the motor noise.
    pub fn aim(
        &self,
        cursor: (f64, f64),
        target: (f64, f64),
        ms: f64,
        rng: &mut Xoshiro256PlusPlus,
    ) -> (f64, f64) {
        let distance = (target.0 - cursor.0).hypot(target.1 - cursor.1);
        let sigma = self.noise_per_speed_s * distance / (ms / 1000.0);
        let (n1, n2): (f64, f64) = (StandardNormal.sample(rng), StandardNormal.sample(rng));
        (target.0 + sigma * n1, target.1 + sigma * n2)
    }

    /// The next frame's tremor from the last, camera px.
    pub fn tremor(&self, last: (f64, f64), rng: &mut Xoshiro256PlusPlus) -> (f64, f64) {
        let m = self.tremor_memory;
        let s = self.tremor_px * (1.0 - m * m).sqrt();
        let (n1, n2): (f64, f64) = (StandardNormal.sample(rng), StandardNormal.sample(rng));
        (m * last.0 + s * n1, m * last.1 + s * n2)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use rand::SeedableRng;

    #[test]
    fn longer_and_narrower_takes_longer_and_fast_strokes_land_wider() {
        let u = ModelUser::DEFAULT;
        assert!(u.submovement_ms(512.0, 24.0) > u.submovement_ms(512.0, 72.0));
        assert!(u.submovement_ms(512.0, 48.0) > u.submovement_ms(64.0, 48.0));
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(1);
        let spread = |d: f64, rng: &mut Xoshiro256PlusPlus| {
            let ms = u.submovement_ms(d, 48.0);
            let n = 2000;
            let sq: f64 = (0..n)
                .map(|_| {
                    let (x, y) = u.aim((0.0, 0.0), (d, 0.0), ms, rng);
                    (x - d).powi(2) + y * y
                })
                .sum();
            (sq / (2.0 * n as f64)).sqrt()
        };
        let (long, short) = (spread(512.0, &mut rng), spread(32.0, &mut rng));
        let expect = u.noise_per_speed_s * 512.0 / (u.submovement_ms(512.0, 48.0) / 1000.0);
        assert!((long / expect - 1.0).abs() < 0.1, "{long} vs {expect}");
        assert!(short < long / 3.0, "{short} vs {long}");
    }

    #[test]
    fn tremor_has_its_standard_deviation() {
        let u = ModelUser::DEFAULT;
        let mut rng = Xoshiro256PlusPlus::seed_from_u64(2);
        let (mut t, mut sq, n) = ((0.0, 0.0), 0.0, 20_000);
        for _ in 0..n {
            t = u.tremor(t, &mut rng);
            sq += t.0 * t.0;
        }
        let sd = (sq / n as f64).sqrt();
        assert!((sd / u.tremor_px - 1.0).abs() < 0.1, "{sd}");
    }
}
