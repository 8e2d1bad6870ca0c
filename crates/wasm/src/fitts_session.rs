//! `FittsSession`: the Fitts' law statistics of the page's practice targets
//! (the core's [`fitts::Session`]), each selection with how it was made.

use crate::convert::{JsResult, core_err, number, set, string};
use finger_mouse::fitts::{self, SelectedBy};
use js_sys::Object;
use wasm_bindgen::prelude::*;

/// The Fitts' law statistics of one sequence of selections (the core
/// [`fitts::Session`]); the page adds a trial per selection, saying whether
/// a dwell, a pinch or the mouse made it, and reads the whole run's summary
/// or one way's alone.
///
/// JavaScript: `new FittsSession(targetWidth)`.
#[wasm_bindgen(js_name = FittsSession)]
pub struct JsFittsSession {
    session: fitts::Session,
}

/// `by` as given to `addTrial`, `count` or `summary`: 'dwell', 'pinch' or
/// 'mouse'; `undefined` is None.
fn selected_by(by: &JsValue) -> JsResult<Option<SelectedBy>> {
    if by.is_undefined() {
        return Ok(None);
    }
    let name = string("by", by, "'dwell', 'pinch' or 'mouse'")?;
    SelectedBy::parse(&name).map(Some).map_err(core_err)
}

#[wasm_bindgen(js_class = FittsSession)]
impl JsFittsSession {
    /// A session on targets of diameter `width` px.
    ///
    /// # Errors
    ///
    /// Throws when `width` is not a positive number.
    #[wasm_bindgen(constructor)]
    pub fn new(width: &JsValue) -> JsResult<JsFittsSession> {
        let w = number("width", width, "a positive number of px")?;
        let session = fitts::Session::new(w).map_err(core_err)?;
        Ok(JsFittsSession { session })
    }

    /// Adds a selection: the movement from `(fromX, fromY)` towards the
    /// target centred at `(toX, toY)` ended at `(selectX, selectY)` after
    /// `timeMs`, made `by` 'dwell', 'pinch' or 'mouse' (not given: 'mouse',
    /// anything but the finger pointer). Returns whether it hit the target.
    ///
    /// # Errors
    ///
    /// Throws when a coordinate is not finite, the time not positive or
    /// `by` not one of the three (the trial is not added).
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
        by: &JsValue,
    ) -> JsResult<bool> {
        let by = selected_by(by)?.unwrap_or(SelectedBy::Mouse);
        let t = fitts::Trial {
            from: (from_x, from_y),
            to: (to_x, to_y),
            select: (select_x, select_y),
            time_ms,
        };
        self.session.add(t, by).map_err(|_| {
            JsError::new("addTrial needs finite coordinates (page px) and a positive time (ms)")
        })
    }

    /// Whether `(x, y)` is inside the target centred at `(toX, toY)`.
    #[wasm_bindgen(js_name = isHit)]
    pub fn is_hit(&self, to_x: f64, to_y: f64, x: f64, y: f64) -> bool {
        self.session.is_hit((to_x, to_y), x, y)
    }

    /// Number of trials so far.
    #[wasm_bindgen(getter)]
    pub fn length(&self) -> usize {
        self.session.len()
    }

    /// Number of trials made `by` 'dwell', 'pinch' or 'mouse'.
    ///
    /// # Errors
    ///
    /// Throws when `by` is not one of the three.
    pub fn count(&self, by: &JsValue) -> JsResult<usize> {
        match selected_by(by)? {
            Some(b) => Ok(self.session.count(b)),
            None => Ok(self.session.len()),
        }
    }

    /// Target diameter, px.
    #[wasm_bindgen(getter)]
    pub fn width(&self) -> f64 {
        self.session.width()
    }

    /// Forgets the trials.
    pub fn clear(&mut self) {
        self.session.clear();
    }

    /// `{trials, errors, errorRate, movementTimeMs, width, amplitude, id,
    /// sdX, effectiveWidth, effectiveAmplitude, effectiveId, throughput}` of
    /// every trial, or with `by` ('dwell', 'pinch' or 'mouse') of those made
    /// that way alone; `null` before two such trials.
    ///
    /// # Errors
    ///
    /// Throws when `by` is given and not one of the three.
    pub fn summary(&self, by: &JsValue) -> JsResult<JsValue> {
        let s = match selected_by(by)? {
            Some(b) => self.session.summary_of(b),
            None => self.session.summary(),
        };
        let Ok(s) = s else {
            return Ok(JsValue::NULL);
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
        Ok(o.into())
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

#[cfg(all(test, target_arch = "wasm32"))]
mod tests {
    use super::*;
    use wasm_bindgen_test::*;

    fn field(o: &JsValue, k: &str) -> f64 {
        js_sys::Reflect::get(o, &JsValue::from_str(k))
            .unwrap()
            .as_f64()
            .unwrap()
    }

    fn by(name: &str) -> JsValue {
        JsValue::from_str(name)
    }

    #[wasm_bindgen_test]
    fn dwell_and_pinch_are_summarized_apart() {
        let mut s = JsFittsSession::new(&20.0.into()).unwrap();
        let u = JsValue::UNDEFINED;
        // Dwell at 1.2 s, pinch at 0.6 s, the same spread (dx ±2), and one mouse trial.
        for (sx, ms, b) in [
            (98.0, 1200.0, "dwell"),
            (102.0, 1200.0, "dwell"),
            (98.0, 600.0, "pinch"),
            (102.0, 600.0, "pinch"),
        ] {
            assert!(
                s.add_trial(0.0, 0.0, 100.0, 0.0, sx, 0.0, ms, &by(b))
                    .unwrap()
            );
        }
        assert!(
            !s.add_trial(0.0, 0.0, 100.0, 0.0, 150.0, 0.0, 800.0, &u)
                .unwrap()
        );
        assert_eq!(s.length(), 5);
        assert_eq!(s.count(&by("dwell")).unwrap(), 2);
        assert_eq!(s.count(&by("pinch")).unwrap(), 2);
        assert_eq!(s.count(&by("mouse")).unwrap(), 1);
        assert_eq!(s.count(&u).unwrap(), 5);
        let (d, p) = (
            s.summary(&by("dwell")).unwrap(),
            s.summary(&by("pinch")).unwrap(),
        );
        assert_eq!(field(&d, "trials"), 2.0);
        assert_eq!(field(&d, "movementTimeMs"), 1200.0);
        assert_eq!(field(&p, "movementTimeMs"), 600.0);
        // The same spread at half the time: twice the throughput.
        assert!((field(&p, "throughput") - 2.0 * field(&d, "throughput")).abs() < 1e-9);
        assert!(s.summary(&by("mouse")).unwrap().is_null()); // one trial
        assert_eq!(field(&s.summary(&u).unwrap(), "trials"), 5.0);
        assert_eq!(field(&s.summary(&u).unwrap(), "errors"), 1.0);
    }

    #[wasm_bindgen_test]
    fn a_bad_source_throws_and_adds_nothing() {
        let mut s = JsFittsSession::new(&20.0.into()).unwrap();
        assert!(
            s.add_trial(0.0, 0.0, 100.0, 0.0, 100.0, 0.0, 500.0, &by("Pinch"))
                .is_err()
        );
        assert!(
            s.add_trial(0.0, 0.0, 100.0, 0.0, 100.0, 0.0, 500.0, &JsValue::from(1))
                .is_err()
        );
        assert!(
            s.add_trial(0.0, 0.0, 100.0, 0.0, 100.0, 0.0, 0.0, &by("pinch"))
                .is_err()
        );
        assert!(s.summary(&by("thumb")).is_err());
        assert!(s.count(&by("")).is_err());
        assert_eq!(s.length(), 0);
        assert!(JsFittsSession::new(&0.0.into()).is_err());
    }
}
