//! The mean-shift baseline of chapter 4.2.2 (Comaniciu, Ramesh and Meer
//! 2000/2003), sharing the colour model of [`crate::tracking::color`].
//!
//! With the Epanechnikov kernel the profile's derivative is constant, so one
//! mean-shift step moves the window centre to the mean of its pixel
//! positions, each weighted by `wᵢ = √(q_u / p_u(y₀))` of its bin `u`
//! (q: reference histogram, p: the window's histogram at the current centre
//! y₀). Steps repeat until the move is below `epsilon` px; a step that lowers
//! ρ is halved back towards y₀ (Comaniciu et al. 2003, step 5).

use crate::frame::{Frame, Rect};
use crate::tracking::color::{BinMap, Kernel, Reference, window_histogram_mut};
use crate::tracking::length;
use glam::Vec2;

/// Mean-shift parameters.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanShiftConfig {
    /// Most steps per frame (default 20).
    pub max_iterations: u32,
    /// Stop when a step moves less than this, px (default 0.1).
    pub epsilon: f32,
}

impl Default for MeanShiftConfig {
    fn default() -> Self {
        MeanShiftConfig {
            max_iterations: 20,
            epsilon: 0.1,
        }
    }
}

/// Where mean shift converged.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MeanShiftResult {
    /// Column of the window centre.
    pub x: f32,
    /// Row of the window centre.
    pub y: f32,
    /// Bhattacharyya coefficient with the reference there.
    pub rho: f32,
    /// Steps taken.
    pub iterations: u32,
}

impl MeanShiftResult {
    /// The window centre `(x, y)`.
    pub fn position(&self) -> Vec2 {
        Vec2::new(self.x, self.y)
    }
}

/// Runs mean shift from the window centre `start`. `hist` is scratch space
/// with one slot per bin. No allocation.
pub fn mean_shift(
    frame: &Frame,
    start: Vec2,
    kernel: &Kernel,
    bins: &BinMap,
    reference: &Reference,
    hist: &mut [f32],
    config: &MeanShiftConfig,
) -> MeanShiftResult {
    let (kw, kh) = (kernel.width(), kernel.height());
    let rho_at = |c: Vec2, hist: &mut [f32]| {
        let r = Rect::centered(c.x, c.y, kw, kh);
        let inside = window_histogram_mut(frame, r.x, r.y, kernel, bins, hist);
        if inside > 0.0 {
            reference.rho(hist)
        } else {
            0.0
        }
    };
    let mut y0 = start;
    let mut rho0 = rho_at(y0, hist);
    let mut iterations = 0;
    while iterations < config.max_iterations {
        iterations += 1;
        // hist holds p(y0). Weighted centroid of the window's sample pixels.
        let r = Rect::centered(y0.x, y0.y, kw, kh);
        let (mut sum, mut sw) = (Vec2::ZERO, 0.0f32);
        let q = reference.histogram();
        let n = kernel.samples_x();
        for (j, &k) in kernel.weights().iter().enumerate() {
            if k <= 0.0 {
                continue;
            }
            let (ox, oy) = kernel.sample_pixel(j as u32 % n, j as u32 / n);
            let (px, py) = (r.x + ox as i32, r.y + oy as i32);
            if !frame.readable(px, py) {
                continue;
            }
            let p = frame.pixel(px as u32, py as u32);
            let u = bins.bin(p[0], p[1], p[2]);
            let (qu, pu) = (q.get(u).copied().unwrap_or(0.0), hist[u]);
            if qu <= 0.0 || pu <= 0.0 {
                continue;
            }
            let w = (qu / pu).sqrt();
            sum += w * Vec2::new(px as f32, py as f32);
            sw += w;
        }
        if sw <= 0.0 {
            break;
        }
        let mut y1 = sum / sw;
        let mut rho1 = rho_at(y1, hist);
        let mut halvings = 0;
        while rho1 < rho0 && halvings < 4 {
            y1 = 0.5 * (y0 + y1);
            rho1 = rho_at(y1, hist);
            halvings += 1;
        }
        let moved = length(y1 - y0);
        y0 = y1;
        rho0 = rho1;
        if moved < config.epsilon {
            break;
        }
    }
    MeanShiftResult {
        x: y0.x,
        y: y0.y,
        rho: rho0,
        iterations,
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use crate::tracking::color::{ColorConfig, Histogram};

    #[test]
    fn converges_on_a_static_blob() {
        let (w, h) = (60u32, 50u32);
        let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
        let (bx, by) = (30, 22);
        for y in by..by + 12 {
            for x in bx..bx + 12 {
                let i = ((y * w + x) * 4) as usize;
                px[i..i + 3].copy_from_slice(&[200, 25, 35]);
            }
        }
        let f = Frame::new(&px, w, h).unwrap();
        let bins = BinMap::new(ColorConfig::default()).unwrap();
        let kernel = Kernel::new(14, 14);
        let truth = Rect::new(bx as i32, by as i32, 12, 12).center();
        let r0 = Rect::centered(truth.0, truth.1, 14, 14);
        let reference = Reference::new(
            Histogram::of_window(&f, r0.x, r0.y, &kernel, &bins)
                .bins()
                .to_vec(),
        )
        .unwrap();
        let mut hist = vec![0.0; bins.bin_count()];
        for (sx, sy) in [(-5.0, 0.0), (4.0, 4.0), (0.0, -6.0), (6.0, -3.0)] {
            let r = mean_shift(
                &f,
                Vec2::new(truth.0 + sx, truth.1 + sy),
                &kernel,
                &bins,
                &reference,
                &mut hist,
                &MeanShiftConfig::default(),
            );
            // The fixed point sits within 2 px of the blob's centre: with a
            // window wider than the blob, the desk pixels it holds pull it.
            let err = (r.x - truth.0).hypot(r.y - truth.1);
            assert!(err < 2.0, "from ({sx},{sy}): err {err}, {r:?}");
            assert!(r.iterations < MeanShiftConfig::default().max_iterations);
            assert!(r.rho > 0.95);
        }
    }
}
