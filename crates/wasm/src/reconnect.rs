//! `Reconnect`: the core's camera [`Reconnect`] schedule.

use crate::convert::{JsResult, core_err, string};
use crate::options::{Key, Options, Takes};
use finger_mouse::reconnect::{Fault, Reconnect, ReconnectConfig};
use wasm_bindgen::prelude::*;

/// The options of `new Reconnect(config)`.
const RECONNECT_OPTIONS: Options<ReconnectConfig> = Options(&[
    Key::f64("firstDelayMs", &MS, |c| &mut c.first_delay_ms),
    Key::f64("factor", &FACTOR, |c| &mut c.factor),
    Key::f64("maxDelayMs", &MS, |c| &mut c.max_delay_ms),
    Key::u32("attempts", &ATTEMPTS, |c| &mut c.attempts),
]);

/// What the delays take.
const MS: Takes = Takes::number("a number of ms");

/// What `factor` takes.
const FACTOR: Takes = Takes::number("a number from 1 to 10");

/// What `attempts` takes.
const ATTEMPTS: Takes = Takes::whole(100, "a whole number from 0 to 100");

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
    ///
    /// # Errors
    ///
    /// Throws when a key of `config` is unknown, of the wrong type or out of
    /// range.
    #[wasm_bindgen(constructor)]
    pub fn new(config: &JsValue) -> JsResult<JsReconnect> {
        let mut c = ReconnectConfig::default();
        RECONNECT_OPTIONS.read(config, "reconnect", &mut c)?;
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
    ///
    /// # Errors
    ///
    /// Throws when `code` is not a string.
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
