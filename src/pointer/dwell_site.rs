//! [`DwellSite`]: where a dwell completed, as the embedding hit-tested it.

/// Where a dwell completed, as the embedding hit-tested it: what
/// [`ClickWindow::dwell`](crate::pointer::ClickWindow::dwell) decides on.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum DwellSite {
    /// On the click window itself (one of its buttons).
    Window,
    /// On the page, on an ordinary target.
    Page,
    /// On the page, on a guarded target: a control whose action cannot be
    /// taken back (a form's submit button), which needs a second dwell to
    /// act. The key names the target; the embedding keeps one key per
    /// element, so that a dwell on another guarded control does not
    /// confirm this one.
    Guarded(u32),
}
