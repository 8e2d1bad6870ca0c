//! [`tune_one_euro`]: the one-euro filter tuned as Casiez et al. (2012)
//! describe.

use super::{BETA_GRID, MIN_CUTOFF_GRID, TipSequence, measure_all, raw};
use finger_mouse::error::Error;
use finger_mouse::pointer::{Mapping, OneEuroConfig, PointerConfig};

/// One step of the one-euro tuning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TuningStep {
    /// The parameters tried.
    pub config: OneEuroConfig,
    /// Jitter at rest (RMS, page px per frame) on the rest sequences.
    pub jitter_rms: f64,
    /// Lag in motion, frames, on the moving sequences.
    pub lag: f64,
}

/// The one-euro tuning's targets, trace and choice.
#[derive(Debug, Clone, PartialEq)]
pub struct Tuning {
    /// The jitter at rest aimed at, RMS page px per frame.
    pub jitter_target: f64,
    /// The lag aimed at, frames.
    pub lag_target: f64,
    /// Every configuration tried, in order: first `min_cutoff` going down
    /// with `beta = 0`, then `beta` going up.
    pub steps: Vec<TuningStep>,
    /// The choice.
    pub chosen: OneEuroConfig,
}

impl Tuning {
    /// The step that tried [`Self::chosen`].
    pub fn chosen_step(&self) -> Option<&TuningStep> {
        self.steps.iter().rev().find(|s| s.config == self.chosen)
    }
}

/// Tunes the one-euro filter of a relative pointer with no averaging and no
/// dead zone as Casiez et al. (2012) describe: `beta = 0`, `d_cutoff = 1`
/// Hz, `min_cutoff` from the paper's suggested 1 Hz lowered (over
/// [`MIN_CUTOFF_GRID`]) until the jitter at rest on `rest` (the finger held
/// steady: [`evaluate_sequences`](super::evaluate_sequences) passes the
/// first hold of each `hold` sequence, [`TipSequence::leading_rest`], so no
/// settling of the filter after a move counts as jitter) is at most
/// `jitter_target`; then `beta` raised (over [`BETA_GRID`]) until the lag in
/// motion on `moving` is at most `lag_target`. When that `beta` makes the
/// pointer unsteady again, one cutoff lower and `beta` again. If no value
/// meets a criterion the last one of its grid is kept.
///
/// # Errors
///
/// As [`measure_all`] (camera sizes that the pointer rejects).
pub fn tune_one_euro(
    rest: &[&TipSequence],
    moving: &[&TipSequence],
    jitter_target: f64,
    lag_target: f64,
) -> Result<Tuning, Error> {
    let base = raw(Mapping::Relative);
    let mut steps = Vec::new();
    let mut try_config = |e: OneEuroConfig| -> Result<TuningStep, Error> {
        let c = PointerConfig {
            one_euro: Some(e),
            ..base
        };
        let step = TuningStep {
            config: e,
            jitter_rms: measure_all(rest.iter().copied(), &c)?.jitter_rms(),
            lag: measure_all(moving.iter().copied(), &c)?.lag_frames(),
        };
        steps.push(step);
        Ok(step)
    };
    let mut chosen = OneEuroConfig {
        min_cutoff: MIN_CUTOFF_GRID[0],
        beta: 0.0,
        d_cutoff: 1.0,
    };
    for &fc in MIN_CUTOFF_GRID {
        chosen = OneEuroConfig {
            min_cutoff: fc,
            beta: 0.0,
            d_cutoff: 1.0,
        };
        let step = try_config(chosen)?;
        if step.jitter_rms > jitter_target {
            continue;
        }
        if step.lag <= lag_target {
            break;
        }
        let mut steady = false;
        for &b in BETA_GRID {
            chosen.beta = b;
            let s = try_config(chosen)?;
            if s.lag <= lag_target {
                steady = s.jitter_rms <= jitter_target;
                break;
            }
        }
        if steady {
            break;
        }
    }
    Ok(Tuning {
        jitter_target,
        lag_target,
        steps,
        chosen,
    })
}
