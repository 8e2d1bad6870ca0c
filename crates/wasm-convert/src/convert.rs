//! Converting and checking JavaScript values: numbers, whole numbers, seeds,
//! frame sizes and boxes, and the errors that name a bad one
//! (`name = value is not allowed: it must be …`).
//!
//! JavaScript's own coercions (`"fifty" >>> 0 === 0`) never reach the core:
//! every argument arrives as a `JsValue` and is checked here. Ranges are the
//! core's business; the checks here only guard the conversion to a Rust type.
//!
//! The converters called from the options tables and from every class are
//! not inlined (`#[inline(never)]`): at the wasm profile's `opt-level = 3`
//! each call site would get a copy, 0.6 KB of the module in all.
//!
//! Reading a JavaScript object can run the caller's code (a getter, a
//! Proxy's traps), which may throw. An exception thrown through wasm leaves
//! the object whose method was running borrowed for good ("recursive use of
//! an object detected" on every later call) and the Rust frames it crossed
//! unfinished, so every read of a caller's object here goes through a call
//! that catches ([`get`], [`own_keys`], [`is_object`]), and what was thrown
//! becomes an `Error` that names what could not be read (issue 28).

use finger_mouse::error::{Error, f64_text};
use finger_mouse::frame::{Frame, MAX_DIMENSION, Rect, check_dimensions};
use js_sys::{Array, Object, Reflect};
use wasm_bindgen::prelude::*;

/// What every fallible call of the binding returns: a `JsError` becomes a
/// thrown JavaScript `Error`.
pub type JsResult<T> = Result<T, JsError>;

/// The largest integer a JavaScript number holds exactly, `2^53 − 1`.
pub const MAX_SAFE_INTEGER: f64 = 9_007_199_254_740_991.0;

#[wasm_bindgen]
extern "C" {
    /// `Array.isArray(v)`, which throws for a revoked Proxy.
    #[wasm_bindgen(catch, js_namespace = Array, js_name = isArray)]
    fn try_is_array(v: &JsValue) -> Result<bool, JsValue>;

    /// `Object.keys(v)`, which runs a Proxy's traps.
    #[wasm_bindgen(catch, js_namespace = Object, js_name = keys)]
    fn try_keys(v: &JsValue) -> Result<Array, JsValue>;
}

/// The core's error as a JavaScript `Error` with its `Display` text.
pub fn core_err(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// A short, person-readable rendering of a JavaScript value for messages.
pub fn describe(v: &JsValue) -> String {
    if v.is_undefined() {
        "undefined".into()
    } else if v.is_null() {
        "null".into()
    } else if let Some(s) = v.as_string() {
        format!("\"{s}\"")
    } else if let Some(b) = v.as_bool() {
        if b { "true" } else { "false" }.into()
    } else if let Some(n) = v.dyn_ref::<js_sys::Number>() {
        String::from(
            n.to_string_with_radix(10)
                .unwrap_or_else(|_| "a number".into()),
        )
    } else if v.is_bigint() {
        "a bigint".into()
    } else if v.is_function() {
        "a function".into()
    } else if v.is_symbol() {
        "a symbol".into()
    } else if try_is_array(v) == Ok(true) {
        "an array".into()
    } else {
        "an object".into()
    }
}

/// `name = v is not allowed: it must be {expected}`.
pub fn not_allowed(name: &str, v: &JsValue, expected: &str) -> JsError {
    JsError::new(&format!(
        "{name} = {} is not allowed: it must be {expected}",
        describe(v)
    ))
}

/// A number (any `typeof v === "number"`, NaN included: ranges are the core's
/// business, and it names NaN as not allowed).
///
/// # Errors
///
/// Throws (a `JsError` naming `name`) when `v` is not a number.
#[inline(never)]
pub fn number(name: &str, v: &JsValue, expected: &str) -> JsResult<f64> {
    v.as_f64().ok_or_else(|| not_allowed(name, v, expected))
}

/// A whole number in `lo..=hi` (the range check here only guards the
/// conversion to an integer type; the core checks its own ranges).
///
/// # Errors
///
/// Throws when `v` is not a whole number in `lo..=hi`.
#[inline(never)]
pub fn whole(name: &str, v: &JsValue, lo: f64, hi: f64, expected: &str) -> JsResult<f64> {
    let n = number(name, v, expected)?;
    if n.is_finite() && n.fract() == 0.0 && n >= lo && n <= hi {
        Ok(n)
    } else {
        Err(not_allowed(name, v, expected))
    }
}

/// `true` or `false`.
///
/// # Errors
///
/// Throws when `v` is not `true` or `false`.
#[inline(never)]
pub fn boolean(name: &str, v: &JsValue) -> JsResult<bool> {
    v.as_bool()
        .ok_or_else(|| not_allowed(name, v, "true or false"))
}

/// A string.
///
/// # Errors
///
/// Throws when `v` is not a string.
#[inline(never)]
pub fn string(name: &str, v: &JsValue, expected: &str) -> JsResult<String> {
    v.as_string().ok_or_else(|| not_allowed(name, v, expected))
}

/// Reads `seed`: a whole number from 0 to 2^53 − 1 or a bigint from 0 to
/// 2^64 − 1.
///
/// # Errors
///
/// Throws when `v` is neither such a number nor such a bigint.
pub fn seed(v: &JsValue) -> JsResult<u64> {
    const EXPECTED: &str = "a whole number from 0 to 2^53 − 1 (or a bigint from 0 to 2^64 − 1)";
    if v.is_bigint() {
        return u64::try_from(v.clone()).map_err(|_| not_allowed("seed", v, EXPECTED));
    }
    Ok(whole("seed", v, 0.0, MAX_SAFE_INTEGER, EXPECTED)? as u64)
}

/// The property `key` of `obj` (`undefined` when it has none), named
/// `name` in messages (`dwell.timeMs`).
///
/// # Errors
///
/// Throws (a `JsError` naming `name`) when reading it threw (a getter, a
/// Proxy's trap).
#[inline(never)]
pub fn get(obj: &JsValue, key: &str, name: &str) -> JsResult<JsValue> {
    Reflect::get(obj, &JsValue::from_str(key))
        .map_err(|e| unreadable(name, "reading it", &e, "plain values"))
}

/// The own enumerable string keys of the object `obj` (`Object.keys`),
/// named `what` in messages.
///
/// # Errors
///
/// Throws (a `JsError` naming `what`) when listing them threw (a Proxy's
/// traps, a revoked Proxy).
pub fn own_keys(obj: &JsValue, what: &str) -> JsResult<Vec<String>> {
    let keys =
        try_keys(obj).map_err(|e| unreadable(what, "listing its keys", &e, "a plain object"))?;
    Ok(keys
        .iter()
        .map(|k| k.as_string().unwrap_or_default())
        .collect())
}

/// `name could not be read: reading it threw "boom"; it must be plain
/// values`: what the caller's code threw while the binding read `name`.
fn unreadable(name: &str, doing: &str, thrown: &JsValue, must_be: &str) -> JsError {
    // An Error's message, itself read through a call that catches; any
    // other value as `describe` says it.
    let message = thrown
        .is_object()
        .then(|| Reflect::get(thrown, &JsValue::from_str("message")).ok())
        .flatten()
        .and_then(|m| m.as_string());
    let what = message.map_or_else(|| describe(thrown), |m| format!("\"{m}\""));
    JsError::new(&format!(
        "{name} could not be read: {doing} threw {what}; it must be {must_be}"
    ))
}

/// Sets the property `key` of `obj`.
pub fn set(obj: &Object, key: &JsValue, value: JsValue) {
    // Setting a property of a fresh plain object cannot fail.
    let _ = Reflect::set(obj, key, &value);
}

/// Whether `v` is an object other than an array (a function counts, as in
/// JavaScript; so does a revoked Proxy, which the reads of its keys refuse).
pub fn is_object(v: &JsValue) -> bool {
    v.is_object() && try_is_array(v) != Ok(true)
}

/// A frame's `width × height` in pixels, checked by the core.
///
/// # Errors
///
/// Throws when either side is not a whole number of pixels from 1 to 8192, or the core refuses the size.
pub fn frame_size(width: &JsValue, height: &JsValue) -> JsResult<(u32, u32)> {
    let expected = "a whole number of pixels from 1 to 8192";
    let max = MAX_DIMENSION as f64;
    let w = whole("width", width, 1.0, max, expected)? as u32;
    let h = whole("height", height, 1.0, max, expected)? as u32;
    check_dimensions(w, h).map_err(core_err)?;
    Ok((w, h))
}

/// The core's frame over `buffer` (`w × h × 4` bytes of RGBA).
///
/// # Errors
///
/// Throws when the core refuses the frame (a buffer of another length).
pub fn frame(buffer: &[u8], w: u32, h: u32) -> JsResult<Frame<'_>> {
    Frame::new(buffer, w, h).map_err(core_err)
}

/// A box `{x, y, width, height}` (any object with those properties, a
/// `DOMRect` included). Values are rounded to whole pixels.
///
/// # Errors
///
/// Throws when `v` is not such an object, a side is missing, could not be
/// read or is not a finite number, or the width or height is negative.
pub fn rect(name: &str, v: &JsValue) -> JsResult<Rect> {
    if !is_object(v) {
        return Err(JsError::new(&format!(
            "{name} must be an object {{x, y, width, height}} in pixels, not {}",
            describe(v)
        )));
    }
    let mut out = [0.0f64; 4];
    for (slot, key) in out.iter_mut().zip(["x", "y", "width", "height"]) {
        let path = format!("{name}.{key}");
        let raw = get(v, key, &path)?;
        if raw.is_undefined() {
            return Err(JsError::new(&format!(
                "{path} is missing: {name} must be {{x, y, width, height}} in pixels"
            )));
        }
        let n = number(&path, &raw, "a number of pixels")?;
        if !n.is_finite() || n.abs() > 1.0e9 {
            return Err(not_allowed(&path, &raw, "a finite number of pixels"));
        }
        *slot = n.round();
    }
    let [x, y, w, h] = out;
    if w < 0.0 || h < 0.0 {
        return Err(JsError::new(&format!(
            "{name} has a negative width or height ({}×{}): width and height must be at \
             least 3 pixels",
            f64_text(w),
            f64_text(h)
        )));
    }
    Ok(Rect::new(
        x as i32,
        y as i32,
        w.min(u32::MAX as f64) as u32,
        h.min(u32::MAX as f64) as u32,
    ))
}

/// `{x, y, width, height}` of a box.
pub fn rect_object(r: Rect) -> Object {
    let o = Object::new();
    set(&o, &"x".into(), r.x.into());
    set(&o, &"y".into(), r.y.into());
    set(&o, &"width".into(), r.width.into());
    set(&o, &"height".into(), r.height.into());
    o
}
