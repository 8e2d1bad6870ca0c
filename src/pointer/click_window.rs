//! [`ClickWindow`]: the dwell action state machine behind an on-screen click
//! window (left, double, right click, drag, scroll), as eViacam and Camera
//! Mouse have.

use super::{ClickAction, ClickGesture, DwellSite};

/// Which gesture each dwell click makes, as chosen in an on-screen click
/// window: a plain click by default; a double click, a right click or a
/// drag (press on one dwell, release on the next) once chosen.
///
/// Rules, exactly:
/// * A dwell on the click window itself ([`DwellSite::Window`]) is always
///   a plain [`ClickGesture::Click`] (it presses the window's button, which
///   chooses an action) and uses up nothing, unless the button is held by a
///   drag.
/// * While a drag holds the button, the next dwell, wherever it is, is
///   [`ClickGesture::Release`]; [`Self::choose`] changes nothing meanwhile.
/// * A dwell on a guarded target ([`DwellSite::Guarded`], a form's submit
///   button) that is not the armed one arms it and gives
///   [`ClickGesture::Confirm`]: nothing is sent and nothing is used up. The
///   next dwell on the same target acts; a dwell anywhere else, or
///   [`Self::cancel`], disarms it. (The pointer's dwell never clicks twice
///   in one place: the second dwell needs the cursor to leave and come
///   back, so holding still does not confirm.)
/// * Otherwise the dwell makes the chosen action's gesture:
///   [`ClickAction::Drag`] gives [`ClickGesture::Press`] and holds the
///   button; [`ClickAction::Scroll`] gives [`ClickGesture::Scroll`] (an
///   autoscroll begins there), on a guarded target too (it sends no click).
/// * Not sticky (the default, Camera Mouse's way): once a double click, a
///   right click, a scroll's start or a whole drag (its release) is done, the action returns
///   to [`ClickAction::Click`]. Sticky: the choice stays until changed.
/// * [`Self::cancel`] lets go of a held button (the tracker lost the tip,
///   the controller stopped) without a dwell.
///
/// # Examples
///
/// ```
/// use finger_mouse::pointer::{ClickAction, ClickGesture, ClickWindow, DwellSite};
///
/// let mut w = ClickWindow::new(false);
/// assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Click);
/// assert!(w.choose(ClickAction::Drag));
/// assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Press);
/// assert!(w.is_pressed());
/// assert_eq!(w.dwell(DwellSite::Window), ClickGesture::Release); // even on the window
/// assert_eq!(w.action(), ClickAction::Click); // not sticky: back to click
///
/// // A submit button: the first dwell arms it, the second clicks.
/// assert_eq!(w.dwell(DwellSite::Guarded(7)), ClickGesture::Confirm);
/// assert_eq!(w.armed(), Some(7));
/// assert_eq!(w.dwell(DwellSite::Guarded(7)), ClickGesture::Click);
/// assert_eq!(w.armed(), None);
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct ClickWindow {
    action: ClickAction,
    sticky: bool,
    pressed: bool,
    armed: Option<u32>,
}

impl ClickWindow {
    /// A click window set to [`ClickAction::Click`]; `sticky`: a chosen
    /// action stays after use.
    pub fn new(sticky: bool) -> Self {
        ClickWindow {
            action: ClickAction::Click,
            sticky,
            pressed: false,
            armed: None,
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

    /// The guarded target armed by the last dwell (its key), if any: the
    /// next dwell on it acts.
    pub fn armed(&self) -> Option<u32> {
        self.armed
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

    /// A dwell completed at `site`: the gesture it makes.
    pub fn dwell(&mut self, site: DwellSite) -> ClickGesture {
        let armed = self.armed.take();
        if self.pressed {
            self.pressed = false;
            self.used();
            return ClickGesture::Release;
        }
        match site {
            DwellSite::Window => return ClickGesture::Click,
            // A scroll sends no click: nothing to confirm.
            DwellSite::Guarded(key) if armed != Some(key) && self.action != ClickAction::Scroll => {
                self.armed = Some(key);
                return ClickGesture::Confirm;
            }
            DwellSite::Guarded(_) | DwellSite::Page => {}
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
            ClickAction::Scroll => {
                self.used();
                ClickGesture::Scroll
            }
        }
    }

    /// Lets go of a held button without a dwell, and disarms a guarded
    /// target; returns whether a button was held (the embedding then sends
    /// the release).
    pub fn cancel(&mut self) -> bool {
        self.armed = None;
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
        for site in [DwellSite::Page, DwellSite::Window, DwellSite::Page] {
            assert_eq!(w.dwell(site), ClickGesture::Click);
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
            assert_eq!(w.dwell(DwellSite::Window), ClickGesture::Click);
            assert_eq!(w.action(), action);
            assert_eq!(w.dwell(DwellSite::Page), gesture);
            assert_eq!(w.action(), ClickAction::Click);
            assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Click);
        }
    }

    #[test]
    fn sticky_keeps_the_choice() {
        let mut w = ClickWindow::new(true);
        assert!(w.is_sticky());
        w.choose(ClickAction::RightClick);
        for _ in 0..3 {
            assert_eq!(w.dwell(DwellSite::Page), ClickGesture::RightClick);
        }
        w.choose(ClickAction::Drag);
        for _ in 0..2 {
            assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Press);
            assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Release);
        }
        assert_eq!(w.action(), ClickAction::Drag);
    }

    #[test]
    fn drag_presses_then_releases_anywhere_and_holds_the_choice() {
        let mut w = ClickWindow::new(false);
        w.choose(ClickAction::Drag);
        assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Press);
        assert!(w.is_pressed());
        // No change of action while the button is held.
        assert!(!w.choose(ClickAction::RightClick));
        assert_eq!(w.action(), ClickAction::Drag);
        assert_eq!(w.dwell(DwellSite::Window), ClickGesture::Release);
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
        w.dwell(DwellSite::Page);
        assert!(w.cancel());
        assert!(!w.is_pressed());
        assert_eq!(w.action(), ClickAction::Click);
        assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Click);
    }

    #[test]
    fn a_guarded_target_acts_on_the_second_dwell_on_it() {
        let mut w = ClickWindow::new(false);
        w.choose(ClickAction::DoubleClick);
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::Confirm);
        // Arming used nothing up.
        assert_eq!(w.action(), ClickAction::DoubleClick);
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::DoubleClick);
        assert_eq!(w.armed(), None);
        // And the next dwell on it must arm it again.
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::Confirm);
    }

    #[test]
    fn a_dwell_elsewhere_or_a_cancel_disarms() {
        let mut w = ClickWindow::new(false);
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::Confirm);
        // Another guarded target arms itself instead.
        assert_eq!(w.dwell(DwellSite::Guarded(2)), ClickGesture::Confirm);
        assert_eq!(w.armed(), Some(2));
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::Confirm);
        // An ordinary target, or the window, disarms.
        assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Click);
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::Confirm);
        assert_eq!(w.dwell(DwellSite::Window), ClickGesture::Click);
        assert_eq!(w.armed(), None);
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::Confirm);
        assert!(!w.cancel());
        assert_eq!(w.armed(), None);
        assert_eq!(w.dwell(DwellSite::Guarded(1)), ClickGesture::Confirm);
    }

    #[test]
    fn a_held_drag_is_released_on_a_guarded_target_without_confirming() {
        let mut w = ClickWindow::new(false);
        w.choose(ClickAction::Drag);
        assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Press);
        assert_eq!(w.dwell(DwellSite::Guarded(3)), ClickGesture::Release);
        assert_eq!(w.armed(), None);
    }

    #[test]
    fn scroll_begins_once_even_on_a_guarded_target_then_back_to_click() {
        let mut w = ClickWindow::new(false);
        assert!(w.choose(ClickAction::Scroll));
        assert_eq!(w.dwell(DwellSite::Window), ClickGesture::Click);
        assert_eq!(w.dwell(DwellSite::Guarded(4)), ClickGesture::Scroll);
        assert_eq!(w.armed(), None);
        assert_eq!(w.action(), ClickAction::Click);
        let mut w = ClickWindow::new(true);
        w.choose(ClickAction::Scroll);
        for _ in 0..2 {
            assert_eq!(w.dwell(DwellSite::Page), ClickGesture::Scroll);
        }
    }
}
