//! [`Tracker`]: the one front door over the four methods of the thesis's
//! chapter 4, with the reference colour model, loss detection and
//! re-acquisition.
//!
//! One frame's way through [`Tracker::track`], each stage a function here:
//!
//! 1. **predict**: the particles move by the motion prior
//!    ([`crate::tracking::motion`]) with this frame's σ;
//! 2. **weigh**: each particle by the likelihood of its window
//!    ([`crate::tracking::color`]), less where the window is a look-alike
//!    (`look_alikes.rs`);
//! 3. **recover by re-acquisition**: when no particle matches, the whole
//!    frame is searched (`search.rs`) and a good find, or a streak of the
//!    marker's colour that a fast sweep smears it into, takes the
//!    particles over; a track found by a jump is on trial until it matches
//!    as the tip does at rest, and gives way to a find that does;
//! 4. **estimate**: the weighted mean, resampling, and the centring on a
//!    motion-blur smear (`smear.rs`);
//! 5. **judge the match**: hit, miss, or a look-alike (`loss_detector.rs`:
//!    a confident match without skin while lost, or a match where the
//!    tape's colours stayed while the tape was elsewhere); a re-acquisition
//!    is a hit (the search passes look-alikes over);
//! 6. **recover from a look-alike**: the particles go back to the last good
//!    position;
//! 7. **refine** a hit to the marker's colour centroid (`local_centroid.rs`),
//!    and past the frame's border the part of the marker that it hides
//!    (`border.rs`);
//! 8. **update the models**: the memory of look-alikes (`look_alikes.rs`)
//!    on a hit that is not on trial, the reference colour model
//!    (`color_model.rs`) on a confident hit, and the estimated trajectory
//!    that feeds the prior (`trajectory.rs`).
//!
//! Mean shift takes the place of stages 1–4. The search (3) comes before
//! the estimate (4) because a find replaces the particles the estimate is
//! made from; and the order of the stages is the order of the filter's
//! random draws (predicting, a find's spread, resampling, going back),
//! which the golden test pins.
//!
//! The behaviour constants are in one table, `src/tracking/constants.rs`;
//! the measurements that chose them are in the git history.

mod border;
mod color_model;
mod config;
mod estimate;
mod keep_out;
mod local_centroid;
mod look_alikes;
mod loss_detector;
mod region;
mod search;
mod smear;
mod take_over;
mod tape_share;
mod trajectory;

pub use config::{METHOD_NAMES, Method, TrackerConfig};
pub use estimate::Estimate;
pub(crate) use keep_out::KeepOut;

use crate::error::Error;
use crate::frame::{Frame, Rect};
use crate::tracking::color::PARTICLE_SAMPLES;
use crate::tracking::constants::{CONFIRMED_ABOVE, NEAR};
use crate::tracking::length;
use crate::tracking::motion::{MotionModel, Segment};
use crate::tracking::particle_filter::{Particle, ParticleFilter};
use border::HiddenPart;
use color_model::ColorModel;
use glam::Vec2;
use local_centroid::LocalCentroid;
use look_alikes::LookAlikes;
use loss_detector::{LossDetector, Verdict};
use search::Search;
use take_over::{FindKind, TakeOver, TrackState};
use trajectory::Trajectory;

/// A window centre and how well the window there matches the reference:
/// its Bhattacharyya coefficient ρ (0–1).
#[derive(Debug, Clone, Copy, PartialEq)]
struct Match {
    position: Vec2,
    rho: f32,
}

/// What re-acquisition did this frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Reacquisition {
    /// No search, or nothing found that beats the particles.
    None,
    /// Found near where the prior expected the tip (fast or blurred motion
    /// that the particles missed): the motion goes on, and so does the
    /// estimated velocity.
    OnCourse,
    /// Found elsewhere: a jump or a re-entry. The estimated velocity means
    /// nothing; the prior starts again from rest.
    Jump,
}

/// What stages 1–4 (or mean shift) made of a frame.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Seen {
    at: Match,
    n_eff: f32,
    reacquisition: Reacquisition,
}

/// A fingertip tracker over a sequence of frames of one size.
///
/// # Examples
///
/// ```
/// use finger_mouse::{Frame, Rect, Tracker, TrackerConfig};
/// // A red square on a light desk, moving right by 2 px a frame.
/// let (w, h) = (64u32, 48u32);
/// let draw = |x0: u32| -> Vec<u8> {
///     let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
///     for y in 18..30 {
///         for x in x0..x0 + 12 {
///             let i = ((y * w + x) * 4) as usize;
///             px[i..i + 3].copy_from_slice(&[200, 25, 35]);
///         }
///     }
///     px
/// };
/// let first = draw(10);
/// let mut tracker = Tracker::new(
///     &Frame::new(&first, w, h).unwrap(),
///     Rect::new(9, 17, 14, 14),
///     TrackerConfig::default(),
/// ).unwrap();
/// let mut e = None;
/// for k in 1..10 {
///     let px = draw(10 + 2 * k);
///     e = Some(tracker.track(&Frame::new(&px, w, h).unwrap()).unwrap());
/// }
/// let e = e.unwrap();
/// assert!((e.x - 33.5).abs() < 2.0 && (e.y - 23.5).abs() < 2.0 && !e.lost);
/// ```
#[derive(Debug, Clone)]
pub struct Tracker {
    config: TrackerConfig,
    width: u32,
    height: u32,
    color: ColorModel,
    /// `None` for mean shift.
    filter: Option<ParticleFilter>,
    motion: MotionModel,
    trajectory: Trajectory,
    search: Search,
    centroid: LocalCentroid,
    hidden: HiddenPart,
    loss: LossDetector,
    /// Where the view shows the tape's colours while the tape is elsewhere
    /// (`look_alikes.rs`); `None` but for a particle filter with `redetect`.
    look_alikes: Option<LookAlikes>,
    last: Estimate,
    /// The readable bounds of the frame being tracked (`region.rs`).
    bounds: Rect,
    /// Whether this frame's best particle matched below `search_below`, so
    /// that the next frame reads the whole frame (`region.rs`); true before
    /// the first frame.
    search_needed: bool,
    /// Whether the track is on trial: re-acquired by a jump (or a streak)
    /// at a ρ below [`CONFIRMED_ABOVE`], or lost, and no particle
    /// has matched at that level since. On trial, the whole frame is
    /// searched every frame, and a find at that level elsewhere, or
    /// matching much better beside them, takes the particles over
    /// ([`TakeOver`]): a red object taken while the tip
    /// was out of view gives way to the tip when it comes back.
    on_trial: bool,
    /// The other marker's window, for this `track` only (`keep_out.rs`):
    /// always `None` outside a [`HandTracker`]'s call.
    ///
    /// [`HandTracker`]: crate::tracking::hand::HandTracker
    keep_out: Option<KeepOut>,
}

impl Tracker {
    /// Starts tracking the marker inside `window` of `first`: its
    /// kernel-weighted histogram becomes the reference model, and the window
    /// size stays fixed from then on (thesis ch. 4.1).
    ///
    /// # Errors
    ///
    /// [`TrackerConfig::validate`]'s; [`Error::WindowTooSmall`] or
    /// [`Error::WindowOutsideFrame`] for a bad `window`; and
    /// [`Error::EmptyReference`] when the window shows no colour to track.
    pub fn new(first: &Frame, window: Rect, config: TrackerConfig) -> Result<Self, Error> {
        config.validate()?;
        window.check_inside(first.width(), first.height())?;
        let color = ColorModel::new(first, window, config.color)?;
        let search = Search::new(first, window, color.reference(), color.bins());
        let centroid = LocalCentroid::new(first, window, color.reference(), color.bins());
        let hidden = HiddenPart::new(first, window, &centroid);
        let look_alikes = (config.redetect && config.method.is_particle_filter())
            .then(|| LookAlikes::new(first, window, color.bins()));
        let (cx, cy) = window.center();
        let start = Vec2::new(cx, cy);
        let filter = if config.method.is_particle_filter() {
            Some(ParticleFilter::new(
                config.filter_config(),
                config.seed,
                start,
            )?)
        } else {
            None
        };
        Ok(Tracker {
            width: first.width(),
            height: first.height(),
            color,
            filter,
            motion: MotionModel::new(config.prior()),
            trajectory: Trajectory::starting_at(start),
            search,
            centroid,
            hidden,
            loss: LossDetector::new(&config, start),
            look_alikes,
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
            bounds: Rect::new(0, 0, first.width(), first.height()),
            search_needed: true,
            on_trial: false,
            keep_out: None,
            config,
        })
    }

    /// The configuration.
    pub fn config(&self) -> &TrackerConfig {
        &self.config
    }

    /// The fixed window size (width, height).
    pub fn window_size(&self) -> (u32, u32) {
        self.color.window()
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
    ///
    /// # Errors
    ///
    /// [`Error::Dimensions`] when `width × height` is not a frame size.
    pub fn window_in(&self, width: u32, height: u32) -> Result<Rect, Error> {
        crate::frame::check_dimensions(width, height)?;
        let scale = Vec2::new(
            width as f32 / self.width as f32,
            height as f32 / self.height as f32,
        );
        let min = crate::frame::MIN_WINDOW;
        let (ww, wh) = self.color.window();
        let w = ((ww as f32 * scale.x) as u32).clamp(min.min(width), width);
        let h = ((wh as f32 * scale.y) as u32).clamp(min.min(height), height);
        // Pixel centres at integers: the point x maps to (x + ½)·s − ½.
        let c = (self.last.position() + 0.5) * scale - 0.5;
        let r = Rect::centered(c.x, c.y, w, h);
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
        self.motion.segment()
    }

    /// The reference histogram h₀.
    pub fn reference(&self) -> &[f32] {
        self.color.reference().histogram()
    }

    /// How far the marker's colour reaches from the last estimate along
    /// `direction` (any length but 0) and against it, px: their sum is the
    /// marker's size along that line (the tape's width across it, its
    /// length along it, its chord at any angle). Read from `frame`, the
    /// frame last tracked, within the pixels that track read
    /// ([`Self::next_region`] as it was before), to where the marker's
    /// weight falls below an even mixture of tape and surroundings, a
    /// fraction of a pixel at any angle. The pinch gestures divide the
    /// tips' distance by the markers' sizes along the line between them
    /// (issue 28), which stay the same at every angle, where the window's
    /// width does not. `None` when the marker's colour is not at the
    /// estimate, the line leaves those pixels (or a window's side) before
    /// the marker ends, or `direction` is 0 or not finite.
    ///
    /// ```
    /// use finger_mouse::{Frame, Rect, Tracker, TrackerConfig};
    /// use glam::Vec2;
    /// // A red 12 × 6 bar on grey, centred at (20.5, 15.5).
    /// let (w, h) = (40u32, 32u32);
    /// let px: Vec<u8> = (0..w * h)
    ///     .flat_map(|i| {
    ///         let (x, y) = (i % w, i / w);
    ///         let bar = (15..27).contains(&x) && (13..19).contains(&y);
    ///         if bar { [200, 25, 35, 255] } else { [120, 120, 120, 255] }
    ///     })
    ///     .collect();
    /// let frame = Frame::new(&px, w, h).unwrap();
    /// let t = Tracker::new(&frame, Rect::new(13, 9, 16, 14), TrackerConfig::default()).unwrap();
    /// let (right, left) = t.reach_along(&frame, Vec2::X).unwrap();
    /// let (down, up) = t.reach_along(&frame, Vec2::Y).unwrap();
    /// assert!((right + left - 12.0).abs() < 0.5 && (down + up - 6.0).abs() < 0.5);
    /// assert!((right - left).abs() < 0.5, "the estimate is the bar's centre");
    /// ```
    pub fn reach_along(&self, frame: &Frame, direction: Vec2) -> Option<(f32, f32)> {
        let u = direction.try_normalize()?;
        let frame = frame.with_bounds(self.bounds);
        self.centroid.reaches(&frame, self.last.position(), u)
    }

    /// Of the tape's colours that the window centred at `(x, y)` of `frame`
    /// shows, the share that stayed there while the tape was elsewhere
    /// (`look_alikes.rs`): near 1 on lips or a shirt of the tape's colour,
    /// near 0 on the tape; from 0.5 the tracker takes the window for a
    /// look-alike. Always 0 but for a particle filter with `redetect`.
    pub fn look_alike_share(&self, frame: &Frame, x: f32, y: f32) -> f32 {
        self.look_alikes
            .as_ref()
            .map_or(0.0, |l| l.share(frame, self.color.bins(), Vec2::new(x, y)))
    }

    /// ρ between the reference and the window centred at `(x, y)` of `frame`;
    /// 0 when less than half of the window is inside the frame.
    pub fn rho_at(&mut self, frame: &Frame, x: f32, y: f32) -> f32 {
        self.color.rho_at(frame, Vec2::new(x, y))
    }

    /// Tracks the tip into `frame`, which must have the first frame's size:
    /// the stages of the [module](crate::tracking::tracker) in turn. It
    /// reads only the pixels of [`next_region`](Self::next_region) (as it
    /// was before the call) that lie in the frame's readable bounds.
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
    ///
    /// # Errors
    ///
    /// [`Error::FrameSizeChanged`] when `frame` is not of the first frame's
    /// size; the tracker is then unchanged.
    pub fn track(&mut self, frame: &Frame) -> Result<Estimate, Error> {
        if (frame.width(), frame.height()) != (self.width, self.height) {
            return Err(Error::FrameSizeChanged {
                expected: (self.width, self.height),
                actual: (frame.width(), frame.height()),
            });
        }
        let frame = &self.confine(frame);
        let mut filter = self.filter.take();
        let seen = match filter.as_mut() {
            Some(filter) => {
                self.predict(filter);
                let best_rho = self.weigh(frame, filter);
                self.on_trial &= best_rho < self.confirmed_above();
                self.search_needed =
                    self.config.redetect && (best_rho < self.config.search_below || self.on_trial);
                let reacquisition = self.reacquire(frame, filter, best_rho);
                self.estimate(frame, filter, reacquisition)
            }
            None => self.mean_shift(frame),
        };
        let verdict = self.judge(frame, seen.at, seen.reacquisition);
        // Whatever the tracker finds after a loss is on trial too.
        self.on_trial |= self.loss.is_lost();
        let at = match (verdict, filter.as_mut()) {
            (Verdict::LookAlike, Some(filter)) => self.return_to_last_good(filter, seen.at),
            (Verdict::Hit, filter) => self.refine(frame, filter, seen.at),
            _ => seen.at,
        };
        self.filter = filter;
        // Learnt from a confirmed track only: one on trial may be on a look-alike not yet known.
        if verdict == Verdict::Hit
            && !self.on_trial
            && let Some(looks) = self.look_alikes.as_mut()
        {
            looks.observe(
                frame,
                self.color.bins(),
                self.trajectory.latest(),
                at.position,
            );
        }
        self.update_reference(frame, at);
        Ok(self.update_motion(seen, at))
    }

    /// Stage 1, predict: every particle moves by the prior from the
    /// estimated trajectory, with this frame's σ, `sigma + speed_sigma ·
    /// |v̂|`, and stays in the frame.
    fn predict(&self, filter: &mut ParticleFilter) {
        let sigma = self.predicted_sigma();
        filter.predict_with_sigma(&self.motion, self.trajectory.as_slice(), sigma);
        self.keep_in_frame(filter);
    }

    /// Stage 2, weigh: every particle by the likelihood `exp(−λ(1 − ρ))` of
    /// its window (eqs. 3.11–3.12). Returns the best particle's ρ.
    fn weigh(&mut self, frame: &Frame, filter: &mut ParticleFilter) -> f32 {
        let lambda = self.config.lambda;
        let (keep_out, half) = (self.keep_out, self.half_window());
        if let Some(area) = windows_box(filter.particles(), self.color.window()) {
            let limit = filter.particles().len() * PARTICLE_SAMPLES as usize;
            self.color.prepare_particles(frame, area, limit);
        }
        let (color, looks) = (&mut self.color, self.look_alikes.as_ref());
        let mut best_rho = 0.0f32;
        filter.weigh(|p| {
            let rho = color.particle_rho_at(frame, p);
            let penalty = looks.map_or(0.0, |l| l.penalty(frame, color.bins(), p))
                + keep_out.map_or(0.0, |k| k.penalty(p, half));
            best_rho = best_rho.max(rho - penalty);
            -lambda * (1.0 - rho + penalty)
        });
        best_rho
    }

    /// Stage 3, recover by re-acquisition: with `redetect` on, when no
    /// particle matches well (`best_rho` below `search_below`) or the track
    /// is on trial, the whole frame is searched ([`Search::reacquire`]), and
    /// a find that is the marker ([`search::Find::is_marker`]: at least
    /// `accept_above`, or a motion-blurred streak of its colour) takes the
    /// particles over (spread by σ/2, weighed again) by one decision over
    /// the kind of find and the state of the track ([`TakeOver`]). A streak
    /// is judged at its centre ([`Search::streak_centre`]), against the
    /// window at the particles' mean. Never onto a look-alike, nor onto the
    /// other marker.
    fn reacquire(
        &mut self,
        frame: &Frame,
        filter: &mut ParticleFilter,
        best_rho: f32,
    ) -> Reacquisition {
        let lost_them = best_rho < self.config.search_below;
        if !(self.config.redetect && (lost_them || self.on_trial)) {
            return Reacquisition::None;
        }
        // The tip is most likely about where it was: the window there is
        // a candidate too.
        let near = Some((self.trajectory.latest(), NEAR * self.color.window_reach()));
        let Some(found) = self.search.reacquire(
            frame,
            &mut self.color,
            &self.config.mean_shift,
            search::FindRules {
                require_skin: self.config.require_skin,
                accept_above: self.config.accept_above,
                look_alikes: self.look_alikes.as_ref(),
            },
            near,
        ) else {
            return Reacquisition::None;
        };
        let kind = if found.is_streak(self.config.accept_above) {
            FindKind::Streak
        } else if found.is_marker(self.config.accept_above) {
            FindKind::Match
        } else {
            return Reacquisition::None;
        };
        if let Some(k) = self.keep_out
            && k.claims(found.at.position, self.half_window())
        {
            return Reacquisition::None;
        }
        let state = match (lost_them, self.loss.is_lost()) {
            (false, _) => TrackState::OnTrial,
            (true, false) => TrackState::Slipping,
            (true, true) => TrackState::Lost,
        };
        let estimate = filter.estimate();
        let mut found = found.at;
        let rival = match kind {
            FindKind::Match => best_rho,
            // Never taken (a streak confirms nothing): not centred.
            FindKind::Streak if state == TrackState::OnTrial => best_rho,
            FindKind::Streak => {
                found.position =
                    self.search
                        .streak_centre(frame, self.color.bins(), found.position);
                self.color.rho_at(frame, estimate)
            }
        };
        let take_over = TakeOver {
            kind,
            state,
            rho: found.rho,
            away: length(found.position - estimate),
            reach: self.color.window_reach(),
            rival,
        };
        // The search passed over look-alikes at the find; a streak's centre
        // lies elsewhere.
        if !take_over.holds(self.confirmed_above())
            || (kind == FindKind::Streak && self.on_look_alike(frame, found.position))
        {
            return Reacquisition::None;
        }
        let confirmed = found.rho >= self.confirmed_above();
        filter.reset(found.position, 0.5 * self.config.sigma());
        self.keep_in_frame(filter);
        self.weigh(frame, filter);
        let predicted = self.motion.predict(self.trajectory.as_slice());
        if length(found.position - predicted) > take_over.reach {
            self.on_trial = !confirmed;
            Reacquisition::Jump
        } else {
            Reacquisition::OnCourse
        }
    }

    /// Whether the window centred at `position` of `frame` is a look-alike
    /// (`look_alikes.rs`); never without the memory.
    fn on_look_alike(&self, frame: &Frame, position: Vec2) -> bool {
        self.look_alikes
            .as_ref()
            .is_some_and(|l| l.holds(frame, self.color.bins(), position))
    }

    /// ρ at which a track is no longer on trial ([`CONFIRMED_ABOVE`],
    /// or `accept_above` if higher).
    fn confirmed_above(&self) -> f32 {
        CONFIRMED_ABOVE.max(self.config.accept_above)
    }

    /// Stage 4, estimate: the particles' weighted mean (eq. 3.14) and ρ
    /// there, `N_eff`, resampling when `N_eff` is low; then, with
    /// `redetect` on and nothing re-acquired, the centring on a motion-blur
    /// smear.
    fn estimate(
        &mut self,
        frame: &Frame,
        filter: &mut ParticleFilter,
        reacquisition: Reacquisition,
    ) -> Seen {
        let mean = filter.estimate();
        let n_eff = filter.n_eff();
        filter.resample_if_needed();
        let mut at = Match {
            position: mean,
            rho: self.color.rho_at(frame, mean),
        };
        if self.config.redetect && reacquisition == Reacquisition::None {
            at = self.centre_on_smear(frame, filter, at);
        }
        Seen {
            at,
            n_eff,
            reacquisition,
        }
    }

    /// The centring on a motion-blur smear ([`smear::smear_shift`]) along
    /// this frame's motion as the prior predicts it: the estimate and the
    /// particles move by the same shift.
    fn centre_on_smear(&mut self, frame: &Frame, filter: &mut ParticleFilter, at: Match) -> Match {
        let motion = self.motion.predict(self.trajectory.as_slice()) - self.trajectory.latest();
        let side = self.color.window_side();
        let color = &mut self.color;
        let rho_at = |p| color.rho_at(frame, p);
        let Some(shift) = smear::smear_shift(at, motion, side, self.config.accept_above, rho_at)
        else {
            return at;
        };
        filter.translate(shift);
        self.keep_in_frame(filter);
        let position = at.position + shift;
        Match {
            position,
            rho: self.color.rho_at(frame, position),
        }
    }

    /// Stages 1–4 for mean shift: mean shift from the last estimate.
    fn mean_shift(&mut self, frame: &Frame) -> Seen {
        let r = self
            .color
            .mean_shift(frame, self.last.position(), &self.config.mean_shift);
        Seen {
            at: Match {
                position: r.position(),
                rho: r.rho,
            },
            n_eff: 1.0,
            reacquisition: Reacquisition::None,
        }
    }

    /// Stage 5, judge the match ([`LossDetector::judge`]), at the speed of
    /// the last estimate. A re-acquisition is a hit
    /// ([`LossDetector::found`]): the search has judged it already, by its
    /// match or by its streak of marker colour, and with skin around it
    /// when that is required; a streak matches too little for the judge,
    /// and the tip would stay reported lost while it sweeps across the
    /// frame in view.
    fn judge(&mut self, frame: &Frame, at: Match, reacquisition: Reacquisition) -> Verdict {
        if reacquisition != Reacquisition::None {
            return self.loss.found(at.position);
        }
        let speed = length(self.last.velocity());
        let side = self.color.window_side();
        let look_alike = self.on_look_alike(frame, at.position);
        let (color, ratio) = (&self.color, self.search.marker_ratio());
        self.loss.judge(at, speed, side, look_alike, || {
            color.skin_or_border(frame, at.position, ratio)
        })
    }

    /// Stage 6, recover from a look-alike: the particles go back to the last
    /// good position (spread by σ), and so does the estimate; its ρ stays
    /// that of the look-alike.
    fn return_to_last_good(&self, filter: &mut ParticleFilter, at: Match) -> Match {
        let position = self.loss.last_good();
        filter.reset(position, self.config.sigma());
        self.keep_in_frame(filter);
        Match { position, ..at }
    }

    /// Stage 7, refine: with `refine` above 0, a matched estimate moves to
    /// the marker's colour centroid in a window around it
    /// ([`TrackerConfig::refine`] iterations), and the particles move with
    /// it, so that the prior and the next frame start from the refined
    /// position. A window with no marker colour keeps the estimate. Along
    /// this frame's move (the unrefined estimate's from the last), the
    /// window reaches further, over the motion-blurred smear
    /// ([`BLUR_REACH`](crate::tracking::constants::BLUR_REACH)). Where the
    /// frame's border cuts the window, the centroid is that of the part in
    /// view, and the estimate moves on across the border to the centre of
    /// the whole marker ([`HiddenPart::centre`]).
    fn refine(&mut self, frame: &Frame, filter: Option<&mut ParticleFilter>, at: Match) -> Match {
        if self.config.refine == 0 {
            return at;
        }
        let motion = at.position - self.trajectory.latest();
        let Some(seen) = self
            .centroid
            .refine(frame, at.position, self.config.refine, motion)
        else {
            return at;
        };
        let position = self.hidden.centre(frame, seen, &self.centroid);
        // Beside lips or a shirt of the tape's colours, the centroid of
        // those colours may lie on them: the match stays as it was judged.
        if self.on_look_alike(frame, position) {
            return at;
        }
        if let Some(filter) = filter {
            filter.translate(position - at.position);
            self.keep_in_frame(filter);
        }
        Match {
            position,
            rho: self.color.rho_at(frame, position),
        }
    }

    /// Stage 8a, update the reference model: with `model_update` above 0,
    /// on a frame that is not lost and matches at least `update_above`, the
    /// model's marker colours move towards the window's
    /// ([`TrackerConfig::model_update`]).
    fn update_reference(&mut self, frame: &Frame, at: Match) {
        let rate = self.config.model_update;
        if rate > 0.0 && !self.loss.is_lost() && at.rho >= self.config.update_above {
            self.color
                .blend_towards(frame, at.position, rate, self.search.marker_ratio());
        }
    }

    /// Stage 8b, update the motion model: the estimate joins the estimated
    /// trajectory, the turning-point detector sees it, and it becomes the
    /// last estimate. After a jump the trajectory starts again and the
    /// prior from rest; not when the tip is merely reported lost: under
    /// motion blur ρ stays low while the filter still follows, and
    /// dropping the velocity then loses the tip for good ("blur-fast").
    fn update_motion(&mut self, seen: Seen, at: Match) -> Estimate {
        let jumped = seen.reacquisition == Reacquisition::Jump;
        let velocity = if jumped {
            Vec2::ZERO
        } else {
            at.position - self.trajectory.latest()
        };
        if jumped {
            self.trajectory = Trajectory::starting_at(at.position);
            self.motion.reset();
        } else {
            self.trajectory.push(at.position);
        }
        self.motion.observe(self.trajectory.as_slice());
        self.last = Estimate {
            x: at.position.x,
            y: at.position.y,
            vx: velocity.x,
            vy: velocity.y,
            confidence: at.rho,
            n_eff: seen.n_eff,
            lost: self.loss.is_lost(),
            reacquired: seen.reacquisition != Reacquisition::None,
        };
        self.last
    }

    /// Clamps the particles to the frame (the state is a window in it), and
    /// inside a region to where their windows stay in it (`region.rs`).
    fn keep_in_frame(&self, filter: &mut ParticleFilter) {
        let (min, max) = self.centre_limits();
        filter.clamp(min, max);
    }
}

/// The box that the windows of `window` pixels centred on the particles
/// cover; `None` when a particle is not finite.
fn windows_box(particles: &[Particle], window: (u32, u32)) -> Option<Rect> {
    let (mut lo, mut hi) = (Vec2::splat(f32::INFINITY), Vec2::splat(f32::NEG_INFINITY));
    for p in particles {
        lo = lo.min(p.position());
        hi = hi.max(p.position());
    }
    // Rect::centered rounds a centre to the nearest pixel: one more each side.
    let half = 0.5 * Vec2::new(window.0 as f32, window.1 as f32) + 1.0;
    let (lo, hi) = (lo - half, hi + half);
    if !(lo.is_finite() && hi.is_finite()) {
        return None;
    }
    let limit = |v: f32| v.clamp(-1.0e9, 1.0e9) as i64;
    let (x0, y0) = (limit(lo.x.floor()), limit(lo.y.floor()));
    let (x1, y1) = (limit(hi.x.ceil()) + 1, limit(hi.y.ceil()) + 1);
    let side = |a: i64, b: i64| (b - a).clamp(0, u32::MAX as i64) as u32;
    Some(Rect::new(
        x0.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
        y0.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
        side(x0, x1),
        side(y0, y1),
    ))
}

#[cfg(test)]
mod tests;
