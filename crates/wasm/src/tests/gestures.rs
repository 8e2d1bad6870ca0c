//! `Gestures` through the binding: its options are checked and read back,
//! and a pinch drives the pointer as the core does.

use super::support::{assert_msg, get, json, message, num};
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
        (r#"{"lostFrames": 301}"#, &["lostFrames = 301"]),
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
    assert_eq!(get(&o, "scrollHoldMs").as_f64(), Some(330.0));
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

/// A two-marker scene's frame `i` as a JavaScript array.
fn hand_frame(scene: &finger_mouse_scenes::HandScene, i: usize) -> js_sys::Uint8Array {
    let mut out = vec![0u8; scene.width() as usize * scene.height() as usize * 4];
    scene.render_mut(i, &mut out).unwrap();
    js_sys::Uint8Array::from(&out[..])
}

#[wasm_bindgen_test]
fn a_hand_tracker_follows_both_markers_through_both_paths_and_refuses_bad_arguments() {
    use crate::JsHandTracker;
    use finger_mouse_scenes::HandScene;
    let scene = HandScene::named_with_size("click/clean", 1, 352, 240).unwrap();
    let rect = |r: finger_mouse::Rect| -> JsValue { crate::convert::rect_object(r).into() };
    let (w, h) = (num(352.0), num(240.0));
    let first = hand_frame(&scene, 0);
    let new = |thumb: &JsValue, options: &str, hand: &str| {
        JsHandTracker::new(
            &first,
            &w,
            &h,
            &rect(scene.initial_box()),
            thumb,
            &json(options),
            &json(hand),
        )
    };
    assert_msg(
        new(&JsValue::NULL, r#"{"partciles": 5}"#, "{}"),
        &["did you mean 'particles'"],
    );
    assert_msg(
        new(&JsValue::NULL, "{}", r#"{"thumbColor": "purple"}"#),
        &["purple"],
    );
    assert_msg(
        new(&JsValue::NULL, "{}", r#"{"keepApart": 11}"#),
        &["keepApart = 11"],
    );
    assert_msg(new(&json(r#"{"x": 1}"#), "{}", "{}"), &["thumbBox"]);
    let mut copying = new(
        &rect(scene.thumb_box()),
        r#"{"seed": 3}"#,
        r#"{"thumbColor": "blue"}"#,
    )
    .map_err(message)
    .unwrap();
    let mut zero_copy = new(&rect(scene.thumb_box()), r#"{"seed": 3}"#, "{}")
        .map_err(message)
        .unwrap();
    assert_msg(copying.track(&num(1.0)), &["rgba must be"]);
    let mut worst: f32 = 0.0;
    for i in 1..40 {
        let frame = hand_frame(&scene, i);
        copying
            .track(&frame.clone().into())
            .map_err(message)
            .unwrap();
        zero_copy.frame_buffer().set(&frame, 0);
        zero_copy.track_buffer().map_err(message).unwrap();
        // Both paths read the same pixels: the same estimates.
        assert_eq!(
            (copying.x(), copying.thumb_x()),
            (zero_copy.x(), zero_copy.thumb_x()),
            "{i}"
        );
        if let (Some(t), false) = (scene.thumb_truth(i), copying.thumb_lost()) {
            worst = worst.max(
                (copying.thumb_x() - t.0)
                    .abs()
                    .max((copying.thumb_y() - t.1).abs()),
            );
        }
    }
    assert!(worst < 6.0, "thumb off its truth by {worst} px");
    assert!(copying.index_size() > 0.0 && copying.thumb_size() > 0.0);
    let e: JsValue = copying.estimate().into();
    assert_eq!(get(&e, "x").as_f64(), Some(copying.x() as f64));
}
