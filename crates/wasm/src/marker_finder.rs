//! `MarkerFinder`: the core [`MarkerFinder`] with its own frame buffer, for
//! automatic and click-to-initialise starts of a tracker.

use crate::convert::{
    JsResult, core_err, frame, frame_size, is_object, number, rect, rect_object, string,
};
use crate::frame_buffer::FrameBuffer;
use crate::options::{Key, Options, Takes};
use crate::tracker::{JsTracker, tracker_config};
use finger_mouse::tracking::{MarkerColor, MarkerFinder, MarkerRegion};
use js_sys::Uint8Array;
use wasm_bindgen::prelude::*;

/// What every key of `color` takes.
const FRACTION: Takes = Takes::number("a number from 0 to 1");

/// The options of `new MarkerFinder(width, height, color)`.
pub(crate) const COLOR_OPTIONS: Options<MarkerColor> = Options(&[
    Key::f32("hue", &FRACTION, |c| &mut c.hue),
    Key::f32("hueTolerance", &FRACTION, |c| &mut c.hue_tolerance),
    Key::f32("minSaturation", &FRACTION, |c| &mut c.min_saturation),
    Key::f32("minValue", &FRACTION, |c| &mut c.min_value),
]);

/// Finds the marker in a frame (the core [`MarkerFinder`]), with its own
/// frame buffer: write a frame into `frameBuffer()`, then call `find()`
/// (automatic initialisation) or `findAt(x, y)` (click-to-initialise), and
/// start a tracker on that same frame with `startTracker(box, options)`.
///
/// JavaScript: `new MarkerFinder(width, height, color?)`.
#[wasm_bindgen(js_name = MarkerFinder)]
pub struct JsMarkerFinder {
    finder: MarkerFinder,
    /// `width × height × 4` bytes, in an allocation only ever used for
    /// frames (a view kept after `free()` writes into frame buffers only).
    buffer: FrameBuffer,
    width: u32,
    height: u32,
}

#[wasm_bindgen(js_class = MarkerFinder)]
impl JsMarkerFinder {
    /// A finder for `width × height` frames; `color`: `'red'` (the
    /// default), `'blue'`, `'green'`, `'R,G,B'` of the tape, or `{hue,
    /// hueTolerance, minSaturation, minValue}` (all 0–1) over red's.
    ///
    /// # Errors
    ///
    /// Throws when the size is not a frame size or a key of `color` is
    /// unknown or out of range.
    #[wasm_bindgen(constructor)]
    pub fn new(width: &JsValue, height: &JsValue, color: &JsValue) -> JsResult<JsMarkerFinder> {
        let (w, h) = frame_size(width, height)?;
        let c = marker_color("color", color, MarkerColor::RED)?;
        let finder = MarkerFinder::new(w, h, c).map_err(core_err)?;
        Ok(JsMarkerFinder {
            finder,
            buffer: FrameBuffer::zeroed(w as usize * h as usize * 4),
            width: w,
            height: h,
        })
    }

    /// The frame in the finder's buffer, for a [`JsCalibration`] to look
    /// at.
    ///
    /// [`JsCalibration`]: crate::calibration::JsCalibration
    pub(crate) fn frame(&self) -> JsResult<finger_mouse::Frame<'_>> {
        frame(self.buffer.as_slice(), self.width, self.height)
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
    /// `Tracker.frameBuffer()` (js/extras.js refuses to `find` while the
    /// view it last handed out is stale).
    #[wasm_bindgen(js_name = frameBuffer)]
    pub fn frame_buffer(&mut self) -> Uint8Array {
        self.buffer.view()
    }

    /// The marker in the frame buffer: the window `{x, y, width, height}` to
    /// track, or `null` when there is none.
    ///
    /// # Errors
    ///
    /// Throws only if the core refuses the frame buffer, which is always of
    /// the finder's size.
    pub fn find(&mut self) -> JsResult<JsValue> {
        let frame = frame(self.buffer.as_slice(), self.width, self.height)?;
        let found = self.finder.find(&frame).map_err(core_err)?;
        Ok(window_or_null(found))
    }

    /// The marker region at (or within 12 px of) the pixel `(x, y)`, or
    /// `null`.
    ///
    /// # Errors
    ///
    /// Throws when `x` or `y` is not a number.
    #[wasm_bindgen(js_name = findAt)]
    pub fn find_at(&mut self, x: &JsValue, y: &JsValue) -> JsResult<JsValue> {
        let x = number("x", x, "a number of px")? as f32;
        let y = number("y", y, "a number of px")? as f32;
        let frame = frame(self.buffer.as_slice(), self.width, self.height)?;
        let found = self.finder.find_at(&frame, x, y).map_err(core_err)?;
        Ok(window_or_null(found))
    }

    /// The tape's colour learnt from `box` round it in the frame in the
    /// buffer, `'R,G,B'` (as `new MarkerFinder` takes it), or `null` when
    /// the box holds too little of one colour or it is this finder's
    /// already (the core's `MarkerFinder::learnt_color`).
    ///
    /// # Errors
    ///
    /// Throws when `box` is not a box.
    #[wasm_bindgen(js_name = learntColor)]
    pub fn learnt_color(
        &self,
        #[wasm_bindgen(js_name = box)] window: &JsValue,
    ) -> JsResult<JsValue> {
        let window = rect("box", window)?;
        let frame = frame(self.buffer.as_slice(), self.width, self.height)?;
        Ok(self
            .finder
            .learnt_color(&frame, &window)
            .map_or(JsValue::NULL, |[r, g, b]| format!("{r},{g},{b}").into()))
    }

    /// A new `Tracker` started on the frame in this finder's buffer with the
    /// marker inside `box` (no copy through JavaScript).
    ///
    /// # Errors
    ///
    /// Throws as `new Tracker` does for a bad box or options.
    #[wasm_bindgen(js_name = startTracker)]
    pub fn start_tracker(
        &self,
        #[wasm_bindgen(js_name = box)] window: &JsValue,
        options: &JsValue,
    ) -> JsResult<JsTracker> {
        let window = rect("box", window)?;
        let config = tracker_config(options)?;
        JsTracker::start(
            self.buffer.as_slice(),
            self.width,
            self.height,
            window,
            config,
        )
    }
}

/// A marker colour: `undefined` → `default`; `'red'`, `'blue'`, `'green'`
/// or `'R,G,B'` of the tape; or a range `{hue, hueTolerance,
/// minSaturation, minValue}` over `default`'s.
pub(crate) fn marker_color(name: &str, v: &JsValue, default: MarkerColor) -> JsResult<MarkerColor> {
    let mut color = default;
    if v.is_undefined() || is_object(v) {
        COLOR_OPTIONS.read_nested(v, name, &mut color)?;
        return Ok(color);
    }
    let text = string(
        name,
        v,
        "'red', 'blue', 'green', 'R,G,B' or {hue, hueTolerance, …}",
    )?;
    MarkerColor::parse(&text).map_err(core_err)
}

/// The window to track of a marker found, `{x, y, width, height}`, or
/// `null`.
fn window_or_null(found: Option<MarkerRegion>) -> JsValue {
    found.map_or(JsValue::NULL, |r| rect_object(r.window).into())
}
