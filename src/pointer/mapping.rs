//! [`Mapping`]: how the fingertip position becomes a cursor position.

/// How the fingertip position becomes a cursor position.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Mapping {
    /// Like a mouse: the cursor moves by the tip's averaged displacement
    /// (the thesis rule, see the [module docs](crate::pointer)).
    #[default]
    Relative,
    /// Like a touch screen: the valid region maps onto the page.
    Absolute,
}
