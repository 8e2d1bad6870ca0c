//! The JavaScript binding (`#[wasm_bindgen]`), compiled for `wasm32` only.
//!
//! This is the only file of the crate that knows JavaScript. It converts and
//! validates; every decision is made by the core. The classes are newtypes
//! over the core's types (in the style of rapier.js): [`JsTracker`] over
//! [`Tracker`], [`JsPointer`] over [`Pointer`], [`JsScene`] over
//! [`Scene`](finger_mouse::scenes::Scene). They appear in JavaScript as `Tracker`,
//! `Pointer` and `Scene`; the package's `js/index.d.ts` documents them for
//! JavaScript callers.
//!
//! Rules of the boundary:
//!
//! * Every fallible call returns `Result<_, JsError>`, so a bad argument
//!   throws a JavaScript `Error` whose message is the core [`Error`]'s
//!   `Display` text, or a message from here in the same style
//!   (`name = value is not allowed: it must be …`).
//! * Arguments arrive as `JsValue` / `f64` and are checked here: JavaScript's
//!   own coercions (`"fifty" >>> 0 === 0`) never reach the core.
//! * Options objects are checked for unknown keys (a typo such as `partciles`
//!   throws, naming the known keys).
//! * Nothing here panics on any input: a panic in wasm leaves the module in an
//!   undefined state, so `console_error_panic_hook` only exists to make a bug
//!   readable.
//!
//! The zero-copy hot path: [`JsTracker::frame_buffer`] is a `Uint8Array`
//! view of the tracker's own frame buffer in wasm memory; JavaScript writes a
//! frame there and calls [`JsTracker::track_buffer`], which allocates nothing
//! on either side and returns nothing; the estimate is read through getters
//! (`x`, `y`, `confidence`, `lost`, …).

use finger_mouse::error::{Error, f64_text};
use finger_mouse::frame::{Frame, MAX_DIMENSION, Rect, check_dimensions};
use finger_mouse::pointer::{
    AccelerationConfig, DwellConfig, Mapping, OneEuroConfig, Pointer, PointerConfig, PointerState,
    PointerStatus, Region,
};
use finger_mouse::scenes::Scene;
use finger_mouse::tracking::particle_filter::History;
use finger_mouse::tracking::tracker::{Estimate, METHOD_NAMES, Method, Tracker, TrackerConfig};
use js_sys::{Array, Float32Array, Object, Reflect, Uint8Array, Uint8ClampedArray};
use wasm_bindgen::prelude::*;

/// Installs `console_error_panic_hook` once, when the module is instantiated.
#[wasm_bindgen(start)]
pub fn start() {
    console_error_panic_hook::set_once();
}

/// The module's `WebAssembly.Memory`. Views made by `frameBuffer()` are views
/// of `memory().buffer`; when the memory grows that buffer is replaced (the
/// old one is detached and has `byteLength` 0), and views must be made again.
#[wasm_bindgen(js_name = wasmMemory)]
pub fn wasm_memory() -> JsValue {
    wasm_bindgen::memory()
}

// ---------------------------------------------------------------------------
// Converting and checking JavaScript values
// ---------------------------------------------------------------------------

type JsResult<T> = Result<T, JsError>;

fn core_err(e: Error) -> JsError {
    JsError::new(&e.to_string())
}

/// A short, person-readable rendering of a JavaScript value for messages.
fn describe(v: &JsValue) -> String {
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
    } else if Array::is_array(v) {
        "an array".into()
    } else {
        "an object".into()
    }
}

fn not_allowed(name: &str, v: &JsValue, expected: &str) -> JsError {
    JsError::new(&format!(
        "{name} = {} is not allowed: it must be {expected}",
        describe(v)
    ))
}

/// A number (any `typeof v === "number"`, NaN included: ranges are the core's
/// business, and it names NaN as not allowed).
fn number(name: &str, v: &JsValue, expected: &str) -> JsResult<f64> {
    v.as_f64().ok_or_else(|| not_allowed(name, v, expected))
}

/// A whole number in `lo..=hi` (the range check here only guards the
/// conversion to an integer type; the core checks its own ranges).
fn whole(name: &str, v: &JsValue, lo: f64, hi: f64, expected: &str) -> JsResult<f64> {
    let n = number(name, v, expected)?;
    if n.is_finite() && n.fract() == 0.0 && n >= lo && n <= hi {
        Ok(n)
    } else {
        Err(not_allowed(name, v, expected))
    }
}

fn boolean(name: &str, v: &JsValue) -> JsResult<bool> {
    v.as_bool()
        .ok_or_else(|| not_allowed(name, v, "true or false"))
}

fn string(name: &str, v: &JsValue, expected: &str) -> JsResult<String> {
    v.as_string().ok_or_else(|| not_allowed(name, v, expected))
}

fn get(obj: &JsValue, key: &str) -> JsValue {
    Reflect::get(obj, &JsValue::from_str(key)).unwrap_or(JsValue::UNDEFINED)
}

fn set(obj: &Object, key: &JsValue, value: JsValue) {
    // Setting a property of a fresh plain object cannot fail.
    let _ = Reflect::set(obj, key, &value);
}

fn is_object(v: &JsValue) -> bool {
    v.is_object() && !Array::is_array(v)
}

/// Levenshtein distance, for "did you mean" hints.
fn distance(a: &str, b: &str) -> usize {
    let b: Vec<char> = b.chars().collect();
    let mut row: Vec<usize> = (0..=b.len()).collect();
    for (i, ca) in a.chars().enumerate() {
        let mut prev = row[0];
        row[0] = i + 1;
        for (j, &cb) in b.iter().enumerate() {
            let cur = row[j + 1];
            row[j + 1] = (prev + usize::from(ca != cb)).min(row[j] + 1).min(cur + 1);
            prev = cur;
        }
    }
    row[b.len()]
}

/// An options object: `undefined`/`null` (all defaults) or a plain object
/// whose own keys are all in `known`. `what` names it in messages
/// (`options`, `dwell`, …).
fn options(v: &JsValue, what: &str, known: &[&str]) -> JsResult<Option<JsValue>> {
    if v.is_undefined() || v.is_null() {
        return Ok(None);
    }
    if !is_object(v) {
        return Err(JsError::new(&format!(
            "{what} must be an object such as {{ {}: … }}, not {}",
            known.first().copied().unwrap_or("key"),
            describe(v)
        )));
    }
    for key in Object::keys(v.unchecked_ref::<Object>()).iter() {
        let key = key.as_string().unwrap_or_default();
        if !known.contains(&key.as_str()) {
            let hint = known
                .iter()
                .map(|k| {
                    (
                        distance(&key.to_ascii_lowercase(), &k.to_ascii_lowercase()),
                        k,
                    )
                })
                .min()
                .filter(|(d, _)| *d <= 2)
                .map(|(_, k)| format!("did you mean '{k}'? "))
                .unwrap_or_default();
            let (prefix, of) = if what == "options" {
                (String::new(), "options".to_string())
            } else {
                (format!("{what}."), format!("keys of {what}"))
            };
            return Err(JsError::new(&format!(
                "unknown option '{prefix}{key}': {hint}the known {of} are {}",
                known.join(", ")
            )));
        }
    }
    Ok(Some(v.clone()))
}

/// Calls `f` with the value of each key present (not `undefined`).
fn each(
    obj: &JsValue,
    known: &[&str],
    mut f: impl FnMut(&str, JsValue) -> JsResult<()>,
) -> JsResult<()> {
    for key in known {
        let v = get(obj, key);
        if !v.is_undefined() {
            f(key, v)?;
        }
    }
    Ok(())
}

/// An RGBA buffer argument: a `Uint8Array` or `Uint8ClampedArray` of exactly
/// `expected` bytes. Returns the bytes as a `Uint8Array` (a view over the same
/// memory for a `Uint8ClampedArray`, which costs one small JS object).
fn rgba_array(
    name: &str,
    v: &JsValue,
    expected: usize,
    width: u32,
    height: u32,
) -> JsResult<Uint8Array> {
    let array = if let Some(a) = v.dyn_ref::<Uint8Array>() {
        a.clone()
    } else if let Some(a) = v.dyn_ref::<Uint8ClampedArray>() {
        Uint8Array::new_with_byte_offset_and_length(&a.buffer(), a.byte_offset(), a.length())
    } else {
        return Err(JsError::new(&format!(
            "{name} must be a Uint8Array or Uint8ClampedArray of RGBA pixels (such as \
             ImageData.data), not {}",
            describe(v)
        )));
    };
    if array.length() as usize != expected {
        return Err(JsError::new(&format!(
            "{name} has {} bytes but a {width}×{height} frame needs {expected} \
             (width × height × 4 bytes of RGBA)",
            array.length()
        )));
    }
    Ok(array)
}

/// The buffer of the module's memory (replaced when the memory grows).
fn memory_buffer() -> JsValue {
    wasm_bindgen::memory()
        .unchecked_into::<js_sys::WebAssembly::Memory>()
        .buffer()
}

/// A checked RGBA argument that is still readable (and writable) after wasm
/// memory grows, as any allocation may make it do: when the array is a view
/// of wasm memory (such as another object's `frameBuffer()`), growing
/// detaches it, so it is remembered by its offset and made again on use.
struct Rgba {
    array: Uint8Array,
    /// The byte offset in wasm memory, when `array` is a view of it.
    in_wasm: Option<u32>,
}

impl Rgba {
    fn new(array: Uint8Array) -> Rgba {
        let in_wasm =
            (JsValue::from(array.buffer()) == memory_buffer()).then(|| array.byte_offset());
        Rgba { array, in_wasm }
    }

    /// The array, made again over the current memory if it is a view of
    /// wasm memory; checked to still have `len` bytes.
    fn view(&self, len: usize) -> JsResult<Uint8Array> {
        let view = match self.in_wasm {
            Some(offset) => {
                Uint8Array::new_with_byte_offset_and_length(&memory_buffer(), offset, len as u32)
            }
            None => self.array.clone(),
        };
        if view.length() as usize == len {
            Ok(view)
        } else {
            // Only JavaScript can detach or shrink a buffer, and none runs
            // here; checked anyway, since copying would panic.
            Err(JsError::new(&format!(
                "rgba now has {} bytes instead of {len}: its ArrayBuffer was detached or \
                 resized while it was being read; pass the frame again",
                view.length()
            )))
        }
    }

    /// Copies the bytes into `dst` (of the checked length).
    fn copy_to(&self, dst: &mut [u8]) -> JsResult<()> {
        self.view(dst.len())?.copy_to(dst);
        Ok(())
    }
}

fn frame_size(width: &JsValue, height: &JsValue) -> JsResult<(u32, u32)> {
    let expected = "a whole number of pixels from 1 to 8192";
    let max = MAX_DIMENSION as f64;
    let w = whole("width", width, 1.0, max, expected)? as u32;
    let h = whole("height", height, 1.0, max, expected)? as u32;
    check_dimensions(w, h).map_err(core_err)?;
    Ok((w, h))
}

/// A box `{x, y, width, height}` (any object with those properties, a
/// `DOMRect` included). Values are rounded to whole pixels.
fn rect(name: &str, v: &JsValue) -> JsResult<Rect> {
    if !is_object(v) {
        return Err(JsError::new(&format!(
            "{name} must be an object {{x, y, width, height}} in pixels, not {}",
            describe(v)
        )));
    }
    let mut out = [0.0f64; 4];
    for (slot, key) in out.iter_mut().zip(["x", "y", "width", "height"]) {
        let path = format!("{name}.{key}");
        let raw = get(v, key);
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

fn rect_object(r: Rect) -> Object {
    let o = Object::new();
    set(&o, &"x".into(), r.x.into());
    set(&o, &"y".into(), r.y.into());
    set(&o, &"width".into(), r.width.into());
    set(&o, &"height".into(), r.height.into());
    o
}

// ---------------------------------------------------------------------------
// Tracker
// ---------------------------------------------------------------------------

const TRACKER_KEYS: &[&str] = &[
    "method",
    "particles",
    "sigma",
    "lambda",
    "resampleBelow",
    "seed",
    "redetect",
    "searchBelow",
    "acceptAbove",
    "lostBelow",
    "lostAfter",
    "speedSigma",
    "requireSkin",
    "modelUpdate",
    "updateAbove",
    "history",
    "hueBins",
    "saturationBins",
    "valueBins",
    "minSaturation",
    "minValue",
    "meanShift",
];

const MEAN_SHIFT_KEYS: &[&str] = &["maxIterations", "epsilon"];

/// The largest integer a JavaScript number holds exactly, `2^53 − 1`.
const MAX_SAFE_INTEGER: f64 = 9_007_199_254_740_991.0;

/// Reads `seed`: a whole number from 0 to 2^53 − 1 or a bigint from 0 to
/// 2^64 − 1.
fn seed(v: &JsValue) -> JsResult<u64> {
    const EXPECTED: &str = "a whole number from 0 to 2^53 − 1 (or a bigint from 0 to 2^64 − 1)";
    if v.is_bigint() {
        return u64::try_from(v.clone()).map_err(|_| not_allowed("seed", v, EXPECTED));
    }
    Ok(whole("seed", v, 0.0, MAX_SAFE_INTEGER, EXPECTED)? as u64)
}

/// A seed from the platform's random source (`crypto.getRandomValues`),
/// limited to 53 bits so that `tracker.seed` reports it exactly.
fn random_seed() -> u64 {
    getrandom::u64().unwrap_or(0x5eed) & ((1u64 << 53) - 1)
}

/// `TrackerConfig` from an options object; returns the config and whether a
/// seed was given.
fn tracker_config(v: &JsValue) -> JsResult<(TrackerConfig, bool)> {
    let mut c = TrackerConfig::default();
    let mut seeded = false;
    let Some(obj) = options(v, "options", TRACKER_KEYS)? else {
        return Ok((c, false));
    };
    let f32_of = |k: &str, v: &JsValue| number(k, v, "a number").map(|n| n as f32);
    let bins = |k: &str, v: &JsValue| {
        whole(k, v, 0.0, 255.0, "a whole number from 1 to 16").map(|n| n as u8)
    };
    each(&obj, TRACKER_KEYS, |key, v| {
        match key {
            "method" => {
                let name = string(key, &v, &format!("one of {}", METHOD_NAMES.join(", ")))?;
                c.method = Method::parse(&name).map_err(core_err)?;
            }
            "particles" => {
                c.particles = whole(
                    key,
                    &v,
                    0.0,
                    u32::MAX as f64,
                    "a whole number from 1 to 100000",
                )? as usize;
            }
            "sigma" => c.sigma = Some(f32_of(key, &v)?),
            "lambda" => c.lambda = f32_of(key, &v)?,
            "resampleBelow" => c.resample_below = f32_of(key, &v)?,
            "seed" => {
                c.seed = seed(&v)?;
                seeded = true;
            }
            "redetect" => c.redetect = boolean(key, &v)?,
            "searchBelow" => c.search_below = f32_of(key, &v)?,
            "acceptAbove" => c.accept_above = f32_of(key, &v)?,
            "lostBelow" => c.lost_below = f32_of(key, &v)?,
            "lostAfter" => {
                c.lost_after = whole(
                    key,
                    &v,
                    0.0,
                    u32::MAX as f64,
                    "a whole number from 1 to 10000",
                )? as u32;
            }
            "speedSigma" => c.speed_sigma = f32_of(key, &v)?,
            "requireSkin" => c.require_skin = boolean(key, &v)?,
            "modelUpdate" => c.model_update = f32_of(key, &v)?,
            "updateAbove" => c.update_above = f32_of(key, &v)?,
            "history" => {
                c.history = match string(key, &v, "\"estimate\" or \"particle\"")?.as_str() {
                    "estimate" => History::Estimate,
                    "particle" => History::Particle,
                    _ => return Err(not_allowed(key, &v, "\"estimate\" or \"particle\"")),
                }
            }
            "hueBins" => c.color.hue_bins = bins(key, &v)?,
            "saturationBins" => c.color.saturation_bins = bins(key, &v)?,
            "valueBins" => c.color.value_bins = bins(key, &v)?,
            "minSaturation" => c.color.min_saturation = f32_of(key, &v)?,
            "minValue" => c.color.min_value = f32_of(key, &v)?,
            "meanShift" => {
                if let Some(ms) = options(&v, "meanShift", MEAN_SHIFT_KEYS)? {
                    each(&ms, MEAN_SHIFT_KEYS, |k, v| {
                        let path = format!("meanShift.{k}");
                        match k {
                            "maxIterations" => {
                                c.mean_shift.max_iterations = whole(
                                    &path,
                                    &v,
                                    0.0,
                                    u32::MAX as f64,
                                    "a whole number from 1 to 1000",
                                )?
                                    as u32
                            }
                            _ => c.mean_shift.epsilon = number(&path, &v, "a number")? as f32,
                        }
                        Ok(())
                    })?;
                }
            }
            _ => {}
        }
        Ok(())
    })?;
    c.validate().map_err(core_err)?;
    Ok((c, seeded))
}

/// A fingertip tracker over frames of one size (the core [`Tracker`]), with
/// its own frame buffer for the zero-copy path.
///
/// JavaScript: `new Tracker(rgba, width, height, box, options?)`.
#[wasm_bindgen(js_name = Tracker)]
pub struct JsTracker {
    tracker: Tracker,
    /// `width × height × 4` bytes; never reallocated except by a `reset` to
    /// another frame size.
    buffer: Vec<u8>,
    last: Estimate,
    keys: EstimateKeys,
}

struct EstimateKeys([JsValue; 8]);

impl EstimateKeys {
    fn new() -> Self {
        EstimateKeys(
            [
                "x",
                "y",
                "vx",
                "vy",
                "confidence",
                "nEff",
                "lost",
                "reacquired",
            ]
            .map(JsValue::from_str),
        )
    }
}

#[wasm_bindgen(js_class = Tracker)]
impl JsTracker {
    /// Starts tracking the marker inside `box` of the first frame `rgba`
    /// (`Uint8Array` or `Uint8ClampedArray` of `width × height × 4` bytes).
    #[wasm_bindgen(constructor)]
    pub fn new(
        rgba: &JsValue,
        width: &JsValue,
        height: &JsValue,
        #[wasm_bindgen(js_name = box)] window: &JsValue,
        options: &JsValue,
    ) -> JsResult<JsTracker> {
        let (w, h) = frame_size(width, height)?;
        let window = rect("box", window)?;
        let (mut config, seeded) = tracker_config(options)?;
        if !seeded {
            config.seed = random_seed();
        }
        let len = w as usize * h as usize * 4;
        // Checked and remembered before allocating: the allocation may grow
        // wasm memory and detach `rgba` if it is a view of it.
        let rgba = Rgba::new(rgba_array("rgba", rgba, len, w, h)?);
        let mut buffer = vec![0u8; len];
        rgba.copy_to(&mut buffer)?;
        let tracker = Tracker::new(&frame(&buffer, w, h)?, window, config).map_err(core_err)?;
        Ok(JsTracker {
            last: *tracker.last(),
            tracker,
            buffer,
            keys: EstimateKeys::new(),
        })
    }

    /// Tracks into the frame `rgba` (copied into the tracker's buffer) and
    /// returns `{x, y, vx, vy, confidence, nEff, lost, reacquired}`.
    pub fn track(&mut self, rgba: &JsValue) -> JsResult<Object> {
        let (w, h) = self.tracker.frame_size();
        let array = rgba_array("rgba", rgba, self.buffer.len(), w, h)?;
        array.copy_to(&mut self.buffer);
        self.step()?;
        Ok(self.estimate())
    }

    /// Tracks into the frame already written into [`Self::frame_buffer`]. The
    /// estimate is then read through the getters (`x`, `y`, …). Allocates
    /// nothing.
    #[wasm_bindgen(js_name = trackBuffer)]
    pub fn track_buffer(&mut self) -> JsResult<()> {
        self.step()
    }

    /// Starts again on the frame `rgba` with the marker inside `box`: a new
    /// reference model, the same options (and seed). `width` and `height`
    /// change the frame size (making views of the old frame buffer useless);
    /// left out, the size stays.
    pub fn reset(
        &mut self,
        rgba: &JsValue,
        #[wasm_bindgen(js_name = box)] window: &JsValue,
        width: &JsValue,
        height: &JsValue,
    ) -> JsResult<()> {
        let (cw, ch) = self.tracker.frame_size();
        let (w, h) = if width.is_undefined() && height.is_undefined() {
            (cw, ch)
        } else {
            frame_size(width, height)?
        };
        let window = rect("box", window)?;
        let len = w as usize * h as usize * 4;
        // As in `new`: `rgba` may be a view of wasm memory (even of this
        // tracker's own frame buffer) that the allocation below detaches.
        let rgba = Rgba::new(rgba_array("rgba", rgba, len, w, h)?);
        // Check everything on a scratch copy first, so that a failed reset
        // leaves the tracker as it was.
        let mut buffer = vec![0u8; len];
        rgba.copy_to(&mut buffer)?;
        let tracker = Tracker::new(&frame(&buffer, w, h)?, window, *self.tracker.config())
            .map_err(core_err)?;
        if len == self.buffer.len() {
            // Keep the allocation so that views stay valid.
            self.buffer.copy_from_slice(&buffer);
        } else {
            self.buffer = buffer;
        }
        self.last = *tracker.last();
        self.tracker = tracker;
        Ok(())
    }

    /// A `Uint8Array` view of the tracker's frame buffer (`width × height × 4`
    /// bytes) in wasm memory: write a frame into it, then call
    /// `trackBuffer()`. The view goes stale when wasm memory grows (its
    /// `byteLength` becomes 0 and `view.buffer !== wasmMemory().buffer`):
    /// make a new one then. A `reset` to another size also needs a new view.
    #[wasm_bindgen(js_name = frameBuffer)]
    pub fn frame_buffer(&mut self) -> Uint8Array {
        // SAFETY: the view aliases `self.buffer`, which lives as long as the
        // tracker and is never reallocated while its length stays the same.
        // JavaScript may write into it between calls; Rust reads it only
        // inside `track_buffer`, when no JavaScript runs.
        #[allow(unsafe_code)]
        unsafe {
            Uint8Array::view_mut_raw(self.buffer.as_mut_ptr(), self.buffer.len())
        }
    }

    /// Address of the frame buffer in wasm memory (bytes), for making a view
    /// by hand: `new Uint8Array(wasmMemory().buffer, ptr, len)`.
    #[wasm_bindgen(js_name = frameBufferPtr)]
    pub fn frame_buffer_ptr(&mut self) -> usize {
        self.buffer.as_mut_ptr() as usize
    }

    /// Length of the frame buffer: `width × height × 4` bytes.
    #[wasm_bindgen(getter, js_name = frameBufferLength)]
    pub fn frame_buffer_length(&self) -> usize {
        self.buffer.len()
    }

    /// The particles as a new `Float32Array` of `(x, y, weight)` triples
    /// (empty for mean shift).
    pub fn particles(&self) -> Float32Array {
        let p = self.tracker.particles();
        let out = Float32Array::new_with_length((p.len() * 3) as u32);
        for (i, q) in p.iter().enumerate() {
            let i = (i * 3) as u32;
            out.set_index(i, q.x);
            out.set_index(i + 1, q.y);
            out.set_index(i + 2, q.weight);
        }
        out
    }

    /// Frame width in pixels.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.tracker.frame_size().0
    }

    /// Frame height in pixels.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.tracker.frame_size().1
    }

    /// The tracking window's size, `{x, y, width, height}` centred on the
    /// last estimate.
    #[wasm_bindgen(getter)]
    pub fn window(&self) -> Object {
        let (w, h) = self.tracker.window_size();
        rect_object(Rect::centered(self.last.x, self.last.y, w, h))
    }

    /// The window at the last estimate carried over to a `width × height`
    /// frame (the camera changed its resolution): start a new tracker from
    /// it on the first frame of the new size.
    #[wasm_bindgen(js_name = windowIn)]
    pub fn window_in(&self, width: &JsValue, height: &JsValue) -> JsResult<Object> {
        let w = whole("width", width, 1.0, 8192.0, "a whole number from 1 to 8192")? as u32;
        let h = whole(
            "height",
            height,
            1.0,
            8192.0,
            "a whole number from 1 to 8192",
        )? as u32;
        Ok(rect_object(self.tracker.window_in(w, h).map_err(core_err)?))
    }

    /// The method's name.
    #[wasm_bindgen(getter)]
    pub fn method(&self) -> String {
        self.tracker.config().method.name().into()
    }

    /// Number of particles (0 for mean shift).
    #[wasm_bindgen(getter, js_name = particleCount)]
    pub fn particle_count(&self) -> usize {
        self.tracker.particles().len()
    }

    /// The seed in use (given, or drawn at construction).
    #[wasm_bindgen(getter)]
    pub fn seed(&self) -> f64 {
        self.tracker.config().seed as f64
    }

    /// Last estimate: column of the window centre (px).
    #[wasm_bindgen(getter)]
    pub fn x(&self) -> f32 {
        self.last.x
    }

    /// Last estimate: row of the window centre (px).
    #[wasm_bindgen(getter)]
    pub fn y(&self) -> f32 {
        self.last.y
    }

    /// Last estimate: horizontal velocity (px per frame).
    #[wasm_bindgen(getter)]
    pub fn vx(&self) -> f32 {
        self.last.vx
    }

    /// Last estimate: vertical velocity (px per frame).
    #[wasm_bindgen(getter)]
    pub fn vy(&self) -> f32 {
        self.last.vy
    }

    /// Last estimate: Bhattacharyya coefficient at the estimate (0–1).
    #[wasm_bindgen(getter)]
    pub fn confidence(&self) -> f32 {
        self.last.confidence
    }

    /// Last estimate: effective sample size.
    #[wasm_bindgen(getter, js_name = nEff)]
    pub fn n_eff(&self) -> f32 {
        self.last.n_eff
    }

    /// Last estimate: whether the tip is lost.
    #[wasm_bindgen(getter)]
    pub fn lost(&self) -> bool {
        self.last.lost
    }

    /// Last estimate: whether it came from a re-acquisition search.
    #[wasm_bindgen(getter)]
    pub fn reacquired(&self) -> bool {
        self.last.reacquired
    }

    /// The last estimate as an object, like `track` returns.
    #[wasm_bindgen(getter)]
    pub fn estimate(&self) -> Object {
        let e = &self.last;
        let o = Object::new();
        let k = &self.keys.0;
        set(&o, &k[0], e.x.into());
        set(&o, &k[1], e.y.into());
        set(&o, &k[2], e.vx.into());
        set(&o, &k[3], e.vy.into());
        set(&o, &k[4], e.confidence.into());
        set(&o, &k[5], e.n_eff.into());
        set(&o, &k[6], e.lost.into());
        set(&o, &k[7], e.reacquired.into());
        o
    }
}

impl JsTracker {
    fn step(&mut self) -> JsResult<()> {
        let (w, h) = self.tracker.frame_size();
        let frame = frame(&self.buffer, w, h)?;
        self.last = self.tracker.track(&frame).map_err(core_err)?;
        Ok(())
    }

    /// The frame buffer, for rendering scenes into it.
    fn buffer_mut(&mut self) -> &mut [u8] {
        &mut self.buffer
    }
}

fn frame(buffer: &[u8], w: u32, h: u32) -> JsResult<Frame<'_>> {
    Frame::new(buffer, w, h).map_err(core_err)
}

// ---------------------------------------------------------------------------
// Scene
// ---------------------------------------------------------------------------

/// A synthetic webcam scene with exact ground truth (the core
/// [`Scene`](finger_mouse::scenes::Scene)): the same scenes the Rust tests use.
///
/// JavaScript: `new Scene(name, seed, width?, height?)`.
#[wasm_bindgen(js_name = Scene)]
pub struct JsScene {
    scene: Scene,
    scratch: Vec<u8>,
}

#[wasm_bindgen(js_class = Scene)]
impl JsScene {
    /// The scene `name` (see `Scene.names()`) drawn with noise seed `seed`,
    /// at its own size or at `width × height`.
    #[wasm_bindgen(constructor)]
    pub fn new(
        name: &JsValue,
        seed: &JsValue,
        width: &JsValue,
        height: &JsValue,
    ) -> JsResult<JsScene> {
        let names = finger_mouse::scenes::SCENE_NAMES.join(", ");
        let name = string("name", name, &format!("one of {names}"))?;
        let seed = if seed.is_undefined() {
            1
        } else {
            self::seed(seed)?
        };
        let scene = if width.is_undefined() && height.is_undefined() {
            Scene::named(&name, seed)
        } else {
            let (w, h) = frame_size(width, height)?;
            Scene::named_with_size(&name, seed, w, h)
        }
        .map_err(core_err)?;
        Ok(JsScene {
            scene,
            scratch: Vec::new(),
        })
    }

    /// The names of the scenes.
    pub fn names() -> Vec<String> {
        finger_mouse::scenes::SCENE_NAMES
            .iter()
            .map(|s| s.to_string())
            .collect()
    }

    /// Number of frames.
    #[wasm_bindgen(getter)]
    #[allow(clippy::len_without_is_empty)]
    pub fn len(&self) -> usize {
        self.scene.len()
    }

    /// Frame width in pixels.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.scene.width()
    }

    /// Frame height in pixels.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.scene.height()
    }

    /// Frames per second the scene is meant to be played at.
    #[wasm_bindgen(getter)]
    pub fn fps(&self) -> f64 {
        self.scene.fps() as f64
    }

    /// The true fingertip position in frame `i`, `{x, y}`, or `null` when the
    /// tip is not in view (or `i` is past the end).
    pub fn truth(&self, i: &JsValue) -> JsResult<JsValue> {
        let i = self.index(i)?;
        Ok(match self.scene.truth(i) {
            Some((x, y)) => {
                let o = Object::new();
                set(&o, &"x".into(), x.into());
                set(&o, &"y".into(), y.into());
                o.into()
            }
            None => JsValue::NULL,
        })
    }

    /// The box to start a tracker with, `{x, y, width, height}`.
    #[wasm_bindgen(js_name = initialBox)]
    pub fn initial_box(&self) -> Object {
        rect_object(self.scene.initial_box())
    }

    /// Renders frame `i` into `rgba` (`Uint8Array` or `Uint8ClampedArray` of
    /// `width × height × 4` bytes).
    #[wasm_bindgen(js_name = renderInto)]
    pub fn render_into(&mut self, i: &JsValue, rgba: &JsValue) -> JsResult<()> {
        let i = self.index(i)?;
        let (w, h) = (self.scene.width(), self.scene.height());
        let len = w as usize * h as usize * 4;
        // `rgba` may be a view of wasm memory, detached if the scratch
        // buffer's allocation grows the memory: made again before writing.
        let rgba = Rgba::new(rgba_array("rgba", rgba, len, w, h)?);
        self.scratch.resize(len, 0);
        self.scene
            .render_mut(i, &mut self.scratch)
            .map_err(core_err)?;
        rgba.view(len)?.copy_from(&self.scratch);
        Ok(())
    }

    /// Renders frame `i` into a new `Uint8ClampedArray` (for `ImageData`).
    pub fn render(&mut self, i: &JsValue) -> JsResult<Uint8ClampedArray> {
        let i = self.index(i)?;
        let (w, h) = (self.scene.width(), self.scene.height());
        self.scratch.resize(w as usize * h as usize * 4, 0);
        self.scene
            .render_mut(i, &mut self.scratch)
            .map_err(core_err)?;
        Ok(Uint8ClampedArray::from(&self.scratch[..]))
    }

    /// Renders frame `i` straight into `tracker`'s frame buffer (no copy);
    /// follow with `tracker.trackBuffer()`.
    #[wasm_bindgen(js_name = renderToTracker)]
    pub fn render_to_tracker(&mut self, i: &JsValue, tracker: &mut JsTracker) -> JsResult<()> {
        let i = self.index(i)?;
        let (w, h) = (self.scene.width(), self.scene.height());
        if tracker.tracker.frame_size() != (w, h) {
            return Err(core_err(Error::FrameSizeChanged {
                expected: tracker.tracker.frame_size(),
                actual: (w, h),
            }));
        }
        self.scene
            .render_mut(i, tracker.buffer_mut())
            .map_err(core_err)
    }
}

impl JsScene {
    fn index(&self, i: &JsValue) -> JsResult<usize> {
        let n = self.scene.len();
        let expected = format!("a frame index from 0 to {}", n.saturating_sub(1));
        let i = whole("frame", i, 0.0, MAX_SAFE_INTEGER, &expected)?;
        if (i as usize) < n {
            Ok(i as usize)
        } else {
            Err(JsError::new(&format!(
                "frame = {} is not allowed: it must be {expected}",
                f64_text(i)
            )))
        }
    }
}

// ---------------------------------------------------------------------------
// Pointer
// ---------------------------------------------------------------------------

const POINTER_KEYS: &[&str] = &[
    "mapping",
    "averageFrames",
    "deadZone",
    "gain",
    "acceleration",
    "validRegion",
    "cameraWidth",
    "cameraHeight",
    "pageWidth",
    "pageHeight",
    "mirror",
    "oneEuro",
    "dwell",
];
const ACCELERATION_KEYS: &[&str] = &["slowFactor", "fastFactor", "midSpeed", "speedWidth"];
const ONE_EURO_KEYS: &[&str] = &["minCutoff", "beta", "dCutoff"];
const DWELL_KEYS: &[&str] = &["timeMs", "radius", "cooldownMs", "stableMs"];
const REGION_KEYS: &[&str] = &["x", "y", "width", "height"];

/// A nested sub-config: `false`/`null` → off, `true` → defaults, an object →
/// its keys over `current` (or the defaults), `undefined` → unchanged.
fn sub<T: Copy>(
    what: &str,
    v: &JsValue,
    known: &[&str],
    current: Option<T>,
    default: T,
    mut apply: impl FnMut(&mut T, &str, &str, &JsValue) -> JsResult<()>,
) -> JsResult<Option<T>> {
    if v.is_null() || v.as_bool() == Some(false) {
        return Ok(None);
    }
    if v.as_bool() == Some(true) {
        return Ok(Some(current.unwrap_or(default)));
    }
    let Some(obj) = options(v, what, known).map_err(|e| {
        if is_object(v) {
            e
        } else {
            not_allowed(
                what,
                v,
                "an object, true (the defaults), or false / null (off)",
            )
        }
    })?
    else {
        return Ok(current);
    };
    let mut c = current.unwrap_or(default);
    each(&obj, known, |k, v| {
        apply(&mut c, k, &format!("{what}.{k}"), &v)
    })?;
    Ok(Some(c))
}

/// A camera frame side (px) as JavaScript gives it; its range is the core's
/// to check (`PointerConfig::validate`), so that one message says it.
fn camera_px(key: &str, v: &JsValue) -> JsResult<u32> {
    whole(
        key,
        v,
        0.0,
        u32::MAX as f64,
        "a whole number of pixels from 2 to 8192",
    )
    .map(|n| n as u32)
}

/// Applies an options object over `c` (for `new Pointer` over the defaults,
/// for `setOptions` over the settings in use).
fn pointer_config(v: &JsValue, mut c: PointerConfig) -> JsResult<PointerConfig> {
    let Some(obj) = options(v, "options", POINTER_KEYS)? else {
        return Ok(c);
    };
    let f32_of = |k: &str, v: &JsValue| number(k, v, "a number").map(|n| n as f32);
    each(&obj, POINTER_KEYS, |key, v| {
        match key {
            "mapping" => {
                const E: &str = "\"relative\" or \"absolute\"";
                c.mapping = match string(key, &v, E)?.as_str() {
                    "relative" => Mapping::Relative,
                    "absolute" => Mapping::Absolute,
                    _ => return Err(not_allowed(key, &v, E)),
                };
            }
            "averageFrames" => {
                c.average_frames =
                    whole(key, &v, 0.0, u32::MAX as f64, "a whole number from 1 to 64")? as usize;
            }
            "deadZone" => c.dead_zone = f32_of(key, &v)?,
            "gain" => c.gain = f32_of(key, &v)?,
            "cameraWidth" => c.camera_width = camera_px(key, &v)?,
            "cameraHeight" => c.camera_height = camera_px(key, &v)?,
            "pageWidth" => c.page_width = f32_of(key, &v)?,
            "pageHeight" => c.page_height = f32_of(key, &v)?,
            "mirror" => c.mirror = boolean(key, &v)?,
            "acceleration" => {
                c.acceleration = sub(
                    key,
                    &v,
                    ACCELERATION_KEYS,
                    c.acceleration,
                    AccelerationConfig::default(),
                    |a, k, path, v| {
                        let n = number(path, v, "a number")? as f32;
                        match k {
                            "slowFactor" => a.slow_factor = n,
                            "fastFactor" => a.fast_factor = n,
                            "midSpeed" => a.mid_speed = n,
                            _ => a.speed_width = n,
                        }
                        Ok(())
                    },
                )?
            }
            "oneEuro" => {
                c.one_euro = sub(
                    key,
                    &v,
                    ONE_EURO_KEYS,
                    c.one_euro,
                    OneEuroConfig::default(),
                    |a, k, path, v| {
                        let n = number(path, v, "a number")?;
                        match k {
                            "minCutoff" => a.min_cutoff = n,
                            "beta" => a.beta = n,
                            _ => a.d_cutoff = n,
                        }
                        Ok(())
                    },
                )?
            }
            "dwell" => {
                c.dwell = sub(
                    key,
                    &v,
                    DWELL_KEYS,
                    c.dwell,
                    DwellConfig::default(),
                    |a, k, path, v| {
                        let n = number(path, v, "a number")?;
                        match k {
                            "timeMs" => a.time_ms = n,
                            "radius" => a.radius = n as f32,
                            "cooldownMs" => a.cooldown_ms = n,
                            _ => a.stable_ms = n,
                        }
                        Ok(())
                    },
                )?
            }
            "validRegion" => {
                if v.as_bool() == Some(true) {
                    return Err(not_allowed(
                        key,
                        &v,
                        "an object {x, y, width, height} in camera px, or false / null (the whole frame)",
                    ));
                }
                // A region has no defaults: all four keys are needed.
                let whole_frame = Region::new(f32::NAN, f32::NAN, f32::NAN, f32::NAN);
                let mut missing = None;
                let r = sub(key, &v, REGION_KEYS, None, whole_frame, |r, k, path, v| {
                    let n = number(path, v, "a number of camera px")? as f32;
                    match k {
                        "x" => r.x = n,
                        "y" => r.y = n,
                        "width" => r.width = n,
                        _ => r.height = n,
                    }
                    Ok(())
                })?;
                if let Some(r) = r {
                    for (k, n) in REGION_KEYS.iter().zip([r.x, r.y, r.width, r.height]) {
                        if n.is_nan() && get(&v, k).is_undefined() {
                            missing = Some(*k);
                        }
                    }
                }
                if let Some(k) = missing {
                    return Err(JsError::new(&format!(
                        "validRegion.{k} is missing: validRegion must be {{x, y, width, height}} \
                         in camera px"
                    )));
                }
                c.valid_region = r;
            }
            _ => {}
        }
        Ok(())
    })?;
    Ok(c)
}

fn pointer_options_object(c: &PointerConfig) -> Object {
    let o = Object::new();
    let s = |o: &Object, k: &str, v: JsValue| set(o, &JsValue::from_str(k), v);
    s(
        &o,
        "mapping",
        match c.mapping {
            Mapping::Relative => "relative",
            Mapping::Absolute => "absolute",
        }
        .into(),
    );
    s(&o, "averageFrames", (c.average_frames as u32).into());
    s(&o, "deadZone", c.dead_zone.into());
    s(&o, "gain", c.gain.into());
    s(
        &o,
        "acceleration",
        c.acceleration.map_or(JsValue::NULL, |a| {
            let x = Object::new();
            s(&x, "slowFactor", a.slow_factor.into());
            s(&x, "fastFactor", a.fast_factor.into());
            s(&x, "midSpeed", a.mid_speed.into());
            s(&x, "speedWidth", a.speed_width.into());
            x.into()
        }),
    );
    s(
        &o,
        "validRegion",
        c.valid_region.map_or(JsValue::NULL, |r| {
            let x = Object::new();
            s(&x, "x", r.x.into());
            s(&x, "y", r.y.into());
            s(&x, "width", r.width.into());
            s(&x, "height", r.height.into());
            x.into()
        }),
    );
    s(&o, "cameraWidth", c.camera_width.into());
    s(&o, "cameraHeight", c.camera_height.into());
    s(&o, "pageWidth", c.page_width.into());
    s(&o, "pageHeight", c.page_height.into());
    s(&o, "mirror", c.mirror.into());
    s(
        &o,
        "oneEuro",
        c.one_euro.map_or(JsValue::NULL, |f| {
            let x = Object::new();
            s(&x, "minCutoff", f.min_cutoff.into());
            s(&x, "beta", f.beta.into());
            s(&x, "dCutoff", f.d_cutoff.into());
            x.into()
        }),
    );
    s(
        &o,
        "dwell",
        c.dwell.map_or(JsValue::NULL, |d| {
            let x = Object::new();
            s(&x, "timeMs", d.time_ms.into());
            s(&x, "radius", d.radius.into());
            s(&x, "cooldownMs", d.cooldown_ms.into());
            s(&x, "stableMs", d.stable_ms.into());
            x.into()
        }),
    );
    o
}

fn status_name(s: PointerStatus) -> &'static str {
    match s {
        PointerStatus::Tracking => "tracking",
        PointerStatus::Still => "still",
        PointerStatus::Lost => "lost",
        PointerStatus::Paused => "paused",
        PointerStatus::OutsideRegion => "outside-region",
    }
}

/// Property names and status strings, made once per pointer.
struct PointerKeys {
    keys: [JsValue; 6],
    statuses: [JsValue; 5],
}

impl PointerKeys {
    fn new() -> Self {
        PointerKeys {
            keys: ["x", "y", "moved", "dwellProgress", "click", "status"].map(JsValue::from_str),
            statuses: [
                PointerStatus::Tracking,
                PointerStatus::Still,
                PointerStatus::Lost,
                PointerStatus::Paused,
                PointerStatus::OutsideRegion,
            ]
            .map(|s| JsValue::from_str(status_name(s))),
        }
    }
}

/// The pointer (the core [`Pointer`]): fingertip positions in camera px in,
/// a page cursor and dwell clicks out.
///
/// JavaScript: `new Pointer(options?)`.
#[wasm_bindgen(js_name = Pointer)]
pub struct JsPointer {
    pointer: Pointer,
    last: PointerState,
    keys: PointerKeys,
}

#[wasm_bindgen(js_class = Pointer)]
impl JsPointer {
    /// A pointer with `options` over the defaults, its cursor at the page
    /// centre.
    #[wasm_bindgen(constructor)]
    pub fn new(options: &JsValue) -> JsResult<JsPointer> {
        let config = pointer_config(options, PointerConfig::default())?;
        let pointer = Pointer::new(config).map_err(core_err)?;
        let (x, y) = pointer.position();
        Ok(JsPointer {
            pointer,
            last: PointerState {
                x,
                y,
                moved: false,
                dwell_progress: 0.0,
                click: false,
                status: PointerStatus::Lost,
            },
            keys: PointerKeys::new(),
        })
    }

    /// One camera frame: the tip at `(tipX, tipY)` camera px (NaN: no tip) at
    /// time `tMs` (ms, e.g. `performance.now()`). Returns `{x, y, moved,
    /// dwellProgress, click, status}`.
    pub fn update(&mut self, tip_x: f64, tip_y: f64, t_ms: f64) -> Object {
        let tip = (tip_x.is_finite() && tip_y.is_finite()).then_some((tip_x as f32, tip_y as f32));
        self.last = self.pointer.update(tip, t_ms);
        self.state()
    }

    /// The last update's state, like `update` returns.
    #[wasm_bindgen(getter)]
    pub fn state(&self) -> Object {
        let s = &self.last;
        let k = &self.keys.keys;
        let o = Object::new();
        set(&o, &k[0], s.x.into());
        set(&o, &k[1], s.y.into());
        set(&o, &k[2], s.moved.into());
        set(&o, &k[3], s.dwell_progress.into());
        set(&o, &k[4], s.click.into());
        let i = match s.status {
            PointerStatus::Tracking => 0,
            PointerStatus::Still => 1,
            PointerStatus::Lost => 2,
            PointerStatus::Paused => 3,
            PointerStatus::OutsideRegion => 4,
        };
        set(&o, &k[5], self.keys.statuses[i].clone());
        o
    }

    /// Cursor x, page CSS px.
    #[wasm_bindgen(getter)]
    pub fn x(&self) -> f32 {
        self.pointer.position().0
    }

    /// Cursor y, page CSS px.
    #[wasm_bindgen(getter)]
    pub fn y(&self) -> f32 {
        self.pointer.position().1
    }

    /// Whether the pointer is paused.
    #[wasm_bindgen(getter)]
    pub fn paused(&self) -> bool {
        self.pointer.is_paused()
    }

    /// Stops the pointer until `resume()`.
    pub fn pause(&mut self) {
        self.pointer.pause();
    }

    /// Undoes `pause()`; tracking starts afresh.
    pub fn resume(&mut self) {
        self.pointer.resume();
    }

    /// Puts the cursor at the page centre, or at `(x, y)` page px when given.
    pub fn recenter(&mut self, x: &JsValue, y: &JsValue) -> JsResult<()> {
        if x.is_undefined() && y.is_undefined() {
            self.pointer.recenter();
            return Ok(());
        }
        let x = number("x", x, "a finite number of page px")? as f32;
        let y = number("y", y, "a finite number of page px")? as f32;
        self.pointer.recenter_to(x, y).map_err(core_err)
    }

    /// Tells the pointer the page's new size (CSS px).
    #[wasm_bindgen(js_name = setPageSize)]
    pub fn set_page_size(&mut self, width: &JsValue, height: &JsValue) -> JsResult<()> {
        let w = number("pageWidth", width, "a number of CSS px from 1 to 1000000")? as f32;
        let h = number("pageHeight", height, "a number of CSS px from 1 to 1000000")? as f32;
        self.pointer.set_page_size(w, h).map_err(core_err)
    }

    /// Tells the pointer the camera's new frame size (px): the valid region
    /// is rescaled with it (the core's `Pointer::set_camera_size`).
    #[wasm_bindgen(js_name = setCameraSize)]
    pub fn set_camera_size(&mut self, width: &JsValue, height: &JsValue) -> JsResult<()> {
        let w = camera_px("cameraWidth", width)?;
        let h = camera_px("cameraHeight", height)?;
        self.pointer.set_camera_size(w, h).map_err(core_err)
    }

    /// Changes the options given, keeping the others. On error nothing
    /// changes.
    #[wasm_bindgen(js_name = setOptions)]
    pub fn set_options(&mut self, options: &JsValue) -> JsResult<()> {
        let config = pointer_config(options, *self.pointer.config())?;
        self.pointer.set_config(config).map_err(core_err)
    }

    /// The options in use (every key; sub-configs that are off are `null`).
    #[wasm_bindgen(getter)]
    pub fn options(&self) -> Object {
        pointer_options_object(self.pointer.config())
    }
}

// ---- page bindings ----
//
// Bindings the web page and the FingerMouse controller need beyond the
// classes above: MarkerFinder (src/detect.rs: automatic and click
// initialisation) and the Fitts' law practice statistics (src/fitts.rs).
// Kept in one block at the end of the file so that merges stay trivial.

use finger_mouse::fitts;
use finger_mouse::tracking::marker_finder::{MarkerColor, MarkerFinder};

const MARKER_KEYS: &[&str] = &["hue", "hueTolerance", "minSaturation", "minValue"];

/// Finds the marker in a frame (the core [`MarkerFinder`]), with its own
/// frame buffer: write a frame into `frameBuffer()`, then call `find()`
/// (automatic initialisation) or `findAt(x, y)` (click-to-initialise), and
/// start a tracker on that same frame with `startTracker(box, options)`.
///
/// JavaScript: `new MarkerFinder(width, height, color?)`.
#[wasm_bindgen(js_name = MarkerFinder)]
pub struct JsMarkerFinder {
    finder: MarkerFinder,
    buffer: Vec<u8>,
    width: u32,
    height: u32,
}

#[wasm_bindgen(js_class = MarkerFinder)]
impl JsMarkerFinder {
    /// A finder for `width × height` frames; `color` (`{hue, hueTolerance,
    /// minSaturation, minValue}`, all 0–1) over the defaults (red tape).
    #[wasm_bindgen(constructor)]
    pub fn new(width: &JsValue, height: &JsValue, color: &JsValue) -> JsResult<JsMarkerFinder> {
        let (w, h) = frame_size(width, height)?;
        let mut c = MarkerColor::default();
        if let Some(obj) = options(color, "color", MARKER_KEYS)? {
            each(&obj, MARKER_KEYS, |k, v| {
                let n = number(k, &v, "a number from 0 to 1")? as f32;
                match k {
                    "hue" => c.hue = n,
                    "hueTolerance" => c.hue_tolerance = n,
                    "minSaturation" => c.min_saturation = n,
                    _ => c.min_value = n,
                }
                Ok(())
            })?;
        }
        let finder = MarkerFinder::new(w, h, c).map_err(core_err)?;
        Ok(JsMarkerFinder {
            finder,
            buffer: vec![0u8; w as usize * h as usize * 4],
            width: w,
            height: h,
        })
    }

    /// Frame width in pixels.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.width
    }

    /// Frame height in pixels.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.height
    }

    /// A `Uint8Array` view of the finder's frame buffer (`width × height × 4`
    /// bytes) in wasm memory; stale when memory grows (`byteLength` 0), like
    /// `Tracker.frameBuffer()`.
    #[wasm_bindgen(js_name = frameBuffer)]
    pub fn frame_buffer(&mut self) -> Uint8Array {
        // SAFETY: as for `JsTracker::frame_buffer`: the buffer lives as long
        // as the finder and is never reallocated.
        #[allow(unsafe_code)]
        unsafe {
            Uint8Array::view_mut_raw(self.buffer.as_mut_ptr(), self.buffer.len())
        }
    }

    /// The marker in the frame buffer: the window `{x, y, width, height}` to
    /// track, or `null` when there is none.
    pub fn find(&mut self) -> JsResult<JsValue> {
        let frame = Frame::new(&self.buffer, self.width, self.height).map_err(core_err)?;
        let found = self.finder.find(&frame).map_err(core_err)?;
        Ok(found.map_or(JsValue::NULL, |r| rect_object(r.window).into()))
    }

    /// The marker region at (or within 12 px of) the pixel `(x, y)`, or
    /// `null`.
    #[wasm_bindgen(js_name = findAt)]
    pub fn find_at(&mut self, x: &JsValue, y: &JsValue) -> JsResult<JsValue> {
        let x = number("x", x, "a number of px")? as f32;
        let y = number("y", y, "a number of px")? as f32;
        let frame = Frame::new(&self.buffer, self.width, self.height).map_err(core_err)?;
        let found = self.finder.find_at(&frame, x, y).map_err(core_err)?;
        Ok(found.map_or(JsValue::NULL, |r| rect_object(r.window).into()))
    }

    /// A new `Tracker` started on the frame in this finder's buffer with the
    /// marker inside `box` (no copy through JavaScript).
    #[wasm_bindgen(js_name = startTracker)]
    pub fn start_tracker(
        &self,
        #[wasm_bindgen(js_name = box)] window: &JsValue,
        options: &JsValue,
    ) -> JsResult<JsTracker> {
        let window = rect("box", window)?;
        let (mut config, seeded) = tracker_config(options)?;
        if !seeded {
            config.seed = random_seed();
        }
        let buffer = self.buffer.clone();
        let tracker = Tracker::new(&frame(&buffer, self.width, self.height)?, window, config)
            .map_err(core_err)?;
        Ok(JsTracker {
            last: *tracker.last(),
            tracker,
            buffer,
            keys: EstimateKeys::new(),
        })
    }
}

/// The Fitts' law statistics of one sequence of selections (the core
/// [`fitts::summarize`]); the page adds a trial per selection.
///
/// JavaScript: `new FittsSession(targetWidth)`.
#[wasm_bindgen(js_name = FittsSession)]
pub struct JsFittsSession {
    width: f64,
    trials: Vec<fitts::Trial>,
}

#[wasm_bindgen(js_class = FittsSession)]
impl JsFittsSession {
    /// A session on targets of diameter `width` px.
    #[wasm_bindgen(constructor)]
    pub fn new(width: &JsValue) -> JsResult<JsFittsSession> {
        let w = number("width", width, "a positive number of px")?;
        if !(w.is_finite() && w > 0.0) {
            return Err(not_allowed("width", width, "a positive number of px"));
        }
        Ok(JsFittsSession {
            width: w,
            trials: Vec::new(),
        })
    }

    /// Adds a selection: the movement from `(fromX, fromY)` towards the
    /// target centred at `(toX, toY)` ended at `(selectX, selectY)` after
    /// `timeMs`. Returns whether it hit the target.
    #[wasm_bindgen(js_name = addTrial)]
    #[allow(clippy::too_many_arguments)]
    pub fn add_trial(
        &mut self,
        from_x: f64,
        from_y: f64,
        to_x: f64,
        to_y: f64,
        select_x: f64,
        select_y: f64,
        time_ms: f64,
    ) -> JsResult<bool> {
        let t = fitts::Trial {
            from: (from_x, from_y),
            to: (to_x, to_y),
            select: (select_x, select_y),
            time_ms,
        };
        let ok = [from_x, from_y, to_x, to_y, select_x, select_y]
            .iter()
            .all(|v| v.is_finite());
        if !(ok && time_ms.is_finite() && time_ms > 0.0) {
            return Err(JsError::new(
                "addTrial needs finite coordinates (page px) and a positive time (ms)",
            ));
        }
        self.trials.push(t);
        Ok(t.hit(self.width))
    }

    /// Whether `(x, y)` is inside the target centred at `(toX, toY)`.
    #[wasm_bindgen(js_name = isHit)]
    pub fn is_hit(&self, to_x: f64, to_y: f64, x: f64, y: f64) -> bool {
        fitts::Trial {
            from: (to_x, to_y),
            to: (to_x, to_y),
            select: (x, y),
            time_ms: 1.0,
        }
        .hit(self.width)
    }

    /// Number of trials so far.
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> usize {
        self.trials.len()
    }

    /// Target diameter, px.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Forgets the trials.
    pub fn clear(&mut self) {
        self.trials.clear();
    }

    /// `{trials, errors, errorRate, movementTimeMs, width, amplitude, id,
    /// sdX, effectiveWidth, effectiveAmplitude, effectiveId, throughput}`, or
    /// `null` before two trials.
    pub fn summary(&self) -> JsValue {
        let Ok(s) = fitts::summarize(&self.trials, self.width) else {
            return JsValue::NULL;
        };
        let o = Object::new();
        let put = |k: &str, v: f64| set(&o, &JsValue::from_str(k), v.into());
        put("trials", s.trials as f64);
        put("errors", s.errors as f64);
        put("errorRate", s.error_rate);
        put("movementTimeMs", s.movement_time_ms);
        put("width", s.width);
        put("amplitude", s.amplitude);
        put("id", s.id);
        put("sdX", s.sd_x);
        put("effectiveWidth", s.effective_width);
        put("effectiveAmplitude", s.effective_amplitude);
        put("effectiveId", s.effective_id);
        put("throughput", s.throughput);
        o.into()
    }

    /// The ISO 9241-411 selection order of `n` targets (see `fittsLayout`).
    pub fn sequence(n: u32) -> Vec<u32> {
        fitts::sequence(n.min(1000) as usize)
            .into_iter()
            .map(|i| i as u32)
            .collect()
    }

    /// Centres of `n` targets on a circle of `diameter` round `(cx, cy)`, as
    /// `[x0, y0, x1, y1, …]`; target 0 at the top, clockwise.
    pub fn layout(n: u32, cx: f64, cy: f64, diameter: f64) -> Vec<f64> {
        fitts::layout(n.min(1000) as usize, cx, cy, diameter)
            .into_iter()
            .flat_map(|(x, y)| [x, y])
            .collect()
    }
}

use finger_mouse::reconnect::{Fault, Reconnect, ReconnectConfig};

const RECONNECT_KEYS: &[&str] = &["firstDelayMs", "factor", "maxDelayMs", "attempts"];

/// When to try a camera whose video track ended again (the core
/// [`Reconnect`]): the controller calls `start()` when the track ends,
/// `failed(code)` when a try fails (with the try's error code), and
/// `succeeded()` when the camera is back; `start()` and `failed()` return the
/// delay before the next try in ms, or `undefined` to give up.
///
/// JavaScript: `new Reconnect({firstDelayMs, factor, maxDelayMs, attempts}?)`.
#[wasm_bindgen(js_name = Reconnect)]
pub struct JsReconnect {
    reconnect: Reconnect,
}

#[wasm_bindgen(js_class = Reconnect)]
impl JsReconnect {
    /// A schedule with `config` over the defaults (0.5 s doubling to 4 s,
    /// four tries).
    #[wasm_bindgen(constructor)]
    pub fn new(config: &JsValue) -> JsResult<JsReconnect> {
        let mut c = ReconnectConfig::default();
        if let Some(obj) = options(config, "reconnect", RECONNECT_KEYS)? {
            each(&obj, RECONNECT_KEYS, |k, v| {
                match k {
                    "firstDelayMs" => c.first_delay_ms = number(k, &v, "a number of ms")?,
                    "factor" => c.factor = number(k, &v, "a number from 1 to 10")?,
                    "maxDelayMs" => c.max_delay_ms = number(k, &v, "a number of ms")?,
                    _ => {
                        c.attempts =
                            whole(k, &v, 0.0, 100.0, "a whole number from 0 to 100")? as u32
                    }
                }
                Ok(())
            })?;
        }
        Ok(JsReconnect {
            reconnect: Reconnect::new(c).map_err(core_err)?,
        })
    }

    /// The track ended: the delay before try 1 (ms), or `undefined` when
    /// reconnection is off.
    pub fn start(&mut self) -> Option<f64> {
        self.reconnect.start()
    }

    /// The try under way failed with the controller's error `code`
    /// (`'no-camera'`, `'camera-busy'`, …): the delay before the next try
    /// (ms), or `undefined` to give up.
    pub fn failed(&mut self, code: &JsValue) -> JsResult<Option<f64>> {
        let code = string("code", code, "an error code such as 'no-camera'")?;
        Ok(self.reconnect.failed(Fault::from_code(&code)))
    }

    /// The camera is back: idle again.
    pub fn succeeded(&mut self) {
        self.reconnect.succeeded();
    }

    /// The number of the try scheduled or under way (1-based), 0 when idle.
    #[wasm_bindgen(getter)]
    pub fn attempt(&self) -> u32 {
        self.reconnect.attempt()
    }

    /// Tries in all.
    #[wasm_bindgen(getter)]
    pub fn attempts(&self) -> u32 {
        self.reconnect.attempts()
    }

    /// Every delay of the schedule, in order, ms.
    pub fn schedule(&self) -> Vec<f64> {
        self.reconnect.schedule()
    }
}

#[cfg(all(test, target_arch = "wasm32"))]
mod tests;
