//! [`PointerState`] and [`PointerStatus`]: what one update reports.

/// What the pointer is doing, per update.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum PointerStatus {
    /// The tip is tracked inside the valid region and the rule moved the
    /// cursor (`moved` may still be false when it is pinned at a page edge).
    Tracking,
    /// The tip is tracked inside the valid region but the dead zone holds the
    /// cursor.
    Still,
    /// No tip: the cursor stays where it was.
    Lost,
    /// Paused: nothing moves, nothing clicks.
    Paused,
    /// The tip is tracked but outside the valid region: the cursor stays.
    OutsideRegion,
}

/// The result of one [`Pointer::update`](crate::pointer::Pointer::update).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct PointerState {
    /// Cursor x, page CSS px, in `0..=pageWidth - 1`.
    pub x: f32,
    /// Cursor y, page CSS px, in `0..=pageHeight - 1`.
    pub y: f32,
    /// Whether this update changed the cursor position.
    pub moved: bool,
    /// Dwell progress, 0..=1 (always 0 without dwell).
    pub dwell_progress: f32,
    /// Whether this update is a dwell click (at `x, y`).
    pub click: bool,
    /// What the pointer is doing.
    pub status: PointerStatus,
}
