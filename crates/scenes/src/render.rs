//! The moving parts of a frame: the geometry of finger, hand and forearm at
//! one instant, their shading, and drawing the poses of one exposure over
//! the desk.

use super::path::Path;
use finger_mouse::num::clamp;
use glam::Vec2;
use std::f32::consts::PI;

/// The finger's and hand's skin.
const SKIN: [f32; 3] = [214.0, 158.0, 126.0];
/// The red tape on the fingertip.
pub(super) const TAPE: [f32; 3] = [200.0, 28.0, 34.0];

/// The colours a pose is painted in, in the units of the canvas it is
/// drawn on: 8-bit sRGB levels on the desk, linear light on the facing
/// stage.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct HandPaint {
    /// The finger's (and thumb's) skin.
    pub(super) finger: [f32; 3],
    /// The hand's skin, before [`HandPaint::hand_k`].
    pub(super) hand: [f32; 3],
    /// The forearm: its skin, before [`HandPaint::hand_k`].
    pub(super) arm: [f32; 3],
    /// The hand's and forearm's shade against the finger's.
    pub(super) hand_k: f32,
    /// The index's tape.
    pub(super) tape: [f32; 3],
    /// The peak of the tape's specular stripe.
    pub(super) spec: f32,
    /// How much the soft shadow darkens what it falls on (0: no shadow).
    pub(super) shadow: f32,
    /// A sleeve over the forearm, from this far along it from the hand's
    /// centre (px), of this colour; `None`: a bare forearm.
    pub(super) sleeve: Option<(f32, [f32; 3])>,
}

impl HandPaint {
    /// The desk's hand: one skin, the red tape, a shadow on the desk.
    pub(super) const DESK: HandPaint = HandPaint {
        finger: SKIN,
        hand: SKIN,
        arm: SKIN,
        hand_k: 0.97,
        tape: TAPE,
        spec: 105.0,
        shadow: 0.32,
        sleeve: None,
    };
}

/// A frame being drawn: a colour per pixel, read and written by index
/// (`y · width + x`).
pub(super) trait Canvas {
    /// The colour of pixel `i`.
    fn get(&self, i: usize) -> [f32; 3];
    /// Sets the colour of pixel `i`.
    fn set(&mut self, i: usize, c: [f32; 3]);
}

/// A tightly packed RGBA8 frame: levels read as they are, written rounded
/// ([`to_u8`]); alpha untouched.
impl Canvas for [u8] {
    #[inline]
    fn get(&self, i: usize) -> [f32; 3] {
        let px = &self[i * 4..i * 4 + 3];
        [px[0] as f32, px[1] as f32, px[2] as f32]
    }

    #[inline]
    fn set(&mut self, i: usize, c: [f32; 3]) {
        let px = &mut self[i * 4..i * 4 + 3];
        for k in 0..3 {
            px[k] = to_u8(c[k]);
        }
    }
}

/// A frame of linear light, one RGB triple per pixel.
impl Canvas for [[f32; 3]] {
    #[inline]
    fn get(&self, i: usize) -> [f32; 3] {
        self[i]
    }

    #[inline]
    fn set(&mut self, i: usize, c: [f32; 3]) {
        self[i] = c;
    }
}
/// How far the centroid of the tape's area lies behind the centre of the
/// finger's rounded cap, along the finger, in finger radii `r`. The tape is
/// the cap's half disc (area `πr²/2`, centroid `4r/3π` ahead of the cap
/// centre) and the `2r × r` band behind it (area `2r²`, centroid `r/2`
/// behind), so the centroid is `(r³ − 2r³/3) / (r²(π/2 + 2)) = r / (3π/2 + 6)`
/// ≈ 0.0933 r behind the cap centre.
pub(super) const TAPE_CENTROID_BEHIND: f32 = 1.0 / (1.5 * PI + 6.0);
/// Most sub-frame poses averaged for motion blur.
pub(super) const MAX_SUBSTEPS: usize = 12;

/// Rounds to the nearest level, saturating at 0 and 255 (NaN → 0). Cheaper
/// than `f32::round`, which is a library call on baseline x86-64 and wasm.
#[inline]
pub(super) fn to_u8(v: f32) -> u8 {
    (v + 0.5) as u8
}

/// Moves `col` towards `target` by the coverage `cov` (0 to 1).
#[inline]
pub(super) fn blend(col: &mut [f32; 3], target: [f32; 3], cov: f32) {
    for (c, t) in col.iter_mut().zip(target) {
        *c += (t - *c) * cov;
    }
}

/// Finger, hand and forearm of one instant, in pixels.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct Pose {
    /// Tape centre (= centre of the finger's rounded cap).
    pub(super) a: Vec2,
    /// Unit vector from the tip towards the hand.
    pub(super) d: Vec2,
}

impl Pose {
    /// The pose at time `t` with the tip on `path` and the finger pointing
    /// at `anchor`, the lagging hand (straight down if they coincide).
    pub(super) fn towards(path: &Path, t: f32, anchor: Vec2) -> Pose {
        let a = path.at(t);
        let towards = anchor - a;
        let len = towards.length();
        let d = if len > 1e-3 {
            towards / len
        } else {
            Vec2::new(0.0, 1.0)
        };
        Pose { a, d }
    }

    /// The centroid of the tape's area, for a finger of radius `r`: the
    /// scene's truth.
    pub(super) fn tape_centroid(&self, r: f32) -> Vec2 {
        self.a + self.d * (TAPE_CENTROID_BEHIND * r)
    }

    /// The unit normal of the finger's axis.
    pub(super) fn normal(&self) -> Vec2 {
        Vec2::new(-self.d.y, self.d.x)
    }

    /// The distance from `q` to this pose's tape, for a finger of radius
    /// `r` (0 on or inside it). The tape is what [`finger_colour`] tapes:
    /// the cap's half disc of radius `r` on the tip's side of `a` and the
    /// `2r × r` band behind it, a convex shape.
    pub(super) fn tape_distance(&self, q: Vec2, r: f32) -> f32 {
        let v = q - self.a;
        let (s, t) = (v.dot(self.d), v.dot(self.normal()).abs());
        // The half disc: its round side, or its flat side (the band's end).
        let disc = if s <= 0.0 {
            (v.length() - r).max(0.0)
        } else {
            Vec2::new(s, (t - r).max(0.0)).length()
        };
        let band = Vec2::new((-s).max(s - r).max(0.0), (t - r).max(0.0)).length();
        disc.min(band)
    }

    /// A point of this pose's tape's outline, `u` from 0 to 1 once round it
    /// (the cap's arc, then the band's three sides), for a radius `r`.
    fn tape_outline(&self, u: f32, r: f32) -> Vec2 {
        // In (along, across) from `a`: the arc is πr long, the band's sides
        // r, 2r and r.
        let arc = PI * r;
        let mut l = u * (arc + 4.0 * r);
        let (s, t) = if l < arc {
            let angle = 0.5 * PI + l / r;
            (r * libm::cosf(angle), r * libm::sinf(angle))
        } else {
            l -= arc;
            if l < r {
                (l, -r)
            } else if l < 3.0 * r {
                (r, l - 2.0 * r)
            } else {
                (4.0 * r - l, r)
            }
        };
        self.a + self.d * s + self.normal() * t
    }
}

/// The gap between the tapes of poses `a` and `b` (finger radius `r`): the
/// shortest distance between them, px, 0 where they touch or overlap; to a
/// hundredth of `r` (their outlines sampled at 256 points).
pub(super) fn tape_gap(a: Pose, b: Pose, r: f32) -> f32 {
    const SAMPLES: usize = 256;
    let one_way = |from: Pose, to: Pose| {
        (0..SAMPLES)
            .map(|i| to.tape_distance(from.tape_outline(i as f32 / SAMPLES as f32, r), r))
            .fold(f32::INFINITY, f32::min)
    };
    one_way(a, b).min(one_way(b, a))
}

/// Sizes derived from the tape size.
#[derive(Debug, Clone, Copy)]
pub(super) struct Body {
    /// Finger radius, half the tape size.
    pub(super) r: f32,
    finger_len: f32,
    hand_offset: f32,
    hand_along: f32,
    hand_across: f32,
    arm_r: f32,
    arm_len: f32,
    shadow: Vec2,
    shadow_soft: f32,
    /// Where the hand anchor sits relative to the lagging tip.
    pub(super) hand_lag_offset: Vec2,
}

impl Body {
    /// The body for tape of side `tape` in a `width`×`height` frame (the
    /// forearm leaves the view).
    pub(super) fn new(tape: f32, width: u32, height: u32) -> Body {
        let k = tape / 16.0;
        Body {
            r: tape * 0.5,
            finger_len: 50.0 * k,
            hand_offset: 28.0 * k,
            hand_along: 34.0 * k,
            hand_across: 30.0 * k,
            arm_r: 25.0 * k,
            arm_len: 2.0 * (width + height) as f32,
            shadow: Vec2::new(4.0 * k, 5.0 * k),
            shadow_soft: 3.0 * k,
            hand_lag_offset: Vec2::new(30.0 * k, 150.0 * k),
        }
    }

    /// The same body with the hand anchored at `offset` from the lagging tip
    /// and a hand `across` px wide on each side of its axis.
    pub(super) fn with_hand(self, offset: Vec2, across: f32) -> Body {
        Body {
            hand_lag_offset: offset,
            hand_across: across,
            ..self
        }
    }

    /// The hand's centre of pose `p`, and the half-lengths of its ellipse
    /// along and across the finger's axis.
    pub(super) fn hand_ellipse(&self, p: Pose) -> (Vec2, f32, f32) {
        let c = p.a + p.d * (self.finger_len + self.hand_offset);
        (c, self.hand_along, self.hand_across)
    }

    /// Where the thumb joins the hand of pose `p`, on the side `side`
    /// (+1: along the pose's normal, −1: against it): on the hand's outline,
    /// a quarter of its length short of its centre.
    pub(super) fn thumb_base(&self, p: Pose, side: f32) -> Vec2 {
        let along = self.finger_len + self.hand_offset - 0.25 * self.hand_along;
        p.a + p.d * along + p.normal() * (side * 0.85 * self.hand_across)
    }

    /// Whether the finger of pose `p` covers the point `q`.
    pub(super) fn finger_covers(&self, p: Pose, q: Vec2) -> bool {
        capsule(p.a, p.d, p.normal(), self.finger_len, self.r, q).0 < 0.0
    }
}

/// The signed distance from `q` to the capsule of radius `r` whose axis
/// runs `len` px from `a` along the unit `d` (normal `n`), and `q`'s
/// coordinates along and across the axis.
#[inline]
fn capsule(a: Vec2, d: Vec2, n: Vec2, len: f32, r: f32, q: Vec2) -> (f32, f32, f32) {
    let v = q - a;
    let s = v.dot(d);
    let t = v.dot(n);
    let sc = clamp(s, 0.0, len);
    (((s - sc) * (s - sc) + t * t).sqrt() - r, s, t)
}

/// A second digit, the thumb: a capsule as wide as the finger from its
/// tip's cap to where it joins the hand, its last `tape_size` pixels taped
/// in `tape`, drawn over the hand and under or over the finger.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct ThumbGeom {
    /// Centre of the thumb tip's rounded cap.
    a: Vec2,
    /// Unit vector from the tip towards the hand.
    d: Vec2,
    n: Vec2,
    /// Length of the capsule's axis.
    len: f32,
    tape: [f32; 3],
    /// Drawn over the finger (true) or under it.
    on_top: bool,
}

impl ThumbGeom {
    /// The thumb from its cap centre `a` to `base` on the hand.
    pub(super) fn new(a: Vec2, base: Vec2, tape: [f32; 3], on_top: bool) -> ThumbGeom {
        let v = base - a;
        let len = v.length();
        let d = if len > 1e-3 { v / len } else { Vec2::Y };
        ThumbGeom {
            a,
            d,
            n: Vec2::new(-d.y, d.x),
            len,
            tape,
            on_top,
        }
    }

    /// The thumb's pose: its cap centre and direction.
    pub(super) fn pose(&self) -> Pose {
        Pose {
            a: self.a,
            d: self.d,
        }
    }

    /// Whether the thumb covers the point `q`, for a finger radius `r`.
    pub(super) fn covers(&self, q: Vec2, r: f32) -> bool {
        self.distance(q, r) < 0.0
    }

    #[inline]
    fn distance(&self, q: Vec2, r: f32) -> f32 {
        capsule(self.a, self.d, self.n, self.len, r, q).0
    }

    /// Paints the thumb over `col` at `p`.
    #[inline]
    fn paint(&self, p: Vec2, col: &mut [f32; 3], b: &Body, paint: &HandPaint) {
        let (dist, s, t) = capsule(self.a, self.d, self.n, self.len, b.r, p);
        let cov = (0.5 - dist).clamp(0.0, 1.0);
        if cov > 0.0 {
            blend(col, finger_colour(s, t, b, paint, self.tape), cov);
        }
    }

    /// Whether the thumb's tape covers `q` (the thumb covers it within a
    /// finger radius of its cap's centre along its axis), for a finger
    /// radius `r`.
    pub(super) fn tape_covers(&self, q: Vec2, r: f32) -> bool {
        let (dist, s, _) = capsule(self.a, self.d, self.n, self.len, r, q);
        dist < 0.0 && s <= r
    }

    /// The bounding box of the capsule.
    fn bounds(&self, r: f32) -> (Vec2, Vec2) {
        let end = self.a + self.d * self.len;
        (self.a.min(end) - r, self.a.max(end) + r)
    }
}

/// Signed distances from a point to the shapes of one pose, and the point's
/// local coordinates.
#[derive(Debug, Clone, Copy)]
struct Distances {
    finger: f32,
    hand: f32,
    arm: f32,
    /// Along the finger from the tape centre towards the hand.
    along: f32,
    /// Across the finger.
    across: f32,
    /// The hand ellipse's normalised radius (1 on its outline).
    hand_radius: f32,
    /// Across the forearm, in forearm radii.
    arm_across: f32,
    /// Along the forearm from the hand's centre, px.
    arm_along: f32,
}

impl Distances {
    /// The distance to the nearest shape.
    #[inline]
    fn nearest(&self) -> f32 {
        self.finger.min(self.hand).min(self.arm)
    }
}

/// Local geometry of one pose, precomputed for the pixel loop.
#[derive(Debug, Clone, Copy, Default)]
pub(super) struct PoseGeom {
    a: Vec2,
    d: Vec2,
    n: Vec2,
    hand: Vec2,
    /// The thumb of a two-marker scene.
    thumb: Option<ThumbGeom>,
}

impl PoseGeom {
    pub(super) fn new(p: Pose, b: &Body) -> PoseGeom {
        PoseGeom {
            a: p.a,
            d: p.d,
            n: p.normal(),
            hand: p.a + p.d * (b.finger_len + b.hand_offset),
            thumb: None,
        }
    }

    /// The pose with a thumb.
    pub(super) fn with_thumb(self, thumb: ThumbGeom) -> PoseGeom {
        PoseGeom {
            thumb: Some(thumb),
            ..self
        }
    }

    /// Bounding box (top-left, bottom-right) of everything this pose draws,
    /// shadow included.
    fn bounds(&self, b: &Body) -> (Vec2, Vec2) {
        let far = self.hand + self.d * b.arm_len;
        let hr = b.hand_along.max(b.hand_across);
        let lo = (self.a - b.r).min(self.hand - hr).min(far - b.arm_r);
        let hi = (self.a + b.r).max(self.hand + hr).max(far + b.arm_r);
        let (lo, hi) = match &self.thumb {
            None => (lo, hi),
            Some(t) => {
                let (tl, th) = t.bounds(b.r);
                (lo.min(tl), hi.max(th))
            }
        };
        let m = b.shadow_soft + 2.0;
        (lo.min(lo + b.shadow) - m, hi.max(hi + b.shadow) + m)
    }

    /// Signed distances at `p` to finger, hand ellipse and forearm.
    #[inline]
    fn sdf(&self, p: Vec2, b: &Body) -> Distances {
        let (finger, s, t) = capsule(self.a, self.d, self.n, b.finger_len, b.r, p);
        let h = p - self.hand;
        let hd = h.dot(self.d);
        let hn = h.dot(self.n);
        let hu = hd / b.hand_along;
        let hv = hn / b.hand_across;
        let k = (hu * hu + hv * hv).sqrt();
        let hand = (k - 1.0) * b.hand_across.min(b.hand_along);
        let au = clamp(hd, 0.0, b.arm_len);
        let arm = ((hd - au) * (hd - au) + hn * hn).sqrt() - b.arm_r;
        Distances {
            finger,
            hand,
            arm,
            along: s,
            across: t,
            hand_radius: k,
            arm_across: hn / b.arm_r,
            arm_along: hd,
        }
    }

    /// The colour at `p` over the background colour `bg`.
    #[inline]
    fn shade(&self, p: Vec2, bg: [f32; 3], b: &Body, paint: &HandPaint) -> [f32; 3] {
        let mut col = if paint.shadow > 0.0 {
            self.shadowed(p, bg, b, paint.shadow)
        } else {
            bg
        };
        let sd = self.sdf(p, b);
        let hand_cov = (0.5 - sd.hand.min(sd.arm)).clamp(0.0, 1.0);
        if hand_cov > 0.0 {
            blend(&mut col, hand_colour(&sd, paint), hand_cov);
        }
        if let Some(t) = self.thumb.filter(|t| !t.on_top) {
            t.paint(p, &mut col, b, paint);
        }
        let cov = (0.5 - sd.finger).clamp(0.0, 1.0);
        if cov > 0.0 {
            let fc = finger_colour(sd.along, sd.across, b, paint, paint.tape);
            blend(&mut col, fc, cov);
        }
        if let Some(t) = self.thumb.filter(|t| t.on_top) {
            t.paint(p, &mut col, b, paint);
        }
        col
    }

    /// What the pose shows at `q`, front first: its tapes, the finger and
    /// thumb, the hand, the forearm (bare or sleeved); `None` where it
    /// shows nothing (the pixel's centre outside every shape).
    pub(super) fn part_at(&self, q: Vec2, b: &Body, paint: &HandPaint) -> Option<HandPart> {
        let thumb = |t: &ThumbGeom| -> Option<HandPart> {
            if t.tape_covers(q, b.r) {
                Some(HandPart::ThumbTape)
            } else if t.covers(q, b.r) {
                Some(HandPart::Skin)
            } else {
                None
            }
        };
        if let Some(part) = self.thumb.filter(|t| t.on_top).as_ref().and_then(thumb) {
            return Some(part);
        }
        let sd = self.sdf(q, b);
        if sd.finger < 0.0 {
            return Some(if sd.along <= b.r {
                HandPart::Tape
            } else {
                HandPart::Skin
            });
        }
        if let Some(part) = self.thumb.filter(|t| !t.on_top).as_ref().and_then(thumb) {
            return Some(part);
        }
        if sd.hand < 0.0 || (sd.arm < 0.0 && sd.hand <= sd.arm) {
            return Some(HandPart::Skin);
        }
        if sd.arm < 0.0 {
            return Some(match paint.sleeve {
                Some((cuff, _)) if sd.arm_along > cuff => HandPart::Sleeve,
                _ => HandPart::Skin,
            });
        }
        None
    }

    /// The distance from `p` to the nearest shape, the thumb's included.
    #[inline]
    fn nearest(&self, p: Vec2, b: &Body) -> f32 {
        let d = self.sdf(p, b).nearest();
        match &self.thumb {
            None => d,
            Some(t) => d.min(t.distance(p, b.r)),
        }
    }

    /// `bg` darkened by the soft shadow cast down-right of the pose, by
    /// up to `strength`.
    #[inline]
    fn shadowed(&self, p: Vec2, bg: [f32; 3], b: &Body, strength: f32) -> [f32; 3] {
        let dmin = self.nearest(p - b.shadow, b);
        let mut col = bg;
        if dmin < b.shadow_soft {
            let x = ((b.shadow_soft - dmin) / (2.0 * b.shadow_soft)).clamp(0.0, 1.0);
            let a = strength * x * x * (3.0 - 2.0 * x);
            for c in &mut col {
                *c *= 1.0 - a;
            }
        }
        col
    }

    /// Whether this pose (or its shadow, if `shadow`) may touch the 8×8
    /// tile centred at `c`.
    #[inline]
    fn reaches(&self, c: Vec2, b: &Body, shadow: bool) -> bool {
        // The distances are 1-Lipschitz: a tile whose centre is farther from
        // all shapes (and their shadow) than the tile's half-diagonal plus
        // the antialiasing and shadow margins is untouched.
        let reach = TILE as f32 * std::f32::consts::FRAC_1_SQRT_2 + 1.0;
        let dmin = self.nearest(c, b);
        if !shadow {
            return dmin < reach;
        }
        let smin = self.nearest(c - b.shadow, b);
        dmin < reach || smin < reach + b.shadow_soft
    }
}

/// The hand (an ellipse) or forearm (a capsule, bare or in a sleeve) with
/// cylindrical shading.
#[inline]
fn hand_colour(sd: &Distances, paint: &HandPaint) -> [f32; 3] {
    let (f, base) = if sd.hand <= sd.arm {
        let k = sd.hand_radius;
        (0.80 + 0.20 * (1.0 - k * k).max(0.0).sqrt(), paint.hand)
    } else {
        let hd = sd.arm_across;
        let f = 0.78 + 0.22 * (1.0 - hd * hd).max(0.0).sqrt();
        match paint.sleeve {
            Some((cuff, cloth)) if sd.arm_along > cuff => (f, cloth),
            _ => (f, paint.arm),
        }
    };
    base.map(|s| s * f * paint.hand_k)
}

/// What a pose shows at a point ([`PoseGeom::part_at`]).
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum HandPart {
    /// The index's tape.
    Tape,
    /// The thumb's tape.
    ThumbTape,
    /// Finger, thumb, hand or bare forearm.
    Skin,
    /// The sleeve over the forearm.
    Sleeve,
}

/// The finger (or the thumb) at `s` along and `t` across its axis from
/// its cap's centre, and the tape of colour `tape` over its last
/// `tape_size` pixels, with cylindrical shading (a sphere on the cap) and
/// the tape's specular stripe on the side towards the light.
#[inline]
fn finger_colour(s: f32, t: f32, b: &Body, paint: &HandPaint, tape: [f32; 3]) -> [f32; 3] {
    // Surface normal across the finger (sphere on the cap).
    let u = if s < 0.0 {
        ((s * s + t * t).sqrt() / b.r).min(1.0)
    } else {
        (t / b.r).abs().min(1.0)
    };
    let cosn = (1.0 - u * u).max(0.0).sqrt();
    let tape_cov = (b.r - s + 0.5).clamp(0.0, 1.0);
    let skin_f = 0.68 + 0.32 * cosn;
    let tape_f = 0.50 + 0.50 * cosn;
    let st = (t / b.r + 0.4) / 0.14;
    let spec = paint.spec * libm::expf(-st * st) * cosn;
    let mut fc = [0.0; 3];
    for c in 0..3 {
        let skin = paint.finger[c] * skin_f;
        let taped = tape[c] * tape_f + spec;
        fc[c] = skin + (taped - skin) * tape_cov;
    }
    fc
}

/// Side of the tiles on which poses are culled.
const TILE: usize = 8;

/// Draws the `poses` of one exposure (shadow, hand, finger and tape) in
/// `paint` over the `w`×`h` `canvas`, averaging them (motion blur).
pub(super) fn draw_poses<C: Canvas + ?Sized>(
    poses: &[PoseGeom],
    b: &Body,
    paint: &HandPaint,
    canvas: &mut C,
    w: usize,
    h: usize,
) {
    let (mut lo, mut hi) = (Vec2::splat(f32::MAX), Vec2::splat(f32::MIN));
    for pg in poses {
        let (l, u) = pg.bounds(b);
        lo = lo.min(l);
        hi = hi.max(u);
    }
    let xa = lo.x.floor().max(0.0) as usize;
    let ya = lo.y.floor().max(0.0) as usize;
    let xb = (hi.x.ceil().max(0.0) as usize).min(w);
    let yb = (hi.y.ceil().max(0.0) as usize).min(h);
    // 8×8 tiles; a pose is skipped on a tile it does not reach.
    for ty in (ya..yb).step_by(TILE) {
        let ty1 = (ty + TILE).min(yb);
        for tx in (xa..xb).step_by(TILE) {
            let tx1 = (tx + TILE).min(xb);
            let c = Vec2::new((tx + tx1 - 1) as f32 * 0.5, (ty + ty1 - 1) as f32 * 0.5);
            let mut active = 0u32;
            let shadow = paint.shadow > 0.0;
            for (j, pg) in poses.iter().enumerate() {
                if pg.reaches(c, b, shadow) {
                    active |= 1 << j;
                }
            }
            if active != 0 {
                let tile = Tile {
                    xs: (tx, tx1),
                    ys: (ty, ty1),
                    active,
                };
                tile.shade(poses, b, paint, canvas, w);
            }
        }
    }
}

/// A tile of the frame and the poses that reach it.
struct Tile {
    xs: (usize, usize),
    ys: (usize, usize),
    /// Bit `j` set if pose `j` reaches the tile.
    active: u32,
}

impl Tile {
    /// Shades the tile's pixels: the average over all poses, the
    /// background standing in for the poses that do not reach it.
    fn shade<C: Canvas + ?Sized>(
        &self,
        poses: &[PoseGeom],
        b: &Body,
        paint: &HandPaint,
        canvas: &mut C,
        w: usize,
    ) {
        let inv = 1.0 / poses.len() as f32;
        let idle = (poses.len() - self.active.count_ones() as usize) as f32;
        for y in self.ys.0..self.ys.1 {
            for x in self.xs.0..self.xs.1 {
                let i = y * w + x;
                let bg = canvas.get(i);
                let p = Vec2::new(x as f32, y as f32);
                let mut acc = bg.map(|v| v * idle);
                for (j, pg) in poses.iter().enumerate() {
                    if self.active & (1 << j) == 0 {
                        continue;
                    }
                    let c = pg.shade(p, bg, b, paint);
                    acc[0] += c[0];
                    acc[1] += c[1];
                    acc[2] += c[2];
                }
                canvas.set(i, acc.map(|v| v * inv));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn pose(x: f32, y: f32, dx: f32, dy: f32) -> Pose {
        Pose {
            a: Vec2::new(x, y),
            d: Vec2::new(dx, dy).normalize(),
        }
    }

    #[test]
    fn tape_gaps_side_by_side_tip_to_tip_and_overlapping() {
        let r = 8.0;
        let up = pose(0.0, 0.0, 0.0, 1.0);
        // Side by side: the bands' sides 10 px apart.
        let beside = pose(2.0 * r + 10.0, 0.0, 0.0, 1.0);
        assert!((tape_gap(up, beside, r) - 10.0).abs() < 0.05 * r);
        // Tip to tip: the caps' round ends.
        let facing = pose(0.0, -2.0 * r - 6.0, 0.0, -1.0);
        assert!((tape_gap(up, facing, r) - 6.0).abs() < 0.01 * r);
        // Back to back: the bands' flat ends.
        let behind = pose(0.0, r + 20.0 + r, 0.0, -1.0);
        assert!((tape_gap(up, behind, r) - 20.0).abs() < 0.05 * r);
        assert_eq!(tape_gap(up, pose(r, 0.5 * r, 1.0, 1.0), r), 0.0);
        assert_eq!(tape_gap(up, up, r), 0.0);
        // A point inside is at 0; one beside the band at its distance.
        assert_eq!(up.tape_distance(Vec2::new(0.0, 0.5 * r), r), 0.0);
        assert!((up.tape_distance(Vec2::new(r + 3.0, 0.5 * r), r) - 3.0).abs() < 1e-4);
        assert!((up.tape_distance(Vec2::new(0.0, -r - 2.0), r) - 2.0).abs() < 1e-4);
    }
}
