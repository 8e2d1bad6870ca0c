//! [`tune_one_euro`]: the one-euro filter tuned as Casiez et al. (2012)
//! describe.

use super::{
    BETA_GRID, JITTER_OK, LAG_OK, MIN_CUTOFF_GRID, PAGE_HEIGHT, PAGE_WIDTH, TipSequence,
    measure_all,
};
use finger_mouse::error::Error;
use finger_mouse::pointer::{OneEuroConfig, PointerConfig};

/// One step of the one-euro tuning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TuningStep {
    /// The parameters tried.
    pub config: OneEuroConfig,
    /// Jitter at rest (RMS, page px per frame) on the hold sequences.
    pub jitter_rms: f64,
    /// Lag in motion, frames, on all sequences.
    pub lag: f64,
}

/// The one-euro tuning's trace and choice.
#[derive(Debug, Clone, PartialEq)]
pub struct Tuning {
    /// Every configuration tried, in order: first `min_cutoff` going down
    /// with `beta = 0`, then `beta` going up.
    pub steps: Vec<TuningStep>,
    /// The choice.
    pub chosen: OneEuroConfig,
}

/// Tunes the one-euro filter of the relative `one-euro` variant as Casiez et
/// al. (2012) describe: `beta = 0`, `d_cutoff = 1` Hz; lower `min_cutoff`
/// (over [`MIN_CUTOFF_GRID`]) until the jitter at rest on `rest` (the finger
/// held steady: [`evaluate_sequences`](super::evaluate_sequences) passes the hold scene's first hold,
/// [`TipSequence::leading_rest`], so no settling of the filter after a move
/// counts as jitter) is at most
/// [`JITTER_OK`]; then raise `beta` (over [`BETA_GRID`]) until the lag in
/// motion on `moving` is at most [`LAG_OK`]. If no value meets a criterion
/// the last one of its grid is kept.
///
/// # Errors
///
/// As [`measure_all`] (camera sizes that the pointer rejects).
pub fn tune_one_euro(
    rest: &[&TipSequence],
    moving: &[&TipSequence],
    camera_width: u32,
    camera_height: u32,
) -> Result<Tuning, Error> {
    let base = PointerConfig {
        average_frames: 1,
        dead_zone: 0.0,
        ..PointerConfig::new(camera_width, camera_height, PAGE_WIDTH, PAGE_HEIGHT)
    };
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
    // Lower the cutoff (β = 0) until the pointer is steady at rest, then
    // raise β until it keeps up in motion; when that β makes it unsteady
    // again, go one cutoff lower and raise β again.
    for &fc in MIN_CUTOFF_GRID {
        chosen = OneEuroConfig {
            min_cutoff: fc,
            beta: 0.0,
            d_cutoff: 1.0,
        };
        let step = try_config(chosen)?;
        if step.jitter_rms > JITTER_OK {
            continue;
        }
        if step.lag <= LAG_OK {
            break;
        }
        let mut steady = false;
        for &b in BETA_GRID {
            chosen.beta = b;
            let s = try_config(chosen)?;
            if s.lag <= LAG_OK {
                steady = s.jitter_rms <= JITTER_OK;
                break;
            }
        }
        if steady {
            break;
        }
    }
    Ok(Tuning { steps, chosen })
}
