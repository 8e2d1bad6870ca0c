//! [`Switch`]: clicking by a switch, a foot pedal or a key, beside the
//! dwell and the pinch; [`SwitchConfig`], [`SwitchKeys`], [`SwitchPress`],
//! [`SwitchError`].
//!
//! A USB switch interface or foot pedal appears to the browser as a
//! keyboard (most send Space or Enter, some an F-key) or as a gamepad
//! whose buttons are the switches. [`Switch`] decides which key presses
//! and gamepad button presses count as one click: each press edge once
//! (a held key's auto-repeat and a held button never click again), never
//! a key typed into a text field or pressed with Ctrl, Alt or Meta (the
//! page's typing and shortcuts are left alone), and never two within
//! [`SwitchConfig::debounce_ms`] (a switch that bounces, a tremor).

use std::fmt;

/// The most keys a switch may be given.
pub const MAX_SWITCH_KEYS: usize = 16;

/// The most gamepads watched (the Gamepad API's slots in Chromium).
pub const MAX_GAMEPADS: usize = 4;

/// The longest debounce, ms.
pub const MAX_DEBOUNCE_MS: f64 = 2000.0;

/// Which keys are the switch: any key (the page's typing and shortcuts
/// aside), or those listed by their `KeyboardEvent.code` (the physical
/// key: `"Space"`, `"Enter"`, `"F13"`), whatever the layout.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum SwitchKeys {
    /// Every key.
    Any,
    /// The keys with these codes.
    Codes(Vec<String>),
}

impl Default for SwitchKeys {
    /// Space, Enter and the keypad's Enter: what switch interfaces send
    /// out of the box.
    fn default() -> Self {
        SwitchKeys::Codes(vec!["Space".into(), "Enter".into(), "NumpadEnter".into()])
    }
}

/// The settings of a [`Switch`].
#[derive(Debug, Clone, PartialEq)]
pub struct SwitchConfig {
    /// Which keys are the switch (default: Space, Enter, keypad Enter).
    pub keys: SwitchKeys,
    /// Whether a gamepad's buttons are switches too (default true).
    pub gamepad: bool,
    /// The shortest time between two presses that click, ms, 0 to
    /// [`MAX_DEBOUNCE_MS`] (default 250): a press sooner after the last
    /// click is taken (not the page's) but clicks nothing.
    pub debounce_ms: f64,
}

impl Default for SwitchConfig {
    fn default() -> Self {
        SwitchConfig {
            keys: SwitchKeys::default(),
            gamepad: true,
            debounce_ms: 250.0,
        }
    }
}

/// A setting of [`SwitchConfig`] that is not allowed; its `Display` names
/// the setting as JavaScript spells it (`switch.keys`, `switch.debounceMs`).
#[derive(Debug, Clone, PartialEq)]
pub enum SwitchError {
    /// No key listed (`SwitchKeys::Codes` empty).
    NoKeys,
    /// More than [`MAX_SWITCH_KEYS`] keys.
    TooManyKeys(usize),
    /// A key code that is not one: empty, longer than 32 characters, or not
    /// ASCII letters and digits.
    BadKey(String),
    /// The debounce is not a number from 0 to [`MAX_DEBOUNCE_MS`].
    Debounce(f64),
}

impl fmt::Display for SwitchError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            SwitchError::NoKeys => f.write_str(
                "switch.keys = [] is not allowed: it must list at least one key code (such as 'Space'), or be 'any'",
            ),
            SwitchError::TooManyKeys(n) => write!(
                f,
                "switch.keys lists {n} keys: it may list at most {MAX_SWITCH_KEYS}"
            ),
            // The key quoted by hand and the number by the crate's own
            // writer: Debug and float Display would add their formatting
            // code to the wasm module.
            SwitchError::BadKey(k) => write!(
                f,
                "switch.keys: '{k}' is not a key code: it must be a KeyboardEvent.code such as 'Space', 'Enter' or 'F13' (letters and digits)"
            ),
            SwitchError::Debounce(v) => write!(
                f,
                "switch.debounceMs = {} is not allowed: it must be a number of ms from 0 to {MAX_DEBOUNCE_MS}",
                crate::error::f64_text(*v)
            ),
        }
    }
}

impl std::error::Error for SwitchError {}

impl SwitchConfig {
    /// Checks every setting.
    ///
    /// # Errors
    ///
    /// [`SwitchError`] for the first setting that is not allowed.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::pointer::{SwitchConfig, SwitchKeys};
    ///
    /// assert!(SwitchConfig::default().validate().is_ok());
    /// let bad = SwitchConfig { keys: SwitchKeys::Codes(vec!["Sp ace".into()]), ..SwitchConfig::default() };
    /// assert!(bad.validate().unwrap_err().to_string().contains("not a key code"));
    /// ```
    pub fn validate(&self) -> Result<(), SwitchError> {
        if let SwitchKeys::Codes(codes) = &self.keys {
            if codes.is_empty() {
                return Err(SwitchError::NoKeys);
            }
            if codes.len() > MAX_SWITCH_KEYS {
                return Err(SwitchError::TooManyKeys(codes.len()));
            }
            if let Some(bad) = codes.iter().find(|c| !is_key_code(c)) {
                return Err(SwitchError::BadKey(bad.clone()));
            }
        }
        if !(0.0..=MAX_DEBOUNCE_MS).contains(&self.debounce_ms) {
            return Err(SwitchError::Debounce(self.debounce_ms));
        }
        Ok(())
    }
}

/// Whether `code` can be a `KeyboardEvent.code`: 1 to 32 ASCII letters and
/// digits.
fn is_key_code(code: &str) -> bool {
    (1..=32).contains(&code.len()) && code.bytes().all(|b| b.is_ascii_alphanumeric())
}

/// What a key press is, as [`Switch::key_down`] decides.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum SwitchPress {
    /// A switch press: click now.
    Click,
    /// A switch key, but no click (its auto-repeat, or within the
    /// debounce): the embedding still keeps it from the page.
    Taken,
    /// Not the switch: the page's own key.
    Page,
}

/// Which key and gamepad button presses click (see the module's rules).
/// Time is passed in, ms, so that it is testable without a clock.
///
/// # Examples
///
/// ```
/// use finger_mouse::pointer::{Switch, SwitchConfig, SwitchPress};
///
/// let mut s = Switch::new(SwitchConfig::default()).unwrap();
/// assert_eq!(s.key_down("Space", false, false, false, 0.0), SwitchPress::Click);
/// assert_eq!(s.key_down("Space", true, false, false, 40.0), SwitchPress::Taken); // held
/// assert_eq!(s.key_down("KeyA", false, false, false, 900.0), SwitchPress::Page);
/// assert_eq!(s.key_down("Space", false, true, false, 900.0), SwitchPress::Page); // typed into a field
/// // A gamepad's button 0 goes down, stays down, comes up, goes down again.
/// assert!(s.gamepad(0, 0b1, 1000.0));
/// assert!(!s.gamepad(0, 0b1, 1016.0));
/// assert!(!s.gamepad(0, 0, 1032.0));
/// assert!(s.gamepad(0, 0b1, 1600.0));
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Switch {
    config: SwitchConfig,
    /// When the last press clicked, ms (None: none yet).
    last_click_ms: Option<f64>,
    /// Each gamepad's buttons held at its last poll, one bit a button.
    held: [u32; MAX_GAMEPADS],
}

impl Switch {
    /// A switch with `config`.
    ///
    /// # Errors
    ///
    /// [`SwitchError`] when `config` does not validate.
    pub fn new(config: SwitchConfig) -> Result<Self, SwitchError> {
        config.validate()?;
        Ok(Switch {
            config,
            last_click_ms: None,
            held: [0; MAX_GAMEPADS],
        })
    }

    /// The settings.
    pub fn config(&self) -> &SwitchConfig {
        &self.config
    }

    /// Whether the key `code` (a `KeyboardEvent.code`), pressed with
    /// `modified` (Ctrl, Alt or Meta held) while `typing` (the focus is in a
    /// text field), is the switch's: not while typing, not with a
    /// modifier, and one of the keys (any, with [`SwitchKeys::Any`]).
    pub fn takes(&self, code: &str, typing: bool, modified: bool) -> bool {
        if typing || modified {
            return false;
        }
        match &self.config.keys {
            SwitchKeys::Any => true,
            SwitchKeys::Codes(codes) => codes.iter().any(|c| c == code),
        }
    }

    /// A key went down at `t_ms` (`repeat`: the browser's auto-repeat of a
    /// held key): [`SwitchPress::Click`] for a switch press that clicks,
    /// [`SwitchPress::Taken`] for the switch's key that does not (held, or
    /// within the debounce of the last click), [`SwitchPress::Page`] for a
    /// key that is not the switch's ([`Self::takes`]).
    pub fn key_down(
        &mut self,
        code: &str,
        repeat: bool,
        typing: bool,
        modified: bool,
        t_ms: f64,
    ) -> SwitchPress {
        if !self.takes(code, typing, modified) {
            return SwitchPress::Page;
        }
        if !repeat && self.click_at(t_ms) {
            SwitchPress::Click
        } else {
            SwitchPress::Taken
        }
    }

    /// Gamepad `pad`'s buttons at `t_ms` (bit `i` set: button `i` is
    /// down, buttons past 31 left out): whether a button went down since
    /// the last poll and that press clicks (not within the debounce).
    /// False for a pad past [`MAX_GAMEPADS`], and always false when
    /// [`SwitchConfig::gamepad`] is off.
    pub fn gamepad(&mut self, pad: usize, buttons: u32, t_ms: f64) -> bool {
        if !self.config.gamepad {
            return false;
        }
        let Some(held) = self.held.get_mut(pad) else {
            return false;
        };
        let went_down = buttons & !*held != 0;
        *held = buttons;
        went_down && self.click_at(t_ms)
    }

    /// Gamepad `pad` went away: its buttons count as up.
    pub fn gamepad_gone(&mut self, pad: usize) {
        if let Some(held) = self.held.get_mut(pad) {
            *held = 0;
        }
    }

    /// Whether a press at `t_ms` clicks (none within the debounce before
    /// it; time going backwards counts as a new start), and if so notes it.
    fn click_at(&mut self, t_ms: f64) -> bool {
        let t = if t_ms.is_finite() { t_ms } else { 0.0 };
        if let Some(last) = self.last_click_ms
            && t >= last
            && t - last < self.config.debounce_ms
        {
            return false;
        }
        self.last_click_ms = Some(t);
        true
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn codes(list: &[&str]) -> SwitchKeys {
        SwitchKeys::Codes(list.iter().map(|s| s.to_string()).collect())
    }

    #[test]
    fn the_listed_keys_click_and_others_are_the_pages() {
        let mut s = Switch::new(SwitchConfig {
            keys: codes(&["F13", "Enter"]),
            ..SwitchConfig::default()
        })
        .unwrap();
        assert_eq!(
            s.key_down("F13", false, false, false, 0.0),
            SwitchPress::Click
        );
        assert_eq!(
            s.key_down("Enter", false, false, false, 500.0),
            SwitchPress::Click
        );
        assert_eq!(
            s.key_down("Space", false, false, false, 1000.0),
            SwitchPress::Page
        );
        // Ctrl+Enter, and Enter typed into a field, stay the page's.
        assert_eq!(
            s.key_down("Enter", false, false, true, 2000.0),
            SwitchPress::Page
        );
        assert_eq!(
            s.key_down("Enter", false, true, false, 3000.0),
            SwitchPress::Page
        );
        assert!(s.takes("F13", false, false));
        assert!(!s.takes("F13", true, false));
    }

    #[test]
    fn any_key_is_the_switch_but_typing_and_shortcuts() {
        let mut s = Switch::new(SwitchConfig {
            keys: SwitchKeys::Any,
            ..SwitchConfig::default()
        })
        .unwrap();
        assert_eq!(
            s.key_down("KeyQ", false, false, false, 0.0),
            SwitchPress::Click
        );
        assert_eq!(
            s.key_down("KeyQ", false, true, false, 1000.0),
            SwitchPress::Page
        );
        assert_eq!(
            s.key_down("KeyQ", false, false, true, 1000.0),
            SwitchPress::Page
        );
    }

    #[test]
    fn a_held_key_clicks_once_and_presses_within_the_debounce_do_not_click() {
        let mut s = Switch::new(SwitchConfig::default()).unwrap();
        assert_eq!(
            s.key_down("Space", false, false, false, 100.0),
            SwitchPress::Click
        );
        // Auto-repeat, long after: still held, no click.
        assert_eq!(
            s.key_down("Space", true, false, false, 900.0),
            SwitchPress::Taken
        );
        // A bounce 249 ms after the click: taken, no click; at 250 ms it clicks.
        let mut s = Switch::new(SwitchConfig::default()).unwrap();
        assert_eq!(
            s.key_down("Space", false, false, false, 0.0),
            SwitchPress::Click
        );
        assert_eq!(
            s.key_down("Space", false, false, false, 249.0),
            SwitchPress::Taken
        );
        assert_eq!(
            s.key_down("Space", false, false, false, 250.0),
            SwitchPress::Click
        );
        // A taken press does not move the debounce on.
        assert_eq!(
            s.key_down("Enter", false, false, false, 400.0),
            SwitchPress::Taken
        );
        assert_eq!(
            s.key_down("Enter", false, false, false, 500.0),
            SwitchPress::Click
        );
        // Time going backwards (a new clock) starts afresh; so does NaN.
        assert_eq!(
            s.key_down("Enter", false, false, false, 10.0),
            SwitchPress::Click
        );
        let mut s = Switch::new(SwitchConfig::default()).unwrap();
        assert_eq!(
            s.key_down("Enter", false, false, false, f64::NAN),
            SwitchPress::Click
        );
    }

    #[test]
    fn no_debounce_clicks_every_press() {
        let mut s = Switch::new(SwitchConfig {
            debounce_ms: 0.0,
            ..SwitchConfig::default()
        })
        .unwrap();
        for t in 0..5 {
            assert_eq!(
                s.key_down("Space", false, false, false, f64::from(t)),
                SwitchPress::Click
            );
        }
    }

    #[test]
    fn a_gamepad_button_clicks_on_its_press_edge() {
        let mut s = Switch::new(SwitchConfig::default()).unwrap();
        assert!(!s.gamepad(1, 0, 0.0));
        assert!(s.gamepad(1, 0b100, 16.0));
        assert!(!s.gamepad(1, 0b100, 300.0), "held");
        // Another button going down while the first is held is a new press.
        assert!(s.gamepad(1, 0b110, 600.0));
        // A second pad keeps its own buttons; its press is debounced with the first's.
        assert!(!s.gamepad(0, 0b1, 700.0));
        assert!(!s.gamepad(0, 0b1, 1000.0), "held");
        assert!(s.gamepad(0, 0b11, 1300.0));
        // A pad that went away and comes back with a button down presses.
        s.gamepad_gone(0);
        assert!(s.gamepad(0, 0b1, 2000.0));
        // Pads past the last slot are not watched.
        assert!(!s.gamepad(MAX_GAMEPADS, 1, 3000.0));
        s.gamepad_gone(MAX_GAMEPADS);
    }

    #[test]
    fn the_gamepad_can_be_off() {
        let mut s = Switch::new(SwitchConfig {
            gamepad: false,
            ..SwitchConfig::default()
        })
        .unwrap();
        assert!(!s.gamepad(0, 1, 0.0));
        assert_eq!(
            s.key_down("Space", false, false, false, 0.0),
            SwitchPress::Click
        );
    }

    #[test]
    fn bad_settings_are_refused_with_their_names() {
        let with = |keys| SwitchConfig {
            keys,
            ..SwitchConfig::default()
        };
        assert_eq!(
            Switch::new(with(codes(&[]))).unwrap_err(),
            SwitchError::NoKeys
        );
        let many: Vec<String> = (0..=MAX_SWITCH_KEYS).map(|i| format!("F{i}")).collect();
        assert_eq!(
            Switch::new(with(SwitchKeys::Codes(many))).unwrap_err(),
            SwitchError::TooManyKeys(MAX_SWITCH_KEYS + 1)
        );
        for bad in ["", " ", "Space Bar", "Ä", &"K".repeat(33)] {
            let e = Switch::new(with(codes(&[bad]))).unwrap_err();
            assert_eq!(e, SwitchError::BadKey(bad.to_string()));
            assert!(e.to_string().starts_with("switch.keys: "), "{e}");
        }
        for d in [-1.0, MAX_DEBOUNCE_MS + 1.0, f64::NAN, f64::INFINITY] {
            let c = SwitchConfig {
                debounce_ms: d,
                ..SwitchConfig::default()
            };
            assert!(
                Switch::new(c)
                    .unwrap_err()
                    .to_string()
                    .contains("switch.debounceMs")
            );
        }
        assert!(SwitchError::NoKeys.to_string().contains("'any'"));
        assert!(
            SwitchError::TooManyKeys(17)
                .to_string()
                .contains("at most 16")
        );
        let ok = Switch::new(with(codes(&["K".repeat(32).as_str()]))).unwrap();
        assert_eq!(ok.config().debounce_ms, 250.0);
    }
}
