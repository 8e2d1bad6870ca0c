//! [`Rect`]: a box of whole pixels.
//!
//! Box convention, used everywhere in the crate: a [`Rect`] is
//! `{x, y, width, height}` with `(x, y)` the top-left pixel; it covers columns
//! `x..=x + width - 1` and rows `y..=y + height - 1`; its centre is
//! `(x + (width - 1) / 2, y + (height - 1) / 2)`. Pixel centres sit at integer
//! coordinates, so a 3×3 box at `(10, 20)` has its centre at `(11, 21)`.
//! Whether a box fits a frame is [`Rect::check_inside`], with the frame.

use std::fmt;

/// `⌊v + ½⌋` as an integer, saturating; NaN gives 0. (`f32::round` is a
/// library call on baseline x86-64 and on wasm32; this is a cast and a
/// compare, and it sits in the per-particle loop.)
#[inline]
pub(crate) fn round_half_up(v: f32) -> i32 {
    let t = v + 0.5;
    let i = t as i32;
    if (i as f32) > t { i - 1 } else { i }
}

/// A box of whole pixels: `(x, y)` is the top-left pixel.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub struct Rect {
    /// Column of the left-most pixel.
    pub x: i32,
    /// Row of the top-most pixel.
    pub y: i32,
    /// Number of columns.
    pub width: u32,
    /// Number of rows.
    pub height: u32,
}

impl Rect {
    /// A box from its top-left pixel and size.
    pub const fn new(x: i32, y: i32, width: u32, height: u32) -> Self {
        Rect {
            x,
            y,
            width,
            height,
        }
    }

    /// The box of the given size whose centre is nearest to `(cx, cy)`.
    ///
    /// ```
    /// use finger_mouse::Rect;
    /// let r = Rect::centered(11.0, 21.0, 3, 3);
    /// assert_eq!(r, Rect::new(10, 20, 3, 3));
    /// assert_eq!(r.center(), (11.0, 21.0));
    /// ```
    pub fn centered(cx: f32, cy: f32, width: u32, height: u32) -> Self {
        let x = round_half_up(cx - (width as f32 - 1.0) * 0.5);
        let y = round_half_up(cy - (height as f32 - 1.0) * 0.5);
        Rect::new(x, y, width, height)
    }

    /// The centre, `(x + (width - 1) / 2, y + (height - 1) / 2)`.
    pub fn center(&self) -> (f32, f32) {
        (
            self.x as f32 + (self.width as f32 - 1.0) * 0.5,
            self.y as f32 + (self.height as f32 - 1.0) * 0.5,
        )
    }

    /// The pixels both boxes cover; a box of width or height 0 (at the
    /// larger of the two corners) when they do not meet.
    ///
    /// ```
    /// use finger_mouse::Rect;
    /// let a = Rect::new(0, 0, 10, 10);
    /// assert_eq!(a.intersection(&Rect::new(5, -3, 10, 6)), Rect::new(5, 0, 5, 3));
    /// assert_eq!(a.intersection(&Rect::new(20, 2, 3, 3)).width, 0);
    /// ```
    pub fn intersection(&self, other: &Rect) -> Rect {
        let x0 = (self.x as i64).max(other.x as i64);
        let y0 = (self.y as i64).max(other.y as i64);
        let x1 = (self.x as i64 + self.width as i64).min(other.x as i64 + other.width as i64);
        let y1 = (self.y as i64 + self.height as i64).min(other.y as i64 + other.height as i64);
        let side = |a: i64, b: i64| (b - a).clamp(0, u32::MAX as i64) as u32;
        Rect::new(
            x0.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            y0.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            side(x0, x1),
            side(y0, y1),
        )
    }
}

impl fmt::Display for Rect {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(
            f,
            "{{x: {}, y: {}, width: {}, height: {}}}",
            self.x, self.y, self.width, self.height
        )
    }
}
