//! [`Person`]: the head and shoulders facing the camera, drawn from a seed:
//! their shapes (design px about the face's centre), colours (linear
//! light), and motion (head sway, breathing, talking).

use super::colour::{linear_from_srgb8, linear_hex};
use super::facing_setup::FacingSetup;
use super::palette::{Cloth, Pattern};
use super::shape::{Layers, coverage, ellipse, mix, rounded_box, scale, smoothstep};
use super::skin_tone::SkinTone;
use crate::label::Label;
use crate::random::rng;
use glam::Vec2;
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;
use std::f32::consts::TAU;

/// The sizes of the head and body, design px (the tape 16 wide), drawn per
/// seed from these ranges. A face 14–16 cm wide at 60 cm from a webcam,
/// with the taped finger (1.6–2 cm) held nearer the camera, is 4.3 to 5
/// tape widths across; the rest is in proportion to the face (its
/// half-width `a`, half-height `b`), after the usual drawing canon (eyes
/// halfway down the head, as far apart as an eye is wide; the mouth a
/// third of the way from the nose to the chin).
mod size {
    /// The face's half-width `a`.
    pub(super) const FACE_HALF_WIDTH: (f32, f32) = (34.0, 40.0);
    /// Its half-height `b` over `a`.
    pub(super) const FACE_ASPECT: (f32, f32) = (1.26, 1.36);
    /// The face centre's height in the frame (240 high).
    pub(super) const FACE_Y: (f32, f32) = (80.0, 94.0);
    /// How far the face centre is off the frame's middle, either way.
    pub(super) const FACE_X_OFF: f32 = 22.0;
    /// The eyes' centres, `(±x·a, y·b)`.
    pub(super) const EYE: (f32, f32) = (0.40, -0.12);
    /// An eye's half-sizes, `(x·a, y·b)`.
    pub(super) const EYE_SIZE: (f32, f32) = (0.19, 0.072);
    /// The lips' centre line, `y·b`.
    pub(super) const LIPS_Y: f32 = 0.56;
    /// Their half-width over `a`.
    pub(super) const LIPS_HALF_WIDTH: (f32, f32) = (0.30, 0.36);
    /// The upper and lower lips' heights over `b`.
    pub(super) const LIP_HEIGHTS: (f32, f32) = (0.085, 0.11);
    /// The shoulders' top below the face's centre, over `b`, plus design px.
    pub(super) const SHOULDER_DROP: (f32, f32) = (12.0, 20.0);
    /// The shoulders' half-width over `a`.
    pub(super) const SHOULDER_HALF_WIDTH: (f32, f32) = (2.6, 3.1);
    /// The neck's half-width over `a`.
    pub(super) const NECK_HALF_WIDTH: f32 = 0.52;
}

/// The motions of a person at rest in front of a webcam, drawn per seed.
/// Head sway: a few px, slow (two sines, 0.07–0.2 Hz); breathing: the
/// shoulders and chest rise and fall 0.2–0.3 Hz (12–18 breaths a minute,
/// the resting adult rate); talking: the lips part 3–5 times a second
/// (the syllable rate of speech) in bursts of 1–3 s with pauses of 1–2 s.
mod motion {
    /// The head sway's amplitude, design px (2–4 px at 640×480).
    pub(super) const SWAY: (f32, f32) = (1.0, 2.0);
    /// Its two frequencies, Hz.
    pub(super) const SWAY_HZ: [(f32, f32); 2] = [(0.07, 0.12), (0.13, 0.2)];
    /// Breathing's amplitude (the shoulders' rise), design px.
    pub(super) const BREATH: (f32, f32) = (0.6, 1.2);
    /// Its frequency, Hz.
    pub(super) const BREATH_HZ: (f32, f32) = (0.2, 0.3);
    /// How much of the breathing the head takes.
    pub(super) const HEAD_BREATH: f32 = 0.4;
    /// Syllables a second while talking.
    pub(super) const SYLLABLE_HZ: (f32, f32) = (3.0, 5.0);
    /// A burst of talk and a pause, s.
    pub(super) const BURST_S: (f32, f32) = (1.0, 3.0);
    pub(super) const PAUSE_S: (f32, f32) = (1.0, 2.0);
    /// The lips' widest opening, design px.
    pub(super) const OPEN: f32 = 3.2;
}

/// A hair style.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Hair {
    /// Short: a cap over the top of the head.
    Short,
    /// Long, down to the shoulders, over the ears.
    Long,
    /// A full round volume of curls.
    Curly,
    /// Very short, close to the scalp.
    Buzz,
}

/// The cut of the clothes round the neck.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum Neckline {
    /// A round neck.
    Crew,
    /// A V neck.
    Vee,
    /// A shirt's open collar.
    Collar,
}

/// The hair colours a seed chooses from, `0xRRGGBB`: black, dark brown,
/// brown, blonde, grey; and last auburn, whose saturated orange-red is
/// within the red tape's hue (15°), only where the look's clothes are of
/// the red family.
const HAIR: [u32; 6] = [0x1A1614, 0x34251C, 0x5C3F2A, 0xBA9C6A, 0x989692, 0x7A361E];

/// The iris colours, `0xRRGGBB`: dark brown, brown, hazel, blue, green,
/// grey.
const IRIS: [u32; 6] = [0x302018, 0x583A26, 0x705A32, 0x4E6C8C, 0x506E4E, 0x6E7478];

/// The white of the eye, the mouth's inside, the teeth, and the lashes,
/// `0xRRGGBB`.
const SCLERA: u32 = 0xDED6CC;
const MOUTH: u32 = 0x3E1A1C;
const TEETH: u32 = 0xD6CEBE;
const LASH: u32 = 0x221A16;

/// A person facing the camera, drawn from a seed: every size in design px,
/// every colour in linear light (reflectance under D65).
#[derive(Debug, Clone)]
pub(crate) struct Person {
    face: [f32; 3],
    lips: [f32; 3],
    /// The face's centre at rest, design px in the frame.
    pub(crate) centre: Vec2,
    /// The face's half-width and half-height.
    pub(crate) a: f32,
    pub(crate) b: f32,
    /// The natural lips' colour (the cheeks' and ears' flush).
    flush: [f32; 3],
    /// Whether the lips wear a lipstick (glossier).
    lipstick: bool,
    pub(crate) palm: [f32; 3],
    pub(crate) back: [f32; 3],
    hair: [f32; 3],
    hair_style: Hair,
    iris: [f32; 3],
    /// Where the eyes look, design px.
    gaze: Vec2,
    lips_half_width: f32,
    lip_heights: (f32, f32),
    /// The shoulders' top below the face's centre, their half-width.
    shoulder_y: f32,
    shoulder_w: f32,
    neckline: Neckline,
    pub(crate) cloth: Cloth,
    /// The cloth's colours in linear light.
    cloth_lin: [f32; 3],
    cloth_second: [f32; 3],
    /// The key light's side, ±1 (x), as seen by the camera.
    light_side: f32,
    /// Folds' phases.
    folds: [f32; 2],
    sway: [(f32, f32, f32); 2],
    breath: (f32, f32, f32),
    /// Talking: syllable rate, and the bursts' starts and ends (s), or
    /// none.
    talk: Option<(f32, Vec<(f32, f32)>)>,
}

/// `x²`, `x³`, `x⁴` (`powi` goes through the platform's maths library).
#[inline]
fn sq(x: f32) -> f32 {
    x * x
}

#[inline]
fn cube(x: f32) -> f32 {
    x * x * x
}

#[inline]
fn quartic(x: f32) -> f32 {
    sq(sq(x))
}

fn pick<T: Copy>(r: &mut Xoshiro256PlusPlus, from: &[T]) -> T {
    from[r.random_range(0..from.len())]
}

fn range(r: &mut Xoshiro256PlusPlus, (lo, hi): (f32, f32)) -> f32 {
    r.random_range(lo..=hi)
}

/// The stream of the person's random choices.
const PERSON_STREAM: u64 = 0x5045_5253;

impl Person {
    /// The person of `seed` in a frame `frame` design px large (240 high),
    /// with the choices of `setup`; `duration` s of talk are scripted if it
    /// talks.
    pub(crate) fn drawn(seed: u64, frame: Vec2, setup: &FacingSetup, duration: f32) -> Person {
        // Separate streams, so that choosing, say, another skin tone keeps
        // the same face, clothes and motion.
        let mut g = rng(seed, PERSON_STREAM);
        let a = range(&mut g, size::FACE_HALF_WIDTH);
        let b = a * range(&mut g, size::FACE_ASPECT);
        let centre = Vec2::new(
            frame.x * 0.5 + g.random_range(-size::FACE_X_OFF..=size::FACE_X_OFF),
            range(&mut g, size::FACE_Y),
        );
        let lips_half_width = a * range(&mut g, size::LIPS_HALF_WIDTH);
        let lip_heights = (
            b * size::LIP_HEIGHTS.0 * g.random_range(0.85..=1.15f32),
            b * size::LIP_HEIGHTS.1 * g.random_range(0.85..=1.15f32),
        );
        let shoulder_y = b + range(&mut g, size::SHOULDER_DROP);
        let shoulder_w = a * range(&mut g, size::SHOULDER_HALF_WIDTH);
        let hair_style = pick(&mut g, &[Hair::Short, Hair::Long, Hair::Curly, Hair::Buzz]);
        let neckline = pick(&mut g, &[Neckline::Crew, Neckline::Vee, Neckline::Collar]);
        let light_side = if g.random_bool(0.5) { 1.0 } else { -1.0 };
        let gaze = Vec2::new(g.random_range(-0.8..=0.8), g.random_range(-0.3..=0.3));
        let folds = [g.random_range(0.0..TAU), g.random_range(0.0..TAU)];
        let mut m = rng(seed, PERSON_STREAM + 1);
        let sway = [0, 1].map(|k| {
            (
                range(&mut m, motion::SWAY) * if k == 0 { 1.0 } else { 0.5 },
                range(&mut m, motion::SWAY_HZ[k]),
                m.random_range(0.0..TAU),
            )
        });
        let breath = (
            range(&mut m, motion::BREATH),
            range(&mut m, motion::BREATH_HZ),
            m.random_range(0.0..TAU),
        );
        let talk = setup.talking.then(|| {
            let rate = range(&mut m, motion::SYLLABLE_HZ);
            let mut bursts = Vec::new();
            let mut t = m.random_range(0.0..1.0f32);
            while t < duration {
                let end = t + range(&mut m, motion::BURST_S);
                bursts.push((t, end));
                t = end + range(&mut m, motion::PAUSE_S);
            }
            (rate, bursts)
        });
        let mut c = rng(seed, PERSON_STREAM + 2);
        let tone = SkinTone::drawn(pick(&mut c, setup.skin_types), &mut c);
        let palette = setup
            .palette
            .unwrap_or(super::palette::Palette::of_seed(seed));
        let cloth = pick(&mut c, &palette.clothes(setup.red_clothes));
        let lipstick = pick(&mut c, &palette.lipsticks());
        let hair = pick(&mut c, if setup.red_clothes { &HAIR } else { &HAIR[..5] });
        let iris = pick(&mut c, &IRIS);
        let lips = if setup.lipstick {
            linear_from_srgb8(lipstick)
        } else {
            SkinTone::linear(tone.lips)
        };
        let second = match cloth.pattern {
            Pattern::Solid => cloth.colour,
            Pattern::Stripes(s, _) | Pattern::Check(s, _) => s,
        };
        Person {
            centre,
            a,
            b,
            face: SkinTone::linear(tone.face),
            lips,
            flush: SkinTone::linear(tone.lips),
            lipstick: setup.lipstick,
            palm: SkinTone::linear(tone.palm),
            back: SkinTone::linear(tone.back),
            hair: linear_hex(hair),
            hair_style,
            iris: linear_hex(iris),
            gaze,
            lips_half_width,
            lip_heights,
            shoulder_y,
            shoulder_w,
            neckline,
            cloth,
            cloth_lin: linear_from_srgb8(cloth.colour),
            cloth_second: linear_from_srgb8(second),
            light_side,
            folds,
            sway,
            breath,
            talk,
        }
    }

    /// The lips' centre at rest, design px in the frame.
    pub(crate) fn lips_centre(&self) -> Vec2 {
        self.centre + Vec2::new(0.0, size::LIPS_Y * self.b)
    }

    /// The lips' half-width, design px.
    pub(crate) fn lips_half_width(&self) -> f32 {
        self.lips_half_width
    }

    /// The shoulders' top (at the neck) and half-width, design px in the
    /// frame.
    pub(crate) fn shoulders(&self) -> (f32, f32) {
        (self.centre.y + self.shoulder_y, self.shoulder_w)
    }

    /// The head's offset from rest at time `t` s, design px: the sway and
    /// its share of the breathing.
    pub(crate) fn head_offset(&self, t: f32) -> Vec2 {
        let s = |(amp, hz, ph): (f32, f32, f32)| amp * libm::sinf(TAU * hz * t + ph);
        let [a, b] = self.sway;
        Vec2::new(
            s(a) + s(b),
            0.45 * s((a.0, a.1 * 1.3, a.2 + 1.0)) - motion::HEAD_BREATH * self.breath_rise(t),
        )
    }

    /// The body's offset from rest at time `t` s, design px: down while the
    /// shoulders fall.
    pub(crate) fn body_offset(&self, t: f32) -> Vec2 {
        Vec2::new(0.0, -self.breath_rise(t))
    }

    /// How far the shoulders are raised at `t` s, design px.
    fn breath_rise(&self, t: f32) -> f32 {
        let (amp, hz, ph) = self.breath;
        amp * 0.5 * (1.0 + libm::sinf(TAU * hz * t + ph))
    }

    /// How far apart the lips are at time `t` s, design px (0 closed).
    pub(crate) fn mouth_open(&self, t: f32) -> f32 {
        let Some((rate, bursts)) = &self.talk else {
            return 0.0;
        };
        let Some(&(t0, t1)) = bursts.iter().find(|&&(a, b)| a <= t && t < b) else {
            return 0.0;
        };
        let phase = (t - t0) * rate;
        let syllable = libm::sinf(std::f32::consts::PI * (phase - libm::floorf(phase)));
        let envelope = smoothstep(t0, t0 + 0.15, t) * (1.0 - smoothstep(t1 - 0.15, t1, t));
        motion::OPEN * syllable * syllable * envelope
    }

    /// Whether the person ever talks.
    #[cfg(test)]
    pub(crate) fn talks(&self) -> bool {
        self.talk.is_some()
    }

    /// The box about the face's centre (design px) that the lips and the
    /// mouth can change in while talking.
    pub(crate) fn mouth_box(&self) -> (Vec2, Vec2) {
        let y = size::LIPS_Y * self.b;
        let (hu, hl) = self.lip_heights;
        (
            Vec2::new(-self.lips_half_width - 2.0, y - hu - 2.5),
            Vec2::new(self.lips_half_width + 2.0, y + hl + motion::OPEN + 2.0),
        )
    }

    /// The head's bounding box about the face's centre, design px.
    pub(crate) fn head_box(&self) -> (Vec2, Vec2) {
        let (a, b) = (self.a, self.b);
        match self.hair_style {
            Hair::Long => (
                Vec2::new(-a - 12.0, -b - 10.0),
                Vec2::new(a + 12.0, b + 44.0),
            ),
            Hair::Curly => (
                Vec2::new(-a - 20.0, -b - 18.0),
                Vec2::new(a + 20.0, b + 4.0),
            ),
            _ => (Vec2::new(-a - 9.0, -b - 9.0), Vec2::new(a + 9.0, b + 4.0)),
        }
    }

    /// The body's bounding box about the face's centre, design px, down to
    /// `bottom`.
    pub(crate) fn body_box(&self, bottom: f32) -> (Vec2, Vec2) {
        let w = self.shoulder_w * 1.35 + 4.0;
        (
            Vec2::new(-w, 0.45 * self.b),
            Vec2::new(w, bottom.max(self.shoulder_y + 8.0)),
        )
    }

    /// The skin's colour with the face's shading at `q`.
    fn skin_shade(&self, q: Vec2, rx: f32) -> f32 {
        let (u, v) = (q.x / rx, q.y / self.b);
        let nz = (1.0 - u * u - v * v).max(0.0).sqrt();
        let l = Vec2::new(0.42 * self.light_side, -0.4);
        let lz = (1.0 - l.length_squared()).sqrt();
        let diffuse = (u * l.x + v * 0.6 * l.y + nz * lz).max(0.0);
        0.5 + 0.55 * diffuse
    }

    /// The face's half-width at height `v` (narrower towards the chin).
    fn face_rx(&self, v: f32) -> f32 {
        let down = (v / self.b).clamp(0.0, 1.0);
        let up = (-v / self.b).clamp(0.0, 1.0);
        self.a * (1.0 - 0.22 * down * down) * (1.0 - 0.05 * up * up)
    }

    /// The distance from `q` to the face's outline.
    fn face_distance(&self, q: Vec2) -> f32 {
        let rx = self.face_rx(q.y);
        let n = (sq(q.x / rx) + sq(q.y / self.b)).sqrt();
        (n - 1.0) * rx.min(self.b)
    }

    /// The face's colour at `q` (inside it): shading, cheeks, eye sockets,
    /// the nose's shadow side and tip.
    fn face_colour(&self, q: Vec2) -> [f32; 3] {
        let (a, b) = (self.a, self.b);
        let mut f = self.skin_shade(q, self.face_rx(q.y));
        // Eye sockets.
        for side in [-1.0, 1.0] {
            let c = Vec2::new(side * size::EYE.0 * a, size::EYE.1 * b);
            let d = ((q - c) / Vec2::new(0.32 * a, 0.16 * b)).length();
            f *= 1.0 - 0.1 * (1.0 - smoothstep(0.4, 1.0, d));
        }
        // The nose: its side away from the light in shade, its tip lit.
        let along = smoothstep(-0.18 * b, 0.0, q.y) * (1.0 - smoothstep(0.3 * b, 0.38 * b, q.y));
        let s = -self.light_side * q.x;
        let shadow = smoothstep(0.02 * a, 0.1 * a, s) * (1.0 - smoothstep(0.14 * a, 0.24 * a, s));
        f *= 1.0 - 0.2 * shadow * along;
        let tip = ((q - Vec2::new(0.02 * a * self.light_side, 0.29 * b)) / (0.09 * a)).length();
        f *= 1.0 + 0.07 * (1.0 - smoothstep(0.3, 1.0, tip));
        // Under the nose and the lower lip, a little shade.
        let under = (q.y - 0.38 * b).abs() / (0.03 * b);
        f *= 1.0
            - 0.08
                * (1.0 - smoothstep(0.5, 1.5, under))
                * (1.0 - smoothstep(0.1 * a, 0.2 * a, q.x.abs()));
        let mut col = scale(self.face, f);
        // Cheeks: a little redder.
        for side in [-1.0, 1.0] {
            let c = Vec2::new(side * 0.52 * a, 0.2 * b);
            let d = ((q - c) / (0.3 * a)).length();
            col = mix(
                col,
                scale(self.flush, f),
                0.12 * (1.0 - smoothstep(0.2, 1.0, d)),
            );
        }
        col
    }

    /// The hair's colour at `q`: strands and a sheen on the crown.
    fn hair_colour(&self, q: Vec2) -> [f32; 3] {
        let strands = match self.hair_style {
            Hair::Curly => {
                let c =
                    libm::sinf(q.x * 0.9 + 2.0 * libm::sinf(q.y * 0.7)) * libm::sinf(q.y * 0.85);
                0.82 + 0.18 * c
            }
            _ => 0.85 + 0.15 * libm::sinf(q.x * 1.3 + 2.0 * libm::sinf(q.y * 0.11)),
        };
        let sheen = libm::expf(-sq((q.y + 0.85 * self.b) / (0.14 * self.b)));
        let side = 0.92 + 0.08 * self.light_side * (q.x / (self.a + 10.0)).clamp(-1.0, 1.0);
        scale(self.hair, strands * side * (1.0 + 0.3 * sheen))
    }

    /// The distance to the hair behind the head (none for a short cut).
    fn hair_back_distance(&self, q: Vec2) -> f32 {
        let (a, b) = (self.a, self.b);
        match self.hair_style {
            Hair::Long => {
                let top = ellipse(
                    q,
                    Vec2::new(0.0, -0.15 * b),
                    Vec2::new(a + 8.0, b * 0.92 + 6.0),
                );
                let fall = rounded_box(
                    q,
                    Vec2::new(0.0, 0.45 * b),
                    Vec2::new(a + 9.0, 0.55 * b + 36.0),
                    14.0,
                );
                // Below the chin it falls behind the neck, beside it.
                let neck = if q.y > 0.6 * b {
                    size::NECK_HALF_WIDTH * a + 1.0 - q.x.abs()
                } else {
                    f32::NEG_INFINITY
                };
                top.min(fall).max(neck)
            }
            Hair::Curly => ellipse(
                q,
                Vec2::new(0.0, -0.3 * b),
                Vec2::new(a + 18.0, 0.8 * b + 16.0),
            ),
            Hair::Short | Hair::Buzz => f32::INFINITY,
        }
    }

    /// The distance to the hair over the head and forehead: inside the
    /// hair's outline and above the hairline.
    fn hair_front_distance(&self, q: Vec2) -> f32 {
        let (a, b) = (self.a, self.b);
        let (outline, line) = match self.hair_style {
            Hair::Short => (
                ellipse(
                    q,
                    Vec2::new(0.0, -0.2 * b),
                    Vec2::new(a + 4.0, 0.92 * b + 4.0),
                ),
                -0.58 * b + 0.3 * b * quartic(q.x / a),
            ),
            Hair::Buzz => (
                ellipse(
                    q,
                    Vec2::new(0.0, -0.15 * b),
                    Vec2::new(a + 1.0, 0.9 * b + 1.0),
                ),
                -0.66 * b + 0.32 * b * quartic(q.x / a),
            ),
            Hair::Long => (
                ellipse(
                    q,
                    Vec2::new(0.0, -0.15 * b),
                    Vec2::new(a + 8.0, b * 0.92 + 6.0),
                ),
                -0.5 * b + 0.22 * b * cube(((q.x + 0.25 * a) / a).abs()),
            ),
            Hair::Curly => (
                ellipse(
                    q,
                    Vec2::new(0.0, -0.3 * b),
                    Vec2::new(a + 18.0, 0.8 * b + 16.0),
                ),
                -0.52 * b + 0.15 * b * sq(q.x / a) + 1.5 * libm::sinf(q.x * 0.8),
            ),
        };
        // Above the hairline, and beside the face (the temples) down to
        // the ears.
        let above = q.y - line;
        let beside = (-self.face_distance(q)).max(q.y + 0.05 * b);
        outline.max(above.min(beside))
    }

    /// The head's layers at `q` (design px about the face's centre), the
    /// lips `open` design px apart, seen at `k` px per design px.
    pub(crate) fn head<L: Layers>(&self, q: Vec2, open: f32, k: f32, s: &mut L) {
        let (a, b) = (self.a, self.b);
        let cov = |d: f32| coverage(d * k);
        if self.hair_style != Hair::Short {
            let d = self.hair_back_distance(q);
            s.layer(cov(d), || scale(self.hair_colour(q), 0.8), Label::Hair);
        }
        for side in [-1.0, 1.0] {
            let c = Vec2::new(side * 0.97 * a, -0.04 * b);
            let d = ellipse(q, c, Vec2::new(0.17 * a, 0.26 * b));
            s.layer(
                cov(d),
                || {
                    let inner = ((q - c) / Vec2::new(0.09 * a, 0.16 * b)).length();
                    let f = 0.8 - 0.15 * (1.0 - smoothstep(0.5, 1.0, inner));
                    mix(scale(self.face, f), scale(self.flush, f), 0.15)
                },
                Label::Face,
            );
        }
        if self.hair_style == Hair::Long {
            // The hair falls in front of the ears.
            let d = self.hair_back_distance(q).max(-self.face_distance(q) - 2.0);
            let ears = q.y > -0.3 * b && q.y < 0.3 * b;
            if ears {
                s.layer(cov(d), || scale(self.hair_colour(q), 0.9), Label::Hair);
            }
        }
        let fd = self.face_distance(q);
        s.layer(cov(fd), || self.face_colour(q), Label::Face);
        if fd * k < 1.0 {
            self.features(q, open, k, s);
        }
        let d = self.hair_front_distance(q);
        s.layer(cov(d), || self.hair_colour(q), Label::Hair);
    }

    /// The face's features at `q`: nostrils, eyes, eyebrows, lips.
    fn features<L: Layers>(&self, q: Vec2, open: f32, k: f32, s: &mut L) {
        let (a, b) = (self.a, self.b);
        let cov = |d: f32| coverage(d * k);
        for side in [-1.0, 1.0] {
            let c = Vec2::new(side * 0.1 * a, 0.35 * b);
            let d = ellipse(q, c, Vec2::new(0.055 * a, 0.028 * b));
            s.layer(cov(d), || scale(self.face, 0.32), Label::Face);
        }
        for side in [-1.0, 1.0] {
            self.eye(q, Vec2::new(side * size::EYE.0 * a, size::EYE.1 * b), k, s);
            self.brow(q, side, k, s);
        }
        self.lips_layers(q, open, k, s);
    }

    /// An eye about `c`: the white, the iris, the pupil, a catchlight, the
    /// upper lid's lashes.
    fn eye<L: Layers>(&self, q: Vec2, c: Vec2, k: f32, s: &mut L) {
        let (a, b) = (self.a, self.b);
        let half = Vec2::new(size::EYE_SIZE.0 * a, size::EYE_SIZE.1 * b);
        if (q - c).abs().cmpgt(half + 3.0).any() {
            return;
        }
        let cov = |d: f32| coverage(d * k);
        // An almond: the ellipse pointed at its corners.
        let local = q - c;
        let pointed = Vec2::new(
            half.x,
            half.y * (1.0 - 0.35 * sq(local.x / half.x)).max(0.2),
        );
        let white = ellipse(q, c, pointed);
        s.layer(
            cov(white),
            || {
                let lid = smoothstep(-half.y, 0.2 * half.y, local.y);
                scale(linear_hex(SCLERA), 0.55 + 0.3 * lid)
            },
            Label::Eyes,
        );
        let ir = 0.085 * a;
        let ic = c + self.gaze + Vec2::new(0.0, 0.15 * half.y);
        let iris = (q - ic).length() - ir;
        let inside = white.max(iris);
        s.layer(
            cov(inside),
            || {
                let r = (q - ic).length() / ir;
                scale(self.iris, 0.7 + 0.3 * r)
            },
            Label::Eyes,
        );
        let pupil = white.max((q - ic).length() - 0.42 * ir);
        s.layer(cov(pupil), || [0.004, 0.003, 0.003], Label::Eyes);
        let glint = (q - ic - Vec2::new(0.35 * ir, -0.35 * ir)).length() - 0.2 * ir;
        s.layer(cov(white.max(glint)), || [0.9, 0.9, 0.88], Label::Eyes);
        // The upper lid's edge and lashes: a band along the top of the eye.
        let rim = ellipse(q, c - Vec2::new(0.0, 0.2), pointed + Vec2::new(0.6, 0.9));
        let lashes = rim.max(-white - 0.05).max(local.y + 0.15 * half.y);
        s.layer(cov(lashes), || linear_hex(LASH), Label::Eyes);
    }

    /// An eyebrow on `side` (±1): an arc over the eye, thinning at its
    /// ends.
    fn brow<L: Layers>(&self, q: Vec2, side: f32, k: f32, s: &mut L) {
        let (a, b) = (self.a, self.b);
        let u = q.x * side;
        let (u0, u1) = (0.12 * a, 0.7 * a);
        if u < u0 - 2.0 || u > u1 + 2.0 {
            return;
        }
        let t = ((u - u0) / (u1 - u0)).clamp(0.0, 1.0);
        let y = size::EYE.1 * b
            - 0.2 * b
            - 0.07 * b * libm::sinf(std::f32::consts::PI * (0.2 + 0.8 * t));
        let half = 0.032 * b * (1.0 - 0.55 * t) + 0.3;
        let ends = (u0 - u).max(u - u1).max(0.0);
        let off = (q.y - y).abs() - half;
        let d = (off.max(0.0) * off.max(0.0) + ends * ends).sqrt() + off.min(0.0);
        s.layer(coverage(d * k), || scale(self.hair, 0.75), Label::Hair);
    }

    /// The lips, `open` design px apart, and the mouth between them.
    fn lips_layers<L: Layers>(&self, q: Vec2, open: f32, k: f32, s: &mut L) {
        let b = self.b;
        let w = self.lips_half_width;
        let y0 = size::LIPS_Y * b;
        let (hu, hl) = self.lip_heights;
        let x = q.x / w;
        if x.abs() > 1.2 || q.y < y0 - hu - 3.0 || q.y > y0 + hl + open + 3.0 {
            return;
        }
        let cov = |d: f32| coverage(d * k);
        let shape = (1.0 - x * x).max(0.0);
        let bow = 1.0 - 0.3 * libm::expf(-sq(x / 0.14));
        let top = y0 - 0.35 * open - hu * shape.sqrt() * bow;
        let upper_end = y0 - 0.35 * open;
        let lower_start = y0 + 0.65 * open;
        let bottom = lower_start + hl * libm::powf(shape, 0.6);
        let across = (x.abs() - 1.0) * w;
        // The mouth between the lips (a dark line when closed).
        let mouth = (upper_end - 0.35 - q.y)
            .max(q.y - lower_start - 0.35)
            .max(across + 0.5);
        s.layer(
            cov(mouth),
            || {
                let teeth = open > 1.0
                    && q.y < upper_end + 0.45 * (lower_start - upper_end)
                    && x.abs() < 0.7;
                linear_hex(if teeth { TEETH } else { MOUTH })
            },
            Label::Lips,
        );
        let gloss = if self.lipstick { 0.28 } else { 0.12 };
        let upper = (top - q.y).max(q.y - upper_end).max(across);
        s.layer(
            cov(upper),
            || {
                let t = ((q.y - top) / (upper_end - top).max(0.5)).clamp(0.0, 1.0);
                scale(self.lips, 0.72 + 0.18 * t)
            },
            Label::Lips,
        );
        let lower = (lower_start - q.y).max(q.y - bottom).max(across);
        s.layer(
            cov(lower),
            || {
                let t = ((q.y - lower_start) / (bottom - lower_start).max(0.5)).clamp(0.0, 1.0);
                let hi = libm::expf(-sq((t - 0.35) / 0.18)) * (1.0 - x * x).max(0.0);
                scale(self.lips, 0.92 - 0.2 * t + gloss * hi)
            },
            Label::Lips,
        );
    }

    /// The distance to the neck.
    fn neck_distance(&self, q: Vec2) -> f32 {
        let w = size::NECK_HALF_WIDTH * self.a;
        let top = 0.45 * self.b;
        let bottom = self.shoulder_y + 14.0;
        rounded_box(
            q,
            Vec2::new(0.0, 0.5 * (top + bottom)),
            Vec2::new(w, 0.5 * (bottom - top)),
            4.0,
        )
    }

    /// The distance to the body (shoulders, chest, upper arms).
    fn body_distance(&self, q: Vec2) -> f32 {
        let w = self.shoulder_w;
        let u = q.x.abs() / w;
        // The shoulders slope from the neck to the arms.
        let top = self.shoulder_y
            + 0.16 * w * smoothstep(0.2, 1.0, u)
            + 0.1 * w * smoothstep(0.85, 1.05, u);
        let side = w * (1.0 + 0.1 * ((q.y - self.shoulder_y) / w).max(0.0));
        let round = 0.22 * w;
        let dx = q.x.abs() - (side - round);
        let dy = (top + round) - q.y;
        if dx > 0.0 && dy > 0.0 {
            (dx * dx + dy * dy).sqrt() - round
        } else {
            (dx - round).max(dy - round)
        }
    }

    /// The distance to the skin the neckline leaves open.
    fn neckline_distance(&self, q: Vec2) -> f32 {
        let y = self.shoulder_y;
        let w = 0.52 * self.a;
        match self.neckline {
            Neckline::Crew => ellipse(q, Vec2::new(0.0, y - 4.0), Vec2::new(w, 12.0)),
            Neckline::Vee | Neckline::Collar => {
                let depth = if self.neckline == Neckline::Vee {
                    26.0
                } else {
                    20.0
                };
                // A triangle from (±w, y − 6) down to (0, y + depth).
                let t = ((q.y - (y - 6.0)) / (depth + 6.0)).clamp(0.0, 1.0);
                let half = w * (1.0 - t);
                (q.x.abs() - half)
                    .max(y - 14.0 - q.y)
                    .max(q.y - (y + depth))
            }
        }
    }

    /// The cloth's colour at `q`: its pattern, the body's roundness, the
    /// key light's side, folds.
    fn cloth_colour(&self, q: Vec2) -> [f32; 3] {
        let w = self.shoulder_w;
        let u = q.x / w;
        let base = match self.cloth.pattern {
            Pattern::Solid => self.cloth_lin,
            Pattern::Stripes(_, p) => {
                let t = libm::sinf(TAU * q.y / p);
                mix(
                    self.cloth_lin,
                    self.cloth_second,
                    smoothstep(-0.15, 0.15, t),
                )
            }
            Pattern::Check(_, p) => {
                let a = smoothstep(-0.15, 0.15, libm::sinf(TAU * q.x / p));
                let b = smoothstep(-0.15, 0.15, libm::sinf(TAU * q.y / p));
                mix(self.cloth_lin, self.cloth_second, 0.5 * (a + b))
            }
        };
        let round = 0.8 + 0.2 * (1.0 - u * u).max(0.0);
        let light = 1.0 + 0.1 * self.light_side * u.clamp(-1.0, 1.0);
        let [p0, p1] = self.folds;
        let folds = 1.0
            + 0.05 * libm::sinf(0.21 * q.x + 0.05 * q.y + p0)
            + 0.03 * libm::sinf(0.11 * q.x - 0.17 * q.y + p1);
        scale(base, round * light * folds)
    }

    /// The body's layers at `q` (design px about the face's centre at
    /// rest): the neck and the chest's skin, the clothes with their
    /// neckline and collar.
    pub(crate) fn torso<L: Layers>(&self, q: Vec2, k: f32, s: &mut L) {
        let cov = |d: f32| coverage(d * k);
        let neck = self.neck_distance(q);
        let body = self.body_distance(q);
        let skin = neck.min(body);
        s.layer(
            cov(skin),
            || {
                let w = size::NECK_HALF_WIDTH * self.a;
                let jaw = 0.6 + 0.32 * smoothstep(0.7 * self.b, 1.15 * self.b, q.y);
                let round = 1.0 - 0.25 * sq((q.x / w).clamp(-1.0, 1.0));
                scale(self.face, jaw * round)
            },
            Label::Face,
        );
        let open = self.neckline_distance(q);
        let clothes = body.max(-open);
        s.layer(cov(clothes), || self.cloth_colour(q), Label::Clothes);
        if self.neckline == Neckline::Collar {
            // Two collar wings over the shoulders beside the opening.
            let y = self.shoulder_y;
            for side in [-1.0, 1.0] {
                let c = Vec2::new(side * 0.62 * self.a, y + 2.0);
                let d = ellipse(q, c, Vec2::new(0.28 * self.a, 9.0)).max(body);
                s.layer(cov(d), || scale(self.cloth_colour(q), 1.12), Label::Clothes);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::shape::{Composite, Top};
    use super::*;

    fn person(seed: u64) -> Person {
        let setup = FacingSetup {
            talking: true,
            ..FacingSetup::default()
        };
        Person::drawn(seed, Vec2::new(320.0, 240.0), &setup, 20.0)
    }

    fn label(p: &Person, q: Vec2) -> Option<Label> {
        let mut top = Top::default();
        p.torso(q, 2.0, &mut top);
        p.head(q, 0.0, 2.0, &mut top);
        top.0
    }

    #[test]
    fn the_face_has_its_parts_where_they_belong() {
        for seed in 0..20 {
            let p = person(seed);
            let (a, b) = (p.a, p.b);
            assert_eq!(
                label(&p, Vec2::new(0.0, size::LIPS_Y * b + 2.0)),
                Some(Label::Lips),
                "{seed}"
            );
            let eye = Vec2::new(size::EYE.0 * a, size::EYE.1 * b);
            assert_eq!(label(&p, eye), Some(Label::Eyes), "{seed}");
            assert_eq!(
                label(&p, Vec2::new(0.5 * a, 0.25 * b)),
                Some(Label::Face),
                "{seed}"
            );
            assert_eq!(
                label(&p, Vec2::new(0.0, -0.95 * b)),
                Some(Label::Hair),
                "{seed}"
            );
            let chest = Vec2::new(0.7 * p.shoulder_w, p.shoulder_y + 30.0);
            assert_eq!(label(&p, chest), Some(Label::Clothes), "{seed}");
            assert_eq!(
                label(&p, Vec2::new(0.0, p.shoulder_y - 18.0)),
                Some(Label::Face),
                "{seed}"
            );
            assert_eq!(label(&p, Vec2::new(3.0 * a + 40.0, -b)), None, "{seed}");
            // Lips are redder than the face next to them.
            let (mut lips, mut face) = (Composite::default(), Composite::default());
            p.head(Vec2::new(0.0, size::LIPS_Y * b + 2.0), 0.0, 2.0, &mut lips);
            p.head(Vec2::new(0.5 * a, 0.25 * b), 0.0, 2.0, &mut face);
            let red = |c: [f32; 3]| c[0] / (c[1] + 1e-3);
            assert!(
                red(lips.c) > red(face.c),
                "{seed}: {:?} {:?}",
                lips.c,
                face.c
            );
        }
    }

    #[test]
    fn the_person_sways_breathes_and_talks_a_little() {
        let p = person(3);
        let sway: Vec<Vec2> = (0..300).map(|i| p.head_offset(i as f32 / 30.0)).collect();
        let most = sway.iter().map(|v| v.length()).fold(0.0, f32::max);
        assert!(most > 0.8 && most < 5.0, "{most}");
        let rise: Vec<f32> = (0..300).map(|i| p.body_offset(i as f32 / 30.0).y).collect();
        let span = rise.iter().fold(f32::MIN, |m, &v| m.max(v))
            - rise.iter().fold(f32::MAX, |m, &v| m.min(v));
        assert!(span > 0.5 && span < 2.5, "{span}");
        let opens = (0..600)
            .filter(|&i| p.mouth_open(i as f32 / 30.0) > 1.0)
            .count();
        assert!(opens > 60 && opens < 500, "{opens}");
        let silent = Person::drawn(3, Vec2::new(320.0, 240.0), &FacingSetup::default(), 20.0);
        assert!((0..600).all(|i| silent.mouth_open(i as f32 / 30.0) == 0.0));
        // Choosing another skin tone keeps the face, clothes and motion.
        let other = Person::drawn(
            3,
            Vec2::new(320.0, 240.0),
            &FacingSetup {
                skin_types: &[6],
                talking: true,
                ..FacingSetup::default()
            },
            20.0,
        );
        assert_eq!(
            (other.centre, other.a, other.cloth),
            (p.centre, p.a, p.cloth)
        );
        assert_eq!(other.head_offset(2.0), p.head_offset(2.0));
    }
}
