//! Fitts' law practice: the ISO 9241-411 multidirectional tapping task and
//! its statistics by the effective-width method (Soukoreff & MacKenzie 2004).
//!
//! Targets of diameter `W` sit evenly on a circle of diameter `D`; they are
//! selected in an order that always goes (nearly) across the circle
//! ([`sequence`]). Each selection is a [`Trial`]: where the movement started
//! (the previous selection point), the target's centre, where the selection
//! landed, and how long it took. [`summarize`] turns a sequence of trials
//! into movement time, errors and throughput. A [`Session`] holds the trials
//! of one run with how each selection was made ([`SelectedBy`]: a dwell, a
//! pinch, or the mouse), and summarizes them all or one way of selecting
//! alone, so that pinch clicking and dwell clicking are compared on the same
//! targets:
//!
//! * `dx`: the selection's distance from the target centre along the task
//!   axis (from start to target), positive past the target;
//! * `SDx`: the sample standard deviation of `dx`; `We = 4.133 · SDx`;
//! * `De`: the mean effective amplitude, the start-to-selection distance
//!   projected on the task axis;
//! * `IDe = log2(De / We + 1)` bits, `TP = IDe / MT` bits/s with `MT` the mean
//!   movement time in seconds.
//!
//! ```
//! use finger_mouse::fitts::{Trial, summarize};
//! let t = |sx: f64, ms| Trial { from: (0.0, 0.0), to: (100.0, 0.0), select: (sx, 0.0), time_ms: ms };
//! let s = summarize(&[t(98.0, 500.0), t(102.0, 500.0)], 20.0).unwrap();
//! assert_eq!(s.errors, 0);
//! assert!((s.effective_width - 4.133 * 8f64.sqrt()).abs() < 1e-9);
//! ```

use crate::error::Error;

/// `We = 4.133 · SDx`: the width holding 96 % of a normal distribution of hits.
pub const EFFECTIVE_WIDTH_FACTOR: f64 = 4.133;

/// One selection of the task.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Trial {
    /// Where the movement started: the previous selection point (or the
    /// previous target's centre for the first trial).
    pub from: (f64, f64),
    /// The target's centre.
    pub to: (f64, f64),
    /// Where the selection landed.
    pub select: (f64, f64),
    /// Movement time, ms.
    pub time_ms: f64,
}

impl Trial {
    /// `{from: (x, y), to: (x, y), select: (x, y), timeMs: t}`, for messages.
    fn text(&self) -> String {
        let n = crate::error::f64_text;
        let p = |(x, y): (f64, f64)| format!("({}, {})", n(x), n(y));
        format!(
            "{{from: {}, to: {}, select: {}, timeMs: {}}}",
            p(self.from),
            p(self.to),
            p(self.select),
            n(self.time_ms)
        )
    }

    /// Checks that every coordinate is finite and the time positive.
    fn check(&self) -> Result<(), Error> {
        let t = self;
        let finite = [t.from.0, t.from.1, t.to.0, t.to.1, t.select.0, t.select.1]
            .iter()
            .all(|v| v.is_finite());
        if !finite {
            return Err(Error::InvalidParameter {
                name: "trial",
                expected: "finite coordinates",
                value: t.text(),
            });
        }
        if !(t.time_ms.is_finite() && t.time_ms > 0.0) {
            return Err(Error::InvalidParameter {
                name: "timeMs",
                expected: "a positive number of ms",
                value: crate::error::f64_text(t.time_ms),
            });
        }
        Ok(())
    }

    /// Whether the selection fell inside a target of diameter `width`.
    pub fn hit(&self, width: f64) -> bool {
        let (dx, dy) = (self.select.0 - self.to.0, self.select.1 - self.to.1);
        libm::hypot(dx, dy) <= width / 2.0
    }

    /// Distance from start to target centre.
    pub fn amplitude(&self) -> f64 {
        libm::hypot(self.to.0 - self.from.0, self.to.1 - self.from.1)
    }

    /// The start-to-selection vector projected on the task axis: the
    /// effective amplitude of this trial (`amplitude() + dx()`).
    pub fn effective_amplitude(&self) -> f64 {
        let a = self.amplitude();
        if a == 0.0 {
            return 0.0;
        }
        let (ux, uy) = ((self.to.0 - self.from.0) / a, (self.to.1 - self.from.1) / a);
        (self.select.0 - self.from.0) * ux + (self.select.1 - self.from.1) * uy
    }

    /// Overshoot along the task axis: positive past the target centre.
    pub fn dx(&self) -> f64 {
        self.effective_amplitude() - self.amplitude()
    }
}

/// The statistics of a sequence of trials.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Number of trials.
    pub trials: usize,
    /// Selections outside the target.
    pub errors: usize,
    /// `errors / trials`, 0 to 1.
    pub error_rate: f64,
    /// Mean movement time, ms.
    pub movement_time_ms: f64,
    /// Target diameter `W` (as given).
    pub width: f64,
    /// Mean nominal amplitude `D` (start to target centre).
    pub amplitude: f64,
    /// Nominal index of difficulty `log2(D / W + 1)`, bits.
    pub id: f64,
    /// Sample standard deviation of the selections along the task axis.
    pub sd_x: f64,
    /// `We = 4.133 · SDx`.
    pub effective_width: f64,
    /// `De`: mean effective amplitude.
    pub effective_amplitude: f64,
    /// `IDe = log2(De / We + 1)`, bits.
    pub effective_id: f64,
    /// `TP = IDe / MT`, bits/s (MT in seconds).
    pub throughput: f64,
}

/// Statistics of `trials` on targets of diameter `width`. Needs at least two
/// trials (a standard deviation needs two), a positive finite width, and
/// finite coordinates and times; all times must be positive. When every
/// selection lands at the same offset (`SDx = 0`) `We` would be 0: the
/// effective values are then taken from the nominal `W` instead.
///
/// # Errors
///
/// [`Error::InvalidParameter`] naming what is out of range: fewer than two
/// trials, a width that is not positive and finite, or a trial with a
/// coordinate that is not finite or a time that is not positive.
pub fn summarize(trials: &[Trial], width: f64) -> Result<Summary, Error> {
    check_width(width)?;
    if trials.len() < 2 {
        return Err(Error::InvalidParameter {
            name: "trials",
            expected: "at least 2 trials",
            value: trials.len().to_string(),
        });
    }
    for t in trials {
        t.check()?;
    }
    let n = trials.len() as f64;
    let errors = trials.iter().filter(|t| !t.hit(width)).count();
    let mt = trials.iter().map(|t| t.time_ms).sum::<f64>() / n;
    let amplitude = trials.iter().map(Trial::amplitude).sum::<f64>() / n;
    let de = trials.iter().map(Trial::effective_amplitude).sum::<f64>() / n;
    let mean_dx = trials.iter().map(Trial::dx).sum::<f64>() / n;
    let var = trials
        .iter()
        .map(|t| {
            let d = t.dx() - mean_dx;
            d * d
        })
        .sum::<f64>()
        / (n - 1.0);
    let sd_x = var.sqrt();
    let we = if sd_x > 0.0 {
        EFFECTIVE_WIDTH_FACTOR * sd_x
    } else {
        width
    };
    let ide = libm::log2(de.max(0.0) / we + 1.0);
    Ok(Summary {
        trials: trials.len(),
        errors,
        error_rate: errors as f64 / n,
        movement_time_ms: mt,
        width,
        amplitude,
        id: libm::log2(amplitude / width + 1.0),
        sd_x,
        effective_width: we,
        effective_amplitude: de,
        effective_id: ide,
        throughput: ide / (mt / 1000.0),
    })
}

/// Checks a target diameter: positive and finite.
fn check_width(width: f64) -> Result<(), Error> {
    if width.is_finite() && width > 0.0 {
        return Ok(());
    }
    Err(Error::InvalidParameter {
        name: "width",
        expected: "a positive number of px",
        value: crate::error::f64_text(width),
    })
}

/// How a selection of the task was made.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum SelectedBy {
    /// The finger pointer's dwell: holding still on the target.
    Dwell,
    /// The finger pointer's pinch: the thumb's marker closed on the index's.
    Pinch,
    /// Anything but the finger pointer: the mouse, a touch, a key.
    Mouse,
}

impl SelectedBy {
    /// Every way of selecting, in the order results list them.
    pub const ALL: [SelectedBy; 3] = [SelectedBy::Dwell, SelectedBy::Pinch, SelectedBy::Mouse];

    /// Its name: `"dwell"`, `"pinch"` or `"mouse"`.
    pub fn name(self) -> &'static str {
        match self {
            SelectedBy::Dwell => "dwell",
            SelectedBy::Pinch => "pinch",
            SelectedBy::Mouse => "mouse",
        }
    }

    /// The way of selecting called `name` (as [`name`](Self::name) gives it).
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for any other name.
    pub fn parse(name: &str) -> Result<SelectedBy, Error> {
        SelectedBy::ALL
            .into_iter()
            .find(|b| b.name() == name)
            .ok_or_else(|| Error::InvalidParameter {
                name: "by",
                expected: "'dwell', 'pinch' or 'mouse'",
                value: format!("'{name}'"),
            })
    }
}

/// The trials of one run of the task on targets of one diameter, each with
/// how its selection was made. Its [`summary`](Self::summary) is the whole
/// run's; [`summary_of`](Self::summary_of) is one way of selecting's alone,
/// so that a run clicked partly by dwell and partly by pinch gives each its
/// own throughput. (Every trial carries its own start, target and time, so
/// any subset of a run is a valid sequence of trials.)
///
/// # Examples
///
/// ```
/// use finger_mouse::fitts::{SelectedBy, Session, Trial};
/// let mut s = Session::new(20.0).unwrap();
/// let t = |sx: f64, ms| Trial { from: (0.0, 0.0), to: (100.0, 0.0), select: (sx, 0.0), time_ms: ms };
/// s.add(t(98.0, 1200.0), SelectedBy::Dwell).unwrap();
/// s.add(t(102.0, 1200.0), SelectedBy::Dwell).unwrap();
/// s.add(t(96.0, 600.0), SelectedBy::Pinch).unwrap();
/// s.add(t(104.0, 600.0), SelectedBy::Pinch).unwrap();
/// let dwell = s.summary_of(SelectedBy::Dwell).unwrap();
/// let pinch = s.summary_of(SelectedBy::Pinch).unwrap();
/// assert_eq!((dwell.trials, pinch.trials), (2, 2));
/// assert!(pinch.throughput > dwell.throughput);
/// assert!(s.summary_of(SelectedBy::Mouse).is_err()); // no mouse trials
/// ```
#[derive(Debug, Clone, PartialEq)]
pub struct Session {
    width: f64,
    trials: Vec<(Trial, SelectedBy)>,
}

impl Session {
    /// An empty session on targets of diameter `width` px.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] when `width` is not positive and finite.
    pub fn new(width: f64) -> Result<Session, Error> {
        check_width(width)?;
        Ok(Session {
            width,
            trials: Vec::new(),
        })
    }

    /// Target diameter, px.
    pub fn width(&self) -> f64 {
        self.width
    }

    /// Adds a trial selected `by`; returns whether it hit the target.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] when a coordinate is not finite or the
    /// time not positive (the trial is not added).
    pub fn add(&mut self, trial: Trial, by: SelectedBy) -> Result<bool, Error> {
        trial.check()?;
        self.trials.push((trial, by));
        Ok(trial.hit(self.width))
    }

    /// Whether `(x, y)` is inside a target centred at `to`.
    pub fn is_hit(&self, to: (f64, f64), x: f64, y: f64) -> bool {
        Trial {
            from: to,
            to,
            select: (x, y),
            time_ms: 1.0,
        }
        .hit(self.width)
    }

    /// Number of trials.
    pub fn len(&self) -> usize {
        self.trials.len()
    }

    /// Whether there is no trial.
    pub fn is_empty(&self) -> bool {
        self.trials.is_empty()
    }

    /// Number of trials selected `by`.
    pub fn count(&self, by: SelectedBy) -> usize {
        self.trials.iter().filter(|(_, b)| *b == by).count()
    }

    /// Forgets the trials.
    pub fn clear(&mut self) {
        self.trials.clear();
    }

    /// The statistics of every trial, however selected.
    ///
    /// # Errors
    ///
    /// As [`summarize`]: fewer than two trials.
    pub fn summary(&self) -> Result<Summary, Error> {
        let all: Vec<Trial> = self.trials.iter().map(|(t, _)| *t).collect();
        summarize(&all, self.width)
    }

    /// The statistics of the trials selected `by` alone.
    ///
    /// # Errors
    ///
    /// As [`summarize`]: fewer than two such trials.
    pub fn summary_of(&self, by: SelectedBy) -> Result<Summary, Error> {
        let some: Vec<Trial> = self
            .trials
            .iter()
            .filter(|(_, b)| *b == by)
            .map(|(t, _)| *t)
            .collect();
        summarize(&some, self.width)
    }
}

/// The ISO 9241-411 selection order of `n` targets numbered round the
/// circle: each step goes (nearly) across. For odd `n` it visits every
/// target once and returns to the first (`n + 1` entries); for even `n` it
/// alternates `i` and `i + n/2`, stepping `i` by one (`n + 1` entries too).
///
/// ```
/// assert_eq!(finger_mouse::fitts::sequence(5), vec![0, 3, 1, 4, 2, 0]);
/// ```
pub fn sequence(n: usize) -> Vec<usize> {
    if n == 0 {
        return Vec::new();
    }
    let mut out = Vec::with_capacity(n + 1);
    if n % 2 == 1 {
        let step = n.div_ceil(2);
        let mut i = 0;
        for _ in 0..=n {
            out.push(i);
            i = (i + step) % n;
        }
    } else {
        let half = n / 2;
        for k in 0..=n {
            let i = k / 2;
            out.push(if k % 2 == 0 { i % n } else { (i + half) % n });
        }
    }
    out
}

/// Centres of `n` targets evenly on a circle of diameter `diameter` round
/// `(cx, cy)`, target 0 at the top, numbered clockwise (page coordinates,
/// y down).
pub fn layout(n: usize, cx: f64, cy: f64, diameter: f64) -> Vec<(f64, f64)> {
    let r = diameter / 2.0;
    (0..n)
        .map(|i| {
            let a = std::f64::consts::TAU * i as f64 / n as f64;
            (cx + r * libm::sin(a), cy - r * libm::cos(a))
        })
        .collect()
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    fn trial(from: (f64, f64), to: (f64, f64), select: (f64, f64), ms: f64) -> Trial {
        Trial {
            from,
            to,
            select,
            time_ms: ms,
        }
    }

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    #[test]
    fn hand_computed_horizontal_sequence() {
        // Four trials along the x axis, D = 200, W = 40.
        // Selections at 195, 210, 190, 205 → dx = −5, 10, −10, 5 (mean 0),
        // SDx = sqrt((25 + 100 + 100 + 25) / 3) = sqrt(83.333…) = 9.1287…
        let ts = [
            trial((0.0, 0.0), (200.0, 0.0), (195.0, 0.0), 800.0),
            trial((0.0, 0.0), (200.0, 0.0), (210.0, 0.0), 600.0),
            trial((0.0, 0.0), (200.0, 0.0), (190.0, 0.0), 700.0),
            trial((0.0, 0.0), (200.0, 0.0), (205.0, 0.0), 900.0),
        ];
        let s = summarize(&ts, 40.0).unwrap();
        assert_eq!(s.trials, 4);
        assert_eq!(s.errors, 0);
        assert!(close(s.movement_time_ms, 750.0));
        assert!(close(s.amplitude, 200.0));
        assert!(close(s.id, (6.0f64).log2()));
        let sd = (250.0f64 / 3.0).sqrt();
        assert!(close(s.sd_x, sd));
        assert!(close(s.effective_width, 4.133 * sd));
        assert!(close(s.effective_amplitude, 200.0));
        // IDe = log2(200 / 37.729… + 1) = 2.6556…; TP = IDe / 0.75 s.
        let ide = (200.0 / (4.133 * sd) + 1.0).log2();
        assert!(close(s.effective_id, ide));
        assert!((s.effective_id - 2.6556).abs() < 1e-3);
        assert!(close(s.throughput, ide / 0.75));
        assert!((s.throughput - 3.5408).abs() < 1e-3);
    }

    #[test]
    fn errors_and_projection_on_the_task_axis() {
        // Diagonal axis from (0,0) to (30,40) (D = 50), W = 10.
        // Selection (33,44): 5 px past the centre along the axis → miss? |(3,4)| = 5 ≤ 5 → hit.
        // Selection (24,48): offset (−6, 8) is perpendicular (dot with (0.6,0.8) = −3.6+6.4 = 2.8)
        // → dx = 2.8, distance 10 > 5 → miss.
        let ts = [
            trial((0.0, 0.0), (30.0, 40.0), (33.0, 44.0), 400.0),
            trial((0.0, 0.0), (30.0, 40.0), (24.0, 48.0), 600.0),
        ];
        let s = summarize(&ts, 10.0).unwrap();
        assert_eq!(s.errors, 1);
        assert!(close(s.error_rate, 0.5));
        assert!(close(ts[0].dx(), 5.0));
        assert!(close(ts[1].dx(), 2.8));
        // De = 50 + mean(5, 2.8) = 53.9; SDx = |5 − 2.8| / sqrt(2).
        assert!(close(s.effective_amplitude, 53.9));
        assert!(close(s.sd_x, 2.2 / 2f64.sqrt()));
    }

    #[test]
    fn identical_offsets_fall_back_to_the_nominal_width() {
        let ts = [
            trial((0.0, 0.0), (100.0, 0.0), (100.0, 0.0), 500.0),
            trial((100.0, 0.0), (0.0, 0.0), (0.0, 0.0), 500.0),
        ];
        let s = summarize(&ts, 20.0).unwrap();
        assert_eq!(s.sd_x, 0.0);
        assert!(close(s.effective_width, 20.0));
        assert!(close(s.effective_id, (6.0f64).log2()));
        assert!(close(s.throughput, (6.0f64).log2() / 0.5));
    }

    #[test]
    fn bad_input_is_an_error() {
        let t = trial((0.0, 0.0), (1.0, 0.0), (1.0, 0.0), 100.0);
        assert!(summarize(&[t], 10.0).is_err());
        assert!(summarize(&[t, t], 0.0).is_err());
        assert!(summarize(&[t, t], f64::NAN).is_err());
        let mut bad = t;
        bad.time_ms = 0.0;
        assert!(summarize(&[t, bad], 10.0).is_err());
        bad = t;
        bad.select.0 = f64::INFINITY;
        assert!(summarize(&[t, bad], 10.0).is_err());
    }

    #[test]
    fn sequences_go_across_and_visit_every_target() {
        assert_eq!(sequence(0), Vec::<usize>::new());
        assert_eq!(sequence(9), vec![0, 5, 1, 6, 2, 7, 3, 8, 4, 0]);
        assert_eq!(sequence(4), vec![0, 2, 1, 3, 2]);
        for n in [9usize, 11, 13] {
            let s = sequence(n);
            assert_eq!(s.len(), n + 1);
            let mut seen = s[..n].to_vec();
            seen.sort_unstable();
            assert_eq!(seen, (0..n).collect::<Vec<_>>());
        }
    }

    #[test]
    fn layout_starts_at_the_top_and_goes_clockwise() {
        let p = layout(4, 100.0, 100.0, 80.0);
        assert!(close(p[0].0, 100.0) && close(p[0].1, 60.0));
        assert!(close(p[1].0, 140.0) && close(p[1].1, 100.0));
        assert!(close(p[2].0, 100.0) && close(p[2].1, 140.0));
    }

    #[test]
    fn a_session_keeps_dwell_and_pinch_apart() {
        // Two dwell trials at 1.2 s and two pinch trials at 0.6 s, the same
        // spread (dx ±2 and ±4): each way's summary is summarize() of its own
        // trials, and the whole run's is of all four.
        let t = |sx: f64, ms| trial((0.0, 0.0), (100.0, 0.0), (sx, 0.0), ms);
        let dwell = [t(98.0, 1200.0), t(102.0, 1200.0)];
        let pinch = [t(96.0, 600.0), t(104.0, 600.0), t(150.0, 600.0)];
        let mut s = Session::new(20.0).unwrap();
        for (d, p) in dwell.iter().zip(&pinch) {
            assert!(s.add(*d, SelectedBy::Dwell).unwrap());
            assert!(s.add(*p, SelectedBy::Pinch).unwrap());
        }
        assert!(!s.add(pinch[2], SelectedBy::Pinch).unwrap()); // 50 px off: a miss
        assert_eq!(
            (
                s.len(),
                s.count(SelectedBy::Dwell),
                s.count(SelectedBy::Pinch),
                s.count(SelectedBy::Mouse)
            ),
            (5, 2, 3, 0)
        );
        assert_eq!(
            s.summary_of(SelectedBy::Dwell).unwrap(),
            summarize(&dwell, 20.0).unwrap()
        );
        let p = s.summary_of(SelectedBy::Pinch).unwrap();
        assert_eq!(p, summarize(&pinch, 20.0).unwrap());
        assert_eq!((p.trials, p.errors), (3, 1));
        let all = s.summary().unwrap();
        assert_eq!(all.trials, 5);
        assert!(close(
            all.movement_time_ms,
            (2.0 * 1200.0 + 3.0 * 600.0) / 5.0
        ));
        // Dwell: SDx = 2·√2, We = 4.133·2√2, De = 100, MT = 1.2 s.
        let d = s.summary_of(SelectedBy::Dwell).unwrap();
        let ide = (100.0 / (4.133 * 8f64.sqrt()) + 1.0).log2();
        assert!(close(d.throughput, ide / 1.2));
        assert!(s.summary_of(SelectedBy::Mouse).is_err());
        s.clear();
        assert!(s.is_empty() && s.summary().is_err());
    }

    #[test]
    fn a_session_refuses_bad_trials_and_widths() {
        assert!(Session::new(0.0).is_err());
        assert!(Session::new(f64::INFINITY).is_err());
        let mut s = Session::new(10.0).unwrap();
        let mut bad = trial((0.0, 0.0), (1.0, 0.0), (1.0, 0.0), 100.0);
        bad.time_ms = -1.0;
        assert!(s.add(bad, SelectedBy::Pinch).is_err());
        bad.time_ms = 100.0;
        bad.to.1 = f64::NAN;
        assert!(s.add(bad, SelectedBy::Dwell).is_err());
        assert!(s.is_empty());
        assert!(s.is_hit((0.0, 0.0), 3.0, 4.0) && !s.is_hit((0.0, 0.0), 3.0, 4.1));
    }

    #[test]
    fn selected_by_names_round_trip() {
        for b in SelectedBy::ALL {
            assert_eq!(SelectedBy::parse(b.name()).unwrap(), b);
        }
        let e = SelectedBy::parse("Pinch").unwrap_err().to_string();
        assert!(e.contains("'dwell', 'pinch' or 'mouse'"), "{e}");
    }
}
