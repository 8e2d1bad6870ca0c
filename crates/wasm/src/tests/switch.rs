//! `Switch` through the binding: its options read and refused with their
//! names, the press decisions by name, and a switch that still works after
//! a throw.

use super::support::{err, json, num};
use crate::JsSwitch;
use js_sys::Array;
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

fn key(s: &mut JsSwitch, code: &str, repeat: bool, typing: bool, t: f64) -> String {
    s.key_down(
        &code.into(),
        &repeat.into(),
        &typing.into(),
        &false.into(),
        &num(t),
    )
    .unwrap()
}

#[wasm_bindgen_test]
fn switch_defaults_and_decisions_by_name() {
    let mut s = JsSwitch::new(&JsValue::UNDEFINED).unwrap();
    let keys: Vec<String> = Array::from(&s.keys())
        .iter()
        .map(|k| k.as_string().unwrap())
        .collect();
    assert_eq!(keys, ["Space", "Enter", "NumpadEnter"]);
    assert!(s.gamepad());
    assert_eq!(s.debounce_ms(), 250.0);
    assert_eq!(key(&mut s, "Space", false, false, 0.0), "click");
    assert_eq!(key(&mut s, "Space", true, false, 50.0), "taken");
    assert_eq!(key(&mut s, "Enter", false, false, 100.0), "taken");
    assert_eq!(key(&mut s, "KeyA", false, false, 900.0), "page");
    assert_eq!(key(&mut s, "Enter", false, true, 900.0), "page");
    assert!(
        s.takes(&"Enter".into(), &false.into(), &false.into())
            .unwrap()
    );
    assert!(
        !s.takes(&"Enter".into(), &false.into(), &true.into())
            .unwrap()
    );
    // A gamepad's press edge, then held.
    assert!(
        s.gamepad_buttons(&num(2.0), &num(1.0), &num(1000.0))
            .unwrap()
    );
    assert!(
        !s.gamepad_buttons(&num(2.0), &num(1.0), &num(1500.0))
            .unwrap()
    );
    s.gamepad_gone(&num(2.0)).unwrap();
    assert!(
        s.gamepad_buttons(&num(2.0), &num(1.0), &num(2000.0))
            .unwrap()
    );
}

#[wasm_bindgen_test]
fn switch_options_and_bad_arguments_are_named() {
    let s = JsSwitch::new(&json(
        r#"{"keys": "any", "gamepad": false, "debounceMs": 0}"#,
    ))
    .unwrap();
    assert_eq!(s.keys().as_string().as_deref(), Some("any"));
    assert!(!s.gamepad());
    let s = JsSwitch::new(&json(r#"{"keys": ["F13"]}"#)).unwrap();
    assert_eq!(
        Array::from(&s.keys()).get(0).as_string().as_deref(),
        Some("F13")
    );
    for (options, says) in [
        (r#"{"keys": []}"#, "switch.keys = [] is not allowed"),
        (
            r#"{"keys": "Space"}"#,
            "switch.keys = \"Space\" is not allowed: it must be 'any' or an array",
        ),
        (
            r#"{"keys": {"0": "Space"}}"#,
            "switch.keys = an object is not allowed",
        ),
        (
            r#"{"keys": ["Space", 5]}"#,
            "switch.keys[1] = 5 is not allowed",
        ),
        (
            r#"{"keys": ["Sp ace"]}"#,
            "switch.keys: 'Sp ace' is not a key code",
        ),
        (
            r#"{"gamepad": 1}"#,
            "switch.gamepad = 1 is not allowed: it must be true or false",
        ),
        (
            r#"{"debounceMs": 2001}"#,
            "switch.debounceMs = 2001 is not allowed",
        ),
        (
            r#"{"debounceMs": "fast"}"#,
            "switch.debounceMs = \"fast\" is not allowed",
        ),
        (
            r#"{"pedal": true}"#,
            "unknown option 'switch.pedal': the known keys of switch are keys, gamepad, debounceMs",
        ),
    ] {
        let e = err(JsSwitch::new(&json(options)));
        assert!(e.contains(says), "{options}: {e}");
    }
    let many = r#"{"keys": ["F1","F2","F3","F4","F5","F6","F7","F8","F9","F10","F11","F12","F13","F14","F15","F16","F17"]}"#;
    assert!(err(JsSwitch::new(&json(many))).contains("lists 17 keys: it may list at most 16"));
    assert!(err(JsSwitch::new(&num(1.0))).contains("switch must be an object"));

    let mut s = JsSwitch::new(&JsValue::NULL).unwrap();
    let e = err(s.key_down(
        &num(32.0),
        &false.into(),
        &false.into(),
        &false.into(),
        &num(0.0),
    ));
    assert!(e.contains("code = 32 is not allowed"), "{e}");
    let e = err(s.key_down(
        &"Space".into(),
        &num(0.0),
        &false.into(),
        &false.into(),
        &num(0.0),
    ));
    assert!(e.contains("repeat = 0 is not allowed"), "{e}");
    assert!(
        err(s.gamepad_buttons(&num(4.0), &num(1.0), &num(0.0))).contains("pad = 4 is not allowed")
    );
    assert!(
        err(s.gamepad_buttons(&num(0.0), &num(-1.0), &num(0.0)))
            .contains("buttons = -1 is not allowed")
    );
    assert!(err(s.gamepad_gone(&num(0.5))).contains("pad = 0.5 is not allowed"));
    // Still working.
    assert_eq!(key(&mut s, "Space", false, false, 0.0), "click");
}
