//! The pointer: fingertip positions in, a page cursor and dwell clicks out.
//!
//! [`Pointer`] turns the tracker's fingertip position (camera pixels, once per
//! camera frame) into a cursor position on the page (CSS pixels). It is pure:
//! time is passed in as milliseconds, so every behaviour is frame-rate
//! independent where it should be and testable without a clock.
//!
//! # Coordinates
//!
//! * **Camera**: the tracker's coordinates (see [`crate::frame`]): pixel
//!   centres at whole numbers, so the tip of a `cameraWidth`-wide frame lies
//!   in `0..=cameraWidth - 1`. A [`Region`] `{x, y, width, height}` is the
//!   closed rectangle `[x, x + width] × [y, y + height]`; a tip on its border
//!   is inside. No region (`valid_region: None`) means the whole frame,
//!   `Region::new(0, 0, cameraWidth - 1, cameraHeight - 1)`.
//! * **Page**: CSS pixels from the page's top-left. The cursor is always
//!   clamped to `[0, pageWidth - 1] × [0, pageHeight - 1]`, so it is always
//!   over a pixel of the page (a hit test at the cursor never falls outside).
//! * **Mirror**: `mirror: true` means the page's x direction is the opposite of
//!   the camera's: `x_page` grows when `x_camera` shrinks. Use it for a
//!   user-facing camera, which sees the user's right hand side on the left of
//!   its image; with mirroring, moving the finger to the user's right moves the
//!   cursor right. The y axis is never flipped.
//!
//! # What one update does
//!
//! 1. **Time.** The elapsed time `dt` is `t_ms` minus the previous update's
//!    `t_ms`. A non-finite `t_ms` counts as no time passing. Time going
//!    backwards, or a gap longer than [`MAX_FRAME_GAP_MS`], interrupts
//!    tracking (as if the tip had been lost for a moment: history, filters,
//!    stability and dwell restart) and counts as no time passing.
//! 2. **Pause.** While paused nothing moves and nothing clicks
//!    ([`PointerStatus::Paused`]).
//! 3. **Tip.** A tip with a non-finite coordinate is no tip. No tip:
//!    [`PointerStatus::Lost`], the cursor stays put, the history, the filter,
//!    the stability timer and the dwell timer restart. A finite tip far off
//!    the frame is clamped to within one frame size of it (so a wild value
//!    cannot overflow anything; it is outside the region anyway).
//! 4. **Smoothing.** If [`PointerConfig::one_euro`] is set, the tip goes
//!    through a [`OneEuroFilter`] per axis, in camera pixels, with the real
//!    elapsed time. Everything below sees the filtered tip.
//! 5. **Valid region.** A tip outside the region gives
//!    [`PointerStatus::OutsideRegion`]: the cursor does not move and the
//!    history restarts, so the jump of coming back in never moves the cursor.
//! 6. **Mapping** (below), then **dwell** (see [`DwellConfig`]).
//!
//! # The thesis rule (`Mapping::Relative`, the default; Zhu 2011, ch. 4.2.3)
//!
//! The pointer keeps the last `N = average_frames` inter-frame displacements
//! `d_i = p_i − p_{i−1}` of the tip, counted only between consecutive updates
//! whose tips were both inside the region (the first tip after a restart
//! contributes `d = 0`). The **averaged displacement** is their sum divided by
//! `N` (always `N`, so right after a restart it ramps up), which is
//! `(p_t − p_{t−N}) / N` during continuous tracking. If its length is below
//! [`PointerConfig::dead_zone`] (camera px), the cursor does not move
//! ([`PointerStatus::Still`]) and that displacement is dropped; otherwise the
//! cursor moves by the averaged displacement times the gain:
//!
//! ```text
//! Δpage = gain · accel(speed) · scale · (±avg_dx, avg_dy),   scale = (pageWidth − 1) / region.width
//! ```
//!
//! (`−` on x when mirrored). `gain` is dimensionless: with `gain = 1` a sweep
//! across the valid region's width moves the cursor exactly across the page,
//! whatever the page size, and the same scale is used on both axes so that a
//! circle stays a circle. A step of `S` camera px is therefore spread over `N`
//! updates, `gain · scale · S / N` each (if `S / N` clears the dead zone): the
//! cursor finishes the step `N − 1` updates after the one that saw it. The
//! dead zone is a per-frame displacement, as in the thesis; it is there to
//! swallow tracker jitter, whose size does not depend on the frame rate, but it
//! also swallows motion slower than `dead_zone` px per frame.
//!
//! `accel` is 1 unless [`PointerConfig::acceleration`] is set; `speed` is the
//! length of the summed displacements over the summed elapsed times of the
//! same `N` updates, in camera px per second.
//!
//! # Absolute mapping (`Mapping::Absolute`)
//!
//! The mean of the last (up to) `N` tip positions inside the region is mapped
//! linearly from the region onto the page: the region's top-left corner goes
//! to `(0, 0)` (to `(pageWidth − 1, 0)` mirrored), its bottom-right corner to
//! `(pageWidth − 1, pageHeight − 1)` (`(0, pageHeight − 1)` mirrored). The dead
//! zone acts as hysteresis: the cursor only moves when that mean is at least
//! `dead_zone` camera px from the mean that last moved it. Acceleration does
//! not apply.
//!
//! # Cost
//!
//! The history holds `N` samples in a buffer allocated by [`Pointer::new`]
//! (and by [`Pointer::set_config`] when `N` changes); [`Pointer::update`]
//! never allocates and does `O(N)` arithmetic.

use crate::error::{Error, check_range};
use crate::num::clamp;
use std::f64::consts::PI;

/// Largest [`PointerConfig::average_frames`] accepted (64).
pub const MAX_AVERAGE_FRAMES: usize = 64;

/// Updates more than this many milliseconds apart (500) are not continuous
/// tracking: the pointer restarts its history as after a lost tip.
pub const MAX_FRAME_GAP_MS: f64 = 500.0;

/// Largest page side accepted, in CSS pixels (1 000 000).
pub const MAX_PAGE_SIZE: f32 = 1.0e6;

/// How the fingertip position becomes a cursor position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mapping {
    /// Like a mouse: the cursor moves by the tip's averaged displacement
    /// (the thesis rule, see the [module docs](self)).
    #[default]
    Relative,
    /// Like a touch screen: the valid region maps onto the page.
    Absolute,
}

/// A rectangle of the camera image, `[x, x + width] × [y, y + height]`, in
/// camera pixels (pixel centres at whole numbers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// Left edge.
    pub x: f32,
    /// Top edge.
    pub y: f32,
    /// Width, at least 1.
    pub width: f32,
    /// Height, at least 1.
    pub height: f32,
}

impl Region {
    /// A region from its top-left corner and size.
    pub const fn new(x: f32, y: f32, width: f32, height: f32) -> Self {
        Region {
            x,
            y,
            width,
            height,
        }
    }

    /// Whether `(x, y)` lies in the region, border included.
    ///
    /// ```
    /// use finger_mouse::Region;
    /// let r = Region::new(10.0, 20.0, 100.0, 50.0);
    /// assert!(r.contains(10.0, 70.0) && r.contains(110.0, 20.0));
    /// assert!(!r.contains(9.9, 30.0) && !r.contains(f32::NAN, 30.0));
    /// ```
    pub fn contains(&self, x: f32, y: f32) -> bool {
        x >= self.x && x <= self.x + self.width && y >= self.y && y <= self.y + self.height
    }
}

/// Parameters of the one-euro filter (Casiez, Roussel & Vogel, CHI 2012).
///
/// Defaults: `min_cutoff = 1.0` Hz, `beta = 0.01`, `d_cutoff = 1.0` Hz. In the
/// pointer the filter runs on the tip in camera pixels, so `beta` is per
/// camera pixel per second: at 300 px/s the cut-off rises to 1 + 0.01 · 300 =
/// 4 Hz.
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
            beta: 0.01,
            d_cutoff: 1.0,
        }
    }
}

impl OneEuroConfig {
    /// Checks every field; errors name it as `oneEuro.minCutoff` etc.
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

/// Pointer acceleration for [`Mapping::Relative`]: the gain is multiplied by
/// a factor that rises smoothly (a logistic curve) from `slow_factor` at low
/// speed to `fast_factor` at high speed, centred on `mid_speed`:
///
/// ```text
/// factor(v) = slow + (fast − slow) / (1 + exp(−(v − mid_speed) / speed_width))
/// ```
///
/// with `v` the tip's speed in camera px per second. Defaults: `slow_factor =
/// 0.6`, `fast_factor = 2.0`, `mid_speed = 200` px/s, `speed_width = 60` px/s.
/// Since `fast_factor ≥ slow_factor` is required, the factor never decreases
/// with speed.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AccelerationConfig {
    /// Factor for slow motion (`acceleration.slowFactor`, > 0, ≤ 100).
    pub slow_factor: f32,
    /// Factor for fast motion (`acceleration.fastFactor`, ≥ `slow_factor`,
    /// ≤ 100).
    pub fast_factor: f32,
    /// Speed half-way between the two, camera px/s
    /// (`acceleration.midSpeed`, ≥ 0).
    pub mid_speed: f32,
    /// Width of the transition, camera px/s (`acceleration.speedWidth`, > 0).
    pub speed_width: f32,
}

impl Default for AccelerationConfig {
    fn default() -> Self {
        AccelerationConfig {
            slow_factor: 0.6,
            fast_factor: 2.0,
            mid_speed: 200.0,
            speed_width: 60.0,
        }
    }
}

impl AccelerationConfig {
    /// The gain factor at `speed` camera px/s. A NaN speed counts as 0.
    ///
    /// ```
    /// use finger_mouse::AccelerationConfig;
    /// let a = AccelerationConfig::default();
    /// assert!((a.factor(200.0) - 1.3).abs() < 1e-6); // half-way
    /// assert!(a.factor(0.0) < a.factor(100.0) && a.factor(100.0) < a.factor(1000.0));
    /// ```
    pub fn factor(&self, speed: f32) -> f32 {
        let v = if speed.is_nan() { 0.0 } else { speed as f64 };
        let z = (v - self.mid_speed as f64) / self.speed_width as f64;
        let s = 1.0 / (1.0 + (-z).exp());
        let s = if s.is_nan() { 0.0 } else { s };
        let lo = self.slow_factor as f64;
        let hi = self.fast_factor as f64;
        (lo + (hi - lo) * s) as f32
    }

    /// Checks every field; errors name it as `acceleration.slowFactor` etc.
    pub fn validate(&self) -> Result<(), Error> {
        check_f32(
            "acceleration.slowFactor",
            self.slow_factor,
            self.slow_factor > 0.0 && self.slow_factor <= 100.0,
            "a number greater than 0 and at most 100",
        )?;
        check_f32(
            "acceleration.fastFactor",
            self.fast_factor,
            self.fast_factor >= self.slow_factor && self.fast_factor <= 100.0,
            "a number at least acceleration.slowFactor and at most 100",
        )?;
        check_f32(
            "acceleration.midSpeed",
            self.mid_speed,
            self.mid_speed >= 0.0 && self.mid_speed <= 1.0e6,
            "a speed in camera px/s from 0 to 1000000",
        )?;
        check_f32(
            "acceleration.speedWidth",
            self.speed_width,
            self.speed_width > 0.0 && self.speed_width <= 1.0e6,
            "a speed in camera px/s greater than 0 and at most 1000000",
        )
    }
}

/// Dwell clicking: a click when the fingertip holds still, within `radius`
/// page px, for `time_ms`; the click lands where the cursor is.
///
/// Stillness is judged on where the fingertip points, not on the cursor: the
/// mean tip of the averaging window mapped to page px with the mapping's
/// page-px-per-camera-px, *before* the dead zone. The dead zone holds the
/// cursor still while a finger crawls slowly across a target; judged on the
/// cursor, such a crawl would fill the ring and click (measured by
/// `finger-mouse eval-pointer`: 6 false clicks per minute of motion).
///
/// Rules, exactly:
/// * A dwell starts at the pointed-at position (its anchor). While it stays
///   within `radius` page px of the anchor, the elapsed time of each update
///   is added to the dwell time; when it goes further, a new dwell starts at
///   the new position.
/// * Dwell time only counts while tracking is stable: after `stable_ms` of
///   continuous tracking (tip seen on every update, not paused, no time jump;
///   time outside the valid region counts as tracking). So the earliest click
///   after the tip appears is `stable_ms + time_ms` later.
/// * When the dwell time reaches `time_ms` the update reports `click: true`
///   (with `dwell_progress = 1`). **Exactly one click per dwell**: the next
///   click needs the *cursor* to leave the radius around where it clicked
///   (arming a new dwell) *and*
///   `cooldown_ms` to have passed since the click (a full ring waits for the
///   cooldown). Staying put never clicks twice; to click the same spot again,
///   move out and back.
/// * No dwell time counts, and the progress is 0, while the tip is lost,
///   outside the region, or the pointer is paused; the dwell time restarts
///   from 0 afterwards (the anchor is kept, so a click then a loss then a
///   return to the same spot does not click again).
///
/// `dwell_progress` is the dwell time over `time_ms`, 0..=1 (0 after a click
/// until a new dwell starts), for drawing a ring.
///
/// Defaults: `time_ms = 1000`, `radius = 25` page px, `cooldown_ms = 500`,
/// `stable_ms = 500`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DwellConfig {
    /// How long the cursor must stay, ms (`dwell.timeMs`, > 0).
    pub time_ms: f64,
    /// How far it may wander, page px (`dwell.radius`, > 0).
    pub radius: f32,
    /// Least time between two clicks, ms (`dwell.cooldownMs`, ≥ 0).
    pub cooldown_ms: f64,
    /// Continuous tracking needed before dwell time counts, ms
    /// (`dwell.stableMs`, ≥ 0).
    pub stable_ms: f64,
}

impl Default for DwellConfig {
    fn default() -> Self {
        DwellConfig {
            time_ms: 1000.0,
            radius: 25.0,
            cooldown_ms: 500.0,
            stable_ms: 500.0,
        }
    }
}

impl DwellConfig {
    /// Checks every field; errors name it as `dwell.timeMs` etc.
    pub fn validate(&self) -> Result<(), Error> {
        const MS: &str = "a time in ms from 0 to 600000";
        check_f64(
            "dwell.timeMs",
            self.time_ms,
            self.time_ms > 0.0 && self.time_ms <= 600_000.0,
            "a time in ms greater than 0 and at most 600000",
        )?;
        check_f32(
            "dwell.radius",
            self.radius,
            self.radius > 0.0 && self.radius <= MAX_PAGE_SIZE,
            "a distance in page px greater than 0 and at most 1000000",
        )?;
        check_f64(
            "dwell.cooldownMs",
            self.cooldown_ms,
            self.cooldown_ms >= 0.0 && self.cooldown_ms <= 600_000.0,
            MS,
        )?;
        check_f64(
            "dwell.stableMs",
            self.stable_ms,
            self.stable_ms >= 0.0 && self.stable_ms <= 600_000.0,
            MS,
        )
    }
}

/// Everything the pointer can be told. See the [module docs](self) for the
/// exact rules.
///
/// `PointerConfig::default()` is for a 640×480 camera and a 1280×720 page:
/// relative mapping (the thesis rule), `average_frames = 4`, `dead_zone = 1.5`
/// camera px, `gain = 1` (a sweep across the valid region's width crosses the
/// page), no acceleration, the whole frame as valid region, no mirroring, no
/// one-euro filter, no dwell clicks.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointerConfig {
    /// Relative (thesis, default) or absolute.
    pub mapping: Mapping,
    /// `N`, the number of frames averaged (`averageFrames`, 1 to
    /// [`MAX_AVERAGE_FRAMES`]; default 4).
    pub average_frames: usize,
    /// Dead zone in camera px (`deadZone`, 0 to 1000; default 1.5). With the
    /// default 4 frames, ±1 px tracker noise averages to at most 0.71 px.
    pub dead_zone: f32,
    /// Gain, dimensionless (`gain`, > 0, ≤ 100; default 1): 1 means the valid
    /// region's width maps onto the page's width. Relative mapping only.
    pub gain: f32,
    /// Pointer acceleration (relative mapping only); `None`: constant gain.
    pub acceleration: Option<AccelerationConfig>,
    /// Where the tip must be for the cursor to move (`validRegion`), camera
    /// px; must lie within `[0, cameraWidth] × [0, cameraHeight]`, at least 1
    /// px a side. `None`: the whole frame.
    pub valid_region: Option<Region>,
    /// Camera frame width, px (`cameraWidth`, 2 to 8192; default 640).
    pub camera_width: u32,
    /// Camera frame height, px (`cameraHeight`, 2 to 8192; default 480).
    pub camera_height: u32,
    /// Page width, CSS px (`pageWidth`, 1 to 1000000; default 1280).
    pub page_width: f32,
    /// Page height, CSS px (`pageHeight`, 1 to 1000000; default 720).
    pub page_height: f32,
    /// Mirror horizontally: x on the page runs against x in the camera image
    /// (for a user-facing camera). Default `false`.
    pub mirror: bool,
    /// Optional one-euro smoothing of the tip (either mapping).
    pub one_euro: Option<OneEuroConfig>,
    /// Optional dwell clicking; `None` (default): never clicks.
    pub dwell: Option<DwellConfig>,
}

impl Default for PointerConfig {
    fn default() -> Self {
        PointerConfig::new(640, 480, 1280.0, 720.0)
    }
}

impl PointerConfig {
    /// The default settings for a given camera frame size (px) and page size
    /// (CSS px). Not checked until [`Pointer::new`] (or [`Self::validate`]).
    pub fn new(camera_width: u32, camera_height: u32, page_width: f32, page_height: f32) -> Self {
        PointerConfig {
            mapping: Mapping::Relative,
            average_frames: 4,
            dead_zone: 1.5,
            gain: 1.0,
            acceleration: None,
            valid_region: None,
            camera_width,
            camera_height,
            page_width,
            page_height,
            mirror: false,
            one_euro: None,
            dwell: None,
        }
    }

    /// The valid region in use: [`Self::valid_region`], or the whole frame.
    pub fn region(&self) -> Region {
        self.valid_region.unwrap_or(Region::new(
            0.0,
            0.0,
            self.camera_width.saturating_sub(1) as f32,
            self.camera_height.saturating_sub(1) as f32,
        ))
    }

    /// Checks every setting. The error names the first bad one as a
    /// JavaScript user would spell it (`deadZone`, `validRegion.width`,
    /// `dwell.timeMs`, …).
    ///
    /// ```
    /// use finger_mouse::PointerConfig;
    /// let mut c = PointerConfig::default();
    /// assert!(c.validate().is_ok());
    /// c.gain = f32::NAN;
    /// assert!(c.validate().unwrap_err().to_string().starts_with("gain = NaN"));
    /// ```
    pub fn validate(&self) -> Result<(), Error> {
        let n = self.average_frames;
        if !(1..=MAX_AVERAGE_FRAMES).contains(&n) {
            return Err(Error::InvalidParameter {
                name: "averageFrames",
                expected: "a whole number from 1 to 64",
                value: n.to_string(),
            });
        }
        check_range(
            "deadZone",
            self.dead_zone,
            0.0,
            1000.0,
            "a distance in camera px from 0 to 1000",
        )?;
        check_f32(
            "gain",
            self.gain,
            self.gain > 0.0 && self.gain <= 100.0,
            "a number greater than 0 and at most 100",
        )?;
        const CAM: &str = "a whole number of pixels from 2 to 8192";
        let max_cam = crate::frame::MAX_DIMENSION;
        for (name, v) in [
            ("cameraWidth", self.camera_width),
            ("cameraHeight", self.camera_height),
        ] {
            if !(2..=max_cam).contains(&v) {
                return Err(Error::InvalidParameter {
                    name,
                    expected: CAM,
                    value: v.to_string(),
                });
            }
        }
        check_page(self.page_width, self.page_height)?;
        if let Some(r) = self.valid_region {
            let (cw, ch) = (self.camera_width as f32, self.camera_height as f32);
            check_f32(
                "validRegion.x",
                r.x,
                r.x >= 0.0 && r.x < cw,
                "a camera x from 0 to below cameraWidth",
            )?;
            check_f32(
                "validRegion.y",
                r.y,
                r.y >= 0.0 && r.y < ch,
                "a camera y from 0 to below cameraHeight",
            )?;
            check_f32(
                "validRegion.width",
                r.width,
                r.width >= 1.0 && r.x + r.width <= cw,
                "at least 1 camera px, with validRegion.x + validRegion.width ≤ cameraWidth",
            )?;
            check_f32(
                "validRegion.height",
                r.height,
                r.height >= 1.0 && r.y + r.height <= ch,
                "at least 1 camera px, with validRegion.y + validRegion.height ≤ cameraHeight",
            )?;
        }
        if let Some(a) = &self.acceleration {
            a.validate()?;
        }
        if let Some(f) = &self.one_euro {
            f.validate()?;
        }
        if let Some(d) = &self.dwell {
            d.validate()?;
        }
        Ok(())
    }
}

/// What the pointer is doing, per update.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointerStatus {
    /// The tip is tracked inside the valid region and the rule moved the
    /// cursor (`moved` may still be false when it is pinned at a page edge).
    Tracking,
    /// The tip is tracked inside the valid region but the dead zone holds the
    /// cursor.
    Still,
    /// No tip: the cursor stays where it was.
    Lost,
    /// Paused: nothing moves, nothing clicks.
    Paused,
    /// The tip is tracked but outside the valid region: the cursor stays.
    OutsideRegion,
}

/// The result of one [`Pointer::update`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointerState {
    /// Cursor x, page CSS px, in `0..=pageWidth - 1`.
    pub x: f32,
    /// Cursor y, page CSS px, in `0..=pageHeight - 1`.
    pub y: f32,
    /// Whether this update changed the cursor position.
    pub moved: bool,
    /// Dwell progress, 0..=1 (always 0 without dwell).
    pub dwell_progress: f32,
    /// Whether this update is a dwell click (at `x, y`).
    pub click: bool,
    /// What the pointer is doing.
    pub status: PointerStatus,
}

/// One remembered update: the tip (inside the region) and the displacement
/// and elapsed time since the previous remembered update.
#[derive(Debug, Clone, Copy, Default)]
struct Sample {
    x: f64,
    y: f64,
    dx: f64,
    dy: f64,
    dt: f64,
}

/// The last up to `N` samples, in a buffer allocated once.
#[derive(Debug, Clone)]
struct History {
    buf: Vec<Sample>,
    /// Next slot to write.
    head: usize,
    len: usize,
}

impl History {
    fn new(capacity: usize) -> Self {
        History {
            buf: vec![Sample::default(); capacity.max(1)],
            head: 0,
            len: 0,
        }
    }

    fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
    }

    fn last(&self) -> Option<Sample> {
        if self.len == 0 {
            return None;
        }
        let cap = self.buf.len();
        self.buf.get((self.head + cap - 1) % cap).copied()
    }

    fn push(&mut self, s: Sample) {
        let cap = self.buf.len();
        if let Some(slot) = self.buf.get_mut(self.head) {
            *slot = s;
        }
        self.head = (self.head + 1) % cap;
        self.len = (self.len + 1).min(cap);
    }

    /// Sums of `(x, y, dx, dy, dt)` over the stored samples, and their count.
    fn sums(&self) -> (Sample, usize) {
        let cap = self.buf.len();
        let mut s = Sample::default();
        for i in 0..self.len {
            if let Some(e) = self.buf.get((self.head + cap - 1 - i) % cap) {
                s.x += e.x;
                s.y += e.y;
                s.dx += e.dx;
                s.dy += e.dy;
                s.dt += e.dt;
            }
        }
        (s, self.len)
    }
}

/// Dwell bookkeeping.
#[derive(Debug, Clone, Copy)]
struct Dwell {
    anchor: Option<(f64, f64)>,
    elapsed: f64,
    armed: bool,
    since_click: f64,
    /// Where the cursor was at the last click.
    clicked_at: Option<(f64, f64)>,
}

impl Dwell {
    const fn new() -> Self {
        Dwell {
            anchor: None,
            elapsed: 0.0,
            armed: true,
            since_click: f64::INFINITY,
            clicked_at: None,
        }
    }
}

/// The pointer: fingertip in, cursor out (see the [module docs](self)).
///
/// ```
/// use finger_mouse::{Pointer, PointerConfig, PointerStatus, DwellConfig};
///
/// let mut config = PointerConfig::new(640, 480, 1280.0, 720.0);
/// config.dwell = Some(DwellConfig::default());
/// let mut pointer = Pointer::new(config).unwrap();
/// assert_eq!(pointer.position(), (639.5, 359.5)); // starts at the page centre
///
/// // The tip moves right by 8 camera px a frame for 10 frames at 25 fps,
/// // then stops; the 4-frame average needs 3 more frames to catch up.
/// let mut t = 0.0;
/// let mut s = pointer.update(Some((100.0, 200.0)), t);
/// assert_eq!(s.status, PointerStatus::Still); // no displacement yet
/// for i in 1..=13 {
///     t += 40.0;
///     s = pointer.update(Some((100.0 + 8.0 * i.min(10) as f32, 200.0)), t);
/// }
/// assert_eq!(s.status, PointerStatus::Tracking);
/// // 80 camera px × gain 1 × (1279 / 639) page px per camera px
/// assert!((s.x - (639.5 + 80.0 * 1279.0 / 639.0)).abs() < 1e-3);
///
/// // Lost tip: the cursor stays and says so.
/// let lost = pointer.update(None, t + 40.0);
/// assert_eq!((lost.status, lost.x, lost.moved), (PointerStatus::Lost, s.x, false));
///
/// // Bad settings are refused with the parameter's name.
/// config.average_frames = 0;
/// let e = Pointer::new(config).unwrap_err();
/// assert!(e.to_string().contains("averageFrames"));
/// ```
#[derive(Debug, Clone)]
pub struct Pointer {
    config: PointerConfig,
    region: Region,
    /// Page px per camera px at gain 1.
    scale: f64,
    x: f64,
    y: f64,
    paused: bool,
    last_t: Option<f64>,
    clock: f64,
    history: History,
    filters: Option<(OneEuroFilter, OneEuroFilter)>,
    /// Absolute mapping: the mean tip that last moved the cursor.
    anchor: Option<(f64, f64)>,
    /// Continuous tracking time, `None` when not tracking.
    tracking_ms: Option<f64>,
    dwell: Dwell,
}

impl Pointer {
    /// A pointer with the given settings (checked), its cursor at the page
    /// centre.
    pub fn new(config: PointerConfig) -> Result<Self, Error> {
        config.validate()?;
        let mut p = Pointer {
            config,
            region: config.region(),
            scale: 1.0,
            x: 0.0,
            y: 0.0,
            paused: false,
            last_t: None,
            clock: 0.0,
            history: History::new(config.average_frames),
            filters: None,
            anchor: None,
            tracking_ms: None,
            dwell: Dwell::new(),
        };
        p.apply_config(config);
        p.recenter();
        Ok(p)
    }

    /// Takes one camera frame's tip (camera px, `None` = not found) seen at
    /// `t_ms` (milliseconds, any origin) and returns the cursor.
    pub fn update(&mut self, tip: Option<(f32, f32)>, t_ms: f64) -> PointerState {
        let before = (self.x, self.y);
        let dt = self.advance_clock(t_ms);
        self.dwell.since_click += dt;

        if self.paused {
            self.interrupt();
            return self.state(before, PointerStatus::Paused, 0.0, false);
        }
        let Some(raw) = self.sanitise(tip) else {
            self.interrupt();
            return self.state(before, PointerStatus::Lost, 0.0, false);
        };

        let was_stable = self.tracking_ms.is_some_and(|s| {
            self.config
                .dwell
                .is_some_and(|d| s >= d.stable_ms && s.is_finite())
        });
        self.tracking_ms = Some(match self.tracking_ms {
            Some(s) => s + dt,
            None => 0.0,
        });

        let tip = match &mut self.filters {
            Some((fx, fy)) => (fx.filter(raw.0, self.clock), fy.filter(raw.1, self.clock)),
            None => raw,
        };
        if !self.region.contains(tip.0 as f32, tip.1 as f32) {
            self.history.clear();
            self.anchor = None;
            self.dwell.elapsed = 0.0;
            return self.state(before, PointerStatus::OutsideRegion, 0.0, false);
        }

        let sample = match self.history.last() {
            Some(prev) => Sample {
                x: tip.0,
                y: tip.1,
                dx: tip.0 - prev.x,
                dy: tip.1 - prev.y,
                dt,
            },
            None => Sample {
                x: tip.0,
                y: tip.1,
                ..Sample::default()
            },
        };
        self.history.push(sample);

        let status = match self.config.mapping {
            Mapping::Relative => self.relative_step(),
            Mapping::Absolute => self.absolute_step(),
        };
        let pointed = self.pointed_at();
        let (progress, click) = self.dwell_step(dt, was_stable, pointed);
        self.state(before, status, progress, click)
    }

    /// Stops the pointer: until [`Self::resume`], updates move nothing and
    /// click nothing.
    pub fn pause(&mut self) {
        self.paused = true;
        self.interrupt();
    }

    /// Undoes [`Self::pause`]. Tracking starts afresh (no jump, and dwell
    /// waits for stable tracking again).
    pub fn resume(&mut self) {
        self.paused = false;
        self.interrupt();
    }

    /// Whether the pointer is paused.
    pub fn is_paused(&self) -> bool {
        self.paused
    }

    /// Puts the cursor at the page centre, `((pageWidth − 1) / 2,
    /// (pageHeight − 1) / 2)`. In absolute mapping the next tip that clears
    /// the dead zone puts it back under the finger.
    pub fn recenter(&mut self) {
        self.x = (self.config.page_width as f64 - 1.0) * 0.5;
        self.y = (self.config.page_height as f64 - 1.0) * 0.5;
    }

    /// Puts the cursor at `(x, y)` page px, clamped to the page. Non-finite
    /// coordinates are refused (names `x`, `y`) and change nothing.
    pub fn recenter_to(&mut self, x: f32, y: f32) -> Result<(), Error> {
        const E: &str = "a finite number of page px";
        check_f32("x", x, x.is_finite(), E)?;
        check_f32("y", y, y.is_finite(), E)?;
        self.x = x as f64;
        self.y = y as f64;
        self.clamp_cursor();
        Ok(())
    }

    /// Tells the pointer the page's new size (CSS px; `pageWidth`,
    /// `pageHeight`, 1 to 1000000). The cursor keeps its relative position on
    /// the page. On error nothing changes.
    pub fn set_page_size(&mut self, width: f32, height: f32) -> Result<(), Error> {
        check_page(width, height)?;
        self.rescale_cursor(width, height);
        self.config.page_width = width;
        self.config.page_height = height;
        self.apply_config(self.config);
        Ok(())
    }

    /// Tells the pointer the camera's new frame size (the camera changed its
    /// resolution): the valid region is rescaled with the frame, so that it
    /// covers the same part of the view, and the averaging history, the
    /// filter and the current dwell time restart (tip positions of the two
    /// sizes do not mix). The cursor stays. On error nothing changes.
    ///
    /// ```
    /// use finger_mouse::pointer::{Pointer, PointerConfig, Region};
    /// let mut config = PointerConfig::new(640, 480, 1280.0, 720.0);
    /// config.valid_region = Some(Region::new(64.0, 48.0, 512.0, 384.0));
    /// let mut pointer = Pointer::new(config).unwrap();
    /// pointer.set_camera_size(320, 240).unwrap();
    /// assert_eq!(pointer.valid_region(), Region::new(32.0, 24.0, 256.0, 192.0));
    /// ```
    pub fn set_camera_size(&mut self, width: u32, height: u32) -> Result<(), Error> {
        let mut config = self.config;
        let sx = width as f32 / config.camera_width.max(1) as f32;
        let sy = height as f32 / config.camera_height.max(1) as f32;
        config.camera_width = width;
        config.camera_height = height;
        config.valid_region = config
            .valid_region
            .map(|r| Region::new(r.x * sx, r.y * sy, r.width * sx, r.height * sy));
        self.set_config(config)
    }

    /// Changes the settings live. The cursor stays (rescaled if the page size
    /// changed), the pause state and the tracking stability are kept; the
    /// averaging history, the filter and the current dwell time restart. On
    /// error nothing changes.
    pub fn set_config(&mut self, config: PointerConfig) -> Result<(), Error> {
        config.validate()?;
        self.rescale_cursor(config.page_width, config.page_height);
        self.apply_config(config);
        Ok(())
    }

    /// The settings in use.
    pub fn config(&self) -> &PointerConfig {
        &self.config
    }

    /// The valid region in use (camera px).
    pub fn valid_region(&self) -> Region {
        self.region
    }

    /// Page px per camera px in relative mapping before acceleration:
    /// `gain · (pageWidth − 1) / region.width`.
    pub fn pixel_gain(&self) -> f32 {
        (self.config.gain as f64 * self.scale) as f32
    }

    /// The cursor position, page px.
    pub fn position(&self) -> (f32, f32) {
        (self.x as f32, self.y as f32)
    }

    // ---- internals ----

    fn apply_config(&mut self, config: PointerConfig) {
        self.config = config;
        self.region = config.region();
        self.scale = (config.page_width as f64 - 1.0).max(0.0) / self.region.width as f64;
        if self.history.buf.len() != config.average_frames {
            self.history = History::new(config.average_frames);
        }
        self.history.clear();
        // Validated already, so `ok()` never drops a filter.
        self.filters = config
            .one_euro
            .and_then(|c| Some((OneEuroFilter::new(c).ok()?, OneEuroFilter::new(c).ok()?)));
        self.anchor = None;
        self.dwell.elapsed = 0.0;
        self.clamp_cursor();
    }

    fn rescale_cursor(&mut self, width: f32, height: f32) {
        let fx = ratio(width, self.config.page_width);
        let fy = ratio(height, self.config.page_height);
        self.x *= fx;
        self.y *= fy;
        let (w, h) = (width as f64 - 1.0, height as f64 - 1.0);
        self.x = clamp_to(self.x, w);
        self.y = clamp_to(self.y, h);
    }

    fn clamp_cursor(&mut self) {
        self.x = clamp_to(self.x, self.config.page_width as f64 - 1.0);
        self.y = clamp_to(self.y, self.config.page_height as f64 - 1.0);
    }

    /// Elapsed time since the previous update (ms, ≥ 0); interrupts tracking
    /// on time going backwards or a long gap.
    fn advance_clock(&mut self, t_ms: f64) -> f64 {
        if !t_ms.is_finite() {
            return 0.0;
        }
        let prev = self.last_t.replace(t_ms);
        let Some(prev) = prev else { return 0.0 };
        let dt = t_ms - prev;
        if (0.0..=MAX_FRAME_GAP_MS).contains(&dt) {
            self.clock += dt;
            dt
        } else {
            self.interrupt();
            0.0
        }
    }

    /// Forget everything about the current stretch of tracking.
    fn interrupt(&mut self) {
        self.history.clear();
        if let Some((fx, fy)) = &mut self.filters {
            fx.reset();
            fy.reset();
        }
        self.anchor = None;
        self.tracking_ms = None;
        self.dwell.elapsed = 0.0;
    }

    fn sanitise(&self, tip: Option<(f32, f32)>) -> Option<(f64, f64)> {
        let (x, y) = tip?;
        if !(x.is_finite() && y.is_finite()) {
            return None;
        }
        let (w, h) = (
            self.config.camera_width as f64,
            self.config.camera_height as f64,
        );
        Some((clamp(x as f64, -w, 2.0 * w), clamp(y as f64, -h, 2.0 * h)))
    }

    fn relative_step(&mut self) -> PointerStatus {
        let (sum, _) = self.history.sums();
        let n = self.config.average_frames as f64;
        let (ax, ay) = (sum.dx / n, sum.dy / n);
        let length = ax.hypot(ay);
        if length.is_nan() || length < self.config.dead_zone as f64 || length == 0.0 {
            return PointerStatus::Still;
        }
        let factor = match &self.config.acceleration {
            Some(a) if sum.dt > 0.0 => {
                let speed = sum.dx.hypot(sum.dy) / (sum.dt / 1000.0);
                a.factor(speed as f32) as f64
            }
            Some(a) => a.factor(0.0) as f64,
            None => 1.0,
        };
        let k = self.config.gain as f64 * factor * self.scale;
        let dx = if self.config.mirror { -ax } else { ax };
        let (nx, ny) = (self.x + k * dx, self.y + k * ay);
        if nx.is_finite() && ny.is_finite() {
            self.x = nx;
            self.y = ny;
            self.clamp_cursor();
        }
        PointerStatus::Tracking
    }

    fn absolute_step(&mut self) -> PointerStatus {
        let (sum, len) = self.history.sums();
        let len = len.max(1) as f64;
        let (mx, my) = (sum.x / len, sum.y / len);
        if let Some((ax, ay)) = self.anchor {
            let d = (mx - ax).hypot(my - ay);
            if d < self.config.dead_zone as f64 || d == 0.0 {
                return PointerStatus::Still;
            }
        }
        self.anchor = Some((mx, my));
        let r = self.region;
        let u = (mx - r.x as f64) / r.width as f64;
        let v = (my - r.y as f64) / r.height as f64;
        let u = if self.config.mirror { 1.0 - u } else { u };
        let (w, h) = (
            self.config.page_width as f64 - 1.0,
            self.config.page_height as f64 - 1.0,
        );
        let (nx, ny) = (u * w, v * h);
        if nx.is_finite() && ny.is_finite() {
            self.x = nx;
            self.y = ny;
            self.clamp_cursor();
        }
        PointerStatus::Tracking
    }

    /// Where the fingertip points, in page px up to an offset: the mean tip
    /// of the averaging window times the mapping's page px per camera px,
    /// before the dead zone (see [`DwellConfig`]).
    fn pointed_at(&self) -> (f64, f64) {
        let (sum, len) = self.history.sums();
        let len = len.max(1) as f64;
        let (mx, my) = (sum.x / len, sum.y / len);
        match self.config.mapping {
            Mapping::Relative => {
                let k = self.config.gain as f64 * self.scale;
                (mx * k, my * k)
            }
            Mapping::Absolute => (
                mx * (self.config.page_width as f64 - 1.0) / self.region.width as f64,
                my * (self.config.page_height as f64 - 1.0) / self.region.height as f64,
            ),
        }
    }

    /// Dwell after the cursor has moved; returns `(progress, click)`.
    fn dwell_step(&mut self, dt: f64, was_stable: bool, p: (f64, f64)) -> (f32, bool) {
        let Some(cfg) = self.config.dwell else {
            return (0.0, false);
        };
        let cursor = (self.x, self.y);
        let d = &mut self.dwell;
        let radius = cfg.radius as f64;
        // After a click, only a cursor that has left the click's radius arms
        // the next dwell: a finger holding still on the target (whose
        // pointed-at position wanders with the tracker's noise while the
        // dead zone holds the cursor) never clicks twice.
        let cursor_left = d
            .clicked_at
            .is_none_or(|c| (cursor.0 - c.0).hypot(cursor.1 - c.1) > radius);
        match d.anchor {
            Some(a) if (p.0 - a.0).hypot(p.1 - a.1) <= radius => {
                if !d.armed && cursor_left && d.clicked_at.is_some() {
                    d.armed = true;
                    d.elapsed = 0.0;
                    d.anchor = Some(p);
                } else if was_stable && d.armed {
                    d.elapsed += dt;
                }
            }
            Some(_) => {
                d.anchor = Some(p);
                d.elapsed = 0.0;
                d.armed = d.armed || cursor_left;
            }
            None => {
                d.anchor = Some(p);
                d.elapsed = 0.0;
            }
        }
        if !d.armed {
            return (0.0, false);
        }
        let progress = (d.elapsed / cfg.time_ms).clamp(0.0, 1.0) as f32;
        if d.elapsed >= cfg.time_ms && d.since_click >= cfg.cooldown_ms {
            d.armed = false;
            d.elapsed = 0.0;
            d.since_click = 0.0;
            d.clicked_at = Some(cursor);
            return (1.0, true);
        }
        (progress, false)
    }

    fn state(
        &self,
        before: (f64, f64),
        status: PointerStatus,
        dwell_progress: f32,
        click: bool,
    ) -> PointerState {
        PointerState {
            x: self.x as f32,
            y: self.y as f32,
            moved: (self.x, self.y) != before,
            dwell_progress,
            click,
            status,
        }
    }
}

/// `v` clamped to `[0, hi]` (`hi < 0` counts as 0; NaN becomes 0).
fn clamp_to(v: f64, hi: f64) -> f64 {
    let hi = hi.max(0.0);
    if v.is_nan() { 0.0 } else { clamp(v, 0.0, hi) }
}

/// `(new − 1) / (old − 1)`, or 1 when the old page was one pixel wide.
fn ratio(new: f32, old: f32) -> f64 {
    let old = old as f64 - 1.0;
    if old > 0.0 {
        (new as f64 - 1.0) / old
    } else {
        1.0
    }
}

fn check_page(width: f32, height: f32) -> Result<(), Error> {
    const E: &str = "a number of CSS px from 1 to 1000000";
    check_range("pageWidth", width, 1.0, MAX_PAGE_SIZE, E)?;
    check_range("pageHeight", height, 1.0, MAX_PAGE_SIZE, E)?;
    Ok(())
}

/// `Ok` if `value` is finite and `ok`, else an [`Error::InvalidParameter`].
fn check_f32(
    name: &'static str,
    value: f32,
    ok: bool,
    expected: &'static str,
) -> Result<(), Error> {
    check_f64(name, value as f64, ok, expected).map_err(|_| Error::InvalidParameter {
        name,
        expected,
        value: crate::error::f32_text(value),
    })
}

/// `Ok` if `value` is finite and `ok`, else an [`Error::InvalidParameter`].
fn check_f64(
    name: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), Error> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            expected,
            value: crate::error::f64_text(value),
        })
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Frame interval used by most tests: 40 ms (25 fps), exact in binary.
    const DT: f64 = 40.0;

    /// A small seeded generator (xorshift64*), uniform in `[-1, 1]`.
    struct Rng(u64);
    impl Rng {
        fn next(&mut self) -> f32 {
            self.0 ^= self.0 >> 12;
            self.0 ^= self.0 << 25;
            self.0 ^= self.0 >> 27;
            let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40; // 24 bits
            (v as f32 / (1u64 << 23) as f32) - 1.0
        }
    }

    fn pointer(f: impl FnOnce(&mut PointerConfig)) -> Pointer {
        let mut c = PointerConfig::default();
        f(&mut c);
        Pointer::new(c).unwrap()
    }

    fn close(a: f32, b: f32, tol: f32) -> bool {
        (a - b).abs() <= tol
    }

    /// Page px per camera px with the defaults: (1280 − 1) / (640 − 1).
    const SCALE: f32 = 1279.0 / 639.0;

    #[test]
    fn defaults_are_valid_and_documented_values() {
        let c = PointerConfig::default();
        assert_eq!(c, PointerConfig::new(640, 480, 1280.0, 720.0));
        assert_eq!(c.mapping, Mapping::Relative);
        assert_eq!(c.average_frames, 4);
        assert_eq!(c.dead_zone, 1.5);
        assert_eq!(c.gain, 1.0);
        assert!(c.acceleration.is_none() && c.one_euro.is_none() && c.dwell.is_none());
        assert!(!c.mirror);
        assert_eq!(c.region(), Region::new(0.0, 0.0, 639.0, 479.0));
        let p = Pointer::new(c).unwrap();
        assert_eq!(p.position(), (639.5, 359.5));
        assert!(close(p.pixel_gain(), SCALE, 1e-6));
    }

    #[test]
    fn dead_zone_holds_cursor_under_one_pixel_noise() {
        // Tip fixed at (320, 240) plus uniform noise in [−1, 1] on each axis.
        // The averaged displacement is (p_t − p_{t−4}) / 4, at most 0.5 px a
        // side (0.71 px long), under the 1.5 px dead zone: zero motion.
        for seed in [1u64, 42, 0xdead_beef] {
            let mut rng = Rng(seed);
            let mut p = pointer(|_| {});
            let start = p.position();
            for i in 0..600 {
                let tip = (320.0 + rng.next(), 240.0 + rng.next());
                let s = p.update(Some(tip), i as f64 * 33.3);
                assert_eq!(s.status, PointerStatus::Still, "update {i}");
                assert!(!s.moved);
                assert_eq!((s.x, s.y), start);
            }
        }
        // Control: the same noise with no dead zone does move the cursor.
        let mut rng = Rng(1);
        let mut p = pointer(|c| c.dead_zone = 0.0);
        let moved = (0..600)
            .filter(|&i| {
                p.update(
                    Some((320.0 + rng.next(), 240.0 + rng.next())),
                    i as f64 * 33.3,
                )
                .moved
            })
            .count();
        assert!(moved > 500);
    }

    #[test]
    fn averaging_spreads_a_step_over_n_updates() {
        // The tip rests, then steps by S = 20 camera px at update k = 10 and
        // rests again. The step is one inter-frame displacement; it is in the
        // last N displacements on updates k..=k+N−1, so on each of them the
        // cursor moves by gain · scale · S / N (S / N ≥ 1.5 clears the dead
        // zone), and the cursor is at c0 + scale · S · min(j + 1, N) / N on
        // update k + j: it starts on the step's own update and finishes N − 1
        // updates late (half-way after (N − 1) / 2).
        const S: f32 = 20.0;
        const K: usize = 10;
        for n in [1usize, 2, 3, 4, 5, 8] {
            let mut p = pointer(|c| c.average_frames = n);
            let c0 = p.position().0;
            for i in 0..K + n + 5 {
                let x = if i < K { 300.0 } else { 300.0 + S };
                let s = p.update(Some((x, 240.0)), i as f64 * DT);
                if i < K {
                    assert_eq!((s.x, s.status), (c0, PointerStatus::Still));
                    continue;
                }
                let j = i - K;
                let want = c0 + SCALE * S * ((j + 1).min(n) as f32) / n as f32;
                assert!(close(s.x, want, 1e-3), "N={n} j={j}: {} vs {want}", s.x);
                assert_eq!(s.y, 359.5);
                if j < n {
                    assert!(s.moved, "N={n} j={j}");
                    assert_eq!(s.status, PointerStatus::Tracking);
                } else {
                    assert!(!s.moved, "N={n} j={j}");
                    assert_eq!(s.status, PointerStatus::Still);
                }
            }
        }
    }

    #[test]
    fn default_gain_sweeps_region_width_across_page() {
        // 71 steps of 9 px cross the 639-px-wide default region; the cursor
        // goes from the left edge to the right edge (1279).
        let mut p = pointer(|_| {});
        p.recenter_to(0.0, 100.0).unwrap();
        let mut t = 0.0;
        for i in 0..=71 + 3 {
            let x = 9.0 * i.min(71) as f32;
            p.update(Some((x, 240.0)), t);
            t += DT;
        }
        let (x, y) = p.position();
        assert!(close(x, 1279.0, 1e-3), "{x}");
        assert_eq!(y, 100.0);
    }

    #[test]
    fn mirror_flips_x_only() {
        for mirror in [false, true] {
            let mut p = pointer(|c| c.mirror = mirror);
            let (x0, y0) = p.position();
            for i in 0..10 {
                p.update(
                    Some((300.0 + 5.0 * i as f32, 200.0 + 5.0 * i as f32)),
                    i as f64 * DT,
                );
            }
            let (x, y) = p.position();
            if mirror {
                assert!(x < x0, "tip right, mirrored: cursor left");
            } else {
                assert!(x > x0, "tip right: cursor right");
            }
            assert!(y > y0, "y is never mirrored");
        }
    }

    #[test]
    fn a_new_camera_size_rescales_the_valid_region_or_changes_nothing() {
        let mut p = pointer(|c| c.valid_region = Some(Region::new(100.0, 100.0, 200.0, 200.0)));
        let (w, h) = (p.config().camera_width, p.config().camera_height);
        p.set_camera_size(2 * w, 2 * h).unwrap();
        assert_eq!(p.valid_region(), Region::new(200.0, 200.0, 400.0, 400.0));
        let before = *p.config();
        assert!(p.set_camera_size(0, h).is_err());
        assert_eq!(*p.config(), before);
        // Shrinking the frame keeps a region that was inside it inside.
        p.set_camera_size(w / 4, h / 4).unwrap();
        assert_eq!(p.valid_region(), Region::new(25.0, 25.0, 50.0, 50.0));
    }

    #[test]
    fn valid_region_gates_motion() {
        let mut p = pointer(|c| c.valid_region = Some(Region::new(100.0, 100.0, 200.0, 200.0)));
        let c0 = p.position();
        let mut t = 0.0;
        let mut step = |p: &mut Pointer, x: f32, y: f32| {
            t += DT;
            p.update(Some((x, y)), t)
        };
        // Moving fast outside the region: no motion.
        for i in 0..20 {
            let s = step(&mut p, 10.0 + 4.0 * i as f32, 50.0);
            assert_eq!(s.status, PointerStatus::OutsideRegion);
            assert!(!s.moved && (s.x, s.y) == c0);
        }
        // Entering with a big jump: the jump does not move the cursor.
        let s = step(&mut p, 150.0, 150.0);
        assert_eq!((s.status, s.moved), (PointerStatus::Still, false));
        // Moving inside moves it.
        let mut moved = false;
        for i in 1..=10 {
            moved |= step(&mut p, 150.0 + 5.0 * i as f32, 150.0).moved;
        }
        assert!(moved);
        // Leaving: it stops at once (no coasting on the averaged history).
        let here = p.position();
        for i in 0..10 {
            let s = step(&mut p, 310.0 + 5.0 * i as f32, 150.0);
            assert_eq!(s.status, PointerStatus::OutsideRegion);
            assert_eq!((s.x, s.y), here);
        }
    }

    #[test]
    fn absolute_mapping_hits_page_corners() {
        let region = Region::new(100.0, 50.0, 400.0, 300.0);
        for mirror in [false, true] {
            let mut p = pointer(|c| {
                c.mapping = Mapping::Absolute;
                c.valid_region = Some(region);
                c.mirror = mirror;
            });
            let mut t = 0.0;
            let cases = [
                ((100.0, 50.0), (0.0, 0.0)),
                ((500.0, 50.0), (1279.0, 0.0)),
                ((100.0, 350.0), (0.0, 719.0)),
                ((500.0, 350.0), (1279.0, 719.0)),
                ((300.0, 200.0), (639.5, 359.5)),
            ];
            for (tip, (px, py)) in cases {
                let mut s = p.update(Some(tip), t);
                // The mean of the last 4 tips is the corner after 4 updates.
                for _ in 0..4 {
                    t += DT;
                    s = p.update(Some(tip), t);
                }
                let want_x = if mirror { 1279.0 - px } else { px };
                assert_eq!((s.x, s.y), (want_x, py), "mirror={mirror} tip={tip:?}");
                assert_eq!(s.status, PointerStatus::Still); // held once there
                t += DT;
            }
            // Outside the region: the cursor stays where it was.
            let s = p.update(Some((20.0, 20.0)), t + DT);
            assert_eq!(s.status, PointerStatus::OutsideRegion);
            assert_eq!((s.x, s.y), (639.5, 359.5));
        }
    }

    #[test]
    fn absolute_dead_zone_is_hysteresis() {
        let mut p = pointer(|c| {
            c.mapping = Mapping::Absolute;
            c.average_frames = 1;
            c.dead_zone = 2.0;
        });
        let s = p.update(Some((300.0, 200.0)), 0.0);
        assert_eq!(s.status, PointerStatus::Tracking);
        let at = (s.x, s.y);
        let s = p.update(Some((301.5, 200.0)), DT);
        assert_eq!((s.status, (s.x, s.y)), (PointerStatus::Still, at));
        let s = p.update(Some((302.0, 200.0)), 2.0 * DT);
        assert_eq!(s.status, PointerStatus::Tracking);
        assert!(close(s.x, 302.0 * SCALE, 1e-3));
    }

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

    #[test]
    fn pointer_uses_one_euro_with_real_elapsed_time() {
        let euro = OneEuroConfig::default();
        let mut p = pointer(|c| {
            c.mapping = Mapping::Absolute;
            c.average_frames = 1;
            c.dead_zone = 0.0;
            c.one_euro = Some(euro);
        });
        let (mut fx, mut fy) = (
            OneEuroFilter::new(euro).unwrap(),
            OneEuroFilter::new(euro).unwrap(),
        );
        let mut t = 1000.0;
        for i in 0..50 {
            t += if i % 3 == 0 { 50.0 } else { 20.0 };
            let tip = (200.0 + 3.0 * i as f32, 100.0 + (i % 5) as f32);
            let s = p.update(Some(tip), t);
            let x = fx.filter(tip.0 as f64, t) * 1279.0 / 639.0;
            let y = fy.filter(tip.1 as f64, t) * 719.0 / 479.0;
            assert!(
                close(s.x, x as f32, 1e-3) && close(s.y, y as f32, 1e-3),
                "{i}"
            );
        }
    }

    fn dwell(time_ms: f64, cooldown_ms: f64, stable_ms: f64) -> DwellConfig {
        DwellConfig {
            time_ms,
            radius: 20.0,
            cooldown_ms,
            stable_ms,
        }
    }

    #[test]
    fn dwell_fires_exactly_once_after_the_set_time() {
        // Updates every 40 ms from t = 0 with the tip still. Tracking has
        // lasted 40(i − 1) ms before update i, so dwell time counts from
        // update 14 (520 ≥ 500 ms stable) on, 40 ms an update: it reaches
        // 1000 ms on update 38, t = 1520 ms.
        let mut p = pointer(|c| c.dwell = Some(dwell(1000.0, 500.0, 500.0)));
        let mut clicks = vec![];
        let mut last_progress = 0.0;
        for i in 0..250 {
            let t = i as f64 * DT;
            let s = p.update(Some((320.0, 240.0)), t);
            assert!((0.0..=1.0).contains(&s.dwell_progress));
            if s.click {
                clicks.push(t);
                assert_eq!(s.dwell_progress, 1.0);
            } else if clicks.is_empty() {
                assert!(s.dwell_progress >= last_progress);
                if i <= 13 {
                    assert_eq!(s.dwell_progress, 0.0);
                }
            } else {
                assert_eq!(s.dwell_progress, 0.0, "after the click");
            }
            last_progress = s.dwell_progress;
        }
        assert_eq!(clicks, vec![1520.0]);
    }

    #[test]
    fn dwell_never_fires_during_continuous_motion() {
        // A circle of radius 60 camera px at 0.4 Hz: ≈ 150 camera px/s,
        // ≈ 6 px per 40-ms frame, ≈ 12 page px per frame.
        let mut p = pointer(|c| c.dwell = Some(dwell(800.0, 0.0, 0.0)));
        for i in 0..500 {
            let t = i as f64 * DT;
            let a = 2.0 * PI * 0.4 * t / 1000.0;
            let tip = (320.0 + 60.0 * a.cos() as f32, 240.0 + 60.0 * a.sin() as f32);
            let s = p.update(Some(tip), t);
            assert!(!s.click, "update {i}");
            if i > 10 {
                assert_eq!(s.status, PointerStatus::Tracking);
            }
        }
    }

    #[test]
    fn dwell_never_fires_while_lost() {
        let mut p = pointer(|c| c.dwell = Some(dwell(500.0, 0.0, 200.0)));
        let mut t = 0.0;
        // Tracked and dwelling for 600 ms: progress builds but no click yet
        // (needs 200 + 500 ms).
        let mut s = p.update(Some((320.0, 240.0)), t);
        for _ in 0..15 {
            t += DT;
            s = p.update(Some((320.0, 240.0)), t);
        }
        assert!(!s.click && s.dwell_progress > 0.5);
        // Lost for 5 s: no clicks, progress 0, cursor put.
        let at = (s.x, s.y);
        for _ in 0..125 {
            t += DT;
            let s = p.update(None, t);
            assert_eq!(s.status, PointerStatus::Lost);
            assert!(!s.click && s.dwell_progress == 0.0 && !s.moved);
            assert_eq!((s.x, s.y), at);
        }
        // Back: stability and dwell start over. The tip reappears at update
        // r (t_r), tracking has lasted 40(j − 1) ms before update r + j, so
        // dwell counts from j = 7 (240 ≥ 200) and reaches 500 ms at j = 18.
        let t_back = t + DT;
        let mut first = None;
        for j in 0..60 {
            t = t_back + j as f64 * DT;
            if p.update(Some((320.0, 240.0)), t).click && first.is_none() {
                first = Some(j);
            }
        }
        assert_eq!(first, Some(18));
    }

    #[test]
    fn dwell_waits_for_stable_tracking() {
        // stable 2000 ms, dwell 500 ms: dwell counts from update 51
        // (40 · 50 = 2000 ms tracked before it) and fills on update 63.
        let mut p = pointer(|c| c.dwell = Some(dwell(500.0, 0.0, 2000.0)));
        let mut first = None;
        for i in 0..100 {
            let s = p.update(Some((320.0, 240.0)), i as f64 * DT);
            if i <= 50 {
                assert_eq!(s.dwell_progress, 0.0, "{i}");
            }
            if s.click {
                assert!(first.is_none(), "one click only");
                first = Some(i);
            }
        }
        assert_eq!(first, Some(63));
    }

    #[test]
    fn dwell_rearms_on_leaving_the_radius_and_respects_cooldown() {
        // time 400 ms, stable 0, cooldown 3000 ms.
        let mut p = pointer(|c| c.dwell = Some(dwell(400.0, 3000.0, 0.0)));
        let mut t = 0.0;
        let mut clicks = vec![];
        let mut x = 320.0;
        let mut run = |p: &mut Pointer, x: f32, frames: usize, clicks: &mut Vec<f64>| {
            for _ in 0..frames {
                if p.update(Some((x, 240.0)), t).click {
                    clicks.push(t);
                }
                t += DT;
            }
        };
        run(&mut p, x, 100, &mut clicks); // 4 s still: one click
        assert_eq!(clicks.len(), 1);
        // Again, and move away right after the click this time.
        let mut p = pointer(|c| c.dwell = Some(dwell(400.0, 3000.0, 0.0)));
        clicks.clear();
        while clicks.is_empty() {
            run(&mut p, x, 1, &mut clicks);
        }
        let c1 = clicks[0];
        // Move 40 camera px (≈ 80 page px, out of the 20 px radius) over 10
        // frames, then rest: the ring fills after ≈ 0.4 s + averaging, but
        // the click waits for the 3 s cooldown.
        for _ in 0..10 {
            x += 4.0;
            run(&mut p, x, 1, &mut clicks);
        }
        run(&mut p, x, 100, &mut clicks);
        assert_eq!(clicks.len(), 2);
        assert!(clicks[1] >= c1 + 3000.0, "{clicks:?}");
        assert!(clicks[1] < c1 + 3000.0 + DT);
    }

    #[test]
    fn dwell_off_never_clicks() {
        let mut p = pointer(|_| {});
        for i in 0..500 {
            let s = p.update(Some((320.0, 240.0)), i as f64 * DT);
            assert!(!s.click && s.dwell_progress == 0.0);
        }
    }

    #[test]
    fn acceleration_gain_is_monotonic_in_speed() {
        let a = AccelerationConfig::default();
        let mut prev = a.factor(0.0);
        assert!(close(prev, 0.6, 0.05)); // 0.648: the curve's tail at v = 0
        for v in 1..=5000 {
            let f = a.factor(v as f32);
            assert!(f >= prev, "factor({v})");
            prev = f;
        }
        assert!(close(prev, 2.0, 1e-6));
        assert_eq!(a.factor(f32::NAN), a.factor(0.0));
        assert!(a.factor(f32::INFINITY).is_finite() && a.factor(f32::NEG_INFINITY) > 0.0);

        // Through the pointer: page px per camera px at constant speeds.
        let mut last = 0.0;
        for step in [2.0f32, 4.0, 6.0, 8.0, 12.0, 20.0, 40.0] {
            let mut p = pointer(|c| c.acceleration = Some(a));
            p.recenter_to(0.0, 0.0).unwrap();
            for i in 0..8 {
                p.update(Some((100.0 + step * i as f32, 240.0)), i as f64 * DT);
            }
            let x0 = p.position().0;
            p.update(Some((100.0 + step * 8.0, 240.0)), 8.0 * DT);
            let ratio = (p.position().0 - x0) / step;
            let want = SCALE * a.factor(step / 0.04);
            assert!(close(ratio, want, 1e-3), "step {step}: {ratio} vs {want}");
            assert!(ratio > last, "step {step}");
            last = ratio;
        }
    }

    #[test]
    fn pause_stops_motion_and_clicks() {
        let mut p = pointer(|c| c.dwell = Some(dwell(200.0, 0.0, 0.0)));
        let start = p.position();
        p.pause();
        assert!(p.is_paused());
        for i in 0..100 {
            let x = 200.0 + 3.0 * (i % 30) as f32; // moving, then still-ish
            let s = p.update(Some((x, 240.0)), i as f64 * DT);
            assert_eq!(s.status, PointerStatus::Paused);
            assert!(!s.moved && !s.click && s.dwell_progress == 0.0);
            assert_eq!((s.x, s.y), start);
        }
        p.resume();
        // First update after resuming: far from the last paused tip, no jump.
        let s = p.update(Some((500.0, 400.0)), 100.0 * DT);
        assert_eq!((s.status, s.moved), (PointerStatus::Still, false));
        let s = p.update(Some((510.0, 400.0)), 101.0 * DT);
        assert!(s.moved);
    }

    #[test]
    fn recenter_page_size_and_live_config() {
        let mut p = pointer(|_| {});
        p.recenter_to(5000.0, -3.0).unwrap();
        assert_eq!(p.position(), (1279.0, 0.0));
        assert!(
            p.recenter_to(f32::NAN, 0.0)
                .unwrap_err()
                .to_string()
                .contains("x =")
        );
        assert_eq!(p.position(), (1279.0, 0.0));
        p.recenter();
        assert_eq!(p.position(), (639.5, 359.5));
        // Resize keeps the relative position.
        p.set_page_size(2559.0, 1439.0).unwrap();
        assert_eq!(p.position(), (1279.0, 719.0));
        let e = p.set_page_size(0.0, 100.0).unwrap_err();
        assert!(e.to_string().starts_with("pageWidth = 0"));
        assert!(p.set_page_size(100.0, f32::INFINITY).is_err());
        assert_eq!(p.config().page_width, 2559.0);
        assert!(close(p.pixel_gain(), 2558.0 / 639.0, 1e-5));
        // Live config: bad is refused and changes nothing; good applies.
        let mut c = *p.config();
        c.gain = -1.0;
        assert!(p.set_config(c).unwrap_err().to_string().contains("gain"));
        assert_eq!(p.config().gain, 1.0);
        c.gain = 2.0;
        c.average_frames = 1;
        p.set_config(c).unwrap();
        assert!(close(p.pixel_gain(), 2.0 * 2558.0 / 639.0, 1e-5));
        let x0 = p.position().0;
        p.update(Some((100.0, 100.0)), 0.0);
        p.update(Some((110.0, 100.0)), DT);
        assert!(close(p.position().0 - x0, 10.0 * p.pixel_gain(), 1e-3));
    }

    #[test]
    fn lost_tip_keeps_cursor_and_reacquisition_does_not_jump() {
        let mut p = pointer(|_| {});
        for i in 0..10 {
            p.update(Some((100.0 + 5.0 * i as f32, 100.0)), i as f64 * DT);
        }
        let at = p.position();
        let s = p.update(Some((f32::NAN, 3.0)), 10.0 * DT);
        assert_eq!((s.status, (s.x, s.y)), (PointerStatus::Lost, at));
        let s = p.update(Some((f32::INFINITY, 3.0)), 11.0 * DT);
        assert_eq!(s.status, PointerStatus::Lost);
        // Re-found 300 px away: no jump.
        let s = p.update(Some((450.0, 300.0)), 12.0 * DT);
        assert_eq!((s.status, (s.x, s.y)), (PointerStatus::Still, at));
    }

    #[test]
    fn time_going_backwards_or_jumping_restarts_without_jump() {
        let mut p = pointer(|c| c.dwell = Some(dwell(300.0, 0.0, 0.0)));
        for i in 0..5 {
            p.update(Some((100.0, 100.0)), 1000.0 + i as f64 * DT);
        }
        let at = p.position();
        // Backwards, with a big tip move: treated as a restart.
        let s = p.update(Some((300.0, 100.0)), 0.0);
        assert_eq!(
            (s.status, (s.x, s.y), s.click),
            (PointerStatus::Still, at, false)
        );
        // A long gap (tab hidden): also a restart, no dwell time credited.
        let s = p.update(Some((300.0, 100.0)), 60_000.0);
        assert!(!s.click && s.dwell_progress == 0.0);
        // NaN time counts as no time: no dwell progress from it.
        for _ in 0..100 {
            let s = p.update(Some((300.0, 100.0)), f64::NAN);
            assert!(!s.click && s.dwell_progress == 0.0);
        }
    }

    #[test]
    fn bad_configs_name_the_parameter() {
        let region = |r| move |c: &mut PointerConfig| c.valid_region = Some(r);
        type Edit = Box<dyn Fn(&mut PointerConfig)>;
        let cases: Vec<(&str, Edit)> = vec![
            ("gain", Box::new(|c| c.gain = f32::NAN)),
            ("gain", Box::new(|c| c.gain = 0.0)),
            ("averageFrames", Box::new(|c| c.average_frames = 0)),
            ("averageFrames", Box::new(|c| c.average_frames = 65)),
            ("deadZone", Box::new(|c| c.dead_zone = -0.1)),
            ("cameraWidth", Box::new(|c| c.camera_width = 0)),
            ("cameraHeight", Box::new(|c| c.camera_height = 9000)),
            ("pageWidth", Box::new(|c| c.page_width = 0.0)),
            ("pageHeight", Box::new(|c| c.page_height = f32::NAN)),
            (
                "validRegion.width",
                Box::new(region(Region::new(10.0, 10.0, 0.0, 50.0))),
            ),
            (
                "validRegion.height",
                Box::new(region(Region::new(10.0, 10.0, 50.0, 0.0))),
            ),
            (
                "validRegion.width",
                Box::new(region(Region::new(600.0, 10.0, 50.0, 50.0))),
            ),
            (
                "validRegion.x",
                Box::new(region(Region::new(-1.0, 10.0, 50.0, 50.0))),
            ),
            (
                "validRegion.y",
                Box::new(region(Region::new(1.0, f32::NAN, 50.0, 50.0))),
            ),
            (
                "dwell.timeMs",
                Box::new(|c| c.dwell = Some(dwell(-1.0, 0.0, 0.0))),
            ),
            (
                "dwell.cooldownMs",
                Box::new(|c| c.dwell = Some(dwell(1.0, -5.0, 0.0))),
            ),
            (
                "dwell.stableMs",
                Box::new(|c| c.dwell = Some(dwell(1.0, 0.0, f64::INFINITY))),
            ),
            (
                "dwell.radius",
                Box::new(|c| {
                    c.dwell = Some(DwellConfig {
                        radius: 0.0,
                        ..Default::default()
                    })
                }),
            ),
            (
                "oneEuro.minCutoff",
                Box::new(|c| {
                    c.one_euro = Some(OneEuroConfig {
                        min_cutoff: -1.0,
                        ..Default::default()
                    })
                }),
            ),
            (
                "acceleration.fastFactor",
                Box::new(|c| {
                    c.acceleration = Some(AccelerationConfig {
                        fast_factor: 0.1,
                        ..Default::default()
                    })
                }),
            ),
            (
                "acceleration.speedWidth",
                Box::new(|c| {
                    c.acceleration = Some(AccelerationConfig {
                        speed_width: 0.0,
                        ..Default::default()
                    })
                }),
            ),
        ];
        for (name, edit) in cases {
            let mut c = PointerConfig::default();
            edit(&mut c);
            let e = Pointer::new(c).unwrap_err();
            match &e {
                Error::InvalidParameter { name: n, .. } => assert_eq!(*n, name),
                other => panic!("{other:?}"),
            }
            assert!(e.to_string().starts_with(&format!("{name} = ")), "{e}");
        }
        // The whole-frame region given explicitly is fine.
        let c = PointerConfig {
            valid_region: Some(Region::new(0.0, 0.0, 640.0, 480.0)),
            ..Default::default()
        };
        assert!(Pointer::new(c).is_ok());
    }

    #[test]
    fn no_panic_on_wild_inputs() {
        let values = [
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
            f32::MAX,
            -f32::MAX,
            1e30,
            -1e-30,
            0.0,
            320.0,
            639.0,
            240.0,
        ];
        let times = [
            f64::NAN,
            f64::INFINITY,
            -f64::INFINITY,
            -1e300,
            1e300,
            0.0,
            -5.0,
        ];
        let mut rng = Rng(99);
        for mapping in [Mapping::Relative, Mapping::Absolute] {
            for extras in [false, true] {
                let mut p = pointer(|c| {
                    c.mapping = mapping;
                    c.mirror = extras;
                    if extras {
                        c.one_euro = Some(OneEuroConfig::default());
                        c.acceleration = Some(AccelerationConfig::default());
                        c.dwell = Some(dwell(100.0, 0.0, 0.0));
                        c.valid_region = Some(Region::new(100.0, 100.0, 1.0, 1.0));
                        c.page_width = 1.0;
                    }
                });
                let mut t = 0.0;
                for i in 0..5000 {
                    let pick = |r: f32, n: usize| ((r + 1.0) * 0.5 * n as f32) as usize % n;
                    let tip = match i % 4 {
                        0 => None,
                        1 => Some((values[pick(rng.next(), 11)], values[pick(rng.next(), 11)])),
                        _ => Some((320.0 + 300.0 * rng.next(), 240.0 + 230.0 * rng.next())),
                    };
                    t = if i % 7 == 0 {
                        times[pick(rng.next(), 7)]
                    } else {
                        t + 30.0 * rng.next() as f64 + 10.0
                    };
                    if i % 500 == 0 {
                        p.pause();
                    } else if i % 500 == 50 {
                        p.resume();
                    }
                    let s = p.update(tip, t);
                    let c = p.config();
                    assert!(s.x.is_finite() && s.y.is_finite());
                    assert!(s.x >= 0.0 && s.x <= c.page_width - 1.0);
                    assert!(s.y >= 0.0 && s.y <= c.page_height - 1.0);
                    assert!((0.0..=1.0).contains(&s.dwell_progress));
                }
            }
        }
    }
}
