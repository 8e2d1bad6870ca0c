//! Borrowed RGBA8 frames, and the checks of a frame's size and of a box
//! inside it.
//!
//! Box convention (see [`Rect`]), used everywhere in the crate: a [`Rect`] is
//! `{x, y, width, height}` with `(x, y)` the top-left pixel; it covers columns
//! `x..=x + width - 1` and rows `y..=y + height - 1`; its centre is
//! `(x + (width - 1) / 2, y + (height - 1) / 2)`. Pixel centres sit at integer
//! coordinates, so a 3×3 box at `(10, 20)` has its centre at `(11, 21)`.

use crate::error::Error;
pub use crate::limits::{MAX_DIMENSION, MIN_WINDOW};
pub use crate::rect::Rect;

/// A borrowed RGBA8 image: `height` rows of `stride` bytes, each row starting
/// with `width` pixels of 4 bytes (R, G, B, A). Alpha is ignored.
///
/// A frame also knows its readable bounds ([`Frame::bounds`]): the box of
/// pixels a reader may look at, the whole frame unless narrowed by
/// [`Frame::with_bounds`]. Every reader in the crate clips to the bounds,
/// and treats pixels outside them exactly like pixels outside the frame:
/// what lies there is never read, so a caller that fills only the bounds
/// (the region a [`crate::Tracker`] asks for next) may leave the rest of the
/// buffer as it is.
#[derive(Debug, Clone, Copy)]
pub struct Frame<'a> {
    data: &'a [u8],
    width: u32,
    height: u32,
    stride: usize,
    bounds: Rect,
}

impl<'a> Frame<'a> {
    /// A tightly packed frame (`stride = width * 4`).
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::Frame;
    /// let pixels = vec![0u8; 4 * 3 * 2];
    /// let frame = Frame::new(&pixels, 3, 2).unwrap();
    /// assert_eq!(frame.pixel(2, 1), [0, 0, 0, 0]);
    /// assert!(Frame::new(&pixels, 4, 2).is_err());
    /// ```
    ///
    /// # Errors
    ///
    /// As [`Frame::with_stride`].
    pub fn new(data: &'a [u8], width: u32, height: u32) -> Result<Self, Error> {
        Self::with_stride(data, width, height, width as usize * 4)
    }

    /// A frame whose rows are `stride` bytes apart (`stride ≥ width * 4`).
    /// The last row needs only `width * 4` bytes.
    ///
    /// # Errors
    ///
    /// [`Error::Dimensions`] when a side is 0 or over [`MAX_DIMENSION`],
    /// [`Error::Stride`] when `stride < width * 4`, and [`Error::BufferLength`]
    /// when `data` is neither `stride × (height − 1) + width × 4` nor
    /// `stride × height` bytes long.
    pub fn with_stride(
        data: &'a [u8],
        width: u32,
        height: u32,
        stride: usize,
    ) -> Result<Self, Error> {
        check_dimensions(width, height)?;
        let row = width as usize * 4;
        if stride < row {
            return Err(Error::Stride { stride, width });
        }
        let expected = stride * (height as usize - 1) + row;
        let expected_packed = stride * height as usize;
        if data.len() != expected && data.len() != expected_packed {
            return Err(Error::BufferLength {
                expected: expected_packed,
                actual: data.len(),
            });
        }
        Ok(Frame {
            data,
            width,
            height,
            stride,
            bounds: Rect::new(0, 0, width, height),
        })
    }

    /// The same frame with its readable bounds narrowed to `region` (its
    /// intersection with the present bounds; an empty box when they do not
    /// meet, and then nothing is readable).
    ///
    /// ```
    /// use finger_mouse::{Frame, Rect};
    /// let pixels = vec![0u8; 4 * 8 * 6];
    /// let frame = Frame::new(&pixels, 8, 6).unwrap();
    /// assert_eq!(frame.bounds(), Rect::new(0, 0, 8, 6));
    /// let part = frame.with_bounds(Rect::new(-2, 3, 5, 10));
    /// assert_eq!(part.bounds(), Rect::new(0, 3, 3, 3));
    /// assert!(part.readable(2, 3) && !part.readable(3, 3) && !part.readable(0, 2));
    /// assert!(!part.is_whole() && frame.is_whole());
    /// ```
    pub fn with_bounds(self, region: Rect) -> Self {
        Frame {
            bounds: self.bounds.intersection(&region),
            ..self
        }
    }

    /// The readable bounds: the box of pixels readers may look at (the
    /// whole frame unless narrowed by [`Frame::with_bounds`]).
    #[inline]
    pub fn bounds(&self) -> Rect {
        self.bounds
    }

    /// Whether the readable bounds are the whole frame.
    pub fn is_whole(&self) -> bool {
        self.bounds == Rect::new(0, 0, self.width, self.height)
    }

    /// Whether pixel `(x, y)` lies inside the readable bounds.
    #[inline]
    pub fn readable(&self, x: i32, y: i32) -> bool {
        let b = &self.bounds;
        x >= b.x
            && y >= b.y
            && (x as i64) < b.x as i64 + b.width as i64
            && (y as i64) < b.y as i64 + b.height as i64
    }

    /// The readable columns `x0..x1` and rows `y0..y1` (the bounds as
    /// half-open ranges).
    #[inline]
    pub fn readable_span(&self) -> (u32, u32, u32, u32) {
        let b = &self.bounds;
        let (x0, y0) = (b.x as u32, b.y as u32);
        (x0, x0 + b.width, y0, y0 + b.height)
    }

    /// Width in pixels.
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Height in pixels.
    pub fn height(&self) -> u32 {
        self.height
    }

    /// Bytes from one row to the next.
    pub fn stride(&self) -> usize {
        self.stride
    }

    /// The raw bytes.
    pub fn data(&self) -> &'a [u8] {
        self.data
    }

    /// The `width * 4` bytes of row `y`. Readers take from it only the
    /// columns inside the bounds.
    ///
    /// # Panics
    /// If `y >= height`; in debug builds also if row `y` is outside the
    /// readable bounds (a reader that forgot to clip).
    #[inline]
    pub fn row(&self, y: u32) -> &'a [u8] {
        debug_assert!(
            self.bounds.width > 0 && self.readable(self.bounds.x, y as i32),
            "row {y} outside the readable bounds {}",
            self.bounds
        );
        let start = y as usize * self.stride;
        &self.data[start..start + self.width as usize * 4]
    }

    /// The RGBA bytes of pixel `(x, y)`.
    ///
    /// # Panics
    /// If the pixel is outside the frame; in debug builds also if it is
    /// outside the readable bounds.
    #[inline]
    pub fn pixel(&self, x: u32, y: u32) -> [u8; 4] {
        debug_assert!(
            self.readable(x as i32, y as i32),
            "pixel ({x}, {y}) outside the readable bounds {}",
            self.bounds
        );
        let i = y as usize * self.stride + x as usize * 4;
        [
            self.data[i],
            self.data[i + 1],
            self.data[i + 2],
            self.data[i + 3],
        ]
    }

    /// Whether `rect` lies wholly inside the frame.
    pub fn contains(&self, rect: &Rect) -> bool {
        rect.x >= 0
            && rect.y >= 0
            && rect.x as i64 + rect.width as i64 <= self.width as i64
            && rect.y as i64 + rect.height as i64 <= self.height as i64
    }
}

/// Checks a frame size: both sides from 1 to [`MAX_DIMENSION`].
///
/// # Errors
///
/// [`Error::Dimensions`] when either side is out of that range.
pub fn check_dimensions(width: u32, height: u32) -> Result<(), Error> {
    if width == 0 || height == 0 || width > MAX_DIMENSION || height > MAX_DIMENSION {
        Err(Error::Dimensions { width, height })
    } else {
        Ok(())
    }
}

impl Rect {
    /// Checks that the box is at least [`MIN_WINDOW`] on a side and inside a
    /// `width`×`height` frame.
    ///
    /// # Errors
    ///
    /// [`Error::WindowTooSmall`] when a side is under [`MIN_WINDOW`], and
    /// [`Error::WindowOutsideFrame`] when the box reaches outside the frame.
    pub fn check_inside(&self, width: u32, height: u32) -> Result<(), Error> {
        if self.width < MIN_WINDOW || self.height < MIN_WINDOW {
            return Err(Error::WindowTooSmall { window: *self });
        }
        let inside = self.x >= 0
            && self.y >= 0
            && self.x as i64 + self.width as i64 <= width as i64
            && self.y as i64 + self.height as i64 <= height as i64;
        if !inside {
            return Err(Error::WindowOutsideFrame {
                window: *self,
                width,
                height,
            });
        }
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use crate::rect::round_half_up;

    #[test]
    fn rejects_wrong_buffer_length() {
        let data = vec![0u8; 10];
        assert!(matches!(
            Frame::new(&data, 2, 2),
            Err(Error::BufferLength {
                expected: 16,
                actual: 10
            })
        ));
    }

    #[test]
    fn rejects_zero_and_huge_dimensions() {
        assert!(matches!(
            Frame::new(&[], 0, 5),
            Err(Error::Dimensions { .. })
        ));
        assert!(matches!(
            Frame::new(&[], 9000, 1),
            Err(Error::Dimensions { .. })
        ));
    }

    #[test]
    fn stride_addresses_rows() {
        let mut data = vec![0u8; 3 * 12];
        data[12 + 4] = 7; // row 1, pixel 1, red
        let f = Frame::with_stride(&data, 2, 3, 12).unwrap();
        assert_eq!(f.pixel(1, 1)[0], 7);
        assert!(Frame::with_stride(&data, 4, 3, 12).is_err());
    }

    #[test]
    fn box_centre_convention() {
        let r = Rect::new(10, 20, 16, 8);
        assert_eq!(r.center(), (17.5, 23.5));
        assert_eq!(Rect::centered(17.5, 23.5, 16, 8), r);
    }

    #[test]
    fn rounding_is_half_up() {
        for (v, r) in [
            (0.5, 1),
            (0.49, 0),
            (-0.5, 0),
            (-0.51, -1),
            (-2.5, -2),
            (3.7, 4),
        ] {
            assert_eq!(round_half_up(v), r, "{v}");
        }
        assert_eq!(round_half_up(f32::NAN), 0);
        assert_eq!(round_half_up(1e20), i32::MAX);
    }

    #[test]
    fn box_checks() {
        assert!(Rect::new(0, 0, 2, 5).check_inside(10, 10).is_err());
        assert!(Rect::new(8, 0, 3, 3).check_inside(10, 10).is_err());
        assert!(Rect::new(-1, 0, 3, 3).check_inside(10, 10).is_err());
        assert!(Rect::new(7, 7, 3, 3).check_inside(10, 10).is_ok());
    }
}
