//! `Gestures` through the binding: its options are checked and read back,
//! and a pinch drives the pointer as the core does.

use super::support::{assert_msg, get, json, message};
use crate::{JsGestures, JsPointer};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

#[wasm_bindgen_test]
fn gestures_check_their_options_and_read_them_back() {
    let bad = [
        (
            r#"{"clicks": "tap"}"#,
            &["clicks = \"tap\"", "'dwell', 'pinch' or 'both'"][..],
        ),
        (r#"{"pinchEnter": 0}"#, &["pinchEnter = 0"]),
        (
            r#"{"pinchEnter": 2, "pinchLeave": 1.5}"#,
            &["pinchLeave = 1.5", "from pinchEnter"],
        ),
        (r#"{"minFrames": 1.5}"#, &["minFrames = 1.5"]),
        (r#"{"lostFrames": 31}"#, &["lostFrames = 31"]),
        (r#"{"scrollGain": 0}"#, &["scrollGain = 0"]),
        (r#"{"scrollHoldMs": "300"}"#, &["scrollHoldMs = \"300\""]),
        (
            r#"{"pinchEnetr": 1}"#,
            &["unknown option 'pinchEnetr'", "did you mean 'pinchEnter'"],
        ),
        ("5", &["options"]),
    ];
    for (o, parts) in bad {
        assert_msg(JsGestures::new(&json(o)), parts);
    }
    let mut g = JsGestures::new(&json(r#"{"clicks": "both", "scrollGain": -2}"#))
        .map_err(message)
        .unwrap();
    let o: JsValue = g.options().into();
    assert_eq!(get(&o, "clicks").as_string().as_deref(), Some("both"));
    assert_eq!(get(&o, "scrollGain").as_f64(), Some(-2.0));
    assert_eq!(get(&o, "scrollHoldMs").as_f64(), Some(300.0));
    // A failed setOptions changes nothing.
    assert_msg(
        g.set_options(&json(r#"{"clicks": "pinch", "dragStart": -1}"#)),
        &["dragStart = -1"],
    );
    assert_eq!(
        get(&g.options(), "clicks").as_string().as_deref(),
        Some("both")
    );
}

#[wasm_bindgen_test]
fn a_pinch_through_the_binding_clicks_at_the_cursor_and_lost_markers_are_nan() {
    let mut p = JsPointer::new(&json(r#"{"cameraWidth": 640, "cameraHeight": 480}"#))
        .map_err(message)
        .unwrap();
    let mut g = JsGestures::new(&JsValue::UNDEFINED)
        .map_err(message)
        .unwrap();
    let mut clicks = 0;
    let mut t = 0.0;
    for gap in [60.0, 60.0, 40.0, 10.0, 10.0, 40.0, 60.0, 60.0] {
        let s: JsValue = g
            .update(&mut p, 300.0, 200.0, 300.0 + gap, 200.0, 20.0, 20.0, t)
            .into();
        let pointer = get(&s, "pointer");
        assert_eq!(get(&pointer, "x").as_f64(), Some(p.x() as f64));
        if get(&s, "press").as_bool() == Some(true) && get(&s, "release").as_bool() == Some(true) {
            clicks += 1;
        }
        assert!(get(&s, "ratio").as_f64().unwrap().is_finite());
        t += 33.0;
    }
    assert_eq!(clicks, 1);
    assert_eq!(g.phase().as_string().as_deref(), Some("open"));
    // No thumb (NaN): the index alone points; the ratio is NaN.
    let s: JsValue = g
        .update(&mut p, 310.0, 200.0, f64::NAN, f64::NAN, 20.0, 0.0, t)
        .into();
    assert!(get(&s, "ratio").as_f64().unwrap().is_nan());
    assert_eq!(
        get(&get(&s, "pointer"), "status").as_string().as_deref(),
        Some("tracking")
    );
    assert!(!g.button());
}
