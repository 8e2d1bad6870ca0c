//! The colour model of Pérez, Hue, Vermaak and Gangnet (ECCV 2002), as the
//! thesis uses it (eqs. 3.11–3.13).
//!
//! * A pixel falls into one of `hue_bins × saturation_bins` hue–saturation
//!   bins (hue bins centred on their hues, bin 0 on pure red) when it is
//!   coloured enough (saturation ≥ `min_saturation` and value
//!   ≥ `min_value`), and into one of `value_bins` brightness bins otherwise
//!   (dark, grey and white pixels, whose hue means nothing).
//! * The mapping RGB → bin goes through a 32 768-entry table indexed by the top
//!   five bits of each channel ([`BinMap`]), so that the per-particle loop is a
//!   gather and an add.
//! * A window's histogram is weighted by the Epanechnikov kernel
//!   `k(r²) = 1 − r²` over the ellipse inscribed in the window ([`Kernel`]), so
//!   that pixels near the border, most often background, count least.
//! * Two histograms are compared by the Bhattacharyya coefficient
//!   `ρ = Σ √(h₀(l) h(l))`, and a window's likelihood is
//!   `exp(−λ (1 − ρ))` with λ = 20 ([`likelihood`]).

use crate::error::{Error, check_unit};
use crate::frame::{Frame, Rect};

/// Default λ of the likelihood `exp(−λ D²)` (thesis eq. 3.11).
pub const DEFAULT_LAMBDA: f32 = 20.0;

/// Bits kept per channel by the lookup table.
const LUT_BITS: u32 = 5;
const LUT_SIZE: usize = 1 << (3 * LUT_BITS);

/// How pixels are binned.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ColorConfig {
    /// Hue bins for coloured pixels (default 10).
    pub hue_bins: u8,
    /// Saturation bins for coloured pixels (default 10).
    pub saturation_bins: u8,
    /// Brightness bins for uncoloured pixels (default 10).
    pub value_bins: u8,
    /// Saturation (0–1) below which a pixel counts as uncoloured (default 0.1).
    pub min_saturation: f32,
    /// Value (0–1) below which a pixel counts as uncoloured (default 0.2).
    pub min_value: f32,
}

impl Default for ColorConfig {
    fn default() -> Self {
        ColorConfig {
            hue_bins: 10,
            saturation_bins: 10,
            value_bins: 10,
            min_saturation: 0.1,
            min_value: 0.2,
        }
    }
}

impl ColorConfig {
    /// Checks the bin counts (each 1–16, total ≤ 255) and thresholds (0–1).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first field out of range.
    pub fn validate(&self) -> Result<(), Error> {
        for (name, n) in [
            ("hueBins", self.hue_bins),
            ("saturationBins", self.saturation_bins),
            ("valueBins", self.value_bins),
        ] {
            if !(1..=16).contains(&n) {
                return Err(Error::InvalidParameter {
                    name,
                    expected: "a whole number from 1 to 16",
                    value: n.to_string(),
                });
            }
        }
        check_unit("minSaturation", self.min_saturation)?;
        check_unit("minValue", self.min_value)?;
        Ok(())
    }

    /// Total number of bins.
    pub fn bin_count(&self) -> usize {
        self.hue_bins as usize * self.saturation_bins as usize + self.value_bins as usize
    }
}

/// RGB → HSV with h in [0, 1), s and v in [0, 1].
pub fn rgb_to_hsv(r: u8, g: u8, b: u8) -> (f32, f32, f32) {
    let (r, g, b) = (r as f32 / 255.0, g as f32 / 255.0, b as f32 / 255.0);
    let max = r.max(g).max(b);
    let min = r.min(g).min(b);
    let delta = max - min;
    let v = max;
    let s = if max > 0.0 { delta / max } else { 0.0 };
    let h = if delta <= 0.0 {
        0.0
    } else if max == r {
        ((g - b) / delta).rem_euclid(6.0) / 6.0
    } else if max == g {
        ((b - r) / delta + 2.0) / 6.0
    } else {
        ((r - g) / delta + 4.0) / 6.0
    };
    (h.min(0.999_999), s, v)
}

/// The 15-bit colour (the top five bits of R, G and B, R highest) of a pixel
/// read as the little-endian word `R | G << 8 | B << 16 | A << 24`: the
/// index of [`BinMap`]'s table.
#[inline(always)]
pub fn colour_of_word(v: u32) -> usize {
    (((v & 0xf8) << 7) | ((v >> 6) & 0x3e0) | ((v >> 19) & 0x1f)) as usize
}

/// The pixel → bin table.
#[derive(Debug, Clone)]
pub struct BinMap {
    /// A fixed-size table, so that indexing it needs no bounds check.
    lut: Box<[u8; LUT_SIZE]>,
    config: ColorConfig,
}

impl BinMap {
    /// Builds the table for `config` (32 768 HSV conversions, once).
    ///
    /// # Errors
    ///
    /// [`ColorConfig::validate`]'s.
    pub fn new(config: ColorConfig) -> Result<Self, Error> {
        config.validate()?;
        let mut lut = Box::new([0u8; LUT_SIZE]);
        let half = 1u8 << (7 - LUT_BITS);
        for (i, slot) in lut.iter_mut().enumerate() {
            let q = |shift: u32| (((i >> shift) & 31) as u8) << (8 - LUT_BITS) | half;
            let (r, g, b) = (q(2 * LUT_BITS), q(LUT_BITS), q(0));
            *slot = Self::bin_of(&config, r, g, b);
        }
        Ok(BinMap { lut, config })
    }

    fn bin_of(c: &ColorConfig, r: u8, g: u8, b: u8) -> u8 {
        let (h, s, v) = rgb_to_hsv(r, g, b);
        let hs = c.hue_bins as usize * c.saturation_bins as usize;
        if s >= c.min_saturation && v >= c.min_value {
            // Bins are centred on their hues, so that bin 0 is centred on
            // pure red: the marker's colour does not straddle the wrap-around
            // of hue at 0, where a slight shift of white balance would move
            // it from the last bin to the first.
            let centred = (h + 0.5 / c.hue_bins as f32).fract();
            let hb = ((centred * c.hue_bins as f32) as usize).min(c.hue_bins as usize - 1);
            let sb = ((s * c.saturation_bins as f32) as usize).min(c.saturation_bins as usize - 1);
            (hb * c.saturation_bins as usize + sb) as u8
        } else {
            let vb = ((v * c.value_bins as f32) as usize).min(c.value_bins as usize - 1);
            (hs + vb) as u8
        }
    }

    /// The bin of an RGB colour.
    #[inline(always)]
    pub fn bin(&self, r: u8, g: u8, b: u8) -> usize {
        let i = ((r as usize >> 3) << 10) | ((g as usize >> 3) << 5) | (b as usize >> 3);
        // The table has 2^15 entries and i < 2^15.
        self.lut[i & (LUT_SIZE - 1)] as usize
    }

    /// The bin of a pixel read as a little-endian word `R | G << 8 | B << 16
    /// | A << 24` (one load instead of three).
    #[inline(always)]
    pub fn bin_of_word(&self, v: u32) -> u8 {
        self.lut[colour_of_word(v)]
    }

    /// Number of bins.
    pub fn bin_count(&self) -> usize {
        self.config.bin_count()
    }

    /// The configuration the table was built for.
    pub fn config(&self) -> &ColorConfig {
        &self.config
    }
}

/// Most pixels a window's histogram is built from. Larger windows (a
/// camera of higher resolution sees the same tape larger) are sampled on a
/// regular grid with a step of 2, 3, … pixels, so that the cost of a
/// particle does not grow with the camera's resolution.
pub const MAX_SAMPLES: u32 = 400;

/// Most pixels a particle's window is sampled at (see
/// [`Kernel::with_max_samples`]): the particles only need to find the
/// marker's basin, which the refinement and the ρ at the estimate (with
/// [`MAX_SAMPLES`]) then judge at full precision. The particles' windows
/// are most of a frame's cost. Tune split, seeds 1–5, default tracker,
/// mean of the rows (px / % off): 400 → 0.671 / 0.14; 200 → 0.680 / 0.17;
/// 100 → 0.694 / 0.19 (the difference is "scribble/jpeg" at 1280×720:
/// 1.95 / 0.6, 2.01 / 0.9, 2.14 / 1.0).
pub const PARTICLE_SAMPLES: u32 = 200;

/// Epanechnikov kernel weights over a fixed `width × height` window:
/// `k = 1 − r²`, with `r` the distance from the window centre normalised so
/// that the ellipse touching the outside of the border pixels has `r = 1`.
///
/// The weights sit on a grid of sample pixels: every pixel when the window
/// has at most [`MAX_SAMPLES`] of them, else every `step`-th pixel in both
/// directions, the grid centred in the window.
///
/// ```
/// use finger_mouse::tracking::color::Kernel;
/// assert_eq!(Kernel::new(18, 18).step(), 1);
/// let k = Kernel::new(36, 36);
/// assert_eq!((k.step(), k.samples_x(), k.samples_y()), (2, 18, 18));
/// ```
#[derive(Debug, Clone)]
pub struct Kernel {
    width: u32,
    height: u32,
    step: u32,
    samples_x: u32,
    samples_y: u32,
    origin: (u32, u32),
    weights: Vec<f32>,
    /// Per sample row, the columns `a..b` whose weight is above 0 (the
    /// ellipse's chord): the samples outside it add nothing.
    spans: Vec<(u32, u32)>,
    /// Per sample row, the running sums of its weights (`samples_x + 1`
    /// each): the weight of any run of a row's samples in one subtraction.
    prefix: Vec<f32>,
    sum: f32,
}

impl Kernel {
    /// The kernel for a window of the given size (each side ≥ 1), sampled
    /// at most [`MAX_SAMPLES`] times.
    pub fn new(width: u32, height: u32) -> Self {
        Self::with_max_samples(width, height, MAX_SAMPLES)
    }

    /// The kernel for a window of the given size (each side ≥ 1), on the
    /// finest grid of at most `max_samples` samples (at least one).
    ///
    /// ```
    /// use finger_mouse::tracking::color::Kernel;
    /// let k = Kernel::with_max_samples(18, 18, 100);
    /// assert_eq!((k.step(), k.samples_x(), k.samples_y()), (2, 9, 9));
    /// ```
    pub fn with_max_samples(width: u32, height: u32, max_samples: u32) -> Self {
        let (w, h) = (width.max(1), height.max(1));
        let mut step = 1u32;
        while w.div_ceil(step) as u64 * h.div_ceil(step) as u64 > max_samples.max(1) as u64 {
            step += 1;
        }
        let (samples_x, samples_y) = (w.div_ceil(step), h.div_ceil(step));
        // Centre the grid: the same margin left and right (within a pixel).
        let origin = (
            (w - 1 - (samples_x - 1) * step) / 2,
            (h - 1 - (samples_y - 1) * step) / 2,
        );
        let ((cx, hx), (cy, hy)) = kernel_axes(w, h);
        let mut weights = Vec::with_capacity((samples_x * samples_y) as usize);
        for j in 0..samples_y {
            for i in 0..samples_x {
                let dx = ((origin.0 + i * step) as f32 - cx) / hx;
                let dy = ((origin.1 + j * step) as f32 - cy) / hy;
                weights.push((1.0 - dx * dx - dy * dy).max(0.0));
            }
        }
        let sum = weights.iter().sum();
        let rows = weights.chunks_exact(samples_x as usize);
        let spans = rows
            .clone()
            .map(|row| {
                let a = row.iter().position(|&k| k > 0.0).unwrap_or(0);
                let b = row.iter().rposition(|&k| k > 0.0).map_or(0, |b| b + 1);
                (a as u32, b.max(a) as u32)
            })
            .collect();
        let mut prefix = Vec::with_capacity(weights.len() + samples_y as usize);
        for row in rows {
            let mut run = 0.0f32;
            prefix.push(run);
            for &k in row {
                run += k;
                prefix.push(run);
            }
        }
        Kernel {
            width: w,
            height: h,
            step,
            samples_x,
            samples_y,
            origin,
            weights,
            spans,
            prefix,
            sum,
        }
    }

    /// Window width.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Window height.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Pixels between two samples (1: every pixel).
    pub fn step(&self) -> u32 {
        self.step
    }

    /// Sample columns.
    pub fn samples_x(&self) -> u32 {
        self.samples_x
    }

    /// Sample rows.
    pub fn samples_y(&self) -> u32 {
        self.samples_y
    }

    /// The weight of each sample, row-major over the sample grid.
    pub fn weights(&self) -> &[f32] {
        &self.weights
    }

    /// The pixel of sample `(i, j)`, relative to the window's top-left pixel.
    #[inline]
    pub fn sample_pixel(&self, i: u32, j: u32) -> (u32, u32) {
        (self.origin.0 + i * self.step, self.origin.1 + j * self.step)
    }

    /// Sum of all weights.
    pub fn sum(&self) -> f32 {
        self.sum
    }

    /// The samples of the window at `(x0, y0)` that fall inside the
    /// readable bounds of `frame`: sample columns `ia..ib`, rows `ja..jb`.
    #[inline]
    fn visible(&self, x0: i32, y0: i32, frame: &Frame) -> (u32, u32, u32, u32) {
        let range = |start: i32, origin: u32, n: u32, lo_px: u32, hi_px: u32| {
            let s = self.step as i64;
            // Relative to the first readable pixel.
            let first = start as i64 + origin as i64 - lo_px as i64;
            let limit = hi_px as i64 - lo_px as i64;
            // Smallest i with first + i·s ≥ 0, and one past the largest with
            // first + i·s ≤ limit − 1.
            let lo = if first >= 0 { 0 } else { (-first + s - 1) / s };
            let hi = if first > limit - 1 {
                0
            } else {
                ((limit - 1 - first) / s + 1).min(n as i64)
            };
            (lo.clamp(0, n as i64) as u32, hi.max(0) as u32)
        };
        let (bx0, bx1, by0, by1) = frame.readable_span();
        let (ia, ib) = range(x0, self.origin.0, self.samples_x, bx0, bx1);
        let (ja, jb) = range(y0, self.origin.1, self.samples_y, by0, by1);
        (ia, ib, ja, jb)
    }

    /// Of sample row `j`'s visible columns `ia..ib`, those of weight above
    /// 0, and their total weight.
    #[inline]
    fn row_span(&self, j: u32, ia: u32, ib: u32) -> (u32, u32, f32) {
        let (a, b) = self.spans[j as usize];
        let (a, b) = (a.max(ia), b.min(ib));
        if a >= b {
            return (a, a, 0.0);
        }
        let p = &self.prefix[(j * (self.samples_x + 1)) as usize..];
        (a, b, p[b as usize] - p[a as usize])
    }
}

/// Accumulates the kernel-weighted histogram of the window whose top-left
/// pixel is `(x0, y0)` into `out` (cleared first, normalised to sum 1).
/// Pixels outside the frame's readable bounds are skipped and the rest
/// renormalised. Returns the fraction of the kernel's weight that fell inside
/// them (0 when the window is wholly outside, in which case `out` is all
/// zeros).
pub fn window_histogram_mut(
    frame: &Frame,
    x0: i32,
    y0: i32,
    kernel: &Kernel,
    bins: &BinMap,
    out: &mut [f32],
) -> f32 {
    out.fill(0.0);
    let (ia, ib, ja, jb) = kernel.visible(x0, y0, frame);
    if ia >= ib || ja >= jb {
        return 0.0;
    }
    let nbins = out.len();
    let mut total = 0.0f32;
    for j in ja..jb {
        let (px0, py) = kernel.sample_pixel(ia, j);
        let row = frame.row((y0 + py as i32) as u32);
        let krow = &kernel.weights[(j * kernel.samples_x) as usize..][..kernel.samples_x as usize];
        let mut x = (x0 + px0 as i32) as usize;
        for &k in &krow[ia as usize..ib as usize] {
            let p = &row[x * 4..x * 4 + 3];
            let b = bins.bin(p[0], p[1], p[2]);
            if b < nbins {
                out[b] += k;
            }
            total += k;
            x += kernel.step as usize;
        }
    }
    if total > 0.0 {
        let inv = 1.0 / total;
        for v in out.iter_mut() {
            *v *= inv;
        }
    }
    total / kernel.sum
}

/// A normalised colour histogram.
#[derive(Debug, Clone, PartialEq)]
pub struct Histogram {
    bins: Vec<f32>,
}

impl Histogram {
    /// The kernel-weighted histogram of `window` (top-left `(x0, y0)`).
    ///
    /// ```
    /// use finger_mouse::tracking::color::{BinMap, ColorConfig, Histogram, Kernel};
    /// use finger_mouse::Frame;
    /// let pixels: Vec<u8> = (0..8 * 8).flat_map(|_| [200, 30, 30, 255]).collect();
    /// let frame = Frame::new(&pixels, 8, 8).unwrap();
    /// let bins = BinMap::new(ColorConfig::default()).unwrap();
    /// let h = Histogram::of_window(&frame, 2, 2, &Kernel::new(4, 4), &bins);
    /// assert!((h.bins().iter().sum::<f32>() - 1.0).abs() < 1e-5);
    /// assert!((h.bhattacharyya(&h) - 1.0).abs() < 1e-5);
    /// ```
    pub fn of_window(frame: &Frame, x0: i32, y0: i32, kernel: &Kernel, bins: &BinMap) -> Self {
        let mut h = vec![0.0; bins.bin_count()];
        window_histogram_mut(frame, x0, y0, kernel, bins, &mut h);
        Histogram { bins: h }
    }

    /// A histogram from raw bin values, normalised to sum 1 (all zeros stay
    /// zeros).
    pub fn from_bins(mut bins: Vec<f32>) -> Self {
        let s: f32 = bins.iter().filter(|v| v.is_finite() && **v > 0.0).sum();
        for v in bins.iter_mut() {
            *v = if v.is_finite() && *v > 0.0 && s > 0.0 {
                *v / s
            } else {
                0.0
            };
        }
        Histogram { bins }
    }

    /// The bin values (sum 1, or all 0).
    pub fn bins(&self) -> &[f32] {
        &self.bins
    }

    /// The Bhattacharyya coefficient `Σ √(p q)` (0–1).
    pub fn bhattacharyya(&self, other: &Histogram) -> f32 {
        bhattacharyya(&self.bins, &other.bins)
    }
}

/// The Bhattacharyya coefficient `Σ √(p(l) q(l))` of two normalised
/// histograms (eq. 3.13).
pub fn bhattacharyya(p: &[f32], q: &[f32]) -> f32 {
    p.iter()
        .zip(q)
        .map(|(a, b)| (a * b).max(0.0).sqrt())
        .sum::<f32>()
        .min(1.0)
}

/// The likelihood `exp(−λ (1 − ρ))` of a window whose Bhattacharyya
/// coefficient with the reference is `rho` (eqs. 3.11–3.12).
pub fn likelihood(rho: f32, lambda: f32) -> f32 {
    libm::expf(-lambda * (1.0 - rho))
}

/// Slots of scratch space [`Reference::rho_of_window`] needs: four partial
/// histograms of 256 bins (a bin is a byte).
pub const RHO_SCRATCH: usize = 4 * 256;

/// The four interleaved partial histograms of [`Reference::rho_of_window`]
/// (so that runs of pixels of one colour do not wait on each other's adds),
/// indexed by the bin's byte.
struct Partials<'a> {
    h: [&'a mut [f32; 256]; 4],
}

/// The little-endian word of the 4 bytes at `p[at..]`.
#[inline(always)]
fn word(p: &[u8], at: usize) -> u32 {
    let b: [u8; 4] = p[at..at + 4].try_into().unwrap_or([0; 4]);
    u32::from_le_bytes(b)
}

impl<'a> Partials<'a> {
    /// The four partial histograms in `scratch` ([`RHO_SCRATCH`] slots),
    /// their first `bins` slots cleared (a bin map of `bins` bins writes no
    /// other); `None` when it is too short.
    fn cleared(scratch: &'a mut [f32], bins: usize) -> Option<[&'a mut [f32; 256]; 4]> {
        let (h0, rest) = scratch.split_first_chunk_mut::<256>()?;
        let (h1, rest) = rest.split_first_chunk_mut::<256>()?;
        let (h2, rest) = rest.split_first_chunk_mut::<256>()?;
        let (h3, _) = rest.split_first_chunk_mut::<256>()?;
        let mut h = [h0, h1, h2, h3];
        for h in h.iter_mut() {
            h[..bins.min(256)].fill(0.0);
        }
        Some(h)
    }

    /// ρ between `reference` and the sum of the partial histograms, whose
    /// weights total `total`.
    fn rho(&self, reference: &Reference, total: f32) -> f32 {
        let [h0, h1, h2, h3] = &self.h;
        let mut s = 0.0f32;
        for &(i, sq) in &reference.support {
            let i = i & 255;
            let v = (h0[i] + h1[i]) + (h2[i] + h3[i]);
            // An empty bin adds nothing: no square root for it.
            if v > 0.0 {
                s += sq * v.sqrt();
            }
        }
        (s / total.sqrt()).min(1.0)
    }

    /// Adds four samples, of bins `b` and weights `k`, one to each partial
    /// histogram.
    #[inline(always)]
    fn add4(&mut self, b: [u8; 4], k: &[f32]) {
        for ((h, b), &k) in self.h.iter_mut().zip(b).zip(k) {
            h[b as usize] += k;
        }
    }

    /// Adds a row of samples `step` bytes apart (4: every pixel): `px` the
    /// row's RGBA bytes from the first sample, `kk` the samples' weights.
    /// Four samples at a time.
    #[inline(always)]
    fn add_row(&mut self, px: &[u8], kk: &[f32], step: usize, bins: &BinMap) {
        let mut kq = kk.chunks_exact(4);
        let mut at = 0usize;
        let (a1, a2, a3) = (step, 2 * step, 3 * step);
        for k in &mut kq {
            if px.len() < at + a3 + 4 {
                break;
            }
            let b = [
                bins.bin_of_word(word(px, at)),
                bins.bin_of_word(word(px, at + a1)),
                bins.bin_of_word(word(px, at + a2)),
                bins.bin_of_word(word(px, at + a3)),
            ];
            self.add4(b, k);
            at += 4 * step;
        }
        for &k in kq.remainder() {
            if px.len() < at + 4 {
                break;
            }
            self.h[0][bins.bin_of_word(word(px, at)) as usize] += k;
            at += step;
        }
    }
    /// Adds samples of bins `b` and kernel weights `e − dx2[i]` (those
    /// above 0), four at a time, and returns their total weight.
    #[inline(always)]
    fn add_lattice_row(&mut self, b: &[u8], dx2: &[f32], e: f32) -> f32 {
        let mut total = [0.0f32; 4];
        let mut bq = b.chunks_exact(4);
        let mut dq = dx2.chunks_exact(4);
        for (b, d) in (&mut bq).zip(&mut dq) {
            for (((h, &b), &d), t) in self.h.iter_mut().zip(b).zip(d).zip(total.iter_mut()) {
                let k = (e - d).max(0.0);
                h[b as usize] += k;
                *t += k;
            }
        }
        for (&b, &d) in bq.remainder().iter().zip(dq.remainder()) {
            let k = (e - d).max(0.0);
            self.h[0][b as usize] += k;
            total[0] += k;
        }
        (total[0] + total[1]) + (total[2] + total[3])
    }
}

/// The bins of a frame's pixels on the lattice of every `step`-th column
/// and row of the frame (pixels whose coordinates are multiples of
/// `step`), over a box, looked up once per frame ([`LatticeBins::fill`]);
/// and ρ of windows sampled at the lattice's pixels inside them
/// ([`LatticeBins::rho`]). The particles' windows all sample the same
/// pixels, so that a frame's pixels are binned once for all of them and
/// they read one row in `step` of the frame. Its tables are sized at
/// construction: filling and comparing allocate nothing.
#[derive(Debug, Clone)]
pub struct LatticeBins {
    step: u32,
    window: (u32, u32),
    /// The lattice columns `c0..c0 + cols` and rows `r0..r0 + rows` filled
    /// (frame pixel `(c · step, r · step)`).
    c0: u32,
    r0: u32,
    cols: u32,
    rows: u32,
    bins: Vec<u8>,
    /// Per lattice column of a window, its kernel term `dx²`.
    dx2: Vec<f32>,
    /// The bins of one row of a window outside the filled box.
    row: Vec<u8>,
}

impl LatticeBins {
    /// The lattice of every `step`-th pixel (at least 1) of a `width ×
    /// height` frame, for windows of `window` pixels.
    pub fn new(width: u32, height: u32, window: (u32, u32), step: u32) -> Self {
        let step = step.max(1);
        let cells = width.div_ceil(step) as usize * height.div_ceil(step) as usize;
        let columns = window.0.div_ceil(step) as usize + 1;
        LatticeBins {
            step,
            window,
            c0: 0,
            r0: 0,
            cols: 0,
            rows: 0,
            bins: vec![0; cells],
            dx2: vec![0.0; columns],
            row: vec![0; columns],
        }
    }

    /// Pixels between two lattice pixels.
    pub fn step(&self) -> u32 {
        self.step
    }

    /// Bins the lattice's pixels in `area` of `frame` (clipped to its
    /// readable bounds), unless they are more than `limit`: then nothing
    /// is filled, and [`rho`](Self::rho) bins every pixel it reads itself.
    pub fn fill(&mut self, frame: &Frame, area: Rect, bins: &BinMap, limit: usize) {
        self.cols = 0;
        self.rows = 0;
        let a = area.intersection(&frame.bounds());
        if a.width == 0 || a.height == 0 {
            return;
        }
        let s = self.step;
        let (c0, c1) = ((a.x as u32).div_ceil(s), (a.x as u32 + a.width).div_ceil(s));
        let (r0, r1) = (
            (a.y as u32).div_ceil(s),
            (a.y as u32 + a.height).div_ceil(s),
        );
        let (cols, rows) = (c1.saturating_sub(c0), r1.saturating_sub(r0));
        let cells = cols as usize * rows as usize;
        if cells == 0 || cells > limit || cells > self.bins.len() {
            return;
        }
        for (r, out) in (r0..r1).zip(self.bins.chunks_exact_mut(cols as usize)) {
            let px = &frame.row(r * s)[(c0 * s) as usize * 4..];
            let step = s as usize * 4;
            for (k, b) in out.iter_mut().enumerate() {
                *b = bins.bin_of_word(word(px, k * step));
            }
        }
        (self.c0, self.r0, self.cols, self.rows) = (c0, r0, cols, rows);
    }

    /// ρ between `reference` and the window of `frame` whose top-left pixel
    /// is `(x0, y0)`, sampled at the lattice's pixels inside the window and
    /// the frame's readable bounds, each weighted by the Epanechnikov
    /// kernel of the window ([`Kernel`]'s `1 − r²`). Returns `(ρ, fraction
    /// of the kernel's weight on the window's lattice pixels inside the
    /// bounds)`; ρ is 0 when nothing is inside. `scratch` needs
    /// [`RHO_SCRATCH`] slots.
    pub fn rho(
        &mut self,
        reference: &Reference,
        frame: &Frame,
        x0: i32,
        y0: i32,
        bins: &BinMap,
        scratch: &mut [f32],
    ) -> (f32, f32) {
        let Some(h) = Partials::cleared(scratch, bins.bin_count()) else {
            return (0.0, 0.0);
        };
        let mut partial = Partials { h };
        let s = self.step as i64;
        let (w, h) = (self.window.0 as i64, self.window.1 as i64);
        let (bx0, bx1, by0, by1) = frame.readable_span();
        // The lattice columns and rows of the window inside the bounds.
        let (xa, xb) = ((x0 as i64).max(bx0 as i64), (x0 as i64 + w).min(bx1 as i64));
        let (ya, yb) = ((y0 as i64).max(by0 as i64), (y0 as i64 + h).min(by1 as i64));
        let (ca, cb) = (div_ceil(xa, s), div_ceil(xb, s));
        let (ra, rb) = (div_ceil(ya, s), div_ceil(yb, s));
        let n = (cb - ca).clamp(0, self.dx2.len() as i64) as usize;
        if n == 0 || rb <= ra {
            return (0.0, 0.0);
        }
        let ((cx, hx), (cy, hy)) = kernel_axes(self.window.0, self.window.1);
        let dx2 = &mut self.dx2[..n];
        for (i, d) in dx2.iter_mut().enumerate() {
            let dx = ((ca + i as i64) * s - x0 as i64) as f32 - cx;
            *d = (dx / hx) * (dx / hx);
        }
        let filled = ca >= self.c0 as i64
            && cb <= (self.c0 + self.cols) as i64
            && ra >= self.r0 as i64
            && rb <= (self.r0 + self.rows) as i64;
        let mut total = 0.0f32;
        for r in ra..rb {
            let dy = (r * s - y0 as i64) as f32 - cy;
            let e = 1.0 - (dy / hy) * (dy / hy);
            if e <= 0.0 {
                continue;
            }
            let row: &[u8] = if filled {
                let at = (r as usize - self.r0 as usize) * self.cols as usize
                    + (ca as usize - self.c0 as usize);
                &self.bins[at..at + n]
            } else {
                let px = &frame.row((r * s) as u32)[(ca * s) as usize * 4..];
                for (k, b) in self.row[..n].iter_mut().enumerate() {
                    *b = bins.bin_of_word(word(px, k * s as usize * 4));
                }
                &self.row[..n]
            };
            total += partial.add_lattice_row(row, &self.dx2[..n], e);
        }
        if total <= 0.0 {
            return (0.0, 0.0);
        }
        let clipped = xa > x0 as i64 || xb < x0 as i64 + w || ya > y0 as i64 || yb < y0 as i64 + h;
        let inside = if clipped {
            total / self.kernel_sum(x0, y0)
        } else {
            1.0
        };
        (partial.rho(reference, total), inside)
    }

    /// The kernel's weight on all the lattice pixels of the window whose
    /// top-left pixel is `(x0, y0)`, in the frame or not.
    fn kernel_sum(&self, x0: i32, y0: i32) -> f32 {
        let s = self.step as i64;
        let (w, h) = (self.window.0 as i64, self.window.1 as i64);
        let ((cx, hx), (cy, hy)) = kernel_axes(self.window.0, self.window.1);
        let (x0, y0) = (x0 as i64, y0 as i64);
        let mut sum = 0.0f32;
        for r in div_ceil(y0, s)..div_ceil(y0 + h, s) {
            let dy = (r * s - y0) as f32 - cy;
            let e = 1.0 - (dy / hy) * (dy / hy);
            for c in div_ceil(x0, s)..div_ceil(x0 + w, s) {
                let dx = (c * s - x0) as f32 - cx;
                sum += (e - (dx / hx) * (dx / hx)).max(0.0);
            }
        }
        sum
    }
}

/// The Epanechnikov kernel's centre and radius along each axis of a `w ×
/// h` window, `((cx, rx), (cy, ry))`: the window's pixel `(i, j)` lies at
/// `((i − cx)/rx, (j − cy)/ry)` in the unit disc's terms, and weighs
/// `1 − ` its squared distance.
fn kernel_axes(w: u32, h: u32) -> ((f32, f32), (f32, f32)) {
    let axis = |n: u32| ((n as f32 - 1.0) * 0.5, n as f32 * 0.5 + 0.5);
    (axis(w), axis(h))
}

/// `⌈a / b⌉` for `b > 0`.
#[inline]
fn div_ceil(a: i64, b: i64) -> i64 {
    -((-a).div_euclid(b))
}

/// The reference model h₀ kept in the form the per-particle loop wants: the
/// indices of its non-empty bins and their square roots, so that
/// `ρ = Σ √h₀(l) · √h(l)` runs over those bins only.
#[derive(Debug, Clone)]
pub struct Reference {
    histogram: Vec<f32>,
    support: Vec<(usize, f32)>,
}

impl Reference {
    /// From a normalised histogram.
    ///
    /// # Errors
    ///
    /// [`Error::EmptyReference`] when no bin is above zero (the window
    /// showed nothing to track).
    pub fn new(histogram: Vec<f32>) -> Result<Self, Error> {
        let mut r = Reference {
            support: Vec::with_capacity(histogram.len()),
            histogram,
        };
        r.refresh();
        if r.support.is_empty() {
            return Err(Error::EmptyReference);
        }
        Ok(r)
    }

    fn refresh(&mut self) {
        self.support.clear();
        for (i, &v) in self.histogram.iter().enumerate() {
            if v > 0.0 {
                self.support.push((i, v.sqrt()));
            }
        }
    }

    /// The histogram h₀.
    pub fn histogram(&self) -> &[f32] {
        &self.histogram
    }

    /// ρ between h₀ and `h`.
    #[inline]
    pub fn rho(&self, h: &[f32]) -> f32 {
        let mut s = 0.0f32;
        for &(i, sq) in &self.support {
            // `h` has the reference's length: both come from the same BinMap.
            if let Some(&v) = h.get(i) {
                s += sq * v.sqrt();
            }
        }
        s.min(1.0)
    }

    /// ρ between h₀ and the kernel-weighted histogram of the window whose
    /// top-left pixel is `(x0, y0)`, without normalising or even forming the
    /// whole histogram: the window is accumulated into four interleaved
    /// partial histograms (so that runs of pixels of one colour do not wait
    /// on each other's adds), and only h₀'s non-empty bins are summed. Pixels
    /// outside the frame's readable bounds are skipped and the rest
    /// renormalised. `scratch`
    /// needs [`RHO_SCRATCH`] slots. Returns `(ρ, fraction of the kernel's
    /// weight inside the frame)`; ρ is 0 when nothing is inside.
    pub fn rho_of_window(
        &self,
        frame: &Frame,
        x0: i32,
        y0: i32,
        kernel: &Kernel,
        bins: &BinMap,
        scratch: &mut [f32],
    ) -> (f32, f32) {
        let Some(h) = Partials::cleared(scratch, bins.bin_count()) else {
            return (0.0, 0.0);
        };
        let mut partial = Partials { h };
        let (ia, ib, ja, jb) = kernel.visible(x0, y0, frame);
        let step = kernel.step as usize * 4;
        let mut total = 0.0f32;
        for j in ja..jb {
            let (a, b, weight) = kernel.row_span(j, ia, ib);
            if a >= b {
                continue;
            }
            total += weight;
            let (px0, py) = kernel.sample_pixel(a, j);
            let row = frame.row((y0 + py as i32) as u32);
            let k0 = (j * kernel.samples_x + a) as usize;
            let kk = &kernel.weights[k0..k0 + (b - a) as usize];
            let start = (x0 + px0 as i32) as usize * 4;
            let px = &row[start..start + (kk.len() - 1) * step + 4];
            partial.add_row(px, kk, step, bins);
        }
        if total <= 0.0 {
            return (0.0, 0.0);
        }
        (partial.rho(self, total), total / kernel.sum)
    }

    /// Blends `h` into the reference on the selected bins only, keeping
    /// their total mass: `h₀(u) ← (1 − rate) h₀(u) + rate · m₀/m · h(u)` for
    /// each selected `u`, where `m₀` and `m` are the selected bins' masses in
    /// `h₀` and `h` (after Nummiaro, Koller-Meier and Van Gool 2003, who
    /// blend every bin). The other bins keep their value. Nothing changes
    /// when `h` has no mass on the selected bins. No allocation.
    ///
    /// ```
    /// use finger_mouse::tracking::color::Reference;
    /// let mut r = Reference::new(vec![0.5, 0.3, 0.2]).unwrap();
    /// // The window shows bin 1 where the model had bin 0; bin 2 is not selected.
    /// r.blend_where(&[0.0, 0.6, 0.4], 0.5, |u| u < 2);
    /// let h = r.histogram();
    /// assert!((h[0] - 0.25).abs() < 1e-6 && (h[1] - 0.55).abs() < 1e-6 && (h[2] - 0.2).abs() < 1e-6);
    /// ```
    pub fn blend_where(&mut self, h: &[f32], rate: f32, selected: impl Fn(usize) -> bool) {
        let rate = rate.clamp(0.0, 1.0);
        let (mut m0, mut m) = (0.0f32, 0.0f32);
        for (u, (&a, &b)) in self.histogram.iter().zip(h).enumerate() {
            if selected(u) {
                m0 += a;
                m += b;
            }
        }
        if m.is_nan() || m <= 0.0 {
            return;
        }
        let scale = m0 / m;
        for (u, (a, &b)) in self.histogram.iter_mut().zip(h).enumerate() {
            if selected(u) {
                *a = (1.0 - rate) * *a + rate * scale * b;
            }
        }
        self.refresh();
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    /// The size of [`textured`]'s frame.
    const TEXTURED: (u32, u32) = (40, 30);

    /// A textured frame of [`TEXTURED`] size: every pixel a different
    /// colour.
    fn textured() -> Vec<u8> {
        let (w, h) = TEXTURED;
        (0..w * h)
            .flat_map(|i| {
                let (x, y) = (i % w, i / w);
                [(x * 6) as u8, (y * 8) as u8, ((x * y) % 256) as u8, 255]
            })
            .collect()
    }

    fn solid(w: u32, h: u32, rgb: [u8; 3]) -> Vec<u8> {
        (0..w * h)
            .flat_map(|_| [rgb[0], rgb[1], rgb[2], 255])
            .collect()
    }

    #[test]
    fn hsv_of_primaries() {
        assert_eq!(rgb_to_hsv(255, 0, 0), (0.0, 1.0, 1.0));
        let (h, s, v) = rgb_to_hsv(0, 255, 0);
        assert!((h - 1.0 / 3.0).abs() < 1e-6 && s == 1.0 && v == 1.0);
        assert_eq!(rgb_to_hsv(128, 128, 128).1, 0.0);
    }

    #[test]
    fn grey_goes_to_value_bins_and_red_to_hue_bins() {
        let c = ColorConfig::default();
        let m = BinMap::new(c).unwrap();
        assert!(m.bin(128, 128, 128) >= 100);
        assert!(m.bin(20, 20, 20) >= 100);
        assert!(m.bin(220, 20, 30) < 100);
        assert_ne!(m.bin(220, 20, 30), m.bin(20, 220, 30));
    }

    #[test]
    fn histogram_sums_to_one_and_rho_of_itself_is_one() {
        let mut px = solid(20, 20, [230, 220, 200]);
        for y in 5..15 {
            for x in 5..15 {
                let i = (y * 20 + x) * 4;
                px[i..i + 3].copy_from_slice(&[200, 20, 30]);
            }
        }
        let f = Frame::new(&px, 20, 20).unwrap();
        let m = BinMap::new(ColorConfig::default()).unwrap();
        let k = Kernel::new(12, 12);
        let h = Histogram::of_window(&f, 4, 4, &k, &m);
        assert!((h.bins().iter().sum::<f32>() - 1.0).abs() < 1e-5);
        assert!((h.bhattacharyya(&h) - 1.0).abs() < 1e-5);
        let r = Reference::new(h.bins().to_vec()).unwrap();
        assert!((r.rho(h.bins()) - 1.0).abs() < 1e-5);
        // A window on the desk alone is far from it.
        let g = Histogram::of_window(&f, 0, 0, &Kernel::new(4, 4), &m);
        assert!(r.rho(g.bins()) < 0.5);
    }

    #[test]
    fn rho_of_window_matches_the_histogram_route() {
        let (w, h) = TEXTURED;
        let px = textured();
        let f = Frame::new(&px, w, h).unwrap();
        let m = BinMap::new(ColorConfig::default()).unwrap();
        for (kw, kh) in [(7u32, 5u32), (18, 18), (3, 3), (25, 22)] {
            let k = Kernel::new(kw, kh);
            let r =
                Reference::new(Histogram::of_window(&f, 10, 8, &k, &m).bins().to_vec()).unwrap();
            let mut scratch = vec![0.0; RHO_SCRATCH];
            let mut hist = vec![0.0; m.bin_count()];
            for (x0, y0) in [(10, 8), (12, 9), (-3, -2), (35, 26), (0, 0)] {
                let inside = window_histogram_mut(&f, x0, y0, &k, &m, &mut hist);
                let (rho, frac) = r.rho_of_window(&f, x0, y0, &k, &m, &mut scratch);
                assert!((rho - r.rho(&hist)).abs() < 1e-4, "{kw}x{kh} at {x0},{y0}");
                assert!((frac - inside).abs() < 1e-5);
            }
            assert_eq!(
                r.rho_of_window(&f, 100, 100, &k, &m, &mut scratch),
                (0.0, 0.0)
            );
        }
    }

    #[test]
    fn lattice_bins_give_the_same_rho_filled_or_not() {
        let (w, h) = TEXTURED;
        let px = textured();
        let f = Frame::new(&px, w, h).unwrap();
        let m = BinMap::new(ColorConfig::default()).unwrap();
        let k = Kernel::new(12, 10);
        let r = Reference::new(Histogram::of_window(&f, 10, 8, &k, &m).bins().to_vec()).unwrap();
        let mut scratch = vec![0.0; RHO_SCRATCH];
        for step in [1u32, 2, 3] {
            let mut filled = LatticeBins::new(w, h, (12, 10), step);
            filled.fill(&f, Rect::new(-5, -5, 60, 50), &m, usize::MAX);
            let mut direct = LatticeBins::new(w, h, (12, 10), step);
            for (x0, y0) in [(10, 8), (11, 9), (-3, -2), (33, 25), (0, 0), (60, 60)] {
                let a = filled.rho(&r, &f, x0, y0, &m, &mut scratch);
                let b = direct.rho(&r, &f, x0, y0, &m, &mut scratch);
                assert_eq!(a, b, "step {step} at {x0},{y0}");
                assert!((0.0..=1.0).contains(&a.0) && (0.0..=1.0).contains(&a.1));
            }
            // Inside the frame all the kernel's weight counts; a clipped
            // window keeps a part of it; every pixel is the dense route.
            assert_eq!(filled.rho(&r, &f, 10, 8, &m, &mut scratch).1, 1.0);
            let (_, part) = filled.rho(&r, &f, -8, 8, &m, &mut scratch);
            assert!(part > 0.0 && part < 0.5, "{part}");
            if step == 1 {
                let (rho, _) = filled.rho(&r, &f, 10, 8, &m, &mut scratch);
                assert!((rho - 1.0).abs() < 1e-4, "{rho}");
            }
        }
        // Too many lattice pixels for the limit: nothing filled, same ρ.
        let mut none = LatticeBins::new(w, h, (12, 10), 2);
        none.fill(&f, Rect::new(0, 0, w, h), &m, 10);
        let mut direct = LatticeBins::new(w, h, (12, 10), 2);
        assert_eq!(
            none.rho(&r, &f, 11, 9, &m, &mut scratch),
            direct.rho(&r, &f, 11, 9, &m, &mut scratch)
        );
    }

    #[test]
    fn clipped_window_is_renormalised() {
        let px = solid(10, 10, [200, 20, 30]);
        let f = Frame::new(&px, 10, 10).unwrap();
        let m = BinMap::new(ColorConfig::default()).unwrap();
        let k = Kernel::new(6, 6);
        let mut h = vec![0.0; m.bin_count()];
        let inside = window_histogram_mut(&f, -3, -3, &k, &m, &mut h);
        assert!(inside > 0.0 && inside < 0.5);
        assert!((h.iter().sum::<f32>() - 1.0).abs() < 1e-5);
        assert_eq!(window_histogram_mut(&f, 50, 50, &k, &m, &mut h), 0.0);
        assert!(h.iter().all(|&v| v == 0.0));
    }

    #[test]
    fn kernel_is_epanechnikov() {
        let k = Kernel::new(5, 5);
        let w = k.weights();
        assert!(w[12] == 1.0);
        assert!(w[0] < w[1] && w[1] < w[2]);
        assert!(w.iter().all(|&v| v >= 0.0));
    }

    #[test]
    fn large_windows_are_sampled_on_a_centred_grid() {
        for (w, h) in [
            (18u32, 18u32),
            (20, 20),
            (21, 20),
            (36, 36),
            (50, 50),
            (50, 9),
            (3, 200),
        ] {
            let k = Kernel::new(w, h);
            assert!(k.samples_x() * k.samples_y() <= MAX_SAMPLES, "{w}x{h}");
            let (x_last, y_last) = k.sample_pixel(k.samples_x() - 1, k.samples_y() - 1);
            let (x0, y0) = k.sample_pixel(0, 0);
            assert!(x_last < w && y_last < h, "{w}x{h}");
            // Centred: the margins differ by at most one pixel.
            assert!((x0 as i32 - (w - 1 - x_last) as i32).abs() <= 1, "{w}x{h}");
            assert!((y0 as i32 - (h - 1 - y_last) as i32).abs() <= 1, "{w}x{h}");
        }
        assert_eq!(Kernel::new(50, 50).step(), 3);
    }

    #[test]
    fn likelihood_is_one_at_rho_one_and_falls_with_lambda() {
        assert_eq!(likelihood(1.0, 20.0), 1.0);
        assert!((likelihood(0.9, 20.0) - (-2.0f32).exp()).abs() < 1e-6);
        assert!(likelihood(0.5, 20.0) < likelihood(0.5, 10.0));
    }

    #[test]
    fn bad_config_is_an_error() {
        let c = ColorConfig {
            hue_bins: 0,
            ..ColorConfig::default()
        };
        assert!(BinMap::new(c).is_err());
        let c = ColorConfig {
            min_value: f32::NAN,
            ..ColorConfig::default()
        };
        assert!(BinMap::new(c).is_err());
        assert!(matches!(
            Reference::new(vec![0.0; 4]),
            Err(Error::EmptyReference)
        ));
    }
}
