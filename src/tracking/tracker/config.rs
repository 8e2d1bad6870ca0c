//! [`TrackerConfig`]: everything a [`Tracker`](super::Tracker) can be
//! told, and the [`Method`] it runs.

use crate::error::{Error, check_range, check_unit};
use crate::tracking::color::{ColorConfig, DEFAULT_LAMBDA};
use crate::tracking::mean_shift::MeanShiftConfig;
use crate::tracking::motion::{AdaptiveAr, Prior};
use crate::tracking::particle_filter::{FilterConfig, History};

/// The names of the methods, as the CLI and JavaScript spell them.
pub const METHOD_NAMES: &[&str] = &["adaptive", "velocity", "general", "mean-shift"];

/// Which tracker runs.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum Method {
    /// Particle filter with the thesis's adaptive high-order AR prior (a).
    Adaptive,
    /// Particle filter with the first-order velocity prior (b).
    Velocity,
    /// Particle filter with the random-walk prior, the thesis's "general" PF (c).
    General,
    /// Mean shift (Comaniciu et al.), the thesis's deterministic baseline.
    MeanShift,
}

impl Method {
    /// All methods, in the order of [`METHOD_NAMES`].
    pub const ALL: [Method; 4] = [
        Method::Adaptive,
        Method::Velocity,
        Method::General,
        Method::MeanShift,
    ];

    /// Parses `adaptive`, `velocity`, `general` or `mean-shift`.
    ///
    /// ```
    /// use finger_mouse::Method;
    /// assert_eq!(Method::parse("mean-shift").unwrap(), Method::MeanShift);
    /// assert_eq!(Method::Adaptive.name(), "adaptive");
    /// ```
    ///
    /// # Errors
    ///
    /// [`Error::UnknownName`] for any other name; it lists the known ones.
    pub fn parse(name: &str) -> Result<Method, Error> {
        METHOD_NAMES
            .iter()
            .position(|n| *n == name)
            .map(|i| Method::ALL[i])
            .ok_or_else(|| Error::UnknownName {
                kind: "method",
                name: name.to_string(),
                known: METHOD_NAMES,
            })
    }

    /// The method's name.
    pub fn name(&self) -> &'static str {
        METHOD_NAMES[Method::ALL.iter().position(|m| m == self).unwrap_or(0)]
    }

    /// Whether the method is a particle filter.
    pub fn is_particle_filter(&self) -> bool {
        !matches!(self, Method::MeanShift)
    }

    /// The default σ (px per frame) of the method's prior: for each method,
    /// the σ whose worse mean error over the slow "518" and the fast circle
    /// is least, at 50 particles (the README's σ table,
    /// `cargo run --release --example sigma`). A prior that predicts well
    /// can afford a narrow spread; one that does not needs a wide one to
    /// follow fast motion, at a cost in accuracy on slow motion.
    pub fn default_sigma(&self) -> f32 {
        match self {
            Method::Adaptive => 4.0,
            Method::Velocity => 8.0,
            Method::General => 8.0,
            Method::MeanShift => 0.0,
        }
    }
}

/// Everything a [`Tracker`] can be told. `TrackerConfig::default()` is the
/// recommended tracker: the adaptive prior, 50 particles, λ = 20, with
/// re-acquisition on.
///
/// [`Tracker`]: super::Tracker
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TrackerConfig {
    /// The method (default [`Method::Adaptive`]).
    pub method: Method,
    /// Particles N (default 50; ignored by mean shift).
    pub particles: usize,
    /// σ of the prior's Gaussian in px per frame; `None` takes the method's
    /// [`Method::default_sigma`].
    pub sigma: Option<f32>,
    /// λ of the likelihood `exp(−λ(1 − ρ))` (default 20).
    pub lambda: f32,
    /// Resample when `N_eff / N` falls below this (default 0.5).
    pub resample_below: f32,
    /// Growth of σ with the fingertip's speed: this frame's σ is
    /// `sigma + speed_sigma · |v̂|`, with |v̂| the last estimated speed in px
    /// per frame (default 0.15; the same rule for every prior, so that the
    /// priors differ only in their mean).
    pub speed_sigma: f32,
    /// Seed of the particle filter's random numbers.
    pub seed: u64,
    /// Colour binning.
    pub color: ColorConfig,
    /// Whose history feeds the prior (default [`History::Estimate`]).
    pub history: History,
    /// Coefficient sets of the adaptive prior.
    pub adaptive: AdaptiveAr,
    /// Mean-shift parameters (the baseline, and the refinement of
    /// re-acquisition candidates).
    pub mean_shift: MeanShiftConfig,
    /// Search the whole frame for the marker when no particle matches the
    /// reference well (ρ of the best particle below `search_below`), and
    /// centre the estimate on a motion-blur smear (see
    /// [`Tracker::track`]). Off reproduces the thesis's filters as published.
    ///
    /// [`Tracker::track`]: super::Tracker::track
    pub redetect: bool,
    /// With `redetect`, re-acquisition takes only candidates that skin
    /// touches, and a match after a miss counts only with skin around it
    /// (default true): the marker is on a finger, a red object on the desk
    /// is not.
    pub require_skin: bool,
    /// ρ of the best particle below which re-acquisition searches (0–1).
    pub search_below: f32,
    /// ρ a re-acquisition candidate needs to be taken (0–1).
    pub accept_above: f32,
    /// ρ at the estimate below which a frame counts as a miss (0–1), for a
    /// tip at rest. A moving tip is smeared by motion blur over its size plus
    /// its speed, which dilutes its colours: at speed |v̂| (px/frame) the
    /// threshold is `lost_below · s / (s + |v̂|)`, `s` the window's mean side
    /// (measured on "blur-noise-jpeg": without it a fast, blurred tip that is
    /// tracked within 2 px is reported lost on 5 % of its frames).
    pub lost_below: f32,
    /// Consecutive misses after which the tip is reported lost.
    pub lost_after: u32,
    /// Rate α of the reference model's update (after Nummiaro, Koller-Meier
    /// and Van Gool 2003): on a frame whose estimate matches with
    /// ρ ≥ `update_above`, the model's marker colours (the bins the first
    /// frame shows more on the marker than in the background,
    /// `h₀/(h₀ + h_background) > ½`) move towards the window's by α, keeping
    /// their total mass ([`Reference::blend_where`]); the other bins (the
    /// desk, the skin) keep the first frame's. Blending every bin, as
    /// Nummiaro et al. do, drifts: the model takes in skin and the window
    /// slides along the finger ("518" at α = 0.02: 0.86 → 1.71 px; this way
    /// 0.88). 0 (default) keeps the first frame's model, as the thesis does:
    /// on the scenes here the update gains nothing (README).
    ///
    /// [`Reference::blend_where`]: crate::tracking::color::Reference::blend_where
    pub model_update: f32,
    /// ρ at the estimate above which the reference model is updated (0–1).
    pub update_above: f32,
    /// Iterations of the local colour centroid that refines a matched
    /// estimate, at full resolution (0 turns it off; at most 10; default 3;
    /// 2 and 5 measure the same): in a window of the tracker's size, each
    /// pixel weighs by how much
    /// more its colour belongs to the marker than to the marker's
    /// surroundings in the first frame, and the estimate, and the particles
    /// with it, move to the weighted centroid (see [`Tracker::track`]).
    ///
    /// [`Tracker::track`]: super::Tracker::track
    pub refine: u32,
}

impl Default for TrackerConfig {
    fn default() -> Self {
        TrackerConfig {
            method: Method::Adaptive,
            particles: 50,
            sigma: None,
            lambda: DEFAULT_LAMBDA,
            resample_below: 0.5,
            speed_sigma: 0.15,
            seed: 0x5eed,
            color: ColorConfig::default(),
            history: History::Estimate,
            adaptive: AdaptiveAr::pre_learned(),
            mean_shift: MeanShiftConfig::default(),
            redetect: true,
            require_skin: true,
            search_below: 0.6,
            accept_above: 0.7,
            lost_below: 0.5,
            lost_after: 3,
            model_update: 0.0,
            update_above: 0.9,
            refine: 3,
        }
    }
}

impl TrackerConfig {
    /// The defaults with another method and particle count.
    pub fn with_method(method: Method, particles: usize) -> Self {
        TrackerConfig {
            method,
            particles,
            ..TrackerConfig::default()
        }
    }

    /// The thesis's filter as published: `method` with `particles`, and
    /// none of this project's additions (no re-acquisition, no smear
    /// centring, no refinement), so that the comparison of chapter 4.2 can
    /// be watched and measured.
    ///
    /// ```
    /// use finger_mouse::{Method, TrackerConfig};
    /// let c = TrackerConfig::published(Method::Velocity, 200);
    /// assert!(!c.redetect && c.refine == 0 && c.particles == 200);
    /// ```
    pub fn published(method: Method, particles: usize) -> Self {
        TrackerConfig {
            redetect: false,
            refine: 0,
            ..TrackerConfig::with_method(method, particles)
        }
    }

    /// The σ in force.
    pub fn sigma(&self) -> f32 {
        self.sigma.unwrap_or(self.method.default_sigma())
    }

    /// Checks every field, naming the first that is wrong.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first field out of range (as
    /// JavaScript spells it: `lambda`, `speedSigma`, `lostAfter`, …),
    /// after [`ColorConfig::validate`]'s and [`FilterConfig::validate`]'s.
    pub fn validate(&self) -> Result<(), Error> {
        self.color.validate()?;
        self.filter_config().validate()?;
        check_range(
            "lambda",
            self.lambda,
            0.0,
            1000.0,
            "a number from 0 to 1000",
        )?;
        check_range(
            "speedSigma",
            self.speed_sigma,
            0.0,
            10.0,
            "a number from 0 to 10",
        )?;
        for (name, v) in [
            ("modelUpdate", self.model_update),
            ("updateAbove", self.update_above),
            ("searchBelow", self.search_below),
            ("acceptAbove", self.accept_above),
            ("lostBelow", self.lost_below),
        ] {
            check_unit(name, v)?;
        }
        if self.refine > 10 {
            return Err(Error::InvalidParameter {
                name: "refine",
                expected: "a whole number from 0 to 10",
                value: self.refine.to_string(),
            });
        }
        if self.lost_after == 0 || self.lost_after > 10_000 {
            return Err(Error::InvalidParameter {
                name: "lostAfter",
                expected: "a whole number from 1 to 10000",
                value: self.lost_after.to_string(),
            });
        }
        check_range(
            "meanShift.epsilon",
            self.mean_shift.epsilon,
            0.0,
            100.0,
            "a number from 0 to 100",
        )?;
        if self.mean_shift.max_iterations == 0 || self.mean_shift.max_iterations > 1000 {
            return Err(Error::InvalidParameter {
                name: "meanShift.maxIterations",
                expected: "a whole number from 1 to 1000",
                value: self.mean_shift.max_iterations.to_string(),
            });
        }
        Ok(())
    }

    /// The particle filter's share of the configuration.
    pub(super) fn filter_config(&self) -> FilterConfig {
        FilterConfig {
            particles: self.particles,
            sigma: self.sigma(),
            resample_below: self.resample_below,
            history: self.history,
        }
    }

    /// The motion prior of the method (mean shift has none; it gets the
    /// random walk, which nothing uses).
    pub(super) fn prior(&self) -> Prior {
        match self.method {
            Method::Adaptive => Prior::AdaptiveAr(self.adaptive),
            Method::Velocity => Prior::VelocityMean,
            Method::General | Method::MeanShift => Prior::RandomWalk,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn method_names_round_trip() {
        for (m, name) in Method::ALL.iter().zip(METHOD_NAMES) {
            assert_eq!(m.name(), *name);
            assert_eq!(Method::parse(name).unwrap(), *m);
        }
        assert!(matches!(
            Method::parse("kalman"),
            Err(Error::UnknownName { kind: "method", .. })
        ));
        assert!(!Method::MeanShift.is_particle_filter());
        assert!(Method::General.is_particle_filter());
    }

    #[test]
    fn sigma_is_the_methods_unless_given() {
        let c = TrackerConfig::with_method(Method::Velocity, 200);
        assert_eq!((c.particles, c.sigma()), (200, 8.0));
        assert_eq!(TrackerConfig::default().sigma(), 4.0);
        let c = TrackerConfig {
            sigma: Some(2.5),
            ..c
        };
        assert_eq!(c.sigma(), 2.5);
        assert_eq!(c.filter_config().sigma, 2.5);
        assert_eq!(
            TrackerConfig::default().prior(),
            Prior::AdaptiveAr(AdaptiveAr::pre_learned())
        );
        assert_eq!(c.prior(), Prior::VelocityMean);
    }

    #[test]
    fn validate_names_the_wrong_field() {
        assert_eq!(TrackerConfig::default().validate(), Ok(()));
        let name_of = |c: TrackerConfig| match c.validate() {
            Err(Error::InvalidParameter { name, .. }) => name,
            other => panic!("{other:?}"),
        };
        let d = TrackerConfig::default();
        assert_eq!(name_of(TrackerConfig { particles: 0, ..d }), "particles");
        assert_eq!(name_of(TrackerConfig { lambda: -1.0, ..d }), "lambda");
        assert_eq!(
            name_of(TrackerConfig {
                lost_below: 1.5,
                ..d
            }),
            "lostBelow"
        );
        assert_eq!(name_of(TrackerConfig { lost_after: 0, ..d }), "lostAfter");
        assert_eq!(name_of(TrackerConfig { refine: 11, ..d }), "refine");
        let mean_shift = MeanShiftConfig {
            max_iterations: 0,
            ..MeanShiftConfig::default()
        };
        assert_eq!(
            name_of(TrackerConfig { mean_shift, ..d }),
            "meanShift.maxIterations"
        );
    }
}
