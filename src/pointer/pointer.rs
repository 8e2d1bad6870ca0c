//! [`Pointer`]: one update of the pointer, as the steps of the module docs.

use super::check::check_f32;
use super::dwell::Dwell;
use super::history::{History, Window};
use super::length;
use super::pointer_config::check_page;
use super::{Mapping, OneEuroFilter, PointerConfig, PointerState, PointerStatus, Region};
use crate::error::Error;
use crate::num::clamp;
use glam::DVec2;

/// Updates more than this many milliseconds apart (500) are not continuous
/// tracking: the pointer restarts its history as after a lost tip.
pub const MAX_FRAME_GAP_MS: f64 = 500.0;

/// The pointer: fingertip in, cursor out (see the [module docs](crate::pointer)).
///
/// # Examples
///
/// ```
/// use finger_mouse::{Pointer, PointerConfig, PointerStatus, DwellConfig};
///
/// // The thesis rule as published (the defaults smooth with a one-euro
/// // filter instead, see `PointerConfig`).
/// let mut config = PointerConfig::thesis(640, 480, 1280.0, 720.0);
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
    /// The cursor, page px.
    cursor: DVec2,
    paused: bool,
    last_t: Option<f64>,
    /// Continuous time, ms: the sum of the elapsed times (the one-euro
    /// filters' clock).
    clock: f64,
    history: History,
    /// One-euro filters for the tip's x and y.
    filters: Option<(OneEuroFilter, OneEuroFilter)>,
    /// Absolute mapping: the mean tip that last moved the cursor.
    anchor: Option<DVec2>,
    dwell: Dwell,
    /// Whether the cursor is held still (see [`Pointer::set_frozen`]).
    frozen: bool,
}

impl Pointer {
    /// A pointer with the given settings (checked), its cursor at the page
    /// centre.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first bad setting, as
    /// [`PointerConfig::validate`].
    pub fn new(config: PointerConfig) -> Result<Self, Error> {
        config.validate()?;
        let mut p = Pointer {
            config,
            region: config.region(),
            scale: 1.0,
            cursor: DVec2::ZERO,
            paused: false,
            last_t: None,
            clock: 0.0,
            history: History::new(config.average_frames),
            filters: None,
            anchor: None,
            dwell: Dwell::new(),
            frozen: false,
        };
        p.apply_config(config);
        p.recenter();
        Ok(p)
    }

    /// Takes one camera frame's tip (camera px, `None` = not found) seen at
    /// `t_ms` (milliseconds, any origin) and returns the cursor.
    ///
    /// The steps, as in the [module docs](crate::pointer): time, pause, tip,
    /// one-euro smoothing, valid region, then the mapping (for the thesis
    /// rule: averaged displacement, dead zone, gain and acceleration) and
    /// dwell.
    pub fn update(&mut self, tip: Option<(f32, f32)>, t_ms: f64) -> PointerState {
        let before = self.cursor;
        let dt = self.advance_clock(t_ms);
        self.dwell.pass_time(dt);
        if self.paused {
            self.interrupt();
            return self.state(before, PointerStatus::Paused, 0.0, false);
        }
        let Some(raw) = self.sanitise(tip) else {
            self.interrupt();
            return self.state(before, PointerStatus::Lost, 0.0, false);
        };
        let tracked_before = self.dwell.track(dt);
        let tip = self.one_euro(raw);
        if !self.region.contains(tip.x as f32, tip.y as f32) {
            self.leave_valid_region();
            return self.state(before, PointerStatus::OutsideRegion, 0.0, false);
        }
        self.history.push_tip(tip, raw, dt);
        let window = self.history.window();
        let status = match self.config.mapping {
            Mapping::Relative => self.relative_step(&window),
            Mapping::Absolute => self.absolute_step(&window),
        };
        let (progress, click) = self.dwell_step(dt, tracked_before, &window);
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

    /// Holds the cursor still (`true`) or lets it move again (`false`).
    /// While frozen every update runs as usual (history, filter, dwell) but
    /// the cursor does not move and the status is at most
    /// [`PointerStatus::Still`]. Unfreezing restarts the averaging history
    /// and the filter as a lost tip does (the dwell aside), so that neither
    /// the motion made while frozen nor the filter's lag behind it moves the
    /// cursor afterwards: in relative mapping it moves on from where it was
    /// held, without a jump; in absolute mapping it goes to where the tip
    /// maps. The gestures freeze the cursor while a pinch closes
    /// ([`Gestures`](super::Gestures)).
    pub fn set_frozen(&mut self, frozen: bool) {
        if self.frozen && !frozen {
            self.history.clear();
            if let Some((fx, fy)) = &mut self.filters {
                fx.reset();
                fy.reset();
            }
            self.anchor = None;
        }
        self.frozen = frozen;
    }

    /// Starts the current dwell over: the cursor must rest a whole dwell
    /// time from now before it clicks. The gestures call it while a pinch
    /// closes, holds or opens, so that with both ways of clicking on a
    /// pinch is never also a dwell click.
    pub fn restart_dwell(&mut self) {
        self.dwell.restart_time();
    }

    /// Whether the cursor is frozen.
    pub fn is_frozen(&self) -> bool {
        self.frozen
    }

    /// Moves the cursor as a displacement of the tip by `(dx, dy)` camera px
    /// moves it in relative mapping (times the pixel gain, x flipped when
    /// mirrored; no acceleration), clamped to the page. Nothing happens in
    /// absolute mapping, for a non-finite displacement or while frozen.
    pub fn nudge(&mut self, dx: f32, dy: f32) {
        if self.frozen || self.config.mapping != Mapping::Relative {
            return;
        }
        let sx = if self.config.mirror { -1.0 } else { 1.0 };
        let step = DVec2::new(sx * dx as f64, dy as f64) * self.pixel_gain() as f64;
        self.move_cursor(self.cursor + step);
    }

    /// Puts the cursor at the page centre, `((pageWidth − 1) / 2,
    /// (pageHeight − 1) / 2)`. In absolute mapping the next tip that clears
    /// the dead zone puts it back under the finger.
    pub fn recenter(&mut self) {
        self.cursor = self.config.page_corner() * 0.5;
    }

    /// Puts the cursor at `(x, y)` page px, clamped to the page. Non-finite
    /// coordinates are refused (names `x`, `y`) and change nothing.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `x` or `y` when that coordinate is
    /// not finite.
    pub fn recenter_to(&mut self, x: f32, y: f32) -> Result<(), Error> {
        const E: &str = "a finite number of page px";
        check_f32("x", x, x.is_finite(), E)?;
        check_f32("y", y, y.is_finite(), E)?;
        self.cursor = DVec2::new(x as f64, y as f64);
        self.clamp_cursor();
        Ok(())
    }

    /// Tells the pointer the page's new size (CSS px; `pageWidth`,
    /// `pageHeight`, 1 to 1000000). The cursor keeps its relative position on
    /// the page. On error nothing changes.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `pageWidth` or `pageHeight` when
    /// that side is not finite or outside 1 to 1000000.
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
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] named `cameraWidth` or `cameraHeight`
    /// when that side is outside 2 to 8192 (or, as [`Self::set_config`], for
    /// a rescaled valid region that no longer fits).
    ///
    /// # Examples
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
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first bad setting, as
    /// [`PointerConfig::validate`].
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
        (self.cursor.x as f32, self.cursor.y as f32)
    }

    // ---- the steps of an update ----

    /// Time: the elapsed time since the previous update (ms, ≥ 0);
    /// interrupts tracking on time going backwards or a long gap.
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
        self.dwell.interrupt();
    }

    /// Tip: `None` for no tip or a non-finite coordinate; a finite tip is
    /// clamped to within one frame size of the frame.
    fn sanitise(&self, tip: Option<(f32, f32)>) -> Option<DVec2> {
        let (x, y) = tip?;
        if !(x.is_finite() && y.is_finite()) {
            return None;
        }
        let (w, h) = (
            self.config.camera_width as f64,
            self.config.camera_height as f64,
        );
        Some(DVec2::new(
            clamp(x as f64, -w, 2.0 * w),
            clamp(y as f64, -h, 2.0 * h),
        ))
    }

    /// Smoothing: the tip through the one-euro filters, if set, on the
    /// pointer's continuous clock.
    fn one_euro(&mut self, tip: DVec2) -> DVec2 {
        match &mut self.filters {
            Some((fx, fy)) => {
                DVec2::new(fx.filter(tip.x, self.clock), fy.filter(tip.y, self.clock))
            }
            None => tip,
        }
    }

    /// Valid region: a tip outside it restarts the history (so coming back
    /// in never moves the cursor) and the dwell time.
    fn leave_valid_region(&mut self) {
        self.history.clear();
        self.anchor = None;
        self.dwell.restart_time();
    }

    /// The thesis rule: the averaged displacement, unless the dead zone
    /// swallows it, moves the cursor times the gain (and acceleration).
    fn relative_step(&mut self, window: &Window) -> PointerStatus {
        let averaged = window.averaged_displacement(self.config.average_frames);
        let length = length(averaged);
        if length.is_nan() || length < self.config.dead_zone as f64 || length == 0.0 {
            return PointerStatus::Still;
        }
        let k = self.config.gain as f64 * self.acceleration(window) * self.scale;
        let step = if self.config.mirror {
            DVec2::new(-averaged.x, averaged.y)
        } else {
            averaged
        };
        if self.frozen {
            return PointerStatus::Still;
        }
        self.move_cursor(self.cursor + k * step);
        PointerStatus::Tracking
    }

    /// The acceleration factor at the window's speed (1 without
    /// acceleration; the factor at speed 0 when no time has passed).
    fn acceleration(&self, window: &Window) -> f64 {
        match &self.config.acceleration {
            Some(a) => a.factor(window.speed().unwrap_or(0.0) as f32) as f64,
            None => 1.0,
        }
    }

    /// Absolute mapping: the mean tip, once it is at least the dead zone
    /// from the mean that last moved the cursor, mapped from the valid
    /// region onto the page.
    fn absolute_step(&mut self, window: &Window) -> PointerStatus {
        let mean = window.mean_tip();
        if let Some(anchor) = self.anchor {
            let d = length(mean - anchor);
            if d < self.config.dead_zone as f64 || d == 0.0 {
                return PointerStatus::Still;
            }
        }
        if self.frozen {
            return PointerStatus::Still;
        }
        self.anchor = Some(mean);
        let mut uv = self.region.fraction(mean);
        if self.config.mirror {
            uv.x = 1.0 - uv.x;
        }
        self.move_cursor(uv * self.config.page_corner());
        PointerStatus::Tracking
    }

    /// Where the fingertip points, in page px up to an offset: the mean tip
    /// of the averaging window as observed (before the one-euro filter)
    /// times the mapping's page px per camera px, before the dead zone (see
    /// [`DwellConfig`](super::DwellConfig)).
    fn pointed_at(&self, window: &Window) -> DVec2 {
        let mean = window.mean_observed_tip();
        match self.config.mapping {
            Mapping::Relative => mean * (self.config.gain as f64 * self.scale),
            Mapping::Absolute => mean * self.config.page_corner() / self.region.size(),
        }
    }

    /// Dwell, after the cursor has moved; returns `(progress, click)`.
    fn dwell_step(&mut self, dt: f64, tracked_before: Option<f64>, window: &Window) -> (f32, bool) {
        let Some(cfg) = self.config.dwell else {
            return (0.0, false);
        };
        let pointed = self.pointed_at(window);
        self.dwell
            .step(&cfg, dt, tracked_before, pointed, self.cursor)
    }

    fn state(
        &self,
        before: DVec2,
        status: PointerStatus,
        dwell_progress: f32,
        click: bool,
    ) -> PointerState {
        PointerState {
            x: self.cursor.x as f32,
            y: self.cursor.y as f32,
            moved: self.cursor != before,
            dwell_progress,
            click,
            status,
        }
    }

    // ---- settings and the cursor ----

    fn apply_config(&mut self, config: PointerConfig) {
        self.config = config;
        self.region = config.region();
        self.scale = config.page_corner().x.max(0.0) / self.region.width as f64;
        self.history.clear_with_capacity(config.average_frames);
        // Validated already, so `ok()` never drops a filter.
        self.filters = config
            .one_euro
            .and_then(|c| Some((OneEuroFilter::new(c).ok()?, OneEuroFilter::new(c).ok()?)));
        self.anchor = None;
        self.dwell.restart_time();
        self.clamp_cursor();
    }

    /// Keeps the cursor's relative position for a page of `width × height`.
    fn rescale_cursor(&mut self, width: f32, height: f32) {
        let f = DVec2::new(
            ratio(width, self.config.page_width),
            ratio(height, self.config.page_height),
        );
        let corner = DVec2::new(width as f64 - 1.0, height as f64 - 1.0);
        self.cursor = clamp_to_page(self.cursor * f, corner);
    }

    /// Moves the cursor to `to`, clamped to the page, unless `to` is not
    /// finite.
    fn move_cursor(&mut self, to: DVec2) {
        if to.is_finite() {
            self.cursor = to;
            self.clamp_cursor();
        }
    }

    fn clamp_cursor(&mut self) {
        self.cursor = clamp_to_page(self.cursor, self.config.page_corner());
    }
}

/// `p` clamped to `[0, corner.x] × [0, corner.y]` (a negative corner
/// coordinate counts as 0; NaN becomes 0).
fn clamp_to_page(p: DVec2, corner: DVec2) -> DVec2 {
    let clamp_to = |v: f64, hi: f64| {
        let hi = hi.max(0.0);
        if v.is_nan() { 0.0 } else { clamp(v, 0.0, hi) }
    };
    DVec2::new(clamp_to(p.x, corner.x), clamp_to(p.y, corner.y))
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

#[cfg(test)]
mod tests {
    use super::*;
    use crate::pointer::test_support::{DT, Rng, SCALE, close, dwell, pointer};
    use crate::pointer::{AccelerationConfig, OneEuroConfig};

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
