//! The motion priors of the thesis (eqs. 3.5–3.10) and the least-squares fit
//! of autoregressive coefficients from trajectories ("pre-learning").
//!
//! Every prior predicts the mean of the next position from a short history of
//! positions, most recent first: `history[0] = x_{t−1}`, `history[1] =
//! x_{t−2}`, …. The particle filter adds the Gaussian noise `N(0, σ²)`.
//!
//! * [`Prior::RandomWalk`], the thesis's "general" PF: `x_t = x_{t−1}`
//!   (eqs. 3.5–3.6 with A = 1).
//! * [`Prior::VelocityMean`], first order with velocity (eq. 3.7, 3.9–3.10):
//!   `x_t = x_{t−1} + ẋΔt` with `ẋΔt = x_{t−1} − x_{t−2}`, i.e. the AR
//!   coefficients `[2, −1]`.
//! * [`Prior::AdaptiveAr`], the thesis's method (eq. 3.8): `x_t = Σ Aᵢ
//!   x_{t−i} + ẋΔt`. The velocity mean `ẋΔt = x_{t−1} − x_{t−2}` is itself
//!   linear in the history, so it is folded into the coefficients: a
//!   coefficient set here is `A + [1, −1, 0, …]` of the thesis's notation.
//!   Two sets are kept, one for straight stretches and one for curved ones;
//!   a [`TurningPointDetector`] picks between them from the curvature of the
//!   estimated trajectory, compared frame to frame with its previous value.
//!
//! Positions and displacements are [`Vec2`]s, so that a prediction reads as
//! the thesis writes it: `Σ Aᵢ x_{t−i}` is a sum of coefficients times
//! positions.
//!
//! docs/method.md ("Which reading of (3.8)") says which reading of the
//! thesis's coefficients was kept, and why.

use crate::error::Error;
use crate::tracking::length;
use glam::Vec2;

/// Longest history a prior may use.
pub const MAX_ORDER: usize = 4;

/// The coefficients `A₁ … Aₙ` of `x_t = Σ Aᵢ x_{t−i}`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ArCoefficients {
    a: [f32; MAX_ORDER],
    order: usize,
}

impl ArCoefficients {
    /// From `A₁ … Aₙ`, `1 ≤ n ≤ MAX_ORDER`, all finite.
    ///
    /// ```
    /// use finger_mouse::tracking::motion::ArCoefficients;
    /// use glam::vec2;
    /// let cv = ArCoefficients::new(&[2.0, -1.0]).unwrap(); // constant velocity
    /// assert_eq!(cv.predict(&[vec2(3.0, 1.0), vec2(1.0, 1.0)]), vec2(5.0, 1.0));
    /// ```
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] when `a` is empty, longer than
    /// [`MAX_ORDER`], or holds a number that is not finite.
    pub fn new(a: &[f32]) -> Result<Self, Error> {
        if a.is_empty() || a.len() > MAX_ORDER || a.iter().any(|v| !v.is_finite()) {
            return Err(Error::InvalidParameter {
                name: "coefficients",
                expected: "1 to 4 finite numbers",
                value: format!(
                    "[{}]",
                    a.iter()
                        .map(|&v| crate::error::f32_text(v))
                        .collect::<Vec<_>>()
                        .join(", ")
                ),
            });
        }
        let mut c = [0.0; MAX_ORDER];
        c[..a.len()].copy_from_slice(a);
        Ok(ArCoefficients {
            a: c,
            order: a.len(),
        })
    }

    /// From constant coefficients that are known to be valid (`1 ≤ N ≤
    /// MAX_ORDER`, checked at compile time; finite by inspection), without
    /// an error path (so no message formatting for it in the binary).
    const fn constant<const N: usize>(a: [f32; N]) -> Self {
        const { assert!(N >= 1 && N <= MAX_ORDER) };
        let mut c = [0.0; MAX_ORDER];
        let mut i = 0;
        while i < N {
            c[i] = a[i];
            i += 1;
        }
        ArCoefficients { a: c, order: N }
    }

    /// `A₁ … Aₙ`.
    pub fn coefficients(&self) -> &[f32] {
        &self.a[..self.order]
    }

    /// How many past positions the prediction uses.
    pub fn order(&self) -> usize {
        self.order
    }

    /// `Σ Aᵢ x_{t−i}`. Where the history is shorter than the order, the oldest
    /// position given stands in for the missing ones (a track that has just
    /// started is taken to have been at rest). An empty history predicts the
    /// origin.
    #[inline]
    pub fn predict(&self, history: &[Vec2]) -> Vec2 {
        let Some(&oldest) = history.last() else {
            return Vec2::ZERO;
        };
        let mut x_t = Vec2::ZERO;
        for (i, &a_i) in self.coefficients().iter().enumerate() {
            let x_t_minus_i = history.get(i).copied().unwrap_or(oldest);
            x_t += a_i * x_t_minus_i;
        }
        x_t
    }
}

/// Fits `x_t = Σ Aᵢ x_{t−i}` of the given order to trajectories by least
/// squares, pooling x and y.
///
/// The fit is made translation invariant, as a motion prior on image
/// coordinates must be (`Σ Aᵢ = 1`): it regresses each displacement
/// `d_t = x_t − x_{t−1}` on the `order − 1` displacements before it and turns
/// the result back into `A`. Order 1 is the random walk `A = [1]`.
///
/// ```
/// use finger_mouse::tracking::motion::fit_ar;
/// // A path with constant acceleration is fitted exactly by [3, -3, 1].
/// let path: Vec<(f32, f32)> = (0..30).map(|t| (0.1 * (t * t) as f32, t as f32)).collect();
/// let a = fit_ar(&[path], 3).unwrap();
/// let c = a.coefficients();
/// assert!((c[0] - 3.0).abs() < 1e-2 && (c[1] + 3.0).abs() < 1e-2 && (c[2] - 1.0).abs() < 1e-2);
/// ```
///
/// # Errors
///
/// [`Error::InvalidParameter`] when `order` is not 1 to [`MAX_ORDER`], or
/// when the trajectories hold too few moving samples for the fit (its
/// normal equations are singular).
pub fn fit_ar(trajectories: &[Vec<(f32, f32)>], order: usize) -> Result<ArCoefficients, Error> {
    if order == 0 || order > MAX_ORDER {
        return Err(Error::InvalidParameter {
            name: "order",
            expected: "a whole number from 1 to 4",
            value: order.to_string(),
        });
    }
    if order == 1 {
        return ArCoefficients::new(&[1.0]);
    }
    let m = order - 1;
    // Normal equations (DᵀD) b = Dᵀd in f64.
    let mut ata = [[0.0f64; MAX_ORDER]; MAX_ORDER];
    let mut atb = [0.0f64; MAX_ORDER];
    let mut rows = 0usize;
    for traj in trajectories {
        if traj.len() < order + 1 {
            continue;
        }
        let d: Vec<[f64; 2]> = traj
            .windows(2)
            .map(|w| [(w[1].0 - w[0].0) as f64, (w[1].1 - w[0].1) as f64])
            .collect();
        for t in m..d.len() {
            for (axis, &y) in d[t].iter().enumerate() {
                if !y.is_finite() {
                    continue;
                }
                for i in 0..m {
                    let xi = d[t - 1 - i][axis];
                    atb[i] += xi * y;
                    for j in 0..m {
                        ata[i][j] += xi * d[t - 1 - j][axis];
                    }
                }
                rows += 1;
            }
        }
    }
    let b = solve(&mut ata, &mut atb, m)
        .filter(|_| rows >= 2 * m)
        .ok_or_else(|| Error::InvalidParameter {
            name: "trajectories",
            expected: "enough moving samples to fit the coefficients (the fit was singular)",
            value: format!("{rows} samples"),
        })?;
    // d_t = Σ b_j d_{t−j}  ⇒  A₁ = 1 + b₁, A_j = b_j − b_{j−1}, A_n = −b_{n−1}.
    let mut a = [0.0f32; MAX_ORDER];
    a[0] = 1.0 + b[0] as f32;
    for j in 1..m {
        a[j] = (b[j] - b[j - 1]) as f32;
    }
    a[m] = -b[m - 1] as f32;
    ArCoefficients::new(&a[..order])
}

/// Gaussian elimination with partial pivoting on the leading `n × n` block.
fn solve(
    a: &mut [[f64; MAX_ORDER]; MAX_ORDER],
    b: &mut [f64; MAX_ORDER],
    n: usize,
) -> Option<[f64; MAX_ORDER]> {
    let scale = (0..n).map(|i| a[i][i].abs()).fold(0.0, f64::max);
    if scale.is_nan() || scale <= 0.0 {
        return None;
    }
    for col in 0..n {
        let piv = (col..n).max_by(|&i, &j| a[i][col].abs().total_cmp(&a[j][col].abs()))?;
        if a[piv][col].abs() <= 1e-12 * scale {
            return None;
        }
        a.swap(col, piv);
        b.swap(col, piv);
        for r in col + 1..n {
            let f = a[r][col] / a[col][col];
            let pivot_row = a[col];
            for (c, v) in a[r].iter_mut().enumerate().take(n).skip(col) {
                *v -= f * pivot_row[c];
            }
            b[r] -= f * b[col];
        }
    }
    let mut x = [0.0; MAX_ORDER];
    for r in (0..n).rev() {
        let s: f64 = (r + 1..n).map(|c| a[r][c] * x[c]).sum();
        x[r] = (b[r] - s) / a[r][r];
    }
    x[..n].iter().all(|v| v.is_finite()).then_some(x)
}

/// Which coefficient set the adaptive prior is using.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Segment {
    /// A straight stretch of the trajectory.
    Linear,
    /// A curved stretch.
    Curved,
}

/// Finds turning points from the curvature of a trajectory.
///
/// Each frame it computes the discrete curvature of the last three positions,
/// `κ = θ / |v|` (turning angle over step length, 1/px), smooths it, and
/// compares it with its previous value: the stretch becomes curved when |κ|
/// rises above `curved_above`, straight again when it falls below
/// `straight_below`, and a change of the sign of the curvature (the direction
/// of turning reverses) is a turning point that starts a straight stretch.
/// Below `min_speed` px/frame the direction of motion is noise, and the
/// stretch counts as straight.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TurningPointDetector {
    /// |κ| (1/px) above which a stretch is curved.
    pub curved_above: f32,
    /// |κ| (1/px) below which a curved stretch becomes straight.
    pub straight_below: f32,
    /// Speed (px/frame) below which the stretch counts as straight.
    pub min_speed: f32,
    /// Weight of the newest curvature in the running mean (0–1].
    pub smoothing: f32,
    kappa: f32,
    segment: Segment,
}

impl TurningPointDetector {
    /// A detector with the given thresholds.
    pub fn new(curved_above: f32, straight_below: f32, min_speed: f32, smoothing: f32) -> Self {
        TurningPointDetector {
            curved_above,
            straight_below,
            min_speed,
            smoothing,
            kappa: 0.0,
            segment: Segment::Linear,
        }
    }

    /// Forgets the past (a new track).
    pub fn reset(&mut self) {
        self.kappa = 0.0;
        self.segment = Segment::Linear;
    }

    /// The smoothed curvature (1/px), signed: positive turns one way.
    pub fn curvature(&self) -> f32 {
        self.kappa
    }

    /// The current segment.
    pub fn segment(&self) -> Segment {
        self.segment
    }

    /// Takes the newest history (most recent first) and returns the segment.
    pub fn update(&mut self, history: &[Vec2]) -> Segment {
        let &[x1, x2, x3, ..] = history else {
            return self.segment;
        };
        // The last two steps, newest first.
        let v1 = x1 - x2;
        let v2 = x2 - x3;
        let speed = 0.5 * (length(v1) + length(v2));
        if speed.is_nan() || speed < self.min_speed || !speed.is_finite() {
            self.kappa = 0.0;
            self.segment = Segment::Linear;
            return self.segment;
        }
        // The turning angle θ from v2 to v1.
        let k = libm::atan2f(v2.perp_dot(v1), v2.dot(v1)) / speed;
        let previous = self.kappa;
        self.kappa = previous + self.smoothing.clamp(0.0, 1.0) * (k - previous);
        let reversed = previous * self.kappa < 0.0 && previous.abs() > self.straight_below;
        self.segment = if reversed {
            Segment::Linear
        } else if self.kappa.abs() > self.curved_above {
            Segment::Curved
        } else if self.kappa.abs() < self.straight_below {
            Segment::Linear
        } else {
            self.segment
        };
        self.segment
    }
}

impl Default for TurningPointDetector {
    fn default() -> Self {
        TurningPointDetector::new(1.0 / 150.0, 1.0 / 300.0, 2.0, 0.5)
    }
}

/// Straight-stretch coefficients of [`AdaptiveAr::pre_learned`].
pub const PRE_LEARNED_LINEAR: [f32; 3] = [2.774_147_5, -2.603_029, 0.828_881_56];
/// Curved-stretch coefficients of [`AdaptiveAr::pre_learned`].
pub const PRE_LEARNED_CURVED: [f32; 3] = [2.463_431, -2.141_682_6, 0.678_251_74];

/// The thesis's adaptive high-order autoregressive prior (eq. 3.8): one
/// coefficient set for straight stretches, one for curved stretches, switched
/// at turning points.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AdaptiveAr {
    /// Coefficients on straight stretches (velocity mean folded in).
    pub linear: ArCoefficients,
    /// Coefficients on curved stretches (velocity mean folded in).
    pub curved: ArCoefficients,
    /// The turning-point detector.
    pub detector: TurningPointDetector,
}

impl AdaptiveAr {
    /// The thesis's text as written, with the coefficients' indices swapped
    /// (`A₁ = 2, A₂ = −1` on curves, since `A₁ = −1, A₂ = 2` predicts
    /// `x_{t−2}` plus a velocity) and the velocity mean added on top of both:
    /// straight `[1] + v = [2, −1]`, curved `[2, −1] + v = [3, −2]`.
    pub fn thesis_literal() -> Self {
        AdaptiveAr {
            linear: ArCoefficients::constant([2.0, -1.0]),
            curved: ArCoefficients::constant([3.0, -2.0]),
            detector: TurningPointDetector::default(),
        }
    }

    /// The reading in which a "parabolic" stretch is extrapolated as a
    /// parabola: constant velocity on straight stretches `[2, −1]`, constant
    /// acceleration on curved ones `[3, −3, 1]`.
    pub fn parabolic() -> Self {
        AdaptiveAr {
            linear: ArCoefficients::constant([2.0, -1.0]),
            curved: ArCoefficients::constant([3.0, -3.0, 1.0]),
            detector: TurningPointDetector::default(),
        }
    }

    /// The coefficient sets pre-learned by [`AdaptiveAr::learned`] at order 3
    /// from the synthetic world's training strokes (`finger_mouse_scenes::
    /// training_strokes(7, 200)`, minimum-jerk strokes), stored so that a
    /// tracker does not refit them: the default
    /// prior, since it measured best (docs/method.md, "Which reading of
    /// (3.8)").
    /// A test (`tests/scenes.rs`) refits them and checks these numbers.
    pub fn pre_learned() -> Self {
        AdaptiveAr {
            linear: ArCoefficients::constant(PRE_LEARNED_LINEAR),
            curved: ArCoefficients::constant(PRE_LEARNED_CURVED),
            detector: TurningPointDetector::default(),
        }
    }

    /// Pre-learned from trajectories: each sample is assigned to a segment by
    /// running the detector along its trajectory, then each set is fitted
    /// with [`fit_ar`] at the given order.
    ///
    /// # Errors
    ///
    /// [`fit_ar`]'s, for either segment: a bad `order`, or too few moving
    /// samples on straight or on curved stretches.
    pub fn learned(trajectories: &[Vec<(f32, f32)>], order: usize) -> Result<Self, Error> {
        let detector = TurningPointDetector::default();
        let mut straight: Vec<Vec<(f32, f32)>> = Vec::new();
        let mut curved: Vec<Vec<(f32, f32)>> = Vec::new();
        for traj in trajectories {
            let mut det = detector;
            let mut run: Vec<(f32, f32)> = Vec::new();
            let mut run_segment = Segment::Linear;
            let mut hist: Vec<Vec2> = Vec::with_capacity(MAX_ORDER);
            for &(x, y) in traj {
                // The segment the detector reports *before* seeing this
                // sample is the one the prior would have used to predict it.
                let seg = det.segment();
                if seg != run_segment && !run.is_empty() {
                    let keep = run[run.len().saturating_sub(order)..].to_vec();
                    match run_segment {
                        Segment::Linear => straight.push(std::mem::take(&mut run)),
                        Segment::Curved => curved.push(std::mem::take(&mut run)),
                    }
                    run = keep;
                    run_segment = seg;
                }
                run.push((x, y));
                hist.insert(0, Vec2::new(x, y));
                hist.truncate(MAX_ORDER);
                det.update(&hist);
            }
            match run_segment {
                Segment::Linear => straight.push(run),
                Segment::Curved => curved.push(run),
            }
        }
        Ok(AdaptiveAr {
            linear: fit_ar(&straight, order)?,
            curved: fit_ar(&curved, order)?,
            detector,
        })
    }

    /// The coefficient set for a segment.
    pub fn coefficients(&self, segment: Segment) -> &ArCoefficients {
        match segment {
            Segment::Linear => &self.linear,
            Segment::Curved => &self.curved,
        }
    }
}

/// The motion prior of a particle filter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Prior {
    /// The thesis's "general" PF: `x_t = x_{t−1} + N(0, σ²)`.
    RandomWalk,
    /// First order with velocity: `x_t = x_{t−1} + N(x_{t−1} − x_{t−2}, σ²)`.
    VelocityMean,
    /// The thesis's adaptive high-order AR prior with velocity.
    AdaptiveAr(AdaptiveAr),
}

impl Prior {
    /// Positions of history the prior needs.
    pub fn order(&self) -> usize {
        match self {
            Prior::RandomWalk => 1,
            Prior::VelocityMean => 2,
            Prior::AdaptiveAr(a) => a.linear.order().max(a.curved.order()),
        }
    }
}

/// A prior with its running state (the turning-point detector's).
#[derive(Debug, Clone)]
pub struct MotionModel {
    prior: Prior,
    velocity: ArCoefficients,
    detector: TurningPointDetector,
}

impl MotionModel {
    /// A model for `prior`.
    pub fn new(prior: Prior) -> Self {
        let detector = match prior {
            Prior::AdaptiveAr(a) => a.detector,
            _ => TurningPointDetector::default(),
        };
        MotionModel {
            prior,
            velocity: ArCoefficients::constant([2.0, -1.0]),
            detector,
        }
    }

    /// The prior.
    pub fn prior(&self) -> &Prior {
        &self.prior
    }

    /// Forgets the past.
    pub fn reset(&mut self) {
        self.detector.reset();
    }

    /// Feeds the newest estimated trajectory (most recent first) to the
    /// turning-point detector; call once a frame before predicting.
    pub fn observe(&mut self, estimates: &[Vec2]) -> Segment {
        match self.prior {
            Prior::AdaptiveAr(_) => self.detector.update(estimates),
            _ => Segment::Linear,
        }
    }

    /// The segment in force.
    pub fn segment(&self) -> Segment {
        self.detector.segment()
    }

    /// The predicted mean position from a history (most recent first).
    #[inline]
    pub fn predict(&self, history: &[Vec2]) -> Vec2 {
        match &self.prior {
            Prior::RandomWalk => history.first().copied().unwrap_or(Vec2::ZERO),
            Prior::VelocityMean => self.velocity.predict(history),
            Prior::AdaptiveAr(a) => a.coefficients(self.detector.segment()).predict(history),
        }
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use glam::vec2;

    #[test]
    fn each_prior_has_its_mean_motion() {
        let h = [vec2(10.0, 5.0), vec2(7.0, 5.0), vec2(5.0, 5.0)];
        assert_eq!(
            MotionModel::new(Prior::RandomWalk).predict(&h),
            vec2(10.0, 5.0)
        );
        assert_eq!(
            MotionModel::new(Prior::VelocityMean).predict(&h),
            vec2(13.0, 5.0)
        );
        let mut m = MotionModel::new(Prior::AdaptiveAr(AdaptiveAr::parabolic()));
        assert_eq!(m.segment(), Segment::Linear);
        assert_eq!(m.predict(&h), vec2(13.0, 5.0));
        // On a tight circle the detector switches to the curved set.
        let r = 30.0f32;
        let pts: Vec<Vec2> = (0..10)
            .map(|i| {
                let a = i as f32 * 0.2;
                r * vec2(a.cos(), a.sin())
            })
            .collect();
        let mut hist: Vec<Vec2> = Vec::new();
        for p in &pts {
            hist.insert(0, *p);
            hist.truncate(4);
            m.observe(&hist);
        }
        assert_eq!(m.segment(), Segment::Curved);
        let pred = m.predict(&hist);
        let a = 10.0f32 * 0.2;
        let truth = r * vec2(a.cos(), a.sin());
        let cv = ArCoefficients::new(&[2.0, -1.0]).unwrap().predict(&hist);
        let err = |p: Vec2| (p - truth).length();
        assert!(err(pred) < err(cv), "{} vs {}", err(pred), err(cv));
    }

    #[test]
    fn short_history_is_taken_as_rest() {
        let c = ArCoefficients::new(&[3.0, -3.0, 1.0]).unwrap();
        assert_eq!(c.predict(&[vec2(4.0, 2.0)]), vec2(4.0, 2.0));
        assert_eq!(c.predict(&[]), Vec2::ZERO);
    }

    #[test]
    fn fit_recovers_known_coefficients() {
        // Generate from a known translation-invariant AR(3) with noise.
        let truth = [2.2f32, -1.5, 0.3];
        let mut state = 12345u64;
        let mut noise = move || {
            state = state
                .wrapping_mul(6364136223846793005)
                .wrapping_add(1442695040888963407);
            ((state >> 40) as f32 / (1u64 << 24) as f32 - 0.5) * 0.2
        };
        let mut trajs = Vec::new();
        for k in 0..20 {
            let mut p: Vec<(f32, f32)> = vec![(0.0, 0.0), (1.0 + k as f32 * 0.1, 0.5), (2.0, 1.2)];
            for t in 3..200 {
                let f = |i: usize, ax: usize| {
                    let q = p[t - i];
                    if ax == 0 { q.0 } else { q.1 }
                };
                let x = truth[0] * f(1, 0) + truth[1] * f(2, 0) + truth[2] * f(3, 0) + noise();
                let y = truth[0] * f(1, 1) + truth[1] * f(2, 1) + truth[2] * f(3, 1) + noise();
                p.push((x, y));
            }
            trajs.push(p);
        }
        let a = fit_ar(&trajs, 3).unwrap();
        for (got, want) in a.coefficients().iter().zip(truth) {
            assert!((got - want).abs() < 0.02, "{:?}", a.coefficients());
        }
    }

    #[test]
    fn fit_rejects_bad_input() {
        assert!(fit_ar(&[], 2).is_err());
        assert!(fit_ar(&[vec![(1.0, 1.0); 50]], 3).is_err()); // no motion: singular
        assert!(fit_ar(&[vec![(0.0, 0.0)]], 9).is_err());
        assert!(ArCoefficients::new(&[f32::NAN]).is_err());
        assert!(ArCoefficients::new(&[]).is_err());
    }

    #[test]
    fn reversal_is_a_turning_point() {
        let mut d = TurningPointDetector::default();
        let mut hist: Vec<Vec2> = Vec::new();
        let mut feed = |d: &mut TurningPointDetector, a: f32, r: f32| {
            hist.insert(0, r * vec2(a.cos(), a.sin()));
            hist.truncate(4);
            d.update(&hist)
        };
        let mut a = 0.0f32;
        for _ in 0..10 {
            a += 0.15;
            feed(&mut d, a, 40.0);
        }
        assert_eq!(d.segment(), Segment::Curved);
        assert!(d.curvature() > 0.0);
        // Now turn the other way: an S-bend.
        let mut saw_linear = false;
        let c = 80.0 * vec2(a.cos(), a.sin());
        for i in 1..10 {
            let b = a + std::f32::consts::PI - 0.15 * i as f32;
            hist.insert(0, c + 40.0 * vec2(b.cos(), b.sin()));
            hist.truncate(4);
            if d.update(&hist) == Segment::Linear {
                saw_linear = true;
            }
        }
        assert!(saw_linear);
        assert!(d.curvature() < 0.0);
        assert_eq!(d.segment(), Segment::Curved);
    }
}
