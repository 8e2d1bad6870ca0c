//! [`Placement`]: where the keyboard goes so that it never covers its field.

/// The keyboard's place: along the bottom or the top of the viewport.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Placement {
    /// Along the bottom (the default).
    Bottom,
    /// Along the top.
    Top,
}

impl Placement {
    /// Where a keyboard `height` px tall goes for a field from `top` to
    /// `bottom` (px, the viewport's) in a viewport `viewport` px tall: at
    /// the bottom when the field's middle is in the upper half, else at the
    /// top; and whichever side leaves the field uncovered when only one
    /// does. Non-finite numbers count as a field at the top.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::keyboard::Placement;
    /// assert_eq!(Placement::for_field(100.0, 130.0, 800.0, 300.0), Placement::Bottom);
    /// assert_eq!(Placement::for_field(600.0, 630.0, 800.0, 300.0), Placement::Top);
    /// // A tall field in the lower half that a keyboard at the top would cover.
    /// assert_eq!(Placement::for_field(200.0, 480.0, 800.0, 300.0), Placement::Bottom);
    /// ```
    pub fn for_field(top: f64, bottom: f64, viewport: f64, height: f64) -> Placement {
        let finite = [top, bottom, viewport, height]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            return Placement::Bottom;
        }
        let covers_bottom = bottom > viewport - height;
        let covers_top = top < height;
        match (covers_bottom, covers_top) {
            (true, false) => Placement::Top,
            (false, true) => Placement::Bottom,
            _ if (top + bottom) / 2.0 > viewport / 2.0 => Placement::Top,
            _ => Placement::Bottom,
        }
    }

    /// The placement's name: `'bottom'` or `'top'`.
    pub fn name(self) -> &'static str {
        match self {
            Placement::Bottom => "bottom",
            Placement::Top => "top",
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_keyboard_leaves_the_field_uncovered_where_it_can() {
        // Middle in the lower half, both sides clear: the top.
        assert_eq!(
            Placement::for_field(450.0, 470.0, 800.0, 200.0),
            Placement::Top
        );
        // Middle in the upper half but a bottom keyboard would cover it.
        assert_eq!(
            Placement::for_field(200.0, 700.0, 800.0, 150.0),
            Placement::Top
        );
        // Either covers it: by the middle.
        assert_eq!(
            Placement::for_field(100.0, 700.0, 800.0, 400.0),
            Placement::Bottom
        );
        assert_eq!(
            Placement::for_field(f64::NAN, 1.0, 800.0, 100.0),
            Placement::Bottom
        );
        assert_eq!(Placement::Top.name(), "top");
    }
}
