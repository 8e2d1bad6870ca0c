//! Small shape helpers of the facing stage: distances to ellipses and
//! boxes, smooth steps, and the layers a point's colour is composited from
//! ([`Layers`]).

use crate::label::Label;
use glam::Vec2;

/// The approximate signed distance from `q` to the ellipse about `c` with
/// semi-axes `r` (negative inside): the ellipse's implicit function over
/// its gradient, exact on the outline.
#[inline]
pub(crate) fn ellipse(q: Vec2, c: Vec2, r: Vec2) -> f32 {
    let u = (q - c) / r;
    let n = u.length();
    let g = ((q - c) / (r * r)).length();
    if g < 1e-6 {
        return -r.min_element();
    }
    (n - 1.0) * n / g
}

/// The signed distance from `q` to the box about `c` of half-sizes `h`
/// with its corners rounded by `round`.
#[inline]
pub(crate) fn rounded_box(q: Vec2, c: Vec2, h: Vec2, round: f32) -> f32 {
    let d = (q - c).abs() - h + Vec2::splat(round);
    d.max(Vec2::ZERO).length() + d.x.max(d.y).min(0.0) - round
}

/// 0 below `e0`, 1 above `e1`, Hermite-smooth between.
#[inline]
pub(crate) fn smoothstep(e0: f32, e1: f32, x: f32) -> f32 {
    let t = ((x - e0) / (e1 - e0)).clamp(0.0, 1.0);
    t * t * (3.0 - 2.0 * t)
}

/// `a` moved towards `b` by `t`.
#[inline]
pub(crate) fn mix(a: [f32; 3], b: [f32; 3], t: f32) -> [f32; 3] {
    [
        a[0] + (b[0] - a[0]) * t,
        a[1] + (b[1] - a[1]) * t,
        a[2] + (b[2] - a[2]) * t,
    ]
}

/// `c` scaled by `f`.
#[inline]
pub(crate) fn scale(c: [f32; 3], f: f32) -> [f32; 3] {
    [c[0] * f, c[1] * f, c[2] * f]
}

/// The coverage of a pixel whose centre lies `d` px from a shape's
/// outline (negative inside): a one-pixel ramp.
#[inline]
pub(crate) fn coverage(d: f32) -> f32 {
    (0.5 - d).clamp(0.0, 1.0)
}

/// What a point's layers are composited into, back to front: each layer
/// covers it by `cov` (0 to 1) with a colour (computed only if it covers
/// it at all) and shows `label`.
pub(crate) trait Layers {
    /// One layer over those before it.
    fn layer(&mut self, cov: f32, colour: impl FnOnce() -> [f32; 3], label: Label);
}

/// The composited colour, premultiplied by its coverage.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Composite {
    /// Colour times coverage.
    pub(crate) c: [f32; 3],
    /// Coverage.
    pub(crate) a: f32,
}

impl Layers for Composite {
    #[inline]
    fn layer(&mut self, cov: f32, colour: impl FnOnce() -> [f32; 3], _: Label) {
        if cov <= 0.0 {
            return;
        }
        let col = colour();
        for (c, v) in self.c.iter_mut().zip(col) {
            *c += (v - *c) * cov;
        }
        self.a += (1.0 - self.a) * cov;
    }
}

/// The label of the front-most layer that covers the point by half or
/// more.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Top(pub(crate) Option<Label>);

impl Layers for Top {
    #[inline]
    fn layer(&mut self, cov: f32, _: impl FnOnce() -> [f32; 3], label: Label) {
        if cov >= 0.5 {
            self.0 = Some(label);
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn distances_are_exact_on_outlines_and_signed() {
        let (c, r) = (Vec2::new(10.0, 5.0), Vec2::new(8.0, 3.0));
        assert!(ellipse(Vec2::new(18.0, 5.0), c, r).abs() < 1e-4);
        assert!(ellipse(Vec2::new(10.0, 8.0), c, r).abs() < 1e-4);
        assert!((ellipse(Vec2::new(20.0, 5.0), c, r) - 2.0).abs() < 0.3);
        assert!(ellipse(c, c, r) < 0.0);
        let b = rounded_box(Vec2::new(0.0, 0.0), Vec2::ZERO, Vec2::new(4.0, 2.0), 1.0);
        assert!((b + 2.0).abs() < 1e-5);
        assert!(
            (rounded_box(Vec2::new(7.0, 0.0), Vec2::ZERO, Vec2::new(4.0, 2.0), 1.0) - 3.0).abs()
                < 1e-5
        );
        let mut comp = Composite::default();
        comp.layer(1.0, || [1.0, 0.0, 0.0], Label::Room);
        comp.layer(0.25, || [0.0, 0.0, 1.0], Label::Tape);
        assert_eq!((comp.c, comp.a), ([0.75, 0.0, 0.25], 1.0));
        let mut top = Top::default();
        top.layer(1.0, || [0.0; 3], Label::Room);
        top.layer(0.25, || [0.0; 3], Label::Tape);
        assert_eq!(top.0, Some(Label::Room));
    }
}
