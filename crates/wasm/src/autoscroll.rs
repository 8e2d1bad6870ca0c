//! `Autoscroll`: the core's [`Autoscroll`], scrolling with one marker (the
//! click window's Scroll action) and the scroll zones at the viewport's
//! edges, and the options of `new Autoscroll` and `options`, read into and
//! back out of [`AutoscrollConfig`].

use crate::convert::{JsResult, core_err};
use crate::options::{Key, Options, Takes};
use finger_mouse::pointer::{Autoscroll, AutoscrollConfig};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// What the number options take (their ranges are the core's to check).
const NUMBER: Takes = Takes::number("a number");

/// The options of `new Autoscroll` and `options`.
const AUTOSCROLL_OPTIONS: Options<AutoscrollConfig> = Options(&[
    Key::f64("deadZone", &NUMBER, |c| &mut c.dead_zone),
    Key::f64("speed", &NUMBER, |c| &mut c.speed),
    Key::f64("maxSpeed", &NUMBER, |c| &mut c.max_speed),
    Key::f64("returnMs", &NUMBER, |c| &mut c.return_ms),
    Key::f64("edge", &NUMBER, |c| &mut c.edge),
    Key::f64("edgeMs", &NUMBER, |c| &mut c.edge_ms),
]);

/// Scrolling with one marker (the core [`Autoscroll`]): begun where a dwell
/// made the click window's `'scroll'` gesture, then every frame the whole
/// px to scroll by, from the cursor's offset from that origin; and the
/// scroll zones at the viewport's top and bottom edges.
///
/// JavaScript: `new Autoscroll(options?)`; every frame
/// `autoscroll.update(x, y, tMs, height, onWindow)`, then `stepX`, `stepY`.
#[wasm_bindgen(js_name = Autoscroll)]
pub struct JsAutoscroll {
    scroll: Autoscroll,
    step: (f64, f64),
}

#[wasm_bindgen(js_class = Autoscroll)]
impl JsAutoscroll {
    /// An autoscroll with `options` (`{deadZone, speed, maxSpeed, returnMs,
    /// edge, edgeMs}`, page px and ms) over the defaults, not scrolling.
    ///
    /// # Errors
    ///
    /// Throws when an option is unknown, not a number or out of range.
    #[wasm_bindgen(constructor)]
    pub fn new(options: &JsValue) -> JsResult<JsAutoscroll> {
        let mut config = AutoscrollConfig::default();
        AUTOSCROLL_OPTIONS.read(options, "options", &mut config)?;
        let scroll = Autoscroll::new(config).map_err(core_err)?;
        Ok(JsAutoscroll {
            scroll,
            step: (0.0, 0.0),
        })
    }

    /// The options in force, every key.
    #[wasm_bindgen(getter)]
    pub fn options(&self) -> Object {
        AUTOSCROLL_OPTIONS.object(*self.scroll.config())
    }

    /// Whether a scroll runs.
    #[wasm_bindgen(getter)]
    pub fn scrolling(&self) -> bool {
        self.scroll.is_scrolling()
    }

    /// Whether `dwell` may take a dwell now: a scroll runs, or one just
    /// ended by the cursor's return (false: no dwell is taken).
    #[wasm_bindgen(getter, js_name = takesDwells)]
    pub fn takes_dwells(&self) -> bool {
        self.scroll.takes_dwells()
    }

    /// Where the running scroll began, page px (undefined: none runs).
    #[wasm_bindgen(getter, js_name = originX)]
    pub fn origin_x(&self) -> Option<f64> {
        self.scroll.origin().map(|o| o.0)
    }

    /// Where the running scroll began, page px (undefined: none runs).
    #[wasm_bindgen(getter, js_name = originY)]
    pub fn origin_y(&self) -> Option<f64> {
        self.scroll.origin().map(|o| o.1)
    }

    /// The last update's horizontal step, whole page px (right positive).
    #[wasm_bindgen(getter, js_name = stepX)]
    pub fn step_x(&self) -> f64 {
        self.step.0
    }

    /// The last update's vertical step, whole page px (down positive).
    #[wasm_bindgen(getter, js_name = stepY)]
    pub fn step_y(&self) -> f64 {
        self.step.1
    }

    /// Begins a scroll with its origin at the cursor `(x, y)` at `tMs` (a
    /// non-finite coordinate begins nothing).
    pub fn begin(&mut self, x: f64, y: f64, t_ms: f64) {
        self.scroll.begin(x, y, t_ms);
    }

    /// One frame at `tMs` with the cursor at `(x, y)` (NaN: the tip is not
    /// seen) in a viewport `height` px tall; `onWindow`: the cursor is over
    /// the click window. Returns whether anything scrolls now (`stepX`,
    /// `stepY`).
    pub fn update(&mut self, x: f64, y: f64, t_ms: f64, height: f64, on_window: bool) -> bool {
        self.step = self.scroll.update(Some((x, y)), t_ms, height, on_window);
        self.step != (0.0, 0.0)
    }

    /// A dwell completed at `(x, y)`, on the click window (`onWindow`) or
    /// not: whether the autoscroll takes it (nothing else acts on it). It
    /// ends a running scroll within the dead zone or on the window; beyond
    /// the dead zone it is taken and holds the speed.
    pub fn dwell(&mut self, x: f64, y: f64, on_window: bool) -> bool {
        self.scroll.dwell(x, y, on_window)
    }

    /// Ends a running scroll; returns whether one ran.
    pub fn cancel(&mut self) -> bool {
        self.step = (0.0, 0.0);
        self.scroll.cancel()
    }
}
