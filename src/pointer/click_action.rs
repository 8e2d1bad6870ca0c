//! [`ClickAction`]: what a dwell does, as the user chose it in the click
//! window.

/// What a dwell does, as chosen in the click window (eViacam's and Camera
/// Mouse's buttons): see [`ClickWindow`](crate::pointer::ClickWindow).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum ClickAction {
    /// A left click (the default).
    #[default]
    Click,
    /// Two left clicks, then a double click.
    DoubleClick,
    /// A right click (with the context menu event).
    RightClick,
    /// A drag: the left button pressed on one dwell, released on the next.
    Drag,
    /// A scroll: the dwell begins an autoscroll where it completed
    /// ([`Autoscroll`](crate::pointer::Autoscroll)).
    Scroll,
}

impl ClickAction {
    /// Every action, in the click window's order.
    pub const ALL: [ClickAction; 5] = [
        ClickAction::Click,
        ClickAction::DoubleClick,
        ClickAction::RightClick,
        ClickAction::Drag,
        ClickAction::Scroll,
    ];
}
