//! [`Room`]: the room behind the person, drawn from a seed: a painted wall,
//! maybe a corner, and on each side of the person a window, a door, a
//! shelf of books or a picture; and the look-alike object, a mug of a
//! tape's colour.

use super::colour::{linear_from_srgb8, linear_hex};
use super::light::Light;
use super::shape::{Layers, coverage, ellipse, mix, rounded_box, scale, smoothstep};
use crate::label::Label;
use crate::random::rng;
use glam::{Mat3, Vec2, Vec3};
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;

/// The wall paints a seed chooses from, `0xRRGGBB`: off-white, beige,
/// light grey, pale blue, pale green, warm yellow.
const WALLS: [u32; 6] = [0xE8E4DC, 0xDED2BE, 0xCDCDCD, 0xC6D4E0, 0xCCD8C4, 0xE6D6AC];

/// Book spines, `0xRRGGBB`: muted blue, green, beige, brown, grey, mustard,
/// off-white (no reds: the look-alike is the mug's job).
const BOOKS: [u32; 7] = [
    0x28325C, 0x284834, 0xC8B896, 0x6E462E, 0x78787E, 0xB4963E, 0xDCD6C8,
];

/// Doors: white paint or wood; a picture's two colours (a sky, a ground),
/// `0xRRGGBB`.
const DOORS: [u32; 2] = [0xE2E0DA, 0x845A3A];
const PICTURE_SKY: [u32; 3] = [0x6E8296, 0x96A078, 0xBEAA82];
const PICTURE_GROUND: [u32; 3] = [0xDCC8A0, 0xC8D2DC, 0x5A6450];
/// The shelf's wood, the window's frame, the picture's frame, the door's
/// handle, `0xRRGGBB`.
const SHELF: u32 = 0x705034;
const FRAME: u32 = 0xE6E6E2;
const PICTURE_FRAME: u32 = 0x3E342A;
const HANDLE: u32 = 0xA0A0A6;
/// A window's view by day (sky at the top, at the horizon, trees) and its
/// glass by night, `0xRRGGBB`.
const SKY: [u32; 3] = [0xA8C6EC, 0xE2E8F0, 0x507048];
const NIGHT_GLASS: u32 = 0x1C202C;
/// The daylight outside a window, K.
const OUTSIDE_KELVIN: f32 = 6500.0;

/// What stands on one side of the person.
#[derive(Debug, Clone, PartialEq)]
enum Feature {
    Plain,
    Window,
    Door([f32; 3]),
    /// A shelf at a height, with books `(x, width, height, colour)`.
    Shelf(f32, Vec<(f32, f32, f32, [f32; 3])>),
    Picture([f32; 3], [f32; 3]),
}

/// The room: every size in design px of the frame (240 high), colours in
/// linear light under the room's light.
#[derive(Debug, Clone)]
pub(crate) struct Room {
    frame: Vec2,
    wall: [f32; 3],
    /// A wall corner's x, and the side beyond it (−1 left, +1 right).
    corner: Option<(f32, f32)>,
    /// Where the light falls brightest on the wall.
    light_x: f32,
    /// The left and right sides: what stands there, and its box.
    sides: [(Feature, Vec2, Vec2); 2],
    /// A window behind the person: its box.
    behind: Option<(Vec2, Vec2)>,
    /// The window's glass: lit (brightness over the room's white) or dark.
    window_light: f32,
    /// Daylight outside against the room's light (cone space), as a linear
    /// sRGB matrix: what the window's view is multiplied by.
    outside: Mat3,
    /// The look-alike mug: its centre and colour (linear).
    mug: Option<(Vec2, [f32; 3])>,
}

/// The half-sizes of the mug's body, design px: about a tape's size.
const MUG: Vec2 = Vec2::new(7.0, 8.5);

fn pick<T: Clone>(r: &mut Xoshiro256PlusPlus, from: &[T]) -> T {
    from[r.random_range(0..from.len())].clone()
}

impl Room {
    /// The room of `seed` in a frame `frame` design px large, lit by
    /// `light` (of colour temperature `kelvin`) about a person whose face is
    /// centred at `face_x`. `outside` turns daylight's cone scaling into
    /// the room light's (from [`Bradford`](super::colour::Bradford)).
    pub(crate) fn drawn(
        seed: u64,
        frame: Vec2,
        light: Light,
        face_x: f32,
        outside: impl Fn(f32) -> Mat3,
    ) -> Room {
        let mut r = rng(seed, 0x524F_4F4D);
        let wall = linear_hex(pick(&mut r, &WALLS));
        let corner = r.random_bool(0.3).then(|| {
            let right = r.random_bool(0.5);
            let x = r.random_range(0.06..0.2f32) * frame.x;
            if right { (frame.x - x, 1.0) } else { (x, -1.0) }
        });
        let light_x = r.random_range(0.0..frame.x);
        let width = (0.5 * frame.x - 62.0).clamp(40.0, 150.0);
        let behind = light.backlit().then(|| {
            let half = r.random_range(85.0..110.0f32);
            let cx = face_x + r.random_range(-20.0..20.0f32);
            let top = r.random_range(8.0..24.0f32);
            let bottom = r.random_range(150.0..175.0f32);
            (Vec2::new(cx - half, top), Vec2::new(cx + half, bottom))
        });
        let window_side = if light.window_beside() {
            r.random_bool(0.5)
        } else {
            behind.is_none() && light.window() == 0.0 && r.random_bool(0.4)
        }
        .then(|| r.random_range(0..2usize));
        let mut door_used = false;
        let sides = [0usize, 1].map(|side| {
            let at = |w: f32, top: f32, bottom: f32| {
                let x0 = if side == 0 { 4.0 } else { frame.x - 4.0 - w };
                (Vec2::new(x0, top), Vec2::new(x0 + w, bottom))
            };
            if window_side == Some(side) {
                let w = width.min(r.random_range(80.0..112.0));
                let (lo, hi) = at(w, r.random_range(16.0..34.0), r.random_range(138.0..162.0));
                return (Feature::Window, lo, hi);
            }
            let choice = r.random_range(0..4u32);
            match choice {
                0 if !door_used => {
                    door_used = true;
                    let w = width.min(r.random_range(70.0..86.0));
                    let (lo, hi) = at(w, r.random_range(10.0..24.0), frame.y + 5.0);
                    (Feature::Door(linear_hex(pick(&mut r, &DOORS))), lo, hi)
                }
                1 | 0 => {
                    let w = width.min(r.random_range(90.0..140.0));
                    let y = r.random_range(58.0..96.0);
                    let (lo, hi) = at(w, y - 34.0, y + 4.0);
                    let mut books = Vec::new();
                    let mut x = lo.x + r.random_range(2.0..10.0f32);
                    while x < hi.x - 12.0 {
                        let bw = r.random_range(4.0..9.0f32);
                        if r.random_bool(0.15) {
                            x += r.random_range(8.0..20.0f32);
                            continue;
                        }
                        let h = r.random_range(18.0..30.0f32);
                        let c = linear_hex(pick(&mut r, &BOOKS));
                        books.push((x, bw, h, c));
                        x += bw + r.random_range(0.0..1.5f32);
                    }
                    (Feature::Shelf(y, books), lo, hi)
                }
                2 => {
                    let w = width.min(r.random_range(44.0..70.0));
                    let top = r.random_range(26.0..60.0);
                    let (lo, hi) = at(w, top, top + w * r.random_range(0.65..0.9f32));
                    let a = linear_hex(pick(&mut r, &PICTURE_SKY));
                    let b = linear_hex(pick(&mut r, &PICTURE_GROUND));
                    (Feature::Picture(a, b), lo, hi)
                }
                _ => (Feature::Plain, Vec2::ZERO, Vec2::ZERO),
            }
        });
        Room {
            frame,
            wall,
            corner,
            light_x,
            sides,
            behind,
            window_light: light.window(),
            outside: outside(OUTSIDE_KELVIN),
            mug: None,
        }
    }

    /// Puts the look-alike mug of `colour` (8-bit sRGB) on a shelf (or
    /// makes one, on the side where `avoid`'s points lie least), as far
    /// from `avoid` as the shelf allows; returns its box, design px.
    pub(crate) fn place_mug(&mut self, colour: [f32; 3], avoid: &[Vec2]) -> (Vec2, Vec2) {
        let dist = |c: Vec2| {
            avoid
                .iter()
                .map(|p| (*p - c).length())
                .fold(f32::INFINITY, f32::min)
        };
        let shelves: Vec<usize> = (0..2)
            .filter(|&s| matches!(self.sides[s].0, Feature::Shelf(..)))
            .collect();
        let side = if let Some(&s) = shelves.iter().max_by(|&&a, &&b| {
            let mid = |s: usize| 0.5 * (self.sides[s].1 + self.sides[s].2);
            dist(mid(a)).total_cmp(&dist(mid(b)))
        }) {
            s
        } else {
            // A small shelf on the side farther from the path.
            let far = |s: usize| if s == 0 { 30.0 } else { self.frame.x - 30.0 };
            let s = if dist(Vec2::new(far(0), 80.0)) >= dist(Vec2::new(far(1), 80.0)) {
                0
            } else {
                1
            };
            let x0 = if s == 0 { 6.0 } else { self.frame.x - 66.0 };
            self.sides[s] = (
                Feature::Shelf(84.0, Vec::new()),
                Vec2::new(x0, 50.0),
                Vec2::new(x0 + 60.0, 88.0),
            );
            s
        };
        let (lo, hi) = (self.sides[side].1, self.sides[side].2);
        let Feature::Shelf(y, books) = &mut self.sides[side].0 else {
            unreachable!("the side holds a shelf")
        };
        let y = *y - MUG.y;
        let mut best = (f32::MIN, Vec2::new(lo.x + 12.0, y));
        let mut x = lo.x + MUG.x + 4.0;
        while x < hi.x - MUG.x - 8.0 {
            let c = Vec2::new(x, y);
            if dist(c) > best.0 {
                best = (dist(c), c);
            }
            x += 2.0;
        }
        let c = best.1;
        books.retain(|&(bx, bw, _, _)| bx + bw < c.x - MUG.x - 2.0 || bx > c.x + MUG.x + 7.0);
        self.mug = Some((c, linear_from_srgb8(colour)));
        (c - MUG, c + MUG + Vec2::new(6.0, 0.0))
    }

    /// The wall's colour at `p`: its paint under the light's fall-off, a
    /// little texture, the far side of a corner darker.
    fn wall_colour(&self, p: Vec2) -> [f32; 3] {
        let fall = 0.86 + 0.14 * (1.0 - ((p.x - self.light_x) / self.frame.x).abs())
            - 0.06 * p.y / self.frame.y;
        let tex = 1.0
            + 0.012 * libm::sinf(p.x * 0.13 + 1.7 * libm::sinf(p.y * 0.05))
            + 0.008 * libm::sinf(p.y * 0.21 - p.x * 0.04);
        let corner = match self.corner {
            Some((x, side)) if (p.x - x) * side > 0.0 => 0.8,
            _ => 1.0,
        };
        scale(self.wall, fall * tex * corner)
    }

    /// A window's layers in the box `(lo, hi)`: the frame, the view or the
    /// night's glass, the bars.
    fn window<L: Layers>(&self, p: Vec2, (lo, hi): (Vec2, Vec2), k: f32, s: &mut L) {
        let cov = |d: f32| coverage(d * k);
        let c = 0.5 * (lo + hi);
        let h = 0.5 * (hi - lo);
        let outer = rounded_box(p, c, h, 1.0);
        s.layer(cov(outer), || linear_hex(FRAME), Label::Window);
        let glass = rounded_box(p, c, h - Vec2::splat(4.0), 0.0);
        let bars = (p.x - c.x)
            .abs()
            .min((p.y - (lo.y + 0.45 * (hi.y - lo.y))).abs())
            - 1.5;
        let pane = glass.max(-bars);
        s.layer(
            cov(pane),
            || {
                if self.window_light <= 0.0 {
                    let t = (p.y - lo.y) / (hi.y - lo.y);
                    return scale(linear_hex(NIGHT_GLASS), 0.9 + 0.2 * t);
                }
                let t = ((p.y - lo.y) / (hi.y - lo.y)).clamp(0.0, 1.0);
                let sky = mix(
                    linear_hex(SKY[0]),
                    linear_hex(SKY[1]),
                    smoothstep(0.0, 0.7, t),
                );
                let trees =
                    0.72 + 0.06 * libm::sinf(p.x * 0.19) + 0.04 * libm::sinf(p.x * 0.47 + 1.0);
                let view = mix(
                    sky,
                    linear_hex(SKY[2]),
                    smoothstep(trees - 0.02, trees + 0.02, t),
                );
                let lit = (self.outside * Vec3::from_array(view)).to_array();
                scale(lit, self.window_light)
            },
            Label::Window,
        );
    }

    /// The room's layers at `p` (design px in the frame), seen at `k` px
    /// per design px.
    pub(crate) fn layers<L: Layers>(&self, p: Vec2, k: f32, s: &mut L) {
        let cov = |d: f32| coverage(d * k);
        s.layer(1.0, || self.wall_colour(p), Label::Room);
        if let Some((x, _)) = self.corner {
            let d = (p.x - x).abs() - 0.6;
            s.layer(cov(d), || scale(self.wall_colour(p), 0.7), Label::Room);
        }
        if let Some(w) = self.behind {
            self.window(p, w, k, s);
        }
        for (feature, lo, hi) in &self.sides {
            let (lo, hi) = (*lo, *hi);
            if p.x < lo.x - 8.0 || p.x > hi.x + 8.0 || p.y < lo.y - 8.0 || p.y > hi.y + 8.0 {
                continue;
            }
            let c = 0.5 * (lo + hi);
            let h = 0.5 * (hi - lo);
            match feature {
                Feature::Plain => {}
                Feature::Window => self.window(p, (lo, hi), k, s),
                Feature::Door(paint) => {
                    let casing = rounded_box(p, c, h + Vec2::new(3.0, 0.0), 0.0);
                    s.layer(cov(casing), || scale(linear_hex(FRAME), 0.92), Label::Room);
                    let leaf = rounded_box(p, c, h - Vec2::new(1.0, 0.0), 0.0);
                    s.layer(
                        cov(leaf),
                        || {
                            let panel = |cy: f32, hy: f32| {
                                rounded_box(p, Vec2::new(c.x, cy), Vec2::new(h.x - 9.0, hy), 1.0)
                            };
                            let top = panel(lo.y + 0.25 * (hi.y - lo.y), 0.17 * (hi.y - lo.y));
                            let low = panel(lo.y + 0.68 * (hi.y - lo.y), 0.2 * (hi.y - lo.y));
                            let edge = top.abs().min(low.abs());
                            let grain = if paint[0] < 0.5 {
                                1.0 + 0.05 * libm::sinf(p.x * 1.7 + 3.0 * libm::sinf(p.y * 0.03))
                            } else {
                                1.0
                            };
                            scale(
                                *paint,
                                grain * (1.0 - 0.15 * (1.0 - smoothstep(0.3, 1.2, edge))),
                            )
                        },
                        Label::Room,
                    );
                    let hx = if c.x < 0.5 * self.frame.x {
                        hi.x - 8.0
                    } else {
                        lo.x + 8.0
                    };
                    let handle = (p - Vec2::new(hx, lo.y + 0.52 * (hi.y - lo.y))).length() - 2.6;
                    s.layer(cov(handle), || linear_hex(HANDLE), Label::Room);
                }
                Feature::Shelf(y, books) => {
                    for &(bx, bw, bh, colour) in books {
                        let d = rounded_box(
                            p,
                            Vec2::new(bx + 0.5 * bw, y - 0.5 * bh),
                            Vec2::new(0.5 * bw, 0.5 * bh),
                            0.6,
                        );
                        s.layer(
                            cov(d),
                            || {
                                let u = (p.x - bx) / bw;
                                let band = if ((p.y - (y - 0.8 * bh)).abs()) < 1.0 {
                                    1.25
                                } else {
                                    1.0
                                };
                                scale(
                                    colour,
                                    (0.8 + 0.25 * libm::sinf(std::f32::consts::PI * u)) * band,
                                )
                            },
                            Label::Room,
                        );
                    }
                    let plank = rounded_box(p, Vec2::new(c.x, y + 2.0), Vec2::new(h.x, 2.0), 0.5);
                    s.layer(cov(plank), || linear_hex(SHELF), Label::Room);
                    let under =
                        rounded_box(p, Vec2::new(c.x, y + 6.0), Vec2::new(h.x - 1.0, 2.0), 2.0);
                    s.layer(
                        0.35 * cov(under),
                        || scale(self.wall_colour(p), 0.6),
                        Label::Room,
                    );
                }
                Feature::Picture(a, b) => {
                    let frame = rounded_box(p, c, h, 0.0);
                    s.layer(cov(frame), || linear_hex(PICTURE_FRAME), Label::Room);
                    let inner = rounded_box(p, c, h - Vec2::splat(3.0), 0.0);
                    s.layer(
                        cov(inner),
                        || {
                            let t = ((p.y - lo.y) / (hi.y - lo.y)).clamp(0.0, 1.0);
                            let sun = ellipse(
                                p,
                                c + Vec2::new(0.3 * h.x, -0.3 * h.y),
                                Vec2::splat(0.2 * h.y),
                            );
                            let base = mix(*a, *b, t);
                            if sun < 0.0 { mix(base, *b, 0.6) } else { base }
                        },
                        Label::Room,
                    );
                }
            }
        }
        if let Some((c, colour)) = self.mug {
            let body = rounded_box(p, c, MUG, 2.0);
            let ring = ((p - c - Vec2::new(MUG.x + 1.0, -0.5)).length() - 4.0).abs() - 1.6;
            let handle = ring.max(c.x + MUG.x - 1.0 - p.x);
            let d = body.min(handle);
            s.layer(
                cov(d),
                || {
                    let u = ((p.x - c.x) / MUG.x).clamp(-1.0, 1.0);
                    let f = 0.62 + 0.38 * (1.0 - u * u).sqrt();
                    let rim = if p.y < c.y - MUG.y + 1.5 { 0.75 } else { 1.0 };
                    scale(colour, f * rim)
                },
                Label::Lookalike,
            );
        }
    }

    /// Whether the room has a window.
    #[cfg(test)]
    fn has_window(&self) -> bool {
        self.behind.is_some() || self.sides.iter().any(|s| s.0 == Feature::Window)
    }
}

#[cfg(test)]
mod tests {
    use super::super::shape::Top;
    use super::*;

    fn label(room: &Room, p: Vec2) -> Label {
        let mut top = Top::default();
        room.layers(p, 2.0, &mut top);
        top.0.unwrap()
    }

    #[test]
    fn rooms_have_walls_windows_and_a_mug_where_asked() {
        let frame = Vec2::new(320.0, 240.0);
        let mut windows = 0;
        for seed in 0..30 {
            let mut room = Room::drawn(seed, frame, Light::Daylight, 160.0, |_| Mat3::IDENTITY);
            windows += room.has_window() as usize;
            let avoid = [Vec2::new(160.0, 150.0)];
            let (lo, hi) = room.place_mug([190.0, 30.0, 36.0], &avoid);
            let c = 0.5 * (lo + hi) - Vec2::new(3.0, 0.0);
            assert_eq!(label(&room, c), Label::Lookalike, "{seed}");
            assert!(hi.x - lo.x < 30.0 && hi.y - lo.y < 20.0);
        }
        assert!((5..=25).contains(&windows), "{windows}");
        let back = Room::drawn(1, frame, Light::Backlit, 160.0, |_| Mat3::IDENTITY);
        assert_eq!(label(&back, Vec2::new(160.0, 60.0)), Label::Window);
    }
}
