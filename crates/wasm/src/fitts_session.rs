//! `FittsSession`: the Fitts' law statistics of the page's practice targets
//! (the core's [`fitts`]).

use crate::convert::{JsResult, not_allowed, number, set};
use finger_mouse::fitts;
use js_sys::Object;
use wasm_bindgen::prelude::*;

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
    ///
    /// # Errors
    ///
    /// Throws when `width` is not a positive number.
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
    ///
    /// # Errors
    ///
    /// Throws when a coordinate is not finite or the time not positive.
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
