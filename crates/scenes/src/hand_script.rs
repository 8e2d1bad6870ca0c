//! The two-marker scenes' gesture scripts: the index fingertip's path and
//! the thumb's offset from it, built together frame for frame, with the
//! frames of every pinch and scroll ([`HAND_FAMILY_NAMES`] says what each
//! family does).

use super::facing::Person;
use super::path::Path;
use super::random::rng;
use super::render::{Body, Pose, tape_gap};
use glam::Vec2;
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;

/// The two-marker scenes' script families, in a stable order. Paths are
/// drawn in design px (the tape 16 px wide, the frame 240 high) and scaled
/// with the tape, as the single-marker families are; durations are frames
/// at 30 fps. The thumb's offset from the index tip is in tape widths, in
/// the finger's frame: along the finger towards the hand, and across it
/// towards the thumb's side. Open, it is 2.2 along and 2.4 across (a gap of
/// 3.3 tape widths between the tips), or anywhere from 1.9 to 2.8 along and
/// 2.0 to 3.0 across for `pointing`; pinched, 0.5 and 0.87 (the tapes
/// touch, their centres a tape width apart).
///
/// * `click`: five moves to random targets (6 to 16 px/frame, a fifth of
///   them up to 24), each followed by a rest and a quick pinch: closing in
///   4–6 frames, held 2–6, opening in 4–6. The index tip gives way by 0.3
///   tape widths towards the thumb while the pinch closes, and back while
///   it opens.
/// * `drag`: three drags: a pinch, held 2–4 frames, moved at once 50 to
///   140 px (5 to 10 px/frame), held 3–6 frames, released.
/// * `scroll`: three scrolls, the gesture of issue 15's contract: a pinch
///   held still 11–15 frames (367–500 ms, at least 300), then moved
///   vertically 40 to 100 px (4 to 8 px/frame), held 2–4 frames, released.
/// * `near`: ten near misses: the thumb swings to 30°, 45°, 60°, 75° or
///   90° from the finger's axis (each angle twice, in a random order; 45°
///   is the diagonal, the finger pointing up) and comes straight in until
///   the tapes are 0.5 to 0.8 tape widths apart (the shortest distance
///   between the two tapes' shapes), then goes back, once in three while
///   the hand moves; never a pinch. (Before issue 28: five, along the
///   pinch's line only, the tips 1.8 to 2.4 tape widths apart, gaps of
///   about 0.8 to 1.4.)
/// * `occlusion`: three tight pinches in which one marker covers the other
///   (offset 0.1 along, 0.12 across): closing in 5–7 frames, held 8–16,
///   opening in 5–7. The thumb is drawn over the finger on odd seeds,
///   under it on even ones, so that each marker is the hidden one. As in
///   every family, the pinch is pressed while the tapes touch (their
///   centres at most a tape width apart): here from partway
///   through the closing to partway through the opening.
/// * `pointing`: eight moves with rests and no pinch, the thumb wandering
///   between open poses (for false presses).
/// * `lookalike`: `click`'s script with three clicks and three plain moves,
///   and a static object of the thumb tape's colour on the desk, at least
///   62 px (tape-scaled) from both tips.
pub const HAND_FAMILY_NAMES: &[&str] = &[
    "click",
    "drag",
    "scroll",
    "near",
    "occlusion",
    "pointing",
    "lookalike",
];

/// The thumb's offset when the hand is open, tape widths.
pub(super) const OPEN: Vec2 = Vec2::new(2.2, 2.4);
/// The thumb's offset in a pinch: the tapes touch.
pub(super) const PINCHED: Vec2 = Vec2::new(0.5, 0.87);
/// The thumb's offset in a tight pinch, one marker over the other.
pub(super) const OVER: Vec2 = Vec2::new(0.1, 0.12);
/// How far the index tip gives way towards the thumb as a pinch closes,
/// tape widths.
const GIVE: f32 = 0.3;
/// The directions of the `near` family's near misses: the thumb's offset
/// from the index tip, degrees from the finger's axis (towards the hand)
/// towards the thumb's side. [`PINCHED`] lies at 60°; with the finger
/// pointing up, 45° is the image's diagonal and 90° straight across.
pub(super) const NEAR_ANGLES: [f32; 5] = [30.0, 45.0, 60.0, 75.0, 90.0];
/// The near misses' closest gaps between the tapes, tape widths: at least
/// half a tape width (issue 28).
pub(super) const NEAR_GAP: (f32, f32) = (0.5, 0.8);

/// A script family.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum HandFamily {
    Click,
    Drag,
    Scroll,
    Near,
    Occlusion,
    Pointing,
    Lookalike,
}

/// A script: both paths and the truth of the gestures.
#[derive(Debug, Clone)]
pub(super) struct Script {
    /// The index fingertip's path, design px.
    pub(super) index: Path,
    /// The thumb's offset from the index tip, tape widths.
    pub(super) thumb: Path,
    /// Times (frames) at which each pinch begins (the tapes touch) and
    /// ends (they start to part).
    pub(super) presses: Vec<(f32, f32)>,
    /// Times between which a pinch is moved to scroll.
    pub(super) scrolls: Vec<(f32, f32)>,
    /// The thumb's side of the finger, ±1.
    pub(super) side: f32,
}

/// Where the index tip may go, design px.
#[derive(Debug, Clone, Copy)]
pub(super) struct HandStage {
    lo: Vec2,
    hi: Vec2,
}

impl HandStage {
    /// The stage of a frame `frame` design px large, keeping room on the
    /// right for a look-alike if `room_right`.
    pub(super) fn new(frame: Vec2, room_right: bool) -> HandStage {
        let right = if room_right {
            0.62 * frame.x
        } else {
            frame.x - 50.0
        };
        HandStage {
            lo: Vec2::new(50.0, 35.0),
            hi: Vec2::new(right, (frame.y - 90.0).max(60.0)),
        }
    }

    /// The stage in front of the facing `person` in a frame `frame` design
    /// px large: over the body's width, from the forehead down to where the
    /// thumb (below and beside the index) stays in view.
    pub(super) fn facing(person: &Person, frame: Vec2) -> HandStage {
        let (_, sw) = person.shoulders();
        let c = person.centre;
        let lo = Vec2::new(
            (c.x - sw + 30.0).max(45.0),
            (c.y - 0.6 * person.b).max(30.0),
        );
        let hi = Vec2::new(
            (c.x + sw - 30.0).min(frame.x - 45.0),
            (frame.y - 80.0).max(lo.y + 20.0),
        );
        HandStage { lo, hi }
    }

    fn random_point(&self, r: &mut Xoshiro256PlusPlus) -> Vec2 {
        Vec2::new(
            r.random_range(self.lo.x..=self.hi.x),
            r.random_range(self.lo.y..=self.hi.y),
        )
    }

    /// A target 40 to 160 px from `from`.
    fn target(&self, r: &mut Xoshiro256PlusPlus, from: Vec2) -> Vec2 {
        for _ in 0..50 {
            let p = self.random_point(r);
            let d = (p - from).length();
            if (40.0..=160.0).contains(&d) {
                return p;
            }
        }
        self.random_point(r)
    }
}

impl Script {
    /// The same script at another frame rate (every time multiplied by
    /// `factor`).
    pub(super) fn retimed(self, factor: f32) -> Script {
        let scale = |v: Vec<(f32, f32)>| {
            v.into_iter()
                .map(|(a, b)| (a * factor, b * factor))
                .collect()
        };
        Script {
            index: self.index.retimed(factor),
            thumb: self.thumb.retimed(factor),
            presses: scale(self.presses),
            scrolls: scale(self.scrolls),
            side: self.side,
        }
    }

    fn new(start: Vec2, side: f32) -> Script {
        Script {
            index: Path::new(start.into()),
            thumb: Path::new(OPEN.into()),
            presses: Vec::new(),
            scrolls: Vec::new(),
            side,
        }
    }

    fn time(&self) -> f32 {
        self.index.duration()
    }

    fn tip(&self) -> Vec2 {
        self.index.end_point()
    }

    /// Both rest.
    fn rest(mut self, frames: f32) -> Script {
        self.index = self.index.pause(frames);
        self.thumb = self.thumb.pause(frames);
        self
    }

    /// The index tip moves to `to` (the thumb keeps its offset).
    fn move_to(mut self, to: Vec2, frames: f32) -> Script {
        self.index = self.index.line_to(to.into(), frames);
        self.thumb = self.thumb.pause(frames);
        self
    }

    /// The thumb moves to `offset` while the index tip moves by `shift`.
    fn thumb_to(mut self, offset: Vec2, shift: Vec2, frames: f32) -> Script {
        let to = self.tip() + shift;
        self.index = self.index.line_to(to.into(), frames);
        self.thumb = self.thumb.line_to(offset.into(), frames);
        self
    }

    /// The index tip's give towards the thumb, design px (the finger
    /// pointing up, the thumb's side is to the left for side +1).
    fn give(&self) -> Vec2 {
        Vec2::new(-self.side, 0.3) * (GIVE * 16.0)
    }

    /// A pinch closes onto `offset` in `close` frames; it is pressed from
    /// the frame the tapes touch ([`touch_at`]: the end of the closing,
    /// unless `offset` is tighter than [`PINCHED`], one marker sliding over
    /// the other after they touch).
    fn close(self, offset: Vec2, close: f32) -> Script {
        let from = self.thumb.end_point();
        let t0 = self.time();
        let give = self.give();
        let mut s = self.thumb_to(offset, give, close);
        s.presses
            .push((t0 + close * touch_at(from, offset), f32::INFINITY));
        s
    }

    /// The pinch opens to `offset` in `open` frames; it is released from
    /// the frame the tapes stop touching (at once, unless the pinch was
    /// tighter than [`PINCHED`]).
    fn open(mut self, offset: Vec2, open: f32) -> Script {
        let from = self.thumb.end_point();
        let t0 = self.time();
        if let Some(p) = self.presses.last_mut() {
            p.1 = t0 + open * (1.0 - touch_at(offset, from));
        }
        let give = -self.give();
        self.thumb_to(offset, give, open)
    }

    /// A scroll: the pinched hand moves vertically by `dy` in `frames`.
    fn scroll(self, dy: f32, frames: f32) -> Script {
        let t0 = self.time();
        let to = self.tip() + Vec2::new(0.0, dy);
        let mut s = self.move_to(to, frames);
        s.scrolls.push((t0, s.time()));
        s
    }
}

/// When, as a share of a minimum-jerk move of the thumb's offset from `from`
/// to `to`, the tapes touch: the offset's length falls to [`PINCHED`]'s (the
/// tapes' edges meet). 1 if it never gets that short before the end (or
/// only at the end: a pinch onto [`PINCHED`] touches as it ends); 0 if it
/// starts that short.
fn touch_at(from: Vec2, to: Vec2) -> f32 {
    let touching = PINCHED.length();
    if to.length() >= touching - 1e-3 {
        return 1.0;
    }
    if from.length() <= touching + 1e-3 {
        return 0.0;
    }
    // The length falls monotonically along the line here (from farther out
    // than PINCHED to nearer than it, towards the origin), and so with the
    // minimum-jerk share of the way: bisect in time.
    let (mut lo, mut hi) = (0.0f32, 1.0f32);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        let u = super::path::min_jerk(0.0, 1.0, mid);
        if (from + (to - from) * u).length() > touching {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    hi
}

/// Frames of a minimum-jerk move of `len` px peaking at `peak` px/frame.
fn frames_for(len: f32, peak: f32) -> f32 {
    (1.875 * len / peak).max(4.0)
}

/// A move to a new target at a pointing speed.
fn point(r: &mut Xoshiro256PlusPlus, s: Script, st: &HandStage) -> Script {
    let to = st.target(r, s.tip());
    let peak = if r.random_bool(0.2) {
        r.random_range(16.0..24.0)
    } else {
        r.random_range(6.0..16.0)
    };
    let frames = frames_for((to - s.tip()).length(), peak);
    s.move_to(to, frames)
}

fn click(r: &mut Xoshiro256PlusPlus, s: Script) -> Script {
    let s = s.close(PINCHED, r.random_range(4.0..=6.0));
    let s = s.rest(r.random_range(2.0..=6.0));
    s.open(OPEN, r.random_range(4.0..=6.0))
}

fn clicks(r: &mut Xoshiro256PlusPlus, mut s: Script, st: &HandStage, n: usize) -> Script {
    for _ in 0..n {
        s = point(r, s, st).rest(r.random_range(6.0..=12.0));
        s = click(r, s).rest(r.random_range(4.0..=10.0));
    }
    s
}

/// A move to a new target, a rest, and a pinch held still for `hold`
/// frames.
fn pinch_there(r: &mut Xoshiro256PlusPlus, s: Script, st: &HandStage, hold: (f32, f32)) -> Script {
    let s = point(r, s, st).rest(r.random_range(6.0..=10.0));
    let s = s.close(PINCHED, r.random_range(4.0..=6.0));
    s.rest(r.random_range(hold.0..=hold.1))
}

/// A rest while pinched, the release and a rest.
fn release(r: &mut Xoshiro256PlusPlus, s: Script, hold: (f32, f32)) -> Script {
    let s = s.rest(r.random_range(hold.0..=hold.1));
    s.open(OPEN, r.random_range(4.0..=6.0))
        .rest(r.random_range(6.0..=10.0))
}

fn drags(r: &mut Xoshiro256PlusPlus, mut s: Script, st: &HandStage) -> Script {
    for _ in 0..3 {
        s = pinch_there(r, s, st, (2.0, 4.0));
        let mut to = st.target(r, s.tip());
        let far = to - s.tip();
        if far.length() > 140.0 {
            to = s.tip() + far * (140.0 / far.length());
        }
        let frames = frames_for((to - s.tip()).length(), r.random_range(5.0..10.0));
        s = release(r, s.move_to(to, frames), (3.0, 6.0));
    }
    s
}

fn scrolls(r: &mut Xoshiro256PlusPlus, mut s: Script, st: &HandStage) -> Script {
    for _ in 0..3 {
        s = pinch_there(r, s, st, (11.0, 15.0));
        let len = r.random_range(40.0..100.0f32);
        let (up, down) = (s.tip().y - st.lo.y, st.hi.y - s.tip().y);
        let dy = if up >= down {
            -len.min(up)
        } else {
            len.min(down)
        };
        let frames = frames_for(dy.abs(), r.random_range(4.0..8.0));
        s = release(r, s.scroll(dy, frames), (2.0, 4.0));
    }
    s
}

/// The gap between the two tapes (tape widths, as [`tape_gap`] measures
/// it) with the thumb's tip at `offset` from the index tip (tape widths, in
/// the finger's frame: along it towards the hand, across it towards the
/// thumb's side), the thumb pointing at where it joins the hand.
pub(super) fn tape_gap_at(offset: Vec2) -> f32 {
    // In design px, the tape 16 px wide; the frame's size plays no part.
    let body = Body::new(16.0, 352, 240);
    let index = Pose {
        a: Vec2::ZERO,
        d: Vec2::X,
    };
    let base = body.thumb_base(index, 1.0);
    let a = offset * 16.0;
    let thumb = Pose {
        a,
        d: (base - a).normalize(),
    };
    tape_gap(index, thumb, body.r) / 16.0
}

/// The thumb's offset, in the direction `degrees` from the finger's axis
/// ([`NEAR_ANGLES`]), at which the tapes are `gap` tape widths apart.
pub(super) fn near_offset(degrees: f32, gap: f32) -> Vec2 {
    let angle = degrees.to_radians();
    let dir = Vec2::new(libm::cosf(angle), libm::sinf(angle));
    // The gap grows with the distance along the ray: bisect.
    let (mut lo, mut hi) = (0.0f32, 4.0f32);
    for _ in 0..40 {
        let mid = 0.5 * (lo + hi);
        if tape_gap_at(dir * mid) < gap {
            lo = mid;
        } else {
            hi = mid;
        }
    }
    dir * hi
}

fn near_misses(r: &mut Xoshiro256PlusPlus, mut s: Script, st: &HandStage) -> Script {
    // Each angle twice, in a random order.
    let mut angles: Vec<f32> = NEAR_ANGLES.iter().chain(&NEAR_ANGLES).copied().collect();
    for i in (1..angles.len()).rev() {
        angles.swap(i, r.random_range(0..=i));
    }
    for (k, angle) in angles.into_iter().enumerate() {
        s = point(r, s, st).rest(r.random_range(6.0..=12.0));
        let near = near_offset(angle, r.random_range(NEAR_GAP.0..=NEAR_GAP.1));
        // Swung round at the open hand's reach first, then straight in, so
        // that no point of the way comes closer than its end.
        let swung = near.normalize() * OPEN.length();
        s = s.thumb_to(swung, Vec2::ZERO, r.random_range(4.0..=6.0));
        s = s.thumb_to(near, Vec2::ZERO, r.random_range(4.0..=6.0));
        s = if k % 3 == 2 {
            point(r, s, st)
        } else {
            s.rest(r.random_range(3.0..=8.0))
        };
        s = s.thumb_to(OPEN, Vec2::ZERO, r.random_range(4.0..=6.0));
        s = s.rest(r.random_range(4.0..=10.0));
    }
    s
}

fn occlusions(r: &mut Xoshiro256PlusPlus, mut s: Script, st: &HandStage) -> Script {
    for _ in 0..3 {
        s = point(r, s, st).rest(r.random_range(6.0..=10.0));
        s = s.close(OVER, r.random_range(5.0..=7.0));
        s = s.rest(r.random_range(8.0..=16.0));
        s = s
            .open(OPEN, r.random_range(5.0..=7.0))
            .rest(r.random_range(8.0..=12.0));
    }
    s
}

fn pointing(r: &mut Xoshiro256PlusPlus, mut s: Script, st: &HandStage, n: usize) -> Script {
    for _ in 0..n {
        let open = Vec2::new(r.random_range(1.9..2.8), r.random_range(2.0..3.0));
        let to = st.target(r, s.tip());
        let frames = frames_for((to - s.tip()).length(), r.random_range(6.0..18.0));
        s.index = s.index.line_to(to.into(), frames);
        s.thumb = s.thumb.line_to(open.into(), frames);
        s = s.rest(r.random_range(5.0..=15.0));
    }
    s
}

impl HandFamily {
    /// The family called `name` (one of [`HAND_FAMILY_NAMES`]).
    pub(super) fn from_name(name: &str) -> Option<HandFamily> {
        use HandFamily::*;
        let all = [Click, Drag, Scroll, Near, Occlusion, Pointing, Lookalike];
        super::family::by_name(HAND_FAMILY_NAMES, &all, name)
    }

    /// The family's script for `seed` on `stage`, in design px.
    pub(super) fn script(self, seed: u64, stage: &HandStage) -> Script {
        let mut r = rng(seed, 0x4841_4E00 + self as u64);
        let side = if r.random_bool(0.5) { 1.0 } else { -1.0 };
        let start = stage.random_point(&mut r);
        let s = Script::new(start, side).rest(r.random_range(8.0..=12.0));
        let r = &mut r;
        let s = match self {
            HandFamily::Click => clicks(r, s, stage, 5),
            HandFamily::Drag => drags(r, s, stage),
            HandFamily::Scroll => scrolls(r, s, stage),
            HandFamily::Near => near_misses(r, s, stage),
            HandFamily::Occlusion => occlusions(r, s, stage),
            HandFamily::Pointing => pointing(r, s, stage, 8),
            HandFamily::Lookalike => {
                let s = clicks(r, s, stage, 3);
                pointing(r, s, stage, 3)
            }
        };
        s.rest(r.random_range(8.0..=12.0))
    }

    /// Whether the thumb is drawn over the finger.
    pub(super) fn thumb_on_top(self, seed: u64) -> bool {
        self != HandFamily::Occlusion || seed % 2 == 1
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_paths_last_as_long_and_presses_are_ordered() {
        let st = HandStage::new(Vec2::new(352.0, 240.0), false);
        for name in HAND_FAMILY_NAMES {
            let f = HandFamily::from_name(name).unwrap();
            for seed in 1..=4 {
                let s = f.script(seed, &st);
                assert_eq!(s.index.duration(), s.thumb.duration(), "{name}");
                assert!(s.index.duration() > 150.0, "{name}: {}", s.index.duration());
                for &(a, b) in &s.presses {
                    assert!(a < b && b.is_finite(), "{name}: {a} {b}");
                }
                let pinches = matches!(name, &"near" | &"pointing");
                assert_eq!(s.presses.is_empty(), pinches, "{name}");
                assert_eq!(!s.scrolls.is_empty(), *name == "scroll", "{name}");
            }
        }
        assert_eq!(HandFamily::from_name("nope"), None);
    }

    #[test]
    fn near_misses_keep_the_tapes_half_a_tape_apart_at_every_angle() {
        // The pinch's offset is where the tapes touch.
        assert!(tape_gap_at(PINCHED) < 0.01, "{}", tape_gap_at(PINCHED));
        for angle in NEAR_ANGLES {
            let at = near_offset(angle, 0.5);
            assert!((tape_gap_at(at) - 0.5).abs() < 0.01, "{angle}°");
        }
        let st = HandStage::new(Vec2::new(352.0, 240.0), false);
        for seed in 1..=6 {
            let s = HandFamily::Near.script(seed, &st);
            let frames = s.thumb.duration() as usize;
            let gaps: Vec<f32> = (0..=4 * frames)
                .map(|i| tape_gap_at(s.thumb.at(i as f32 * 0.25)))
                .collect();
            let closest = gaps.iter().copied().fold(f32::INFINITY, f32::min);
            assert!(closest >= NEAR_GAP.0 - 0.01, "seed {seed}: {closest}");
            // Ten approaches, each to within NEAR_GAP.
            let near = gaps
                .windows(2)
                .filter(|w| w[0] > 1.0 && w[1] <= 1.0)
                .count();
            assert_eq!(near, 10, "seed {seed}");
            // Every angle is met (the script's offsets, in degrees).
            for angle in NEAR_ANGLES {
                let met = (0..=frames).any(|i| {
                    let o = s.thumb.at(i as f32);
                    tape_gap_at(o) < NEAR_GAP.1 + 0.01
                        && (libm::atan2f(o.y, o.x).to_degrees() - angle).abs() < 0.5
                });
                assert!(met, "seed {seed}: {angle}°");
            }
        }
    }

    #[test]
    fn a_pinch_is_pressed_while_the_tapes_touch() {
        // Onto PINCHED: pressed from the end of the closing to the start of
        // the opening.
        assert_eq!(touch_at(OPEN, PINCHED), 1.0);
        assert_eq!(touch_at(PINCHED, OVER), 0.0);
        // Onto OVER (one marker slides over the other): the tapes touch
        // partway, where the offset is PINCHED's length.
        let t = touch_at(OPEN, OVER);
        assert!(t > 0.3 && t < 0.9, "{t}");
        let at = OPEN + (OVER - OPEN) * crate::min_jerk(0.0, 1.0, t);
        assert!((at.length() - PINCHED.length()).abs() < 1e-4);
        // In an occlusion scene, the truth is pressed from before the
        // closing ends to after the opening starts.
        let st = HandStage::new(Vec2::new(352.0, 240.0), false);
        let s = HandFamily::Occlusion.script(3, &st);
        let d = |f: f32| s.thumb.at(f).length();
        for &(a, b) in &s.presses {
            assert!((d(a) - PINCHED.length()).abs() < 1e-3, "{}", d(a));
            assert!((d(b) - PINCHED.length()).abs() < 1e-3, "{}", d(b));
            assert!(d(0.5 * (a + b)) < PINCHED.length());
        }
    }
}
