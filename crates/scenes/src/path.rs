//! The fingertip's trajectory: minimum-jerk lines and arcs, pauses and
//! jumps chained through waypoints.

use glam::Vec2;

/// The minimum-jerk profile between `x0` and `x1`:
/// `x0 + (x1 − x0)(10τ³ − 15τ⁴ + 6τ⁵)`, with `tau` clamped to `0..=1`
/// (a NaN `tau` counts as 0).
///
/// ```
/// use finger_mouse_scenes::min_jerk;
/// assert_eq!(min_jerk(2.0, 6.0, 0.0), 2.0);
/// assert_eq!(min_jerk(2.0, 6.0, 0.5), 4.0);
/// assert_eq!(min_jerk(2.0, 6.0, 1.0), 6.0);
/// ```
pub fn min_jerk(x0: f32, x1: f32, tau: f32) -> f32 {
    // In f64, so that the f32 result is monotone in `tau`.
    let t = if tau.is_nan() {
        0.0
    } else {
        tau.clamp(0.0, 1.0)
    } as f64;
    let s = t * t * t * (10.0 + t * (-15.0 + 6.0 * t));
    (x0 as f64 + (x1 as f64 - x0 as f64) * s) as f32
}

/// The point at angle `a` on the circle of `radius` about `centre`.
#[inline]
pub(super) fn on_circle(centre: Vec2, radius: f32, a: f32) -> Vec2 {
    centre + radius * Vec2::new(libm::cosf(a), libm::sinf(a))
}

/// An elliptical arc about `centre` with semi-axes `radii` turned by the
/// angle whose cosine and sine are `tilt`, parameter angle `a0 .. a0 +
/// sweep`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct EllipseArc {
    centre: Vec2,
    radii: Vec2,
    tilt: Vec2,
    a0: f32,
    sweep: f32,
}

impl EllipseArc {
    /// The point at parameter angle `a`.
    #[inline]
    fn at(&self, a: f32) -> Vec2 {
        let local = self.radii * Vec2::new(libm::cosf(a), libm::sinf(a));
        self.centre + self.tilt.rotate(local)
    }
}

/// How a segment moves the tip.
#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    /// Straight line from `from` to the segment's end.
    Line { from: Vec2 },
    /// Circular arc about `centre`, angle `a0 .. a0 + sweep`.
    Arc {
        centre: Vec2,
        radius: f32,
        a0: f32,
        sweep: f32,
    },
    /// Elliptical arc.
    Ellipse(EllipseArc),
    /// Rest at the segment's end.
    Pause,
    /// Instant displacement (`frames == 0`).
    Jump { from: Vec2 },
}

impl Kind {
    /// The same motion with every point mapped by `m` and lengths scaled
    /// by `k`.
    fn mapped(self, k: f32, m: impl Fn(Vec2) -> Vec2) -> Kind {
        match self {
            Kind::Line { from } => Kind::Line { from: m(from) },
            Kind::Jump { from } => Kind::Jump { from: m(from) },
            Kind::Pause => Kind::Pause,
            Kind::Arc {
                centre,
                radius,
                a0,
                sweep,
            } => Kind::Arc {
                centre: m(centre),
                radius: radius * k,
                a0,
                sweep,
            },
            Kind::Ellipse(e) => Kind::Ellipse(EllipseArc {
                centre: m(e.centre),
                radii: e.radii * k,
                ..e
            }),
        }
    }

    fn is_finite(&self) -> bool {
        match *self {
            Kind::Line { from } | Kind::Jump { from } => from.is_finite(),
            Kind::Arc { centre, radius, .. } => centre.is_finite() && radius.is_finite(),
            Kind::Ellipse(e) => e.centre.is_finite() && e.radii.is_finite(),
            Kind::Pause => true,
        }
    }
}

/// One timed piece of a path, from `t0` for `frames`, ending at `end`.
#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    t0: f32,
    frames: f32,
    end: Vec2,
    kind: Kind,
}

impl Segment {
    /// The position at `tau` (0..1) of the way through.
    fn position(&self, tau: f32) -> Vec2 {
        match self.kind {
            Kind::Line { from } => Vec2::new(
                min_jerk(from.x, self.end.x, tau),
                min_jerk(from.y, self.end.y, tau),
            ),
            Kind::Arc {
                centre,
                radius,
                a0,
                sweep,
            } => on_circle(centre, radius, min_jerk(a0, a0 + sweep, tau)),
            Kind::Ellipse(e) => e.at(min_jerk(e.a0, e.a0 + e.sweep, tau)),
            Kind::Pause => self.end,
            Kind::Jump { from } => from,
        }
    }
}

/// A fingertip trajectory: segments chained through waypoints, each timed by
/// the minimum-jerk profile (so the tip starts and stops each segment at rest,
/// as in natural pointing and handwriting strokes).
///
/// Time is measured in frames from 0 to [`Path::duration`]; positions are in
/// pixels. Build one with [`Path::new`] and the chaining methods:
///
/// ```
/// use finger_mouse_scenes::Path;
/// let p = Path::new((10.0, 10.0))
///     .line_to((50.0, 10.0), 20.0)
///     .pause(5.0)
///     .arc((50.0, 30.0), std::f32::consts::PI, 30.0)
///     .jump_to((100.0, 100.0));
/// assert_eq!(p.duration(), 55.0);
/// assert_eq!(p.position(20.0), (50.0, 10.0));
/// let (x, y) = p.position(54.999);
/// assert!((x - 50.0).abs() < 0.01 && (y - 50.0).abs() < 0.01);
/// assert_eq!(p.position(55.0), (100.0, 100.0));
/// ```
///
/// Durations that are negative or not finite count as 0 (a line or arc of
/// zero duration is a jump); [`Scene::from_path`](super::Scene::from_path)
/// rejects non-finite points.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    start: Vec2,
    segments: Vec<Segment>,
}

fn clean_frames(frames: f32) -> f32 {
    if frames.is_finite() && frames > 0.0 {
        frames
    } else {
        0.0
    }
}

impl Path {
    /// A path resting at `start`, of duration 0.
    pub fn new(start: (f32, f32)) -> Path {
        Path {
            start: start.into(),
            segments: Vec::new(),
        }
    }

    /// The position at the end of the path.
    pub fn end(&self) -> (f32, f32) {
        self.end_point().into()
    }

    /// [`Path::end`] as a vector.
    pub(super) fn end_point(&self) -> Vec2 {
        self.segments.last().map_or(self.start, |s| s.end)
    }

    /// The duration in frames.
    pub fn duration(&self) -> f32 {
        self.segments.last().map_or(0.0, |s| s.t0 + s.frames)
    }

    #[inline(never)]
    fn push(mut self, frames: f32, end: Vec2, kind: Kind) -> Path {
        let t0 = self.duration();
        self.segments.push(Segment {
            t0,
            frames,
            end,
            kind,
        });
        self
    }

    /// A straight minimum-jerk stroke to `to`, lasting `frames`.
    #[inline(never)]
    pub fn line_to(self, to: (f32, f32), frames: f32) -> Path {
        let frames = clean_frames(frames);
        if frames == 0.0 {
            return self.jump_to(to);
        }
        let from = self.end_point();
        self.push(frames, to.into(), Kind::Line { from })
    }

    /// A circular arc about `centre`, starting at the current position and
    /// turning by `sweep` radians in `frames`, the angle following the
    /// minimum-jerk profile. Positive `sweep` turns clockwise on screen
    /// (x right, y down).
    #[inline(never)]
    pub fn arc(self, centre: (f32, f32), sweep: f32, frames: f32) -> Path {
        let centre = Vec2::from(centre);
        let from = self.end_point() - centre;
        let radius = from.length();
        let a0 = libm::atan2f(from.y, from.x);
        let sweep = if sweep.is_finite() { sweep } else { 0.0 };
        let end = on_circle(centre, radius, a0 + sweep);
        let frames = clean_frames(frames);
        if frames == 0.0 {
            return self.jump_to(end.into());
        }
        self.push(
            frames,
            end,
            Kind::Arc {
                centre,
                radius,
                a0,
                sweep,
            },
        )
    }

    /// An elliptical arc about `centre` through the current position: its
    /// axes are turned by `tilt` radians, its second semi-axis is `aspect`
    /// times its first, and the parameter angle turns by `sweep` radians in
    /// `frames` along the minimum-jerk profile (positive: clockwise on
    /// screen). With `aspect` 1 it is [`Path::arc`]'s circle.
    #[inline(never)]
    pub(super) fn ellipse(
        self,
        centre: Vec2,
        aspect: f32,
        tilt: f32,
        sweep: f32,
        frames: f32,
    ) -> Path {
        let tilt = Vec2::new(libm::cosf(tilt), libm::sinf(tilt));
        // The current position in the ellipse's axes (turned back by −tilt).
        let local = Vec2::new(tilt.x, -tilt.y).rotate(self.end_point() - centre);
        let rx = libm::hypotf(local.x, local.y / aspect);
        let a0 = libm::atan2f(local.y / aspect, local.x);
        let arc = EllipseArc {
            centre,
            radii: Vec2::new(rx, rx * aspect),
            tilt,
            a0,
            sweep: if sweep.is_finite() { sweep } else { 0.0 },
        };
        let end = arc.at(a0 + arc.sweep);
        let frames = clean_frames(frames);
        if frames == 0.0 {
            return self.jump_to(end.into());
        }
        self.push(frames, end, Kind::Ellipse(arc))
    }

    /// Rest for `frames`.
    #[inline(never)]
    pub fn pause(self, frames: f32) -> Path {
        let frames = clean_frames(frames);
        if frames == 0.0 {
            return self;
        }
        let end = self.end_point();
        self.push(frames, end, Kind::Pause)
    }

    /// An instant displacement to `to` (as when the camera drops frames): at
    /// times before the jump the position is the old one, from the jump on
    /// the new one.
    #[inline(never)]
    pub fn jump_to(self, to: (f32, f32)) -> Path {
        let from = self.end_point();
        self.push(0.0, to.into(), Kind::Jump { from })
    }

    /// The position at time `t` (frames), clamped to `0..=duration`; a NaN
    /// `t` counts as 0.
    pub fn position(&self, t: f32) -> (f32, f32) {
        self.at(t).into()
    }

    /// [`Path::position`] as a vector.
    pub(super) fn at(&self, t: f32) -> Vec2 {
        let t = if t.is_nan() { 0.0 } else { t.max(0.0) };
        if t >= self.duration() {
            return self.end_point();
        }
        // First segment that ends after t; jumps (frames = 0) at or before t
        // are skipped, so they are in effect from their own time on.
        let i = self.segments.partition_point(|s| s.t0 + s.frames <= t);
        let Some(seg) = self.segments.get(i) else {
            return self.end_point();
        };
        seg.position((t - seg.t0) / seg.frames)
    }

    /// Sum of the jumps at times in `(t0, t1]`.
    pub(super) fn jumps_between(&self, t0: f32, t1: f32) -> Vec2 {
        let mut d = Vec2::ZERO;
        for s in &self.segments {
            if let Kind::Jump { from } = s.kind
                && s.t0 > t0
                && s.t0 <= t1
            {
                d += s.end - from;
            }
        }
        d
    }

    /// The path scaled by `k` about the origin, then shifted by `offset`.
    #[inline(never)]
    pub(super) fn transformed(&self, k: f32, offset: Vec2) -> Path {
        let m = |p: Vec2| p * k + offset;
        Path {
            start: m(self.start),
            segments: self
                .segments
                .iter()
                .map(|s| Segment {
                    t0: s.t0,
                    frames: s.frames,
                    end: m(s.end),
                    kind: s.kind.mapped(k, m),
                })
                .collect(),
        }
    }

    /// The same motion at another frame rate: every time multiplied by
    /// `factor` (0.5: the motion of a 30 fps path over the frames of a
    /// 15 fps clip).
    #[inline(never)]
    pub(super) fn retimed(&self, factor: f32) -> Path {
        Path {
            start: self.start,
            segments: self
                .segments
                .iter()
                .map(|s| Segment {
                    t0: s.t0 * factor,
                    frames: s.frames * factor,
                    ..*s
                })
                .collect(),
        }
    }

    /// Whether every point and radius of the path is finite.
    pub(super) fn is_finite(&self) -> bool {
        self.start.is_finite()
            && self
                .segments
                .iter()
                .all(|s| s.end.is_finite() && s.kind.is_finite())
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    #[test]
    fn min_jerk_endpoints_and_monotone() {
        assert_eq!(min_jerk(3.0, 9.0, 0.0), 3.0);
        assert_eq!(min_jerk(3.0, 9.0, 1.0), 9.0);
        assert_eq!(min_jerk(3.0, 9.0, -1.0), 3.0);
        assert_eq!(min_jerk(3.0, 9.0, 2.0), 9.0);
        assert_eq!(min_jerk(3.0, 9.0, f32::NAN), 3.0);
        let mut prev = 3.0;
        for k in 1..=1000 {
            let v = min_jerk(3.0, 9.0, k as f32 / 1000.0);
            assert!(v >= prev);
            prev = v;
        }
        // Peak speed 1.875 (x1 − x0) / T at the middle.
        let d = (min_jerk(0.0, 1.0, 0.5005) - min_jerk(0.0, 1.0, 0.4995)) / 0.001;
        assert!((d - 1.875).abs() < 1e-2, "{d}");
    }

    #[test]
    fn ellipse_starts_here_and_keeps_its_shape() {
        let (c, aspect, tilt) = (Vec2::new(100.0, 80.0), 0.5, 0.7f32);
        let p =
            Path::new((160.0, 95.0)).ellipse(c, aspect, tilt, -1.25 * std::f32::consts::TAU, 40.0);
        assert_eq!(p.duration(), 40.0);
        let start = p.at(0.0);
        assert!((start - Vec2::new(160.0, 95.0)).length() < 1e-3, "{start}");
        // Every point lies on the same ellipse: (u/rx)² + (v/ry)² = 1 in its axes.
        let (cs, sn) = (tilt.cos(), tilt.sin());
        let on = |q: Vec2| {
            let d = q - c;
            let (u, v) = (cs * d.x + sn * d.y, -sn * d.x + cs * d.y);
            u * u + (v / aspect) * (v / aspect)
        };
        let r2 = on(start);
        for k in 0..=40 {
            let q = p.at(k as f32);
            assert!((on(q) / r2 - 1.0).abs() < 1e-4, "{k}: {q}");
        }
        // Scaled with the path.
        let t = p.transformed(2.0, Vec2::new(5.0, 0.0));
        assert!((t.at(13.0) - (p.at(13.0) * 2.0 + Vec2::new(5.0, 0.0))).length() < 1e-3);
    }

    #[test]
    fn path_jump_and_clamping() {
        let p = Path::new((0.0, 0.0))
            .line_to((10.0, 0.0), 10.0)
            .jump_to((50.0, 0.0))
            .line_to((60.0, 0.0), f32::NAN);
        assert_eq!(p.duration(), 10.0);
        assert_eq!(p.position(9.999).0.round(), 10.0);
        assert_eq!(p.position(10.0), (60.0, 0.0));
        assert_eq!(p.position(-5.0), (0.0, 0.0));
        assert_eq!(p.position(f32::NAN), (0.0, 0.0));
        assert_eq!(p.position(f32::INFINITY), (60.0, 0.0));
    }
}
