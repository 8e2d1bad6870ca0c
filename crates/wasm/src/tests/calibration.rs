//! `Calibration` through the binding: the verdicts on the tune side's
//! facing scenes read from a `MarkerFinder`'s buffer, the circle, the mask
//! copied into a caller's array, and every bad argument a readable Error.

use super::support::{assert_msg, get, json, message, num};
use crate::{JsCalibration, JsMarkerFinder};
use finger_mouse_scenes::{Scene, Split};
use js_sys::Uint8ClampedArray;
use wasm_bindgen::prelude::*;
use wasm_bindgen_test::*;

fn tune(name: &str, seed: u64) -> Scene {
    let case = Split::Tune
        .facing_cases()
        .into_iter()
        .find(|c| c.scene == name)
        .unwrap();
    case.scene(seed).unwrap()
}

/// A finder and a calibration for `scene`'s frames, frame 0 in the finder.
fn pair(scene: &Scene) -> (JsMarkerFinder, JsCalibration) {
    let (w, h) = (num(scene.width() as f64), num(scene.height() as f64));
    let mut finder = JsMarkerFinder::new(&w, &h, &JsValue::UNDEFINED)
        .map_err(message)
        .unwrap();
    let cal = JsCalibration::new(&w, &h, &"red".into())
        .map_err(message)
        .unwrap();
    let mut rgba = vec![0u8; (scene.width() * scene.height() * 4) as usize];
    scene.render_mut(0, &mut rgba).unwrap();
    finder.frame_buffer().copy_from(&rgba);
    (finder, cal)
}

#[wasm_bindgen_test]
fn a_red_shirt_is_too_close_and_asks_for_the_circle() {
    let (finder, mut cal) = pair(&tune("reach/red", 1));
    assert!(cal.circle().is_null());
    let v: JsValue = cal.see(&finder).map_err(message).unwrap().into();
    assert_eq!(get(&v, "kind").as_string().as_deref(), Some("tooClose"));
    assert_eq!(get(&v, "suggest").as_string().as_deref(), Some("blue"));
    assert_eq!(get(&v, "also").as_string().as_deref(), Some("green"));
    assert_eq!(get(&get(&v, "place"), "row").as_f64(), Some(2.0));
    assert!(get(&v, "box").is_null());
    let c = cal.circle();
    assert_eq!(get(&c, "radius").as_f64(), Some(18.0));
    // The mask: the shirt's cells in the colour asked, the rest clear.
    assert_eq!((cal.mask_width(), cal.mask_height()), (160, 120));
    let out = Uint8ClampedArray::new_with_length(160 * 120 * 4);
    cal.mask_into(out.as_ref(), &num(0x00ff_ff99u32 as f64))
        .map_err(message)
        .unwrap();
    let bytes = out.to_vec();
    let on = bytes
        .chunks_exact(4)
        .filter(|p| p == &[0, 255, 255, 0x99])
        .count();
    let off = bytes.chunks_exact(4).filter(|p| p == &[0, 0, 0, 0]).count();
    assert!(on > 160 * 120 / 10, "{on}");
    assert_eq!(on + off, 160 * 120);
    cal.reset();
    assert!(cal.circle().is_null());
}

#[wasm_bindgen_test]
fn a_neutral_view_waits_on_the_tape() {
    let (finder, mut cal) = pair(&tune("trace/light", 1));
    let v: JsValue = cal.see(&finder).map_err(message).unwrap().into();
    assert_eq!(get(&v, "kind").as_string().as_deref(), Some("waiting"));
    assert_eq!(
        get(&get(&v, "box"), "width").as_f64().map(|w| w > 8.0),
        Some(true)
    );
    assert!(get(&v, "place").is_null());
    assert!(cal.circle().is_null());
}

#[wasm_bindgen_test]
fn bad_arguments_throw_and_the_calibration_still_works() {
    let (w, h) = (num(64.0), num(48.0));
    assert_msg(
        JsCalibration::new(&w, &h, &"purple".into()),
        &["purple", "red, blue, green"],
    );
    assert_msg(JsCalibration::new(&w, &h, &json(r#"{"hue": 2}"#)), &["hue"]);
    assert_msg(
        JsCalibration::new(&num(0.0), &h, &JsValue::UNDEFINED),
        &["width"],
    );
    let mut cal = JsCalibration::new(&w, &h, &"0,80,200".into())
        .map_err(message)
        .unwrap();
    let other = JsMarkerFinder::new(&num(32.0), &h, &JsValue::UNDEFINED).unwrap();
    assert_msg(cal.see(&other), &["32×48", "64×48"]);
    let small = Uint8ClampedArray::new_with_length(4);
    assert_msg(cal.mask_into(small.as_ref(), &num(0.0)), &["out", "64×48"]);
    assert_msg(
        cal.mask_into(&json("{}"), &num(0.0)),
        &["out", "Uint8Array"],
    );
    let out = Uint8ClampedArray::new_with_length(cal.mask_width() * cal.mask_height() * 4);
    assert_msg(cal.mask_into(out.as_ref(), &num(-1.0)), &["rgba"]);
    assert_msg(cal.mask_into(out.as_ref(), &"red".into()), &["rgba"]);
    let finder = JsMarkerFinder::new(&w, &h, &"blue".into()).unwrap();
    let v: JsValue = cal.see(&finder).map_err(message).unwrap().into();
    assert_eq!(get(&v, "kind").as_string().as_deref(), Some("none"));
    cal.mask_into(out.as_ref(), &num(0.0))
        .map_err(message)
        .unwrap();
}

#[wasm_bindgen_test]
fn a_box_round_a_tape_of_another_colour_learns_it() {
    let (w, h) = (40u32, 30u32);
    let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
    for y in 10..20 {
        for x in 10..20 {
            let i = ((y * w + x) * 4) as usize;
            px[i..i + 3].copy_from_slice(&[30, 72, 190]);
        }
    }
    let (jw, jh) = (num(w as f64), num(h as f64));
    let mut red = JsMarkerFinder::new(&jw, &jh, &JsValue::UNDEFINED).unwrap();
    red.frame_buffer().copy_from(&px);
    let b = json(r#"{"x": 9, "y": 9, "width": 12, "height": 12}"#);
    let learnt = red.learnt_color(&b).map_err(message).unwrap();
    assert_eq!(learnt.as_string().as_deref(), Some("30,72,190"));
    // A finder of the learnt colour finds the tape, and learns nothing new.
    let mut blue = JsMarkerFinder::new(&jw, &jh, &learnt)
        .map_err(message)
        .unwrap();
    blue.frame_buffer().copy_from(&px);
    assert!(!blue.find().unwrap().is_null());
    assert!(blue.learnt_color(&b).unwrap().is_null());
    assert!(red.find().unwrap().is_null());
    assert_msg(red.learnt_color(&json("{}")), &["box"]);
}
