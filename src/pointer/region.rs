//! [`Region`]: the valid region, a rectangle of the camera image.

use glam::DVec2;

/// A rectangle of the camera image, `[x, x + width] × [y, y + height]`, in
/// camera pixels (pixel centres at whole numbers).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Region {
    /// Left edge.
    pub x: f32,
    /// Top edge.
    pub y: f32,
    /// Width, at least 1.
    pub width: f32,
    /// Height, at least 1.
    pub height: f32,
}

impl Region {
    /// A region from its top-left corner and size.
    pub const fn new(x: f32, y: f32, width: f32, height: f32) -> Self {
        Region {
            x,
            y,
            width,
            height,
        }
    }

    /// Whether `(x, y)` lies in the region, border included.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::Region;
    /// let r = Region::new(10.0, 20.0, 100.0, 50.0);
    /// assert!(r.contains(10.0, 70.0) && r.contains(110.0, 20.0));
    /// assert!(!r.contains(9.9, 30.0) && !r.contains(f32::NAN, 30.0));
    /// ```
    pub fn contains(&self, x: f32, y: f32) -> bool {
        x >= self.x && x <= self.x + self.width && y >= self.y && y <= self.y + self.height
    }

    /// Width and height, camera px.
    pub(super) fn size(&self) -> DVec2 {
        DVec2::new(self.width as f64, self.height as f64)
    }

    /// Where `p` lies in the region as a fraction of its size: `(0, 0)` at
    /// the top-left corner, `(1, 1)` at the bottom-right one.
    pub(super) fn fraction(&self, p: DVec2) -> DVec2 {
        (p - DVec2::new(self.x as f64, self.y as f64)) / self.size()
    }
}
