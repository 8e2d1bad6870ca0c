//! The static background of a scene: the desk, and the red distractor
//! lying on it.

use super::random::rng;
use super::render::{blend, to_u8};
use finger_mouse::Error;
use finger_mouse::frame::Rect;
use glam::Vec2;
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;
use std::f32::consts::{PI, TAU};

/// The desk's off-white.
const DESK: [f32; 3] = [226.0, 216.0, 198.0];
/// The distractor's red, close to the tape's.
pub(super) const DISTRACTOR: [f32; 3] = [192.0, 32.0, 38.0];

/// The desk's smooth texture: summed low-frequency sinusoids and value
/// noise on a coarse grid.
struct Texture {
    /// Wave vector, phase and amplitude of each sinusoid.
    waves: Vec<(Vec2, f32, f32)>,
    /// Value noise, `grid[j * gw + i]` at `(i, j) · cell`.
    grid: Vec<f32>,
    gw: usize,
    cell: f32,
}

impl Texture {
    /// Draws the texture of a `w`×`h` desk scaled by `k` from `r`.
    fn new(r: &mut Xoshiro256PlusPlus, w: usize, h: usize, k: f32) -> Texture {
        let waves = (0..4)
            .map(|_| {
                let a = r.random_range(0.0..PI);
                let lambda = r.random_range(120.0..420.0f32) * k;
                let f = TAU / lambda;
                let kv = Vec2::new(libm::cosf(a) * f, libm::sinf(a) * f);
                (kv, r.random_range(0.0..TAU), 2.5)
            })
            .collect();
        let cell = 28.0 * k;
        let gw = (w as f32 / cell).ceil() as usize + 2;
        let gh = (h as f32 / cell).ceil() as usize + 2;
        let grid = (0..gw * gh).map(|_| r.random_range(-1.0..1.0f32)).collect();
        Texture {
            waves,
            grid,
            gw,
            cell,
        }
    }

    /// The texture's value at pixel `p`.
    fn at(&self, p: Vec2) -> f32 {
        let mut v = 0.0;
        for &(kv, ph, amp) in &self.waves {
            v += amp * libm::sinf(kv.x * p.x + kv.y * p.y + ph);
        }
        let (gx, gy) = (p.x / self.cell, p.y / self.cell);
        let (ix, iy) = (gx as usize, gy as usize);
        let (tx, ty) = (gx - ix as f32, gy - iy as f32);
        let (sx, sy) = (tx * tx * (3.0 - 2.0 * tx), ty * ty * (3.0 - 2.0 * ty));
        let g = |i: usize, j: usize| self.grid[j * self.gw + i];
        let top = g(ix, iy) + (g(ix + 1, iy) - g(ix, iy)) * sx;
        let bot = g(ix, iy + 1) + (g(ix + 1, iy + 1) - g(ix, iy + 1)) * sx;
        v + 4.0 * (top + (bot - top) * sy)
    }
}

/// The static `w`×`h` RGBA desk (alpha 255) for tape of side `tape_size`:
/// the texture, static fine grain and a slight vignette, and the distractor
/// in the box `distractor`, of its colour, if any.
#[inline(never)]
pub(super) fn desk(
    w: usize,
    h: usize,
    tape_size: f32,
    seed: u64,
    distractor: Option<(Rect, [f32; 3])>,
) -> Vec<u8> {
    let k = tape_size / 16.0;
    let mut r = rng(seed, 0x4445_534B);
    let texture = Texture::new(&mut r, w, h, k);
    let centre = Vec2::new(w as f32 * 0.5, h as f32 * 0.5);
    let rmax2 = centre.length_squared();
    let mut out = vec![255u8; w * h * 4];
    for y in 0..h {
        for x in 0..w {
            let p = Vec2::new(x as f32, y as f32);
            let v = texture.at(p);
            let grain = r.random_range(-2.5..2.5f32);
            let vig =
                1.0 - 0.10 * (p - centre).length_squared() / rmax2 + 0.03 * (1.0 - p.y / centre.y);
            let i = (y * w + x) * 4;
            for c in 0..3 {
                let tint = [1.0, 0.6, 0.2][c];
                let val = (DESK[c] + v * (0.6 + 0.4 * tint) + grain) * vig;
                out[i + c] = to_u8(val);
            }
        }
    }
    if let Some((d, colour)) = distractor {
        draw_distractor(&mut out, w, h, d, k, colour);
    }
    out
}

/// Euclidean distance from point `p` to the nearest pixel centre of `r`.
pub(super) fn rect_distance(r: &Rect, p: Vec2) -> f32 {
    let (x0, y0) = (r.x as f32, r.y as f32);
    let (x1, y1) = (x0 + r.width as f32 - 1.0, y0 + r.height as f32 - 1.0);
    let dx = (x0 - p.x).max(p.x - x1).max(0.0);
    let dy = (y0 - p.y).max(p.y - y1).max(0.0);
    (dx * dx + dy * dy).sqrt()
}

/// Picks a box for the distractor in a `w`×`h` frame at least `gap` px
/// from every tip position in `tips`, preferring the upper part of the
/// frame and a distance near `gap + 10` px (close enough to matter).
#[inline(never)]
pub(super) fn place_distractor(
    tips: &[Vec2],
    w: u32,
    h: u32,
    tape_size: f32,
    gap: f32,
) -> Result<Rect, Error> {
    let k = tape_size / 16.0;
    let (bw, bh) = ((26.0 * k).round() as i32, (18.0 * k).round() as i32);
    let (w, h) = (w as i32, h as i32);
    let step = ((4.0 * k).round() as i32).max(1);
    let margin = 4;
    let mut best: Option<(f32, Rect)> = None;
    let mut y = margin;
    while y + bh + margin <= h {
        let mut x = margin;
        while x + bw + margin <= w {
            let r = Rect::new(x, y, bw as u32, bh as u32);
            let dmin = tips
                .iter()
                .map(|&p| rect_distance(&r, p))
                .fold(f32::INFINITY, f32::min);
            if dmin >= gap {
                let score = (dmin - (gap + 10.0)).abs() + 0.1 * y as f32;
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

/// The signed distance from `p` to the distractor's rounded rectangle in
/// the box `d`, for tape of scale `k` (negative inside).
pub(super) fn distractor_distance(d: &Rect, k: f32, p: Vec2) -> f32 {
    let (cx, cy) = d.center();
    let (hx, hy) = (d.width as f32 * 0.5 - 0.5, d.height as f32 * 0.5 - 0.5);
    let rad = 5.0 * k;
    let qx = (p.x - cx).abs() - (hx - rad);
    let qy = (p.y - cy).abs() - (hy - rad);
    let ox = qx.max(0.0);
    let oy = qy.max(0.0);
    (ox * ox + oy * oy).sqrt() + qx.max(qy).min(0.0) - rad
}

/// A rounded rectangle of `colour` (a lid, an eraser…) with a soft shadow
/// and mild shading, inside the box `d`.
fn draw_distractor(out: &mut [u8], w: usize, h: usize, d: Rect, k: f32, colour: [f32; 3]) {
    let (cx, cy) = d.center();
    let (hx, hy) = (d.width as f32 * 0.5 - 0.5, d.height as f32 * 0.5 - 0.5);
    let sdf = |x: f32, y: f32| distractor_distance(&d, k, Vec2::new(x, y));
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
                blend(&mut col, colour.map(|v| v * f), cov);
            }
            for c in 0..3 {
                out[i + c] = to_u8(col[c]);
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::super::Scene;
    use super::*;

    #[test]
    fn distractor_is_far_from_path_and_red() {
        let s = Scene::named("distractor", 11).unwrap();
        let d = s.distractor_box().unwrap();
        for i in 0..s.len() {
            let p = s.tip(i).unwrap();
            assert!(rect_distance(&d, p.into()) >= 60.0, "frame {i}");
        }
        let mut rgba = s.blank_frame();
        s.render_mut(0, &mut rgba).unwrap();
        let (cx, cy) = d.center();
        let k = (cy as usize * s.width() as usize + cx as usize) * 4;
        assert!(rgba[k] > 100 && rgba[k + 1] < 60, "{:?}", &rgba[k..k + 4]);
        assert!(Scene::named("518", 0).unwrap().distractor_box().is_none());
    }
}
