//! Synthetic webcam scenes with exact ground truth.
//!
//! A [`Scene`] is a short clip of a light desk seen from above, a skin-coloured
//! finger coming from a hand at the bottom of the view, and the fingertip
//! wrapped in red electrical tape, moving along a [`Path`] made of
//! minimum-jerk segments ([`min_jerk`]). Every frame comes with the exact
//! position of the tape ([`Scene::truth`]), so trackers can be scored without
//! hand labelling.
//!
//! The named scenes ([`SCENE_NAMES`]) reproduce the situations of the thesis
//! (slow handwriting "518", a fast circle with reversals, a sudden jump) and of
//! its future work (the tip leaving the view, a red distractor, lighting and
//! white-balance drift, blur, noise and JPEG blocking).
//!
//! # What is rendered
//!
//! * The desk: off-white/beige, a smooth low-frequency texture (summed
//!   sinusoids and value noise), static fine grain and a slight vignette. It
//!   is computed once per scene.
//! * A shadow of finger, hand and forearm, offset down-right and soft.
//! * The hand (an ellipse) and forearm (a wide capsule leaving the view), and
//!   the finger: a capsule `tape_size` wide with cylindrical shading. The
//!   hand follows the tip with a lag, so the finger's direction changes
//!   naturally with the motion.
//! * The tape: the last `tape_size` pixels of the finger (its rounded cap and
//!   the cylinder behind it), red with cylindrical shading and a specular
//!   stripe.
//! * Optional: motion blur (the moving parts are averaged over sub-frame
//!   positions within the exposure), lighting drift, white-balance drift, a
//!   static red distractor, JPEG-like blocking (a real 8×8 DCT quantisation
//!   of Y and 4:2:0 Cb/Cr with the JPEG Annex K tables).
//! * Sensor noise: Gaussian per channel, from a generator seeded by
//!   `(scene seed, frame index)`, so frame `i` does not depend on render order.
//!
//! # Ground truth
//!
//! The truth of a frame is the centre of the tape band: the point on the
//! finger's axis half way along the tape, which is also the centre of the
//! tape's rounded cap. A window of `tape_size + 2` pixels centred there
//! covers the tape. It is `None` when less than half of the tape's area lies
//! inside the frame (the area is measured on the tape's shape at the frame
//! time, with pixel `(x, y)` covering `[x − ½, x + ½) × [y − ½, y + ½)`); so the
//! truth point itself may lie up to a few pixels outside the frame while the
//! truth is still `Some`. With motion blur the truth is the position at the
//! middle of the exposure.
//!
//! # Determinism
//!
//! A scene is a pure function of `(name, seed, config)`. The seed changes the
//! noise, the desk grain and small jitter of the path (a few pixels, a few
//! percent of each segment's duration), never the overall shape. Random
//! numbers come from `Xoshiro256PlusPlus`, which gives the same stream on
//! 32- and 64-bit targets (`SmallRng` does not), so native and wasm renders
//! agree up to the last bit of the platform's `sin`/`cos`.

use crate::error::Error;
use crate::frame::{Rect, check_dimensions};
use crate::num::clamp;
use rand::rngs::Xoshiro256PlusPlus;
use rand::{Rng, RngExt, SeedableRng};
use rand_distr::{Distribution, StandardNormal};
use std::f32::consts::{PI, TAU};
use std::fmt;

/// The names accepted by [`Scene::named`], in a stable order.
pub const SCENE_NAMES: &[&str] = &[
    "518",
    "osu",
    "circle-fast",
    "jump",
    "exit-reenter",
    "distractor",
    "blur-noise-jpeg",
    "blur-fast",
    "white-balance",
    "hold",
];

/// Width of the default frame, the thesis's 352×240.
pub const DEFAULT_WIDTH: u32 = 352;
/// Height of the default frame.
pub const DEFAULT_HEIGHT: u32 = 240;

/// The minimum-jerk profile between `x0` and `x1`:
/// `x0 + (x1 − x0)(10τ³ − 15τ⁴ + 6τ⁵)`, with `tau` clamped to `0..=1`
/// (a NaN `tau` counts as 0).
///
/// ```
/// use finger_mouse::scenes::min_jerk;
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

#[derive(Debug, Clone, Copy, PartialEq)]
enum Kind {
    /// Straight line from `from` to the segment's end.
    Line { from: (f32, f32) },
    /// Circular arc about `centre`, angle `a0 .. a0 + sweep`.
    Arc {
        centre: (f32, f32),
        radius: f32,
        a0: f32,
        sweep: f32,
    },
    /// Rest at the segment's end.
    Pause,
    /// Instant displacement (`frames == 0`).
    Jump { from: (f32, f32) },
}

#[derive(Debug, Clone, Copy, PartialEq)]
struct Segment {
    t0: f32,
    frames: f32,
    end: (f32, f32),
    kind: Kind,
}

/// A fingertip trajectory: segments chained through waypoints, each timed by
/// the minimum-jerk profile (so the tip starts and stops each segment at rest,
/// as in natural pointing and handwriting strokes).
///
/// Time is measured in frames from 0 to [`Path::duration`]; positions are in
/// pixels. Build one with [`Path::new`] and the chaining methods:
///
/// ```
/// use finger_mouse::scenes::Path;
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
/// zero duration is a jump); [`Scene::from_path`] rejects non-finite points.
#[derive(Debug, Clone, PartialEq)]
pub struct Path {
    start: (f32, f32),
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
            start,
            segments: Vec::new(),
        }
    }

    /// The position at the end of the path.
    pub fn end(&self) -> (f32, f32) {
        self.segments.last().map_or(self.start, |s| s.end)
    }

    /// The duration in frames.
    pub fn duration(&self) -> f32 {
        self.segments.last().map_or(0.0, |s| s.t0 + s.frames)
    }

    #[inline(never)]
    fn push(mut self, frames: f32, end: (f32, f32), kind: Kind) -> Path {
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
        let from = self.end();
        self.push(frames, to, Kind::Line { from })
    }

    /// A circular arc about `centre`, starting at the current position and
    /// turning by `sweep` radians in `frames`, the angle following the
    /// minimum-jerk profile. Positive `sweep` turns clockwise on screen
    /// (x right, y down).
    #[inline(never)]
    pub fn arc(self, centre: (f32, f32), sweep: f32, frames: f32) -> Path {
        let from = self.end();
        let (dx, dy) = (from.0 - centre.0, from.1 - centre.1);
        let radius = (dx * dx + dy * dy).sqrt();
        let a0 = dy.atan2(dx);
        let sweep = if sweep.is_finite() { sweep } else { 0.0 };
        let a1 = a0 + sweep;
        let end = (centre.0 + radius * a1.cos(), centre.1 + radius * a1.sin());
        let frames = clean_frames(frames);
        if frames == 0.0 {
            return self.jump_to(end);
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

    /// Rest for `frames`.
    #[inline(never)]
    pub fn pause(self, frames: f32) -> Path {
        let frames = clean_frames(frames);
        if frames == 0.0 {
            return self;
        }
        let end = self.end();
        self.push(frames, end, Kind::Pause)
    }

    /// An instant displacement to `to` (as when the camera drops frames): at
    /// times before the jump the position is the old one, from the jump on
    /// the new one.
    #[inline(never)]
    pub fn jump_to(self, to: (f32, f32)) -> Path {
        let from = self.end();
        self.push(0.0, to, Kind::Jump { from })
    }

    /// The position at time `t` (frames), clamped to `0..=duration`; a NaN
    /// `t` counts as 0.
    pub fn position(&self, t: f32) -> (f32, f32) {
        let t = if t.is_nan() { 0.0 } else { t.max(0.0) };
        if t >= self.duration() {
            return self.end();
        }
        // First segment that ends after t; jumps (frames = 0) at or before t
        // are skipped, so they are in effect from their own time on.
        let i = self.segments.partition_point(|s| s.t0 + s.frames <= t);
        let Some(seg) = self.segments.get(i) else {
            return self.end();
        };
        let tau = (t - seg.t0) / seg.frames;
        match seg.kind {
            Kind::Line { from } => (
                min_jerk(from.0, seg.end.0, tau),
                min_jerk(from.1, seg.end.1, tau),
            ),
            Kind::Arc {
                centre,
                radius,
                a0,
                sweep,
            } => {
                let a = min_jerk(a0, a0 + sweep, tau);
                (centre.0 + radius * a.cos(), centre.1 + radius * a.sin())
            }
            Kind::Pause => seg.end,
            Kind::Jump { from } => from,
        }
    }

    /// Sum of the jumps at times in `(t0, t1]`.
    fn jumps_between(&self, t0: f32, t1: f32) -> (f32, f32) {
        let mut d = (0.0, 0.0);
        for s in &self.segments {
            if let Kind::Jump { from } = s.kind
                && s.t0 > t0
                && s.t0 <= t1
            {
                d.0 += s.end.0 - from.0;
                d.1 += s.end.1 - from.1;
            }
        }
        d
    }

    /// The path scaled by `k` about the origin, then shifted by `offset`.
    #[inline(never)]
    fn transformed(&self, k: f32, offset: (f32, f32)) -> Path {
        let m = |p: (f32, f32)| (p.0 * k + offset.0, p.1 * k + offset.1);
        Path {
            start: m(self.start),
            segments: self
                .segments
                .iter()
                .map(|s| Segment {
                    t0: s.t0,
                    frames: s.frames,
                    end: m(s.end),
                    kind: match s.kind {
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
                    },
                })
                .collect(),
        }
    }

    fn is_finite(&self) -> bool {
        let ok = |p: (f32, f32)| p.0.is_finite() && p.1.is_finite();
        ok(self.start)
            && self.segments.iter().all(|s| {
                ok(s.end)
                    && match s.kind {
                        Kind::Line { from } | Kind::Jump { from } => ok(from),
                        Kind::Arc { centre, radius, .. } => ok(centre) && radius.is_finite(),
                        Kind::Pause => true,
                    }
            })
    }
}

/// How a scene looks, apart from its path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneConfig {
    /// Frame width in pixels (32 to [`crate::frame::MAX_DIMENSION`]).
    pub width: u32,
    /// Frame height in pixels (32 to [`crate::frame::MAX_DIMENSION`]).
    pub height: u32,
    /// Frames per second (1 to 240); only reported, e.g. to the y4m header.
    pub fps: f32,
    /// Side of the red tape band, in pixels (4 to 128); the finger is as wide,
    /// and hand, forearm and shadow scale with it.
    pub tape_size: f32,
    /// Standard deviation of the per-channel Gaussian sensor noise, in 8-bit
    /// levels (0 to 64).
    pub noise_sigma: f32,
    /// Exposure time as a fraction of the frame interval (0 to 1); 0 means no
    /// motion blur.
    pub motion_blur: f32,
    /// Amplitude of the global brightness drift over the clip (0 to 0.5):
    /// brightness is `1 + a·sin(2π·i/(n−1))`.
    pub lighting_drift: f32,
    /// Amplitude of the white-balance drift (0 to 0.5): red gain goes from
    /// `1 + s` to `1 − s` and blue gain from `1 − s` to `1 + s` (warm → cool).
    pub white_balance_shift: f32,
    /// Whether to place a static red object ≥ 60 px from every point of the
    /// path.
    pub distractor: bool,
    /// JPEG-like blocking at this quality (1 to 100), or none.
    pub jpeg_quality: Option<u8>,
}

impl Default for SceneConfig {
    /// 352×240 at 30 fps, 16 px tape, noise σ = 2.5, no effects.
    fn default() -> Self {
        SceneConfig {
            width: DEFAULT_WIDTH,
            height: DEFAULT_HEIGHT,
            fps: 30.0,
            tape_size: 16.0,
            noise_sigma: 2.5,
            motion_blur: 0.0,
            lighting_drift: 0.0,
            white_balance_shift: 0.0,
            distractor: false,
            jpeg_quality: None,
        }
    }
}

impl SceneConfig {
    /// The default look of a named scene (at 352×240).
    pub fn named(name: &str) -> Result<SceneConfig, Error> {
        let mut c = SceneConfig::default();
        match name {
            "518" | "osu" | "circle-fast" | "jump" | "exit-reenter" | "hold" => {}
            "distractor" => {
                c.distractor = true;
                c.lighting_drift = 0.3;
            }
            "blur-noise-jpeg" | "blur-fast" => {
                c.motion_blur = 1.0;
                c.noise_sigma = 6.0;
                c.jpeg_quality = Some(40);
            }
            "white-balance" => c.white_balance_shift = 0.15,
            _ => return Err(unknown_scene(name)),
        }
        Ok(c)
    }

    fn check(&self) -> Result<(), Error> {
        check_dimensions(self.width, self.height)?;
        if self.width < 32 || self.height < 32 {
            return Err(Error::Dimensions {
                width: self.width,
                height: self.height,
            });
        }
        let range = |name, v: f32, lo, hi, expected| {
            crate::error::check_range(name, v, lo, hi, expected).map(|_| ())
        };
        range("fps", self.fps, 1.0, 240.0, "a number from 1 to 240")?;
        range(
            "tape_size",
            self.tape_size,
            4.0,
            128.0,
            "a number of pixels from 4 to 128",
        )?;
        range(
            "noise_sigma",
            self.noise_sigma,
            0.0,
            64.0,
            "a number from 0 to 64",
        )?;
        range(
            "motion_blur",
            self.motion_blur,
            0.0,
            1.0,
            "a fraction of the frame interval from 0 to 1",
        )?;
        range(
            "lighting_drift",
            self.lighting_drift,
            0.0,
            0.5,
            "a number from 0 to 0.5",
        )?;
        range(
            "white_balance_shift",
            self.white_balance_shift,
            0.0,
            0.5,
            "a number from 0 to 0.5",
        )?;
        if let Some(q) = self.jpeg_quality
            && !(1..=100).contains(&q)
        {
            return Err(Error::InvalidParameter {
                name: "jpeg_quality",
                expected: "a whole number from 1 to 100",
                value: q.to_string(),
            });
        }
        Ok(())
    }
}

fn unknown_scene(name: &str) -> Error {
    Error::UnknownName {
        kind: "scene",
        name: name.to_string(),
        known: SCENE_NAMES,
    }
}

/// Mixes two 64-bit values into a well-spread seed (splitmix64 finaliser).
fn mix(a: u64, b: u64) -> u64 {
    let mut z = a ^ b.wrapping_mul(0x9E37_79B9_7F4A_7C15);
    z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
    z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
    z ^ (z >> 31)
}

fn rng(seed: u64, stream: u64) -> Xoshiro256PlusPlus {
    Xoshiro256PlusPlus::seed_from_u64(mix(seed, stream))
}

// ---------------------------------------------------------------------------
// Named paths, designed at 352×240.

/// Small seeded perturbations of waypoints and durations.
struct Jitter {
    rng: Xoshiro256PlusPlus,
    px: f32,
}

impl Jitter {
    #[inline(never)]
    fn p(&mut self, x: f32, y: f32) -> (f32, f32) {
        let a = self.px;
        (
            x + self.rng.random_range(-a..=a),
            y + self.rng.random_range(-a..=a),
        )
    }
    #[inline(never)]
    fn f(&mut self, frames: f32) -> f32 {
        frames * self.rng.random_range(0.95..=1.05f32)
    }
}

#[inline(never)]
fn named_path(name: &str, seed: u64) -> Result<Path, Error> {
    let mut j = Jitter {
        rng: rng(seed, 0x5041_5448),
        px: 2.5,
    };
    let deg = PI / 180.0;
    let p = match name {
        // Slow handwriting of the digits 5, 1, 8 (peak ≈ 5–6 px/frame).
        "518" => {
            let s0 = j.p(108.0, 62.0);
            let mut p = Path::new(s0).pause(4.0);
            // 5: top bar, down stroke, bowl.
            p = p.line_to(j.p(58.0, 62.0), j.f(25.0));
            p = p.line_to(j.p(56.0, 108.0), j.f(25.0));
            let c = j.p(82.0, 136.0);
            p = p.arc(c, 250.0 * deg, j.f(66.0)).pause(4.0);
            // 1: lead-in flick and down stroke.
            p = p.line_to(j.p(160.0, 75.0), j.f(44.0));
            p = p.line_to(j.p(172.0, 60.0), j.f(12.0));
            p = p.line_to(j.p(172.0, 172.0), j.f(45.0));
            // 8: loop above the waist, then loop below.
            p = p.line_to(j.p(255.0, 114.0), j.f(42.0));
            let c = j.p(255.0, 88.0);
            p = p.arc(c, -TAU, j.f(60.0));
            let c = j.p(255.0, 142.0);
            p.arc(c, TAU, j.f(65.0)).pause(3.0)
        }
        // The letters O, S, U at moderate speed (peak ≈ 10–14 px/frame).
        "osu" => {
            let mut p = Path::new(j.p(75.0, 70.0)).pause(5.0);
            let c = j.p(75.0, 115.0);
            p = p.arc(c, -TAU, j.f(40.0)).pause(4.0);
            // S: upper bowl anticlockwise, lower bowl clockwise.
            let (cx, cy) = j.p(175.0, 92.0);
            let r = 24.0;
            let a = -20.0 * deg;
            p = p.line_to((cx + r * a.cos(), cy + r * a.sin()), j.f(20.0));
            p = p.arc((cx, cy), -250.0 * deg, j.f(30.0));
            let e = p.end();
            p = p.arc((e.0, e.1 + r), 250.0 * deg, j.f(30.0)).pause(4.0);
            // U: down, round the bottom, up.
            p = p.line_to(j.p(250.0, 70.0), j.f(20.0));
            p = p.line_to(j.p(250.0, 125.0), j.f(15.0));
            let e = p.end();
            p = p.arc((e.0 + 30.0, e.1), -PI, j.f(20.0));
            let e = p.end();
            p.line_to((e.0, 70.0), j.f(15.0)).pause(10.0)
        }
        // A circle of radius 65 with changing speed and reversals
        // (peak ≈ 26–34 px/frame).
        "circle-fast" => {
            let c = (176.0, 120.0);
            let s0 = j.p(241.0, 120.0);
            let mut p = Path::new(s0).pause(10.0);
            let arcs: [(f32, f32); 13] = [
                (1.0, 60.0),
                (1.5, 40.0),
                (-1.0, 30.0),
                (-1.25, 28.0),
                (2.0, 60.0),
                (-0.5, 25.0),
                (1.0, 80.0),
                (-1.5, 40.0),
                (1.0, 30.0),
                (0.5, 17.0),
                (-1.0, 45.0),
                (1.25, 28.0),
                (-0.75, 50.0),
            ];
            for (turns, frames) in arcs {
                p = p.arc(c, turns * TAU, j.f(frames));
            }
            p.pause(10.0)
        }
        // Slow motion, a 40 px jump between two frames, slow motion.
        "jump" => {
            let mut p = Path::new(j.p(100.0, 130.0)).pause(5.0);
            p = p.line_to(j.p(150.0, 105.0), j.f(30.0));
            p = p.line_to(j.p(165.0, 125.0), j.f(25.0)).pause(3.5);
            let e = p.end();
            let a = j.rng.random_range(-0.2..=0.2f32) - 0.55;
            p = p.jump_to((e.0 + 40.0 * a.cos(), e.1 + 40.0 * a.sin()));
            p = p.pause(3.5);
            p = p.line_to(j.p(240.0, 110.0), j.f(30.0));
            p = p.line_to(j.p(200.0, 160.0), j.f(30.0));
            p.line_to(j.p(150.0, 150.0), j.f(25.0)).pause(5.0)
        }
        // Leaves through the left edge, travels outside, re-enters from the top.
        "exit-reenter" => {
            let mut p = Path::new(j.p(180.0, 130.0)).pause(5.0);
            p = p.line_to(j.p(120.0, 110.0), j.f(30.0));
            p = p.line_to(j.p(-45.0, 100.0), j.f(18.0));
            p = p.line_to(j.p(-45.0, -45.0), j.f(9.0));
            p = p.line_to(j.p(230.0, -45.0), j.f(12.0));
            p = p.line_to(j.p(230.0, 95.0), j.f(20.0));
            p = p.line_to(j.p(290.0, 150.0), j.f(30.0));
            p.line_to(j.p(200.0, 170.0), j.f(30.0)).pause(5.0)
        }
        // Wanders over the left two thirds, leaving room for the distractor.
        "distractor" => {
            let mut p = Path::new(j.p(60.0, 80.0)).pause(5.0);
            p = p.line_to(j.p(180.0, 70.0), j.f(30.0));
            let c = j.p(180.0, 120.0);
            p = p.arc(c, PI, j.f(35.0));
            p = p.line_to(j.p(70.0, 190.0), j.f(30.0));
            p = p.line_to(j.p(110.0, 130.0), j.f(25.0));
            let c = j.p(140.0, 130.0);
            p = p.arc(c, -1.5 * PI, j.f(40.0));
            p = p.line_to(j.p(200.0, 190.0), j.f(25.0));
            p.line_to(j.p(90.0, 100.0), j.f(35.0)).pause(5.0)
        }
        // Fast strokes and arcs (peak ≈ 20–25 px/frame); "blur-fast" draws
        // the first arc in 45 frames instead of 65 (peak ≈ 35 px/frame, the
        // tape smeared over three times its length).
        "blur-noise-jpeg" | "blur-fast" => {
            let arc_frames = if name == "blur-fast" { 45.0 } else { 65.0 };
            let mut p = Path::new(j.p(80.0, 80.0)).pause(5.0);
            p = p.line_to(j.p(270.0, 90.0), j.f(15.0));
            p = p.line_to(j.p(100.0, 170.0), j.f(15.0));
            let c = j.p(176.0, 120.0);
            p = p.arc(c, 1.5 * TAU, j.f(arc_frames));
            p = p.line_to(j.p(290.0, 180.0), j.f(14.0)).pause(3.0);
            p = p.line_to(j.p(60.0, 60.0), j.f(22.0));
            let c = j.p(110.0, 90.0);
            p = p.arc(c, -TAU, j.f(30.0));
            p.line_to(j.p(176.0, 120.0), j.f(15.0)).pause(5.0)
        }
        // A figure of eight drawn twice at moderate speed.
        "white-balance" => {
            let mut p = Path::new(j.p(176.0, 120.0)).pause(5.0);
            for _ in 0..2 {
                let c = j.p(126.0, 120.0);
                p = p.arc(c, -TAU, j.f(55.0));
                let c = j.p(226.0, 120.0);
                p = p.arc(c, TAU, j.f(55.0));
            }
            p.pause(5.0)
        }
        // A slow stroke to the right, then the tip held still for 4 s (a
        // dwell click), and back: the page's dwell test.
        "hold" => {
            let mut p = Path::new(j.p(150.0, 120.0)).pause(10.0);
            p = p.line_to(j.p(200.0, 120.0), j.f(30.0)).pause(120.0);
            p.line_to(j.p(150.0, 120.0), j.f(30.0)).pause(10.0)
        }
        _ => return Err(unknown_scene(name)),
    };
    Ok(p)
}

// ---------------------------------------------------------------------------
// Geometry and shading.

const SKIN: [f32; 3] = [214.0, 158.0, 126.0];
const TAPE: [f32; 3] = [200.0, 28.0, 34.0];
const DISTRACTOR: [f32; 3] = [192.0, 32.0, 38.0];
const DESK: [f32; 3] = [226.0, 216.0, 198.0];
const MAX_SUBSTEPS: usize = 12;

/// Finger, hand and forearm of one instant, in pixels.
#[derive(Debug, Clone, Copy, Default)]
struct Pose {
    /// Tape centre (= centre of the finger's rounded cap).
    a: (f32, f32),
    /// Unit vector from the tip towards the hand.
    d: (f32, f32),
}

/// Sizes derived from the tape size.
#[derive(Debug, Clone, Copy)]
struct Body {
    r: f32,
    finger_len: f32,
    hand_offset: f32,
    hand_along: f32,
    hand_across: f32,
    arm_r: f32,
    arm_len: f32,
    shadow: (f32, f32),
    shadow_soft: f32,
    hand_lag_offset: (f32, f32),
}

impl Body {
    fn new(tape: f32, width: u32, height: u32) -> Body {
        let k = tape / 16.0;
        Body {
            r: tape * 0.5,
            finger_len: 50.0 * k,
            hand_offset: 28.0 * k,
            hand_along: 34.0 * k,
            hand_across: 30.0 * k,
            arm_r: 25.0 * k,
            arm_len: 2.0 * (width + height) as f32,
            shadow: (4.0 * k, 5.0 * k),
            shadow_soft: 3.0 * k,
            hand_lag_offset: (30.0 * k, 150.0 * k),
        }
    }
}

#[inline]
fn dot(a: (f32, f32), b: (f32, f32)) -> f32 {
    a.0 * b.0 + a.1 * b.1
}

/// Local geometry of one pose, precomputed for the pixel loop.
#[derive(Debug, Clone, Copy, Default)]
struct PoseGeom {
    a: (f32, f32),
    d: (f32, f32),
    n: (f32, f32),
    hand: (f32, f32),
}

impl PoseGeom {
    fn new(p: Pose, b: &Body) -> PoseGeom {
        let n = (-p.d.1, p.d.0);
        let hand = (
            p.a.0 + p.d.0 * (b.finger_len + b.hand_offset),
            p.a.1 + p.d.1 * (b.finger_len + b.hand_offset),
        );
        PoseGeom {
            a: p.a,
            d: p.d,
            n,
            hand,
        }
    }

    /// Bounding box (x0, y0, x1, y1) of everything this pose draws, shadow
    /// included.
    fn bounds(&self, b: &Body) -> (f32, f32, f32, f32) {
        let far = (
            self.hand.0 + self.d.0 * b.arm_len,
            self.hand.1 + self.d.1 * b.arm_len,
        );
        let hr = b.hand_along.max(b.hand_across);
        let mut x0 = (self.a.0 - b.r).min(self.hand.0 - hr).min(far.0 - b.arm_r);
        let mut y0 = (self.a.1 - b.r).min(self.hand.1 - hr).min(far.1 - b.arm_r);
        let mut x1 = (self.a.0 + b.r).max(self.hand.0 + hr).max(far.0 + b.arm_r);
        let mut y1 = (self.a.1 + b.r).max(self.hand.1 + hr).max(far.1 + b.arm_r);
        let m = b.shadow_soft + 2.0;
        x0 = x0.min(x0 + b.shadow.0) - m;
        y0 = y0.min(y0 + b.shadow.1) - m;
        x1 = x1.max(x1 + b.shadow.0) + m;
        y1 = y1.max(y1 + b.shadow.1) + m;
        (x0, y0, x1, y1)
    }

    /// Signed distances at `p`: (finger, hand ellipse, forearm), plus the
    /// finger's local coordinates (along, across) and the hand's normalised
    /// radius.
    #[inline]
    fn sdf(&self, p: (f32, f32), b: &Body) -> ([f32; 3], f32, f32, f32) {
        let q = (p.0 - self.a.0, p.1 - self.a.1);
        let s = dot(q, self.d);
        let t = dot(q, self.n);
        let sc = clamp(s, 0.0, b.finger_len);
        let finger = ((s - sc) * (s - sc) + t * t).sqrt() - b.r;
        let h = (p.0 - self.hand.0, p.1 - self.hand.1);
        let hu = dot(h, self.d) / b.hand_along;
        let hv = dot(h, self.n) / b.hand_across;
        let k = (hu * hu + hv * hv).sqrt();
        let hand = (k - 1.0) * b.hand_across.min(b.hand_along);
        let au = clamp(dot(h, self.d), 0.0, b.arm_len);
        let av = dot(h, self.n);
        let hd = dot(h, self.d);
        let arm = ((hd - au) * (hd - au) + av * av).sqrt() - b.arm_r;
        ([finger, hand, arm], s, t, k)
    }

    /// The colour at `p` over the desk colour `bg`.
    #[inline]
    fn shade(&self, p: (f32, f32), bg: [f32; 3], b: &Body) -> [f32; 3] {
        // Shadow.
        let ps = (p.0 - b.shadow.0, p.1 - b.shadow.1);
        let (sd, _, _, _) = self.sdf(ps, b);
        let dmin = sd[0].min(sd[1]).min(sd[2]);
        let mut col = bg;
        if dmin < b.shadow_soft {
            let x = ((b.shadow_soft - dmin) / (2.0 * b.shadow_soft)).clamp(0.0, 1.0);
            let a = 0.32 * x * x * (3.0 - 2.0 * x);
            for c in &mut col {
                *c *= 1.0 - a;
            }
        }
        let (sd, s, t, k) = self.sdf(p, b);
        // Hand and forearm.
        let hand_cov = (0.5 - sd[1].min(sd[2])).clamp(0.0, 1.0);
        if hand_cov > 0.0 {
            let f = if sd[1] <= sd[2] {
                0.80 + 0.20 * (1.0 - k * k).max(0.0).sqrt()
            } else {
                let hd = dot((p.0 - self.hand.0, p.1 - self.hand.1), self.n) / b.arm_r;
                0.78 + 0.22 * (1.0 - hd * hd).max(0.0).sqrt()
            };
            for c in 0..3 {
                col[c] += (SKIN[c] * f * 0.97 - col[c]) * hand_cov;
            }
        }
        // Finger and tape.
        let cov = (0.5 - sd[0]).clamp(0.0, 1.0);
        if cov > 0.0 {
            // Surface normal across the finger (sphere on the cap).
            let u = if s < 0.0 {
                ((s * s + t * t).sqrt() / b.r).min(1.0)
            } else {
                (t / b.r).abs().min(1.0)
            };
            let cosn = (1.0 - u * u).max(0.0).sqrt();
            let tape_cov = (b.r - s + 0.5).clamp(0.0, 1.0);
            let mut fc = [0.0; 3];
            let skin_f = 0.68 + 0.32 * cosn;
            let tape_f = 0.50 + 0.50 * cosn;
            // Specular stripe, on the side towards the light.
            let st = (t / b.r + 0.4) / 0.14;
            let spec = 105.0 * (-st * st).exp() * cosn;
            for c in 0..3 {
                let skin = SKIN[c] * skin_f;
                let tape = TAPE[c] * tape_f + spec;
                fc[c] = skin + (tape - skin) * tape_cov;
                col[c] += (fc[c] - col[c]) * cov;
            }
        }
        col
    }
}

// ---------------------------------------------------------------------------
// JPEG-like blocking.

const JPEG_LUMA: [u8; 64] = [
    16, 11, 10, 16, 24, 40, 51, 61, 12, 12, 14, 19, 26, 58, 60, 55, 14, 13, 16, 24, 40, 57, 69, 56,
    14, 17, 22, 29, 51, 87, 80, 62, 18, 22, 37, 56, 68, 109, 103, 77, 24, 35, 55, 64, 81, 104, 113,
    92, 49, 64, 78, 87, 103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99,
];
const JPEG_CHROMA: [u8; 64] = [
    17, 18, 24, 47, 99, 99, 99, 99, 18, 21, 26, 66, 99, 99, 99, 99, 24, 26, 56, 99, 99, 99, 99, 99,
    47, 66, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99,
    99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99,
];

/// The 8×8 matrix product `a · m` (row-major), with the inner loop over
/// contiguous columns so that it vectorises.
#[inline]
fn mul8(a: &[f32; 64], m: &[f32; 64]) -> [f32; 64] {
    let mut out = [0.0f32; 64];
    for (orow, arow) in out.chunks_exact_mut(8).zip(a.chunks_exact(8)) {
        for (&aik, mrow) in arow.iter().zip(m.chunks_exact(8)) {
            for (o, &mkj) in orow.iter_mut().zip(mrow) {
                *o += aik * mkj;
            }
        }
    }
    out
}

/// 8×8 DCT quantisation of Y (full resolution) and Cb, Cr (2×2 averaged),
/// with the IJG quality scaling of the Annex K tables.
#[derive(Debug, Clone)]
struct Jpeg {
    /// Orthonormal DCT-II matrix, `c[u * 8 + x]`.
    c: [f32; 64],
    /// Its transpose.
    ct: [f32; 64],
    qy: [f32; 64],
    qc: [f32; 64],
}

impl Jpeg {
    fn new(quality: u8) -> Jpeg {
        let q = quality.clamp(1, 100) as u32;
        let scale = if q < 50 { 5000 / q } else { 200 - 2 * q };
        let table = |base: &[u8; 64]| {
            let mut t = [0.0; 64];
            for (o, &b) in t.iter_mut().zip(base) {
                *o = ((b as u32 * scale + 50) / 100).clamp(1, 255) as f32;
            }
            t
        };
        let mut c = [0.0; 64];
        for u in 0..8 {
            let a = if u == 0 { (1.0f32 / 8.0).sqrt() } else { 0.5 };
            for x in 0..8 {
                c[u * 8 + x] = a * (((2 * x + 1) * u) as f32 * PI / 16.0).cos();
            }
        }
        let mut ct = [0.0; 64];
        for u in 0..8 {
            for x in 0..8 {
                ct[x * 8 + u] = c[u * 8 + x];
            }
        }
        Jpeg {
            c,
            ct,
            qy: table(&JPEG_LUMA),
            qc: table(&JPEG_CHROMA),
        }
    }

    /// Forward DCT, quantise, inverse DCT, in place.
    fn block(&self, b: &mut [f32; 64], q: &[f32; 64]) {
        // F = C · B · Cᵀ, quantised; B = Cᵀ · F · C.
        let mut f = mul8(&mul8(&self.c, b), &self.ct);
        for (v, &qq) in f.iter_mut().zip(q) {
            let x = *v / qq;
            *v = (x + 0.5f32.copysign(x)) as i32 as f32 * qq;
        }
        *b = mul8(&mul8(&self.ct, &f), &self.c);
    }

    /// Applies the blocking to a tightly packed RGBA frame, in place, one
    /// 16×16 macroblock at a time (edges replicated for partial blocks).
    fn apply(&self, rgba: &mut [u8], w: usize, h: usize) {
        let mut ys = [[0.0f32; 64]; 4];
        let mut cb = [0.0f32; 64];
        let mut cr = [0.0f32; 64];
        for by in (0..h).step_by(16) {
            for bx in (0..w).step_by(16) {
                cb.fill(0.0);
                cr.fill(0.0);
                for yy in 0..16 {
                    let py = (by + yy).min(h - 1);
                    for xx in 0..16 {
                        let px = (bx + xx).min(w - 1);
                        let i = (py * w + px) * 4;
                        let (r, g, b) = (rgba[i] as f32, rgba[i + 1] as f32, rgba[i + 2] as f32);
                        let y = 0.299 * r + 0.587 * g + 0.114 * b;
                        ys[(yy / 8) * 2 + xx / 8][(yy % 8) * 8 + xx % 8] = y - 128.0;
                        let ci = (yy / 2) * 8 + xx / 2;
                        cb[ci] += 0.25 * (-0.168_736 * r - 0.331_264 * g + 0.5 * b);
                        cr[ci] += 0.25 * (0.5 * r - 0.418_688 * g - 0.081_312 * b);
                    }
                }
                for yb in &mut ys {
                    self.block(yb, &self.qy);
                }
                self.block(&mut cb, &self.qc);
                self.block(&mut cr, &self.qc);
                for yy in 0..16.min(h - by) {
                    for xx in 0..16.min(w - bx) {
                        let i = ((by + yy) * w + bx + xx) * 4;
                        let y = ys[(yy / 8) * 2 + xx / 8][(yy % 8) * 8 + xx % 8] + 128.0;
                        let ci = (yy / 2) * 8 + xx / 2;
                        let (u, v) = (cb[ci], cr[ci]);
                        let px = &mut rgba[i..i + 3];
                        px[0] = to_u8(y + 1.402 * v);
                        px[1] = to_u8(y - 0.344_136 * u - 0.714_136 * v);
                        px[2] = to_u8(y + 1.772 * u);
                    }
                }
            }
        }
    }
}

// ---------------------------------------------------------------------------
// Scenes.

const NOISE_BITS: u32 = 13;
const NOISE_LEN: usize = 1 << NOISE_BITS;

/// A deterministic synthetic clip with exact ground truth. See the
/// [module documentation](self) for what it shows.
///
/// ```
/// use finger_mouse::scenes::Scene;
/// let scene = Scene::named("518", 7).unwrap();
/// let mut rgba = vec![0u8; scene.width() as usize * scene.height() as usize * 4];
/// scene.render_mut(0, &mut rgba).unwrap();
/// let (x, y) = scene.truth(0).unwrap();
/// let i = (y.round() as usize * scene.width() as usize + x.round() as usize) * 4;
/// assert!(rgba[i] > 120 && rgba[i + 1] < 80);   // the tape is red
/// ```
#[derive(Clone)]
pub struct Scene {
    name: String,
    seed: u64,
    config: SceneConfig,
    path: Path,
    body: Body,
    /// Tape centre per frame, in or out of view.
    tips: Vec<(f32, f32)>,
    /// Lagging hand anchor per frame (the finger points at it).
    anchors: Vec<(f32, f32)>,
    truth: Vec<Option<(f32, f32)>>,
    distractor: Option<Rect>,
    /// RGBA desk (with the distractor), alpha 255.
    background: Vec<u8>,
    noise: Vec<f32>,
    jpeg: Option<Jpeg>,
}

impl fmt::Debug for Scene {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Scene")
            .field("name", &self.name)
            .field("seed", &self.seed)
            .field("config", &self.config)
            .field("len", &self.len())
            .field("distractor", &self.distractor)
            .finish_non_exhaustive()
    }
}

impl Scene {
    /// The named scene (one of [`SCENE_NAMES`]) at 352×240 with its default
    /// look ([`SceneConfig::named`]).
    pub fn named(name: &str, seed: u64) -> Result<Scene, Error> {
        Scene::with_config(name, seed, SceneConfig::named(name)?)
    }

    /// The named scene at another frame size: the path is scaled uniformly by
    /// `min(width / 352, height / 240)` and centred, and so is the tape.
    pub fn named_with_size(name: &str, seed: u64, width: u32, height: u32) -> Result<Scene, Error> {
        check_dimensions(width, height)?;
        let mut c = SceneConfig::named(name)?;
        let k = (width as f32 / DEFAULT_WIDTH as f32).min(height as f32 / DEFAULT_HEIGHT as f32);
        c.width = width;
        c.height = height;
        c.tape_size = (c.tape_size * k).clamp(4.0, 128.0);
        Scene::with_config(name, seed, c)
    }

    /// The named scene's path (scaled and centred as in
    /// [`Scene::named_with_size`]) with any look. The tape size is taken from
    /// `config` as given.
    pub fn with_config(name: &str, seed: u64, config: SceneConfig) -> Result<Scene, Error> {
        config.check()?;
        let base = named_path(name, seed)?;
        let k = (config.width as f32 / DEFAULT_WIDTH as f32)
            .min(config.height as f32 / DEFAULT_HEIGHT as f32);
        let off = (
            (config.width as f32 - DEFAULT_WIDTH as f32 * k) * 0.5,
            (config.height as f32 - DEFAULT_HEIGHT as f32 * k) * 0.5,
        );
        Scene::build(name.to_string(), base.transformed(k, off), config, seed)
    }

    /// A scene following any path (in pixels of the configured frame).
    ///
    /// Fails if the path has non-finite points, lasts more than 100 000
    /// frames, or does not show at least half of the tape in frame 0, or if a
    /// distractor is asked for and there is no place for it ≥ 60 px from the
    /// path.
    pub fn from_path(path: Path, config: SceneConfig, seed: u64) -> Result<Scene, Error> {
        config.check()?;
        Scene::build("custom".to_string(), path, config, seed)
    }

    fn build(name: String, path: Path, config: SceneConfig, seed: u64) -> Result<Scene, Error> {
        if !path.is_finite() {
            return Err(Error::InvalidParameter {
                name: "path",
                expected: "finite waypoints",
                value: "a non-finite coordinate".to_string(),
            });
        }
        let dur = path.duration();
        if dur > 100_000.0 {
            return Err(Error::InvalidParameter {
                name: "path",
                expected: "at most 100000 frames long",
                value: crate::error::f32_text(dur),
            });
        }
        let (w, h) = (config.width, config.height);
        let body = Body::new(config.tape_size, w, h);
        let n = dur.floor() as usize + 1;
        let mut tips = Vec::with_capacity(n);
        let mut anchors = Vec::with_capacity(n);
        let mut lag = path.position(0.0);
        for i in 0..n {
            let a = path.position(i as f32);
            if i > 0 {
                let jmp = path.jumps_between(i as f32 - 1.0, i as f32);
                lag.0 += jmp.0 + 0.15 * (a.0 - lag.0 - jmp.0);
                lag.1 += jmp.1 + 0.15 * (a.1 - lag.1 - jmp.1);
            }
            tips.push(a);
            anchors.push((
                lag.0 + body.hand_lag_offset.0,
                lag.1 + body.hand_lag_offset.1,
            ));
        }
        let mut scene = Scene {
            name,
            seed,
            config,
            path,
            body,
            tips,
            anchors,
            truth: Vec::new(),
            distractor: None,
            background: Vec::new(),
            noise: Vec::new(),
            jpeg: config.jpeg_quality.map(Jpeg::new),
        };
        scene.truth = (0..n)
            .map(|i| {
                let p = scene.pose_at(i as f32);
                (scene.visible_fraction(p) >= 0.5).then_some(p.a)
            })
            .collect();
        if scene.truth[0].is_none() {
            return Err(Error::InvalidParameter {
                name: "path",
                expected: "a path whose start shows the tape (at least half of it in the frame)",
                value: crate::error::point_text(scene.tips[0].0, scene.tips[0].1),
            });
        }
        if config.distractor {
            scene.distractor = Some(scene.place_distractor()?);
        }
        scene.background = scene.desk();
        let mut r = rng(seed, 0x4E4F_4953);
        scene.noise = (0..NOISE_LEN)
            .map(|_| StandardNormal.sample(&mut r))
            .collect();
        Ok(scene)
    }

    /// The scene's name ("custom" for [`Scene::from_path`]).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The seed it was made with.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Its look.
    pub fn config(&self) -> &SceneConfig {
        &self.config
    }

    /// The fingertip's path, in pixels.
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.tips.len()
    }

    /// Always false: a scene has at least one frame.
    pub fn is_empty(&self) -> bool {
        self.tips.is_empty()
    }

    /// Frame width in pixels.
    pub fn width(&self) -> u32 {
        self.config.width
    }

    /// Frame height in pixels.
    pub fn height(&self) -> u32 {
        self.config.height
    }

    /// Frames per second.
    pub fn fps(&self) -> f32 {
        self.config.fps
    }

    /// Side of the tape band in pixels.
    pub fn tape_size(&self) -> f32 {
        self.config.tape_size
    }

    /// The centre of the tape in frame `i`, or `None` when less than half of
    /// the tape is in view or `i` is past the end (see the module docs).
    pub fn truth(&self, i: usize) -> Option<(f32, f32)> {
        self.truth.get(i).copied().flatten()
    }

    /// The tape centre in frame `i` whether in view or not (`None` only past
    /// the end).
    pub fn tip(&self, i: usize) -> Option<(f32, f32)> {
        self.tips.get(i).copied()
    }

    /// The starting window: a square `ceil(tape_size) + 2` pixels wide,
    /// centred on `truth(0)` (moved inside the frame if needed).
    pub fn initial_box(&self) -> Rect {
        let side = (self.config.tape_size.ceil() as u32 + 2).min(self.width().min(self.height()));
        let (x, y) = self.truth(0).unwrap_or(self.tips[0]);
        let r = Rect::centered(x, y, side, side);
        Rect::new(
            r.x.clamp(0, (self.width() - side) as i32),
            r.y.clamp(0, (self.height() - side) as i32),
            side,
            side,
        )
    }

    /// The bounding box of the red distractor, if the scene has one.
    pub fn distractor_box(&self) -> Option<Rect> {
        self.distractor
    }

    /// Brightness and white-balance gains of frame `i`, per channel.
    fn gains(&self, i: usize) -> [f32; 3] {
        let n = self.len();
        let u = if n > 1 {
            i as f32 / (n - 1) as f32
        } else {
            0.0
        };
        let b = 1.0 + self.config.lighting_drift * (TAU * u).sin();
        let w = u * u * (3.0 - 2.0 * u);
        let s = self.config.white_balance_shift * (1.0 - 2.0 * w);
        [b * (1.0 + s), b, b * (1.0 - s)]
    }

    /// The pose at time `t` (frames): tip from the path, direction towards
    /// the lagging hand anchor (interpolated between frames).
    fn pose_at(&self, t: f32) -> Pose {
        let a = self.path.position(t);
        let last = self.anchors.len() - 1;
        let t = clamp(t, 0.0, last as f32);
        let i0 = (t.floor() as usize).min(last);
        let i1 = (i0 + 1).min(last);
        let f = t - i0 as f32;
        let (p0, p1) = (self.anchors[i0], self.anchors[i1]);
        let an = (p0.0 + (p1.0 - p0.0) * f, p0.1 + (p1.1 - p0.1) * f);
        let (dx, dy) = (an.0 - a.0, an.1 - a.1);
        let len = (dx * dx + dy * dy).sqrt();
        let d = if len > 1e-3 {
            (dx / len, dy / len)
        } else {
            (0.0, 1.0)
        };
        Pose { a, d }
    }

    /// Fraction of the tape's area inside the frame.
    #[inline(never)]
    fn visible_fraction(&self, p: Pose) -> f32 {
        const K: usize = 12;
        let r = self.body.r;
        let n = (-p.d.1, p.d.0);
        let (w, h) = (self.width() as f32 - 0.5, self.height() as f32 - 0.5);
        let (mut inside, mut total) = (0u32, 0u32);
        for a in 0..K {
            let s = -r + (a as f32 + 0.5) * 2.0 * r / K as f32;
            for b in 0..K {
                let t = -r + (b as f32 + 0.5) * 2.0 * r / K as f32;
                if s < 0.0 && s * s + t * t > r * r {
                    continue;
                }
                total += 1;
                let x = p.a.0 + p.d.0 * s + n.0 * t;
                let y = p.a.1 + p.d.1 * s + n.1 * t;
                if x >= -0.5 && x < w && y >= -0.5 && y < h {
                    inside += 1;
                }
            }
        }
        inside as f32 / total.max(1) as f32
    }

    /// Picks a box for the distractor ≥ 60 px (plus a margin) from every tip
    /// position, preferring the upper part of the frame and a distance near
    /// 72 px (close enough to matter).
    #[inline(never)]
    fn place_distractor(&self) -> Result<Rect, Error> {
        let k = self.config.tape_size / 16.0;
        let (bw, bh) = ((26.0 * k).round() as i32, (18.0 * k).round() as i32);
        let (w, h) = (self.width() as i32, self.height() as i32);
        let step = ((4.0 * k).round() as i32).max(1);
        let margin = 4;
        let mut best: Option<(f32, Rect)> = None;
        let mut y = margin;
        while y + bh + margin <= h {
            let mut x = margin;
            while x + bw + margin <= w {
                let r = Rect::new(x, y, bw as u32, bh as u32);
                let dmin = self
                    .tips
                    .iter()
                    .map(|&p| rect_distance(&r, p))
                    .fold(f32::INFINITY, f32::min);
                if dmin >= 62.0 {
                    let score = (dmin - 72.0).abs() + 0.1 * y as f32;
                    if best.is_none_or(|(s, _)| score < s) {
                        best = Some((score, r));
                    }
                }
                x += step;
            }
            y += step;
        }
        best.map(|(_, r)| r).ok_or(Error::InvalidParameter {
            name: "distractor",
            expected: "a path that leaves room for a distractor 60 px away from it",
            value: "true".to_string(),
        })
    }

    /// The static desk, with the distractor if any.
    #[inline(never)]
    fn desk(&self) -> Vec<u8> {
        let (w, h) = (self.width() as usize, self.height() as usize);
        let k = self.config.tape_size / 16.0;
        let mut r = rng(self.seed, 0x4445_534B);
        // Low-frequency sinusoids.
        let waves: Vec<(f32, f32, f32, f32)> = (0..4)
            .map(|_| {
                let a = r.random_range(0.0..PI);
                let lambda = r.random_range(120.0..420.0f32) * k;
                let f = TAU / lambda;
                (a.cos() * f, a.sin() * f, r.random_range(0.0..TAU), 2.5)
            })
            .collect();
        // Value noise on a coarse grid.
        let cell = 28.0 * k;
        let gw = (w as f32 / cell).ceil() as usize + 2;
        let gh = (h as f32 / cell).ceil() as usize + 2;
        let grid: Vec<f32> = (0..gw * gh).map(|_| r.random_range(-1.0..1.0f32)).collect();
        let (cx, cy) = (w as f32 * 0.5, h as f32 * 0.5);
        let rmax2 = cx * cx + cy * cy;
        let mut out = vec![255u8; w * h * 4];
        for y in 0..h {
            for x in 0..w {
                let (fx, fy) = (x as f32, y as f32);
                let mut v = 0.0;
                for &(kx, ky, ph, amp) in &waves {
                    v += amp * (kx * fx + ky * fy + ph).sin();
                }
                let (gx, gy) = (fx / cell, fy / cell);
                let (ix, iy) = (gx as usize, gy as usize);
                let (tx, ty) = (gx - ix as f32, gy - iy as f32);
                let (sx, sy) = (tx * tx * (3.0 - 2.0 * tx), ty * ty * (3.0 - 2.0 * ty));
                let g = |i: usize, j: usize| grid[j * gw + i];
                let top = g(ix, iy) + (g(ix + 1, iy) - g(ix, iy)) * sx;
                let bot = g(ix, iy + 1) + (g(ix + 1, iy + 1) - g(ix, iy + 1)) * sx;
                v += 4.0 * (top + (bot - top) * sy);
                let grain = r.random_range(-2.5..2.5f32);
                let (dx, dy) = (fx - cx, fy - cy);
                let vig = 1.0 - 0.10 * (dx * dx + dy * dy) / rmax2 + 0.03 * (1.0 - fy / cy);
                let i = (y * w + x) * 4;
                for c in 0..3 {
                    let tint = [1.0, 0.6, 0.2][c];
                    let val = (DESK[c] + v * (0.6 + 0.4 * tint) + grain) * vig;
                    out[i + c] = to_u8(val);
                }
            }
        }
        if let Some(d) = self.distractor {
            draw_distractor(&mut out, w, h, d, k);
        }
        out
    }

    /// Renders frame `i` into `rgba` (tightly packed, `width × height × 4`
    /// bytes, alpha 255). Allocates nothing.
    pub fn render_mut(&self, i: usize, rgba: &mut [u8]) -> Result<(), Error> {
        let (w, h) = (self.width() as usize, self.height() as usize);
        if rgba.len() != w * h * 4 {
            return Err(Error::BufferLength {
                expected: w * h * 4,
                actual: rgba.len(),
            });
        }
        if i >= self.len() {
            return Err(Error::InvalidParameter {
                name: "frame",
                expected: "an index below the scene's length",
                value: format!("{i} (length {})", self.len()),
            });
        }
        rgba.copy_from_slice(&self.background);
        self.compose(i, rgba);
        self.finish(i, rgba);
        if let Some(j) = &self.jpeg {
            j.apply(rgba, w, h);
        }
        Ok(())
    }

    /// Draws shadow, hand, finger and tape, averaged over the exposure.
    fn compose(&self, i: usize, rgba: &mut [u8]) {
        let (w, h) = (self.width() as usize, self.height() as usize);
        let b = &self.body;
        let e = self.config.motion_blur;
        let t = i as f32;
        let substeps = if e > 0.0 {
            let p0 = self.path.position(t - 0.5 * e);
            let pm = self.path.position(t);
            let p1 = self.path.position(t + 0.5 * e);
            let dist = ((pm.0 - p0.0).powi(2) + (pm.1 - p0.1).powi(2)).sqrt()
                + ((p1.0 - pm.0).powi(2) + (p1.1 - pm.1).powi(2)).sqrt();
            ((dist / 1.5).ceil() as usize).clamp(1, MAX_SUBSTEPS)
        } else {
            1
        };
        let mut poses = [PoseGeom::default(); MAX_SUBSTEPS];
        let (mut x0, mut y0, mut x1, mut y1) = (f32::MAX, f32::MAX, f32::MIN, f32::MIN);
        for (j, pg) in poses.iter_mut().enumerate().take(substeps) {
            let tj = if substeps == 1 {
                t
            } else {
                t + e * ((j as f32 + 0.5) / substeps as f32 - 0.5)
            };
            *pg = PoseGeom::new(self.pose_at(tj), b);
            let bb = pg.bounds(b);
            x0 = x0.min(bb.0);
            y0 = y0.min(bb.1);
            x1 = x1.max(bb.2);
            y1 = y1.max(bb.3);
        }
        let poses = &poses[..substeps];
        let xa = x0.floor().max(0.0) as usize;
        let ya = y0.floor().max(0.0) as usize;
        let xb = (x1.ceil().max(0.0) as usize).min(w);
        let yb = (y1.ceil().max(0.0) as usize).min(h);
        let inv = 1.0 / substeps as f32;
        // 8×8 tiles; a pose is skipped on a tile whose centre is farther from
        // all its shapes (and their shadow) than the tile's half-diagonal plus
        // the antialiasing and shadow margins (the distances are 1-Lipschitz).
        const T: usize = 8;
        let reach = T as f32 * std::f32::consts::FRAC_1_SQRT_2 + 1.0;
        let mut ty = ya;
        while ty < yb {
            let ty1 = (ty + T).min(yb);
            let mut tx = xa;
            while tx < xb {
                let tx1 = (tx + T).min(xb);
                let c = ((tx + tx1 - 1) as f32 * 0.5, (ty + ty1 - 1) as f32 * 0.5);
                let mut active = 0u32;
                for (j, pg) in poses.iter().enumerate() {
                    let (d, ..) = pg.sdf(c, b);
                    let (s, ..) = pg.sdf((c.0 - b.shadow.0, c.1 - b.shadow.1), b);
                    let dmin = d[0].min(d[1]).min(d[2]);
                    let smin = s[0].min(s[1]).min(s[2]);
                    if dmin < reach || smin < reach + b.shadow_soft {
                        active |= 1 << j;
                    }
                }
                if active != 0 {
                    let idle = (substeps - active.count_ones() as usize) as f32;
                    for y in ty..ty1 {
                        let row = &mut rgba[y * w * 4..(y + 1) * w * 4];
                        for x in tx..tx1 {
                            let px = &mut row[x * 4..x * 4 + 3];
                            let bg = [px[0] as f32, px[1] as f32, px[2] as f32];
                            let p = (x as f32, y as f32);
                            let mut acc = [bg[0] * idle, bg[1] * idle, bg[2] * idle];
                            for (j, pg) in poses.iter().enumerate() {
                                if active & (1 << j) == 0 {
                                    continue;
                                }
                                let c = pg.shade(p, bg, b);
                                acc[0] += c[0];
                                acc[1] += c[1];
                                acc[2] += c[2];
                            }
                            for c in 0..3 {
                                px[c] = to_u8(acc[c] * inv);
                            }
                        }
                    }
                }
                tx = tx1;
            }
            ty = ty1;
        }
    }

    /// Applies lighting and white-balance gains and sensor noise.
    fn finish(&self, i: usize, rgba: &mut [u8]) {
        let g = self.gains(i);
        let sigma = self.config.noise_sigma;
        if sigma == 0.0 && g == [1.0; 3] {
            return;
        }
        let mut r = rng(self.seed, 0x1000_0000_0000 + i as u64);
        let mask = (NOISE_LEN - 1) as u64;
        let table = &self.noise[..NOISE_LEN];
        for px in rgba.chunks_exact_mut(4) {
            let bits = r.next_u64();
            for c in 0..3 {
                let n = table[((bits >> (NOISE_BITS as usize * c)) & mask) as usize];
                let v = px[c] as f32 * g[c] + sigma * n;
                px[c] = to_u8(v);
            }
        }
    }
}

/// Rounds to the nearest level, saturating at 0 and 255 (NaN → 0). Cheaper
/// than `f32::round`, which is a library call on baseline x86-64 and wasm.
#[inline]
fn to_u8(v: f32) -> u8 {
    (v + 0.5) as u8
}

/// Euclidean distance from point `p` to the nearest pixel centre of `r`.
fn rect_distance(r: &Rect, p: (f32, f32)) -> f32 {
    let (x0, y0) = (r.x as f32, r.y as f32);
    let (x1, y1) = (x0 + r.width as f32 - 1.0, y0 + r.height as f32 - 1.0);
    let dx = (x0 - p.0).max(p.0 - x1).max(0.0);
    let dy = (y0 - p.1).max(p.1 - y1).max(0.0);
    (dx * dx + dy * dy).sqrt()
}

/// A red rounded rectangle (a lid, an eraser…) with a soft shadow and mild
/// shading, inside the box `d`.
fn draw_distractor(out: &mut [u8], w: usize, h: usize, d: Rect, k: f32) {
    let (cx, cy) = d.center();
    let (hx, hy) = (d.width as f32 * 0.5 - 0.5, d.height as f32 * 0.5 - 0.5);
    let rad = 5.0 * k;
    let sdf = |x: f32, y: f32| {
        let qx = (x - cx).abs() - (hx - rad);
        let qy = (y - cy).abs() - (hy - rad);
        let ox = qx.max(0.0);
        let oy = qy.max(0.0);
        (ox * ox + oy * oy).sqrt() + qx.max(qy).min(0.0) - rad
    };
    let sh = (3.0 * k, 4.0 * k);
    let x0 = (d.x - 2).max(0) as usize;
    let y0 = (d.y - 2).max(0) as usize;
    let x1 = ((d.x + d.width as i32) as f32 + sh.0 + 4.0).min(w as f32) as usize;
    let y1 = ((d.y + d.height as i32) as f32 + sh.1 + 4.0).min(h as f32) as usize;
    for y in y0..y1 {
        for x in x0..x1 {
            let (fx, fy) = (x as f32, y as f32);
            let i = (y * w + x) * 4;
            let mut col = [out[i] as f32, out[i + 1] as f32, out[i + 2] as f32];
            let s = sdf(fx - sh.0, fy - sh.1);
            let a = 0.3 * (1.0 - ((s + 2.0 * k) / (4.0 * k)).clamp(0.0, 1.0));
            for c in &mut col {
                *c *= 1.0 - a;
            }
            let cov = (0.5 - sdf(fx, fy)).clamp(0.0, 1.0);
            if cov > 0.0 {
                let u = ((fx - cx) / hx).clamp(-1.0, 1.0);
                let f = 0.78 + 0.22 * (1.0 - u * u).sqrt() - 0.08 * (fy - cy) / hy;
                for c in 0..3 {
                    col[c] += (DISTRACTOR[c] * f - col[c]) * cov;
                }
            }
            for c in 0..3 {
                out[i + c] = to_u8(col[c]);
            }
        }
    }
}

/// Random handwriting-like strokes for pre-learning a motion model: `count`
/// strokes of 3 to 8 minimum-jerk segments (lines and arcs, peak speeds from
/// about 1 to 25 px/frame, occasional short pauses) within a 352×240 frame,
/// each sampled once per frame.
pub fn training_strokes(seed: u64, count: usize) -> Vec<Vec<(f32, f32)>> {
    let mut r = rng(seed, 0x5452_4149);
    let (w, h) = (DEFAULT_WIDTH as f32, DEFAULT_HEIGHT as f32);
    let mut strokes = Vec::with_capacity(count);
    for _ in 0..count {
        let start = (
            r.random_range(40.0..w - 40.0),
            r.random_range(40.0..h - 40.0),
        );
        let mut p = Path::new(start);
        let segments = r.random_range(3..=8);
        for _ in 0..segments {
            let peak: f32 = r.random_range(1.0..25.0);
            let e = p.end();
            if r.random_bool(0.35) {
                let radius: f32 = r.random_range(15.0..60.0);
                let a: f32 = r.random_range(0.0..TAU);
                let mut c = (e.0 + radius * a.cos(), e.1 + radius * a.sin());
                c.0 = clamp(c.0, radius, w - radius);
                c.1 = clamp(c.1, radius, h - radius);
                let sweep =
                    r.random_range(0.5..1.5f32) * PI * if r.random_bool(0.5) { 1.0 } else { -1.0 };
                let len = sweep.abs() * radius;
                p = p.arc(c, sweep, (1.875 * len / peak).max(4.0));
            } else {
                let to = (
                    r.random_range(20.0..w - 20.0),
                    r.random_range(20.0..h - 20.0),
                );
                let len = ((to.0 - e.0).powi(2) + (to.1 - e.1).powi(2)).sqrt();
                p = p.line_to(to, (1.875 * len / peak).max(4.0));
            }
            if r.random_bool(0.2) {
                p = p.pause(r.random_range(1.0..8.0));
            }
        }
        let n = p.duration().floor() as usize + 1;
        strokes.push((0..n).map(|i| p.position(i as f32)).collect());
    }
    strokes
}

#[cfg(test)]
mod tests {
    use super::*;

    fn speeds(s: &Scene) -> Vec<f32> {
        (1..s.len())
            .map(|i| {
                let (a, b) = (s.tip(i - 1).unwrap(), s.tip(i).unwrap());
                ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt()
            })
            .collect()
    }

    fn buf(s: &Scene) -> Vec<u8> {
        vec![0u8; s.width() as usize * s.height() as usize * 4]
    }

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

    #[test]
    fn all_scenes_build_and_start_visible() {
        for &name in SCENE_NAMES {
            let s = Scene::named(name, 1).unwrap();
            assert!(s.truth(0).is_some(), "{name}");
            let b = s.initial_box();
            assert!(b.check_inside(s.width(), s.height()).is_ok());
            assert_eq!(b.width, 18);
            let (cx, cy) = b.center();
            let (tx, ty) = s.truth(0).unwrap();
            assert!((cx - tx).abs() <= 0.5 && (cy - ty).abs() <= 0.5);
            assert_eq!(s.truth(s.len()), None);
        }
    }

    #[test]
    fn truth_lies_on_red_tape() {
        for &name in SCENE_NAMES {
            if name.starts_with("blur") {
                continue;
            }
            let s = Scene::named(name, 3).unwrap();
            let mut rgba = buf(&s);
            let (w, h) = (s.width() as f32, s.height() as f32);
            let mut checked = 0;
            for i in (0..s.len()).step_by(3) {
                let Some((x, y)) = s.truth(i) else { continue };
                if x < 1.0 || y < 1.0 || x > w - 2.0 || y > h - 2.0 {
                    continue;
                }
                s.render_mut(i, &mut rgba).unwrap();
                let k = (y.round() as usize * s.width() as usize + x.round() as usize) * 4;
                let (r, g, b) = (rgba[k] as f32, rgba[k + 1] as f32, rgba[k + 2] as f32);
                assert!(
                    r > 100.0 && r > 2.5 * g && r > 2.5 * b,
                    "{name} frame {i} at ({x}, {y}): {r} {g} {b}"
                );
                checked += 1;
            }
            assert!(checked > s.len() / 4, "{name}: {checked}");
        }
    }

    #[test]
    fn blurred_truth_is_reddish() {
        let s = Scene::named("blur-noise-jpeg", 3).unwrap();
        let mut rgba = buf(&s);
        let mut red = 0;
        let mut total = 0;
        for i in 0..s.len() {
            let Some((x, y)) = s.truth(i) else { continue };
            s.render_mut(i, &mut rgba).unwrap();
            let k = (y.round() as usize * s.width() as usize + x.round() as usize) * 4;
            total += 1;
            if rgba[k] as i32 > rgba[k + 1] as i32 + 40 {
                red += 1;
            }
        }
        assert!(red * 10 > total * 8, "{red} of {total}");
    }

    fn red_pixels(rgba: &[u8]) -> usize {
        rgba.chunks_exact(4)
            .filter(|p| {
                p[0] > 100 && p[0] as u32 > 2 * p[1] as u32 + 20 && p[0] > 2 * (p[2] / 2) + 20
            })
            .count()
    }

    #[test]
    fn exit_reenter_truth_is_none_exactly_when_out_of_view() {
        let s = Scene::named("exit-reenter", 5).unwrap();
        let mut rgba = buf(&s);
        let area = 16.0 * 8.0 + PI * 32.0; // rectangle half + cap
        let mut out = 0;
        let mut seen_out = false;
        let mut came_back = false;
        for i in 0..s.len() {
            s.render_mut(i, &mut rgba).unwrap();
            let red = red_pixels(&rgba) as f32;
            match s.truth(i) {
                None => {
                    out += 1;
                    seen_out = true;
                    assert!(red < 0.5 * area, "frame {i}: {red} red pixels while out");
                }
                Some(_) => {
                    if seen_out {
                        came_back = true;
                    }
                    assert!(red > 0.4 * area, "frame {i}: {red} red pixels while in");
                }
            }
        }
        assert!(came_back);
        assert!((20..=45).contains(&out), "{out} frames out of view");
        // Out frames form one run; the re-entry is far from the exit.
        let first = (0..s.len()).find(|&i| s.truth(i).is_none()).unwrap();
        let last = (0..s.len()).rev().find(|&i| s.truth(i).is_none()).unwrap();
        assert_eq!(last - first + 1, out);
        let a = s.tip(first - 1).unwrap();
        let b = s.tip(last + 1).unwrap();
        assert!(((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt() > 100.0);
    }

    #[test]
    fn circle_fast_is_fast_and_reverses() {
        for seed in [0, 1, 2] {
            let s = Scene::named("circle-fast", seed).unwrap();
            assert!((400..=600).contains(&s.len()), "{}", s.len());
            let peak = speeds(&s).into_iter().fold(0.0, f32::max);
            assert!(peak >= 25.0, "peak {peak}");
            let mut signs = Vec::new();
            for i in 2..s.len() {
                let (a, b, c) = (
                    s.tip(i - 2).unwrap(),
                    s.tip(i - 1).unwrap(),
                    s.tip(i).unwrap(),
                );
                let v1 = (b.0 - a.0, b.1 - a.1);
                let v2 = (c.0 - b.0, c.1 - b.1);
                let cross = v1.0 * v2.1 - v1.1 * v2.0;
                if cross.abs() > 0.5 {
                    signs.push(cross > 0.0);
                }
            }
            let flips = signs.windows(2).filter(|w| w[0] != w[1]).count();
            assert!(flips >= 6, "{flips} reversals");
            for i in 0..s.len() {
                assert!(s.truth(i).is_some());
            }
        }
    }

    #[test]
    fn jump_has_one_big_step_after_slow_motion() {
        for seed in [0, 9, 42] {
            let s = Scene::named("jump", seed).unwrap();
            let v = speeds(&s);
            let big: Vec<usize> = (0..v.len()).filter(|&i| v[i] > 10.0).collect();
            assert_eq!(big.len(), 1, "{big:?}");
            let k = big[0];
            assert!((35.0..=45.0).contains(&v[k]), "{}", v[k]);
            assert!(v[..k].iter().all(|&x| x < 5.0));
            assert!(v[k + 1..].iter().all(|&x| x < 5.0));
            assert!(k > 30);
        }
    }

    #[test]
    fn distractor_is_far_from_path_and_red() {
        let s = Scene::named("distractor", 11).unwrap();
        let d = s.distractor_box().unwrap();
        for i in 0..s.len() {
            let p = s.tip(i).unwrap();
            assert!(rect_distance(&d, p) >= 60.0, "frame {i}");
        }
        let mut rgba = buf(&s);
        s.render_mut(0, &mut rgba).unwrap();
        let (cx, cy) = d.center();
        let k = (cy as usize * s.width() as usize + cx as usize) * 4;
        assert!(rgba[k] > 100 && rgba[k + 1] < 60, "{:?}", &rgba[k..k + 4]);
        assert!(Scene::named("518", 0).unwrap().distractor_box().is_none());
    }

    #[test]
    fn slow_scenes_are_slow() {
        let s = Scene::named("518", 4).unwrap();
        assert!((300..=420).contains(&s.len()), "{}", s.len());
        let peak = speeds(&s).into_iter().fold(0.0, f32::max);
        assert!(peak < 7.0 && peak > 2.0, "{peak}");
    }

    #[test]
    fn deterministic_rendering() {
        let a = Scene::named("distractor", 5).unwrap();
        let b = Scene::named("distractor", 5).unwrap();
        let c = Scene::named("distractor", 6).unwrap();
        let (mut x, mut y, mut z) = (buf(&a), buf(&a), buf(&a));
        // Render order does not matter.
        a.render_mut(30, &mut x).unwrap();
        b.render_mut(10, &mut y).unwrap();
        b.render_mut(30, &mut y).unwrap();
        c.render_mut(30, &mut z).unwrap();
        assert_eq!(x, y);
        assert_ne!(x, z);
        assert!(x.chunks_exact(4).all(|p| p[3] == 255));
        // Different frames of one scene differ in noise even at rest.
        a.render_mut(0, &mut x).unwrap();
        a.render_mut(1, &mut y).unwrap();
        assert_ne!(x, y);
    }

    #[test]
    fn rejects_bad_input() {
        let s = Scene::named("518", 0).unwrap();
        let mut small = vec![0u8; 10];
        assert!(matches!(
            s.render_mut(0, &mut small),
            Err(Error::BufferLength { actual: 10, .. })
        ));
        let mut rgba = buf(&s);
        assert!(s.render_mut(s.len(), &mut rgba).is_err());
        assert!(matches!(
            Scene::named("nope", 0),
            Err(Error::UnknownName { kind: "scene", .. })
        ));
        assert!(matches!(
            Scene::named_with_size("518", 0, 0, 10),
            Err(Error::Dimensions { .. })
        ));
        let c = SceneConfig {
            noise_sigma: f32::NAN,
            ..SceneConfig::default()
        };
        assert!(Scene::with_config("518", 0, c).is_err());
        let c = SceneConfig {
            jpeg_quality: Some(0),
            ..SceneConfig::default()
        };
        assert!(Scene::with_config("518", 0, c).is_err());
        let p = Path::new((f32::NAN, 0.0)).line_to((1.0, 1.0), 3.0);
        assert!(Scene::from_path(p, SceneConfig::default(), 0).is_err());
        let p = Path::new((-100.0, 0.0));
        assert!(Scene::from_path(p, SceneConfig::default(), 0).is_err());
        let p = Path::new((100.0, 100.0)).pause(1e9);
        assert!(Scene::from_path(p, SceneConfig::default(), 0).is_err());
    }

    #[test]
    fn scales_to_other_sizes() {
        let s = Scene::named_with_size("circle-fast", 0, 640, 480).unwrap();
        let base = Scene::named("circle-fast", 0).unwrap();
        assert_eq!(s.len(), base.len());
        let k = 640.0 / 352.0;
        assert!((s.tape_size() - 16.0 * k).abs() < 1e-3);
        let (a, b) = (s.truth(100).unwrap(), base.truth(100).unwrap());
        assert!((a.0 - (b.0 * k)).abs() < 1e-2);
        assert!((a.1 - (b.1 * k + (480.0 - 240.0 * k) / 2.0)).abs() < 1e-2);
        let mut rgba = buf(&s);
        s.render_mut(100, &mut rgba).unwrap();
        let e = Scene::named_with_size("exit-reenter", 0, 1280, 720).unwrap();
        assert!((0..e.len()).any(|i| e.truth(i).is_none()));
    }

    #[test]
    fn jpeg_block_is_a_real_quantiser() {
        let j = Jpeg::new(40);
        let mut flat = [37.0f32; 64];
        j.block(&mut flat, &j.qy);
        // DC 37·8 = 296 quantised by 20 (16·125/100) → 300/8 = 37.5.
        assert!(flat.iter().all(|&v| (v - 37.5).abs() < 1e-3), "{flat:?}");
        let mut b = [0.0f32; 64];
        for (k, v) in b.iter_mut().enumerate() {
            *v = ((k * 37) % 64) as f32 - 32.0; // high-frequency mess
        }
        let orig = b;
        j.block(&mut b, &j.qy);
        let err: f32 = b.iter().zip(&orig).map(|(a, o)| (a - o).abs()).sum::<f32>() / 64.0;
        assert!(err > 2.0, "{err}");
    }

    #[test]
    fn training_strokes_are_deterministic_and_smooth() {
        let a = training_strokes(1, 20);
        assert_eq!(a, training_strokes(1, 20));
        assert_ne!(a, training_strokes(2, 20));
        assert_eq!(a.len(), 20);
        for s in &a {
            assert!(s.len() > 10);
            for w in s.windows(2) {
                let d = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
                assert!(d < 30.0, "{d}");
            }
        }
    }
}
