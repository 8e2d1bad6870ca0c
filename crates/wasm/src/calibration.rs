//! `Calibration`: the core [`Calibration`] of `init=auto`, looking at the
//! frame in a `MarkerFinder`'s buffer (no copy), and the mask of what the
//! finder takes for the tape copied into a caller's array from a buffer
//! kept here (nothing allocated per frame, no view of wasm memory handed
//! out).

use crate::convert::{JsResult, core_err, frame_size, not_allowed, number, rect_object, set};
use crate::marker_finder::{JsMarkerFinder, marker_color};
use crate::rgba::rgba_array;
use finger_mouse::tracking::{Calibration, Circle, MarkerColor, Place, TapeColor, Verdict};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// Looks at frames before a tracker starts by itself: whether the view
/// holds look-alikes of the tape's colour, the circle to hold the tape in,
/// and the mask of the tape's colour.
///
/// JavaScript: `new Calibration(width, height, color?)`.
#[wasm_bindgen(js_name = Calibration)]
pub struct JsCalibration {
    calibration: Calibration,
    width: u32,
    height: u32,
    /// The mask's RGBA bytes, written each `maskInto`, then copied out.
    mask: Vec<u8>,
}

#[wasm_bindgen(js_class = Calibration)]
impl JsCalibration {
    /// A calibration for `width × height` frames and the marker `color`
    /// (as `new MarkerFinder`'s: `'red'`, the default, `'blue'`,
    /// `'green'`, `'R,G,B'` or a range).
    ///
    /// # Errors
    ///
    /// Throws when the size is not a frame size or the colour is not one.
    #[wasm_bindgen(constructor)]
    pub fn new(width: &JsValue, height: &JsValue, color: &JsValue) -> JsResult<JsCalibration> {
        let (w, h) = frame_size(width, height)?;
        let c = marker_color("color", color, MarkerColor::RED)?;
        let calibration = Calibration::new(w, h, c).map_err(core_err)?;
        let (mw, mh) = calibration.mask_size();
        Ok(JsCalibration {
            calibration,
            width: w,
            height: h,
            mask: vec![0; (mw * mh * 4) as usize],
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

    /// Columns of the mask `maskInto` writes.
    #[wasm_bindgen(getter, js_name = maskWidth)]
    pub fn mask_width(&self) -> u32 {
        self.calibration.mask_size().0
    }

    /// Rows of the mask `maskInto` writes.
    #[wasm_bindgen(getter, js_name = maskHeight)]
    pub fn mask_height(&self) -> u32 {
        self.calibration.mask_size().1
    }

    /// Looks at the frame in `finder`'s buffer: `{kind, box, count, place,
    /// suggest, also}` (see js/extras.d.ts).
    ///
    /// # Errors
    ///
    /// Throws when the finder's frames are not of this calibration's size.
    pub fn see(&mut self, finder: &JsMarkerFinder) -> JsResult<Object> {
        let frame = finder.frame()?;
        let v = self.calibration.see(&frame).map_err(core_err)?;
        Ok(verdict_object(v))
    }

    /// The circle to hold the tape in, `{x, y, radius}` (frame px), or
    /// `null` until one is asked for.
    #[wasm_bindgen(getter)]
    pub fn circle(&self) -> JsValue {
        self.calibration
            .circle()
            .map_or(JsValue::NULL, |c| circle_object(c).into())
    }

    /// Forgets what it has seen (no circle).
    pub fn reset(&mut self) {
        self.calibration.reset();
    }

    /// Writes the mask of the frame last seen into `out`, an RGBA array of
    /// `maskWidth × maskHeight × 4` bytes (an `ImageData`'s `data`): `rgba`
    /// (0xRRGGBBAA) where a cell is of the tape's colour, transparent
    /// elsewhere.
    ///
    /// # Errors
    ///
    /// Throws when `out` is not a `Uint8Array` or `Uint8ClampedArray` of
    /// that length, or `rgba` is not a whole
    /// number from 0 to 0xFFFFFFFF.
    #[wasm_bindgen(js_name = maskInto)]
    pub fn mask_into(&mut self, out: &JsValue, rgba: &JsValue) -> JsResult<()> {
        let c = number("rgba", rgba, "a colour 0xRRGGBBAA")?;
        if !(c.fract() == 0.0 && (0.0..=u32::MAX as f64).contains(&c)) {
            return Err(not_allowed("rgba", rgba, "a colour 0xRRGGBBAA"));
        }
        let (w, h) = self.calibration.mask_size();
        // Read through the typed arrays' own getters, as a frame is.
        let out = rgba_array("out", out, self.mask.len(), w, h)?;
        self.calibration
            .write_mask(&mut self.mask, (c as u32).to_be_bytes())
            .map_err(core_err)?;
        out.copy_from(&self.mask);
        Ok(())
    }
}

/// A verdict as `{kind, box, count, place, suggest, also}`: `kind` one of
/// `'none'`, `'waiting'`, `'clear'`, `'lookAlikes'`, `'tooClose'`, `'held'`;
/// the others `null` where the kind has none.
fn verdict_object(v: Verdict) -> Object {
    let o = Object::new();
    let (kind, window, count, place, suggest, also) = match v {
        Verdict::NoMarker => ("none", None, None, None, None, None),
        Verdict::Waiting { window } => ("waiting", Some(window), None, None, None, None),
        Verdict::Clear { window } => ("clear", Some(window), None, None, None, None),
        Verdict::Held { window } => ("held", Some(window), None, None, None, None),
        Verdict::LookAlikes { count, place } => {
            ("lookAlikes", None, Some(count), Some(place), None, None)
        }
        Verdict::TooClose {
            place,
            suggest,
            also,
        } => ("tooClose", None, None, Some(place), Some(suggest), also),
    };
    let or_null = |v: Option<JsValue>| v.unwrap_or(JsValue::NULL);
    set(&o, &"kind".into(), kind.into());
    set(
        &o,
        &"box".into(),
        or_null(window.map(|w| rect_object(w).into())),
    );
    set(&o, &"count".into(), or_null(count.map(Into::into)));
    set(
        &o,
        &"place".into(),
        or_null(place.map(|p| place_object(p).into())),
    );
    let name = |t: Option<TapeColor>| or_null(t.map(|t| t.name().into()));
    set(&o, &"suggest".into(), name(suggest));
    set(&o, &"also".into(), name(also));
    o
}

/// `{column, row}`: thirds of the picture, 0–2 from the left and the top.
fn place_object(p: Place) -> Object {
    let o = Object::new();
    set(&o, &"column".into(), p.column.into());
    set(&o, &"row".into(), p.row.into());
    o
}

/// `{x, y, radius}`.
fn circle_object(c: Circle) -> Object {
    let o = Object::new();
    set(&o, &"x".into(), c.x.into());
    set(&o, &"y".into(), c.y.into());
    set(&o, &"radius".into(), c.radius.into());
    o
}
