//! `WordList`: the core's [`WordList`] and its [`Prediction`]s.

use crate::convert::{JsResult, set, string, whole};
use finger_mouse::keyboard::{Prediction, WordList};
use js_sys::{Array, Object};
use wasm_bindgen::prelude::*;

/// The most suggestions one prediction gives.
const MAX_SUGGESTIONS: f64 = 10.0;

/// Words and their counts for word prediction (the core [`WordList`]),
/// read from `word count` lines.
///
/// JavaScript: `new WordList(text)`.
#[wasm_bindgen(js_name = WordList)]
pub struct JsWordList {
    list: WordList,
}

#[wasm_bindgen(js_class = WordList)]
impl JsWordList {
    /// The list of `text`: one `word count` a line; empty lines and lines
    /// starting with `#` are skipped.
    ///
    /// # Errors
    ///
    /// Throws when `text` is not a string, a line is not `word count`, a
    /// word comes twice, or the list is empty or holds more than a million
    /// words.
    #[wasm_bindgen(constructor)]
    pub fn new(text: &JsValue) -> JsResult<JsWordList> {
        let text = string("text", text, "a string of `word count` lines")?;
        let list = WordList::parse(&text).map_err(|e| JsError::new(&e.to_string()))?;
        Ok(JsWordList { list })
    }

    /// The number of words.
    #[wasm_bindgen(getter)]
    pub fn size(&self) -> u32 {
        self.list.len() as u32
    }

    /// Up to `count` (0 to 10) words completing the word before the caret,
    /// given the text `before` it, the most frequent first: `[{word,
    /// insert}]`, `insert` the text that choosing it inserts (the word's
    /// letters after those typed, and a space).
    ///
    /// # Errors
    ///
    /// Throws when `before` is not a string or `count` not a whole number
    /// from 0 to 10.
    pub fn predict(&self, before: &JsValue, count: &JsValue) -> JsResult<Array> {
        let before = string("before", before, "a string")?;
        let count = whole(
            "count",
            count,
            0.0,
            MAX_SUGGESTIONS,
            "a whole number from 0 to 10",
        )?;
        let p = Prediction::new(&self.list, &before, count as usize);
        let out = Array::new();
        for (i, w) in p.words().iter().enumerate() {
            let o = Object::new();
            set(&o, &"word".into(), (*w).into());
            set(&o, &"insert".into(), p.insert(i).unwrap_or_default().into());
            out.push(&o);
        }
        Ok(out)
    }
}
