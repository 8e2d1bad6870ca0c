//! When to try the camera again after its video track ended.
//!
//! A camera that is unplugged, or taken by another program, ends its video
//! track. The page's controller (`js/controller.js`) then asks the browser
//! for the camera again, with the same constraints, on the schedule this
//! module decides: a first try after [`ReconnectConfig::first_delay_ms`],
//! each next delay [`ReconnectConfig::factor`] times the last, capped at
//! [`ReconnectConfig::max_delay_ms`], at most [`ReconnectConfig::attempts`]
//! tries in all. A failure that waiting cannot mend ([`Fault::is_transient`]
//! is false: the permission was withdrawn, or the browser offers no camera)
//! ends the schedule at once.
//!
//! The defaults (0.5 s, 1 s, 2 s, 4 s: four tries within 7.5 s) cover a USB
//! camera plugged back in, which enumerates again within a second or two,
//! and another program that lets go of the camera soon; a camera gone for
//! longer gets the page's **Retry** button rather than a retry loop that
//! never ends.
//!
//! ```
//! use finger_mouse::reconnect::{Fault, Reconnect, ReconnectConfig};
//!
//! let mut r = Reconnect::new(ReconnectConfig::default()).unwrap();
//! assert_eq!(r.start(), Some(500.0)); // the track ended: try in 0.5 s
//! assert_eq!(r.failed(Fault::NoCamera), Some(1000.0)); // not back yet: 1 s
//! assert_eq!(r.failed(Fault::CameraBusy), Some(2000.0));
//! assert_eq!(r.failed(Fault::NoCamera), Some(4000.0));
//! assert_eq!(r.failed(Fault::NoCamera), None); // four tries: give up
//! ```

use crate::error::{Error, f64_text};

/// The longest delay allowed between two tries, ms (10 minutes).
pub const MAX_DELAY_MS: f64 = 600_000.0;
/// The most tries allowed.
pub const MAX_ATTEMPTS: u32 = 100;

/// The schedule's parameters.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ReconnectConfig {
    /// Delay before the first try, ms (0 to [`MAX_DELAY_MS`]; default 500).
    pub first_delay_ms: f64,
    /// Each delay is this many times the one before (1 to 10; default 2).
    pub factor: f64,
    /// No delay is longer than this, ms (`first_delay_ms` to
    /// [`MAX_DELAY_MS`]; default 4000).
    pub max_delay_ms: f64,
    /// Tries in all (0 to [`MAX_ATTEMPTS`]; 0: no reconnection; default 4).
    pub attempts: u32,
}

impl Default for ReconnectConfig {
    fn default() -> Self {
        ReconnectConfig {
            first_delay_ms: 500.0,
            factor: 2.0,
            max_delay_ms: 4000.0,
            attempts: 4,
        }
    }
}

impl ReconnectConfig {
    /// `Ok` when every parameter is in its range.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first parameter out of its range.
    pub fn validate(&self) -> Result<(), Error> {
        let bad = |name: &'static str, expected: &'static str, value: String| {
            Err(Error::InvalidParameter {
                name,
                expected,
                value,
            })
        };
        let f = self.first_delay_ms;
        if !(f.is_finite() && (0.0..=MAX_DELAY_MS).contains(&f)) {
            return bad(
                "firstDelayMs",
                "a number of ms from 0 to 600000",
                f64_text(f),
            );
        }
        let k = self.factor;
        if !(k.is_finite() && (1.0..=10.0).contains(&k)) {
            return bad("factor", "a number from 1 to 10", f64_text(k));
        }
        let m = self.max_delay_ms;
        if !(m.is_finite() && m >= f && m <= MAX_DELAY_MS) {
            return bad(
                "maxDelayMs",
                "a number of ms from firstDelayMs to 600000",
                f64_text(m),
            );
        }
        if self.attempts > MAX_ATTEMPTS {
            return bad(
                "attempts",
                "a whole number from 0 to 100",
                self.attempts.to_string(),
            );
        }
        Ok(())
    }

    /// The delay before try `n` (1-based), ms; `None` past the last try.
    pub fn delay_ms(&self, n: u32) -> Option<f64> {
        if n == 0 || n > self.attempts {
            return None;
        }
        let mut d = self.first_delay_ms;
        for _ in 1..n {
            d = (d * self.factor).min(self.max_delay_ms);
        }
        Some(d.min(self.max_delay_ms))
    }
}

/// How a try to open the camera failed (the controller's error codes).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Fault {
    /// The browser was not allowed to use the camera (`permission-denied`).
    PermissionDenied,
    /// No camera was found (`no-camera`): unplugged and not back yet.
    NoCamera,
    /// The camera could not be read (`camera-busy`): another program has it.
    CameraBusy,
    /// The browser offers no camera here (`unsupported`).
    Unsupported,
    /// Anything else.
    Other,
}

impl Fault {
    /// The fault of a controller error code; an unknown code is
    /// [`Fault::Other`].
    pub fn from_code(code: &str) -> Fault {
        match code {
            "permission-denied" => Fault::PermissionDenied,
            "no-camera" => Fault::NoCamera,
            "camera-busy" => Fault::CameraBusy,
            "unsupported" => Fault::Unsupported,
            _ => Fault::Other,
        }
    }

    /// Whether waiting may mend it: a camera plugged back in or let go of
    /// by another program. A withdrawn permission needs the person, and a
    /// browser without cameras stays without.
    pub fn is_transient(self) -> bool {
        !matches!(self, Fault::PermissionDenied | Fault::Unsupported)
    }
}

/// Where a reconnection stands: the tries made and the next delay.
#[derive(Clone, Debug, PartialEq)]
pub struct Reconnect {
    config: ReconnectConfig,
    attempt: u32,
}

impl Reconnect {
    /// A schedule with `config` (checked), idle.
    ///
    /// # Errors
    ///
    /// As [`ReconnectConfig::validate`].
    pub fn new(config: ReconnectConfig) -> Result<Reconnect, Error> {
        config.validate()?;
        Ok(Reconnect { config, attempt: 0 })
    }

    /// The parameters.
    pub fn config(&self) -> &ReconnectConfig {
        &self.config
    }

    /// The track ended: starts afresh and returns the delay before try 1, or
    /// `None` when reconnection is off (`attempts` 0).
    pub fn start(&mut self) -> Option<f64> {
        self.attempt = 0;
        self.next()
    }

    /// The try under way failed with `fault`: the delay before the next, or
    /// `None` to give up (the last try failed, the fault is not transient,
    /// or no reconnection was under way).
    pub fn failed(&mut self, fault: Fault) -> Option<f64> {
        if self.attempt == 0 || !fault.is_transient() {
            self.attempt = 0;
            return None;
        }
        self.next()
    }

    /// The try under way opened the camera: back to idle.
    pub fn succeeded(&mut self) {
        self.attempt = 0;
    }

    /// The number of the try scheduled or under way (1-based), 0 when idle.
    pub fn attempt(&self) -> u32 {
        self.attempt
    }

    /// The tries in all ([`ReconnectConfig::attempts`]).
    pub fn attempts(&self) -> u32 {
        self.config.attempts
    }

    /// Every delay of the schedule, in order, ms.
    pub fn schedule(&self) -> Vec<f64> {
        (1..=self.config.attempts)
            .filter_map(|n| self.config.delay_ms(n))
            .collect()
    }

    fn next(&mut self) -> Option<f64> {
        let d = self.config.delay_ms(self.attempt + 1);
        self.attempt = if d.is_some() { self.attempt + 1 } else { 0 };
        d
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    fn config(f: impl FnOnce(&mut ReconnectConfig)) -> ReconnectConfig {
        let mut c = ReconnectConfig::default();
        f(&mut c);
        c
    }

    #[test]
    fn default_schedule_doubles_from_half_a_second_four_times() {
        let r = Reconnect::new(ReconnectConfig::default()).unwrap();
        assert_eq!(r.schedule(), vec![500.0, 1000.0, 2000.0, 4000.0]);
        assert_eq!(r.schedule().iter().sum::<f64>(), 7500.0);
        assert_eq!(r.attempt(), 0);
        assert_eq!(r.attempts(), 4);
    }

    #[test]
    fn delays_are_capped() {
        let r = Reconnect::new(config(|c| {
            c.attempts = 7;
            c.max_delay_ms = 3000.0;
        }))
        .unwrap();
        assert_eq!(
            r.schedule(),
            vec![500.0, 1000.0, 2000.0, 3000.0, 3000.0, 3000.0, 3000.0]
        );
        // A factor of 1: the same delay every time.
        let r = Reconnect::new(config(|c| c.factor = 1.0)).unwrap();
        assert_eq!(r.schedule(), vec![500.0; 4]);
    }

    #[test]
    fn counts_the_tries_and_gives_up_after_the_last() {
        let mut r = Reconnect::new(ReconnectConfig::default()).unwrap();
        assert_eq!(r.start(), Some(500.0));
        assert_eq!(r.attempt(), 1);
        assert_eq!(r.failed(Fault::NoCamera), Some(1000.0));
        assert_eq!(r.attempt(), 2);
        assert_eq!(r.failed(Fault::Other), Some(2000.0));
        assert_eq!(r.failed(Fault::CameraBusy), Some(4000.0));
        assert_eq!(r.attempt(), 4);
        assert_eq!(r.failed(Fault::NoCamera), None);
        assert_eq!(r.attempt(), 0, "idle after giving up");
        // Idle: a failure reported now schedules nothing.
        assert_eq!(r.failed(Fault::NoCamera), None);
    }

    #[test]
    fn success_resets_and_the_next_end_starts_afresh() {
        let mut r = Reconnect::new(ReconnectConfig::default()).unwrap();
        r.start();
        r.failed(Fault::NoCamera);
        r.failed(Fault::NoCamera);
        r.succeeded();
        assert_eq!(r.attempt(), 0);
        assert_eq!(
            r.start(),
            Some(500.0),
            "a later end gets the whole schedule"
        );
        // start() while a reconnection is under way starts it again too.
        r.failed(Fault::NoCamera);
        assert_eq!(r.start(), Some(500.0));
        assert_eq!(r.attempt(), 1);
    }

    #[test]
    fn permanent_faults_give_up_at_once() {
        for fault in [Fault::PermissionDenied, Fault::Unsupported] {
            let mut r = Reconnect::new(ReconnectConfig::default()).unwrap();
            r.start();
            assert_eq!(r.failed(fault), None, "{fault:?}");
            assert_eq!(r.attempt(), 0);
        }
        assert!(Fault::NoCamera.is_transient());
        assert!(Fault::CameraBusy.is_transient());
        assert!(Fault::Other.is_transient());
    }

    #[test]
    fn codes_map_onto_faults() {
        assert_eq!(
            Fault::from_code("permission-denied"),
            Fault::PermissionDenied
        );
        assert_eq!(Fault::from_code("no-camera"), Fault::NoCamera);
        assert_eq!(Fault::from_code("camera-busy"), Fault::CameraBusy);
        assert_eq!(Fault::from_code("unsupported"), Fault::Unsupported);
        assert_eq!(Fault::from_code("track-ended"), Fault::Other);
        assert_eq!(Fault::from_code(""), Fault::Other);
    }

    #[test]
    fn zero_attempts_means_no_reconnection() {
        let mut r = Reconnect::new(config(|c| c.attempts = 0)).unwrap();
        assert!(r.schedule().is_empty());
        assert_eq!(r.start(), None);
        assert_eq!(r.attempt(), 0);
    }

    #[test]
    fn out_of_range_parameters_are_refused_with_their_names() {
        let cases: [(ReconnectConfig, &str); 7] = [
            (config(|c| c.first_delay_ms = -1.0), "firstDelayMs"),
            (config(|c| c.first_delay_ms = f64::NAN), "firstDelayMs"),
            (config(|c| c.factor = 0.5), "factor"),
            (config(|c| c.factor = f64::INFINITY), "factor"),
            (config(|c| c.max_delay_ms = 100.0), "maxDelayMs"),
            (config(|c| c.max_delay_ms = 1e9), "maxDelayMs"),
            (config(|c| c.attempts = 101), "attempts"),
        ];
        for (c, name) in cases {
            let e = Reconnect::new(c).unwrap_err();
            assert!(
                matches!(e, Error::InvalidParameter { name: n, .. } if n == name),
                "{name}: {e}"
            );
            assert!(e.to_string().contains(name), "{e}");
        }
        // The edges are allowed.
        let edge = config(|c| {
            c.first_delay_ms = 0.0;
            c.max_delay_ms = 0.0;
            c.attempts = 100;
            c.factor = 10.0;
        });
        assert_eq!(Reconnect::new(edge).unwrap().schedule(), vec![0.0; 100]);
    }

    #[test]
    fn huge_factors_and_counts_stay_finite() {
        let r = Reconnect::new(config(|c| {
            c.factor = 10.0;
            c.attempts = MAX_ATTEMPTS;
            c.max_delay_ms = MAX_DELAY_MS;
        }))
        .unwrap();
        let s = r.schedule();
        assert_eq!(s.len(), 100);
        assert!(s.iter().all(|d| d.is_finite() && *d <= MAX_DELAY_MS));
        assert_eq!(s[99], MAX_DELAY_MS);
    }
}
