//! Numeric helpers that cannot panic.
//!
//! `f32::clamp` and `f64::clamp` assert `min <= max` with a message that
//! formats both bounds with `Debug`, which links the exact float-printing
//! code of `core` (about 20 KB of the WebAssembly module) wherever a bound
//! is not a constant. These do the same comparisons without the assertion.
//! (With constant bounds the assertion is folded away, so `.clamp(0.0, 1.0)`
//! is fine.)

/// `v` limited to `lo..=hi` exactly as `f32::clamp` and `f64::clamp` do
/// (NaN stays NaN), for bounds that are known to be ordered.
#[inline(always)]
pub fn clamp<T: PartialOrd>(v: T, lo: T, hi: T) -> T {
    let mut x = v;
    if x < lo {
        x = lo;
    }
    if x > hi {
        x = hi;
    }
    x
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    #[test]
    fn same_as_std_clamp() {
        let vs = [
            -2.0f32,
            -0.0,
            0.0,
            0.5,
            1.0,
            3.0,
            f32::NAN,
            f32::INFINITY,
            f32::NEG_INFINITY,
        ];
        for &v in &vs {
            for (lo, hi) in [(0.0f32, 1.0f32), (-1.0, -1.0), (-0.0, 0.0), (0.0, 1.0e9)] {
                assert_eq!(clamp(v, lo, hi).to_bits(), v.clamp(lo, hi).to_bits());
                let (v, lo, hi) = (v as f64, lo as f64, hi as f64);
                assert_eq!(clamp(v, lo, hi).to_bits(), v.clamp(lo, hi).to_bits());
            }
        }
    }
}
