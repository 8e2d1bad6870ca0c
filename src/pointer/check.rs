//! The parameter checks shared by the pointer's settings: each names the
//! setting as a JavaScript user spells it (`gain`, `dwell.timeMs`, …).

use crate::error::Error;

/// `Ok` if `value` is finite and `ok`, else an [`Error::InvalidParameter`]
/// that shows `value` as an `f32`.
pub(super) fn check_f32(
    name: &'static str,
    value: f32,
    ok: bool,
    expected: &'static str,
) -> Result<(), Error> {
    check_f64(name, value as f64, ok, expected).map_err(|_| Error::InvalidParameter {
        name,
        expected,
        value: crate::error::f32_text(value),
    })
}

/// `Ok` if `value` is finite and `ok`, else an [`Error::InvalidParameter`].
pub(super) fn check_f64(
    name: &'static str,
    value: f64,
    ok: bool,
    expected: &'static str,
) -> Result<(), Error> {
    if value.is_finite() && ok {
        Ok(())
    } else {
        Err(Error::InvalidParameter {
            name,
            expected,
            value: crate::error::f64_text(value),
        })
    }
}
