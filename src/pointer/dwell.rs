//! Dwell clicking: [`DwellConfig`], the settings, and `Dwell`, the pointer's
//! dwell bookkeeping (the anchor, the dwell time, arming and cooldown).

use super::check::{check_f32, check_f64};
use super::length;
use super::pointer_config::MAX_PAGE_SIZE;
use crate::error::Error;
use glam::DVec2;

/// Dwell clicking: a click when the fingertip holds still, within `radius`
/// page px, for `time_ms`; the click lands where the cursor is.
///
/// Stillness is judged on where the fingertip points, not on the cursor: the
/// mean tip of the averaging window *as observed* (before the one-euro
/// filter) mapped to page px with the mapping's page-px-per-camera-px,
/// *before* the dead zone. The dead zone holds the cursor still while a
/// finger crawls slowly across a target; judged on the cursor, such a crawl
/// would fill the ring and click (measured by `finger-mouse eval-pointer`:
/// 6 false clicks per minute of motion with the thesis rule). The one-euro
/// filter trails a finger that starts to move off slowly; judged on its
/// output, the dwell begun where the finger stopped went on while the finger
/// left (up to 3 false clicks on the evaluation's tune side, 1 with the
/// default filter; 0 judged on the observed tip).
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
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for the first field that is not finite or
    /// out of its range: `timeMs` in `(0, 600000]`, `radius` in
    /// `(0, 1000000]` page px, `cooldownMs` and `stableMs` in `[0, 600000]`.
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

/// The pointer's dwell bookkeeping, kept whether or not dwell is on (turning
/// it on live starts from the tracking time already gathered).
#[derive(Debug, Clone, Copy)]
pub(super) struct Dwell {
    /// Continuous tracking time, ms; `None` when not tracking.
    tracked_ms: Option<f64>,
    /// Where the current dwell started (pointed-at position, page px up to
    /// an offset).
    anchor: Option<DVec2>,
    /// The dwell time, ms.
    elapsed: f64,
    /// Whether the current dwell may click.
    armed: bool,
    /// Time since the last click, ms.
    since_click: f64,
    /// Where the cursor was at the last click.
    clicked_at: Option<DVec2>,
}

impl Dwell {
    pub(super) const fn new() -> Self {
        Dwell {
            tracked_ms: None,
            anchor: None,
            elapsed: 0.0,
            armed: true,
            since_click: f64::INFINITY,
            clicked_at: None,
        }
    }

    /// Every update: `dt` ms more since the last click (the cooldown runs
    /// whatever the tip does).
    pub(super) fn pass_time(&mut self, dt: f64) {
        self.since_click += dt;
    }

    /// An update with a tip: adds `dt` to the continuous tracking time (0 on
    /// the first update of a stretch) and returns the time tracked before
    /// this update (`None` on the first).
    pub(super) fn track(&mut self, dt: f64) -> Option<f64> {
        let before = self.tracked_ms;
        self.tracked_ms = Some(match before {
            Some(s) => s + dt,
            None => 0.0,
        });
        before
    }

    /// The current dwell time restarts from 0 (the anchor is kept).
    pub(super) fn restart_time(&mut self) {
        self.elapsed = 0.0;
    }

    /// Tracking is interrupted (tip lost, paused, time jump): the tracking
    /// time and the dwell time restart.
    pub(super) fn interrupt(&mut self) {
        self.tracked_ms = None;
        self.elapsed = 0.0;
    }

    /// One update with the tip in the valid region, after the cursor has
    /// moved to `cursor`: `pointed` is where the tip points, `tracked_before`
    /// what [`Self::track`] returned. Returns `(progress, click)`.
    pub(super) fn step(
        &mut self,
        cfg: &DwellConfig,
        dt: f64,
        tracked_before: Option<f64>,
        pointed: DVec2,
        cursor: DVec2,
    ) -> (f32, bool) {
        let stable = tracked_before.is_some_and(|s| s >= cfg.stable_ms && s.is_finite());
        self.follow(pointed, cursor, cfg.radius as f64, stable, dt);
        if !self.armed {
            return (0.0, false);
        }
        self.fill(cfg, cursor)
    }

    /// Keeps the dwell on `pointed` if it is within `radius` of the anchor
    /// (adding `dt` to the dwell time once tracking is `stable`), else
    /// starts a new dwell there; re-arms after a click once the cursor has
    /// left the click's radius.
    fn follow(&mut self, pointed: DVec2, cursor: DVec2, radius: f64, stable: bool, dt: f64) {
        // After a click, only a cursor that has left the click's radius arms
        // the next dwell: a finger holding still on the target (whose
        // pointed-at position wanders with the tracker's noise while the
        // dead zone holds the cursor) never clicks twice.
        let cursor_left = self.clicked_at.is_none_or(|c| length(cursor - c) > radius);
        match self.anchor {
            Some(a) if length(pointed - a) <= radius => {
                if !self.armed && cursor_left && self.clicked_at.is_some() {
                    self.armed = true;
                    self.elapsed = 0.0;
                    self.anchor = Some(pointed);
                } else if stable && self.armed {
                    self.elapsed += dt;
                }
            }
            Some(_) => {
                self.anchor = Some(pointed);
                self.elapsed = 0.0;
                self.armed = self.armed || cursor_left;
            }
            None => {
                self.anchor = Some(pointed);
                self.elapsed = 0.0;
            }
        }
    }

    /// The ring of an armed dwell: its progress, and the click when the
    /// dwell time has reached `time_ms` and the cooldown has passed.
    fn fill(&mut self, cfg: &DwellConfig, cursor: DVec2) -> (f32, bool) {
        let progress = (self.elapsed / cfg.time_ms).clamp(0.0, 1.0) as f32;
        if self.elapsed >= cfg.time_ms && self.since_click >= cfg.cooldown_ms {
            self.armed = false;
            self.elapsed = 0.0;
            self.since_click = 0.0;
            self.clicked_at = Some(cursor);
            return (1.0, true);
        }
        (progress, false)
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use crate::pointer::Pointer;
    use crate::pointer::PointerStatus;
    use crate::pointer::test_support::{DT, dwell, pointer};
    use std::f64::consts::PI;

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
    fn dwell_judges_the_observed_tip_not_the_smoothed_one() {
        // A one-euro filter so slow (0.05 Hz, β = 0) that its output stays
        // within the 20 page px radius of A long after the tip has moved
        // 40 camera px (≈ 80 page px) to B: judged on the smoothed tip the
        // dwell begun at A would click while the finger is at B. Judged on
        // the observed tip it starts again at B: the click comes 400 ms
        // after the tip arrived there.
        let slow = crate::pointer::OneEuroConfig {
            min_cutoff: 0.05,
            beta: 0.0,
            d_cutoff: 1.0,
        };
        let mut p = pointer(|c| {
            c.dwell = Some(dwell(400.0, 0.0, 0.0));
            c.one_euro = Some(slow);
            c.average_frames = 1;
            c.dead_zone = 0.0;
        });
        let mut clicks = vec![];
        for i in 0..30 {
            // At A for 5 updates (200 ms), then at B from update 5 on.
            let x = if i < 5 { 320.0 } else { 360.0 };
            let t = i as f64 * DT;
            if p.update(Some((x, 240.0)), t).click {
                clicks.push(t);
            }
        }
        assert_eq!(clicks, vec![5.0 * DT + 400.0]);
    }

    #[test]
    fn dwell_off_never_clicks() {
        let mut p = pointer(|_| {});
        for i in 0..500 {
            let s = p.update(Some((320.0, 240.0)), i as f64 * DT);
            assert!(!s.click && s.dwell_progress == 0.0);
        }
    }
}
