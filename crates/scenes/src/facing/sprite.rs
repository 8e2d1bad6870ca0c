//! [`Sprite`]: a layer rendered once (linear light, premultiplied by its
//! coverage) and composited over a frame at a sub-pixel offset, so that a
//! part that only sways or rises a few pixels costs a blend per pixel, not
//! its shapes.

use super::shape::Composite;

/// A premultiplied RGBA layer of linear light over the frame's pixels
/// `x0..x0 + w`, `y0..y0 + h`, with a transparent border of one pixel.
#[derive(Debug, Clone)]
pub(crate) struct Sprite {
    x0: i32,
    y0: i32,
    w: usize,
    h: usize,
    px: Vec<[f32; 4]>,
}

impl Sprite {
    /// The layer over the frame's pixels `x0..x1`, `y0..y1` (any of them
    /// may lie outside the frame), each pixel `(x, y)` the composite
    /// `at(x, y)` makes.
    pub(crate) fn render(
        (x0, x1): (i32, i32),
        (y0, y1): (i32, i32),
        at: impl Fn(f32, f32) -> Composite,
    ) -> Sprite {
        let (x0, y0) = (x0 - 1, y0 - 1);
        let w = (x1 + 1 - x0).max(1) as usize;
        let h = (y1 + 1 - y0).max(1) as usize;
        let mut px = vec![[0.0f32; 4]; w * h];
        for j in 1..h.saturating_sub(1) {
            for i in 1..w.saturating_sub(1) {
                let c = at((x0 + i as i32) as f32, (y0 + j as i32) as f32);
                px[j * w + i] = [c.c[0], c.c[1], c.c[2], c.a];
            }
        }
        Sprite { x0, y0, w, h, px }
    }

    /// The premultiplied colour at layer pixel `(i, j)`, transparent
    /// outside.
    #[inline]
    fn at(&self, i: i64, j: i64) -> [f32; 4] {
        if i < 0 || j < 0 || i >= self.w as i64 || j >= self.h as i64 {
            [0.0; 4]
        } else {
            self.px[j as usize * self.w + i as usize]
        }
    }

    /// Composites the layer, moved by `(dx, dy)` px, over the `width`-wide
    /// `canvas` of `height` rows: bilinear in the layer, "over" on the
    /// canvas.
    pub(crate) fn composite(
        &self,
        canvas: &mut [[f32; 3]],
        width: usize,
        height: usize,
        (dx, dy): (f32, f32),
    ) {
        let (ix, iy) = (libm::floorf(dx), libm::floorf(dy));
        let (fx, fy) = (dx - ix, dy - iy);
        let (ix, iy) = (ix as i64, iy as i64);
        let wts = [
            (1.0 - fx) * (1.0 - fy),
            fx * (1.0 - fy),
            (1.0 - fx) * fy,
            fx * fy,
        ];
        // Frame pixel x samples layer pixel x − x0 − dx: between columns
        // x − x0 − ix − 1 (weight fx) and x − x0 − ix (weight 1 − fx).
        let xa = (self.x0 as i64 + ix).max(0);
        let xb = (self.x0 as i64 + ix + self.w as i64 + 1).min(width as i64);
        let ya = (self.y0 as i64 + iy).max(0);
        let yb = (self.y0 as i64 + iy + self.h as i64 + 1).min(height as i64);
        for y in ya..yb {
            let j = y - self.y0 as i64 - iy;
            let row = &mut canvas[y as usize * width..(y as usize + 1) * width];
            for x in xa..xb {
                let i = x - self.x0 as i64 - ix;
                let s = [
                    self.at(i, j),
                    self.at(i - 1, j),
                    self.at(i, j - 1),
                    self.at(i - 1, j - 1),
                ];
                let mut c = [0.0f32; 4];
                for (p, wt) in s.iter().zip(wts) {
                    for k in 0..4 {
                        c[k] += p[k] * wt;
                    }
                }
                if c[3] <= 0.0 {
                    continue;
                }
                let px = &mut row[x as usize];
                let keep = 1.0 - c[3];
                for k in 0..3 {
                    px[k] = px[k] * keep + c[k];
                }
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_sprite_moves_by_subpixels_and_keeps_its_mass() {
        // A 4×4 opaque white square at (10..14, 10..14).
        let s = Sprite::render((10, 14), (10, 14), |_, _| Composite {
            c: [1.0; 3],
            a: 1.0,
        });
        let (w, h) = (30, 30);
        for (dx, dy) in [(0.0, 0.0), (0.5, 0.0), (2.25, -1.75)] {
            let mut canvas = vec![[0.0f32; 3]; w * h];
            s.composite(&mut canvas, w, h, (dx, dy));
            let mass: f32 = canvas.iter().map(|p| p[0]).sum();
            assert!((mass - 16.0).abs() < 1e-4, "{dx} {dy}: {mass}");
            let (mut cx, mut cy) = (0.0, 0.0);
            for y in 0..h {
                for x in 0..w {
                    cx += canvas[y * w + x][0] * x as f32;
                    cy += canvas[y * w + x][0] * y as f32;
                }
            }
            assert!((cx / mass - (11.5 + dx)).abs() < 1e-3, "{}", cx / mass);
            assert!((cy / mass - (11.5 + dy)).abs() < 1e-3, "{}", cy / mass);
        }
    }
}
