//! `HandTracker`: the core [`HandTracker`] (index and thumb markers) with
//! its own frame buffer, with `Tracker`'s conventions: `track(rgba)`,
//! `frameBuffer()` + `trackBuffer()`, the next region's getters, and the
//! index's estimate through the same getters as a `Tracker`'s (so that code
//! written for one marker runs unchanged), the thumb's beside them.

use crate::convert::{JsResult, core_err, frame, frame_size, rect, rect_object, whole};
use crate::frame_buffer::FrameBuffer;
use crate::marker_finder::marker_color;
use crate::options::{Key, Options, Takes};
use crate::rgba::{Rgba, rgba_array};
use crate::tracker::{EstimateKeys, tracker_config};
use finger_mouse::frame::Rect;
use finger_mouse::tracking::{Estimate, MarkerColor};
use finger_mouse::{HandConfig, HandEstimate, HandTracker};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// What the number options take (their ranges are the core's to check).
const NUMBER: Takes = Takes::number("a number");

/// The options of `new HandTracker(…, hand)`.
const HAND_OPTIONS: Options<HandConfig> = Options(&[
    Key::read("thumbColor", read_thumb_color),
    Key::f32("keepApart", &NUMBER, |c| &mut c.keep_apart),
]);

/// `thumbColor`: `'blue'`, `'green'`, `'R,G,B'` of the tape, or a colour
/// range `{hue, hueTolerance, minSaturation, minValue}` over blue's.
fn read_thumb_color(c: &mut HandConfig, k: &str, v: &JsValue) -> JsResult<()> {
    c.thumb_color = marker_color(k, v, MarkerColor::BLUE)?;
    Ok(())
}

/// The index and thumb markers of one hand, tracked over frames of one size
/// (the core [`HandTracker`]), with its own frame buffer for the zero-copy
/// path.
///
/// JavaScript: `new HandTracker(rgba, width, height, indexBox, thumbBox,
/// options?, hand?)`; `thumbBox` `null`: the thumb is searched for by its
/// colour.
#[wasm_bindgen(js_name = HandTracker)]
pub struct JsHandTracker {
    tracker: HandTracker,
    buffer: FrameBuffer,
    region: Rect,
    last: HandEstimate,
    keys: EstimateKeys,
}

#[wasm_bindgen(js_class = HandTracker)]
impl JsHandTracker {
    /// Starts tracking the index marker inside `indexBox` and the thumb's
    /// inside `thumbBox` (or, `null`, wherever its colour is found) of the
    /// first frame `rgba`. `options` are `Tracker`'s, for both markers (the
    /// thumb's filter gets its own seed); `hand` is `{thumbColor,
    /// keepApart}`.
    ///
    /// # Errors
    ///
    /// Throws when the size, a box, an option or the frame is bad, as
    /// `new Tracker` does.
    #[wasm_bindgen(constructor)]
    pub fn new(
        rgba: &JsValue,
        width: &JsValue,
        height: &JsValue,
        index_box: &JsValue,
        thumb_box: &JsValue,
        options: &JsValue,
        hand: &JsValue,
    ) -> JsResult<JsHandTracker> {
        let (w, h) = frame_size(width, height)?;
        let index = rect("indexBox", index_box)?;
        let thumb = if thumb_box.is_null() || thumb_box.is_undefined() {
            None
        } else {
            Some(rect("thumbBox", thumb_box)?)
        };
        let tracker = tracker_config(options)?;
        let default = HandConfig::default();
        // The thumb's filter differs from the index's by its seed, as in
        // the core's defaults.
        let mut config = HandConfig {
            index: tracker,
            thumb: finger_mouse::TrackerConfig {
                seed: tracker.seed ^ default.thumb.seed,
                ..tracker
            },
            ..default
        };
        HAND_OPTIONS.read(hand, "hand", &mut config)?;
        config.validate().map_err(core_err)?;
        // As in `new Tracker`: checked and copied before allocating.
        let first = Rgba::new(rgba, w, h)?.to_vec()?;
        let tracker =
            HandTracker::new(&frame(&first, w, h)?, index, thumb, config).map_err(core_err)?;
        Ok(JsHandTracker {
            last: tracker.last(),
            region: tracker.next_region(),
            tracker,
            buffer: FrameBuffer::new(&first),
            keys: EstimateKeys::new(),
        })
    }

    /// Tracks into the frame `rgba` (its next region copied into the
    /// buffer); returns the index's estimate as `Tracker.track` does (the
    /// thumb's through the getters).
    ///
    /// # Errors
    ///
    /// Throws when `rgba` is not a frame of the tracker's size.
    pub fn track(&mut self, rgba: &JsValue) -> JsResult<Object> {
        let (w, h) = self.size();
        let array = rgba_array("rgba", rgba, self.buffer.len(), w, h)?;
        self.buffer.copy_region(&array, self.region, w);
        self.step()?;
        Ok(self.estimate())
    }

    /// Tracks into the frame already written into `frameBuffer()`.
    /// Allocates nothing.
    ///
    /// # Errors
    ///
    /// Throws only if the core refuses the frame.
    #[wasm_bindgen(js_name = trackBuffer)]
    pub fn track_buffer(&mut self) -> JsResult<()> {
        self.step()
    }

    /// A `Uint8Array` view of the frame buffer, as `Tracker.frameBuffer()`.
    #[wasm_bindgen(js_name = frameBuffer)]
    pub fn frame_buffer(&mut self) -> js_sys::Uint8Array {
        self.buffer.view()
    }

    /// Address of the frame buffer in wasm memory (bytes).
    #[wasm_bindgen(js_name = frameBufferPtr)]
    pub fn frame_buffer_ptr(&mut self) -> usize {
        self.buffer.ptr() as usize
    }

    /// Length of the frame buffer: `width × height × 4` bytes.
    #[wasm_bindgen(getter, js_name = frameBufferLength)]
    pub fn frame_buffer_length(&self) -> usize {
        self.buffer.len()
    }

    /// Frame width in pixels.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> u32 {
        self.size().0
    }

    /// Frame height in pixels.
    #[wasm_bindgen(getter)]
    pub fn height(&self) -> u32 {
        self.size().1
    }

    /// The next frame's region (what both markers need): left-most column.
    #[wasm_bindgen(getter, js_name = regionX)]
    pub fn region_x(&self) -> u32 {
        self.region.x as u32
    }

    /// The next frame's region: top-most row.
    #[wasm_bindgen(getter, js_name = regionY)]
    pub fn region_y(&self) -> u32 {
        self.region.y as u32
    }

    /// The next frame's region: number of columns.
    #[wasm_bindgen(getter, js_name = regionWidth)]
    pub fn region_width(&self) -> u32 {
        self.region.width
    }

    /// The next frame's region: number of rows.
    #[wasm_bindgen(getter, js_name = regionHeight)]
    pub fn region_height(&self) -> u32 {
        self.region.height
    }

    /// The index's last estimate: column (px).
    #[wasm_bindgen(getter)]
    pub fn x(&self) -> f32 {
        self.last.index.x
    }

    /// The index's last estimate: row (px).
    #[wasm_bindgen(getter)]
    pub fn y(&self) -> f32 {
        self.last.index.y
    }

    /// The index's last estimate: Bhattacharyya coefficient (0–1).
    #[wasm_bindgen(getter)]
    pub fn confidence(&self) -> f32 {
        self.last.index.confidence
    }

    /// The index's last estimate: effective sample size.
    #[wasm_bindgen(getter, js_name = nEff)]
    pub fn n_eff(&self) -> f32 {
        self.last.index.n_eff
    }

    /// Whether the index marker is lost.
    #[wasm_bindgen(getter)]
    pub fn lost(&self) -> bool {
        self.last.index.lost
    }

    /// Whether the index's estimate came from a re-acquisition search.
    #[wasm_bindgen(getter)]
    pub fn reacquired(&self) -> bool {
        self.last.index.reacquired
    }

    /// The thumb's column (px); NaN while it is lost or not yet found.
    #[wasm_bindgen(getter, js_name = thumbX)]
    pub fn thumb_x(&self) -> f32 {
        self.thumb().map_or(f32::NAN, |t| t.x)
    }

    /// The thumb's row (px); NaN while it is lost or not yet found.
    #[wasm_bindgen(getter, js_name = thumbY)]
    pub fn thumb_y(&self) -> f32 {
        self.thumb().map_or(f32::NAN, |t| t.y)
    }

    /// Whether the thumb is lost (or not yet found).
    #[wasm_bindgen(getter, js_name = thumbLost)]
    pub fn thumb_lost(&self) -> bool {
        self.thumb().is_none()
    }

    /// The index marker's size along the line between the two tapes (px;
    /// its window's width until both were measured): what a pinch's ratio
    /// divides by.
    #[wasm_bindgen(getter, js_name = indexSize)]
    pub fn index_size(&self) -> f32 {
        self.last.index_size
    }

    /// The thumb marker's size along the same line (px; 0 while it has never
    /// been found).
    #[wasm_bindgen(getter, js_name = thumbSize)]
    pub fn thumb_size(&self) -> f32 {
        self.last.thumb_size
    }

    /// The index's window `{x, y, width, height}` at its last estimate.
    #[wasm_bindgen(getter)]
    pub fn window(&self) -> Object {
        let (w, h) = self.tracker.index_tracker().window_size();
        rect_object(Rect::centered(self.last.index.x, self.last.index.y, w, h))
    }

    /// The index's window carried over to a `width × height` frame, as
    /// `Tracker.windowIn`.
    ///
    /// # Errors
    ///
    /// Throws when `width` or `height` is not a whole number from 1 to 8192.
    #[wasm_bindgen(js_name = windowIn)]
    pub fn window_in(&self, width: &JsValue, height: &JsValue) -> JsResult<Object> {
        let expected = "a whole number from 1 to 8192";
        let w = whole("width", width, 1.0, 8192.0, expected)? as u32;
        let h = whole("height", height, 1.0, 8192.0, expected)? as u32;
        let r = self.tracker.index_tracker().window_in(w, h);
        Ok(rect_object(r.map_err(core_err)?))
    }

    /// The index's last estimate as an object, as `Tracker.estimate`.
    #[wasm_bindgen(getter)]
    pub fn estimate(&self) -> Object {
        self.keys.object(&self.last.index)
    }
}

impl JsHandTracker {
    fn size(&self) -> (u32, u32) {
        self.tracker.index_tracker().frame_size()
    }

    /// The thumb's estimate while it is seen.
    fn thumb(&self) -> Option<&Estimate> {
        self.last.thumb.as_ref().filter(|t| !t.lost)
    }

    fn step(&mut self) -> JsResult<()> {
        let (w, h) = self.size();
        let frame = frame(self.buffer.as_slice(), w, h)?;
        self.last = self.tracker.track(&frame).map_err(core_err)?;
        self.region = self.tracker.next_region();
        Ok(())
    }
}
