//! `Keyboard`: the core's on-screen [`Keyboard`] (its keys, shift, caps and
//! layers; what each press types) and its [`Placement`]. Keys go by their
//! index among the keys shown (row by row); a press answers with what the
//! page sends: `{key, code, inputType, data, move}`.

use crate::convert::{JsResult, number, set, string, whole};
use finger_mouse::keyboard::{Key, Keyboard, Layer, Placement, Typed, caret_after};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// The on-screen keyboard's state (the core [`Keyboard`]): the layer shown,
/// shift and caps.
///
/// JavaScript: `new Keyboard()`.
#[wasm_bindgen(js_name = Keyboard)]
pub struct JsKeyboard {
    keyboard: Keyboard,
}

/// What an arrow's name is.
fn arrow_name(k: Key) -> Option<&'static str> {
    match k {
        Key::Left => Some("left"),
        Key::Right => Some("right"),
        Key::Up => Some("up"),
        Key::Down => Some("down"),
        _ => None,
    }
}

/// What a key index must be.
const INDEX: &str = "the index of a key shown (a whole number below keyCount)";

impl JsKeyboard {
    /// Key `i` of those shown, or the error naming `name`.
    fn key(&self, name: &str, i: &JsValue) -> JsResult<Key> {
        let n = whole(name, i, 0.0, f64::from(u32::MAX), INDEX)? as usize;
        self.keyboard
            .rows()
            .iter()
            .flat_map(|r| r.iter())
            .nth(n)
            .copied()
            .ok_or_else(|| crate::convert::not_allowed(name, i, INDEX))
    }
}

#[wasm_bindgen(js_class = Keyboard)]
impl JsKeyboard {
    /// The QWERTY keyboard on its letters, shift and caps off.
    #[wasm_bindgen(constructor)]
    pub fn new() -> JsKeyboard {
        JsKeyboard {
            keyboard: Keyboard::new(),
        }
    }

    /// How many keys the layer shown has.
    #[wasm_bindgen(getter, js_name = keyCount)]
    pub fn key_count(&self) -> u32 {
        self.keyboard.rows().iter().map(|r| r.len()).sum::<usize>() as u32
    }

    /// The row of each key shown, in order (a key's row is `rows()[i]`).
    pub fn rows(&self) -> Vec<u32> {
        let mut out = Vec::new();
        for (r, row) in self.keyboard.rows().iter().enumerate() {
            out.extend(std::iter::repeat_n(r as u32, row.len()));
        }
        out
    }

    /// What key `i` is: `'char'`, `'space'`, `'backspace'`, `'enter'`,
    /// `'shift'`, `'caps'`, `'layer'`, `'left'`, `'right'`, `'up'` or
    /// `'down'`.
    ///
    /// # Errors
    ///
    /// Throws when `i` is not the index of a key shown.
    pub fn kind(&self, i: &JsValue) -> JsResult<String> {
        Ok(self.key("key", i)?.name().into())
    }

    /// What key `i` shows now (a letter in the case it would type).
    ///
    /// # Errors
    ///
    /// Throws when `i` is not the index of a key shown.
    pub fn label(&self, i: &JsValue) -> JsResult<String> {
        Ok(self.keyboard.label(self.key("key", i)?))
    }

    /// The layer shown: `'letters'` or `'symbols'`.
    #[wasm_bindgen(getter)]
    pub fn layer(&self) -> String {
        match self.keyboard.layer() {
            Layer::Letters => "letters".into(),
            Layer::Symbols => "symbols".into(),
        }
    }

    /// Whether shift is on (for the next letter).
    #[wasm_bindgen(getter)]
    pub fn shift(&self) -> bool {
        self.keyboard.shift()
    }

    /// Whether caps lock is on.
    #[wasm_bindgen(getter)]
    pub fn caps(&self) -> bool {
        self.keyboard.caps()
    }

    /// Presses key `i`: `{key, code}` (the `KeyboardEvent`'s, as the key
    /// is now), `inputType` (`'insertText'` with `data` the character,
    /// `'deleteContentBackward'`, `'insertLineBreak'` for enter, or null:
    /// an arrow or a key that only changes the keyboard) and `move` (an
    /// arrow's `'left'`, `'right'`, `'up'`, `'down'`, else null).
    ///
    /// # Errors
    ///
    /// Throws when `i` is not the index of a key shown.
    pub fn press(&mut self, i: &JsValue) -> JsResult<Object> {
        let key = self.key("key", i)?;
        let o = Object::new();
        set(&o, &"key".into(), self.keyboard.dom_key(key).into());
        set(&o, &"code".into(), key.code().into());
        let (input, data, arrow) = match self.keyboard.press(key) {
            Typed::Char(c) => (Some("insertText"), Some(c.to_string()), None),
            Typed::Backspace => (Some("deleteContentBackward"), None, None),
            Typed::Enter => (Some("insertLineBreak"), None, None),
            Typed::Arrow(k) => (None, None, arrow_name(k)),
            Typed::Nothing => (None, None, None),
        };
        set(
            &o,
            &"inputType".into(),
            input.map_or(JsValue::NULL, JsValue::from),
        );
        set(
            &o,
            &"data".into(),
            data.map_or(JsValue::NULL, JsValue::from),
        );
        set(
            &o,
            &"move".into(),
            arrow.map_or(JsValue::NULL, JsValue::from),
        );
        Ok(o)
    }

    /// Back to the letters, shift and caps off.
    pub fn reset(&mut self) {
        self.keyboard.reset();
    }

    /// Where a keyboard `height` px tall goes for a field from `top` to
    /// `bottom` in a viewport `viewportHeight` px tall: `'bottom'` or
    /// `'top'`, whichever leaves the field uncovered (the core's
    /// [`Placement::for_field`]).
    ///
    /// # Errors
    ///
    /// Throws when an argument is not a number.
    pub fn placement(
        top: &JsValue,
        bottom: &JsValue,
        viewport_height: &JsValue,
        height: &JsValue,
    ) -> JsResult<String> {
        let n = |name, v| number(name, v, "a number of px");
        Ok(Placement::for_field(
            n("top", top)?,
            n("bottom", bottom)?,
            n("viewportHeight", viewport_height)?,
            n("height", height)?,
        )
        .name()
        .into())
    }

    /// Where an arrow (`'left'`, `'right'`, `'up'`, `'down'`) moves the
    /// caret of a plain-text field holding `text` from `caret` (UTF-16
    /// code units, as `selectionStart`).
    ///
    /// # Errors
    ///
    /// Throws when `text` is not a string, `caret` not a whole number from
    /// 0, or `arrow` not one of the names.
    #[wasm_bindgen(js_name = caretAfter)]
    pub fn caret_after(text: &JsValue, caret: &JsValue, arrow: &JsValue) -> JsResult<u32> {
        const ARROWS: &str = "'left', 'right', 'up' or 'down'";
        let text = string("text", text, "a string")?;
        let caret = whole(
            "caret",
            caret,
            0.0,
            f64::from(u32::MAX),
            "a whole number from 0",
        )? as usize;
        let key = match string("arrow", arrow, ARROWS)?.as_str() {
            "left" => Key::Left,
            "right" => Key::Right,
            "up" => Key::Up,
            "down" => Key::Down,
            _ => return Err(crate::convert::not_allowed("arrow", arrow, ARROWS)),
        };
        Ok(caret_after(&text, caret, key) as u32)
    }
}

impl Default for JsKeyboard {
    fn default() -> Self {
        JsKeyboard::new()
    }
}
