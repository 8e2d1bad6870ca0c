//! `Pointer`: the core [`Pointer`], and the options of `new Pointer`,
//! `setOptions` and `options`, read into and back out of [`PointerConfig`].

use crate::convert::{JsResult, core_err, not_allowed, number, set, string, whole};
use crate::options::{Key, Options, Takes};
use finger_mouse::pointer::{
    AccelerationConfig, DwellConfig, Mapping, OneEuroConfig, Pointer, PointerConfig, PointerState,
    PointerStatus, Region,
};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// What the pointer's number options take (their ranges are the core's to
/// check and name).
const NUMBER: Takes = Takes::number("a number");

/// The options of `new Pointer`, `setOptions` and `options`. A nested
/// sub-config takes `false`/`null` (off), `true` (its defaults, or the
/// settings in use) or an object of its keys.
const POINTER_OPTIONS: Options<PointerConfig> = Options(&[
    Key::read_back("mapping", read_mapping, |c| mapping_name(c.mapping).into()),
    Key::read_back(
        "averageFrames",
        |c, k, v| {
            let expected = "a whole number from 1 to 64";
            c.average_frames = whole(k, v, 0.0, u32::MAX as f64, expected)? as usize;
            Ok(())
        },
        |c| (c.average_frames as u32).into(),
    ),
    Key::f32("deadZone", &NUMBER, |c| &mut c.dead_zone),
    Key::f32("gain", &NUMBER, |c| &mut c.gain),
    Key::read_back(
        "acceleration",
        |c, k, v| {
            let default = AccelerationConfig::default();
            c.acceleration = ACCELERATION_OPTIONS.read_switch(v, k, c.acceleration, default)?;
            Ok(())
        },
        |c| ACCELERATION_OPTIONS.object_or_null(c.acceleration),
    ),
    Key::read_back("validRegion", read_valid_region, |c| {
        REGION_OPTIONS.object_or_null(c.valid_region)
    }),
    Key::u32("cameraWidth", &CAMERA_PX, |c| &mut c.camera_width),
    Key::u32("cameraHeight", &CAMERA_PX, |c| &mut c.camera_height),
    Key::f32("pageWidth", &NUMBER, |c| &mut c.page_width),
    Key::f32("pageHeight", &NUMBER, |c| &mut c.page_height),
    Key::bool("mirror", |c| &mut c.mirror),
    Key::read_back(
        "oneEuro",
        |c, k, v| {
            let default = OneEuroConfig::default();
            c.one_euro = ONE_EURO_OPTIONS.read_switch(v, k, c.one_euro, default)?;
            Ok(())
        },
        |c| ONE_EURO_OPTIONS.object_or_null(c.one_euro),
    ),
    Key::read_back(
        "dwell",
        |c, k, v| {
            c.dwell = DWELL_OPTIONS.read_switch(v, k, c.dwell, DwellConfig::default())?;
            Ok(())
        },
        |c| DWELL_OPTIONS.object_or_null(c.dwell),
    ),
]);

/// The options of `acceleration`.
const ACCELERATION_OPTIONS: Options<AccelerationConfig> = Options(&[
    Key::f32("slowFactor", &NUMBER, |c| &mut c.slow_factor),
    Key::f32("fastFactor", &NUMBER, |c| &mut c.fast_factor),
    Key::f32("midSpeed", &NUMBER, |c| &mut c.mid_speed),
    Key::f32("speedWidth", &NUMBER, |c| &mut c.speed_width),
]);

/// The options of `oneEuro`.
const ONE_EURO_OPTIONS: Options<OneEuroConfig> = Options(&[
    Key::f64("minCutoff", &NUMBER, |c| &mut c.min_cutoff),
    Key::f64("beta", &NUMBER, |c| &mut c.beta),
    Key::f64("dCutoff", &NUMBER, |c| &mut c.d_cutoff),
]);

/// The options of `dwell`.
const DWELL_OPTIONS: Options<DwellConfig> = Options(&[
    Key::f64("timeMs", &NUMBER, |c| &mut c.time_ms),
    Key::f32("radius", &NUMBER, |c| &mut c.radius),
    Key::f64("cooldownMs", &NUMBER, |c| &mut c.cooldown_ms),
    Key::f64("stableMs", &NUMBER, |c| &mut c.stable_ms),
]);

/// The keys of `validRegion`, all needed: a region has no defaults.
const REGION_OPTIONS: Options<Region> = Options(&[
    Key::f32("x", &REGION_PX, |r| &mut r.x),
    Key::f32("y", &REGION_PX, |r| &mut r.y),
    Key::f32("width", &REGION_PX, |r| &mut r.width),
    Key::f32("height", &REGION_PX, |r| &mut r.height),
]);

/// What a camera frame side takes; its range is the core's to check
/// (`PointerConfig::validate`), so that one message says it.
const CAMERA_PX: Takes = Takes::whole(u32::MAX, "a whole number of pixels from 2 to 8192");

/// What a side of `validRegion` takes.
const REGION_PX: Takes = Takes::number("a number of camera px");

/// A camera frame side (px) as JavaScript gives it to `setCameraSize`.
fn camera_px(key: &str, v: &JsValue) -> JsResult<u32> {
    whole(key, v, 0.0, u32::MAX as f64, CAMERA_PX.text()).map(|n| n as u32)
}

/// `mapping`: `"relative"` or `"absolute"`.
fn read_mapping(c: &mut PointerConfig, k: &str, v: &JsValue) -> JsResult<()> {
    const EXPECTED: &str = "\"relative\" or \"absolute\"";
    let name = string(k, v, EXPECTED)?;
    c.mapping = [Mapping::Relative, Mapping::Absolute]
        .into_iter()
        .find(|&m| mapping_name(m) == name)
        .ok_or_else(|| not_allowed(k, v, EXPECTED))?;
    Ok(())
}

/// The name of a mapping in JavaScript.
fn mapping_name(m: Mapping) -> &'static str {
    match m {
        Mapping::Relative => "relative",
        Mapping::Absolute => "absolute",
    }
}

/// `validRegion`: an object with all four keys, or `false`/`null` for the
/// whole frame (`true` has no meaning: a region has no defaults).
fn read_valid_region(c: &mut PointerConfig, k: &str, v: &JsValue) -> JsResult<()> {
    if v.as_bool() == Some(true) {
        return Err(not_allowed(
            k,
            v,
            "an object {x, y, width, height} in camera px, or false / null (the whole frame)",
        ));
    }
    // A region has no defaults: every key must be given, so the
    // placeholder never survives.
    let placeholder = Region::new(f32::NAN, f32::NAN, f32::NAN, f32::NAN);
    let region = REGION_OPTIONS.read_switch(v, k, None, placeholder)?;
    if region.is_some()
        && let Some(key) = REGION_OPTIONS.last_missing(v, k)?
    {
        return Err(JsError::new(&format!(
            "{k}.{key} is missing: {k} must be {{x, y, width, height}} in camera px"
        )));
    }
    c.valid_region = region;
    Ok(())
}

/// The name of a status in JavaScript.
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
    ///
    /// # Errors
    ///
    /// Throws when an option is unknown, of the wrong type or out of range.
    #[wasm_bindgen(constructor)]
    pub fn new(options: &JsValue) -> JsResult<JsPointer> {
        let mut config = PointerConfig::default();
        POINTER_OPTIONS.read(options, "options", &mut config)?;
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
    ///
    /// # Errors
    ///
    /// Throws when `x` or `y` is not a finite number.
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
    ///
    /// # Errors
    ///
    /// Throws when a side is not a number from 1 to 1000000.
    #[wasm_bindgen(js_name = setPageSize)]
    pub fn set_page_size(&mut self, width: &JsValue, height: &JsValue) -> JsResult<()> {
        let w = number("pageWidth", width, "a number of CSS px from 1 to 1000000")? as f32;
        let h = number("pageHeight", height, "a number of CSS px from 1 to 1000000")? as f32;
        self.pointer.set_page_size(w, h).map_err(core_err)
    }

    /// Tells the pointer the camera's new frame size (px): the valid region
    /// is rescaled with it (the core's `Pointer::set_camera_size`).
    ///
    /// # Errors
    ///
    /// Throws when a side is not a whole number of pixels from 2 to 8192.
    #[wasm_bindgen(js_name = setCameraSize)]
    pub fn set_camera_size(&mut self, width: &JsValue, height: &JsValue) -> JsResult<()> {
        let w = camera_px("cameraWidth", width)?;
        let h = camera_px("cameraHeight", height)?;
        self.pointer.set_camera_size(w, h).map_err(core_err)
    }

    /// Changes the options given, keeping the others. On error nothing
    /// changes.
    ///
    /// # Errors
    ///
    /// Throws as `new Pointer` does.
    #[wasm_bindgen(js_name = setOptions)]
    pub fn set_options(&mut self, options: &JsValue) -> JsResult<()> {
        let mut config = *self.pointer.config();
        POINTER_OPTIONS.read(options, "options", &mut config)?;
        self.pointer.set_config(config).map_err(core_err)
    }

    /// The options in use (every key; sub-configs that are off are `null`).
    #[wasm_bindgen(getter)]
    pub fn options(&self) -> Object {
        POINTER_OPTIONS.object(*self.pointer.config())
    }
}

impl JsPointer {
    /// Runs `f` on the core pointer (the gestures drive it, `Gestures.update`);
    /// the pointer state `f` returns becomes the last update's (`state`).
    pub(crate) fn drive<R>(&mut self, f: impl FnOnce(&mut Pointer) -> (PointerState, R)) -> R {
        let (state, r) = f(&mut self.pointer);
        self.last = state;
        r
    }
}
