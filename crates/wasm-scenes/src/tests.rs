//! The scenes module, tested in wasm32 under Node
//! (`cargo test -p finger-mouse-scenes-wasm --target wasm32-unknown-unknown`):
//! a scene renders the core's frames and truth, and every bad argument
//! throws a readable Error.

// Shared with the main module's tests, which use all of it.
#[allow(dead_code)]
#[path = "../../wasm/src/tests/support.rs"]
mod support;

use crate::JsScene;
use finger_mouse_scenes::{Scene, frame_stamp};
use js_sys::Uint8Array;
use support::{assert_msg, get, message, num};
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

fn scene(width: &JsValue, height: &JsValue) -> JsScene {
    JsScene::new(&"518".into(), &num(1.0), width, height)
        .map_err(message)
        .unwrap()
}

#[wasm_bindgen_test]
fn a_scene_renders_the_cores_frames_and_truth() {
    let core = Scene::named_with_size("518", 1, 640, 480).unwrap();
    let mut s = scene(&num(640.0), &num(480.0));
    assert_eq!((s.width(), s.height(), s.len()), (640, 480, core.len()));
    let mut want = vec![0u8; 640 * 480 * 4];
    core.render_mut(7, &mut want).unwrap();
    assert_eq!(s.render(&num(7.0)).map_err(message).unwrap().to_vec(), want);
    let into = Uint8Array::new_with_length(640 * 480 * 4);
    let u = JsValue::UNDEFINED;
    s.render_into(&num(7.0), &into, &u)
        .map_err(message)
        .unwrap();
    assert_eq!(into.to_vec(), want);
    s.render_into(&num(7.0), &into, &JsValue::FALSE)
        .map_err(message)
        .unwrap();
    assert_eq!(into.to_vec(), want);
    assert_eq!(frame_stamp::read(&want, 640, 480), None, "no stamp unasked");
    // Stamped: the index reads back, and only the stamp's corner changed.
    s.render_into(&num(7.0), &into, &JsValue::TRUE)
        .map_err(message)
        .unwrap();
    let stamped = into.to_vec();
    assert_eq!(frame_stamp::read(&stamped, 640, 480), Some(7));
    let side = frame_stamp::block_side(640) as usize;
    let changed =
        |row: usize| (0..640 * 4).any(|k| stamped[row * 640 * 4 + k] != want[row * 640 * 4 + k]);
    assert!(changed(0), "the stamp is drawn");
    assert!(
        (side..480).all(|row| !changed(row)),
        "below the stamp, the frame is the core's"
    );
    let truth = s.truth(&num(7.0)).map_err(message).unwrap();
    let (x, y) = core.truth(7).unwrap();
    assert_eq!(get(&truth, "x").as_f64(), Some(x as f64));
    assert_eq!(get(&truth, "y").as_f64(), Some(y as f64));
    assert_eq!(
        get(&s.initial_box().into(), "width").as_f64(),
        Some(core.initial_box().width as f64)
    );
}

#[wasm_bindgen_test]
fn scene_checks_its_arguments() {
    let u = JsValue::UNDEFINED;
    assert_msg(
        JsScene::new(&"nope".into(), &num(1.0), &u, &u),
        &["unknown scene 'nope'", "518"],
    );
    assert_msg(
        JsScene::new(&num(518.0), &num(1.0), &u, &u),
        &["name = 518"],
    );
    let mut s = scene(&u, &u);
    let (n, last) = (
        format!("frame = {}", s.len()),
        format!("from 0 to {}", s.len() - 1),
    );
    assert_msg(s.truth(&num(s.len() as f64)), &[&n, &last]);
    assert_msg(s.truth(&num(-1.0)), &["frame = -1"]);
    assert_msg(
        s.render_into(&num(0.0), &Uint8Array::new_with_length(4), &u),
        &["rgba has 4 bytes but a 352×240 frame needs"],
    );
    assert_msg(
        s.render_into(
            &num(0.0),
            &Uint8Array::new_with_length(352 * 240 * 4),
            &num(1.0),
        ),
        &["stamp = 1", "true or false"],
    );
    assert_msg(
        JsScene::new(&"518".into(), &num(1.0), &num(0.0), &u),
        &["width = 0"],
    );
}
