//! `Keyboard` and `WordList` through the binding: presses answer with the
//! events' fields, predictions with their insertions, and bad arguments
//! throw readable errors after which the objects still work.

use super::support::{assert_msg, get, json, num};
use crate::{JsKeyboard, JsWordList};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

/// The index of the first key shown whose label is `label`.
fn key_labelled(k: &JsKeyboard, label: &str) -> JsValue {
    (0..k.key_count())
        .map(|i| num(f64::from(i)))
        .find(|i| k.label(i).ok().as_deref() == Some(label))
        .unwrap_or(JsValue::NULL)
}

#[wasm_bindgen_test]
fn a_press_answers_with_the_events_fields() {
    let mut k = JsKeyboard::new();
    assert_eq!(k.key_count() as usize, k.rows().len());
    let a = key_labelled(&k, "a");
    let p = k.press(&a).unwrap();
    assert_eq!(get(&p, "key").as_string().as_deref(), Some("a"));
    assert_eq!(get(&p, "code").as_string().as_deref(), Some("KeyA"));
    assert_eq!(
        get(&p, "inputType").as_string().as_deref(),
        Some("insertText")
    );
    assert_eq!(get(&p, "data").as_string().as_deref(), Some("a"));
    assert!(get(&p, "move").is_null());
    let shift = key_labelled(&k, "⇧");
    assert_eq!(k.kind(&shift).unwrap(), "shift");
    let p = k.press(&shift).unwrap();
    assert!(get(&p, "inputType").is_null());
    assert!(k.shift());
    assert_eq!(k.label(&a).unwrap(), "A");
    let p = k.press(&a).unwrap();
    assert_eq!(get(&p, "data").as_string().as_deref(), Some("A"));
    let back = key_labelled(&k, "⌫");
    let p = k.press(&back).unwrap();
    assert_eq!(
        get(&p, "inputType").as_string().as_deref(),
        Some("deleteContentBackward")
    );
    assert_eq!(get(&p, "key").as_string().as_deref(), Some("Backspace"));
    let left = key_labelled(&k, "←");
    let p = k.press(&left).unwrap();
    assert_eq!(get(&p, "move").as_string().as_deref(), Some("left"));
    let layer = key_labelled(&k, "123");
    k.press(&layer).unwrap();
    assert_eq!(k.layer(), "symbols");
    assert_eq!(k.label(&num(0.0)).unwrap(), "1");
    k.reset();
    assert_eq!(k.layer(), "letters");
}

#[wasm_bindgen_test]
fn bad_keys_throw_and_the_keyboard_still_works() {
    let mut k = JsKeyboard::new();
    let n = f64::from(k.key_count());
    for bad in [
        num(n),
        num(-1.0),
        num(0.5),
        json("\"a\""),
        JsValue::UNDEFINED,
    ] {
        assert_msg(k.press(&bad), &["key = ", "is not allowed", "keyCount"]);
        assert_msg(k.label(&bad), &["key = "]);
    }
    assert!(k.press(&num(0.0)).is_ok());
    assert_eq!(
        JsKeyboard::placement(&num(600.0), &num(630.0), &num(800.0), &num(300.0)).unwrap(),
        "top"
    );
    assert_eq!(
        JsKeyboard::placement(&num(10.0), &num(30.0), &num(800.0), &num(300.0)).unwrap(),
        "bottom"
    );
    assert_msg(
        JsKeyboard::placement(&json("\"1\""), &num(1.0), &num(1.0), &num(1.0)),
        &["top = \"1\" is not allowed"],
    );
    assert_eq!(
        JsKeyboard::caret_after(&json("\"ab\\ncd\""), &num(4.0), &json("\"up\"")).unwrap(),
        1
    );
    assert_msg(
        JsKeyboard::caret_after(&json("\"ab\""), &num(0.0), &json("\"in\"")),
        &["arrow = \"in\" is not allowed"],
    );
    assert_msg(
        JsKeyboard::caret_after(&json("\"ab\""), &num(-1.0), &json("\"up\"")),
        &["caret = -1"],
    );
}

#[wasm_bindgen_test]
fn a_word_list_predicts_and_refuses_bad_text() {
    let list = JsWordList::new(&json(
        "\"# words\\nthe 100\\nthey 30\\nwatch 4\\nwater 9\\n\"",
    ))
    .unwrap();
    assert_eq!(list.size(), 4);
    let p = list.predict(&json("\"my wa\""), &num(3.0)).unwrap();
    assert_eq!(p.length(), 2);
    assert_eq!(get(&p.get(0), "word").as_string().as_deref(), Some("water"));
    assert_eq!(
        get(&p.get(1), "insert").as_string().as_deref(),
        Some("tch ")
    );
    assert_eq!(list.predict(&json("\"\""), &num(1.0)).unwrap().length(), 1);
    assert_msg(
        list.predict(&json("\"\""), &num(11.0)),
        &["count = 11 is not allowed", "0 to 10"],
    );
    assert_msg(
        list.predict(&num(1.0), &num(1.0)),
        &["before = 1 is not allowed"],
    );
    assert_msg(
        JsWordList::new(&json("\"the\\nof 2\"")),
        &["word list line 1 is not allowed", "no count"],
    );
    assert_msg(
        JsWordList::new(&json("\"the 1\\nThe 2\"")),
        &["'the' is listed twice"],
    );
    assert_msg(JsWordList::new(&json("\"\"")), &["0 words"]);
    assert_msg(JsWordList::new(&num(3.0)), &["text = 3 is not allowed"]);
    assert_eq!(
        list.predict(&json("\"th\""), &num(2.0)).unwrap().length(),
        2
    );
}
