//! `Switch`: the core's [`Switch`], which key and gamepad button presses
//! click (a switch interface, a foot pedal). Key presses go by
//! `KeyboardEvent.code`; the answer of `keyDown` is `'click'`, `'taken'`
//! (the switch's key, which clicks nothing now) or `'page'` (not the
//! switch's).

use crate::convert::{
    JsResult, boolean, describe, get, is_object, not_allowed, number, own_keys, string, whole,
};
use finger_mouse::pointer::{
    MAX_GAMEPADS, MAX_SWITCH_KEYS, Switch, SwitchConfig, SwitchError, SwitchKeys, SwitchPress,
};
use js_sys::Array;
use wasm_bindgen::prelude::*;

/// The keys of `new Switch(options)`, in the order messages list them.
const KEYS: [&str; 3] = ["keys", "gamepad", "debounceMs"];

/// What `keys` takes.
const KEYS_TAKE: &str =
    "'any' or an array of KeyboardEvent.code strings such as ['Space', 'Enter']";

/// Which key and gamepad button presses click (the core [`Switch`]): a
/// press edge of the switch's key (Space, Enter and keypad Enter by
/// default, or any) or of a gamepad's button clicks once, never a key typed
/// into a text field or pressed with Ctrl, Alt or Meta, and never two
/// within `debounceMs`.
///
/// JavaScript: `new Switch({ keys, gamepad, debounceMs }?)`.
#[wasm_bindgen(js_name = Switch)]
pub struct JsSwitch {
    switch: Switch,
}

#[wasm_bindgen(js_class = Switch)]
impl JsSwitch {
    /// A switch with `options` over the defaults (Space, Enter and keypad
    /// Enter, gamepads on, 250 ms debounce).
    ///
    /// # Errors
    ///
    /// Throws when `options` is not an object, a key is unknown, or a value
    /// is of the wrong type or out of range (the core's message).
    #[wasm_bindgen(constructor)]
    pub fn new(options: &JsValue) -> JsResult<JsSwitch> {
        let config = read_config(options)?;
        Ok(JsSwitch {
            switch: Switch::new(config).map_err(|e| JsError::new(&e.to_string()))?,
        })
    }

    /// The switch's keys: `'any'`, or their codes.
    #[wasm_bindgen(getter)]
    pub fn keys(&self) -> JsValue {
        match &self.switch.config().keys {
            SwitchKeys::Any => JsValue::from_str("any"),
            SwitchKeys::Codes(codes) => codes
                .iter()
                .map(|c| JsValue::from_str(c))
                .collect::<Array>()
                .into(),
        }
    }

    /// Whether gamepad buttons are switches.
    #[wasm_bindgen(getter)]
    pub fn gamepad(&self) -> bool {
        self.switch.config().gamepad
    }

    /// The shortest time between two clicks, ms.
    #[wasm_bindgen(getter, js_name = debounceMs)]
    pub fn debounce_ms(&self) -> f64 {
        self.switch.config().debounce_ms
    }

    /// Whether the key `code`, pressed while `typing` (the focus in a text
    /// field) and `modified` (Ctrl, Alt or Meta held), is the switch's (to
    /// keep from the page, on its `keyup` too).
    ///
    /// # Errors
    ///
    /// Throws when `code` is not a string or a flag not a boolean.
    pub fn takes(&self, code: &JsValue, typing: &JsValue, modified: &JsValue) -> JsResult<bool> {
        let code = string("code", code, "a KeyboardEvent.code string")?;
        Ok(self.switch.takes(
            &code,
            boolean("typing", typing)?,
            boolean("modified", modified)?,
        ))
    }

    /// A key went down at `tMs` (`repeat`: the browser's auto-repeat):
    /// `'click'`, `'taken'` or `'page'`.
    ///
    /// # Errors
    ///
    /// Throws when `code` is not a string, a flag not a boolean or `tMs`
    /// not a number.
    #[wasm_bindgen(js_name = keyDown)]
    pub fn key_down(
        &mut self,
        code: &JsValue,
        repeat: &JsValue,
        typing: &JsValue,
        modified: &JsValue,
        t_ms: &JsValue,
    ) -> JsResult<String> {
        let code = string("code", code, "a KeyboardEvent.code string")?;
        let repeat = boolean("repeat", repeat)?;
        let typing = boolean("typing", typing)?;
        let modified = boolean("modified", modified)?;
        let t = number("tMs", t_ms, "a time in ms")?;
        let press = self.switch.key_down(&code, repeat, typing, modified, t);
        Ok(match press {
            SwitchPress::Click => "click",
            SwitchPress::Taken => "taken",
            SwitchPress::Page => "page",
        }
        .into())
    }

    /// Gamepad `pad`'s buttons at `tMs`, one bit a button (bit `i` set:
    /// button `i` down): whether that press clicks (a button went down
    /// since the last poll, not within the debounce).
    ///
    /// # Errors
    ///
    /// Throws when `pad` is not a whole number from 0 to 3, `buttons` not a
    /// whole number from 0 to 4294967295, or `tMs` not a number.
    #[wasm_bindgen(js_name = gamepadButtons)]
    pub fn gamepad_buttons(
        &mut self,
        pad: &JsValue,
        buttons: &JsValue,
        t_ms: &JsValue,
    ) -> JsResult<bool> {
        let pad = pad_index(pad)?;
        let buttons = whole(
            "buttons",
            buttons,
            0.0,
            f64::from(u32::MAX),
            "a whole number from 0 to 4294967295 (one bit a button)",
        )? as u32;
        let t = number("tMs", t_ms, "a time in ms")?;
        Ok(self.switch.gamepad(pad, buttons, t))
    }

    /// Gamepad `pad` went away: its buttons count as up.
    ///
    /// # Errors
    ///
    /// Throws when `pad` is not a whole number from 0 to 3.
    #[wasm_bindgen(js_name = gamepadGone)]
    pub fn gamepad_gone(&mut self, pad: &JsValue) -> JsResult<()> {
        self.switch.gamepad_gone(pad_index(pad)?);
        Ok(())
    }
}

/// A gamepad's index, 0 to [`MAX_GAMEPADS`] − 1.
fn pad_index(pad: &JsValue) -> JsResult<usize> {
    Ok(whole(
        "pad",
        pad,
        0.0,
        (MAX_GAMEPADS - 1) as f64,
        "a whole number from 0 to 3 (Gamepad.index)",
    )? as usize)
}

/// `new Switch`'s options over the defaults (`undefined` and `null`: the
/// defaults), each key named `switch.key` in messages.
fn read_config(options: &JsValue) -> JsResult<SwitchConfig> {
    let mut c = SwitchConfig::default();
    if options.is_undefined() || options.is_null() {
        return Ok(c);
    }
    if !is_object(options) {
        return Err(JsError::new(&format!(
            "switch must be an object such as {{ keys: ['Space'] }}, not {}",
            describe(options)
        )));
    }
    for key in own_keys(options, "switch")? {
        if !KEYS.contains(&key.as_str()) {
            return Err(JsError::new(&format!(
                "unknown option 'switch.{key}': the known keys of switch are {}",
                KEYS.join(", ")
            )));
        }
    }
    let keys = get(options, "keys", "switch.keys")?;
    if !keys.is_undefined() {
        c.keys = read_keys(&keys)?;
    }
    let gamepad = get(options, "gamepad", "switch.gamepad")?;
    if !gamepad.is_undefined() {
        c.gamepad = boolean("switch.gamepad", &gamepad)?;
    }
    let debounce = get(options, "debounceMs", "switch.debounceMs")?;
    if !debounce.is_undefined() {
        c.debounce_ms = number(
            "switch.debounceMs",
            &debounce,
            "a number of ms from 0 to 2000",
        )?;
    }
    Ok(c)
}

/// `keys`: `'any'`, or an array of strings (the core checks each code).
fn read_keys(v: &JsValue) -> JsResult<SwitchKeys> {
    if v.as_string().as_deref() == Some("any") {
        return Ok(SwitchKeys::Any);
    }
    if !v.is_object() || is_object(v) {
        return Err(not_allowed("switch.keys", v, KEYS_TAKE));
    }
    let length = whole(
        "switch.keys.length",
        &get(v, "length", "switch.keys")?,
        0.0,
        1e6,
        "the length of an array",
    )? as u32;
    if length as usize > MAX_SWITCH_KEYS {
        return Err(JsError::new(
            &SwitchError::TooManyKeys(length as usize).to_string(),
        ));
    }
    let mut codes = Vec::with_capacity(length as usize);
    for i in 0..length {
        let name = format!("switch.keys[{i}]");
        let code = get(v, &i.to_string(), &name)?;
        codes.push(string(
            &name,
            &code,
            "a KeyboardEvent.code string such as 'Space'",
        )?);
    }
    Ok(SwitchKeys::Codes(codes))
}
