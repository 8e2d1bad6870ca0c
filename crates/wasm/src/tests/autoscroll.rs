//! `Autoscroll` through the binding: its options are checked and read back,
//! and a scroll begun, driven and ended gives the core's steps.

use super::support::{assert_msg, get, json, message};
use crate::{JsAutoscroll, JsClickWindow};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

#[wasm_bindgen_test]
fn autoscroll_checks_its_options_and_reads_them_back() {
    let bad = [
        (r#"{"deadZone": -1}"#, &["deadZone = -1"][..]),
        (r#"{"speed": 0}"#, &["speed = 0"]),
        (r#"{"maxSpeed": "fast"}"#, &["maxSpeed = \"fast\""]),
        (r#"{"returnMs": 20000}"#, &["returnMs = 20000"]),
        (r#"{"edge": 600}"#, &["edge = 600"]),
        (r#"{"edgeMs": -5}"#, &["edgeMs = -5"]),
        (
            r#"{"deadzone": 10}"#,
            &["unknown option 'deadzone'", "did you mean 'deadZone'"],
        ),
        ("5", &["options"]),
    ];
    for (o, parts) in bad {
        assert_msg(JsAutoscroll::new(&json(o)), parts);
    }
    let a = JsAutoscroll::new(&json(r#"{"edge": 40, "speed": 4}"#))
        .map_err(message)
        .unwrap();
    let o: JsValue = a.options().into();
    assert_eq!(get(&o, "edge").as_f64(), Some(40.0));
    assert_eq!(get(&o, "speed").as_f64(), Some(4.0));
    assert_eq!(get(&o, "deadZone").as_f64(), Some(30.0));
    assert_eq!(get(&o, "maxSpeed").as_f64(), Some(3000.0));
}

#[wasm_bindgen_test]
fn a_scroll_begun_by_the_click_window_steps_and_ends_at_the_origin() {
    let mut w = JsClickWindow::new(&JsValue::UNDEFINED)
        .map_err(message)
        .unwrap();
    assert!(
        w.choose(&JsValue::from_str("scroll"))
            .map_err(message)
            .unwrap()
    );
    assert_eq!(w.action(), "scroll");
    let gesture = w
        .dwell(false, &JsValue::UNDEFINED)
        .map_err(message)
        .unwrap();
    assert_eq!(gesture, "scroll");
    assert_eq!(w.action(), "click");

    let mut a = JsAutoscroll::new(&JsValue::UNDEFINED)
        .map_err(message)
        .unwrap();
    assert!(!a.scrolling() && !a.takes_dwells());
    a.begin(200.0, 300.0, 1000.0);
    assert!(a.scrolling() && a.takes_dwells());
    assert_eq!((a.origin_x(), a.origin_y()), (Some(200.0), Some(300.0)));
    // 130 px above: (130 − 30) × 8 = 800 px/s up, 40 px in 50 ms.
    assert!(!a.update(200.0, 170.0, 1000.0, 600.0, false));
    assert!(a.update(200.0, 170.0, 1050.0, 600.0, false));
    assert_eq!((a.step_x(), a.step_y()), (0.0, -40.0));
    // No tip: nothing, and the next frame counts no time.
    assert!(!a.update(f64::NAN, f64::NAN, 1100.0, 600.0, false));
    assert!(!a.update(200.0, 170.0, 1150.0, 600.0, false));
    // A dwell beyond the dead zone is taken and holds the speed; one at the origin ends it.
    assert!(a.dwell(200.0, 170.0, false));
    assert!(a.scrolling());
    assert!(a.dwell(205.0, 295.0, false));
    assert!(!a.scrolling());
    assert_eq!(a.origin_x(), None);
    a.begin(200.0, 300.0, 0.0);
    assert!(a.cancel());
    assert_eq!((a.step_x(), a.step_y()), (0.0, 0.0));
}
