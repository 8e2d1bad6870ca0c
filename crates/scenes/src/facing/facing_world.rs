//! [`FacingWorld`]: what a facing scene precomputes (the room as linear
//! light, the body and the head as sprites, the hand's paint, the camera
//! over the clip) and how it renders and labels a frame from them.

use super::camera::{Camera, GRID};
use super::colour::{Bradford, linear_from_srgb8};
use super::facing_setup::FacingSetup;
use super::palette::Palette;
use super::person::Person;
use super::room::Room;
use super::shape::{Composite, Top};
use super::sprite::Sprite;
use crate::degrade::{SensorNoise, gains};
use crate::label::Label;
use crate::random::rng;
use crate::render::{Body, HandPaint, HandPart, PoseGeom, TAPE, draw_poses};
use crate::scene_config::SceneConfig;
use finger_mouse::frame::Rect;
use glam::{Vec2, Vec3};
use rand::RngExt;
use std::sync::{Mutex, PoisonError};

/// The hand on the facing stage: the finger points up at the tip from a
/// fist held in front of the body, the forearm coming up from below the
/// view.
///
/// | constant | value | why |
/// |---|---:|---|
/// | `SIDE` | 10–35 design px | the hand's anchor beside the lagging tip, towards the hand in use: the finger leans 4–13° to the body's middle |
/// | `DROP` | 150 design px | the anchor below the tip: the forearm comes up from below the view |
/// | `HALF_WIDTH` | 34 design px | a fist of 8–9 cm beside a 1.6–2 cm finger (68 wide, as long) |
/// | `CUFF` | 12 design px | a sleeve's cuff beyond the fist's end |
/// | `SHARE` | 0.5 | the seeds whose palm faces the camera; the seeds in long sleeves |
/// | `SPEC` | 0.25 | the tape's specular stripe, linear light (the desk's +105 levels on the tape's red come to about this much light) |
/// | `SHADE` | 0.95 | the hand's shade against the finger's |
mod hand {
    pub(super) const SIDE: (f32, f32) = (10.0, 35.0);
    pub(super) const DROP: f32 = 150.0;
    pub(super) const HALF_WIDTH: f32 = 34.0;
    pub(super) const CUFF: f32 = 12.0;
}

/// The hand's paint (see [`hand`]).
mod paint {
    pub(super) const SHARE: f64 = 0.5;
    pub(super) const SPEC: f32 = 0.25;
    pub(super) const SHADE: f32 = 0.95;
}

/// The mug's red, 8-bit sRGB, per side ([`Palette`]): a red of the tune
/// side's clothes, and the report side's scarlet.
const MUG_RED: [[f32; 3]; 2] = [[176.0, 34.0, 44.0], [196.0, 28.0, 34.0]];

/// The stream of the hand's choices.
const HAND_STREAM: u64 = 0x4841_4E44;

/// The body of a facing scene for `seed` from the desk's `body` of the
/// same tape (scale `k`): the hand anchored below the tip.
pub(crate) fn facing_body(seed: u64, body: Body, k: f32) -> Body {
    let mut r = rng(seed, HAND_STREAM);
    let side = if r.random_bool(0.5) { 1.0 } else { -1.0 };
    let x = side * r.random_range(hand::SIDE.0..=hand::SIDE.1);
    body.with_hand(Vec2::new(x * k, hand::DROP * k), hand::HALF_WIDTH * k)
}

/// A facing scene's precomputed world.
#[derive(Debug)]
pub(crate) struct FacingWorld {
    /// Px per design px.
    k: f32,
    w: usize,
    h: usize,
    fps: f32,
    person: Person,
    room: Room,
    /// The room, linear light per pixel.
    room_canvas: Vec<[f32; 3]>,
    torso: Sprite,
    head: Sprite,
    paint: HandPaint,
    camera: Camera,
    mug: Option<Rect>,
    /// The frame being drawn.
    scratch: Mutex<Vec<[f32; 3]>>,
}

impl FacingWorld {
    /// The world of the scene seeded `seed` with `config` (whose stage is
    /// `setup`), `body` ([`facing_body`]) and `n` frames whose mid-exposure
    /// poses `pose_of` gives; with the look-alike mug of colour `mug` (8-bit
    /// sRGB, or the palette's red if `config.distractor`), placed away from
    /// the points `avoid` (px).
    pub(crate) fn new(
        setup: &FacingSetup,
        config: &SceneConfig,
        seed: u64,
        body: &Body,
        n: usize,
        pose_of: impl Fn(usize) -> PoseGeom,
        (mug, avoid): (Option<[f32; 3]>, &[Vec2]),
    ) -> FacingWorld {
        let k = config.tape_size / 16.0;
        let (w, h) = (config.width as usize, config.height as usize);
        let frame = Vec2::new(w as f32, h as f32) / k;
        let fps = config.fps;
        let person = Person::drawn(seed, frame, setup, n as f32 / fps + 1.0);
        let bradford = Bradford::new();
        let mut hr = rng(seed, HAND_STREAM + 1);
        let kelvin = setup.light.kelvin(&mut hr);
        let room_light = bradford.light(kelvin);
        let outside = |t: f32| bradford.matrix(bradford.light(t) / room_light);
        let mut room = Room::drawn(seed, frame, setup.light, person.centre.x, outside);
        let palette = setup.palette.unwrap_or(Palette::of_seed(seed));
        let mug_colour = mug.or(config
            .distractor
            .then(|| MUG_RED[(palette == Palette::Report) as usize]));
        let mug = mug_colour.map(|c| {
            let avoid: Vec<Vec2> = avoid.iter().map(|p| *p / k).collect();
            let (lo, hi) = room.place_mug(c, &avoid);
            let (lo, hi) = (lo * k, hi * k);
            Rect::new(
                lo.x.floor() as i32,
                lo.y.floor() as i32,
                (hi.x - lo.x).ceil() as u32 + 1,
                (hi.y - lo.y).ceil() as u32 + 1,
            )
        });
        let mut room_canvas = vec![[0.0f32; 3]; w * h];
        for y in 0..h {
            for x in 0..w {
                let mut c = Composite::default();
                room.layers(Vec2::new(x as f32, y as f32) / k, k, &mut c);
                room_canvas[y * w + x] = c.c;
            }
        }
        let centre = person.centre * k;
        let sprite_of = |(lo, hi): (Vec2, Vec2), head: bool| {
            let (lo, hi) = (centre + lo * k, centre + hi * k);
            let xs = (lo.x.floor() as i32 - 2, hi.x.ceil() as i32 + 2);
            let ys = (lo.y.floor() as i32 - 2, hi.y.ceil() as i32 + 2);
            Sprite::render(xs, ys, |x, y| {
                let q = (Vec2::new(x, y) - centre) / k;
                let mut c = Composite::default();
                if head {
                    person.head(q, 0.0, k, &mut c);
                } else {
                    person.torso(q, k, &mut c);
                }
                c
            })
        };
        let bottom = frame.y - person.centre.y + 4.0;
        let torso = sprite_of(person.body_box(bottom), false);
        let head = sprite_of(person.head_box(), true);
        let paint = hand_paint(seed, &person, body, k);
        // The camera meters the frame at rest with the hand over it.
        let mut rest = room_canvas.clone();
        torso.composite(&mut rest, w, h, (0.0, 0.0));
        head.composite(&mut rest, w, h, (0.0, 0.0));
        let cells: Vec<(Vec2, [f32; 3])> = (0..GRID.1)
            .flat_map(|j| (0..GRID.0).map(move |i| (i, j)))
            .map(|(i, j)| {
                let p = Vec2::new(
                    (i as f32 + 0.5) * w as f32 / GRID.0 as f32,
                    (j as f32 + 0.5) * h as f32 / GRID.1 as f32,
                );
                let idx = (p.y as usize).min(h - 1) * w + (p.x as usize).min(w - 1);
                (p, rest[idx])
            })
            .collect();
        let metered = |i: usize, out: &mut [Vec3]| {
            let pose = pose_of(i);
            for (o, &(p, c)) in out.iter_mut().zip(&cells) {
                let c = match pose.part_at(p, body, &paint) {
                    None => c,
                    Some(HandPart::Tape | HandPart::ThumbTape) => paint.tape,
                    Some(HandPart::Skin) => paint.hand,
                    Some(HandPart::Sleeve) => paint.sleeve.map_or(paint.arm, |s| s.1),
                };
                *o = bradford.cones(c);
            }
        };
        let light: Vec<Vec3> = (0..n)
            .map(|i| {
                let g = gains(config, i, n);
                room_light * setup.light.level() * Vec3::new(g[0], g[1], g[2])
            })
            .collect();
        let camera = Camera::new(
            bradford,
            light,
            metered,
            fps,
            setup.camera_opens,
            (setup.read_noise, setup.shot_noise),
        );
        FacingWorld {
            k,
            w,
            h,
            fps,
            person,
            room,
            room_canvas,
            torso,
            head,
            paint,
            camera,
            mug,
            scratch: Mutex::new(vec![[0.0f32; 3]; w * h]),
        }
    }

    /// The look-alike mug's box, px.
    pub(crate) fn mug_box(&self) -> Option<Rect> {
        self.mug
    }

    /// The person.
    #[cfg(test)]
    pub(crate) fn person(&self) -> &Person {
        &self.person
    }

    /// The hand's paint.
    pub(crate) fn paint(&self) -> &HandPaint {
        &self.paint
    }

    /// The camera over the clip.
    #[cfg(test)]
    pub(crate) fn camera(&self) -> &Camera {
        &self.camera
    }

    /// Renders frame `i` with the hand's `poses` (one exposure) into
    /// `rgba`, before any codec: the room, the body and the head where
    /// they have swayed to, the lips, the hand, the camera.
    pub(crate) fn render(
        &self,
        i: usize,
        poses: &[PoseGeom],
        body: &Body,
        noise: &SensorNoise,
        rgba: &mut [u8],
    ) {
        let mut canvas = self.scratch.lock().unwrap_or_else(PoisonError::into_inner);
        canvas.copy_from_slice(&self.room_canvas);
        let (w, h, k) = (self.w, self.h, self.k);
        let t = i as f32 / self.fps;
        let bo = self.person.body_offset(t) * k;
        self.torso.composite(&mut canvas, w, h, (bo.x, bo.y));
        let ho = self.person.head_offset(t) * k;
        self.head.composite(&mut canvas, w, h, (ho.x, ho.y));
        let open = self.person.mouth_open(t);
        if open > 0.0 {
            self.redraw_mouth(&mut canvas, ho, open);
        }
        draw_poses(poses, body, &self.paint, &mut canvas[..], w, h);
        self.camera.expose(i, &canvas, noise, rgba);
    }

    /// Draws the mouth again, the lips `open` design px apart, the head
    /// moved by `offset` px.
    fn redraw_mouth(&self, canvas: &mut [[f32; 3]], offset: Vec2, open: f32) {
        let (w, h, k) = (self.w, self.h, self.k);
        let centre = self.person.centre * k + offset;
        let (lo, hi) = self.person.mouth_box();
        let (lo, hi) = (centre + lo * k, centre + hi * k);
        let (x0, x1) = (
            lo.x.floor().max(0.0) as usize,
            (hi.x.ceil().max(0.0) as usize).min(w),
        );
        let (y0, y1) = (
            lo.y.floor().max(0.0) as usize,
            (hi.y.ceil().max(0.0) as usize).min(h),
        );
        for y in y0..y1 {
            for x in x0..x1 {
                let q = (Vec2::new(x as f32, y as f32) - centre) / k;
                let mut c = Composite::default();
                self.person.head(q, open, k, &mut c);
                let px = &mut canvas[y * w + x];
                for (v, add) in px.iter_mut().zip(c.c) {
                    *v = *v * (1.0 - c.a) + add;
                }
            }
        }
    }

    /// What frame `i` shows at the pixel `p` when the hand's pose there
    /// shows nothing: the person where they have swayed to, or the room.
    pub(crate) fn label_behind(&self, i: usize, p: Vec2) -> Label {
        let k = self.k;
        let t = i as f32 / self.fps;
        let base = p / k - self.person.centre;
        let mut top = Top::default();
        self.person
            .torso(base - self.person.body_offset(t), k, &mut top);
        let open = self.person.mouth_open(t);
        self.person
            .head(base - self.person.head_offset(t), open, k, &mut top);
        if let Some(label) = top.0 {
            return label;
        }
        let mut top = Top::default();
        self.room.layers(p / k, k, &mut top);
        top.0.unwrap_or(Label::Room)
    }

    /// Whether the person ever talks.
    #[cfg(test)]
    pub(crate) fn talks(&self) -> bool {
        self.person.talks()
    }

    /// The lips' centre in frame `i`, px.
    pub(crate) fn lips_at(&self, i: usize) -> Vec2 {
        let t = i as f32 / self.fps;
        (self.person.lips_centre() + self.person.head_offset(t)) * self.k
    }
}

/// The hand's paint for `seed`: the palm or the back of the hand towards
/// the camera, a bare forearm or a sleeve of the person's clothes, the
/// tape's red, no shadow; linear light.
fn hand_paint(seed: u64, person: &Person, body: &Body, k: f32) -> HandPaint {
    let mut r = rng(seed, HAND_STREAM + 2);
    let palm = r.random_bool(paint::SHARE);
    let sleeve = r.random_bool(paint::SHARE);
    let (skin, arm) = if palm {
        (person.palm, mix3(person.palm, person.back, 0.5))
    } else {
        (person.back, person.back)
    };
    let along = body.hand_ellipse(Default::default()).1;
    let cloth = linear_from_srgb8(person.cloth.colour);
    HandPaint {
        finger: skin,
        hand: skin,
        arm,
        hand_k: paint::SHADE,
        tape: linear_from_srgb8(TAPE),
        spec: paint::SPEC,
        shadow: 0.0,
        sleeve: sleeve.then_some((along + hand::CUFF * k, cloth)),
    }
}

fn mix3(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [0, 1, 2].map(|c| a[c] + (b[c] - a[c]) * t)
}
