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
    /// Width or height is zero or larger than [`crate::frame::MAX_DIMENSION`].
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
        window: crate::frame::Rect,
        /// Frame width.
        width: u32,
        /// Frame height.
        height: u32,
    },
    /// A window is smaller than [`crate::frame::MIN_WINDOW`] pixels on a side.
    WindowTooSmall {
        /// The window given.
        window: crate::frame::Rect,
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
                crate::frame::MAX_DIMENSION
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
                crate::frame::MIN_WINDOW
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

/// Checks that `value` is finite and within `lo..=hi`.
pub(crate) fn check_range(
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
            value: value.to_string(),
        })
    }
}
