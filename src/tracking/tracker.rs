//! [`Tracker`]: the one front door over the four methods of the thesis's
//! chapter 4, with the reference colour model, loss detection and
//! re-acquisition.
//!
//! ```
//! use finger_mouse::{Frame, Rect, Tracker, TrackerConfig};
//! // A red square on a light desk, moving right by 2 px a frame.
//! let (w, h) = (64u32, 48u32);
//! let draw = |x0: u32| -> Vec<u8> {
//!     let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
//!     for y in 18..30 {
//!         for x in x0..x0 + 12 {
//!             let i = ((y * w + x) * 4) as usize;
//!             px[i..i + 3].copy_from_slice(&[200, 25, 35]);
//!         }
//!     }
//!     px
//! };
//! let first = draw(10);
//! let mut tracker = Tracker::new(
//!     &Frame::new(&first, w, h).unwrap(),
//!     Rect::new(9, 17, 14, 14),
//!     TrackerConfig::default(),
//! ).unwrap();
//! let mut e = None;
//! for k in 1..10 {
//!     let px = draw(10 + 2 * k);
//!     e = Some(tracker.track(&Frame::new(&px, w, h).unwrap()).unwrap());
//! }
//! let e = e.unwrap();
//! assert!((e.x - 33.5).abs() < 2.0 && (e.y - 23.5).abs() < 2.0 && !e.lost);
//! ```

use crate::error::{Error, check_range, check_unit};
use crate::frame::{Frame, Rect};
use crate::num::clamp;
use crate::tracking::color::{
    BinMap, ColorConfig, DEFAULT_LAMBDA, Kernel, Reference, window_histogram_mut,
};
use crate::tracking::mean_shift::{MeanShiftConfig, mean_shift};
use crate::tracking::motion::{AdaptiveAr, MAX_ORDER, MotionModel, Prior, Segment};
use crate::tracking::particle_filter::{FilterConfig, History, Particle, ParticleFilter};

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
    pub model_update: f32,
    /// ρ at the estimate above which the reference model is updated (0–1).
    pub update_above: f32,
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

    /// The σ in force.
    pub fn sigma(&self) -> f32 {
        self.sigma.unwrap_or(self.method.default_sigma())
    }

    /// Checks every field, naming the first that is wrong.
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

    fn filter_config(&self) -> FilterConfig {
        FilterConfig {
            particles: self.particles,
            sigma: self.sigma(),
            resample_below: self.resample_below,
            history: self.history,
        }
    }

    fn prior(&self) -> Prior {
        match self.method {
            Method::Adaptive => Prior::AdaptiveAr(self.adaptive),
            Method::Velocity => Prior::VelocityMean,
            Method::General | Method::MeanShift => Prior::RandomWalk,
        }
    }
}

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

/// Re-acquisition: a back-projection of the reference model over a coarse
/// grid of the whole frame, box-filtered to the window size, whose best few
/// peaks are refined by mean shift and scored by ρ.
#[derive(Debug, Clone)]
struct Search {
    /// `h₀ / (h₀ + h_background)` per bin: how much more the colour belongs
    /// to the marker than to the first frame's background.
    ratio: Vec<f32>,
    step: u32,
    cols: usize,
    rows: usize,
    integral: Vec<f32>,
    candidates: Vec<(f32, usize, usize)>,
}

const CANDIDATES: usize = 4;

/// The fraction of the estimate's ρ that a point along a motion-blur smear
/// keeps while it still counts as on the smear (see `centre_on_smear`).
const SMEAR_KEEP: f32 = 0.75;
/// The most steps the walk along a smear takes each way.
const SMEAR_STEPS: i32 = 16;

impl Search {
    fn new(frame: &Frame, window: Rect, reference: &Reference, bins: &BinMap) -> Search {
        let mut background = vec![0.0f32; bins.bin_count()];
        let mut count = 0.0f32;
        for y in (0..frame.height()).step_by(2) {
            for x in (0..frame.width()).step_by(2) {
                let inside = x as i32 >= window.x
                    && (x as i32) < window.x + window.width as i32
                    && y as i32 >= window.y
                    && (y as i32) < window.y + window.height as i32;
                if !inside {
                    let p = frame.pixel(x, y);
                    background[bins.bin(p[0], p[1], p[2])] += 1.0;
                    count += 1.0;
                }
            }
        }
        let mut ratio = vec![0.0f32; bins.bin_count()];
        for ((r, &h0), &hb) in ratio.iter_mut().zip(reference.histogram()).zip(&background) {
            let hb = if count > 0.0 { hb / count } else { 0.0 };
            *r = if h0 > 0.0 { h0 / (h0 + hb) } else { 0.0 };
        }
        let step = (window.width.min(window.height) / 4).max(1);
        let cols = frame.width().div_ceil(step) as usize;
        let rows = frame.height().div_ceil(step) as usize;
        Search {
            ratio,
            step,
            cols,
            rows,
            integral: vec![0.0; (cols + 1) * (rows + 1)],
            candidates: Vec::with_capacity(CANDIDATES),
        }
    }

    /// Fills `candidates` with up to [`CANDIDATES`] window centres (grid
    /// cells) of the largest back-projection mass, far enough apart.
    fn find(&mut self, frame: &Frame, bins: &BinMap, kw: u32, kh: u32) {
        let (cols, rows, step) = (self.cols, self.rows, self.step);
        let stride = cols + 1;
        for gy in 0..rows {
            let mut run = 0.0f32;
            let y = (gy as u32 * step + step / 2).min(frame.height() - 1);
            let row = frame.row(y);
            for gx in 0..cols {
                let x = (gx as u32 * step + step / 2).min(frame.width() - 1) as usize;
                let p = &row[x * 4..x * 4 + 3];
                let r = self.ratio[bins.bin(p[0], p[1], p[2])];
                // Colours at least as likely on the marker as elsewhere.
                run += if r > 0.5 { r } else { 0.0 };
                self.integral[(gy + 1) * stride + gx + 1] =
                    self.integral[gy * stride + gx + 1] + run;
            }
        }
        let bw = ((kw / step) as usize).clamp(1, cols);
        let bh = ((kh / step) as usize).clamp(1, rows);
        self.candidates.clear();
        for _ in 0..CANDIDATES {
            let mut best = (0.0f32, 0usize, 0usize);
            for gy in 0..=rows - bh {
                for gx in 0..=cols - bw {
                    let s = self.integral[(gy + bh) * stride + gx + bw]
                        - self.integral[gy * stride + gx + bw]
                        - self.integral[(gy + bh) * stride + gx]
                        + self.integral[gy * stride + gx];
                    if s > best.0 && !self.near_taken(gx, gy, bw, bh) {
                        best = (s, gx, gy);
                    }
                }
            }
            if best.0 <= 0.0 {
                break;
            }
            self.candidates.push(best);
        }
    }

    fn near_taken(&self, gx: usize, gy: usize, bw: usize, bh: usize) -> bool {
        self.candidates
            .iter()
            .any(|&(_, cx, cy)| cx.abs_diff(gx) < bw && cy.abs_diff(gy) < bh)
    }
}

/// A fingertip tracker over a sequence of frames of one size.
#[derive(Debug, Clone)]
pub struct Tracker {
    config: TrackerConfig,
    width: u32,
    height: u32,
    window: (u32, u32),
    bins: BinMap,
    kernel: Kernel,
    reference: Reference,
    hist: Vec<f32>,
    scratch: Vec<f32>,
    filter: Option<ParticleFilter>,
    model: MotionModel,
    estimates: [[f32; 2]; MAX_ORDER],
    estimates_len: usize,
    search: Search,
    misses: u32,
    /// The estimate of the last frame that matched the reference.
    last_good: (f32, f32),
    last: Estimate,
}

impl Tracker {
    /// Starts tracking the marker inside `window` of `first`: its
    /// kernel-weighted histogram becomes the reference model, and the window
    /// size stays fixed from then on (thesis ch. 4.1).
    pub fn new(first: &Frame, window: Rect, config: TrackerConfig) -> Result<Self, Error> {
        config.validate()?;
        window.check_inside(first.width(), first.height())?;
        let bins = BinMap::new(config.color)?;
        let kernel = Kernel::new(window.width, window.height);
        let mut hist = vec![0.0; bins.bin_count()];
        window_histogram_mut(first, window.x, window.y, &kernel, &bins, &mut hist);
        let reference = Reference::new(hist.clone())?;
        let search = Search::new(first, window, &reference, &bins);
        let (cx, cy) = window.center();
        let filter = if config.method.is_particle_filter() {
            Some(ParticleFilter::new(
                config.filter_config(),
                config.seed,
                cx,
                cy,
            )?)
        } else {
            None
        };
        let model = MotionModel::new(config.prior());
        Ok(Tracker {
            config,
            width: first.width(),
            height: first.height(),
            window: (window.width, window.height),
            bins,
            kernel,
            reference,
            scratch: vec![0.0; 4 * hist.len()],
            hist,
            filter,
            model,
            estimates: [[cx, cy]; MAX_ORDER],
            estimates_len: 1,
            search,
            misses: 0,
            last_good: (cx, cy),
            last: Estimate {
                x: cx,
                y: cy,
                vx: 0.0,
                vy: 0.0,
                confidence: 1.0,
                n_eff: config.particles as f32,
                lost: false,
                reacquired: false,
            },
        })
    }

    /// The configuration.
    pub fn config(&self) -> &TrackerConfig {
        &self.config
    }

    /// The fixed window size (width, height).
    pub fn window_size(&self) -> (u32, u32) {
        self.window
    }

    /// The frame size the tracker works on.
    pub fn frame_size(&self) -> (u32, u32) {
        (self.width, self.height)
    }

    /// The last estimate.
    pub fn last(&self) -> &Estimate {
        &self.last
    }

    /// The window at the last estimate, carried over to a frame of
    /// `width × height` (a camera that changed its resolution mid-stream):
    /// centre and size scaled by the ratio of the sizes, kept inside the new
    /// frame and at least [`crate::frame::MIN_WINDOW`] on a side. Start a new
    /// tracker from it on the first frame of the new size.
    ///
    /// ```
    /// use finger_mouse::{Frame, Rect, Tracker, TrackerConfig};
    /// let px: Vec<u8> = (0..64 * 48).flat_map(|_| [200, 25, 35, 255]).collect();
    /// let t = Tracker::new(&Frame::new(&px, 64, 48).unwrap(), Rect::new(10, 10, 14, 14), TrackerConfig::default()).unwrap();
    /// assert_eq!(t.window_in(128, 96).unwrap(), Rect::new(20, 20, 28, 28));
    /// ```
    pub fn window_in(&self, width: u32, height: u32) -> Result<Rect, Error> {
        crate::frame::check_dimensions(width, height)?;
        let (sx, sy) = (
            width as f32 / self.width as f32,
            height as f32 / self.height as f32,
        );
        let min = crate::frame::MIN_WINDOW;
        let w = ((self.window.0 as f32 * sx) as u32).clamp(min.min(width), width);
        let h = ((self.window.1 as f32 * sy) as u32).clamp(min.min(height), height);
        // Pixel centres at integers: the point x maps to (x + ½)·s − ½.
        let cx = (self.last.x + 0.5) * sx - 0.5;
        let cy = (self.last.y + 0.5) * sy - 0.5;
        let r = Rect::centered(cx, cy, w, h);
        Ok(Rect::new(
            r.x.clamp(0, (width - w) as i32),
            r.y.clamp(0, (height - h) as i32),
            w,
            h,
        ))
    }

    /// The particles (empty for mean shift).
    pub fn particles(&self) -> &[Particle] {
        self.filter.as_ref().map_or(&[], |f| f.particles())
    }

    /// The adaptive prior's current segment.
    pub fn segment(&self) -> Segment {
        self.model.segment()
    }

    /// The reference histogram h₀.
    pub fn reference(&self) -> &[f32] {
        self.reference.histogram()
    }

    /// ρ between the reference and the window centred at `(x, y)` of `frame`;
    /// 0 when less than half of the window is inside the frame.
    pub fn rho_at(&mut self, frame: &Frame, x: f32, y: f32) -> f32 {
        let r = Rect::centered(x, y, self.window.0, self.window.1);
        let (rho, inside) = self.reference.rho_of_window(
            frame,
            r.x,
            r.y,
            &self.kernel,
            &self.bins,
            &mut self.scratch,
        );
        // A window mostly off the frame tells too little to be trusted.
        if inside < 0.5 { 0.0 } else { rho }
    }

    /// Tracks the tip into `frame`, which must have the first frame's size.
    ///
    /// With `redetect` on, two steps follow the particle filter's. When no
    /// particle matches well (`search_below`), the whole frame is searched
    /// for the marker. And when the prior predicts a move of more than half
    /// a window this frame and the estimate matches below `accept_above`,
    /// the estimate is taken to lie on a motion-blur smear (the tip smeared
    /// along its motion, about as good a match anywhere along it): it walks
    /// forwards and backwards along the predicted motion in quarter-window
    /// steps while ρ keeps 75 % of its value (at most the predicted move,
    /// and 16 steps, each way), and the estimate and the particles move to
    /// the middle of that stretch, by at most half the predicted move: the
    /// middle of the exposure, which is where the tip is ("blur-fast":
    /// 2.31 → 1.95 px mean error, 2.1 → 0.6 % of frames off).
    pub fn track(&mut self, frame: &Frame) -> Result<Estimate, Error> {
        if (frame.width(), frame.height()) != (self.width, self.height) {
            return Err(Error::FrameSizeChanged {
                expected: (self.width, self.height),
                actual: (frame.width(), frame.height()),
            });
        }
        let (x, y, confidence, n_eff, reacquired, jumped) = if self.filter.is_some() {
            self.step_particle_filter(frame)
        } else {
            let r = mean_shift(
                frame,
                self.last.x,
                self.last.y,
                &self.kernel,
                &self.bins,
                &self.reference,
                &mut self.hist,
                &self.config.mean_shift,
            );
            (r.x, r.y, r.rho, 1.0, false, false)
        };
        // With loss handling on (re-acquisition, particle filters), a match
        // coming out of a streak of misses counts only where skin touches
        // the window: while the tip is away the particles wander, and a red
        // object on the desk would otherwise capture them for good. Captured
        // while lost, they go back to the last good position.
        let skin_rule = self.config.redetect && self.config.require_skin && self.filter.is_some();
        let side = self.window_side();
        let blur = side / (side + libm::hypotf(self.last.vx, self.last.vy));
        let hit = confidence >= self.config.lost_below * blur
            && (self.misses == 0
                || !skin_rule
                || crate::tracking::marker_finder::touches_skin(
                    frame,
                    &Rect::centered(x, y, self.window.0, self.window.1),
                ));
        let mut x = x;
        let mut y = y;
        if hit {
            self.misses = 0;
            self.last_good = (x, y);
        } else {
            self.misses = self.misses.saturating_add(1);
            // A confident match without skin, while lost, is a look-alike
            // (a blurred fingertip matches less well, and keeps its skin).
            if skin_rule
                && confidence >= self.config.accept_above
                && self.misses > self.config.lost_after
                && let Some(mut filter) = self.filter.take()
            {
                (x, y) = self.last_good;
                filter.reset(x, y, self.config.sigma());
                self.keep_in_frame(&mut filter);
                self.filter = Some(filter);
            }
        }
        let lost = self.misses >= self.config.lost_after;
        if self.config.model_update > 0.0 && !lost && confidence >= self.config.update_above {
            let r = Rect::centered(x, y, self.window.0, self.window.1);
            let inside =
                window_histogram_mut(frame, r.x, r.y, &self.kernel, &self.bins, &mut self.hist);
            if inside >= 0.5 {
                let marker = &self.search.ratio;
                self.reference
                    .blend_where(&self.hist, self.config.model_update, |u| marker[u] > 0.5);
            }
        }
        let prev = self.estimates[0];
        let (vx, vy) = if jumped {
            (0.0, 0.0)
        } else {
            (x - prev[0], y - prev[1])
        };
        // After a re-acquisition far from the prediction, the estimated
        // velocity means nothing: the prior starts again from rest. (Not
        // when the tip is merely reported lost: under motion blur ρ stays
        // low while the filter still follows, and dropping the velocity
        // then loses the tip for good; measured on "blur-fast".)
        if jumped {
            self.estimates = [[x, y]; MAX_ORDER];
            self.estimates_len = 1;
            self.model.reset();
        } else {
            self.estimates.copy_within(0..MAX_ORDER - 1, 1);
            self.estimates[0] = [x, y];
            self.estimates_len = (self.estimates_len + 1).min(MAX_ORDER);
        }
        self.model.observe(&self.estimates[..self.estimates_len]);
        self.last = Estimate {
            x,
            y,
            vx,
            vy,
            confidence,
            n_eff,
            lost,
            reacquired,
        };
        Ok(self.last)
    }

    /// The window's mean side, px: the scale of the blur allowances.
    fn window_side(&self) -> f32 {
        0.5 * (self.window.0 + self.window.1) as f32
    }

    /// Clamps the particles to the frame: the state is a window in it.
    fn keep_in_frame(&self, filter: &mut ParticleFilter) {
        filter.clamp((self.width - 1) as f32, (self.height - 1) as f32);
    }

    /// One filter step: `(x, y, ρ, N_eff, re-acquired, jumped)`.
    fn step_particle_filter(&mut self, frame: &Frame) -> (f32, f32, f32, f32, bool, bool) {
        let lambda = self.config.lambda;
        let Some(mut filter) = self.filter.take() else {
            return (self.last.x, self.last.y, 0.0, 1.0, false, false);
        };
        let speed = libm::hypotf(self.last.vx, self.last.vy);
        let sigma = self.config.sigma() + self.config.speed_sigma * speed;
        filter.predict_with_sigma(&self.model, &self.estimates[..self.estimates_len], sigma);
        self.keep_in_frame(&mut filter);
        let mut best_rho = 0.0f32;
        filter.weigh(|x, y| {
            let rho = self.rho_at(frame, x, y);
            best_rho = best_rho.max(rho);
            -lambda * (1.0 - rho)
        });
        let mut reacquired = false;
        let mut jumped = false;
        if self.config.redetect
            && best_rho < self.config.search_below
            && let Some((cx, cy, rho)) = self.reacquire(frame)
            && rho > best_rho
            && rho >= self.config.accept_above
        {
            filter.reset(cx, cy, 0.5 * self.config.sigma());
            self.keep_in_frame(&mut filter);
            filter.weigh(|x, y| -lambda * (1.0 - self.rho_at(frame, x, y)));
            reacquired = true;
            // Found near where the prior expected it (fast or blurred motion
            // that the particles missed): the motion goes on, and so does
            // the estimated velocity. Found elsewhere: a jump or a re-entry.
            let predicted = self.model.predict(&self.estimates[..self.estimates_len]);
            let reach = self.window.0.max(self.window.1) as f32;
            jumped = libm::hypotf(cx - predicted[0], cy - predicted[1]) > reach;
        }
        let (mut x, mut y) = filter.estimate();
        let n_eff = filter.n_eff();
        filter.resample_if_needed();
        let mut confidence = self.rho_at(frame, x, y);
        if self.config.redetect && !reacquired {
            (x, y, confidence) = self.centre_on_smear(frame, &mut filter, x, y, confidence);
        }
        self.filter = Some(filter);
        (x, y, confidence, n_eff, reacquired, jumped)
    }

    /// The centring on a motion-blur smear described at [`Tracker::track`]:
    /// `(x, y, ρ)` after it.
    fn centre_on_smear(
        &mut self,
        frame: &Frame,
        filter: &mut ParticleFilter,
        x: f32,
        y: f32,
        rho: f32,
    ) -> (f32, f32, f32) {
        let side = self.window_side();
        // This frame's motion, as the prior predicts it from the estimates.
        let h = &self.estimates[..self.estimates_len];
        let Some(&last) = h.first() else {
            return (x, y, rho);
        };
        let p = self.model.predict(h);
        let (dx, dy) = (p[0] - last[0], p[1] - last[1]);
        let speed = libm::hypotf(dx, dy);
        if !(speed > 0.5 * side && rho > 0.0 && rho < self.config.accept_above) {
            return (x, y, rho);
        }
        let (ux, uy) = (dx / speed, dy / speed);
        let step = 0.25 * side;
        let reach = (libm::ceilf(speed / step) as i32).min(SMEAR_STEPS);
        let keep = SMEAR_KEEP * rho;
        let mut extent = [0i32; 2];
        for (e, sign) in extent.iter_mut().zip([1.0f32, -1.0]) {
            for k in 1..=reach {
                let d = sign * k as f32 * step;
                if self.rho_at(frame, x + d * ux, y + d * uy) < keep {
                    break;
                }
                *e = k;
            }
        }
        let half = 0.5 * speed;
        let shift = clamp(0.5 * (extent[0] - extent[1]) as f32 * step, -half, half);
        if shift == 0.0 {
            return (x, y, rho);
        }
        filter.translate(shift * ux, shift * uy);
        self.keep_in_frame(filter);
        let (x, y) = (x + shift * ux, y + shift * uy);
        (x, y, self.rho_at(frame, x, y))
    }

    /// Searches the whole frame; returns the best candidate `(x, y, ρ)`.
    fn reacquire(&mut self, frame: &Frame) -> Option<(f32, f32, f32)> {
        let (kw, kh) = self.window;
        self.search.find(frame, &self.bins, kw, kh);
        let step = self.search.step as f32;
        let mut best: Option<(f32, f32, f32)> = None;
        for i in 0..self.search.candidates.len() {
            let (_, gx, gy) = self.search.candidates[i];
            let bw = (kw / self.search.step).max(1) as f32;
            let bh = (kh / self.search.step).max(1) as f32;
            let cx = (gx as f32 + 0.5 * bw) * step;
            let cy = (gy as f32 + 0.5 * bh) * step;
            let r = mean_shift(
                frame,
                cx,
                cy,
                &self.kernel,
                &self.bins,
                &self.reference,
                &mut self.hist,
                &self.config.mean_shift,
            );
            // The marker is on a finger: a candidate that no skin touches
            // (a red object lying on the desk) is not taken.
            let window = Rect::centered(r.x, r.y, kw, kh);
            if self.config.require_skin
                && !crate::tracking::marker_finder::touches_skin(frame, &window)
            {
                continue;
            }
            if best.is_none_or(|b| r.rho > b.2) {
                best = Some((r.x, r.y, r.rho));
            }
        }
        best
    }
}
