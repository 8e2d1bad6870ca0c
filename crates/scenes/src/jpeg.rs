//! JPEG-like blocking: a real 8×8 DCT quantisation of Y and 4:2:0 Cb/Cr
//! with the JPEG Annex K tables, without the entropy coding (which is
//! lossless and so changes nothing in the picture).

use super::render::to_u8;
use std::f32::consts::PI;

/// The Annex K luminance quantisation table, row-major.
const JPEG_LUMA: [u8; 64] = [
    16, 11, 10, 16, 24, 40, 51, 61, 12, 12, 14, 19, 26, 58, 60, 55, 14, 13, 16, 24, 40, 57, 69, 56,
    14, 17, 22, 29, 51, 87, 80, 62, 18, 22, 37, 56, 68, 109, 103, 77, 24, 35, 55, 64, 81, 104, 113,
    92, 49, 64, 78, 87, 103, 121, 120, 101, 72, 92, 95, 98, 112, 100, 103, 99,
];
/// The Annex K chrominance quantisation table, row-major.
const JPEG_CHROMA: [u8; 64] = [
    17, 18, 24, 47, 99, 99, 99, 99, 18, 21, 26, 66, 99, 99, 99, 99, 24, 26, 56, 99, 99, 99, 99, 99,
    47, 66, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99,
    99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99, 99,
];

/// The 8×8 matrix product `a · m` (row-major), with the inner loop over
/// contiguous columns so that it vectorises.
#[inline]
fn mul8(a: &[f32; 64], m: &[f32; 64]) -> [f32; 64] {
    let mut out = [0.0f32; 64];
    for (orow, arow) in out.chunks_exact_mut(8).zip(a.chunks_exact(8)) {
        for (&aik, mrow) in arow.iter().zip(m.chunks_exact(8)) {
            for (o, &mkj) in orow.iter_mut().zip(mrow) {
                *o += aik * mkj;
            }
        }
    }
    out
}

/// 8×8 DCT quantisation of Y (full resolution) and Cb, Cr (2×2 averaged),
/// with the IJG quality scaling of the Annex K tables.
#[derive(Debug, Clone)]
pub(super) struct Jpeg {
    /// Orthonormal DCT-II matrix, `c[u * 8 + x]`.
    c: [f32; 64],
    /// Its transpose.
    ct: [f32; 64],
    qy: [f32; 64],
    qc: [f32; 64],
}

/// One 16×16 macroblock in Y′CbCr: four 8×8 luma blocks (level-shifted by
/// −128) and the 2×2-averaged chroma.
struct Macroblock {
    ys: [[f32; 64]; 4],
    cb: [f32; 64],
    cr: [f32; 64],
}

impl Macroblock {
    /// Index of pixel `(xx, yy)` of the macroblock: its luma block and the
    /// place in it, and its place in the chroma blocks.
    #[inline]
    fn index(xx: usize, yy: usize) -> (usize, usize, usize) {
        (
            (yy / 8) * 2 + xx / 8,
            (yy % 8) * 8 + xx % 8,
            (yy / 2) * 8 + xx / 2,
        )
    }

    /// Reads the macroblock at `(bx, by)` of a `w`×`h` RGBA frame, the
    /// frame's last row and column repeated past its edges.
    fn load(&mut self, rgba: &[u8], w: usize, h: usize, bx: usize, by: usize) {
        self.cb.fill(0.0);
        self.cr.fill(0.0);
        for yy in 0..16 {
            let py = (by + yy).min(h - 1);
            for xx in 0..16 {
                let px = (bx + xx).min(w - 1);
                let i = (py * w + px) * 4;
                let (r, g, b) = (rgba[i] as f32, rgba[i + 1] as f32, rgba[i + 2] as f32);
                let y = 0.299 * r + 0.587 * g + 0.114 * b;
                let (yb, yi, ci) = Macroblock::index(xx, yy);
                self.ys[yb][yi] = y - 128.0;
                self.cb[ci] += 0.25 * (-0.168_736 * r - 0.331_264 * g + 0.5 * b);
                self.cr[ci] += 0.25 * (0.5 * r - 0.418_688 * g - 0.081_312 * b);
            }
        }
    }

    /// Writes the macroblock back as RGB at `(bx, by)`, inside the frame.
    fn store(&self, rgba: &mut [u8], w: usize, h: usize, bx: usize, by: usize) {
        for yy in 0..16.min(h - by) {
            for xx in 0..16.min(w - bx) {
                let i = ((by + yy) * w + bx + xx) * 4;
                let (yb, yi, ci) = Macroblock::index(xx, yy);
                let y = self.ys[yb][yi] + 128.0;
                let (u, v) = (self.cb[ci], self.cr[ci]);
                let px = &mut rgba[i..i + 3];
                px[0] = to_u8(y + 1.402 * v);
                px[1] = to_u8(y - 0.344_136 * u - 0.714_136 * v);
                px[2] = to_u8(y + 1.772 * u);
            }
        }
    }
}

impl Jpeg {
    /// The quantiser at `quality` (clamped to 1 to 100).
    pub(super) fn new(quality: u8) -> Jpeg {
        let q = quality.clamp(1, 100) as u32;
        let scale = if q < 50 { 5000 / q } else { 200 - 2 * q };
        let table = |base: &[u8; 64]| {
            let mut t = [0.0; 64];
            for (o, &b) in t.iter_mut().zip(base) {
                *o = ((b as u32 * scale + 50) / 100).clamp(1, 255) as f32;
            }
            t
        };
        let mut c = [0.0; 64];
        for u in 0..8 {
            let a = if u == 0 { (1.0f32 / 8.0).sqrt() } else { 0.5 };
            for x in 0..8 {
                c[u * 8 + x] = a * libm::cosf(((2 * x + 1) * u) as f32 * PI / 16.0);
            }
        }
        let mut ct = [0.0; 64];
        for u in 0..8 {
            for x in 0..8 {
                ct[x * 8 + u] = c[u * 8 + x];
            }
        }
        Jpeg {
            c,
            ct,
            qy: table(&JPEG_LUMA),
            qc: table(&JPEG_CHROMA),
        }
    }

    /// Forward DCT, quantise, inverse DCT, in place.
    fn block(&self, b: &mut [f32; 64], q: &[f32; 64]) {
        // F = C · B · Cᵀ, quantised; B = Cᵀ · F · C.
        let mut f = mul8(&mul8(&self.c, b), &self.ct);
        for (v, &qq) in f.iter_mut().zip(q) {
            let x = *v / qq;
            *v = (x + 0.5f32.copysign(x)) as i32 as f32 * qq;
        }
        *b = mul8(&mul8(&self.ct, &f), &self.c);
    }

    /// Applies the blocking to a tightly packed RGBA frame, in place, one
    /// 16×16 macroblock at a time (edges replicated for partial blocks).
    pub(super) fn apply(&self, rgba: &mut [u8], w: usize, h: usize) {
        let mut mb = Macroblock {
            ys: [[0.0f32; 64]; 4],
            cb: [0.0f32; 64],
            cr: [0.0f32; 64],
        };
        for by in (0..h).step_by(16) {
            for bx in (0..w).step_by(16) {
                mb.load(rgba, w, h, bx, by);
                for yb in &mut mb.ys {
                    self.block(yb, &self.qy);
                }
                self.block(&mut mb.cb, &self.qc);
                self.block(&mut mb.cr, &self.qc);
                mb.store(rgba, w, h, bx, by);
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    #[test]
    fn jpeg_block_is_a_real_quantiser() {
        let j = Jpeg::new(40);
        let mut flat = [37.0f32; 64];
        j.block(&mut flat, &j.qy);
        // DC 37·8 = 296 quantised by 20 (16·125/100) → 300/8 = 37.5.
        assert!(flat.iter().all(|&v| (v - 37.5).abs() < 1e-3), "{flat:?}");
        let mut b = [0.0f32; 64];
        for (k, v) in b.iter_mut().enumerate() {
            *v = ((k * 37) % 64) as f32 - 32.0; // high-frequency mess
        }
        let orig = b;
        j.block(&mut b, &j.qy);
        let err: f32 = b.iter().zip(&orig).map(|(a, o)| (a - o).abs()).sum::<f32>() / 64.0;
        assert!(err > 2.0, "{err}");
    }
}
