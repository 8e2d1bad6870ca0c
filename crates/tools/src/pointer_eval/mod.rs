//! The pointer evaluation: how steady, how late and how accurate the cursor
//! is, and whether dwell clicks only when meant, on the real tracker's
//! output. What `finger-mouse eval-pointer` prints and what
//! `tests/pointer_eval.rs` asserts.
//!
//! # Inputs: two sides
//!
//! Each [`TipSequence`] is the default [`Tracker`](finger_mouse::Tracker)
//! (with its real noise) run over a synthetic scene (30 fps) whose truth is
//! exact. The scenes come in two sides, so that what the defaults are tuned
//! on is not what they are reported on:
//!
//! * the **tune** side ([`TUNE_SCENES`], seeds [`tune_seeds`], 1–5 by default, 352×240):
//!   * `hold`: the finger rests for 3 s at each of four spots, with 20-frame
//!     minimum-jerk moves between them ([`hold_path`]);
//!   * `strokes`: twelve minimum-jerk strokes of 30–120 px at peak speeds
//!     from 2 to 15 px per frame, with pauses of 2–10 frames
//!     ([`strokes_path`]);
//! * the held-out **report** side ([`REPORT_SCENES`], seeds
//!   [`report_seeds`], 101–105 by default), which nothing is tuned on:
//!   * `targets`: a pointing clip like issue 11's, at 640×480: five 2-s
//!     rests at random targets joined by minimum-jerk moves of random peak
//!     speed, another generator than the tune side's ([`targets_path`]);
//!   * `osu`: the named scene, the letters O, S, U (352×240).
//!
//! [`tune_one_euro`] runs on the tune side only; the defaults' goals
//! ([`JITTER_OK`], [`LAG_OK`], no false clicks, every hold clicked once)
//! are checked on the report side.
//!
//! Each sequence goes through every pointer [`Variant`] with its own camera
//! size, a 1280×720 page, time `t = frame · 1000 / fps` ms and dwell on
//! ([`DwellConfig::default`](finger_mouse::DwellConfig::default); dwell
//! never moves the cursor, so it does not change the other metrics). A
//! relative pointer starts with its cursor on the mapped true start, so
//! that it does not hit the page edge.
//!
//! # Metrics
//!
//! The truth is *at rest* in frame `i` when it moved less than
//! [`REST_SPEED`] camera px since frame `i − 1` (frame 0 is at rest).
//! "Mapped" means through the pointer's own mapping: for relative mapping
//! `pixel_gain · p` (plus an offset), for absolute mapping the linear map of
//! the region onto the page.
//!
//! * **Jitter at rest**: RMS and max of the cursor's motion `|c_i − c_{i−1}|`
//!   (page px per frame) over frames where the truth has been at rest for
//!   more than [`SETTLE_FRAMES`] frames (the first frames after a stop are
//!   the pointer catching up and the hand still turning the finger, not
//!   jitter).
//! * **Lag in motion**: the shift `k` in `0..=`[`MAX_LAG`] frames that
//!   maximises the normalised cross-correlation `Σ v_c(i + k) · v_t(i)` between
//!   the cursor's velocity and the mapped true velocity, summed over the
//!   frames `i` in which the truth moves, refined below a frame by a parabola
//!   through the peak and its two neighbours. It includes the tracker's own
//!   lag (the `raw` rows).
//! * **Path error**: the RMS distance, page px, between the cursor and the
//!   mapped truth over all frames. For relative mapping the mean difference
//!   is subtracted first (the best constant offset): a relative pointer is
//!   not meant to sit at any particular place, and it drifts by design when
//!   the dead zone swallows slow motion; that drift is counted only in so far
//!   as it varies within a clip.
//! * **False dwell clicks per minute of motion**: a click is false if the
//!   mapped truth did not stay within the dwell radius (of where it is at the
//!   click) for the dwell time before it (`W = ceil(time_ms · fps / 1000)`
//!   frames): a pointer sitting exactly on the finger could not have clicked
//!   there. The count is divided by the minutes in which the truth moves.
//!   The stricter reading, "the truth strictly at rest for the whole dwell
//!   time", is kept as [`Tally::clicks_before_rest`] but is not the metric:
//!   it calls most correct clicks at holds false, since the dwell radius
//!   lets the dwell start during the last, slow few pixels of the move in
//!   (15 of the 20 hold clicks on the tune side's `hold` scene, 19–20 of
//!   the 25 on the report side's `targets`, whatever the variant).
//! * **Holds**: stretches of truth at rest of at least [`HOLD_FRAMES`]
//!   frames. Dwell should click each exactly once.
//!
//! Sums are pooled over sequences (seeds and scenes) before the ratios are
//! taken.

mod measure;
mod report;
mod scenes;
mod side;
mod tally;
mod tip_sequence;
mod tuning;
mod variant;

pub use measure::{measure, measure_all};
pub use report::{DeadZoneCheck, Report, TuningCheck, evaluate, evaluate_sequences};
pub use scenes::{
    TARGETS_HEIGHT, TARGETS_WIDTH, hold_path, scene, strokes_path, targets_config, targets_path,
};
pub use side::Side;
pub use tally::Tally;
pub use tip_sequence::{TipSequence, track_all, track_scene};
pub use tuning::{Tuning, TuningStep, tune_one_euro};
pub use variant::{Variant, defaults, raw, variants};

/// The scenes the pointer defaults are tuned on, in table order: `hold`
/// and `strokes`, 352×240 (the tune side).
pub const TUNE_SCENES: &[&str] = &["hold", "strokes"];

/// The held-out scenes the pointer is reported on, in table order:
/// `targets`, 640×480, and `osu`, 352×240 (the report side).
pub const REPORT_SCENES: &[&str] = &["targets", "osu"];

/// Every scene of the pointer evaluation: [`TUNE_SCENES`], then
/// [`REPORT_SCENES`].
pub const POINTER_SCENES: &[&str] = &["hold", "strokes", "targets", "osu"];

/// The report side's seeds are this plus 1, 2, … (so 101, 102, …); the
/// tune side's are 1, 2, ….
pub const REPORT_SEED_BASE: u64 = 100;

/// Most seeds per side (100), so that the sides' seeds never meet.
pub const MAX_SEEDS: u64 = REPORT_SEED_BASE;

/// The first `k` seeds of the tune side: 1 to `k`.
pub fn tune_seeds(k: u64) -> Vec<u64> {
    (1..=k).collect()
}

/// The first `k` seeds of the report side: 101 to `100 + k`.
pub fn report_seeds(k: u64) -> Vec<u64> {
    (1..=k).map(|i| REPORT_SEED_BASE + i).collect()
}

/// Page width of the evaluation, CSS px.
pub const PAGE_WIDTH: f32 = 1280.0;
/// Page height of the evaluation, CSS px.
pub const PAGE_HEIGHT: f32 = 720.0;

/// Truth motion below this, camera px per frame, is rest (0.05).
pub const REST_SPEED: f32 = 0.05;

/// Frames after a stop left out of the jitter at rest (15, half a second at
/// 30 fps): the thesis rule needs `N − 1 = 3` frames to finish a move, the
/// default one-euro filter at its 1 Hz rest cut-off closes about 94 % of any
/// remaining gap in 15 frames, and the synthetic hand keeps turning the
/// finger (hence the tape's look) for about as long after the tip stops.
/// Whatever still moves after that counts as jitter, creep included.
pub const SETTLE_FRAMES: usize = 15;

/// Largest lag searched, frames (10).
pub const MAX_LAG: usize = 10;

/// Least rest, frames, that counts as a hold (60, 2 s at 30 fps: twice the
/// default dwell time).
pub const HOLD_FRAMES: usize = 60;

/// The goal for the jitter at rest (issue 11), on the report side: RMS at
/// most 0.5 page px per frame (sub-pixel shimmer).
pub const JITTER_OK: f64 = 0.5;

/// The goal for the lag in motion (issue 11), on the report side: at most
/// 1 frame.
pub const LAG_OK: f64 = 1.0;

/// The jitter at rest [`tune_one_euro`] aims at on the tune side: half of
/// [`JITTER_OK`], so that the held-out side has room.
pub const JITTER_TARGET: f64 = JITTER_OK / 2.0;

/// The lag [`tune_one_euro`] aims at on the tune side: half of [`LAG_OK`].
/// Aimed at the goal itself, the procedure stops at a filter that meets it
/// on the tune side with nothing to spare (the evaluation prints that run
/// too, [`Report::tunings`]).
pub const LAG_TARGET: f64 = LAG_OK / 2.0;

/// `min_cutoff` values tried by [`tune_one_euro`], Hz, from the paper's
/// suggested start, 1 Hz, down.
pub const MIN_CUTOFF_GRID: &[f64] = &[1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2, 0.15, 0.1];

/// `beta` values tried by [`tune_one_euro`] after `beta = 0`, from low to
/// high.
pub const BETA_GRID: &[f64] = &[
    0.001, 0.002, 0.003, 0.005, 0.007, 0.01, 0.015, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3,
    0.5, 0.7, 1.0,
];

/// Dead zones tried on top of the defaults, camera px per frame
/// ([`Report::dead_zones`]).
pub const DEAD_ZONE_GRID: &[f32] = &[0.0, 0.1, 0.2, 0.5, 1.0];
