//! The crate's one error type.
//!
//! Every fallible public function returns [`Error`], whose `Display` text is
//! written for a person: it says what was wrong and what would be right, so
//! that the binding layer can pass it to JavaScript unchanged.

use std::fmt;

/// What went wrong, with the numbers needed to fix it.
#[derive(Debug, Clone, PartialEq)]
pub enum Error {
    /// The pixel buffer does not hold `height` rows of `stride` bytes.
    BufferLength {
        /// Bytes the frame needs.
        expected: usize,
        /// Bytes that were given.
        actual: usize,
    },
    /// Width or height is zero or larger than [`crate::limits::MAX_DIMENSION`].
    Dimensions {
        /// The width given.
        width: u32,
        /// The height given.
        height: u32,
    },
    /// The row stride is smaller than `width * 4`.
    Stride {
        /// The stride given, in bytes.
        stride: usize,
        /// The width given, in pixels.
        width: u32,
    },
    /// A window (box) does not lie inside the frame.
    WindowOutsideFrame {
        /// The window given.
        window: crate::rect::Rect,
        /// Frame width.
        width: u32,
        /// Frame height.
        height: u32,
    },
    /// A window is smaller than [`crate::limits::MIN_WINDOW`] pixels on a side.
    WindowTooSmall {
        /// The window given.
        window: crate::rect::Rect,
    },
    /// A frame passed to `track` does not have the size of the first frame.
    FrameSizeChanged {
        /// Size the tracker was made for.
        expected: (u32, u32),
        /// Size of the frame given.
        actual: (u32, u32),
    },
    /// A numeric parameter is out of range or not finite.
    InvalidParameter {
        /// The parameter's name, as the user spells it.
        name: &'static str,
        /// What is allowed, e.g. "a whole number from 1 to 10000".
        expected: &'static str,
        /// The value given, printed.
        value: String,
    },
    /// A name (method, scene, …) that is not one of the known ones.
    UnknownName {
        /// What kind of name it is ("method", "scene", …).
        kind: &'static str,
        /// The name given.
        name: String,
        /// The names that are known.
        known: &'static [&'static str],
    },
    /// The reference window holds no usable colour (e.g. it is all one grey).
    EmptyReference,
    /// A YUV4MPEG2 stream is malformed or truncated.
    Y4m(String),
    /// An I/O error, as text.
    Io(String),
}

impl fmt::Display for Error {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Error::BufferLength { expected, actual } => write!(
                f,
                "pixel buffer has {actual} bytes but the frame needs {expected} \
                 (width × height × 4 bytes of RGBA)"
            ),
            Error::Dimensions { width, height } => write!(
                f,
                "frame size {width}×{height} is not allowed: width and height must be \
                 from 1 to {}",
                crate::limits::MAX_DIMENSION
            ),
            Error::Stride { stride, width } => write!(
                f,
                "row stride {stride} bytes is less than width × 4 = {} bytes",
                *width as usize * 4
            ),
            Error::WindowOutsideFrame {
                window,
                width,
                height,
            } => write!(
                f,
                "box {window} is not inside the {width}×{height} frame: x and y must be \
                 ≥ 0, x + width ≤ {width} and y + height ≤ {height}"
            ),
            Error::WindowTooSmall { window } => write!(
                f,
                "box {window} is too small: width and height must be at least {} pixels",
                crate::limits::MIN_WINDOW
            ),
            Error::FrameSizeChanged { expected, actual } => write!(
                f,
                "frame is {}×{} but the tracker was started on a {}×{} frame; \
                 reset the tracker after a resolution change",
                actual.0, actual.1, expected.0, expected.1
            ),
            Error::InvalidParameter {
                name,
                expected,
                value,
            } => write!(f, "{name} = {value} is not allowed: it must be {expected}"),
            Error::UnknownName { kind, name, known } => {
                write!(
                    f,
                    "unknown {kind} '{name}': use one of {}",
                    known.join(", ")
                )
            }
            Error::EmptyReference => write!(
                f,
                "the box holds no pixels to build a colour model from; draw it around \
                 the coloured marker"
            ),
            Error::Y4m(msg) => write!(f, "YUV4MPEG2: {msg}"),
            Error::Io(msg) => write!(f, "I/O: {msg}"),
        }
    }
}

impl std::error::Error for Error {}

impl From<std::io::Error> for Error {
    fn from(e: std::io::Error) -> Self {
        Error::Io(e.to_string())
    }
}

/// Checks that `value` is finite and within `lo..=hi`: the core's check of
/// every bounded parameter, and the scenes crate's.
///
/// # Errors
///
/// [`Error::InvalidParameter`] naming `name`, with `expected` and the value.
pub fn check_range(
    name: &'static str,
    value: f32,
    lo: f32,
    hi: f32,
    expected: &'static str,
) -> Result<f32, Error> {
    if value.is_finite() && value >= lo && value <= hi {
        Ok(value)
    } else {
        Err(Error::InvalidParameter {
            name,
            expected,
            value: f32_text(value),
        })
    }
}

/// [`check_range`] over 0–1, the range of every fraction and threshold.
pub(crate) fn check_unit(name: &'static str, value: f32) -> Result<f32, Error> {
    check_range(name, value, 0.0, 1.0, "a number from 0 to 1")
}

/// `v` as a person would write it: the shortest decimal that reads back as
/// the same `f32` (`0.1`, `-5`, `1000000`), `NaN`, `inf` or `-inf`; like
/// `f32`'s `Display` except that magnitudes below 1e-5 or from 1e16 up are
/// written with an exponent (`1e-7`, `3.4028235e38`).
///
/// The core formats the numbers in its messages with this and [`f64_text`]
/// rather than with `Display`, whose exact shortest-digits algorithms are
/// about 20 KB of the WebAssembly module. Measured on the final module
/// (after wasm-bindgen and `wasm-opt -Oz`): 231,369 bytes raw, 92,996 gzip
/// with these; 252,945 raw, 102,071 gzip with both written as
/// `format!("{v}")`, which is 21,576 bytes raw (9,075 gzip) more.
pub fn f32_text(v: f32) -> String {
    decimal(v as f64, true)
}

/// `v` as a person would write it, like [`f32_text`] for `f64` (up to 17
/// significant digits).
pub fn f64_text(v: f64) -> String {
    decimal(v, false)
}

/// `(x, y)` with [`f32_text`].
pub fn point_text(x: f32, y: f32) -> String {
    format!("({}, {})", f32_text(x), f32_text(y))
}

/// `x · 10^e`, in steps of at most `10^22` (the largest exact power), so
/// that a whole-digit `x` and `|e| ≤ 22` give the correctly rounded value.
fn scale(mut x: f64, mut e: i32) -> f64 {
    while e > 22 {
        x *= 1.0e22;
        e -= 22;
    }
    while e < -22 {
        x /= 1.0e22;
        e += 22;
    }
    let mut p = 1.0f64;
    for _ in 0..e.unsigned_abs() {
        p *= 10.0;
    }
    if e < 0 { x / p } else { x * p }
}

/// The shortest decimal of at most 9 (`single`) or 17 significant digits
/// that reads back as `v` (as an `f32` when `single`); whole numbers that
/// the type holds exactly are written as integers. Not generic, and without
/// `str` slicing, so that it stays small.
#[inline(never)]
fn decimal(v: f64, single: bool) -> String {
    let mut out = String::new();
    if v.is_nan() {
        out.push_str("NaN");
        return out;
    }
    if v.is_sign_negative() {
        out.push('-');
    }
    let a = v.abs();
    if a.is_infinite() {
        out.push_str("inf");
        return out;
    }
    let (m, q) = shortest_digits(a, single);
    let mut digits = [0u8; 24];
    let (n, q) = digits_of(m, q, &mut digits);
    write_digits(&mut out, &digits[..n], q);
    out
}

/// `(m, q)` with `a = m · 10^q` read back exactly (as an `f32` when
/// `single`), `m` a whole number of as few digits as that allows.
fn shortest_digits(a: f64, single: bool) -> (f64, i32) {
    let (max_digits, exact) = if single {
        (9, 16_777_216.0)
    } else {
        (17, 9_007_199_254_740_992.0)
    };
    if a.fract() == 0.0 && a <= exact {
        return (a, 0);
    }
    let same = |m: f64, q: i32| {
        let x = scale(m, q);
        if single { x as f32 == a as f32 } else { x == a }
    };
    // 10^e ≤ a < 10^(e + 1), give or take one where rounding bites (which
    // costs at most a digit that the trailing zeros drop).
    let (mut e, mut x) = (0i32, a);
    while x >= 10.0 {
        x /= 10.0;
        e += 1;
    }
    while x < 1.0 {
        x *= 10.0;
        e -= 1;
    }
    let (mut m, mut q) = (a, 0);
    for p in 1..=max_digits {
        q = e - p + 1;
        m = (scale(a, -q) + 0.5).floor();
        if same(m, q) {
            break;
        }
    }
    (m, q)
}

/// The decimal digits of the whole number `m` into `digits`, most
/// significant first, without trailing zeros (each one dropped adds one to
/// the exponent `q`): their count and the new exponent.
fn digits_of(m: f64, mut q: i32, digits: &mut [u8; 24]) -> (usize, i32) {
    let mut n = 0;
    let mut k = m as u64;
    loop {
        digits[n] = b'0' + (k % 10) as u8;
        n += 1;
        k /= 10;
        if k == 0 {
            break;
        }
    }
    // Least significant first; drop trailing zeros (m may round up to 10^p).
    let mut low = 0;
    while low + 1 < n && digits[low] == b'0' {
        low += 1;
        q += 1;
    }
    digits.copy_within(low..n, 0);
    let n = n - low;
    digits[..n].reverse();
    (n, q)
}

/// Writes `digits · 10^q` (digits most significant first) in positional
/// notation, or with an exponent below 1e-5 and from 1e16 up.
fn write_digits(out: &mut String, digits: &[u8], q: i32) {
    let n = digits.len() as i32;
    let digit = |i: i32| char::from(digits[i as usize]);
    // The decimal exponent of the first digit.
    let lead = q + n - 1;
    if !(-5..16).contains(&lead) {
        out.push(digit(0));
        if n > 1 {
            out.push('.');
            (1..n).for_each(|i| out.push(digit(i)));
        }
        out.push('e');
        if lead < 0 {
            out.push('-');
        }
        // Integers format without the float-printing code.
        out.push_str(&lead.unsigned_abs().to_string());
    } else if lead < 0 {
        out.push_str("0.");
        (0..-lead - 1).for_each(|_| out.push('0'));
        (0..n).for_each(|i| out.push(digit(i)));
    } else {
        // Digits 0..=lead before the point, zeros where there are none.
        for i in 0..=lead.max(n - 1) {
            if i == lead + 1 {
                out.push('.');
            }
            out.push(if i < n { digit(i) } else { '0' });
        }
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    #[test]
    fn f32_numbers_read_like_display() {
        let f32s: &[f32] = &[
            0.0,
            -0.0,
            1.0,
            -1.0,
            0.1,
            0.2,
            0.3,
            2.5,
            -5.0,
            10.0,
            100.0,
            1000.0,
            600001.0,
            1.0e7,
            123456.79,
            0.015,
            3.0e-5,
            1.5e-5,
            9.999999e-6,
            16777216.0,
            1.0e15,
            0.999,
            9.99,
            99.5,
            1.0 / 3.0,
            2.0 / 3.0,
            1.7,
            37.5,
            0.05,
            1000000.1,
            8192.0,
            f32::EPSILON,
            f32::MIN_POSITIVE,
            f32::MAX,
            f32::MIN,
            1.0e16,
            1.0e-6,
        ];
        for &v in f32s {
            let t = f32_text(v);
            assert_eq!(t.parse::<f32>().unwrap().to_bits(), v.to_bits(), "{v}: {t}");
            if (1.0e-5..1.0e16).contains(&v.abs()) || v == 0.0 {
                assert_eq!(t, v.to_string(), "{v}");
            }
        }
    }

    #[test]
    fn f64_numbers_read_like_display() {
        let f64s: &[f64] = &[
            0.0,
            1.0,
            -1.0,
            0.1,
            0.01,
            0.3,
            1.0 / 3.0,
            600000.0,
            1000.5,
            -5.0,
            1.0e7,
            1.0e-3,
            123.456,
            0.1 + 0.2,
            2.0f64.sqrt(),
            9007199254740991.0,
            1.0e-5,
            4.35,
            1.0e22,
            1.0e-22,
        ];
        for &v in f64s {
            let t = f64_text(v);
            assert_eq!(t.parse::<f64>().unwrap().to_bits(), v.to_bits(), "{v}: {t}");
            // At 17 digits the last one may differ (the scaling is not exact).
            let digits = v.to_string().bytes().filter(u8::is_ascii_digit).count();
            if ((1.0e-5..1.0e16).contains(&v.abs()) || v == 0.0) && digits < 17 {
                assert_eq!(t, v.to_string(), "{v}");
            }
        }
        // Far out, the scaling is not exact: the last digit may be off.
        for v in [1.0e100, 5.0e-324, f64::MIN_POSITIVE, -1.0e300] {
            let t = f64_text(v);
            let back: f64 = t.parse().unwrap();
            assert!((back - v).abs() <= v.abs() * 1.0e-15, "{v}: {t}");
        }
    }

    #[test]
    fn special_values_have_names() {
        assert_eq!(f32_text(f32::NAN), "NaN");
        assert_eq!(f32_text(f32::INFINITY), "inf");
        assert_eq!(f64_text(f64::NEG_INFINITY), "-inf");
        assert_eq!(f32_text(-0.0), "-0");
        assert_eq!(f32_text(1.0e-7), "1e-7");
        assert_eq!(f32_text(f32::MAX), "3.4028235e38");
        assert_eq!(point_text(1.5, f32::NAN), "(1.5, NaN)");
    }

    #[test]
    fn every_f32_of_a_sweep_reads_back() {
        let mut bits = 0u32;
        while bits < 0x7f80_0000 {
            let v = f32::from_bits(bits);
            let t = f32_text(v);
            assert_eq!(t.parse::<f32>().unwrap(), v, "{bits:#x}: {t}");
            bits += 0x0001_2345;
        }
    }
}
