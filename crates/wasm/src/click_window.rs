//! `ClickWindow`: the core's [`ClickWindow`], the dwell action state machine
//! behind the on-screen click window (click, double click, right click,
//! drag, scroll). Actions and gestures go by name: `'click'`, `'double-click'`,
//! `'right-click'`, `'drag'`, `'scroll'`; gestures also `'press'`, `'release'`
//! and `'confirm'` (a guarded target armed: nothing is sent); the gesture
//! `'scroll'` begins an autoscroll (`Autoscroll`) where the dwell completed.

use crate::convert::{JsResult, not_allowed, string, whole};
use crate::options::{Key, Options};
use finger_mouse::pointer::{ClickAction, ClickGesture, ClickWindow, DwellSite};
use wasm_bindgen::prelude::*;

/// The settings of `new ClickWindow(options)`.
#[derive(Default, Clone, Copy)]
struct ClickWindowOptions {
    sticky: bool,
}

/// The options of `new ClickWindow`.
const CLICK_WINDOW_OPTIONS: Options<ClickWindowOptions> =
    Options(&[Key::bool("sticky", |c| &mut c.sticky)]);

/// What an action's name must be.
const ACTIONS: &str = "'click', 'double-click', 'right-click', 'drag' or 'scroll'";

/// The name of an action in JavaScript.
fn action_name(a: ClickAction) -> &'static str {
    match a {
        ClickAction::Click => "click",
        ClickAction::DoubleClick => "double-click",
        ClickAction::RightClick => "right-click",
        ClickAction::Drag => "drag",
        ClickAction::Scroll => "scroll",
    }
}

/// The name of a gesture in JavaScript.
fn gesture_name(g: ClickGesture) -> &'static str {
    match g {
        ClickGesture::Click => "click",
        ClickGesture::DoubleClick => "double-click",
        ClickGesture::RightClick => "right-click",
        ClickGesture::Press => "press",
        ClickGesture::Release => "release",
        ClickGesture::Confirm => "confirm",
        ClickGesture::Scroll => "scroll",
    }
}

/// Which gesture each dwell click makes (the core [`ClickWindow`]): a plain
/// click until the user chooses another action in the click window.
///
/// JavaScript: `new ClickWindow({ sticky }?)`.
#[wasm_bindgen(js_name = ClickWindow)]
pub struct JsClickWindow {
    window: ClickWindow,
}

#[wasm_bindgen(js_class = ClickWindow)]
impl JsClickWindow {
    /// A click window set to `'click'`; `sticky` (default false): a chosen
    /// action stays after use.
    ///
    /// # Errors
    ///
    /// Throws when a key is unknown or `sticky` is not a boolean.
    #[wasm_bindgen(constructor)]
    pub fn new(options: &JsValue) -> JsResult<JsClickWindow> {
        let mut o = ClickWindowOptions::default();
        CLICK_WINDOW_OPTIONS.read(options, "clickWindow", &mut o)?;
        Ok(JsClickWindow {
            window: ClickWindow::new(o.sticky),
        })
    }

    /// The chosen action's name.
    #[wasm_bindgen(getter)]
    pub fn action(&self) -> String {
        action_name(self.window.action()).into()
    }

    /// Whether a chosen action stays after use.
    #[wasm_bindgen(getter)]
    pub fn sticky(&self) -> bool {
        self.window.is_sticky()
    }

    /// Whether a drag holds the button (the next dwell releases it).
    #[wasm_bindgen(getter)]
    pub fn pressed(&self) -> bool {
        self.window.is_pressed()
    }

    /// Chooses the action of the next dwells by name; returns false (and
    /// changes nothing) while a drag holds the button.
    ///
    /// # Errors
    ///
    /// Throws when `action` is not one of the names.
    pub fn choose(&mut self, action: &JsValue) -> JsResult<bool> {
        let name = string("action", action, ACTIONS)?;
        let a = ClickAction::ALL
            .into_iter()
            .find(|&a| action_name(a) == name)
            .ok_or_else(|| not_allowed("action", action, ACTIONS))?;
        Ok(self.window.choose(a))
    }

    /// A dwell completed, on the click window (`onWindow`) or elsewhere:
    /// the gesture's name. `guard`, a whole number the caller keeps per
    /// element, names a guarded target (a form's submit button): the first
    /// dwell on it arms it (`'confirm'`), the next on the same one acts.
    ///
    /// # Errors
    ///
    /// Throws when `guard` is given (not undefined) and is not a whole number
    /// from 0 to 4294967295.
    pub fn dwell(&mut self, on_window: bool, guard: &JsValue) -> JsResult<String> {
        let key = if guard.is_undefined() {
            None
        } else {
            Some(whole(
                "guard",
                guard,
                0.0,
                f64::from(u32::MAX),
                "a whole number from 0 to 4294967295",
            )? as u32)
        };
        let site = match (on_window, key) {
            (true, _) => DwellSite::Window,
            (false, Some(key)) => DwellSite::Guarded(key),
            (false, None) => DwellSite::Page,
        };
        Ok(gesture_name(self.window.dwell(site)).into())
    }

    /// The key of the guarded target the last dwell armed, or undefined.
    #[wasm_bindgen(getter)]
    pub fn armed(&self) -> Option<u32> {
        self.window.armed()
    }

    /// Lets go of a held button without a dwell, and disarms a guarded
    /// target; returns whether a button was held.
    pub fn cancel(&mut self) -> bool {
        self.window.cancel()
    }
}
