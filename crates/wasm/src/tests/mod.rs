//! The JavaScript binding, tested in wasm32 under Node
//! (`cargo test -p finger-mouse-wasm --target wasm32-unknown-unknown`, run by
//! wasm-bindgen-test-runner): the golden run through the binding agrees with
//! the native one, and every bad argument throws a readable Error after which
//! the object still works.

// The tests' own checks (a distance, 2^53), compared with nothing native.
#![allow(clippy::disallowed_methods)]

mod autoscroll;
mod calibration;
mod gestures;
#[path = "../../../../tests/support/golden.rs"]
mod golden;
mod keyboard;
mod support;
mod switch;

use crate::{JsPointer, JsReconnect, JsTracker};
use finger_mouse::Estimate;
use finger_mouse_scenes::Scene;
use golden::Row;
use js_sys::{Uint8Array, Uint8ClampedArray};
use support::{assert_msg, err, get, json, message, num};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

/// The core's scene, rendered into JavaScript arrays as the scenes module's
/// `Scene` does (that module is tested in crates/wasm-scenes; this one only
/// needs frames).
struct TestScene(Scene);

impl TestScene {
    fn width(&self) -> u32 {
        self.0.width()
    }

    fn height(&self) -> u32 {
        self.0.height()
    }

    fn initial_box(&self) -> JsValue {
        crate::convert::rect_object(self.0.initial_box()).into()
    }

    fn bytes(&self, i: usize) -> Vec<u8> {
        let mut out = vec![0u8; self.width() as usize * self.height() as usize * 4];
        self.0.render_mut(i, &mut out).unwrap();
        out
    }

    fn render(&self, i: usize) -> Uint8ClampedArray {
        Uint8ClampedArray::from(&self.bytes(i)[..])
    }

    fn render_into(&self, i: usize, rgba: &Uint8Array) {
        rgba.copy_from(&self.bytes(i));
    }

    /// Frame `i` written into `t`'s frame buffer through a `frameBuffer()`
    /// view, as a JavaScript producer does.
    fn render_to_tracker(&self, i: usize, t: &mut JsTracker) {
        self.render_into(i, &t.frame_buffer());
    }

    fn truth(&self, i: usize) -> (f64, f64) {
        let (x, y) = self.0.truth(i).unwrap();
        (x as f64, y as f64)
    }
}

fn scene() -> TestScene {
    TestScene(Scene::named(golden::SCENE, golden::SEED).unwrap())
}

fn first_frame(s: &mut TestScene) -> Uint8ClampedArray {
    s.render(0)
}

fn tracker(s: &mut TestScene, options: &str) -> JsTracker {
    let f = first_frame(s);
    JsTracker::new(
        &f.into(),
        &num(s.width() as f64),
        &num(s.height() as f64),
        &s.initial_box(),
        &json(options),
    )
    .map_err(message)
    .unwrap()
}

fn row(frame: usize, t: &JsTracker) -> Row {
    let estimate = Estimate {
        x: t.x(),
        y: t.y(),
        vx: t.vx(),
        vy: t.vy(),
        confidence: t.confidence(),
        n_eff: t.n_eff(),
        lost: t.lost(),
        reacquired: t.reacquired(),
    };
    Row { frame, estimate }
}

#[wasm_bindgen_test]
fn golden_run_through_the_copying_path_matches_native() {
    let mut s = scene();
    let mut t = tracker(&mut s, r#"{"seed": 1}"#);
    let buf = Uint8Array::new_with_length(s.width() * s.height() * 4);
    let got: Vec<Row> = (1..=golden::FRAMES)
        .map(|i| {
            s.render_into(i, &buf);
            let e = t.track(&buf).map_err(message).unwrap();
            assert_eq!(get(&e, "x").as_f64(), Some(t.x() as f64));
            row(i, &t)
        })
        .collect();
    let worst = golden::compare(&got, &golden::rows(golden::CSV));
    console_log!("largest position difference from the native golden run: {worst} px");
}

#[wasm_bindgen_test]
fn golden_run_through_the_zero_copy_path_matches_native() {
    let mut s = scene();
    let mut t = tracker(&mut s, r#"{"seed": 1}"#);
    let got: Vec<Row> = (1..=golden::FRAMES)
        .map(|i| {
            s.render_to_tracker(i, &mut t);
            t.track_buffer().map_err(message).unwrap();
            row(i, &t)
        })
        .collect();
    let worst = golden::compare(&got, &golden::rows(golden::CSV));
    console_log!("largest position difference from the native golden run: {worst} px");
}

/// The arguments of a good `new Tracker(rgba, width, height, box)`: the
/// golden scene's first frame, its size and its starting box.
fn good_tracker_arguments() -> (JsValue, JsValue, JsValue, JsValue) {
    let mut s = scene();
    let f: JsValue = first_frame(&mut s).into();
    let (w, h) = (num(s.width() as f64), num(s.height() as f64));
    (f, w, h, s.initial_box())
}

/// `new Tracker(rgba, width, height, box, options)` with the options as JSON.
fn new(
    rgba: &JsValue,
    w: &JsValue,
    h: &JsValue,
    b: &JsValue,
    o: &str,
) -> Result<JsTracker, JsError> {
    JsTracker::new(rgba, w, h, b, &json(o))
}

#[wasm_bindgen_test]
fn bad_tracker_options_throw_readable_errors() {
    let (f, w, h, b) = good_tracker_arguments();
    assert_msg(
        new(&f, &w, &h, &b, r#"{"partciles": 50}"#),
        &[
            "unknown option 'partciles'",
            "did you mean 'particles'",
            "method, particles",
        ],
    );
    assert_msg(
        new(&f, &w, &h, &b, r#"{"particles": "fifty"}"#),
        &["particles = \"fifty\"", "whole number"],
    );
    assert_msg(
        new(&f, &w, &h, &b, r#"{"particles": 0}"#),
        &["particles = 0", "from 1 to 100000"],
    );
    assert_msg(
        new(&f, &w, &h, &b, r#"{"particles": 1e9}"#),
        &["particles = 1000000000", "from 1 to 100000"],
    );
    assert_msg(
        new(&f, &w, &h, &b, r#"{"particles": 2.5}"#),
        &["particles = 2.5"],
    );
    assert_msg(
        new(&f, &w, &h, &b, r#"{"method": "kalman"}"#),
        &[
            "unknown method 'kalman'",
            "adaptive, velocity, general, mean-shift",
        ],
    );
    assert_msg(new(&f, &w, &h, &b, r#"{"method": 3}"#), &["method = 3"]);
    assert_msg(
        new(&f, &w, &h, &b, r#"{"lambda": -1}"#),
        &["lambda = -1", "from 0 to 1000"],
    );
    assert_msg(
        new(&f, &w, &h, &b, r#"{"redetect": "yes"}"#),
        &["redetect = \"yes\"", "true or false"],
    );
    assert_msg(new(&f, &w, &h, &b, r#"{"seed": -1}"#), &["seed = -1"]);
    assert_msg(
        new(&f, &w, &h, &b, r#"{"refine": 11}"#),
        &["refine = 11", "from 0 to 10"],
    );
    assert_msg(new(&f, &w, &h, &b, r#"{"refine": 1.5}"#), &["refine = 1.5"]);
    assert_msg(
        new(&f, &w, &h, &b, r#"{"meanShift": {"eps": 1}}"#),
        &["unknown option 'meanShift.eps'", "maxIterations, epsilon"],
    );
    assert_msg(
        new(&f, &w, &h, &b, r#""adaptive""#),
        &["options must be an object"],
    );
}

#[wasm_bindgen_test]
fn bad_boxes_sizes_and_frames_throw_readable_errors() {
    let (f, w, h, b) = good_tracker_arguments();
    assert_msg(
        new(
            &f,
            &w,
            &h,
            &json(r#"{"x": 400, "y": 0, "width": 18, "height": 18}"#),
            "{}",
        ),
        &["is not inside the 352×240 frame"],
    );
    assert_msg(
        new(
            &f,
            &w,
            &h,
            &json(r#"{"x": 10, "y": 10, "width": 2, "height": 18}"#),
            "{}",
        ),
        &["too small"],
    );
    assert_msg(
        new(
            &f,
            &w,
            &h,
            &json(r#"{"x": 10, "y": 10, "width": 18}"#),
            "{}",
        ),
        &["box.height is missing"],
    );
    assert_msg(
        new(
            &f,
            &w,
            &h,
            &json(r#"{"x": "10", "y": 10, "width": 18, "height": 18}"#),
            "{}",
        ),
        &["box.x = \"10\""],
    );
    assert_msg(
        new(&f, &w, &h, &JsValue::NULL, "{}"),
        &["box must be an object"],
    );
    assert_msg(new(&f, &num(-1.0), &h, &b, "{}"), &["width = -1"]);
    assert_msg(
        new(&f, &num(10000.0), &h, &b, "{}"),
        &["width = 10000", "from 1 to 8192"],
    );
    assert_msg(
        new(&f, &w, &json("\"240\""), &b, "{}"),
        &["height = \"240\""],
    );
    assert_msg(
        new(&Uint8Array::new_with_length(10).into(), &w, &h, &b, "{}"),
        &["rgba has 10 bytes", "needs 337920"],
    );
    assert_msg(
        new(&json("[1, 2, 3]"), &w, &h, &b, "{}"),
        &[
            "rgba must be a Uint8Array or Uint8ClampedArray",
            "not an array",
        ],
    );
}

/// A tracker made and used normally works, and keeps working after its own
/// calls fail.
#[wasm_bindgen_test]
fn a_tracker_keeps_working_after_its_calls_fail() {
    let mut s = scene();
    let f: JsValue = first_frame(&mut s).into();
    let mut t = tracker(&mut s, r#"{"seed": 1, "particles": 100}"#);
    assert_eq!(t.particle_count(), 100);
    assert_eq!(t.particles().length(), 300);
    assert_msg(
        t.track(&Uint8Array::new_with_length(3).into()),
        &["rgba has 3 bytes"],
    );
    assert_msg(
        t.track(&JsValue::from_str("frame")),
        &["rgba must be a Uint8Array"],
    );
    assert_msg(
        t.reset(
            &f,
            &json(r#"{"x": -5, "y": 0, "width": 18, "height": 18}"#),
            &JsValue::UNDEFINED,
            &JsValue::UNDEFINED,
        ),
        &["not inside"],
    );
    for i in 1..=10 {
        s.render_to_tracker(i, &mut t);
        t.track_buffer().map_err(message).unwrap();
    }
    let (tx, ty) = s.truth(10);
    assert!(
        (t.x() as f64 - tx).hypot(t.y() as f64 - ty) < 3.0,
        "tracking after errors"
    );
    assert!(!t.lost());
}

#[wasm_bindgen_test]
fn seeds_reproduce_and_default_seeds_differ() {
    let mut s = scene();
    let a = tracker(&mut s, "{}");
    let b = tracker(&mut s, "{}");
    assert_ne!(a.seed(), b.seed(), "seeds drawn from getrandom");
    assert!(a.seed() < 2f64.powi(53) && a.seed().fract() == 0.0);
    let c = tracker(&mut s, r#"{"seed": 42}"#);
    assert_eq!(c.seed(), 42.0);
}

#[wasm_bindgen_test]
fn pointer_checks_its_options() {
    let bad = [
        (r#"{"gain": "2"}"#, &["gain = \"2\""][..]),
        (r#"{"gain": 0}"#, &["gain = 0", "greater than 0"]),
        (r#"{"averageFrames": 0}"#, &["averageFrames = 0"]),
        (
            r#"{"mapping": "warp"}"#,
            &["mapping = \"warp\"", "\"relative\" or \"absolute\""],
        ),
        (
            r#"{"dwell": {"timeMS": 5}}"#,
            &["unknown option 'dwell.timeMS'", "did you mean 'timeMs'"],
        ),
        (r#"{"dwell": {"timeMs": -5}}"#, &["dwell.timeMs = -5"]),
        (r#"{"dwell": 5}"#, &["dwell = 5", "an object, true"]),
        (r#"{"oneEuro": {"beta": "x"}}"#, &["oneEuro.beta = \"x\""]),
        (
            r#"{"acceleration": {"fastFactor": 0.1}}"#,
            &["acceleration.fastFactor"],
        ),
        (
            r#"{"validRegion": {"x": 1, "y": 2, "width": 3}}"#,
            &["validRegion.height is missing"],
        ),
        (
            r#"{"validRegion": {"x": 0, "y": 0, "width": 9999, "height": 10}}"#,
            &["validRegion.width = 9999"],
        ),
        (r#"{"cameraWidth": 1}"#, &["cameraWidth = 1"]),
        (
            r#"{"pageWidht": 100}"#,
            &["unknown option 'pageWidht'", "did you mean 'pageWidth'"],
        ),
    ];
    for (o, parts) in bad {
        assert_msg(JsPointer::new(&json(o)), parts);
    }
}

#[wasm_bindgen_test]
fn pointer_options_read_back_and_a_failed_call_changes_nothing() {
    let mut p = JsPointer::new(&json(
        r#"{"cameraWidth": 352, "cameraHeight": 240, "dwell": true, "oneEuro": {"beta": 0.02}}"#,
    ))
    .map_err(message)
    .unwrap();
    let opts: JsValue = p.options().into();
    assert_eq!(get(&get(&opts, "oneEuro"), "beta").as_f64(), Some(0.02));
    assert_eq!(get(&get(&opts, "dwell"), "timeMs").as_f64(), Some(1000.0));
    assert!(get(&opts, "acceleration").is_null());
    // A failed setOptions changes nothing.
    assert_msg(
        p.set_options(&json(r#"{"gain": 2, "deadZone": -1}"#)),
        &["deadZone = -1"],
    );
    assert_eq!(get(&p.options(), "gain").as_f64(), Some(1.0));
    p.set_options(&json(r#"{"dwell": {"timeMs": 800}, "oneEuro": false}"#))
        .map_err(message)
        .unwrap();
    let opts: JsValue = p.options().into();
    assert_eq!(get(&get(&opts, "dwell"), "timeMs").as_f64(), Some(800.0));
    assert_eq!(get(&get(&opts, "dwell"), "radius").as_f64(), Some(25.0));
    assert!(get(&opts, "oneEuro").is_null());
}

#[wasm_bindgen_test]
fn pointer_moves_loses_and_pauses_after_bad_calls() {
    let mut p = JsPointer::new(&json(r#"{"cameraWidth": 352, "cameraHeight": 240}"#))
        .map_err(message)
        .unwrap();
    assert_msg(p.set_page_size(&num(0.0), &num(10.0)), &["pageWidth = 0"]);
    assert_msg(p.recenter(&num(f64::NAN), &num(1.0)), &["x = NaN"]);
    p.set_page_size(&num(1000.0), &num(500.0))
        .map_err(message)
        .unwrap();
    p.recenter(&JsValue::UNDEFINED, &JsValue::UNDEFINED)
        .map_err(message)
        .unwrap();
    assert_eq!((p.x(), p.y()), (499.5, 249.5));
    let s = p.update(100.0, 100.0, 0.0);
    assert_eq!(get(&s, "status").as_string().as_deref(), Some("still"));
    let mut moved = false;
    for i in 1..10 {
        let s = p.update(100.0 + 5.0 * i as f64, 100.0, 33.0 * i as f64);
        moved |= get(&s, "moved").as_bool().unwrap();
    }
    assert!(moved && p.x() > 499.5);
    let s = p.update(f64::NAN, f64::NAN, 400.0);
    assert_eq!(get(&s, "status").as_string().as_deref(), Some("lost"));
    p.pause();
    assert!(p.paused());
    let s = p.update(1.0, 1.0, 433.0);
    assert_eq!(get(&s, "status").as_string().as_deref(), Some("paused"));
    p.resume();
    assert!(!p.paused());
}

#[wasm_bindgen_test]
fn reconnect_schedule_and_its_errors() {
    let mut r = JsReconnect::new(&JsValue::UNDEFINED).unwrap();
    assert_eq!(r.schedule(), vec![500.0, 1000.0, 2000.0, 4000.0]);
    assert_eq!(r.start(), Some(500.0));
    assert_eq!(r.failed(&"no-camera".into()).unwrap(), Some(1000.0));
    assert_eq!(r.attempt(), 2);
    assert!(err(r.failed(&num(3.0))).contains("code = 3 is not allowed"));
    // Still working after the throw; a withdrawn permission ends it.
    assert_eq!(r.failed(&"permission-denied".into()).unwrap(), None);
    assert_eq!(r.attempt(), 0);

    let r = JsReconnect::new(&json(r#"{"attempts": 2, "firstDelayMs": 100}"#)).unwrap();
    assert_eq!(r.schedule(), vec![100.0, 200.0]);
    assert_eq!(r.attempts(), 2);
    let e = err(JsReconnect::new(&json(r#"{"attempt": 2}"#)));
    assert!(
        e.contains("unknown option 'reconnect.attempt': did you mean 'attempts'?"),
        "{e}"
    );
    let e = err(JsReconnect::new(&json(r#"{"attempts": 2.5}"#)));
    assert!(e.contains("attempts = 2.5 is not allowed"), "{e}");
    let e = err(JsReconnect::new(&json(r#"{"factor": 0}"#)));
    assert!(
        e.contains("factor = 0 is not allowed: it must be a number from 1 to 10"),
        "{e}"
    );
    let e = err(JsReconnect::new(&json(r#"{"maxDelayMs": "4 s"}"#)));
    assert!(e.contains("maxDelayMs = \"4 s\" is not allowed"), "{e}");
    assert!(err(JsReconnect::new(&num(1.0))).contains("reconnect must be an object"));
}
