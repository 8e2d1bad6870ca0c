//! [`OneEuroFilter`] and its parameters, [`OneEuroConfig`] (Casiez, Roussel
//! & Vogel, CHI 2012).

use super::check::check_f64;
use crate::error::Error;
use std::f64::consts::PI;

/// Parameters of the one-euro filter (Casiez, Roussel & Vogel, CHI 2012).
///
/// Defaults: `min_cutoff = 1.0` Hz, `beta = 0.05`, `d_cutoff = 1.0` Hz, the
/// pointer's ([`PointerConfig::default`](crate::PointerConfig::default)):
/// what the procedure of Casiez et al. picks on the pointer evaluation's
/// tune side (`finger-mouse eval-pointer`, docs/results.md, "Pointer"). In
/// the pointer the filter runs on the tip in camera pixels, so `beta` is per
/// camera pixel per second: at 300 px/s the cut-off rises to 1 + 0.05 · 300
/// = 16 Hz, and the filter all but lets the tip through.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct OneEuroConfig {
    /// Cut-off frequency at rest, in Hz (`minCutoff`, > 0). Lower: less
    /// jitter, more lag when slow.
    pub min_cutoff: f64,
    /// How fast the cut-off grows with speed, per unit of speed (`beta`, ≥ 0).
    /// Higher: less lag when fast.
    pub beta: f64,
    /// Cut-off frequency for the speed estimate, in Hz (`dCutoff`, > 0).
    pub d_cutoff: f64,
}

impl Default for OneEuroConfig {
    fn default() -> Self {
        OneEuroConfig {
            min_cutoff: 1.0,
            beta: 0.05,
            d_cutoff: 1.0,
        }
    }
}

impl OneEuroConfig {
    /// Checks every field; errors name it as `oneEuro.minCutoff` etc.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for the first field that is not finite or
    /// out of its range: `minCutoff` and `dCutoff` must lie in `(0, 1000]`
    /// Hz, `beta` in `[0, 1000]`.
    pub fn validate(&self) -> Result<(), Error> {
        check_f64(
            "oneEuro.minCutoff",
            self.min_cutoff,
            self.min_cutoff > 0.0 && self.min_cutoff <= 1000.0,
            "a frequency in Hz greater than 0 and at most 1000",
        )?;
        check_f64(
            "oneEuro.beta",
            self.beta,
            self.beta >= 0.0 && self.beta <= 1000.0,
            "a number from 0 to 1000",
        )?;
        check_f64(
            "oneEuro.dCutoff",
            self.d_cutoff,
            self.d_cutoff > 0.0 && self.d_cutoff <= 1000.0,
            "a frequency in Hz greater than 0 and at most 1000",
        )
    }
}

/// The one-euro filter: an exponential smoother whose cut-off frequency rises
/// with the signal's speed, so it removes jitter at rest and lag in motion.
///
/// With `Te` the time since the previous sample (s), `α(fc) = 1 / (1 + τ/Te)`
/// and `τ = 1 / (2π fc)`, each sample `x` does (the paper's equations):
///
/// ```text
/// dx  = (x − x̂_prev) / Te
/// dx̂  = α(dCutoff) · dx + (1 − α(dCutoff)) · dx̂_prev
/// fc  = minCutoff + beta · |dx̂|
/// x̂   = α(fc) · x + (1 − α(fc)) · x̂_prev
/// ```
///
/// The first sample is passed through (`x̂ = x`, `dx̂ = 0`). A sample whose
/// time is not later than the previous one (or not finite), or whose value is
/// not finite, leaves the output unchanged; a finite time is still taken as
/// the new "previous time", so time going backwards re-bases the clock. If the
/// arithmetic overflows, the filter restarts at the new sample.
///
/// # Examples
///
/// ```
/// use finger_mouse::{OneEuroConfig, OneEuroFilter};
/// let mut f = OneEuroFilter::new(OneEuroConfig::default()).unwrap();
/// assert_eq!(f.filter(10.0, 0.0), 10.0); // first sample passes through
/// let y = f.filter(20.0, 33.0);
/// assert!(y > 10.0 && y < 20.0); // smoothed
/// assert_eq!(f.filter(f64::NAN, 66.0), y); // bad input changes nothing
/// ```
#[derive(Debug, Clone)]
pub struct OneEuroFilter {
    config: OneEuroConfig,
    x_hat: f64,
    dx_hat: f64,
    last_t: f64,
    started: bool,
}

impl OneEuroFilter {
    /// A filter with the given parameters, checked first.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first bad parameter, as
    /// [`OneEuroConfig::validate`].
    pub fn new(config: OneEuroConfig) -> Result<Self, Error> {
        config.validate()?;
        Ok(OneEuroFilter {
            config,
            x_hat: 0.0,
            dx_hat: 0.0,
            last_t: f64::NAN,
            started: false,
        })
    }

    /// The smoothing factor `α = 1 / (1 + τ/Te)`, `τ = 1 / (2π · cutoff_hz)`,
    /// for a sampling period of `te_s` seconds.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::OneEuroFilter;
    /// // τ = 1/(2π) s ≈ 0.159 s, Te = 0.1 s: α = 1/(1 + 1.5915) ≈ 0.3859
    /// assert!((OneEuroFilter::alpha(1.0, 0.1) - 0.385_869_5).abs() < 1e-6);
    /// ```
    pub fn alpha(cutoff_hz: f64, te_s: f64) -> f64 {
        let tau = 1.0 / (2.0 * PI * cutoff_hz);
        1.0 / (1.0 + tau / te_s)
    }

    /// Filters `value` observed at `t_ms` (milliseconds) and returns the
    /// smoothed value. Before the first valid sample a non-finite `value` is
    /// returned as it is.
    pub fn filter(&mut self, value: f64, t_ms: f64) -> f64 {
        if !value.is_finite() {
            return if self.started { self.x_hat } else { value };
        }
        if !self.started {
            self.x_hat = value;
            self.dx_hat = 0.0;
            self.last_t = t_ms;
            self.started = true;
            return value;
        }
        let te = (t_ms - self.last_t) / 1000.0;
        if t_ms.is_finite() {
            self.last_t = t_ms;
        }
        if !(te > 0.0 && te.is_finite()) {
            return self.x_hat;
        }
        let c = self.config;
        let a_d = Self::alpha(c.d_cutoff, te);
        let dx = (value - self.x_hat) / te;
        let dx_hat = a_d * dx + (1.0 - a_d) * self.dx_hat;
        let fc = c.min_cutoff + c.beta * dx_hat.abs();
        let a = Self::alpha(fc, te);
        let x_hat = a * value + (1.0 - a) * self.x_hat;
        if x_hat.is_finite() && dx_hat.is_finite() {
            self.x_hat = x_hat;
            self.dx_hat = dx_hat;
        } else {
            self.x_hat = value;
            self.dx_hat = 0.0;
        }
        self.x_hat
    }

    /// The last output, or `None` before the first sample.
    pub fn value(&self) -> Option<f64> {
        self.started.then_some(self.x_hat)
    }

    /// Forgets all samples: the next one passes through.
    pub fn reset(&mut self) {
        self.started = false;
        self.dx_hat = 0.0;
        self.last_t = f64::NAN;
    }

    /// The parameters.
    pub fn config(&self) -> &OneEuroConfig {
        &self.config
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use crate::pointer::test_support::Rng;

    /// The paper's equations, transcribed independently of the filter.
    fn one_euro_reference(samples: &[(f64, f64)], c: OneEuroConfig) -> Vec<f64> {
        let alpha = |fc: f64, te: f64| 1.0 / (1.0 + (1.0 / (2.0 * PI * fc)) / te);
        let mut out = vec![samples[0].1];
        let (mut x_prev, mut dx_prev, mut t_prev) = (samples[0].1, 0.0, samples[0].0);
        for &(t, x) in &samples[1..] {
            let te = (t - t_prev) / 1000.0;
            let dx = alpha(c.d_cutoff, te) * ((x - x_prev) / te)
                + (1.0 - alpha(c.d_cutoff, te)) * dx_prev;
            let a = alpha(c.min_cutoff + c.beta * dx.abs(), te);
            let xh = a * x + (1.0 - a) * x_prev;
            out.push(xh);
            (x_prev, dx_prev, t_prev) = (xh, dx, t);
        }
        out
    }

    #[test]
    fn one_euro_matches_paper_equations() {
        // minCutoff = 1 Hz, beta = 0.1, dCutoff = 1 Hz; samples (t ms, x):
        // (0, 0), (100, 1), (200, 1), (250, 3). By hand:
        // 1. first sample passes: x̂ = 0, dx̂ = 0.
        // 2. Te = 0.1 s. τ_d = 1/(2π) = 0.159155 s, α_d = 1/(1 + 1.59155)
        //    = 0.385870. dx = (1 − 0)/0.1 = 10, dx̂ = 3.858695.
        //    fc = 1 + 0.1·3.858695 = 1.385870 Hz, τ = 0.114841 s,
        //    α = 1/(1 + 1.148413) = 0.465460, x̂ = 0.465460.
        // 3. Te = 0.1 s. dx = (1 − 0.465460)/0.1 = 5.345400,
        //    dx̂ = 0.385870·5.345400 + 0.614130·3.858695 = 4.432369,
        //    fc = 1.443237 Hz, α = 0.475565,
        //    x̂ = 0.475565 + 0.524435·0.465460 = 0.719668.
        // 4. Te = 0.05 s. α_d = 1/(1 + 3.18310) = 0.239057,
        //    dx = (3 − 0.719668)/0.05 = 45.606634,
        //    dx̂ = 0.239057·45.606634 + 0.760943·4.432369 = 14.275375,
        //    fc = 2.427537 Hz, τ = 0.065563 s, α = 1/(1 + 1.311265) = 0.432667,
        //    x̂ = 0.432667·3 + 0.567333·0.719668 = 1.706293.
        let c = OneEuroConfig {
            min_cutoff: 1.0,
            beta: 0.1,
            d_cutoff: 1.0,
        };
        let samples = [(0.0, 0.0), (100.0, 1.0), (200.0, 1.0), (250.0, 3.0)];
        let by_hand = [0.0, 0.465460, 0.719668, 1.706293];
        let reference = one_euro_reference(&samples, c);
        let mut f = OneEuroFilter::new(c).unwrap();
        for (i, &(t, x)) in samples.iter().enumerate() {
            let y = f.filter(x, t);
            assert!((y - reference[i]).abs() < 1e-12, "sample {i}");
            assert!((y - by_hand[i]).abs() < 1e-6, "sample {i}: {y}");
        }
        assert!((OneEuroFilter::alpha(1.0, 0.1) - 0.385_870).abs() < 1e-6);

        // A longer noisy sequence with uneven frame times also matches.
        let mut rng = Rng(7);
        let mut t = 0.0;
        let long: Vec<(f64, f64)> = (0..200)
            .map(|i| {
                t += 20.0 + 20.0 * (rng.next() as f64 + 1.0);
                (t, (i as f64 * 0.1).sin() * 50.0 + rng.next() as f64)
            })
            .collect();
        let c = OneEuroConfig::default();
        let reference = one_euro_reference(&long, c);
        let mut f = OneEuroFilter::new(c).unwrap();
        for (i, &(t, x)) in long.iter().enumerate() {
            assert!((f.filter(x, t) - reference[i]).abs() < 1e-9);
        }
    }

    #[test]
    fn one_euro_edge_cases() {
        let mut f = OneEuroFilter::new(OneEuroConfig::default()).unwrap();
        assert_eq!(f.value(), None);
        assert!(f.filter(f64::NAN, 0.0).is_nan()); // nothing to say yet
        assert_eq!(f.filter(5.0, 0.0), 5.0);
        assert_eq!(f.filter(9.0, 0.0), 5.0); // no time passed
        assert_eq!(f.filter(9.0, -100.0), 5.0); // time backwards: re-based
        let y = f.filter(9.0, -60.0); // 40 ms after the re-based clock
        assert!(y > 5.0 && y < 9.0);
        assert_eq!(f.filter(f64::INFINITY, 0.0), y);
        assert_eq!(f.filter(1.0, f64::NAN), y);
        // Overflow restarts at the new sample.
        let mut g = OneEuroFilter::new(OneEuroConfig::default()).unwrap();
        g.filter(-f64::MAX, 0.0);
        assert_eq!(g.filter(f64::MAX, 1e-9), f64::MAX);
        g.reset();
        assert_eq!(g.filter(3.0, 5.0), 3.0);
        for bad in [
            OneEuroConfig {
                min_cutoff: 0.0,
                ..Default::default()
            },
            OneEuroConfig {
                beta: -1.0,
                ..Default::default()
            },
            OneEuroConfig {
                d_cutoff: f64::NAN,
                ..Default::default()
            },
        ] {
            assert!(OneEuroFilter::new(bad).is_err());
        }
    }
}
