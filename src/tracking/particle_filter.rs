//! The sequential importance resampling (SIR) particle filter of the thesis
//! (ch. 2.2.3): predict with the prior, weigh by the likelihood, estimate by
//! the weighted mean (eq. 3.14), resample when the effective sample size
//! `N_eff = 1 / Σ wᵢ²` (eq. 2.26) falls below a fraction of N.
//!
//! The importance density is the prior, so a particle's weight is its old
//! weight times its likelihood (eq. 2.25). Weights are combined in the log
//! domain and normalised after subtracting the largest, so that λ = 20 and
//! ρ near 0 (likelihoods near e⁻²⁰) never underflow to a division by zero.
//! All buffers are sized at construction: nothing is allocated per frame.
//!
//! A particle's state is its window centre, a [`Vec2`]: the prediction
//! reads `xᵢ,t = xᵢ,t−1 + ẋΔt + σ·n` with `n` a standard normal pair.

use crate::error::{Error, check_range, check_unit};
use crate::tracking::motion::{MAX_ORDER, MotionModel};
use glam::Vec2;
use rand::rngs::Xoshiro256PlusPlus;
use rand::{RngExt, SeedableRng};
use rand_distr::{Distribution, StandardNormal};

/// Most particles a filter may have.
pub const MAX_PARTICLES: usize = 100_000;

/// One hypothesis of the fingertip's position: the centre of its window.
#[derive(Debug, Clone, Copy, PartialEq)]
#[repr(C)]
pub struct Particle {
    /// Column of the window centre (px).
    pub x: f32,
    /// Row of the window centre (px).
    pub y: f32,
    /// Normalised weight (the weights sum to 1).
    pub weight: f32,
}

impl Particle {
    /// The window centre `(x, y)`.
    #[inline]
    pub fn position(&self) -> Vec2 {
        Vec2::new(self.x, self.y)
    }

    #[inline]
    fn set_position(&mut self, position: Vec2) {
        self.x = position.x;
        self.y = position.y;
    }
}

/// Whose past positions feed the prior.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum History {
    /// Every particle is moved by the displacement the prior predicts for
    /// the estimated trajectory (eq. 3.9–3.10 read with the estimates `Ŝ`):
    /// `xᵢ,t = xᵢ,t−1 + (Σ Aⱼ x̂_{t−j} − x̂_{t−1}) + N(0, σ²)`.
    Estimate,
    /// Every particle carries its own past positions, copied when it is
    /// resampled: `xᵢ,t = Σ Aⱼ xᵢ,t−j + N(0, σ²)` (the usual second-order
    /// dynamics of CONDENSATION).
    Particle,
}

/// The filter's parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FilterConfig {
    /// Number of particles N (default 50).
    pub particles: usize,
    /// Standard deviation σ of the prior's Gaussian, px per frame.
    pub sigma: f32,
    /// Resample when `N_eff / N` falls below this (default 0.5).
    pub resample_below: f32,
    /// Whose history feeds the prior.
    pub history: History,
}

impl Default for FilterConfig {
    fn default() -> Self {
        FilterConfig {
            particles: 50,
            sigma: 4.0,
            resample_below: 0.5,
            history: History::Estimate,
        }
    }
}

impl FilterConfig {
    /// Checks every field.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first field out of range:
    /// `particles` (1 to [`MAX_PARTICLES`]), `sigma` (0 to 1000) or
    /// `resampleBelow` (0 to 1).
    pub fn validate(&self) -> Result<(), Error> {
        if self.particles == 0 || self.particles > MAX_PARTICLES {
            return Err(Error::InvalidParameter {
                name: "particles",
                expected: "a whole number from 1 to 100000",
                value: self.particles.to_string(),
            });
        }
        check_range(
            "sigma",
            self.sigma,
            0.0,
            1000.0,
            "a number from 0 to 1000 (px)",
        )?;
        check_unit("resampleBelow", self.resample_below)?;
        Ok(())
    }
}

/// Systematic resampling (Kitagawa 1996): with one uniform `u0 ∈ [0, 1)`,
/// picks the particles at the points `(k + u0) / N` of the cumulative weight.
/// Particle `i` is copied `⌊N wᵢ⌋` or `⌈N wᵢ⌉` times. `weights` must sum to
/// 1 (within rounding) and `out` has one slot per new particle.
pub fn systematic_resample(weights: &[f32], u0: f32, out: &mut [usize]) {
    let n = out.len();
    if weights.is_empty() || n == 0 {
        return;
    }
    let step = 1.0 / n as f64;
    let mut target = u0.clamp(0.0, 0.999_999) as f64 * step;
    let mut cumulative = weights[0] as f64;
    let mut i = 0usize;
    for slot in out.iter_mut() {
        while target >= cumulative && i + 1 < weights.len() {
            i += 1;
            cumulative += weights[i] as f64;
        }
        *slot = i;
        target += step;
    }
}

/// A SIR particle filter over window centres.
#[derive(Debug, Clone)]
pub struct ParticleFilter {
    config: FilterConfig,
    particles: Vec<Particle>,
    log_weights: Vec<f32>,
    histories: Vec<[Vec2; MAX_ORDER]>,
    history_len: usize,
    spare_particles: Vec<Particle>,
    spare_histories: Vec<[Vec2; MAX_ORDER]>,
    indices: Vec<usize>,
    rng: Xoshiro256PlusPlus,
    n_eff: f32,
}

impl ParticleFilter {
    /// A filter whose particles all start at `start` with equal weights.
    ///
    /// # Errors
    ///
    /// [`FilterConfig::validate`]'s.
    pub fn new(config: FilterConfig, seed: u64, start: Vec2) -> Result<Self, Error> {
        config.validate()?;
        let n = config.particles;
        let (x, y) = (start.x, start.y);
        let mut f = ParticleFilter {
            config,
            particles: vec![
                Particle {
                    x,
                    y,
                    weight: 1.0 / n as f32
                };
                n
            ],
            log_weights: vec![0.0; n],
            histories: vec![[start; MAX_ORDER]; n],
            history_len: 1,
            spare_particles: vec![Particle { x, y, weight: 0.0 }; n],
            spare_histories: vec![[start; MAX_ORDER]; n],
            indices: vec![0; n],
            rng: Xoshiro256PlusPlus::seed_from_u64(seed),
            n_eff: n as f32,
        };
        f.reset(start, 0.0);
        Ok(f)
    }

    /// The parameters.
    pub fn config(&self) -> &FilterConfig {
        &self.config
    }

    /// Changes σ (px per frame).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] when `sigma` is not a number from 0 to
    /// 1000; σ is then unchanged.
    pub fn set_sigma(&mut self, sigma: f32) -> Result<(), Error> {
        self.config.sigma = check_range("sigma", sigma, 0.0, 1000.0, "a number from 0 to 1000")?;
        Ok(())
    }

    /// Puts every particle at `centre + N(0, spread²)` with equal weights
    /// and forgets their histories.
    pub fn reset(&mut self, centre: Vec2, spread: f32) {
        let n = self.particles.len();
        for (p, h) in self.particles.iter_mut().zip(self.histories.iter_mut()) {
            let x = centre + spread * standard_normal(&mut self.rng);
            p.set_position(x);
            p.weight = 1.0 / n as f32;
            *h = [x; MAX_ORDER];
        }
        self.history_len = 1;
        self.n_eff = n as f32;
    }

    /// Moves every particle (and its history) by `d`.
    pub fn translate(&mut self, d: Vec2) {
        for (p, h) in self.particles.iter_mut().zip(self.histories.iter_mut()) {
            p.set_position(p.position() + d);
            for x in h.iter_mut() {
                *x += d;
            }
        }
    }

    /// The particles (position and normalised weight).
    pub fn particles(&self) -> &[Particle] {
        &self.particles
    }

    /// Effective sample size `1 / Σ wᵢ²` after the last weighing.
    pub fn n_eff(&self) -> f32 {
        self.n_eff
    }

    /// Moves every particle by the prior with the configured σ: see
    /// [`History`] for the two ways. `estimates` is the estimated trajectory,
    /// most recent first.
    pub fn predict(&mut self, model: &MotionModel, estimates: &[Vec2]) {
        self.predict_with_sigma(model, estimates, self.config.sigma);
    }

    /// [`predict`](Self::predict) with this frame's σ instead of the
    /// configured one.
    pub fn predict_with_sigma(&mut self, model: &MotionModel, estimates: &[Vec2], sigma: f32) {
        let sigma = if sigma.is_finite() {
            sigma.max(0.0)
        } else {
            0.0
        };
        match self.config.history {
            History::Estimate => {
                // The displacement the prior predicts for the estimates.
                let drift = match estimates.first() {
                    Some(&last) => model.predict(estimates) - last,
                    None => Vec2::ZERO,
                };
                for p in self.particles.iter_mut() {
                    let n = standard_normal(&mut self.rng);
                    // xᵢ,t = xᵢ,t−1 + (drift + σ n), added in that order.
                    p.set_position(p.position() + (drift + sigma * n));
                }
            }
            History::Particle => {
                let len = self.history_len;
                for (p, h) in self.particles.iter_mut().zip(self.histories.iter_mut()) {
                    let mean = model.predict(&h[..len]);
                    let x = mean + sigma * standard_normal(&mut self.rng);
                    p.set_position(x);
                    h.copy_within(0..MAX_ORDER - 1, 1);
                    h[0] = x;
                }
                self.history_len = (len + 1).min(MAX_ORDER);
            }
        }
    }

    /// Keeps every particle inside the box `min..=max` (a particle at a
    /// non-finite position goes to `min`): the state is a window in the
    /// image.
    pub fn clamp(&mut self, min: Vec2, max: Vec2) {
        let max = max.max(min);
        for p in self.particles.iter_mut() {
            p.x = if p.x.is_finite() {
                crate::num::clamp(p.x, min.x, max.x)
            } else {
                min.x
            };
            p.y = if p.y.is_finite() {
                crate::num::clamp(p.y, min.y, max.y)
            } else {
                min.y
            };
        }
    }

    /// The box `(min, max)` of where [`predict_with_sigma`] would move the
    /// particles before the Gaussian is added: each particle's predicted
    /// mean under `model`. The particles land within the box widened by a
    /// few σ.
    ///
    /// [`predict_with_sigma`]: Self::predict_with_sigma
    pub fn predicted_box(&self, model: &MotionModel, estimates: &[Vec2]) -> (Vec2, Vec2) {
        let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
        let mut take = |x: Vec2| {
            lo = lo.min(x);
            hi = hi.max(x);
        };
        match self.config.history {
            History::Estimate => {
                let drift = match estimates.first() {
                    Some(&last) => model.predict(estimates) - last,
                    None => Vec2::ZERO,
                };
                self.particles
                    .iter()
                    .for_each(|p| take(p.position() + drift));
            }
            History::Particle => {
                let len = self.history_len;
                self.histories
                    .iter()
                    .for_each(|h| take(model.predict(&h[..len])));
            }
        }
        (lo, hi)
    }

    /// Multiplies every weight by `exp(log_likelihood(x, y))` and normalises
    /// (eq. 2.25), then updates `N_eff`. A non-finite log-likelihood counts
    /// as impossible; if every particle is impossible the weights become
    /// equal again.
    pub fn weigh(&mut self, mut log_likelihood: impl FnMut(Vec2) -> f32) {
        let mut max = f32::NEG_INFINITY;
        for (p, lw) in self.particles.iter().zip(self.log_weights.iter_mut()) {
            let ll = log_likelihood(p.position());
            let prior = if p.weight > 0.0 {
                libm::logf(p.weight)
            } else {
                f32::NEG_INFINITY
            };
            *lw = if ll.is_finite() {
                prior + ll
            } else {
                f32::NEG_INFINITY
            };
            if *lw > max {
                max = *lw;
            }
        }
        let n = self.particles.len();
        if !max.is_finite() {
            for p in self.particles.iter_mut() {
                p.weight = 1.0 / n as f32;
            }
            self.n_eff = n as f32;
            return;
        }
        // Sums in f64: with many particles an f32 sum drifts from 1.
        let mut sum = 0.0f64;
        for (p, lw) in self.particles.iter_mut().zip(&self.log_weights) {
            p.weight = libm::expf(lw - max);
            sum += p.weight as f64;
        }
        let inv = 1.0 / sum;
        let mut sq = 0.0f64;
        for p in self.particles.iter_mut() {
            let w = p.weight as f64 * inv;
            p.weight = w as f32;
            sq += w * w;
        }
        self.n_eff = (1.0 / sq) as f32;
    }

    /// The weighted mean of the particles `Σ wᵢ xᵢ / Σ wᵢ` (eq. 3.14),
    /// summed in f64.
    pub fn estimate(&self) -> Vec2 {
        let (mut x, mut y, mut w) = (0.0f64, 0.0f64, 0.0f64);
        for p in &self.particles {
            x += p.weight as f64 * p.x as f64;
            y += p.weight as f64 * p.y as f64;
            w += p.weight as f64;
        }
        if w > 0.0 {
            Vec2::new((x / w) as f32, (y / w) as f32)
        } else {
            Vec2::ZERO
        }
    }

    /// The particle with the largest weight.
    pub fn best(&self) -> Particle {
        self.particles
            .iter()
            .copied()
            .max_by(|a, b| a.weight.total_cmp(&b.weight))
            .unwrap_or(Particle {
                x: 0.0,
                y: 0.0,
                weight: 0.0,
            })
    }

    /// Resamples (systematically) when `N_eff / N < resample_below`.
    /// Returns whether it did.
    pub fn resample_if_needed(&mut self) -> bool {
        if self.n_eff < self.config.resample_below * self.particles.len() as f32 {
            self.resample();
            true
        } else {
            false
        }
    }

    /// Systematic resampling: N new equally weighted particles drawn in
    /// proportion to the weights, with their histories.
    pub fn resample(&mut self) {
        let n = self.particles.len();
        let u0: f32 = self.rng.random();
        // The log-weight buffer is free until the next weighing.
        for (w, p) in self.log_weights.iter_mut().zip(&self.particles) {
            *w = p.weight;
        }
        systematic_resample(&self.log_weights, u0, &mut self.indices);
        for (k, &i) in self.indices.iter().enumerate() {
            self.spare_particles[k] = Particle {
                weight: 1.0 / n as f32,
                ..self.particles[i]
            };
            self.spare_histories[k] = self.histories[i];
        }
        std::mem::swap(&mut self.particles, &mut self.spare_particles);
        std::mem::swap(&mut self.histories, &mut self.spare_histories);
        self.n_eff = n as f32;
    }
}

/// A pair of independent standard normal numbers, x drawn first.
#[inline]
fn standard_normal(rng: &mut Xoshiro256PlusPlus) -> Vec2 {
    let x: f32 = StandardNormal.sample(rng);
    let y: f32 = StandardNormal.sample(rng);
    Vec2::new(x, y)
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use crate::tracking::motion::Prior;
    use glam::vec2;

    #[test]
    fn systematic_resampling_keeps_expected_counts() {
        let w = [0.5f32, 0.25, 0.125, 0.125, 0.0];
        for k in 0..20 {
            let u0 = k as f32 / 20.0;
            let mut out = [0usize; 8];
            systematic_resample(&w, u0, &mut out);
            let mut counts = [0usize; 5];
            for &i in &out {
                counts[i] += 1;
            }
            assert_eq!(counts, [4, 2, 1, 1, 0], "u0 = {u0}");
        }
        // Non-integer expectations: floor or ceil of N w (3.3, 2.2, 4.5).
        let w = [0.33f32, 0.22, 0.45];
        let mut total = [0usize; 3];
        for k in 0..50 {
            let mut out = [0usize; 10];
            systematic_resample(&w, k as f32 / 50.0, &mut out);
            let c = |j| out.iter().filter(|&&i| i == j).count();
            assert!((3..=4).contains(&c(0)) && (2..=3).contains(&c(1)) && (4..=5).contains(&c(2)));
            for (j, t) in total.iter_mut().enumerate() {
                *t += c(j);
            }
        }
        // Averaged over u0 the counts are N w.
        for (got, want) in total.iter().zip([165usize, 110, 225]) {
            assert!(got.abs_diff(want) <= 1, "{total:?}");
        }
    }

    #[test]
    fn weights_normalise_without_underflow() {
        let cfg = FilterConfig {
            particles: 10,
            ..FilterConfig::default()
        };
        let mut f = ParticleFilter::new(cfg, 1, Vec2::ZERO).unwrap();
        f.reset(Vec2::ZERO, 5.0);
        // Log-likelihoods far below f32's exp range.
        f.weigh(|p| -1000.0 - p.x.abs());
        let s: f32 = f.particles().iter().map(|p| p.weight).sum();
        assert!((s - 1.0).abs() < 1e-5);
        assert!(f.n_eff() >= 1.0 && f.n_eff() <= 10.0);
        // All impossible: back to equal weights.
        f.weigh(|_| f32::NAN);
        assert!(f.particles().iter().all(|p| (p.weight - 0.1).abs() < 1e-6));
    }

    #[test]
    fn estimate_is_the_weighted_mean_and_resampling_follows_weights() {
        let cfg = FilterConfig {
            particles: 200,
            ..FilterConfig::default()
        };
        let mut f = ParticleFilter::new(cfg, 7, Vec2::ZERO).unwrap();
        f.reset(Vec2::ZERO, 10.0);
        f.weigh(|p| -(p - vec2(5.0, 0.0)).length_squared() / 8.0);
        let Vec2 { x: ex, y: ey } = f.estimate();
        assert!((ex - 5.0).abs() < 1.5 && ey.abs() < 1.5, "{ex} {ey}");
        assert!(f.resample_if_needed());
        let (mx, _) = f
            .particles()
            .iter()
            .fold((0.0, 0.0), |a, p| (a.0 + p.x / 200.0, a.1 + p.y / 200.0));
        assert!((mx - ex).abs() < 1.0);
        assert_eq!(f.n_eff(), 200.0);
    }

    #[test]
    fn prediction_moves_by_the_prior() {
        let cfg = FilterConfig {
            particles: 400,
            sigma: 1.0,
            ..FilterConfig::default()
        };
        let model = MotionModel::new(Prior::VelocityMean);
        let mut f = ParticleFilter::new(cfg, 3, vec2(10.0, 10.0)).unwrap();
        f.predict(&model, &[vec2(10.0, 10.0), vec2(7.0, 10.0)]);
        let n = f.particles().len() as f32;
        let mx = f.particles().iter().map(|p| p.x).sum::<f32>() / n;
        let my = f.particles().iter().map(|p| p.y).sum::<f32>() / n;
        assert!((mx - 13.0).abs() < 0.2 && (my - 10.0).abs() < 0.2);
        let var = f
            .particles()
            .iter()
            .map(|p| (p.x - mx).powi(2))
            .sum::<f32>()
            / n;
        assert!((var - 1.0).abs() < 0.25, "{var}");
        // Per-particle histories: a particle starting at rest stays put on average.
        let cfg = FilterConfig {
            history: History::Particle,
            ..cfg
        };
        let mut f = ParticleFilter::new(cfg, 3, vec2(10.0, 10.0)).unwrap();
        f.predict(&model, &[]);
        let mx = f.particles().iter().map(|p| p.x).sum::<f32>() / n;
        assert!((mx - 10.0).abs() < 0.2);
    }

    #[test]
    fn translation_moves_the_particles_with_their_histories() {
        let cfg = FilterConfig {
            particles: 20,
            sigma: 0.0,
            history: History::Particle,
            ..FilterConfig::default()
        };
        let mut f = ParticleFilter::new(cfg, 9, vec2(10.0, 10.0)).unwrap();
        f.reset(vec2(10.0, 10.0), 3.0);
        let d = vec2(5.0, -2.0);
        let moved: Vec<Vec2> = f.particles().iter().map(|p| p.position() + d).collect();
        f.translate(d);
        let now: Vec<Vec2> = f.particles().iter().map(|p| p.position()).collect();
        assert_eq!(now, moved);
        // At rest in their own (moved) histories, with σ = 0, the velocity
        // prior keeps them where they are.
        f.predict(&MotionModel::new(Prior::VelocityMean), &[]);
        let now: Vec<Vec2> = f.particles().iter().map(|p| p.position()).collect();
        assert_eq!(now, moved);
    }

    #[test]
    fn bad_config_is_an_error() {
        for cfg in [
            FilterConfig {
                particles: 0,
                ..FilterConfig::default()
            },
            FilterConfig {
                sigma: f32::INFINITY,
                ..FilterConfig::default()
            },
            FilterConfig {
                resample_below: -0.1,
                ..FilterConfig::default()
            },
        ] {
            assert!(ParticleFilter::new(cfg, 0, Vec2::ZERO).is_err());
        }
    }

    #[test]
    fn same_seed_same_particles() {
        let model = MotionModel::new(Prior::RandomWalk);
        let run = |seed| {
            let mut f = ParticleFilter::new(FilterConfig::default(), seed, Vec2::ZERO).unwrap();
            f.predict(&model, &[Vec2::ZERO]);
            f.particles().to_vec()
        };
        assert_eq!(run(5), run(5));
        assert_ne!(run(5), run(6));
    }
}
