//! `Gestures`: the core [`Gestures`] (pinch, click, drag, scroll from two
//! markers), driving a `Pointer`, and the options of `new Gestures`,
//! `setOptions` and `options`, read into and back out of [`GestureConfig`].

use crate::JsPointer;
use crate::convert::{JsResult, core_err, not_allowed, set, string};
use crate::options::{Key, Options, Takes};
use finger_mouse::pointer::{
    ClickSource, GestureConfig, GesturePhase, GestureState, Gestures, HandTips,
};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// What the number options take (their ranges are the core's to check).
const NUMBER: Takes = Takes::number("a number");

/// What the frame counts take.
const FRAMES: Takes = Takes::whole(u32::MAX, "a whole number of frames");

/// The options of `new Gestures`, `setOptions` and `options`.
const GESTURE_OPTIONS: Options<GestureConfig> = Options(&[
    Key::read_back("clicks", read_clicks, |c| clicks_name(c.clicks).into()),
    Key::f32("pinchEnter", &NUMBER, |c| &mut c.pinch_enter),
    Key::f32("pinchLeave", &NUMBER, |c| &mut c.pinch_leave),
    Key::u32("minFrames", &FRAMES, |c| &mut c.min_frames),
    Key::f32("freezeRatio", &NUMBER, |c| &mut c.freeze_ratio),
    Key::f32("freezeSpeed", &NUMBER, |c| &mut c.freeze_speed),
    Key::f64("freezeMaxMs", &NUMBER, |c| &mut c.freeze_max_ms),
    Key::f32("dragStart", &NUMBER, |c| &mut c.drag_start),
    Key::f64("scrollHoldMs", &NUMBER, |c| &mut c.scroll_hold_ms),
    Key::f32("scrollGain", &NUMBER, |c| &mut c.scroll_gain),
    Key::u32("lostFrames", &FRAMES, |c| &mut c.lost_frames),
]);

/// What `clicks` must be.
const CLICKS: &str = "'dwell', 'pinch' or 'both'";

/// `clicks`: `"dwell"`, `"pinch"` or `"both"`.
fn read_clicks(c: &mut GestureConfig, k: &str, v: &JsValue) -> JsResult<()> {
    let name = string(k, v, CLICKS)?;
    c.clicks = [ClickSource::Dwell, ClickSource::Pinch, ClickSource::Both]
        .into_iter()
        .find(|&s| clicks_name(s) == name)
        .ok_or_else(|| not_allowed(k, v, CLICKS))?;
    Ok(())
}

/// The name of a click source in JavaScript.
fn clicks_name(s: ClickSource) -> &'static str {
    match s {
        ClickSource::Dwell => "dwell",
        ClickSource::Pinch => "pinch",
        ClickSource::Both => "both",
    }
}

/// The name of a phase in JavaScript.
fn phase_name(p: GesturePhase) -> &'static str {
    match p {
        GesturePhase::Open => "open",
        GesturePhase::Pinched => "pinched",
        GesturePhase::Held => "held",
        GesturePhase::Drag => "drag",
        GesturePhase::Scroll => "scroll",
    }
}

/// Property names of the state object, made once per `Gestures`.
const STATE_KEYS: [&str; 9] = [
    "pointer", "phase", "frozen", "press", "release", "button", "scrollDy", "wheelDy", "ratio",
];

/// A camera px coordinate from JavaScript: NaN (or any non-finite) is none.
fn tip(x: f64, y: f64) -> Option<(f32, f32)> {
    (x.is_finite() && y.is_finite()).then_some((x as f32, y as f32))
}

/// The gestures of two markers (the core [`Gestures`]): pinch, click, drag
/// and scroll, driving a `Pointer`.
///
/// JavaScript: `new Gestures(options?)`; every frame
/// `gestures.update(pointer, indexX, indexY, thumbX, thumbY, indexSize,
/// thumbSize, tMs)` instead of `pointer.update(…)`.
#[wasm_bindgen(js_name = Gestures)]
pub struct JsGestures {
    gestures: Gestures,
    keys: [JsValue; 9],
    phases: [JsValue; 5],
}

#[wasm_bindgen(js_class = Gestures)]
impl JsGestures {
    /// Gestures with `options` over the defaults.
    ///
    /// # Errors
    ///
    /// Throws when an option is unknown, of the wrong type or out of range.
    #[wasm_bindgen(constructor)]
    pub fn new(options: &JsValue) -> JsResult<JsGestures> {
        let mut config = GestureConfig::default();
        GESTURE_OPTIONS.read(options, "options", &mut config)?;
        let gestures = Gestures::new(config).map_err(core_err)?;
        Ok(JsGestures {
            gestures,
            keys: STATE_KEYS.map(JsValue::from_str),
            phases: [
                GesturePhase::Open,
                GesturePhase::Pinched,
                GesturePhase::Held,
                GesturePhase::Drag,
                GesturePhase::Scroll,
            ]
            .map(|p| JsValue::from_str(phase_name(p))),
        })
    }

    /// One camera frame: the index and thumb markers' centres (camera px;
    /// NaN: lost) and sizes (their windows' widths), at `tMs`. Freezes the
    /// pointer's cursor or frees it, updates `pointer` with the index tip
    /// (its `state` is this update's) and returns `{pointer, phase, frozen,
    /// press, release, button, scrollDy, wheelDy, ratio}`: `pointer` is what
    /// `pointer.update` returns, `press` and `release` the button's edges at
    /// the cursor (both: a click).
    #[allow(clippy::too_many_arguments)] // one number per argument keeps the frame allocation-free
    pub fn update(
        &mut self,
        pointer: &mut JsPointer,
        index_x: f64,
        index_y: f64,
        thumb_x: f64,
        thumb_y: f64,
        index_size: f64,
        thumb_size: f64,
        t_ms: f64,
    ) -> Object {
        let tips = HandTips {
            index: tip(index_x, index_y),
            thumb: tip(thumb_x, thumb_y),
            index_size: index_size as f32,
            thumb_size: thumb_size as f32,
        };
        let s = pointer.drive(|p| {
            let s = self.gestures.update(p, tips, t_ms);
            (s.pointer, s)
        });
        self.state_object(&s, pointer.state())
    }

    /// The pinch's phase: `'open'`, `'pinched'`, `'held'`, `'drag'` or
    /// `'scroll'`.
    #[wasm_bindgen(getter)]
    pub fn phase(&self) -> JsValue {
        self.phases[phase_index(self.gestures.phase())].clone()
    }

    /// Whether the button is down (a drag).
    #[wasm_bindgen(getter)]
    pub fn button(&self) -> bool {
        self.gestures.button()
    }

    /// Changes the options given, keeping the others. On error nothing
    /// changes.
    ///
    /// # Errors
    ///
    /// Throws as `new Gestures` does.
    #[wasm_bindgen(js_name = setOptions)]
    pub fn set_options(&mut self, options: &JsValue) -> JsResult<()> {
        let mut config = *self.gestures.config();
        GESTURE_OPTIONS.read(options, "options", &mut config)?;
        self.gestures.set_config(config).map_err(core_err)
    }

    /// The options in use (every key).
    #[wasm_bindgen(getter)]
    pub fn options(&self) -> Object {
        GESTURE_OPTIONS.object(*self.gestures.config())
    }
}

impl JsGestures {
    fn state_object(&self, s: &GestureState, pointer: Object) -> Object {
        let k = &self.keys;
        let o = Object::new();
        set(&o, &k[0], pointer.into());
        set(&o, &k[1], self.phases[phase_index(s.phase)].clone());
        set(&o, &k[2], s.frozen.into());
        set(&o, &k[3], s.press.into());
        set(&o, &k[4], s.release.into());
        set(&o, &k[5], s.button.into());
        set(&o, &k[6], s.scroll_dy.into());
        set(&o, &k[7], s.wheel_dy.into());
        set(&o, &k[8], s.ratio.into());
        o
    }
}

/// A phase's place in the names.
fn phase_index(p: GesturePhase) -> usize {
    match p {
        GesturePhase::Open => 0,
        GesturePhase::Pinched => 1,
        GesturePhase::Held => 2,
        GesturePhase::Drag => 3,
        GesturePhase::Scroll => 4,
    }
}
