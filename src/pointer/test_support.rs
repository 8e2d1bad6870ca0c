//! What the pointer's unit tests share: the frame interval, a seeded noise
//! generator and a pointer built from the thesis rule's settings.

use super::{DwellConfig, Pointer, PointerConfig};

/// Frame interval used by most tests: 40 ms (25 fps), exact in binary.
pub(super) const DT: f64 = 40.0;

/// Page px per camera px for a 640×480 camera and a 1280×720 page:
/// (1280 − 1) / (640 − 1).
pub(super) const SCALE: f32 = 1279.0 / 639.0;

/// A small seeded generator (xorshift64*), uniform in `[-1, 1]`.
pub(super) struct Rng(pub(super) u64);

impl Rng {
    pub(super) fn next(&mut self) -> f32 {
        self.0 ^= self.0 >> 12;
        self.0 ^= self.0 << 25;
        self.0 ^= self.0 >> 27;
        let v = self.0.wrapping_mul(0x2545_F491_4F6C_DD1D) >> 40; // 24 bits
        (v as f32 / (1u64 << 23) as f32) - 1.0
    }
}

/// A pointer with the thesis rule's settings
/// ([`PointerConfig::thesis`] for a 640×480 camera and a 1280×720 page,
/// which most tests check) as edited by `f`.
pub(super) fn pointer(f: impl FnOnce(&mut PointerConfig)) -> Pointer {
    let mut c = PointerConfig::thesis(640, 480, 1280.0, 720.0);
    f(&mut c);
    Pointer::new(c).unwrap()
}

/// Whether `a` and `b` differ by at most `tol`.
pub(super) fn close(a: f32, b: f32, tol: f32) -> bool {
    (a - b).abs() <= tol
}

/// Dwell settings with a 20 page px radius.
pub(super) fn dwell(time_ms: f64, cooldown_ms: f64, stable_ms: f64) -> DwellConfig {
    DwellConfig {
        time_ms,
        radius: 20.0,
        cooldown_ms,
        stable_ms,
    }
}
