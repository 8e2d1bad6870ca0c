//! Helpers shared by the wasm32 tests of both modules (crates/wasm and,
//! through `#[path]`, crates/wasm-scenes): JSON and number arguments, and
//! the messages of thrown errors.

use js_sys::{JSON, Reflect};
use wasm_bindgen::prelude::*;

/// A JavaScript value from JSON text.
pub fn json(s: &str) -> JsValue {
    JSON::parse(s).expect("test JSON")
}

/// A JavaScript number.
pub fn num(v: f64) -> JsValue {
    JsValue::from_f64(v)
}

/// The property `k` of `o`.
pub fn get(o: &JsValue, k: &str) -> JsValue {
    Reflect::get(o, &k.into()).unwrap()
}

/// The message of the `Error` a failed call throws.
pub fn message(e: JsError) -> String {
    let v: JsValue = e.into();
    v.dyn_into::<js_sys::Error>()
        .map(|e| String::from(e.message()))
        .unwrap_or_else(|v| format!("not an Error: {v:?}"))
}

/// The message of the error `r` must be.
#[track_caller]
pub fn err<T>(r: Result<T, JsError>) -> String {
    match r {
        Ok(_) => panic!("expected an error"),
        Err(e) => message(e),
    }
}

/// `r` must be an error whose message contains each of `parts`.
#[track_caller]
pub fn assert_msg<T>(r: Result<T, JsError>, parts: &[&str]) {
    let m = err(r);
    for p in parts {
        assert!(m.contains(p), "message {m:?} does not contain {p:?}");
    }
}
