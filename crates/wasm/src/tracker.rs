//! `Tracker`: the core [`Tracker`] with its own frame buffer, and the
//! options of `new Tracker(…, options)`.

use crate::convert::{
    JsResult, core_err, frame, frame_size, not_allowed, number, rect, rect_object, seed, set,
    string, whole,
};
use crate::frame_buffer::FrameBuffer;
use crate::i420::{Plane, i420_to_rgba};
use crate::options::{Key, Options, Takes};
use crate::rgba::{Rgba, rgba_array};
use finger_mouse::frame::Rect;
use finger_mouse::tracking::mean_shift::MeanShiftConfig;
use finger_mouse::tracking::tracker::METHOD_NAMES;
use finger_mouse::tracking::{Estimate, History, Method, Tracker, TrackerConfig};
use js_sys::{Float32Array, Object, Uint8Array};
use wasm_bindgen::prelude::*;

/// What the tracker's number options take (their ranges are the core's to
/// check and name).
const NUMBER: Takes = Takes::number("a number");

/// The options of `new Tracker` and `MarkerFinder.startTracker`.
const TRACKER_OPTIONS: Options<TrackerConfig> = Options(&[
    Key::read("method", |c, k, v| {
        let name = string(k, v, &format!("one of {}", METHOD_NAMES.join(", ")))?;
        c.method = Method::parse(&name).map_err(core_err)?;
        Ok(())
    }),
    Key::read("particles", |c, k, v| {
        let expected = "a whole number from 1 to 100000";
        c.particles = whole(k, v, 0.0, u32::MAX as f64, expected)? as usize;
        Ok(())
    }),
    Key::read("sigma", |c, k, v| {
        c.sigma = Some(number(k, v, NUMBER.text())? as f32);
        Ok(())
    }),
    Key::f32("lambda", &NUMBER, |c| &mut c.lambda),
    Key::f32("resampleBelow", &NUMBER, |c| &mut c.resample_below),
    Key::read("seed", |c, _, v| {
        c.seed = seed(v)?;
        Ok(())
    }),
    Key::bool("redetect", |c| &mut c.redetect),
    Key::f32("searchBelow", &NUMBER, |c| &mut c.search_below),
    Key::f32("acceptAbove", &NUMBER, |c| &mut c.accept_above),
    Key::f32("lostBelow", &NUMBER, |c| &mut c.lost_below),
    Key::u32("lostAfter", &LOST_AFTER, |c| &mut c.lost_after),
    Key::u32("refine", &REFINE, |c| &mut c.refine),
    Key::f32("speedSigma", &NUMBER, |c| &mut c.speed_sigma),
    Key::bool("requireSkin", |c| &mut c.require_skin),
    Key::f32("modelUpdate", &NUMBER, |c| &mut c.model_update),
    Key::f32("updateAbove", &NUMBER, |c| &mut c.update_above),
    Key::read("history", |c, k, v| {
        const EXPECTED: &str = "\"estimate\" or \"particle\"";
        c.history = match string(k, v, EXPECTED)?.as_str() {
            "estimate" => History::Estimate,
            "particle" => History::Particle,
            _ => return Err(not_allowed(k, v, EXPECTED)),
        };
        Ok(())
    }),
    Key::read("hueBins", |c, k, v| {
        c.color.hue_bins = bins(k, v)?;
        Ok(())
    }),
    Key::read("saturationBins", |c, k, v| {
        c.color.saturation_bins = bins(k, v)?;
        Ok(())
    }),
    Key::read("valueBins", |c, k, v| {
        c.color.value_bins = bins(k, v)?;
        Ok(())
    }),
    Key::f32("minSaturation", &NUMBER, |c| &mut c.color.min_saturation),
    Key::f32("minValue", &NUMBER, |c| &mut c.color.min_value),
    Key::read("meanShift", |c, k, v| {
        MEAN_SHIFT_OPTIONS.read_nested(v, k, &mut c.mean_shift)
    }),
]);

/// The options of `meanShift`.
const MEAN_SHIFT_OPTIONS: Options<MeanShiftConfig> = Options(&[
    Key::u32("maxIterations", &MAX_ITERATIONS, |c| &mut c.max_iterations),
    Key::f32("epsilon", &NUMBER, |c| &mut c.epsilon),
]);

/// What `lostAfter` takes.
const LOST_AFTER: Takes = Takes::whole(u32::MAX, "a whole number from 1 to 10000");

/// What `refine` takes.
const REFINE: Takes = Takes::whole(u32::MAX, "a whole number from 0 to 10");

/// What `meanShift.maxIterations` takes.
const MAX_ITERATIONS: Takes = Takes::whole(u32::MAX, "a whole number from 1 to 1000");

/// A number of histogram bins.
fn bins(name: &str, v: &JsValue) -> JsResult<u8> {
    whole(name, v, 0.0, 255.0, "a whole number from 1 to 16").map(|n| n as u8)
}

/// `TrackerConfig` from an options object, checked by the core. Without a
/// `seed` the seed is drawn from the platform's random source.
pub(crate) fn tracker_config(options: &JsValue) -> JsResult<TrackerConfig> {
    let mut c = TrackerConfig {
        seed: random_seed(),
        ..TrackerConfig::default()
    };
    TRACKER_OPTIONS.read(options, "options", &mut c)?;
    c.validate().map_err(core_err)?;
    Ok(c)
}

/// A seed from the platform's random source (`crypto.getRandomValues`),
/// limited to 53 bits so that `tracker.seed` reports it exactly.
fn random_seed() -> u64 {
    getrandom::u64().unwrap_or(0x5eed) & ((1u64 << 53) - 1)
}

/// A fingertip tracker over frames of one size (the core [`Tracker`]), with
/// its own frame buffer for the zero-copy path.
///
/// JavaScript: `new Tracker(rgba, width, height, box, options?)`.
#[wasm_bindgen(js_name = Tracker)]
pub struct JsTracker {
    tracker: Tracker,
    /// `width × height × 4` bytes, in an allocation only ever used for
    /// frames; moved only by a `reset` to a larger frame size.
    buffer: FrameBuffer,
    /// `tracker.next_region()`, kept after every call that moves the
    /// tracker, for the getters.
    region: Rect,
    /// A frame's worth of I420 (`width × height × 3 / 2` bytes and a little,
    /// allocated on the first `i420Buffer()`), for `writeI420`; a frame
    /// buffer too, so that a view kept after `free()` writes into frame
    /// buffers only.
    i420: FrameBuffer,
    last: Estimate,
    keys: EstimateKeys,
}

/// The property names of an estimate object, made once per tracker.
pub(crate) struct EstimateKeys([JsValue; 8]);

impl EstimateKeys {
    pub(crate) fn new() -> Self {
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
    ///
    /// # Errors
    ///
    /// Throws when `width` or `height` is not a frame side, `box` is not a
    /// box inside the frame, an option is unknown or out of range, or `rgba`
    /// is not a frame of that size.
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
        let config = tracker_config(options)?;
        // Checked and remembered before allocating: the allocation may grow
        // wasm memory and detach `rgba` if it is a view of it.
        let frame = Rgba::new(rgba, w, h)?.to_vec()?;
        JsTracker::start(&frame, w, h, window, config)
    }

    /// Tracks into the frame `rgba` (copied into the tracker's buffer) and
    /// returns `{x, y, vx, vy, confidence, nEff, lost, reacquired}`.
    ///
    /// # Errors
    ///
    /// Throws when `rgba` is not a frame of the tracker's size.
    pub fn track(&mut self, rgba: &JsValue) -> JsResult<Object> {
        let (w, h) = self.tracker.frame_size();
        let array = rgba_array("rgba", rgba, self.buffer.len(), w, h)?;
        self.buffer.copy_region(&array, self.region, w);
        self.step()?;
        Ok(self.estimate())
    }

    /// Tracks into the frame already written into [`Self::frame_buffer`]. The
    /// estimate is then read through the getters (`x`, `y`, …). Allocates
    /// nothing.
    ///
    /// # Errors
    ///
    /// Throws only if the core refuses the frame, which a frame buffer of
    /// the tracker's own size never makes it do.
    #[wasm_bindgen(js_name = trackBuffer)]
    pub fn track_buffer(&mut self) -> JsResult<()> {
        self.step()
    }

    /// Starts again on the frame `rgba` with the marker inside `box`: a new
    /// reference model, the same options (and seed). `width` and `height`
    /// change the frame size; left out, the size stays. A view made by
    /// `frameBuffer()` before a reset to another size is stale: make a new
    /// one (the old one still points at frame-buffer memory, never at
    /// anything else's, and js/core.js's `trackBuffer()` refuses to run
    /// until it is replaced).
    ///
    /// # Errors
    ///
    /// Throws, changing nothing, as `new Tracker` does for a bad size, box or
    /// frame.
    pub fn reset(
        &mut self,
        rgba: &JsValue,
        #[wasm_bindgen(js_name = box)] window: &JsValue,
        width: &JsValue,
        height: &JsValue,
    ) -> JsResult<()> {
        let (w, h) = if width.is_undefined() && height.is_undefined() {
            self.tracker.frame_size()
        } else {
            frame_size(width, height)?
        };
        let window = rect("box", window)?;
        // As in `new`: `rgba` may be a view of wasm memory (even of this
        // tracker's own frame buffer) that the allocation detaches. Checked
        // on a scratch copy first, so that a failed reset leaves the tracker
        // as it was.
        let buffer = Rgba::new(rgba, w, h)?.to_vec()?;
        let tracker = Tracker::new(&frame(&buffer, w, h)?, window, *self.tracker.config())
            .map_err(core_err)?;
        self.buffer.replace(&buffer);
        self.last = *tracker.last();
        self.region = tracker.next_region();
        self.tracker = tracker;
        Ok(())
    }

    /// A `Uint8Array` view of the tracker's frame buffer (`width × height × 4`
    /// bytes) in wasm memory: write a frame into it, then call
    /// `trackBuffer()`. The view goes stale when wasm memory grows (its
    /// `byteLength` becomes 0 and `view.buffer !== wasmMemory().buffer`) or
    /// a `reset` changes the frame size: make a new one then (js/core.js
    /// makes it on the next `frameBuffer()` call and throws from
    /// `trackBuffer()` while the stale one is the last handed out).
    #[wasm_bindgen(js_name = frameBuffer)]
    pub fn frame_buffer(&mut self) -> Uint8Array {
        self.buffer.view()
    }

    /// A `Uint8Array` view of the tracker's I420 buffer in wasm memory, room
    /// for a whole frame (`width × height × 3 / 2` bytes, allocated on the
    /// first call: that may grow wasm memory): `videoFrame.copyTo(view, {
    /// rect })` of an I420 frame, then `writeI420`. Stale, like
    /// `frameBuffer()`'s, when wasm memory grows: make it before each copy.
    #[wasm_bindgen(js_name = i420Buffer)]
    pub fn i420_buffer(&mut self) -> Uint8Array {
        let (w, h) = self.tracker.frame_size();
        let len = w as usize * h as usize * 3 / 2 + w as usize + h as usize + 2;
        self.i420.grow_zeroed(len);
        self.i420.view()
    }

    /// Converts the I420 block in `i420Buffer()` (`width × height` pixels,
    /// its Y, U and V planes at the offsets and strides `VideoFrame.copyTo`
    /// returned, as six numbers so that nothing is allocated) to RGBA into
    /// the frame buffer at (`x`, `y`), with BT.601 limited range (what
    /// Chromium assumes for a frame without a colour space).
    ///
    /// # Errors
    ///
    /// Throws, writing nothing, when the block is not inside the frame, does
    /// not start on even coordinates, or a plane reaches past the buffer.
    #[wasm_bindgen(js_name = writeI420)]
    #[allow(clippy::too_many_arguments)] // a box and three planes, as scalars: no allocation
    pub fn write_i420(
        &mut self,
        x: u32,
        y: u32,
        width: u32,
        height: u32,
        y_offset: u32,
        y_stride: u32,
        u_offset: u32,
        u_stride: u32,
        v_offset: u32,
        v_stride: u32,
    ) -> JsResult<()> {
        let (fw, fh) = self.tracker.frame_size();
        let inside = x.checked_add(width).is_some_and(|r| r <= fw)
            && y.checked_add(height).is_some_and(|b| b <= fh);
        if !inside || !x.is_multiple_of(2) || !y.is_multiple_of(2) {
            return Err(JsError::new(&format!(
                "writeI420({x}, {y}, {width}, {height}) is not allowed: the block must lie \
                 inside the {fw}×{fh} frame and start on even coordinates"
            )));
        }
        let plane = |offset: u32, stride: u32| Plane {
            offset: offset as usize,
            stride: stride as usize,
        };
        let planes = [
            plane(y_offset, y_stride),
            plane(u_offset, u_stride),
            plane(v_offset, v_stride),
        ];
        let stride = fw as usize * 4;
        let at = y as usize * stride + x as usize * 4;
        let size = (width as usize, height as usize);
        let out = self.buffer.as_mut_slice();
        if i420_to_rgba(self.i420.as_slice(), planes, size, out, (at, stride)) {
            Ok(())
        } else {
            Err(JsError::new(
                "writeI420: a plane reaches past i420Buffer(): copy the frame into i420Buffer() \
                 and pass the layout copyTo returned",
            ))
        }
    }

    /// Address of the frame buffer in wasm memory (bytes), for making a view
    /// by hand: `new Uint8Array(wasmMemory().buffer, ptr, len)`.
    #[wasm_bindgen(js_name = frameBufferPtr)]
    pub fn frame_buffer_ptr(&mut self) -> usize {
        self.buffer.ptr() as usize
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
    ///
    /// # Errors
    ///
    /// Throws when `width` or `height` is not a whole number from 1 to 8192.
    #[wasm_bindgen(js_name = windowIn)]
    pub fn window_in(&self, width: &JsValue, height: &JsValue) -> JsResult<Object> {
        let expected = "a whole number from 1 to 8192";
        let w = whole("width", width, 1.0, 8192.0, expected)? as u32;
        let h = whole("height", height, 1.0, 8192.0, expected)? as u32;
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

    /// The next frame's region (the pixels the next `track` reads, the
    /// whole frame while searching): column of its left-most pixel.
    #[wasm_bindgen(getter, js_name = regionX)]
    pub fn region_x(&self) -> u32 {
        self.region.x as u32
    }

    /// The next frame's region: row of its top-most pixel.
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
        self.keys.object(&self.last)
    }
}

impl EstimateKeys {
    /// `e` as `{x, y, vx, vy, confidence, nEff, lost, reacquired}`.
    pub(crate) fn object(&self, e: &Estimate) -> Object {
        let o = Object::new();
        let k = &self.0;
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
    /// A tracker started on the frame `rgba` (`width × height × 4` bytes,
    /// copied into its frame buffer) with the marker inside `window`.
    pub(crate) fn start(
        rgba: &[u8],
        width: u32,
        height: u32,
        window: Rect,
        config: TrackerConfig,
    ) -> JsResult<JsTracker> {
        let tracker =
            Tracker::new(&frame(rgba, width, height)?, window, config).map_err(core_err)?;
        Ok(JsTracker {
            last: *tracker.last(),
            region: tracker.next_region(),
            i420: FrameBuffer::zeroed(0),
            tracker,
            buffer: FrameBuffer::new(rgba),
            keys: EstimateKeys::new(),
        })
    }

    fn step(&mut self) -> JsResult<()> {
        let (w, h) = self.tracker.frame_size();
        let frame = frame(self.buffer.as_slice(), w, h)?;
        self.last = self.tracker.track(&frame).map_err(core_err)?;
        self.region = self.tracker.next_region();
        Ok(())
    }
}
