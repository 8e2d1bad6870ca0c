//! The pointer evaluation: how steady, how late and how accurate the cursor
//! is, and whether dwell clicks only when meant, on the real tracker's
//! output. What `finger-mouse eval-pointer` prints and what
//! `tests/pointer_eval.rs` asserts.
//!
//! # Inputs
//!
//! Each [`TipSequence`] is the default [`Tracker`](finger_mouse::Tracker) (with its real noise) run
//! over a synthetic scene (352×240, 30 fps) whose truth is exact. Three
//! scenes ([`POINTER_SCENES`]):
//!
//! * `hold`: the finger rests for 3 s at each of four spots, with 20-frame
//!   minimum-jerk moves between them ([`hold_path`]);
//! * `strokes`: twelve minimum-jerk strokes of 30–120 px at peak speeds from
//!   2 to 15 px per frame, with pauses of 2–10 frames ([`strokes_path`]);
//! * `osu`: the named scene, the letters O, S, U.
//!
//! Each sequence goes through every pointer [`Variant`] with a 1280×720 page,
//! time `t = frame · 1000 / fps` ms and dwell on ([`DwellConfig::default`](finger_mouse::DwellConfig::default);
//! dwell never moves the cursor, so it does not change the other metrics).
//! A relative pointer starts with its cursor on the mapped true start, so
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
//!   (on the `hold` scene, 11–15 of the 20 hold clicks of seeds 1..=5,
//!   depending on the variant).
//! * **Holds**: stretches of truth at rest of at least [`HOLD_FRAMES`]
//!   frames. Dwell should click each exactly once.
//!
//! Sums are pooled over sequences (seeds and scenes) before the ratios are
//! taken.

mod measure;
mod scenes;
mod tally;
mod tip_sequence;
mod tuning;
mod variant;

pub use measure::{measure, measure_all};
pub use scenes::{hold_path, scene, strokes_path};
pub use tally::Tally;
pub use tip_sequence::{TipSequence, track_all, track_scene};
pub use tuning::{Tuning, TuningStep, tune_one_euro};
pub use variant::{Variant, variants};

use finger_mouse::error::Error;
use finger_mouse::pointer::OneEuroConfig;

/// The scenes of the pointer evaluation, in table order.
pub const POINTER_SCENES: &[&str] = &["hold", "strokes", "osu"];

/// Page width of the evaluation, CSS px.
pub const PAGE_WIDTH: f32 = 1280.0;
/// Page height of the evaluation, CSS px.
pub const PAGE_HEIGHT: f32 = 720.0;

/// Truth motion below this, camera px per frame, is rest (0.05).
pub const REST_SPEED: f32 = 0.05;

/// Frames after a stop left out of the jitter at rest (15, half a second at
/// 30 fps): the thesis rule needs `N − 1 = 3` frames to finish a move, the
/// tuned one-euro filter at its 0.6 Hz rest cut-off closes about 83 % of any
/// remaining gap in 15 frames, and the synthetic hand keeps turning the
/// finger (hence the tape's look) for about as long after the tip stops.
/// Whatever still moves after that counts as jitter, creep included.
pub const SETTLE_FRAMES: usize = 15;

/// Largest lag searched, frames (10).
pub const MAX_LAG: usize = 10;

/// Least rest, frames, that counts as a hold (60, 2 s at 30 fps: twice the
/// default dwell time).
pub const HOLD_FRAMES: usize = 60;

/// Jitter at rest taken as acceptable by the one-euro tuning: RMS 0.5 page px
/// per frame (sub-pixel shimmer).
pub const JITTER_OK: f64 = 0.5;

/// Lag taken as acceptable by the one-euro tuning: 1 frame.
pub const LAG_OK: f64 = 1.0;

/// The one-euro parameters of the evaluation's `one-euro` and `both` rows
/// (camera px, Hz), from the procedure of Casiez et al. (2012) as
/// [`tune_one_euro`] runs it: `beta = 0`, lower `min_cutoff` over
/// [`MIN_CUTOFF_GRID`] until the jitter at rest is at most [`JITTER_OK`],
/// then raise `beta` over [`BETA_GRID`] until the lag in motion is at most
/// [`LAG_OK`] (and when that β makes it unsteady again, one cutoff lower
/// and β again); `d_cutoff` stays at the paper's 1 Hz.
///
/// On seeds 1..=5 the procedure picks exactly these values (a test checks
/// it; with the tracker's noise as it is now: it picked 0.6 Hz when the
/// tracker jittered more).
pub const TUNED_ONE_EURO: OneEuroConfig = OneEuroConfig {
    min_cutoff: 0.8,
    beta: 0.02,
    d_cutoff: 1.0,
};

/// `min_cutoff` values tried by [`tune_one_euro`], Hz, from high to low.
pub const MIN_CUTOFF_GRID: &[f64] = &[
    4.0, 3.0, 2.0, 1.5, 1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2, 0.15, 0.1,
];

/// `beta` values tried by [`tune_one_euro`] after `beta = 0`, from low to
/// high.
pub const BETA_GRID: &[f64] = &[
    0.001, 0.002, 0.003, 0.005, 0.007, 0.01, 0.015, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3,
    0.5, 0.7, 1.0,
];

/// The whole evaluation: per scene and pooled, a [`Tally`] per variant.
#[derive(Debug, Clone)]
pub struct Report {
    /// The variants, in row order.
    pub variants: Vec<Variant>,
    /// Per scene of [`POINTER_SCENES`] (same order), one tally per variant.
    pub scenes: Vec<Vec<Tally>>,
    /// All scenes pooled, one tally per variant.
    pub pooled: Vec<Tally>,
    /// The one-euro tuning procedure run on these sequences (the rows use
    /// [`TUNED_ONE_EURO`] whatever it picks).
    pub tuning: Tuning,
    /// Seeds used.
    pub seeds: Vec<u64>,
}

/// Evaluates every variant on already tracked sequences
/// (`sequences[scene][seed]`, as from [`track_all`]).
///
/// # Errors
///
/// As [`measure_all`] and [`tune_one_euro`].
pub fn evaluate_sequences(sequences: &[Vec<TipSequence>], seeds: &[u64]) -> Result<Report, Error> {
    let (w, h) = sequences
        .iter()
        .flatten()
        .next()
        .map_or((352, 240), |s| (s.width, s.height));
    let variants = variants(w, h);
    let mut scenes = Vec::new();
    let mut pooled = vec![Tally::default(); variants.len()];
    for seqs in sequences {
        let mut row = Vec::new();
        for (v, pool) in variants.iter().zip(&mut pooled) {
            let t = measure_all(seqs, &v.config)?;
            pool.merge(&t);
            row.push(t);
        }
        scenes.push(row);
    }
    let rest: Vec<TipSequence> = sequences
        .iter()
        .flatten()
        .filter(|s| s.scene == "hold")
        .map(TipSequence::leading_rest)
        .collect();
    let rest: Vec<&TipSequence> = rest.iter().collect();
    let all: Vec<&TipSequence> = sequences.iter().flatten().collect();
    let tuning = tune_one_euro(&rest, &all, w, h)?;
    Ok(Report {
        variants,
        scenes,
        pooled,
        tuning,
        seeds: seeds.to_vec(),
    })
}

/// Tracks every scene for every seed ([`track_all`]) and evaluates
/// ([`evaluate_sequences`]).
///
/// # Errors
///
/// As [`track_all`] and [`evaluate_sequences`].
pub fn evaluate(seeds: &[u64]) -> Result<Report, Error> {
    evaluate_sequences(&track_all(seeds)?, seeds)
}
