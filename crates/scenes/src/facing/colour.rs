//! The facing stage's colour maths: sRGB's transfer function and primaries,
//! CIELAB, the chromaticity of a colour temperature and the Bradford
//! chromatic adaptation. Every function is plain `f32` arithmetic with the
//! transcendental parts from `libm`, so native and wasm32 agree.
//!
//! Sources:
//! * sRGB: IEC 61966-2-1:1999 (the transfer function, the primaries and
//!   D65 white, `XYZ = M · rgb` below).
//! * CIELAB: CIE 15:2004, with the D65 white `(0.95047, 1, 1.08883)`.
//! * The Planckian locus below 4000 K: the cubic fit of Kim et al. (2002),
//!   *Design of advanced color temperature control system for HDTV
//!   applications*, J. Korean Phys. Soc. 41(6), valid from 1667 K.
//! * The CIE daylight locus from 4000 K: CIE 15:2004, § 3.1.
//! * Bradford: Lam (1985), the cone-like matrix of the CIECAM97s
//!   adaptation as used in ICC profiles, a von Kries scaling in its space.

use glam::{Mat3, Vec3};

/// Linear sRGB → CIE XYZ (IEC 61966-2-1), columns R, G, B.
const SRGB_TO_XYZ: Mat3 = Mat3::from_cols_array(&[
    0.4124, 0.2126, 0.0193, // R
    0.3576, 0.7152, 0.1192, // G
    0.1805, 0.0722, 0.9505, // B
]);

/// CIE XYZ → Bradford's cone-like responses (Lam 1985), columns X, Y, Z.
const XYZ_TO_BRADFORD: Mat3 = Mat3::from_cols_array(&[
    0.8951, -0.7502, 0.0389, // X
    0.2664, 1.7135, -0.0685, // Y
    -0.1614, 0.0367, 1.0296, // Z
]);

/// The D65 white of sRGB and CIELAB, XYZ with Y = 1.
const D65_XYZ: [f32; 3] = [0.95047, 1.0, 1.08883];

/// An sRGB level (0–1) to linear light (IEC 61966-2-1). Values above 1
/// (a window brighter than white) follow the same power law.
#[inline]
pub(crate) fn srgb_to_linear(c: f32) -> f32 {
    if c <= 0.04045 {
        c / 12.92
    } else {
        libm::powf((c + 0.055) / 1.055, 2.4)
    }
}

/// Linear light to an sRGB level (0–1), the inverse of
/// [`srgb_to_linear`].
#[inline]
pub(crate) fn linear_to_srgb(v: f32) -> f32 {
    if v <= 0.003_130_8 {
        v * 12.92
    } else {
        1.055 * libm::powf(v, 1.0 / 2.4) - 0.055
    }
}

/// A colour written `0xRRGGBB` (8-bit sRGB) as its levels (0–255, floats).
pub(crate) const fn levels(hex: u32) -> [f32; 3] {
    [
        ((hex >> 16) & 0xFF) as f32,
        ((hex >> 8) & 0xFF) as f32,
        (hex & 0xFF) as f32,
    ]
}

/// A colour written `0xRRGGBB` (8-bit sRGB) in linear light.
pub(crate) fn linear_hex(hex: u32) -> [f32; 3] {
    linear_from_srgb8(levels(hex))
}

/// An 8-bit sRGB colour (levels 0–255, as floats) in linear light.
pub(crate) fn linear_from_srgb8(rgb: [f32; 3]) -> [f32; 3] {
    rgb.map(|c| srgb_to_linear(c / 255.0))
}

/// A linear-light colour as 8-bit sRGB levels (unclamped, unrounded).
#[cfg(test)]
pub(crate) fn srgb8_from_linear(rgb: [f32; 3]) -> [f32; 3] {
    rgb.map(|v| 255.0 * linear_to_srgb(v.max(0.0)))
}

/// CIELAB's `f`, and its inverse.
#[cfg(test)]
fn lab_f(t: f32) -> f32 {
    const D: f32 = 6.0 / 29.0;
    if t > D * D * D {
        libm::cbrtf(t)
    } else {
        t / (3.0 * D * D) + 4.0 / 29.0
    }
}

fn lab_f_inv(t: f32) -> f32 {
    const D: f32 = 6.0 / 29.0;
    if t > D {
        t * t * t
    } else {
        3.0 * D * D * (t - 4.0 / 29.0)
    }
}

/// A CIELAB colour (D65) in linear sRGB (unclamped).
pub(crate) fn lab_to_linear(lab: [f32; 3]) -> [f32; 3] {
    let fy = (lab[0] + 16.0) / 116.0;
    let fx = fy + lab[1] / 500.0;
    let fz = fy - lab[2] / 200.0;
    let xyz = Vec3::new(
        D65_XYZ[0] * lab_f_inv(fx),
        D65_XYZ[1] * lab_f_inv(fy),
        D65_XYZ[2] * lab_f_inv(fz),
    );
    (SRGB_TO_XYZ.inverse() * xyz).to_array()
}

/// A linear sRGB colour in CIELAB (D65).
#[cfg(test)]
pub(crate) fn linear_to_lab(rgb: [f32; 3]) -> [f32; 3] {
    let xyz = SRGB_TO_XYZ * Vec3::from_array(rgb);
    let f = [0, 1, 2].map(|k| lab_f(xyz[k] / D65_XYZ[k]));
    [
        116.0 * f[1] - 16.0,
        500.0 * (f[0] - f[1]),
        200.0 * (f[1] - f[2]),
    ]
}

/// The individual typology angle of a CIELAB colour, degrees:
/// `atan((L* − 50) / b*)` (Chardon et al. 1991), the skin-colour measure
/// whose classes [`SkinTone`](super::SkinTone) follows.
pub(crate) fn ita_degrees(lab: [f32; 3]) -> f32 {
    libm::atan2f(lab[0] - 50.0, lab[2]) * (180.0 / std::f32::consts::PI)
}

/// The luminance (CIE Y) of a linear sRGB colour.
#[inline]
pub(crate) fn luminance(rgb: [f32; 3]) -> f32 {
    0.2126 * rgb[0] + 0.7152 * rgb[1] + 0.0722 * rgb[2]
}

/// The chromaticity `(x, y)` of the light of colour temperature `kelvin`
/// (1667 to 25 000 K, clamped): on the Planckian locus below 4000 K
/// (incandescent and warm LED light), on the CIE daylight locus from
/// 4000 K (daylight, and screens, whose whites are specified on it).
pub(crate) fn cct_xy(kelvin: f32) -> (f32, f32) {
    let t = kelvin.clamp(1667.0, 25_000.0);
    let (t1, t2, t3) = (1e3 / t, 1e6 / (t * t), 1e9 / (t * t * t));
    if t < 4000.0 {
        let x = -0.266_123_9 * t3 - 0.234_358_9 * t2 + 0.877_695_6 * t1 + 0.179_910;
        let y = if t < 2222.0 {
            -1.106_381_4 * x * x * x - 1.348_110_2 * x * x + 2.185_558_3 * x - 0.202_196_83
        } else {
            -0.954_947_6 * x * x * x - 1.374_185_9 * x * x + 2.091_37 * x - 0.167_488_7
        };
        (x, y)
    } else {
        let x = if t <= 7000.0 {
            0.244_063 + 0.099_11 * t1 + 2.967_8 * t2 - 4.607_0 * t3
        } else {
            0.237_040 + 0.247_48 * t1 + 1.901_8 * t2 - 2.006_4 * t3
        };
        (x, -3.0 * x * x + 2.870 * x - 0.275)
    }
}

/// The XYZ (Y = 1) of the chromaticity `(x, y)`.
fn white_of(xy: (f32, f32)) -> Vec3 {
    Vec3::new(xy.0 / xy.1, 1.0, (1.0 - xy.0 - xy.1) / xy.1)
}

/// Linear sRGB and Bradford's cone-like space, and the whites of colour
/// temperatures in it: a light of colour temperature `T` scales a surface's
/// responses (seen under D65) by `bradford_white(T) / bradford_white(D65)`,
/// and a camera's white balance scales them back (von Kries).
#[derive(Debug, Clone, Copy, PartialEq)]
pub(crate) struct Bradford {
    /// Linear sRGB → cone space.
    to: Mat3,
    /// Cone space → linear sRGB.
    from: Mat3,
    /// The cone responses of D65.
    d65: Vec3,
}

impl Bradford {
    /// The transforms.
    pub(crate) fn new() -> Bradford {
        let to = XYZ_TO_BRADFORD * SRGB_TO_XYZ;
        Bradford {
            to,
            from: to.inverse(),
            d65: XYZ_TO_BRADFORD * Vec3::from_array(D65_XYZ),
        }
    }

    /// A linear sRGB colour in cone space.
    #[inline]
    pub(crate) fn cones(&self, rgb: [f32; 3]) -> Vec3 {
        self.to * Vec3::from_array(rgb)
    }

    /// The scaling of cone responses that the light of colour temperature
    /// `kelvin` applies, relative to D65 (Y kept: a grey's luminance does
    /// not change).
    pub(crate) fn light(&self, kelvin: f32) -> Vec3 {
        (XYZ_TO_BRADFORD * white_of(cct_xy(kelvin))) / self.d65
    }

    /// The linear sRGB matrix of the scaling `k` of cone responses.
    pub(crate) fn matrix(&self, k: Vec3) -> Mat3 {
        self.from * Mat3::from_diagonal(k) * self.to
    }

    /// The luminance of a colour given by its cone responses.
    #[inline]
    pub(crate) fn luminance_of_cones(&self, cones: Vec3) -> f32 {
        luminance((self.from * cones).to_array())
    }
}

/// Linear light to 8-bit levels through a table: `LUT_SIZE` steps over
/// 0–1 (nearest), clipped above.
#[derive(Debug, Clone)]
pub(crate) struct Encoder {
    table: Vec<u8>,
}

/// Steps of [`Encoder`]'s table over linear 0–1: 1/8191 at the bottom is
/// a third of an 8-bit level through sRGB's steepest part (12.92).
const LUT_SIZE: usize = 8192;

impl Encoder {
    /// The table of sRGB's transfer function.
    pub(crate) fn new() -> Encoder {
        let n = (LUT_SIZE - 1) as f32;
        Encoder {
            table: (0..LUT_SIZE)
                .map(|i| (255.0 * linear_to_srgb(i as f32 / n) + 0.5) as u8)
                .collect(),
        }
    }

    /// The 8-bit level of linear `v` (clipped to 0–1).
    #[inline]
    pub(crate) fn level(&self, v: f32) -> u8 {
        let i = (v.clamp(0.0, 1.0) * (LUT_SIZE - 1) as f32 + 0.5) as usize;
        self.table[i.min(LUT_SIZE - 1)]
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    #[test]
    fn srgb_round_trips_and_matches_the_standard() {
        for i in 0..=255 {
            let c = i as f32 / 255.0;
            assert!((linear_to_srgb(srgb_to_linear(c)) - c).abs() < 1e-5, "{i}");
        }
        // Mid grey: level 118 ≈ 18 % reflectance.
        assert!((srgb_to_linear(118.0 / 255.0) - 0.18).abs() < 0.002);
        let enc = Encoder::new();
        for i in 0..=255u32 {
            let v = srgb_to_linear(i as f32 / 255.0);
            assert!((enc.level(v) as i32 - i as i32).abs() <= 1, "{i}");
        }
        assert_eq!((enc.level(-1.0), enc.level(3.0)), (0, 255));
    }

    #[test]
    fn lab_round_trips_and_white_is_white() {
        let white = lab_to_linear([100.0, 0.0, 0.0]);
        assert!(white.iter().all(|&v| (v - 1.0).abs() < 2e-3), "{white:?}");
        for lab in [[60.0, 12.0, 18.0], [35.0, 10.0, 14.0], [72.0, 8.0, 15.0]] {
            let back = linear_to_lab(lab_to_linear(lab));
            for k in 0..3 {
                assert!((back[k] - lab[k]).abs() < 0.05, "{lab:?} → {back:?}");
            }
        }
        // ITA: L* 72, b* 14 → atan(22/14) ≈ 57.5°.
        assert!((ita_degrees([72.0, 10.0, 14.0]) - 57.53).abs() < 0.05);
    }

    #[test]
    fn colour_temperatures_lie_on_their_loci() {
        // D65's chromaticity from the daylight locus at 6504 K.
        let (x, y) = cct_xy(6504.0);
        assert!(
            (x - 0.3127).abs() < 0.0005 && (y - 0.3290).abs() < 0.0005,
            "{x} {y}"
        );
        // Illuminant A (2856 K) on the Planckian locus: (0.4476, 0.4074).
        let (x, y) = cct_xy(2856.0);
        assert!(
            (x - 0.4476).abs() < 0.002 && (y - 0.4074).abs() < 0.002,
            "{x} {y}"
        );
        let b = Bradford::new();
        let d65 = b.light(6504.0);
        assert!(
            d65.to_array().iter().all(|&k| (k - 1.0).abs() < 0.01),
            "{d65}"
        );
        // Warm light scales the long-wave response up and the short down.
        let warm = b.light(3000.0);
        assert!(warm.x > 1.05 && warm.z < 0.6, "{warm}");
        let m = b.matrix(warm);
        let grey = (m * Vec3::splat(0.2)).to_array();
        assert!(grey[0] > grey[1] && grey[1] > grey[2], "{grey:?}");
        assert!((luminance(grey) - 0.2).abs() < 0.01, "{grey:?}");
    }
}
