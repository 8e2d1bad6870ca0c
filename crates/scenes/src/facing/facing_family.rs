//! [`FacingFamily`]: the facing scenes' paths, drawn from a seed about the
//! person's face, lips and clothes ([`FACING_FAMILY_NAMES`] says what they
//! are).

use super::person::Person;
use crate::family::{by_name, frames_for};
use crate::path::Path;
use crate::random::rng;
use glam::Vec2;
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;
use std::f32::consts::TAU;

/// The facing scenes' path families, in a stable order: the tune side's
/// `reach` and `trace`, the report side's `point` and `wave`
/// ([`Split`](crate::Split)). Paths are drawn in design px (the tape 16 px
/// wide, the frame 240 high) at 30 fps about the person the seed draws,
/// and scaled with the tape; a 15 fps scene runs the same motion over half
/// the frames. Every path keeps the tip in front of the body (over the
/// face, the neck or the clothes, or beside the head), often within one or
/// two tape widths of the lips, and moves fast at times (25 to 60 px/frame
/// at the peak). Each lasts at least 240 frames.
///
/// * `reach` (tune): reaches between targets, a third of them near the
///   lips, a third on the clothes, the rest on the face, beside the head
///   or anywhere in front, 40 % of them fast, some over- or undershooting
///   and corrected, each followed by a rest of 6–30 frames.
/// * `trace` (tune): figures traced in front of the person (circles and
///   ellipses about the mouth, zigzags down the clothes, small loops on
///   the clothes, strokes across the face) at 10–40 px/frame, linked by
///   fast moves (25–60).
/// * `point` (report): point-to-point moves with rests, among them a rest
///   of 15–40 frames beside the mouth (within two tape widths of the lips)
///   and one on the clothes, each followed by a fast move away (35–60
///   px/frame) to a target at least 80 px off.
/// * `wave` (report): fast side-to-side sweeps (25–60 px/frame at the
///   peak, 60–140 px wide, 2–5 reversals) at the height of the face, the
///   lips or the chest, the tip passing in front of the face and the
///   clothes, now and then a rest beside the lips.
pub const FACING_FAMILY_NAMES: &[&str] = &["reach", "trace", "point", "wave"];

/// A facing path family.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FacingFamily {
    Reach,
    Trace,
    Point,
    Wave,
}

/// Frames a path lasts at least, and the stage's distance from the
/// frame's borders (design px).
const MIN_FRAMES: f32 = 240.0;
const MARGIN: f32 = 22.0;

/// Where a facing path may go and what it goes near, design px.
#[derive(Debug, Clone, Copy)]
pub(crate) struct FacingStage {
    lo: Vec2,
    hi: Vec2,
    /// The lips' centre and half-width.
    lips: Vec2,
    lips_half: f32,
    /// The face's centre and half-sizes.
    face: Vec2,
    face_half: Vec2,
    /// The shoulders' top and half-width.
    shoulders: (f32, f32),
}

impl FacingStage {
    /// The stage in front of `person` in a frame `frame` design px large.
    pub(crate) fn new(person: &Person, frame: Vec2) -> FacingStage {
        let face = person.centre;
        let (sy, sw) = person.shoulders();
        let lo = Vec2::new(
            (face.x - sw + 10.0).max(MARGIN),
            (face.y - 0.9 * person.b).max(MARGIN),
        );
        let hi = Vec2::new(
            (face.x + sw - 10.0).min(frame.x - MARGIN),
            frame.y - MARGIN - 3.0,
        );
        FacingStage {
            lo,
            hi,
            lips: person.lips_centre(),
            lips_half: person.lips_half_width(),
            face,
            face_half: Vec2::new(person.a, person.b),
            shoulders: (sy, sw),
        }
    }

    fn clamp(&self, p: Vec2) -> Vec2 {
        p.clamp(self.lo, self.hi)
    }

    fn random_point(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        Vec2::new(
            r.random_range(self.lo.x..=self.hi.x),
            r.random_range(self.lo.y..=self.hi.y),
        )
    }

    /// A point within one or two tape widths (8–32 design px) of the lips'
    /// outline: beside a corner of the mouth, on the chin, or under the
    /// nose.
    fn near_lips(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        let p = match r.random_range(0..4u32) {
            0 | 1 => {
                let side = if r.random_bool(0.5) { 1.0 } else { -1.0 };
                self.lips
                    + Vec2::new(
                        side * (self.lips_half + r.random_range(12.0..30.0f32)),
                        r.random_range(-6.0..6.0f32),
                    )
            }
            2 => {
                self.lips
                    + Vec2::new(
                        r.random_range(-self.lips_half..=self.lips_half),
                        r.random_range(16.0..30.0f32),
                    )
            }
            _ => {
                self.lips + Vec2::new(r.random_range(-8.0..8.0f32), -r.random_range(14.0..20.0f32))
            }
        };
        self.clamp(p)
    }

    /// A point on the clothes.
    fn on_clothes(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        let (sy, sw) = self.shoulders;
        let x = self.face.x + r.random_range(-0.8..0.8f32) * sw;
        let y = r.random_range((sy + 12.0).min(self.hi.y)..=self.hi.y);
        self.clamp(Vec2::new(x, y))
    }

    /// A point on the face.
    fn on_face(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        let h = self.face_half;
        let off = Vec2::new(
            r.random_range(-0.7..0.7f32) * h.x,
            r.random_range(-0.6..0.3f32) * h.y,
        );
        self.clamp(self.face + off)
    }

    /// A point beside the head.
    fn beside_head(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        let side = if r.random_bool(0.5) { 1.0 } else { -1.0 };
        let h = self.face_half;
        let off = Vec2::new(
            side * (h.x + r.random_range(15.0..60.0f32)),
            r.random_range(-1.0..0.5f32) * h.y,
        );
        self.clamp(self.face + off)
    }

    /// A target of `reach`: near the lips (1/3), on the clothes (1/3), on
    /// the face, beside the head or anywhere.
    fn reach_target(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        match r.random_range(0..9u32) {
            0..=2 => self.near_lips(r),
            3..=5 => self.on_clothes(r),
            6 => self.on_face(r),
            7 => self.beside_head(r),
            _ => self.random_point(r),
        }
    }

    /// A target at least `far` px from `from` (or the farthest of a few
    /// tries).
    fn away_from(&self, r: &mut Xoshiro256PlusPlus, from: Vec2, far: f32) -> Vec2 {
        let mut best = self.random_point(r);
        for _ in 0..30 {
            if (best - from).length() >= far {
                break;
            }
            let p = self.random_point(r);
            if (p - from).length() > (best - from).length() {
                best = p;
            }
        }
        best
    }
}

/// A fast peak speed, design px/frame: 25–60.
fn fast(r: &mut Xoshiro256PlusPlus) -> f32 {
    r.random_range(25.0..=60.0)
}

/// `p` followed by a line to `to` peaking at `peak` px/frame.
fn line(p: Path, to: Vec2, peak: f32) -> Path {
    let e = p.end_point();
    p.line_to(to.into(), frames_for((to - e).length(), peak))
}

impl FacingFamily {
    /// The family called `name` (one of [`FACING_FAMILY_NAMES`]).
    pub(crate) fn from_name(name: &str) -> Option<FacingFamily> {
        use FacingFamily::*;
        by_name(FACING_FAMILY_NAMES, &[Reach, Trace, Point, Wave], name)
    }

    /// The family's path for `seed` on `stage`, design px at 30 fps.
    pub(crate) fn path(self, seed: u64, stage: &FacingStage) -> Path {
        let mut r = rng(seed, 0x4641_4300 + self as u64);
        let draw: [fn(&mut Xoshiro256PlusPlus, &FacingStage) -> Path; 4] =
            [reach, trace, point, wave];
        draw[self as usize](&mut r, stage).pause(r.random_range(5.0..10.0))
    }
}

fn reach(r: &mut Xoshiro256PlusPlus, st: &FacingStage) -> Path {
    let mut p = Path::new(st.reach_target(r).into()).pause(r.random_range(8.0..16.0));
    while p.duration() < MIN_FRAMES {
        let e = p.end_point();
        // A target at least 25 px away (of 20 tries).
        let to = (0..20)
            .map(|_| st.reach_target(r))
            .find(|t| (*t - e).length() >= 25.0)
            .unwrap_or_else(|| st.reach_target(r));
        let peak = if r.random_bool(0.4) {
            fast(r)
        } else {
            r.random_range(8.0..22.0)
        };
        if r.random_bool(0.3) {
            let f = r.random_range(0.88..1.12f32);
            let off = (to - e).perp().normalize_or_zero() * r.random_range(-5.0..5.0);
            p = line(p, st.clamp(e + (to - e) * f + off), peak);
            p = p.line_to(to.into(), r.random_range(5.0..9.0));
        } else {
            p = line(p, to, peak);
        }
        p = p.pause(r.random_range(6.0..30.0));
    }
    p
}

fn trace(r: &mut Xoshiro256PlusPlus, st: &FacingStage) -> Path {
    let mut p = Path::new(st.near_lips(r).into()).pause(r.random_range(6.0..12.0));
    while p.duration() < MIN_FRAMES {
        let speed = r.random_range(10.0..40.0f32);
        p = match r.random_range(0..4u32) {
            0 => {
                // About the mouth.
                let radius = st.lips_half + r.random_range(8.0..24.0f32);
                let a0 = r.random_range(0.0..TAU);
                let start = st.clamp(st.lips + radius * Vec2::new(libm::cosf(a0), libm::sinf(a0)));
                let p = line(p, start, fast(r));
                let sweep =
                    r.random_range(0.5..1.5f32) * TAU * if r.random_bool(0.5) { 1.0 } else { -1.0 };
                let frames = frames_for(sweep.abs() * (start - st.lips).length(), speed);
                p.arc(st.lips.into(), sweep, frames)
            }
            1 => {
                // A zigzag down the clothes.
                let start = st.on_clothes(r);
                let mut p = line(
                    p,
                    Vec2::new(start.x, (st.shoulders.0 + 6.0).min(st.hi.y)),
                    fast(r),
                );
                let width = r.random_range(30.0..60.0f32);
                for leg in 0..r.random_range(3..=5) {
                    let e = p.end_point();
                    let dx = if leg % 2 == 0 { width } else { -width };
                    p = line(
                        p,
                        st.clamp(e + Vec2::new(dx, r.random_range(12.0..22.0))),
                        speed,
                    );
                }
                p
            }
            2 => {
                // Small loops on the clothes.
                let radius = r.random_range(10.0..25.0f32);
                let c = st.on_clothes(r);
                let centre = c.clamp(st.lo + radius, (st.hi - radius).max(st.lo + radius));
                let p = line(p, centre + Vec2::new(0.0, radius), fast(r));
                let sweep = r.random_range(1.0..2.5f32) * TAU;
                p.arc(centre.into(), sweep, frames_for(sweep * radius, speed))
            }
            _ => {
                // A stroke across the face, near the lips.
                let side = if r.random_bool(0.5) { 1.0 } else { -1.0 };
                let y = st.lips.y + r.random_range(-30.0..12.0f32);
                let from = st.clamp(Vec2::new(st.face.x - side * (st.face_half.x + 10.0), y));
                let to = st.clamp(Vec2::new(
                    st.face.x + side * (st.face_half.x + 10.0),
                    y + r.random_range(-10.0..10.0),
                ));
                line(line(p, from, fast(r)), to, speed)
            }
        };
        if r.random_bool(0.5) {
            p = p.pause(r.random_range(3.0..15.0));
        }
    }
    p
}

fn point(r: &mut Xoshiro256PlusPlus, st: &FacingStage) -> Path {
    let moves = r.random_range(7..=9usize);
    let mouth_at = r.random_range(1..moves);
    let clothes_at = loop {
        let k = r.random_range(1..moves);
        if k != mouth_at {
            break k;
        }
    };
    let mut p = Path::new(st.random_point(r).into()).pause(r.random_range(8.0..16.0));
    let mut k = 0;
    while k < moves || p.duration() < MIN_FRAMES {
        let e = p.end_point();
        let special = k == mouth_at || k == clothes_at;
        let to = if k == mouth_at {
            st.near_lips(r)
        } else if k == clothes_at {
            st.on_clothes(r)
        } else {
            st.away_from(r, e, 40.0)
        };
        let peak = if r.random_bool(0.35) {
            fast(r)
        } else {
            r.random_range(8.0..22.0)
        };
        p = line(p, to, peak);
        if special {
            // The rest there, then a fast move away.
            p = p.pause(r.random_range(15.0..40.0));
            let away = st.away_from(r, to, 80.0);
            p = line(p, away, r.random_range(35.0..=60.0));
            p = p.pause(r.random_range(4.0..12.0));
        } else {
            p = p.pause(r.random_range(8.0..30.0));
        }
        k += 1;
    }
    p
}

fn wave(r: &mut Xoshiro256PlusPlus, st: &FacingStage) -> Path {
    let mut p = Path::new(st.random_point(r).into()).pause(r.random_range(6.0..12.0));
    while p.duration() < MIN_FRAMES {
        let y = match r.random_range(0..3u32) {
            0 => st.face.y + r.random_range(-0.3..0.2f32) * st.face_half.y,
            1 => st.lips.y + r.random_range(-6.0..8.0f32),
            _ => r.random_range(st.shoulders.0.min(st.hi.y)..=st.hi.y),
        };
        let half = 0.5 * r.random_range(60.0..140.0f32);
        let x0 = st.face.x + r.random_range(-30.0..30.0f32);
        let side = if r.random_bool(0.5) { 1.0 } else { -1.0 };
        p = line(p, st.clamp(Vec2::new(x0 - side * half, y)), fast(r));
        let mut dir = side;
        for _ in 0..r.random_range(3..=6) {
            let to = st.clamp(Vec2::new(x0 + dir * half, y + r.random_range(-8.0..8.0)));
            p = line(p, to, fast(r));
            if r.random_bool(0.3) {
                p = p.pause(r.random_range(2.0..6.0));
            }
            dir = -dir;
        }
        if r.random_bool(0.4) {
            p = line(p, st.near_lips(r), r.random_range(10.0..30.0))
                .pause(r.random_range(10.0..25.0));
        } else {
            p = p.pause(r.random_range(3.0..10.0));
        }
    }
    p
}

#[cfg(test)]
mod tests {
    use super::super::facing_setup::FacingSetup;
    use super::*;

    fn stage(seed: u64) -> FacingStage {
        let frame = Vec2::new(320.0, 240.0);
        FacingStage::new(
            &Person::drawn(seed, frame, &FacingSetup::default(), 0.0),
            frame,
        )
    }

    #[test]
    fn facing_paths_stay_in_front_go_near_the_lips_and_move_fast() {
        for name in FACING_FAMILY_NAMES {
            let f = FacingFamily::from_name(name).unwrap();
            let (mut near, mut total, mut fastest) = (0usize, 0usize, 0.0f32);
            for seed in 1..=10 {
                let st = stage(seed);
                let path = f.path(seed, &st);
                assert_eq!(path, f.path(seed, &st), "{name}");
                assert_ne!(path, f.path(seed + 1, &st), "{name}");
                let n = path.duration();
                assert!((240.0..=900.0).contains(&n), "{name}/{seed}: {n}");
                let pts: Vec<Vec2> = (0..=n as usize).map(|i| path.at(i as f32)).collect();
                for q in &pts {
                    assert!(
                        q.cmpge(st.lo - 0.01).all() && q.cmple(st.hi + 0.01).all(),
                        "{name}/{seed}: {q}"
                    );
                    let d = (*q - st.lips).abs() - Vec2::new(st.lips_half, 6.0);
                    if d.max(Vec2::ZERO).length() <= 32.0 {
                        near += 1;
                    }
                }
                total += pts.len();
                let peak = pts
                    .windows(2)
                    .map(|w| (w[1] - w[0]).length())
                    .fold(0.0, f32::max);
                fastest = fastest.max(peak);
                assert!((20.0..=62.0).contains(&peak), "{name}/{seed}: {peak}");
            }
            assert!(fastest >= 30.0, "{name}: {fastest}");
            let share = near as f32 / total as f32;
            assert!(share > 0.08, "{name}: {share} of frames near the lips");
        }
        assert_eq!(FacingFamily::from_name("scribble"), None);
    }
}
