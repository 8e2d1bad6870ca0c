//! [`ClickGesture`]: what one dwell dispatches.

/// What one dwell dispatches, as [`ClickWindow::dwell`](crate::pointer::ClickWindow::dwell)
/// decides it: the events themselves (which element, which fields, focus)
/// are the embedding's to send.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClickGesture {
    /// Press and release the left button, then a click.
    Click,
    /// Two left clicks, then a double click.
    DoubleClick,
    /// Press and release the right button, with the context menu.
    RightClick,
    /// Press the left button and hold it (a drag starts).
    Press,
    /// Release the held left button (the drag ends), then a click where it
    /// was pressed and released.
    Release,
    /// Nothing is sent: the dwell armed a guarded target, and the next dwell
    /// on the same target makes the chosen action's gesture. The embedding
    /// says so on the cursor ("dwell again to confirm").
    Confirm,
    /// No button: an autoscroll begins where the dwell completed (the
    /// embedding starts its [`Autoscroll`](crate::pointer::Autoscroll)
    /// there, on what is under the cursor).
    Scroll,
}
