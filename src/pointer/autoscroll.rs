//! [`Autoscroll`]: scrolling with one marker, as a mouse's middle-click
//! autoscroll does, and the optional scroll zones at the viewport's top and
//! bottom edges; [`AutoscrollConfig`], its settings.

use super::check::check_f64;
use crate::error::Error;

/// The longest time one update may scroll for, ms: after a longer gap
/// (a stalled tab, a dropped run of frames) the scroll goes on at its speed
/// from the new frame instead of jumping by the whole gap.
pub const MAX_SCROLL_STEP_MS: f64 = 100.0;

/// The settings of [`Autoscroll`] (page CSS px and ms), as JavaScript names
/// them in the `scroll` option.
///
/// Defaults: `dead_zone = 30` px, `speed = 8` px/s per px, `max_speed =
/// 3000` px/s, `return_ms = 500`, `edge = 0` (no scroll zones), `edge_ms =
/// 500`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AutoscrollConfig {
    /// Half the side of the square around the origin where nothing scrolls,
    /// page px (`deadZone`, 0 to 500).
    pub dead_zone: f64,
    /// Scrolling speed per page px of offset beyond the dead zone, px/s per
    /// px (`speed`, greater than 0 and at most 100).
    pub speed: f64,
    /// The fastest scroll on each axis, px/s (`maxSpeed`, greater than 0
    /// and at most 20000).
    pub max_speed: f64,
    /// How long the cursor, back within the dead zone after leaving it,
    /// stays there before the scroll ends, ms (`returnMs`, 0 to 10000).
    pub return_ms: f64,
    /// The height of the scroll zones at the viewport's top and bottom
    /// edges, page px (`edge`, 0 to 500; 0: no zones).
    pub edge: f64,
    /// How long the cursor rests in a zone before it scrolls, ms (`edgeMs`,
    /// 0 to 10000).
    pub edge_ms: f64,
}

impl Default for AutoscrollConfig {
    fn default() -> Self {
        AutoscrollConfig {
            dead_zone: 30.0,
            speed: 8.0,
            max_speed: 3000.0,
            return_ms: 500.0,
            edge: 0.0,
            edge_ms: 500.0,
        }
    }
}

impl AutoscrollConfig {
    /// Checks every setting; errors name it as JavaScript spells it
    /// (`deadZone`, …).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for the first setting that is not finite
    /// or outside the range its field documents.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::pointer::AutoscrollConfig;
    /// let mut c = AutoscrollConfig::default();
    /// assert!(c.validate().is_ok());
    /// c.max_speed = 0.0;
    /// assert!(c.validate().unwrap_err().to_string().starts_with("maxSpeed"));
    /// ```
    pub fn validate(&self) -> Result<(), Error> {
        const PX: &str = "a distance in page px from 0 to 500";
        const MS: &str = "a time in ms from 0 to 10000";
        let px = |name, v: f64| check_f64(name, v, (0.0..=500.0).contains(&v), PX);
        let ms = |name, v: f64| check_f64(name, v, (0.0..=10_000.0).contains(&v), MS);
        px("deadZone", self.dead_zone)?;
        let s = self.speed;
        check_f64(
            "speed",
            s,
            s > 0.0 && s <= 100.0,
            "a speed in px/s per px greater than 0 and at most 100",
        )?;
        let m = self.max_speed;
        check_f64(
            "maxSpeed",
            m,
            m > 0.0 && m <= 20_000.0,
            "a speed in px/s greater than 0 and at most 20000",
        )?;
        ms("returnMs", self.return_ms)?;
        px("edge", self.edge)?;
        ms("edgeMs", self.edge_ms)
    }

    /// The scrolling speed, px/s, of an offset of `d` page px on one axis:
    /// 0 within the dead zone, then `speed` px/s more for every px beyond
    /// it, up to `max_speed`, with the offset's sign.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::pointer::AutoscrollConfig;
    /// let c = AutoscrollConfig::default(); // dead zone 30 px, 8 px/s per px, at most 3000 px/s
    /// assert_eq!(c.velocity(20.0), 0.0);
    /// assert_eq!(c.velocity(80.0), 400.0);
    /// assert_eq!(c.velocity(-80.0), -400.0);
    /// assert_eq!(c.velocity(1000.0), 3000.0);
    /// ```
    pub fn velocity(&self, d: f64) -> f64 {
        let beyond = libm::fabs(d) - self.dead_zone;
        // Within the dead zone, or no offset at all (NaN).
        if beyond.is_nan() || beyond <= 0.0 {
            return 0.0;
        }
        libm::copysign((beyond * self.speed).min(self.max_speed), d)
    }

    /// Whether an offset `(dx, dy)` from the origin lies within the dead
    /// zone (on both axes).
    fn within(&self, dx: f64, dy: f64) -> bool {
        libm::fabs(dx) <= self.dead_zone && libm::fabs(dy) <= self.dead_zone
    }
}

/// What the autoscroll is doing.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Phase {
    /// Not scrolling (the scroll zones may).
    Idle,
    /// Scrolling by the cursor's offset from `origin`; `left`: the cursor
    /// has been beyond the dead zone; `back_since`: when it came back
    /// within it.
    Scrolling {
        origin: (f64, f64),
        left: bool,
        back_since: Option<f64>,
    },
    /// Just ended by the cursor's return: a dwell completed before the
    /// cursor leaves the dead zone around `origin` is taken (it would
    /// otherwise click where the scroll began).
    Ended { origin: (f64, f64) },
}

/// Scrolling with one marker, time-based (the same speed at any frame
/// rate): the cursor's offset from where the scroll began (the origin)
/// scrolls, faster the further it goes, as a mouse's autoscroll does.
///
/// Rules, exactly:
/// * [`Self::begin`] starts a scroll at the cursor (the embedding calls it
///   when a dwell makes [`ClickGesture::Scroll`](crate::pointer::ClickGesture::Scroll)).
/// * Each [`Self::update`] with the cursor at `(x, y)` scrolls, on each axis
///   on its own, at [`AutoscrollConfig::velocity`] of the offset from the
///   origin (down and right for a cursor below and right of it) for the
///   time since the last update (at most [`MAX_SCROLL_STEP_MS`]). The step
///   is whole px; what is left over carries to the next update. An update
///   without a cursor (the tip lost, paused) scrolls nothing, and the next
///   one counts its time from itself.
/// * It ends:
///   - when the cursor, having left the dead zone, is back within it (on
///     both axes) for `return_ms`; a dwell that then completes before the
///     cursor leaves the dead zone again is taken by [`Self::dwell`] (no
///     click where the scroll began);
///   - on a dwell within the dead zone (the dwell is taken);
///   - on a dwell on the click window (the dwell is not taken: it presses
///     the window's button);
///   - on [`Self::cancel`].
///
///   A dwell beyond the dead zone is the finger holding a speed: it is
///   taken and changes nothing.
/// * Scroll zones (`edge` > 0), while no scroll runs: the cursor resting
///   for `edge_ms` within `edge` px of the viewport's top (bottom) edge,
///   and not over the click window, scrolls up (down) at
///   [`AutoscrollConfig::velocity`] of its depth into the zone plus the
///   dead zone: from 0 at the zone's inner edge to `speed × edge` at the
///   viewport's edge.
///
/// # Examples
///
/// ```
/// use finger_mouse::pointer::{Autoscroll, AutoscrollConfig};
///
/// let mut a = Autoscroll::new(AutoscrollConfig::default()).unwrap();
/// a.begin(400.0, 300.0, 0.0);
/// assert_eq!(a.update(Some((400.0, 380.0)), 0.0, 600.0, false), (0.0, 0.0));
/// // 80 px below the origin: (80 − 30) × 8 = 400 px/s, 40 px in 100 ms.
/// assert_eq!(a.update(Some((400.0, 380.0)), 100.0, 600.0, false), (0.0, 40.0));
/// // Back at the origin for 500 ms: the scroll ends.
/// a.update(Some((400.0, 300.0)), 150.0, 600.0, false);
/// a.update(Some((400.0, 300.0)), 650.0, 600.0, false);
/// assert!(!a.is_scrolling());
/// // The dwell that follows there is taken: no click where it began.
/// assert!(a.dwell(400.0, 300.0, false));
/// ```
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Autoscroll {
    config: AutoscrollConfig,
    phase: Phase,
    /// The last update's time with a cursor, ms (none: the next counts none).
    last_ms: Option<f64>,
    /// The fraction of a px left over on each axis.
    carry: (f64, f64),
    /// Since when the cursor rests in a scroll zone, and whether it is the
    /// bottom one (none: it is not in one).
    edge_since: Option<(bool, f64)>,
}

impl Autoscroll {
    /// An autoscroll with `config`, not scrolling.
    ///
    /// # Errors
    ///
    /// What [`AutoscrollConfig::validate`] says of `config`.
    pub fn new(config: AutoscrollConfig) -> Result<Self, Error> {
        config.validate()?;
        Ok(Autoscroll {
            config,
            phase: Phase::Idle,
            last_ms: None,
            carry: (0.0, 0.0),
            edge_since: None,
        })
    }

    /// The settings.
    pub fn config(&self) -> &AutoscrollConfig {
        &self.config
    }

    /// Whether a scroll runs (begun, not ended).
    pub fn is_scrolling(&self) -> bool {
        matches!(self.phase, Phase::Scrolling { .. })
    }

    /// Whether [`Self::dwell`] may take a dwell now: a scroll runs, or one
    /// just ended by the cursor's return (until the cursor leaves the dead
    /// zone or the next dwell). While false, no dwell is taken.
    pub fn takes_dwells(&self) -> bool {
        !matches!(self.phase, Phase::Idle)
    }

    /// Where the running scroll began (none: no scroll runs).
    pub fn origin(&self) -> Option<(f64, f64)> {
        match self.phase {
            Phase::Scrolling { origin, .. } => Some(origin),
            _ => None,
        }
    }

    /// Begins a scroll with its origin at the cursor `(x, y)` at `t_ms`
    /// (one already running begins again from here). A non-finite
    /// coordinate begins nothing.
    pub fn begin(&mut self, x: f64, y: f64, t_ms: f64) {
        if !(x.is_finite() && y.is_finite()) {
            return;
        }
        self.phase = Phase::Scrolling {
            origin: (x, y),
            left: false,
            back_since: None,
        };
        self.last_ms = t_ms.is_finite().then_some(t_ms);
        self.carry = (0.0, 0.0);
        self.edge_since = None;
    }

    /// One frame at `t_ms` with the cursor at `at` (none: the tip is not
    /// seen), in a viewport `height` px tall; `on_window`: the cursor is
    /// over the click window (no zone scrolls there). Returns the whole px
    /// to scroll by now, `(dx, dy)`.
    pub fn update(
        &mut self,
        at: Option<(f64, f64)>,
        t_ms: f64,
        height: f64,
        on_window: bool,
    ) -> (f64, f64) {
        let Some((x, y)) = at.filter(|&(x, y)| x.is_finite() && y.is_finite()) else {
            self.last_ms = None;
            self.edge_since = None;
            return (0.0, 0.0);
        };
        let t = t_ms.is_finite().then_some(t_ms);
        let dt = match (self.last_ms, t) {
            (Some(last), Some(now)) => (now - last).clamp(0.0, MAX_SCROLL_STEP_MS),
            _ => 0.0,
        };
        if t.is_some() {
            self.last_ms = t;
        }
        let c = self.config;
        let velocity = match self.phase {
            Phase::Scrolling {
                origin,
                left,
                back_since,
            } => {
                let (dx, dy) = (x - origin.0, y - origin.1);
                if !c.within(dx, dy) {
                    self.phase = Phase::Scrolling {
                        origin,
                        left: true,
                        back_since: None,
                    };
                    (c.velocity(dx), c.velocity(dy))
                } else {
                    let since = back_since.or(t.filter(|_| left));
                    if let (Some(since), Some(now)) = (since, t)
                        && now - since >= c.return_ms
                    {
                        self.end(origin);
                        return (0.0, 0.0);
                    }
                    self.phase = Phase::Scrolling {
                        origin,
                        left,
                        back_since: since,
                    };
                    (0.0, 0.0)
                }
            }
            Phase::Ended { origin } => {
                if !c.within(x - origin.0, y - origin.1) {
                    self.phase = Phase::Idle;
                }
                (0.0, self.edge_velocity(y, t, height, on_window))
            }
            Phase::Idle => (0.0, self.edge_velocity(y, t, height, on_window)),
        };
        self.step(velocity, dt)
    }

    /// A dwell completed at `(x, y)`, on the click window (`on_window`) or
    /// not: whether the autoscroll takes it (nothing else may act on it).
    /// Ends a running scroll as the rules say.
    pub fn dwell(&mut self, x: f64, y: f64, on_window: bool) -> bool {
        let c = self.config;
        match self.phase {
            Phase::Idle => false,
            Phase::Ended { origin } => {
                self.phase = Phase::Idle;
                !on_window && c.within(x - origin.0, y - origin.1)
            }
            Phase::Scrolling { origin, .. } => {
                if on_window {
                    self.stop();
                    return false;
                }
                if c.within(x - origin.0, y - origin.1) {
                    self.stop();
                }
                true
            }
        }
    }

    /// Ends a running scroll without a dwell (the tip lost for good, a
    /// pause, a stop); returns whether one ran.
    pub fn cancel(&mut self) -> bool {
        let was = self.is_scrolling();
        self.stop();
        self.edge_since = None;
        was
    }

    /// The scroll ends by the cursor's return to `origin`.
    fn end(&mut self, origin: (f64, f64)) {
        self.phase = Phase::Ended { origin };
        self.carry = (0.0, 0.0);
    }

    /// The scroll ends, and nothing follows.
    fn stop(&mut self) {
        self.phase = Phase::Idle;
        self.carry = (0.0, 0.0);
    }

    /// The scroll zones' vertical speed with the cursor at height `y`.
    fn edge_velocity(&mut self, y: f64, t: Option<f64>, height: f64, on_window: bool) -> f64 {
        let c = self.config;
        let depth = if c.edge <= 0.0 || on_window || !height.is_finite() {
            0.0
        } else if y < c.edge {
            y - c.edge
        } else if y > height - 1.0 - c.edge {
            y - (height - 1.0 - c.edge)
        } else {
            0.0
        };
        if depth == 0.0 {
            self.edge_since = None;
            return 0.0;
        }
        let Some(now) = t else { return 0.0 };
        let bottom = depth > 0.0;
        let since = match self.edge_since {
            Some((b, since)) if b == bottom => since,
            _ => {
                self.edge_since = Some((bottom, now));
                now
            }
        };
        if now - since < c.edge_ms {
            return 0.0;
        }
        c.velocity(libm::copysign(libm::fabs(depth) + c.dead_zone, depth))
    }

    /// The whole px to scroll at `velocity` (px/s per axis) for `dt_ms`,
    /// the fractions carried over (and dropped where the axis stops).
    fn step(&mut self, velocity: (f64, f64), dt_ms: f64) -> (f64, f64) {
        let axis = |v: f64, carry: &mut f64| {
            if v == 0.0 {
                *carry = 0.0;
                return 0.0;
            }
            let total = *carry + v * dt_ms / 1000.0;
            let whole = libm::trunc(total);
            *carry = total - whole;
            whole
        };
        let (mut cx, mut cy) = self.carry;
        let step = (axis(velocity.0, &mut cx), axis(velocity.1, &mut cy));
        self.carry = (cx, cy);
        step
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const H: f64 = 600.0;

    fn scroll() -> Autoscroll {
        Autoscroll::new(AutoscrollConfig::default()).unwrap()
    }

    /// Updates at `fps` from `t0` for `ms` with the cursor at `at`: the total scrolled and the time reached.
    fn hold(a: &mut Autoscroll, at: (f64, f64), t0: f64, ms: f64, fps: f64) -> ((f64, f64), f64) {
        let (mut sx, mut sy) = (0.0, 0.0);
        let dt = 1000.0 / fps;
        let mut t = t0;
        while t < t0 + ms - 1e-9 {
            t += dt;
            let (dx, dy) = a.update(Some(at), t, H, false);
            sx += dx;
            sy += dy;
        }
        ((sx, sy), t)
    }

    #[test]
    fn the_speed_curve_has_a_dead_zone_a_slope_and_a_cap() {
        let c = AutoscrollConfig::default();
        for d in [0.0, 10.0, -30.0, 30.0] {
            assert_eq!(c.velocity(d), 0.0);
        }
        assert_eq!(c.velocity(31.0), 8.0);
        assert_eq!(c.velocity(-130.0), -800.0);
        assert_eq!(c.velocity(f64::INFINITY), 3000.0);
        assert_eq!(c.velocity(f64::NAN), 0.0);
    }

    #[test]
    fn below_the_origin_scrolls_down_above_it_up_and_sideways_alike() {
        let mut a = scroll();
        a.begin(400.0, 300.0, 0.0);
        // 130 px below: (130 − 30) × 8 = 800 px/s, for 1 s.
        let ((sx, sy), t) = hold(&mut a, (400.0, 430.0), 0.0, 1000.0, 30.0);
        assert_eq!(sx, 0.0);
        assert!((sy - 800.0).abs() <= 1.0, "{sy}");
        let ((_, sy), t) = hold(&mut a, (400.0, 170.0), t, 1000.0, 30.0);
        assert!((sy + 800.0).abs() <= 1.0, "{sy}");
        let ((sx, sy), _) = hold(&mut a, (530.0, 300.0), t, 500.0, 30.0);
        assert!((sx - 400.0).abs() <= 1.0 && sy == 0.0, "{sx} {sy}");
        assert_eq!(a.origin(), Some((400.0, 300.0)));
    }

    #[test]
    fn the_speed_does_not_depend_on_the_frame_rate() {
        let mut totals = Vec::new();
        for fps in [15.0, 30.0, 60.0, 144.0] {
            let mut a = scroll();
            a.begin(0.0, 0.0, 0.0);
            let ((_, sy), _) = hold(&mut a, (0.0, 67.0), 0.0, 2000.0, fps);
            totals.push(sy);
        }
        // (67 − 30) × 8 = 296 px/s, 592 px in 2 s, in whole px.
        for s in totals {
            assert!((s - 592.0).abs() <= 1.0, "{s}");
        }
    }

    #[test]
    fn steps_are_whole_pixels_and_slow_speeds_still_scroll() {
        let mut a = scroll();
        a.begin(0.0, 0.0, 0.0);
        let mut t = 0.0;
        let mut total = 0.0;
        for _ in 0..60 {
            t += 1000.0 / 60.0;
            // 31 px: 8 px/s, 0.13 px a frame.
            let (_, dy) = a.update(Some((0.0, 31.0)), t, H, false);
            assert_eq!(dy, dy.trunc());
            total += dy;
        }
        assert!((total - 8.0).abs() <= 1.0, "{total}");
    }

    #[test]
    fn a_gap_or_a_lost_tip_scrolls_no_more_than_one_step() {
        let mut a = scroll();
        a.begin(0.0, 0.0, 0.0);
        // 5 s with no frame: at most MAX_SCROLL_STEP_MS at 800 px/s.
        assert_eq!(a.update(Some((0.0, 130.0)), 5000.0, H, false), (0.0, 80.0));
        assert_eq!(a.update(None, 5100.0, H, false), (0.0, 0.0));
        // The first frame after a lost one counts no time.
        assert_eq!(a.update(Some((0.0, 130.0)), 9000.0, H, false), (0.0, 0.0));
        assert_eq!(a.update(Some((0.0, 130.0)), 9050.0, H, false), (0.0, 40.0));
        // Time going back, or none, scrolls nothing.
        assert_eq!(a.update(Some((0.0, 130.0)), 8000.0, H, false), (0.0, 0.0));
        assert_eq!(a.update(Some((0.0, 130.0)), f64::NAN, H, false), (0.0, 0.0));
        assert!(a.is_scrolling());
    }

    #[test]
    fn coming_back_ends_after_return_ms_and_the_next_dwell_there_is_taken() {
        let mut a = scroll();
        a.begin(100.0, 100.0, 0.0);
        // Never left: staying at the origin does not end it.
        let (_, t) = hold(&mut a, (100.0, 100.0), 0.0, 3000.0, 30.0);
        assert!(a.is_scrolling());
        let (_, t) = hold(&mut a, (100.0, 200.0), t, 500.0, 30.0);
        let (_, t) = hold(&mut a, (110.0, 90.0), t, 400.0, 30.0);
        assert!(a.is_scrolling(), "400 ms back is not 500");
        let (_, t) = hold(&mut a, (110.0, 90.0), t, 150.0, 30.0);
        assert!(!a.is_scrolling());
        assert_eq!(a.origin(), None);
        assert!(a.takes_dwells());
        // The dwell that follows in the dead zone is taken, once.
        assert!(a.dwell(105.0, 95.0, false));
        assert!(!a.takes_dwells());
        assert!(!a.dwell(105.0, 95.0, false));
        // Leaving the dead zone first: the dwell is an ordinary one.
        a.begin(100.0, 100.0, t);
        let (_, t) = hold(&mut a, (100.0, 200.0), t, 200.0, 30.0);
        let (_, t) = hold(&mut a, (100.0, 100.0), t, 600.0, 30.0);
        assert!(!a.is_scrolling());
        hold(&mut a, (300.0, 100.0), t, 100.0, 30.0);
        assert!(!a.dwell(300.0, 100.0, false));
    }

    #[test]
    fn going_out_again_before_return_ms_keeps_scrolling() {
        let mut a = scroll();
        a.begin(0.0, 0.0, 0.0);
        let (_, t) = hold(&mut a, (0.0, 100.0), 0.0, 200.0, 30.0);
        let (_, t) = hold(&mut a, (0.0, 0.0), t, 400.0, 30.0);
        let (_, t) = hold(&mut a, (0.0, 100.0), t, 100.0, 30.0);
        let (_, _) = hold(&mut a, (0.0, 0.0), t, 400.0, 30.0);
        assert!(a.is_scrolling());
    }

    #[test]
    fn dwells_end_it_in_the_dead_zone_or_on_the_window_and_hold_a_speed_beyond() {
        let mut a = scroll();
        assert!(
            !a.dwell(0.0, 0.0, false),
            "no scroll: the dwell is not taken"
        );
        a.begin(0.0, 0.0, 0.0);
        assert!(a.dwell(0.0, 200.0, false));
        assert!(
            a.is_scrolling(),
            "beyond the dead zone a dwell holds the speed"
        );
        assert!(a.dwell(20.0, -20.0, false));
        assert!(!a.is_scrolling());
        assert!(
            !a.dwell(0.0, 0.0, false),
            "ended by a dwell: nothing more is taken"
        );
        a.begin(0.0, 0.0, 0.0);
        assert!(
            !a.dwell(900.0, 10.0, true),
            "the window's button gets its dwell"
        );
        assert!(!a.is_scrolling());
        a.begin(0.0, 0.0, 0.0);
        assert!(a.cancel());
        assert!(!a.cancel());
        a.begin(f64::NAN, 0.0, 0.0);
        assert!(!a.is_scrolling());
    }

    #[test]
    fn edge_zones_scroll_after_resting_and_are_off_by_default() {
        let mut a = scroll();
        let ((_, sy), _) = hold(&mut a, (300.0, 595.0), 0.0, 2000.0, 30.0);
        assert_eq!(sy, 0.0, "no zones by default");
        let mut a = Autoscroll::new(AutoscrollConfig {
            edge: 40.0,
            ..AutoscrollConfig::default()
        })
        .unwrap();
        // 30 px into the bottom zone (y = 599 − 40 + 30): 30 × 8 = 240 px/s, after 500 ms.
        let ((_, sy), t) = hold(&mut a, (300.0, 589.0), 0.0, 500.0, 30.0);
        assert_eq!(sy, 0.0);
        // (Within a frame's worth: the zone may start a frame late.)
        let ((_, sy), t) = hold(&mut a, (300.0, 589.0), t, 1000.0, 30.0);
        assert!((sy - 240.0).abs() <= 9.0, "{sy}");
        let ((_, sy), t) = hold(&mut a, (300.0, 5.0), t, 1500.0, 30.0);
        assert!((sy + 280.0).abs() <= 10.0, "{sy}");
        // Not over the click window, not in the middle.
        let mut total = 0.0;
        let mut u = t;
        for _ in 0..60 {
            u += 33.0;
            total += a.update(Some((300.0, 5.0)), u, H, true).1;
            total += a.update(Some((300.0, 300.0)), u + 1.0, H, false).1;
        }
        assert_eq!(total, 0.0);
        // A running scroll has no zones.
        a.begin(300.0, 589.0, u);
        let ((_, sy), _) = hold(&mut a, (300.0, 589.0), u, 1000.0, 30.0);
        assert_eq!(sy, 0.0);
    }

    #[test]
    fn every_setting_is_checked() {
        let ok = AutoscrollConfig::default();
        let bad = [
            (
                "deadZone",
                AutoscrollConfig {
                    dead_zone: -1.0,
                    ..ok
                },
            ),
            ("speed", AutoscrollConfig { speed: 0.0, ..ok }),
            (
                "maxSpeed",
                AutoscrollConfig {
                    max_speed: f64::NAN,
                    ..ok
                },
            ),
            (
                "returnMs",
                AutoscrollConfig {
                    return_ms: 1e5,
                    ..ok
                },
            ),
            ("edge", AutoscrollConfig { edge: 501.0, ..ok }),
            (
                "edgeMs",
                AutoscrollConfig {
                    edge_ms: -1.0,
                    ..ok
                },
            ),
        ];
        for (name, c) in bad {
            let e = Autoscroll::new(c).unwrap_err().to_string();
            assert!(e.starts_with(name), "{e}");
        }
    }
}
