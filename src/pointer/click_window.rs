//! [`ClickWindow`]: the dwell action state machine behind an on-screen click
//! window (left, double, right click, drag), as eViacam and Camera Mouse have.

use super::{ClickAction, ClickGesture};

/// Which gesture each dwell click makes, as chosen in an on-screen click
/// window: a plain click by default; a double click, a right click or a
/// drag (press on one dwell, release on the next) once chosen.
///
/// Rules, exactly:
/// * A dwell on the click window itself is always a plain
///   [`ClickGesture::Click`] (it presses the window's button, which chooses
///   an action) and uses up nothing, unless the button is held by a drag.
/// * While a drag holds the button, the next dwell, wherever it is, is
///   [`ClickGesture::Release`]; [`Self::choose`] changes nothing meanwhile.
/// * Otherwise the dwell makes the chosen action's gesture:
///   [`ClickAction::Drag`] gives [`ClickGesture::Press`] and holds the
///   button.
/// * Not sticky (the default, Camera Mouse's way): once a double click, a
///   right click or a whole drag (its release) is done, the action returns
///   to [`ClickAction::Click`]. Sticky: the choice stays until changed.
/// * [`Self::cancel`] lets go of a held button (the tracker lost the tip,
///   the controller stopped) without a dwell.
///
/// # Examples
///
/// ```
/// use finger_mouse::pointer::{ClickAction, ClickGesture, ClickWindow};
///
/// let mut w = ClickWindow::new(false);
/// assert_eq!(w.dwell(false), ClickGesture::Click);
/// assert!(w.choose(ClickAction::Drag));
/// assert_eq!(w.dwell(false), ClickGesture::Press);
/// assert!(w.is_pressed());
/// assert_eq!(w.dwell(true), ClickGesture::Release); // even on the window
/// assert_eq!(w.action(), ClickAction::Click); // not sticky: back to click
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ClickWindow {
    action: ClickAction,
    sticky: bool,
    pressed: bool,
}

impl ClickWindow {
    /// A click window set to [`ClickAction::Click`]; `sticky`: a chosen
    /// action stays after use.
    pub fn new(sticky: bool) -> Self {
        ClickWindow {
            action: ClickAction::Click,
            sticky,
            pressed: false,
        }
    }

    /// The chosen action.
    pub fn action(&self) -> ClickAction {
        self.action
    }

    /// Whether a chosen action stays after use.
    pub fn is_sticky(&self) -> bool {
        self.sticky
    }

    /// Whether a drag holds the button (the next dwell releases it).
    pub fn is_pressed(&self) -> bool {
        self.pressed
    }

    /// Chooses the action of the next dwells; returns false (and changes
    /// nothing) while a drag holds the button.
    pub fn choose(&mut self, action: ClickAction) -> bool {
        if self.pressed {
            return false;
        }
        self.action = action;
        true
    }

    /// A dwell completed, on the click window (`on_window`) or elsewhere:
    /// the gesture it makes.
    pub fn dwell(&mut self, on_window: bool) -> ClickGesture {
        if self.pressed {
            self.pressed = false;
            self.used();
            return ClickGesture::Release;
        }
        if on_window {
            return ClickGesture::Click;
        }
        match self.action {
            ClickAction::Click => ClickGesture::Click,
            ClickAction::DoubleClick => {
                self.used();
                ClickGesture::DoubleClick
            }
            ClickAction::RightClick => {
                self.used();
                ClickGesture::RightClick
            }
            ClickAction::Drag => {
                self.pressed = true;
                ClickGesture::Press
            }
        }
    }

    /// Lets go of a held button without a dwell; returns whether one was
    /// held (the embedding then sends the release).
    pub fn cancel(&mut self) -> bool {
        let was = self.pressed;
        if was {
            self.pressed = false;
            self.used();
        }
        was
    }

    /// An action was carried out: back to a plain click unless sticky.
    fn used(&mut self) {
        if !self.sticky {
            self.action = ClickAction::Click;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn plain_clicks_by_default_and_on_the_window() {
        let mut w = ClickWindow::default();
        for on_window in [false, true, false] {
            assert_eq!(w.dwell(on_window), ClickGesture::Click);
        }
        assert_eq!(w.action(), ClickAction::Click);
        assert!(!w.is_pressed());
    }

    #[test]
    fn double_and_right_click_once_then_back_to_click() {
        for (action, gesture) in [
            (ClickAction::DoubleClick, ClickGesture::DoubleClick),
            (ClickAction::RightClick, ClickGesture::RightClick),
        ] {
            let mut w = ClickWindow::new(false);
            assert!(w.choose(action));
            // A dwell on the window does not use the choice up.
            assert_eq!(w.dwell(true), ClickGesture::Click);
            assert_eq!(w.action(), action);
            assert_eq!(w.dwell(false), gesture);
            assert_eq!(w.action(), ClickAction::Click);
            assert_eq!(w.dwell(false), ClickGesture::Click);
        }
    }

    #[test]
    fn sticky_keeps_the_choice() {
        let mut w = ClickWindow::new(true);
        assert!(w.is_sticky());
        w.choose(ClickAction::RightClick);
        for _ in 0..3 {
            assert_eq!(w.dwell(false), ClickGesture::RightClick);
        }
        w.choose(ClickAction::Drag);
        for _ in 0..2 {
            assert_eq!(w.dwell(false), ClickGesture::Press);
            assert_eq!(w.dwell(false), ClickGesture::Release);
        }
        assert_eq!(w.action(), ClickAction::Drag);
    }

    #[test]
    fn drag_presses_then_releases_anywhere_and_holds_the_choice() {
        let mut w = ClickWindow::new(false);
        w.choose(ClickAction::Drag);
        assert_eq!(w.dwell(false), ClickGesture::Press);
        assert!(w.is_pressed());
        // No change of action while the button is held.
        assert!(!w.choose(ClickAction::RightClick));
        assert_eq!(w.action(), ClickAction::Drag);
        assert_eq!(w.dwell(true), ClickGesture::Release);
        assert!(!w.is_pressed());
        assert_eq!(w.action(), ClickAction::Click);
    }

    #[test]
    fn cancel_lets_go_only_of_a_held_button() {
        let mut w = ClickWindow::new(false);
        assert!(!w.cancel());
        w.choose(ClickAction::Drag);
        assert!(!w.cancel());
        assert_eq!(w.action(), ClickAction::Drag);
        w.dwell(false);
        assert!(w.cancel());
        assert!(!w.is_pressed());
        assert_eq!(w.action(), ClickAction::Click);
        assert_eq!(w.dwell(false), ClickGesture::Click);
    }
}
