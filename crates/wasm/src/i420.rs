//! I420 (YUV 4:2:0, three planes) to RGBA, for a camera frame's region
//! copied by `VideoFrame.copyTo(buffer, { rect })` without the browser's
//! conversion: at 1280×720 in headless Chromium 148 that copy took 0.004 ms
//! for a 164×168 region against 0.265 ms with `format: 'RGBA'`.
//!
//! The matrix is BT.601 with limited range (Y 16–235, U and V 16–240), what
//! Chromium assumes for a frame without a colour space (the fake camera's),
//! in the fixed-point arithmetic of libyuv (the library Chromium converts
//! with; its published `kYuvI601Constants` and `YuvPixel`): against
//! Chromium 148's own RGBA conversion of a whole 640×480 frame, not one of
//! the 921 600 channels differed. Callers use this only for such frames.

/// Where a plane's rows start in the buffer: the first row's offset and the
/// distance between rows, bytes (`PlaneLayout` of `VideoFrame.copyTo`).
#[derive(Clone, Copy, Debug)]
pub(crate) struct Plane {
    /// Offset of the plane's first byte.
    pub(crate) offset: usize,
    /// Bytes from one row to the next.
    pub(crate) stride: usize,
}

impl Plane {
    /// Whether `rows` rows of `width` bytes fit in a buffer of `len` bytes.
    fn fits(&self, width: usize, rows: usize, len: usize) -> bool {
        rows == 0
            || (self.stride >= width
                && (rows - 1)
                    .checked_mul(self.stride)
                    .and_then(|n| n.checked_add(self.offset))
                    .and_then(|n| n.checked_add(width))
                    .is_some_and(|end| end <= len))
    }
}

/// libyuv's BT.601 limited-range constants: Y's gain 1.164 (×64 and
/// ×2¹⁶/257, for a Y replicated to 16 bits), the chroma gains ×64 (U's to
/// blue 2.018 held at 128 to fit a signed byte), and Y's bias.
const YG: i32 = 18_997;
const YB: i32 = -1_160;
const UB: i32 = 128;
const UG: i32 = 25;
const VG: i32 = 52;
const VR: i32 = 102;
/// The biases that take 16 from Y and 128 from U and V, per channel.
const BB: i32 = UB * 128 - YB;
const BG: i32 = UG * 128 + VG * 128 + YB;
const BR: i32 = VR * 128 - YB;

/// A channel from its ×64 fixed-point value.
fn channel(v: i32) -> u8 {
    (v >> 6).clamp(0, 255) as u8
}

/// Converts a `width × height` block of I420 in `src` (planes `y`, `u`, `v`;
/// chroma at half resolution, rounded up) into RGBA in `out`, whose rows
/// start at `at` and are `out_stride` bytes apart (alpha 255). Returns
/// false, writing nothing, when a plane or the output would reach past its
/// buffer.
pub(crate) fn i420_to_rgba(
    src: &[u8],
    [y, u, v]: [Plane; 3],
    (width, height): (usize, usize),
    out: &mut [u8],
    (at, out_stride): (usize, usize),
) -> bool {
    let (cw, ch) = (width.div_ceil(2), height.div_ceil(2));
    let out_plane = Plane {
        offset: at,
        stride: out_stride,
    };
    let fits = y.fits(width, height, src.len())
        && u.fits(cw, ch, src.len())
        && v.fits(cw, ch, src.len())
        && out_plane.fits(width * 4, height, out.len());
    if !fits {
        return false;
    }
    for r in 0..height {
        let luma = &src[y.offset + r * y.stride..][..width];
        let cb = &src[u.offset + (r / 2) * u.stride..][..cw];
        let cr = &src[v.offset + (r / 2) * v.stride..][..cw];
        let row = &mut out[at + r * out_stride..][..width * 4];
        for (c, (px, &l)) in row.chunks_exact_mut(4).zip(luma).enumerate() {
            let l = ((l as u32 * 0x0101 * YG as u32) >> 16) as i32;
            let (u, v) = (cb[c / 2] as i32, cr[c / 2] as i32);
            px[0] = channel(l + v * VR - BR);
            px[1] = channel(l + BG - (u * UG + v * VG));
            px[2] = channel(l + u * UB - BB);
            px[3] = 255;
        }
    }
    true
}

#[cfg(test)]
mod tests {
    use super::*;

    /// The planes of a 2×2 block packed in 6 bytes: 4 of Y, then U, then V.
    const BLOCK: [Plane; 3] = [
        Plane {
            offset: 0,
            stride: 2,
        },
        Plane {
            offset: 4,
            stride: 1,
        },
        Plane {
            offset: 5,
            stride: 1,
        },
    ];

    #[test]
    fn grey_and_the_primaries_convert_as_bt601_limited_range() {
        // A 2×2 block per colour: Y, then U, then V.
        let cases = [
            ((16, 128, 128), [0, 0, 0]),
            ((235, 128, 128), [255, 255, 255]),
            ((126, 128, 128), [128, 128, 128]),
            // libyuv's rounding: (255, 1, 1).
            ((82, 90, 240), [255, 0, 0]),
        ];
        for ((yy, uu, vv), want) in cases {
            let src = [yy, yy, yy, yy, uu, vv];
            let mut out = [0u8; 16];
            assert!(i420_to_rgba(&src, BLOCK, (2, 2), &mut out, (0, 8)));
            for px in out.chunks_exact(4) {
                for (c, w) in px[..3].iter().zip(want) {
                    assert!((*c as i32 - w).abs() <= 1, "{px:?} for {want:?}");
                }
                assert_eq!(px[3], 255);
            }
        }
    }

    #[test]
    fn planes_or_an_output_past_their_buffers_write_nothing() {
        let src = [0u8; 6];
        let ok = BLOCK;
        let mut out = [7u8; 16];
        let mut far = ok;
        far[2].offset = 6;
        assert!(!i420_to_rgba(&src, far, (2, 2), &mut out, (0, 8)));
        assert!(!i420_to_rgba(&src, ok, (2, 2), &mut out, (1, 8)));
        assert!(!i420_to_rgba(&src, ok, (2, 2), &mut out, (0, usize::MAX)));
        assert_eq!(out, [7u8; 16]);
    }
}
