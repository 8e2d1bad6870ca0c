//! What the camera does to a frame: motion blur over the exposure,
//! brightness and white-balance drift, and sensor noise. (JPEG blocking is
//! in [`super::jpeg`].)

use super::path::Path;
use super::random::rng;
use super::render::{MAX_SUBSTEPS, to_u8};
use super::scene_config::SceneConfig;
use rand::Rng;
use rand_distr::{Distribution, StandardNormal};
use std::f32::consts::TAU;

/// Motion blur: the instants of one frame's exposure at which the moving
/// parts are drawn and averaged, about one per 1.5 px of the tip's travel.
#[derive(Debug, Clone, Copy)]
pub(super) struct Exposure {
    /// The frame's time (the middle of the exposure).
    t: f32,
    /// The exposure time, in frames.
    e: f32,
    /// Number of instants, 1 to [`MAX_SUBSTEPS`].
    n: usize,
}

impl Exposure {
    /// The exposure of `exposure` frames centred on time `t` of `path`.
    pub(super) fn new(path: &Path, t: f32, exposure: f32) -> Exposure {
        Exposure::with_cap(path, t, exposure, MAX_SUBSTEPS)
    }

    /// [`Exposure::new`] with at most `cap` instants (1 to 32).
    pub(super) fn with_cap(path: &Path, t: f32, exposure: f32, cap: usize) -> Exposure {
        let n = if exposure > 0.0 {
            let p0 = path.at(t - 0.5 * exposure);
            let pm = path.at(t);
            let p1 = path.at(t + 0.5 * exposure);
            let dist = (pm - p0).length() + (p1 - pm).length();
            ((dist / 1.5).ceil() as usize).clamp(1, cap.clamp(1, 32))
        } else {
            1
        };
        Exposure { t, e: exposure, n }
    }

    /// The number of instants.
    pub(super) fn len(&self) -> usize {
        self.n
    }

    /// Instant `j`: the middles of `n` equal parts of the exposure.
    pub(super) fn time(&self, j: usize) -> f32 {
        if self.n == 1 {
            self.t
        } else {
            self.t + self.e * ((j as f32 + 0.5) / self.n as f32 - 0.5)
        }
    }
}

/// Brightness and white-balance gains of frame `i` of `n`, per channel.
pub(super) fn gains(config: &SceneConfig, i: usize, n: usize) -> [f32; 3] {
    let u = if n > 1 {
        i as f32 / (n - 1) as f32
    } else {
        0.0
    };
    let b = 1.0 + config.lighting_drift * libm::sinf(TAU * u);
    let w = u * u * (3.0 - 2.0 * u);
    let s = config.white_balance_shift * (1.0 - 2.0 * w);
    [b * (1.0 + s), b, b * (1.0 - s)]
}

const NOISE_BITS: u32 = 13;
const NOISE_LEN: usize = 1 << NOISE_BITS;

/// Gaussian sensor noise: a table of standard normal samples, indexed per
/// pixel and channel by a generator seeded by `(scene seed, frame index)`,
/// so frame `i` does not depend on render order.
#[derive(Debug, Clone)]
pub(super) struct SensorNoise {
    seed: u64,
    table: Vec<f32>,
}

impl SensorNoise {
    /// The noise of the scene seeded with `seed`.
    pub(super) fn new(seed: u64) -> SensorNoise {
        let mut r = rng(seed, 0x4E4F_4953);
        SensorNoise {
            seed,
            table: (0..NOISE_LEN)
                .map(|_| StandardNormal.sample(&mut r))
                .collect(),
        }
    }

    /// Applies the `gains` and the noise to frame `i`, in place: read noise
    /// of standard deviation `sigma` and, if `shot` is not 0, shot noise of
    /// variance `shot` per level of the signal (see
    /// [`SceneConfig::shot_noise`]).
    pub(super) fn apply(&self, i: usize, gains: [f32; 3], sigma: f32, shot: f32, rgba: &mut [u8]) {
        if shot == 0.0 {
            if sigma == 0.0 && gains == [1.0; 3] {
                return;
            }
            self.each_sample(i, rgba, |v, c, n| v as f32 * gains[c] + sigma * n);
        } else {
            let read = sigma * sigma;
            self.each_sample(i, rgba, |v, c, n| {
                let signal = v as f32 * gains[c];
                signal + (shot * signal.max(0.0) + read).sqrt() * n
            });
        }
    }

    /// Calls `each(k, n)` for the pixels `k` of `0..count` with three
    /// standard normal samples `n` from frame `i`'s stream (the stream
    /// [`SensorNoise::apply`] draws from).
    #[inline]
    pub(super) fn each_normal(
        &self,
        i: usize,
        count: usize,
        mut each: impl FnMut(usize, [f32; 3]),
    ) {
        let mut r = rng(self.seed, 0x1000_0000_0000 + i as u64);
        let mask = (NOISE_LEN - 1) as u64;
        let table = &self.table[..NOISE_LEN];
        let at = |bits: u64, c: usize| table[((bits >> (NOISE_BITS as usize * c)) & mask) as usize];
        for k in 0..count {
            let bits = r.next_u64();
            each(k, [at(bits, 0), at(bits, 1), at(bits, 2)]);
        }
    }

    /// Replaces each colour sample `v` of channel `c` of frame `i` by
    /// `noisy(v, c, n)`, `n` a standard normal sample.
    #[inline]
    fn each_sample(&self, i: usize, rgba: &mut [u8], noisy: impl Fn(u8, usize, f32) -> f32) {
        let mut r = rng(self.seed, 0x1000_0000_0000 + i as u64);
        let mask = (NOISE_LEN - 1) as u64;
        let table = &self.table[..NOISE_LEN];
        for px in rgba.chunks_exact_mut(4) {
            let bits = r.next_u64();
            for c in 0..3 {
                let n = table[((bits >> (NOISE_BITS as usize * c)) & mask) as usize];
                px[c] = to_u8(noisy(px[c], c, n));
            }
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The sample variance of the noise added to a flat frame of `level`.
    fn noise_variance(noise: &SensorNoise, level: u8, sigma: f32, shot: f32) -> f32 {
        let mut rgba = vec![level; 4 * 20_000];
        noise.apply(3, [1.0; 3], sigma, shot, &mut rgba);
        let d: Vec<f32> = rgba
            .chunks_exact(4)
            .flat_map(|p| p[..3].iter().map(|&v| v as f32 - level as f32))
            .collect();
        let mean = d.iter().sum::<f32>() / d.len() as f32;
        d.iter().map(|x| (x - mean) * (x - mean)).sum::<f32>() / d.len() as f32
    }

    #[test]
    fn shot_noise_grows_with_the_signal() {
        let noise = SensorNoise::new(4);
        // Read noise only: the same at every level.
        let (dark, bright) = (
            noise_variance(&noise, 40, 3.0, 0.0),
            noise_variance(&noise, 200, 3.0, 0.0),
        );
        assert!(
            (dark - 9.0).abs() < 1.0 && (bright - 9.0).abs() < 1.0,
            "{dark} {bright}"
        );
        // σ² = a·I + b.
        for level in [20u8, 100, 200] {
            let v = noise_variance(&noise, level, 2.0, 0.2);
            let want = 0.2 * level as f32 + 4.0;
            assert!((v / want - 1.0).abs() < 0.08, "{level}: {v} vs {want}");
        }
        // Without noise and gains a frame is left alone.
        let mut rgba = vec![77u8; 4 * 100];
        noise.apply(0, [1.0; 3], 0.0, 0.0, &mut rgba);
        assert!(rgba.iter().all(|&v| v == 77));
    }
}
