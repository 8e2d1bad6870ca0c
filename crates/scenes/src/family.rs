//! The held-out scenes' paths: five families drawn at random from a seed
//! ([`FAMILY_NAMES`] says what they are).

use super::path::{Path, on_circle};
use super::random::rng;
use glam::Vec2;
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;
use std::f32::consts::{PI, TAU};

/// The names of the held-out scenes' path families, in a stable order:
/// paths drawn at random from a seed, of five kinds of motion, so that a
/// tracker tuned on one kind can be scored on the others (see
/// [`Split`](super::Split)).
///
/// Every path is drawn in *design pixels*, the pixels of a camera that sees
/// the tape 16 px wide and the frame 240 design px high (so 352 wide at
/// 352×240, 320 at 640×480, 427 at 1280×720), and then scaled by
/// `tape_size / 16`: speeds below are in design px per frame, and a stroke
/// of 25 design px/frame crosses 75 px per frame at 1280×720. Each path is a
/// chain of minimum-jerk segments ([`min_jerk`](super::min_jerk)) of
/// 245 to 730 frames (on average 270 for `targets`, 300 for `scribble`,
/// 380 for `orbits`, 450 for `edge`, 400 for `margins`).
///
/// * `scribble`: handwriting across the frame: letters of 2 to 4 strokes
///   and loops, words, fast strokes between words and flourishes, lines.
/// * `targets`: point-to-point moves between random targets 40 to 220 px
///   apart, a third of them fast, some overshooting or undershooting and
///   corrected, each followed by a rest.
/// * `orbits`: circles and tilted ellipses, several turns each way with
///   reversals, at tangential speeds up to 28 px/frame, then on to the next.
/// * `edge`: the tip slides along a border with part of the tape out of the
///   frame and back; then it leaves, sweeps back across the frame at 45 to
///   55 px/frame (a blurred streak, in view for a few frames), leaves on the
///   other side and re-enters; twice each.
/// * `margins`: the tune side's counterpart of `edge`, by other shapes:
///   loops whose far side bulges past a border (part of the tape out of
///   view); then it leaves, sweeps diagonally past a corner of the frame at
///   40 to 60 px/frame to the next border round, and re-enters there;
///   twice.
pub const FAMILY_NAMES: &[&str] = &["scribble", "targets", "orbits", "edge", "margins"];

/// Frames a path of a family lasts at least (then it ends with a rest).
const MIN_FRAMES: f32 = 240.0;
/// Distance of the stage from the frame's borders, design px.
const MARGIN: f32 = 20.0;

/// A kind of path.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Family {
    Scribble,
    Targets,
    Orbits,
    Edge,
    Margins,
}

/// Where a family's path may go, in design px.
#[derive(Debug, Clone, Copy)]
pub(super) struct Stage {
    /// The frame's size.
    pub(super) frame: Vec2,
    /// The corners of the region the tip stays in (the `edge` family also
    /// goes past the frame's borders that the region reaches).
    pub(super) lo: Vec2,
    pub(super) hi: Vec2,
}

impl Stage {
    /// The whole frame of size `frame` but a margin, or (`room_right`) only
    /// its left 62 %, which leaves room for a distractor on the right.
    pub(super) fn new(frame: Vec2, room_right: bool) -> Stage {
        let right = if room_right {
            0.62 * frame.x
        } else {
            frame.x - MARGIN
        };
        Stage {
            frame,
            lo: Vec2::splat(MARGIN),
            hi: Vec2::new(right, frame.y - MARGIN),
        }
    }

    fn size(&self) -> Vec2 {
        self.hi - self.lo
    }

    fn random_point(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        Vec2::new(
            r.random_range(self.lo.x..=self.hi.x),
            r.random_range(self.lo.y..=self.hi.y),
        )
    }

    fn clamp(&self, p: Vec2) -> Vec2 {
        p.clamp(self.lo, self.hi)
    }

    /// Whether the circle about `c` of radius `radius` lies inside.
    fn holds_circle(&self, c: Vec2, radius: f32) -> bool {
        c.x - radius >= self.lo.x
            && c.x + radius <= self.hi.x
            && c.y - radius >= self.lo.y
            && c.y + radius <= self.hi.y
    }
}

impl Family {
    /// The family called `name` (one of [`FAMILY_NAMES`]).
    pub(super) fn from_name(name: &str) -> Option<Family> {
        match name {
            "scribble" => Some(Family::Scribble),
            "targets" => Some(Family::Targets),
            "orbits" => Some(Family::Orbits),
            "edge" => Some(Family::Edge),
            "margins" => Some(Family::Margins),
            _ => None,
        }
    }

    /// The family's path for `seed` on `stage`, in design px.
    pub(super) fn path(self, seed: u64, stage: &Stage) -> Path {
        let mut r = rng(seed, 0x4641_4D00 + self as u64);
        let p = match self {
            Family::Scribble => scribble(&mut r, stage),
            Family::Targets => targets(&mut r, stage),
            Family::Orbits => orbits(&mut r, stage),
            Family::Edge => edge(&mut r, stage),
            Family::Margins => margins(&mut r, stage),
        };
        p.pause(r.random_range(5.0..10.0))
    }
}

/// The one of `all` whose name, in the same order in `names`, is `name`.
pub(crate) fn by_name<T: Copy>(names: &[&str], all: &[T], name: &str) -> Option<T> {
    names
        .iter()
        .position(|n| *n == name)
        .and_then(|i| all.get(i).copied())
}

/// Frames of a minimum-jerk move of `len` px that peaks at `peak` px/frame
/// (its peak speed is 1.875 times its mean), at least 4.
pub(crate) fn frames_for(len: f32, peak: f32) -> f32 {
    (1.875 * len / peak).max(4.0)
}

/// A peak speed, px/frame: fast (`fast_lo` to 28) with probability
/// `p_fast`, else from `slow.0` to `slow.1`.
fn peak_speed(r: &mut Xoshiro256PlusPlus, p_fast: f64, fast_lo: f32, slow: (f32, f32)) -> f32 {
    if r.random_bool(p_fast) {
        r.random_range(fast_lo..=28.0)
    } else {
        r.random_range(slow.0..slow.1)
    }
}

/// Handwriting across the frame: words of 3 to 5 letters, each letter 2 to
/// 4 strokes (lines and loops, 4 to 16 px/frame, a fifth of them faster)
/// in a cell 22 to 40 px wide on a line; a fast stroke to the next word,
/// now and then a long fast flourish back along the word (a bar, an
/// underline), and a fast return to the start of the next line, 55 px
/// lower.
fn scribble(r: &mut Xoshiro256PlusPlus, st: &Stage) -> Path {
    let line_gap = 55.0f32.min(st.size().y * 0.5);
    let first_line = st.lo.y + 40.0f32.min(st.size().y * 0.5);
    let mut base = r.random_range(first_line..=st.hi.y - 5.0);
    let mut x = st.lo.x + r.random_range(0.0..20.0);
    let mut p = Path::new((x, base)).pause(r.random_range(4.0..10.0));
    while p.duration() < MIN_FRAMES {
        let word_start = x;
        for _ in 0..r.random_range(3..=5) {
            let cell = r.random_range(22.0..40.0);
            if x + cell > st.hi.x {
                break;
            }
            for _ in 0..r.random_range(2..=4) {
                p = letter_stroke(r, p, st, (x, x + cell), base);
            }
            x += cell + r.random_range(4.0..10.0);
        }
        if r.random_bool(0.25) {
            let back = Vec2::new(
                r.random_range(word_start..=x.max(word_start)),
                base + r.random_range(-30.0..10.0),
            );
            p = line(p, st.clamp(back), r.random_range(18.0..=28.0));
        }
        x += r.random_range(25.0..50.0);
        if x > st.hi.x - 40.0 {
            base += line_gap;
            if base > st.hi.y - 5.0 {
                base = first_line + r.random_range(0.0..10.0);
            }
            x = st.lo.x + r.random_range(0.0..25.0);
        }
        // A fast stroke to the next word (or line).
        p = line(p, st.clamp(Vec2::new(x, base)), r.random_range(15.0..=28.0));
        if r.random_bool(0.3) {
            p = p.pause(r.random_range(2.0..8.0));
        }
    }
    p
}

/// One stroke of a letter in the cell `xs` of the line at height `base`: a
/// loop (40 %) or a line to a point of the cell up to 38 px above or 6 px
/// below the line, sometimes followed by a short rest.
fn letter_stroke(
    r: &mut Xoshiro256PlusPlus,
    p: Path,
    st: &Stage,
    xs: (f32, f32),
    base: f32,
) -> Path {
    let peak = peak_speed(r, 0.2, 18.0, (4.0, 16.0));
    let e = p.end_point();
    let mut p = match loop_centre(r, e, st) {
        Some((c, radius)) if r.random_bool(0.4) => {
            let sweep = r.random_range(0.5..1.6f32) * PI * sign(r);
            p.arc(c.into(), sweep, frames_for(sweep.abs() * radius, peak))
        }
        _ => {
            let to = Vec2::new(
                r.random_range(xs.0..xs.1),
                base + r.random_range(-38.0..6.0),
            );
            line(p, st.clamp(to), peak)
        }
    };
    if r.random_bool(0.12) {
        p = p.pause(r.random_range(2.0..6.0));
    }
    p
}

/// The centre and radius of a loop from `e`, 6 to 20 px across, if it fits
/// on the stage.
fn loop_centre(r: &mut Xoshiro256PlusPlus, e: Vec2, st: &Stage) -> Option<(Vec2, f32)> {
    let radius = r.random_range(6.0..20.0);
    let c = on_circle(e, radius, r.random_range(0.0..TAU));
    st.holds_circle(c, radius).then_some((c, radius))
}

/// +1 or −1, evenly.
fn sign(r: &mut Xoshiro256PlusPlus) -> f32 {
    if r.random_bool(0.5) { 1.0 } else { -1.0 }
}

/// Point-to-point moves between random targets, each followed by a rest.
fn targets(r: &mut Xoshiro256PlusPlus, st: &Stage) -> Path {
    let mut p = Path::new(st.random_point(r).into()).pause(r.random_range(10.0..20.0));
    while p.duration() < MIN_FRAMES {
        let e = p.end_point();
        let mut to = st.random_point(r);
        for _ in 0..30 {
            let d = (to - e).length();
            if (40.0..=220.0).contains(&d) {
                break;
            }
            to = st.random_point(r);
        }
        let peak = peak_speed(r, 0.35, 20.0, (6.0, 20.0));
        let frames = frames_for((to - e).length(), peak).max(8.0);
        if r.random_bool(0.35) {
            // Over- or undershoot, off the line a little, then correct.
            let f = r.random_range(0.88..1.12f32);
            let off = (to - e).perp().normalize_or_zero() * r.random_range(-4.0..4.0);
            let first = st.clamp(e + (to - e) * f + off);
            p = p.line_to(first.into(), frames);
            p = p.line_to(to.into(), r.random_range(6.0..10.0));
        } else {
            p = p.line_to(to.into(), frames);
        }
        p = p.pause(r.random_range(8.0..40.0));
    }
    p
}

/// A random ellipse on the stage: its centre, semi-axes, aspect and tilt.
struct Orbit {
    centre: Vec2,
    rx: f32,
    aspect: f32,
    tilt: f32,
}

impl Orbit {
    /// An ellipse 30 to 95 px in its larger semi-axis that fits the stage.
    fn random(r: &mut Xoshiro256PlusPlus, st: &Stage) -> Orbit {
        let fit = 0.5 * st.size().min_element() - 1.0;
        let rx = r.random_range(30.0f32..95.0).min(fit).max(4.0);
        let aspect = r.random_range(0.5..=1.0);
        let tilt = r.random_range(0.0..PI);
        let (c, s) = (libm::cosf(tilt), libm::sinf(tilt));
        let ry = rx * aspect;
        // Half-extents of the tilted ellipse.
        let ext = Vec2::new(
            (rx * rx * c * c + ry * ry * s * s).sqrt(),
            (rx * rx * s * s + ry * ry * c * c).sqrt(),
        );
        let (lo, hi) = (st.lo + ext, (st.hi - ext).max(st.lo + ext));
        let centre = Vec2::new(r.random_range(lo.x..=hi.x), r.random_range(lo.y..=hi.y));
        Orbit {
            centre,
            rx,
            aspect,
            tilt,
        }
    }

    /// The point at parameter angle `a`.
    fn at(&self, a: f32) -> Vec2 {
        let local = Vec2::new(
            self.rx * libm::cosf(a),
            self.rx * self.aspect * libm::sinf(a),
        );
        self.centre + Vec2::new(libm::cosf(self.tilt), libm::sinf(self.tilt)).rotate(local)
    }
}

/// Circles and ellipses, 4 to 7 sweeps of 0.4 to 1.5 turns on each, four
/// fifths of them reversing the last, then on to the next.
fn orbits(r: &mut Xoshiro256PlusPlus, st: &Stage) -> Path {
    let mut o = Orbit::random(r, st);
    let mut p = Path::new(o.at(r.random_range(0.0..TAU)).into()).pause(r.random_range(6.0..12.0));
    loop {
        let mut dir = sign(r);
        for _ in 0..r.random_range(4..=7) {
            if r.random_bool(0.8) {
                dir = -dir;
            }
            let sweep = dir * r.random_range(0.4..1.5f32) * TAU;
            let peak = peak_speed(r, 0.4, 22.0, (10.0, 22.0));
            let frames = frames_for(sweep.abs() * o.rx, peak);
            p = p.ellipse(o.centre, o.aspect, o.tilt, sweep, frames);
            if r.random_bool(0.3) {
                p = p.pause(r.random_range(1.0..4.0));
            }
        }
        if p.duration() >= MIN_FRAMES {
            return p;
        }
        o = Orbit::random(r, st);
        let e = p.end_point();
        let to = o.at(r.random_range(0.0..TAU));
        let peak = r.random_range(10.0..25.0);
        p = p.line_to(to.into(), frames_for((to - e).length(), peak));
        p = p.pause(r.random_range(3.0..8.0));
    }
}

/// A border of the frame.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum Side {
    Left,
    Right,
    Top,
    Bottom,
}

impl Side {
    fn opposite(self) -> Side {
        match self {
            Side::Left => Side::Right,
            Side::Right => Side::Left,
            Side::Top => Side::Bottom,
            Side::Bottom => Side::Top,
        }
    }

    /// The point `along` the border (x for top and bottom, y for left and
    /// right) and `depth` beyond it (negative: inside the frame).
    fn point(self, st: &Stage, along: f32, depth: f32) -> Vec2 {
        match self {
            Side::Left => Vec2::new(-depth, along),
            Side::Right => Vec2::new(st.frame.x + depth, along),
            Side::Top => Vec2::new(along, -depth),
            Side::Bottom => Vec2::new(along, st.frame.y + depth),
        }
    }

    /// A random place along the border within the stage.
    fn random_along(self, r: &mut Xoshiro256PlusPlus, st: &Stage) -> f32 {
        match self {
            Side::Left | Side::Right => r.random_range(st.lo.y..=st.hi.y),
            Side::Top | Side::Bottom => r.random_range(st.lo.x..=st.hi.x),
        }
    }

    /// A random place along the border in the half of the stage away from
    /// the border `other`, which meets this one at a corner.
    fn random_along_away_from(self, r: &mut Xoshiro256PlusPlus, st: &Stage, other: Side) -> f32 {
        let mid = 0.5 * (st.lo + st.hi);
        let (lo, hi) = match (self, other) {
            (Side::Left | Side::Right, Side::Top) => (mid.y, st.hi.y),
            (Side::Left | Side::Right, _) => (st.lo.y, mid.y),
            (_, Side::Left) => (mid.x, st.hi.x),
            _ => (st.lo.x, mid.x),
        };
        r.random_range(lo..=hi)
    }

    /// The unit vector out of the frame through this border.
    fn outward(self) -> Vec2 {
        match self {
            Side::Left => Vec2::NEG_X,
            Side::Right => Vec2::X,
            Side::Top => Vec2::NEG_Y,
            Side::Bottom => Vec2::Y,
        }
    }

    /// The next border round the frame, clockwise.
    fn next(self) -> Side {
        match self {
            Side::Left => Side::Top,
            Side::Top => Side::Right,
            Side::Right => Side::Bottom,
            Side::Bottom => Side::Left,
        }
    }
}

/// The borders the stage reaches (all four, or without the right one when
/// the stage leaves room for a distractor there).
fn open_sides(st: &Stage) -> &'static [Side] {
    if st.hi.x >= st.frame.x - MARGIN - 1.0 {
        &[Side::Left, Side::Right, Side::Top, Side::Bottom]
    } else {
        &[Side::Left, Side::Top, Side::Bottom]
    }
}

/// `p` followed by a line to `to` peaking at `peak` px/frame.
fn line(p: Path, to: Vec2, peak: f32) -> Path {
    let e = p.end_point();
    p.line_to(to.into(), frames_for((to - e).length(), peak))
}

/// To and past the borders: two slides along a border with part of the
/// tape out of view, and two exits with a fast sweep back across the frame
/// and a re-entry.
fn edge(r: &mut Xoshiro256PlusPlus, st: &Stage) -> Path {
    let sides = open_sides(st);
    let mut p = Path::new(st.random_point(r).into()).pause(r.random_range(5.0..10.0));
    for _ in 0..2 {
        let side = sides[r.random_range(0..sides.len())];
        p = slide_along_border(r, p, st, side);
        // Sweeps go from a side to its opposite, both open.
        let across: Vec<Side> = sides
            .iter()
            .copied()
            .filter(|s| sides.contains(&s.opposite()))
            .collect();
        let side = across[r.random_range(0..across.len())];
        p = exit_sweep_reenter(r, p, st, side);
    }
    p
}

/// To the `side`, then 2 or 3 slides along it with the cap's centre from 6
/// px inside to 5 px outside the border (the tape half out of view and
/// more), and back inside.
fn slide_along_border(r: &mut Xoshiro256PlusPlus, p: Path, st: &Stage, side: Side) -> Path {
    let along = side.random_along(r, st);
    let mut p = line(p, side.point(st, along, -18.0), r.random_range(6.0..18.0));
    for _ in 0..r.random_range(2..=3) {
        let along = side.random_along(r, st);
        let depth = r.random_range(-6.0..5.0);
        p = line(p, side.point(st, along, depth), r.random_range(4.0..12.0));
        if r.random_bool(0.4) {
            p = p.pause(r.random_range(2.0..10.0));
        }
    }
    line(p, st.random_point(r), r.random_range(6.0..20.0))
}

/// Out through `side`, a wait out of view, a sweep back across the frame
/// to beyond the opposite side at 45 to 55 px/frame, a wait, and a
/// re-entry from there.
fn exit_sweep_reenter(r: &mut Xoshiro256PlusPlus, p: Path, st: &Stage, side: Side) -> Path {
    const OUT: f32 = 40.0;
    let mut p = line(
        p,
        side.point(st, side.random_along(r, st), OUT),
        r.random_range(10.0..22.0),
    );
    p = p.pause(r.random_range(3.0..8.0));
    // Along the outside to where the sweep starts.
    p = line(
        p,
        side.point(st, side.random_along(r, st), OUT),
        r.random_range(10.0..20.0),
    );
    let far = side.opposite();
    p = line(
        p,
        far.point(st, far.random_along(r, st), OUT),
        r.random_range(45.0..=55.0),
    );
    p = p.pause(r.random_range(3.0..10.0));
    p = line(p, st.random_point(r), r.random_range(10.0..25.0));
    p.pause(r.random_range(3.0..8.0))
}

/// Loops over the borders, and two exits with a diagonal sweep past a
/// corner and a re-entry.
fn margins(r: &mut Xoshiro256PlusPlus, st: &Stage) -> Path {
    let sides = open_sides(st);
    let mut p = Path::new(st.random_point(r).into()).pause(r.random_range(4.0..9.0));
    for _ in 0..2 {
        let side = sides[r.random_range(0..sides.len())];
        p = loops_over_border(r, p, st, side);
        // The sweep goes round a corner to the next open border.
        let corners: Vec<Side> = sides
            .iter()
            .copied()
            .filter(|s| sides.contains(&s.next()))
            .collect();
        let side = corners[r.random_range(0..corners.len())];
        p = exit_diagonal_sweep(r, p, st, side);
    }
    p
}

/// To 14 to 24 px inside the `side`, then 2 or 3 loops (6 to 16 px/frame)
/// about a centre between the tip and the border whose far side reaches 0
/// to 6 px past it (the tape partly out of view), each from a new place
/// along the border, and back inside.
fn loops_over_border(r: &mut Xoshiro256PlusPlus, p: Path, st: &Stage, side: Side) -> Path {
    let mut p = p;
    for _ in 0..r.random_range(2..=3) {
        let depth = r.random_range(14.0..24.0);
        let radius = 0.5 * (depth + r.random_range(0.0..6.0));
        // Along the border, the loop stays on the stage.
        let along = side.random_along(r, st);
        let along = match side {
            Side::Left | Side::Right => along.clamp(st.lo.y + radius, st.hi.y - radius),
            Side::Top | Side::Bottom => along.clamp(st.lo.x + radius, st.hi.x - radius),
        };
        let start = side.point(st, along, -depth);
        p = line(p, start, r.random_range(8.0..20.0));
        let sweep = r.random_range(0.6..1.4f32) * TAU * sign(r);
        let centre = start + radius * side.outward();
        let peak = r.random_range(6.0..16.0);
        p = p.arc(centre.into(), sweep, frames_for(sweep.abs() * radius, peak));
        if r.random_bool(0.3) {
            p = p.pause(r.random_range(2.0..8.0));
        }
    }
    line(p, st.random_point(r), r.random_range(6.0..20.0))
}

/// Out through `side`, a wait out of view, a diagonal sweep at 40 to 60
/// px/frame past the corner to beyond the next border round (from and to
/// the halves of the borders away from that corner, so that it crosses the
/// frame), a wait, and a re-entry from there at 12 to 30 px/frame.
fn exit_diagonal_sweep(r: &mut Xoshiro256PlusPlus, p: Path, st: &Stage, side: Side) -> Path {
    const OUT: f32 = 36.0;
    let next = side.next();
    let from = side.point(st, side.random_along_away_from(r, st, next), OUT);
    let mut p = line(p, from, r.random_range(12.0..24.0));
    p = p.pause(r.random_range(2.0..7.0));
    let to = next.point(st, next.random_along_away_from(r, st, side), OUT);
    p = line(p, to, r.random_range(40.0..=60.0));
    p = p.pause(r.random_range(4.0..12.0));
    p = line(p, st.random_point(r), r.random_range(12.0..30.0));
    p.pause(r.random_range(3.0..8.0))
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    fn stage() -> Stage {
        Stage::new(Vec2::new(352.0, 240.0), false)
    }

    fn samples(p: &Path) -> Vec<Vec2> {
        (0..=p.duration() as usize)
            .map(|i| p.at(i as f32))
            .collect()
    }

    fn peak_speed_of(p: &Path) -> f32 {
        samples(p)
            .windows(2)
            .map(|w| (w[1] - w[0]).length())
            .fold(0.0, f32::max)
    }

    #[test]
    fn families_are_deterministic_per_seed_and_differ_across_seeds() {
        for name in FAMILY_NAMES {
            let f = Family::from_name(name).unwrap();
            for room in [false, true] {
                let st = Stage::new(Vec2::new(352.0, 240.0), room);
                let a = f.path(3, &st);
                assert_eq!(a, f.path(3, &st), "{name}");
                assert_ne!(a, f.path(4, &st), "{name}");
                let n = a.duration();
                assert!((240.0..=800.0).contains(&n), "{name}: {n} frames");
            }
        }
        assert_eq!(Family::from_name("nope"), None);
    }

    #[test]
    fn paths_stay_on_stage_except_the_edge_family() {
        for room in [false, true] {
            let st = Stage::new(Vec2::new(352.0, 240.0), room);
            for name in ["scribble", "targets", "orbits"] {
                let f = Family::from_name(name).unwrap();
                for seed in 0..20 {
                    for q in samples(&f.path(seed, &st)) {
                        let inside = q.cmpge(st.lo - 0.01).all() && q.cmple(st.hi + 0.01).all();
                        assert!(inside, "{name}/{seed}: {q}");
                    }
                }
            }
        }
    }

    #[test]
    fn families_have_fast_strokes() {
        for name in FAMILY_NAMES {
            let f = Family::from_name(name).unwrap();
            let peaks: Vec<f32> = (0..10)
                .map(|s| peak_speed_of(&f.path(s, &stage())))
                .collect();
            let fastest = peaks.iter().copied().fold(0.0, f32::max);
            let slowest = peaks.iter().copied().fold(f32::MAX, f32::min);
            assert!(fastest >= 22.0, "{name}: {peaks:?}");
            assert!(slowest >= 10.0, "{name}: {peaks:?}");
            if !["edge", "margins"].contains(name) {
                assert!(fastest <= 30.0, "{name}: {peaks:?}");
            }
        }
    }

    #[test]
    fn orbits_reverse() {
        for seed in 0..5 {
            let q = samples(&Family::Orbits.path(seed, &stage()));
            let mut signs = Vec::new();
            for w in q.windows(3) {
                let cross = (w[1] - w[0]).perp_dot(w[2] - w[1]);
                if cross.abs() > 0.5 {
                    signs.push(cross > 0.0);
                }
            }
            let flips = signs.windows(2).filter(|w| w[0] != w[1]).count();
            assert!(flips >= 3, "{seed}: {flips} reversals");
        }
    }

    #[test]
    fn edge_and_margins_leave_sweep_across_and_come_back() {
        for (family, room) in [Family::Edge, Family::Margins]
            .into_iter()
            .flat_map(|f| [(f, false), (f, true)])
        {
            let st = Stage::new(Vec2::new(352.0, 240.0), room);
            for seed in 0..10 {
                let q = samples(&family.path(seed, &st));
                let outside = |p: Vec2| {
                    p.x < -20.0 || p.y < -20.0 || p.x > st.frame.x + 20.0 || p.y > st.frame.y + 20.0
                };
                let near_border = |p: Vec2| {
                    let d = p.x.min(p.y).min(st.frame.x - p.x).min(st.frame.y - p.y);
                    (-5.0..=6.0).contains(&d)
                };
                let out = q.iter().filter(|&&p| outside(p)).count();
                assert!(out >= 10, "{seed}: {out} frames out");
                assert!(q.iter().any(|&p| near_border(p)), "{seed}");
                // A fast sweep in view.
                let fast_in_view = q
                    .windows(2)
                    .filter(|w| !outside(w[1]) && (w[1] - w[0]).length() > 40.0)
                    .count();
                assert!(fast_in_view >= 2, "{seed}: {fast_in_view}");
                assert!(!outside(q[0]) && !outside(*q.last().unwrap()), "{seed}");
                if room {
                    let right = q.iter().map(|p| p.x).fold(f32::MIN, f32::max);
                    assert!(right <= st.hi.x + 0.01, "{seed}: {right}");
                }
            }
        }
    }
}
