//! [`Camera`]: a webcam's auto-exposure and auto-white-balance over a
//! facing clip, frame by frame, and the pass that turns a frame of linear
//! light into 8-bit sRGB with the sensor's noise.

use super::colour::{Bradford, Encoder};
use crate::degrade::SensorNoise;
use glam::{Mat3, Vec3};

/// The camera's behaviour. Auto-exposure meters the frame as the sensor
/// would give it at a gain (clipped at white, its luminance brought to a
/// perceptual scale by a square root, close to the output's gamma), with
/// the centre weighted, and sets the gain that brings the mean to mid grey's
/// (so that a bright window clips, and the person before it comes out
/// dark, as a backlit webcam shows them);
/// auto-white-balance estimates the light's colour, mostly from the scene's
/// neutral surfaces and partly from the frame's mean colour (grey world,
/// so that a large red shirt pulls it towards cyan, as it does a real
/// webcam's), and corrects most but not all of it (warm light stays a
/// little warm). Both follow their targets with a lag.
///
/// | constant | value | why |
/// |---|---:|---|
/// | [`AE_TARGET`] | 0.18 | mid grey (sRGB level 118): the metered mean of √luminance is √0.18 |
/// | [`AE_CENTRE`] | 3 | the centre's weight over the border's (centre-weighted metering) |
/// | [`AE_GAIN`] | 0.15–12 | the exposure × gain range (12: the dim room's gain with headroom) |
/// | [`AE_SECONDS`] | 0.35 s | its time constant: webcams settle in about a second |
/// | [`AWB_SECONDS`] | 1.2 s | white balance settles more slowly than exposure |
/// | [`AWB_DEGREE`] | 0.85 | the share of the light's colour corrected |
/// | [`AWB_GREY_WORLD`] | 0.3 | the frame's mean colour's share of the light's estimate |
/// | [`GRID`] | 32 × 24 | the metering cells |
pub(crate) const AE_TARGET: f32 = 0.18;
pub(crate) const AE_CENTRE: f32 = 3.0;
pub(crate) const AE_GAIN: (f32, f32) = (0.15, 12.0);
pub(crate) const AE_SECONDS: f32 = 0.35;
pub(crate) const AWB_SECONDS: f32 = 1.2;
pub(crate) const AWB_DEGREE: f32 = 0.85;
pub(crate) const AWB_GREY_WORLD: f32 = 0.3;
pub(crate) const GRID: (usize, usize) = (32, 24);
/// Bisection steps of the gain that meets the target (0.1 % in the
/// gain's range).
const AE_STEPS: usize = 14;

/// The camera over a clip: per frame, the light's scaling of cone
/// responses, the white balance's and the exposure's.
#[derive(Debug, Clone)]
pub(crate) struct Camera {
    bradford: Bradford,
    /// Per frame: the room light (level and colour, cone space).
    light: Vec<Vec3>,
    /// Per frame: the white balance's gains (cone space).
    balance: Vec<Vec3>,
    /// Per frame: exposure × gain.
    gain: Vec<f32>,
    read: f32,
    shot: f32,
    encoder: Encoder,
}

/// The weight of metering cell `(i, j)`.
pub(crate) fn cell_weight(i: usize, j: usize) -> f32 {
    let u = (i as f32 + 0.5) / GRID.0 as f32 - 0.5;
    let v = (j as f32 + 0.5) / GRID.1 as f32 - 0.45;
    1.0 + (AE_CENTRE - 1.0) * libm::expf(-(u * u + v * v) / (2.0 * 0.2 * 0.2))
}

/// A first-order lag's step at `fps` for a time constant of `seconds`.
fn lag(fps: f32, seconds: f32) -> f32 {
    1.0 - libm::expf(-1.0 / (fps * seconds))
}

impl Camera {
    /// The camera over the frames of `light` at `fps`: `light[i]` the room
    /// light of frame `i` (cone space), `cells(i, out)` the reflectance of
    /// each metering cell of frame `i` ([`GRID`], row by row; cone space,
    /// before the light), `opens` whether it starts from its defaults (unit
    /// gains) rather than settled; `read`, `shot` its noise
    /// ([`FacingSetup`](super::FacingSetup)).
    pub(crate) fn new(
        bradford: Bradford,
        light: Vec<Vec3>,
        mut cells: impl FnMut(usize, &mut [Vec3]),
        fps: f32,
        opens: bool,
        (read, shot): (f32, f32),
    ) -> Camera {
        let n = light.len();
        let (ae, awb) = (lag(fps, AE_SECONDS), lag(fps, AWB_SECONDS));
        let weights: Vec<f32> = (0..GRID.1)
            .flat_map(|j| (0..GRID.0).map(move |i| cell_weight(i, j)))
            .collect();
        let total: f32 = weights.iter().sum();
        let mut values = vec![Vec3::ZERO; weights.len()];
        let mut lum = vec![0.0f32; weights.len()];
        let mut target = |i: usize| -> (Vec3, f32) {
            cells(i, &mut values);
            let mean = values
                .iter()
                .zip(&weights)
                .map(|(v, w)| *v * *w)
                .sum::<Vec3>()
                / total;
            let seen = light[i] * mean;
            let grey = seen / bradford.luminance_of_cones(seen).max(1e-6);
            let true_light = light[i] / bradford.luminance_of_cones(light[i]).max(1e-6);
            let estimate = true_light * (1.0 - AWB_GREY_WORLD) + grey * AWB_GREY_WORLD;
            let full = Vec3::ONE / estimate.max(Vec3::splat(1e-3));
            let wb = Vec3::ONE + (full - Vec3::ONE) * AWB_DEGREE;
            let wb = wb / wb.y;
            for (l, v) in lum.iter_mut().zip(&values) {
                *l = bradford.luminance_of_cones(wb * light[i] * *v).max(0.0);
            }
            let metered = |g: f32| {
                lum.iter()
                    .zip(&weights)
                    .map(|(l, w)| (g * l).min(1.0).sqrt() * w)
                    .sum::<f32>()
                    / total
            };
            // The metered mean grows with the gain: bisect in log gain.
            let goal = AE_TARGET.sqrt();
            let (mut lo, mut hi) = (libm::logf(AE_GAIN.0), libm::logf(AE_GAIN.1));
            for _ in 0..AE_STEPS {
                let mid = 0.5 * (lo + hi);
                if metered(libm::expf(mid)) < goal {
                    lo = mid;
                } else {
                    hi = mid;
                }
            }
            (wb, libm::expf(0.5 * (lo + hi)))
        };
        let (mut balance, mut gain) = (Vec::with_capacity(n), Vec::with_capacity(n));
        let (mut wb, mut g) = if opens { (Vec3::ONE, 1.0) } else { target(0) };
        for i in 0..n {
            if i > 0 || opens {
                let (wb_t, g_t) = target(i);
                wb += (wb_t - wb) * awb;
                g *= libm::powf(g_t / g, ae);
            }
            balance.push(wb);
            gain.push(g);
        }
        Camera {
            bradford,
            light,
            balance,
            gain,
            read,
            shot,
            encoder: Encoder::new(),
        }
    }

    /// Frame `i`'s exposure × gain.
    #[cfg(test)]
    pub(crate) fn gain(&self, i: usize) -> f32 {
        self.gain[i]
    }

    /// Frame `i`'s white-balance gains (cone space).
    #[cfg(test)]
    pub(crate) fn balance(&self, i: usize) -> Vec3 {
        self.balance[i]
    }

    /// Frame `i`'s linear sRGB matrix from the canvas (reflectance under
    /// D65, the room light factored out) to the sensor's output: the
    /// light, the white balance, the exposure.
    pub(crate) fn matrix(&self, i: usize) -> Mat3 {
        self.bradford
            .matrix(self.light[i] * self.balance[i] * self.gain[i])
    }

    /// Writes frame `i` of `canvas` (linear, one RGB per pixel) into `rgba`
    /// (alpha 255): the camera's matrix, the sensor's noise (`noise`'s
    /// stream of frame `i`: shot noise on the luminance, read noise, both
    /// grown by the gain), sRGB's transfer function.
    pub(crate) fn expose(
        &self,
        i: usize,
        canvas: &[[f32; 3]],
        noise: &SensorNoise,
        rgba: &mut [u8],
    ) {
        let m = self.matrix(i).to_cols_array();
        let g = self.gain[i];
        let (shot, read2) = (self.shot * g, (self.read * g) * (self.read * g));
        let enc = &self.encoder;
        noise.each_normal(i, canvas.len(), |k, n| {
            let c = canvas[k];
            let o = [
                m[0] * c[0] + m[3] * c[1] + m[6] * c[2],
                m[1] * c[0] + m[4] * c[1] + m[7] * c[2],
                m[2] * c[0] + m[5] * c[1] + m[8] * c[2],
            ];
            let y = (0.2126 * o[0] + 0.7152 * o[1] + 0.0722 * o[2]).max(0.0);
            let sd = (shot * y + read2).sqrt();
            let px = &mut rgba[k * 4..k * 4 + 4];
            px[0] = enc.level(o[0] + sd * n[0]);
            px[1] = enc.level(o[1] + sd * n[1]);
            px[2] = enc.level(o[2] + sd * n[2]);
            px[3] = 255;
        });
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn exposure_and_balance_follow_the_light_with_a_lag() {
        let b = Bradford::new();
        let n = 120;
        // The light halves and turns warm at frame 60.
        let light: Vec<Vec3> = (0..n)
            .map(|i| {
                if i < 60 {
                    b.light(6000.0)
                } else {
                    b.light(3000.0) * 0.5
                }
            })
            .collect();
        let grey = b.cones([0.25, 0.25, 0.25]);
        let cells = |_: usize, out: &mut [Vec3]| out.fill(grey);
        let cam = Camera::new(b, light, cells, 30.0, false, (0.0, 0.0));
        assert!(
            (cam.gain(59) - AE_TARGET / 0.25).abs() < 0.05,
            "{}",
            cam.gain(59)
        );
        assert!(cam.gain(62) < cam.gain(119) * 0.8, "a lag");
        // Half the light, twice the gain (less what the white balance's
        // boost of the short-wave cones adds to the luminance).
        let ratio = cam.gain(119) / cam.gain(59);
        assert!(ratio > 1.7 && ratio < 2.4, "{ratio}");
        // Warm light: the balance cuts the long-wave gain and lifts the short.
        let (w0, w1) = (cam.balance(59), cam.balance(119));
        assert!(w1.z > w0.z * 1.3 && w1.x < w0.x, "{w0} {w1}");
        // Opened: from unit gains, settling.
        let opened = Camera::new(b, vec![b.light(3000.0); 60], cells, 30.0, true, (0.0, 0.0));
        assert!(
            (opened.balance(0).z - 1.0).abs() < 0.1,
            "{}",
            opened.balance(0)
        );
        assert!((opened.balance(59).z - 1.0).abs() > 4.0 * (opened.balance(0).z - 1.0).abs());
        let settled = Camera::new(b, vec![b.light(3000.0); 60], cells, 30.0, false, (0.0, 0.0));
        // A bright share of the frame clips: the gain exposes the rest.
        let window = b.cones([4.0, 4.0, 4.0]);
        let half = |_: usize, out: &mut [Vec3]| {
            for (k, v) in out.iter_mut().enumerate() {
                *v = if k % 5 == 0 { window } else { grey };
            }
        };
        let backlit = Camera::new(b, vec![b.light(6000.0); 2], half, 30.0, false, (0.0, 0.0));
        assert!(
            backlit.gain(0) * 4.0 > 1.0,
            "the window clips: {}",
            backlit.gain(0)
        );
        assert!(
            backlit.gain(0) < AE_TARGET / 0.25,
            "the rest darker: {}",
            backlit.gain(0)
        );
        assert!((opened.gain(0) - 1.0).abs() < 0.1, "{}", opened.gain(0));
        assert!(
            (opened.gain(59) / settled.gain(59) - 1.0).abs() < 0.02,
            "{}",
            opened.gain(59)
        );
        assert!(
            (opened.gain(5) / settled.gain(59) - 1.0).abs() > 0.1,
            "{}",
            opened.gain(5)
        );
    }
}
