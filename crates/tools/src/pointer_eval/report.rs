//! [`Report`]: the whole pointer evaluation, and [`evaluate`], which tracks
//! and measures it.

use super::{
    DEAD_ZONE_GRID, JITTER_OK, JITTER_TARGET, LAG_OK, LAG_TARGET, MAX_SEEDS, REPORT_SCENES, Side,
    TUNE_SCENES, Tally, TipSequence, Tuning, Variant, defaults, measure_all, raw, report_seeds,
    track_all, tune_one_euro, tune_seeds, variants,
};
use finger_mouse::error::Error;
use finger_mouse::pointer::{Mapping, PointerConfig};

/// A run of the tuning procedure on the tune side, and its pick on the
/// report side.
#[derive(Debug, Clone)]
pub struct TuningCheck {
    /// The procedure's trace and pick.
    pub tuning: Tuning,
    /// The pick (relative, `N = 1`, no dead zone) over the report side,
    /// pooled.
    pub report: Tally,
}

/// A dead zone on top of the defaults (relative mapping), on both sides.
#[derive(Debug, Clone)]
pub struct DeadZoneCheck {
    /// The dead zone, camera px.
    pub dead_zone: f32,
    /// Over the tune side, pooled.
    pub tune: Tally,
    /// Over the report side, pooled.
    pub report: Tally,
}

/// The whole evaluation: both sides, and the tuning run on the tune side.
#[derive(Debug, Clone)]
pub struct Report {
    /// The variants, in row order.
    pub variants: Vec<Variant>,
    /// The tune side: [`TUNE_SCENES`] over the tune seeds ([`tune_seeds`]).
    pub tune: Side,
    /// The report side: [`REPORT_SCENES`] over the report seeds
    /// ([`report_seeds`]).
    pub report: Side,
    /// The one-euro tuning procedure run on the tune side: first aimed at
    /// [`JITTER_TARGET`] and [`LAG_TARGET`] (the defaults' parameters; a
    /// test checks that it picks them), then at the goals themselves,
    /// [`JITTER_OK`] and [`LAG_OK`] (for comparison). The rows use the
    /// defaults whatever it picks.
    pub tunings: Vec<TuningCheck>,
    /// The defaults with each dead zone of [`DEAD_ZONE_GRID`] (relative).
    pub dead_zones: Vec<DeadZoneCheck>,
}

impl Report {
    /// The index of the variant `name` in `mapping`.
    pub fn variant(&self, name: &str, mapping: Mapping) -> Option<usize> {
        self.variants
            .iter()
            .position(|v| v.name == name && v.config.mapping == mapping)
    }
}

/// Evaluates every variant on already tracked sequences of both sides
/// (`tune[scene][seed]` over [`TUNE_SCENES`] and `report[scene][seed]`
/// over [`REPORT_SCENES`], as from [`track_all`]), and runs the tuning on
/// the tune side: the jitter on the first hold of each `hold` sequence
/// ([`TipSequence::leading_rest`]), the lag on every tune sequence.
///
/// # Errors
///
/// As [`measure_all`] and [`tune_one_euro`].
pub fn evaluate_sequences(
    tune: &[Vec<TipSequence>],
    tune_seeds: &[u64],
    report: &[Vec<TipSequence>],
    report_seeds: &[u64],
) -> Result<Report, Error> {
    let variants = variants();
    let rest: Vec<TipSequence> = tune
        .iter()
        .flatten()
        .filter(|s| s.scene == "hold")
        .map(TipSequence::leading_rest)
        .collect();
    let rest: Vec<&TipSequence> = rest.iter().collect();
    let moving: Vec<&TipSequence> = tune.iter().flatten().collect();
    let mut tunings = Vec::new();
    for (jitter, lag) in [(JITTER_TARGET, LAG_TARGET), (JITTER_OK, LAG_OK)] {
        let tuning = tune_one_euro(&rest, &moving, jitter, lag)?;
        let pick = PointerConfig {
            one_euro: Some(tuning.chosen),
            ..raw(Mapping::Relative)
        };
        let report = measure_all(report.iter().flatten(), &pick)?;
        tunings.push(TuningCheck { tuning, report });
    }
    let mut dead_zones = Vec::new();
    for &dead_zone in DEAD_ZONE_GRID {
        let c = PointerConfig {
            dead_zone,
            ..defaults(Mapping::Relative)
        };
        dead_zones.push(DeadZoneCheck {
            dead_zone,
            tune: measure_all(tune.iter().flatten(), &c)?,
            report: measure_all(report.iter().flatten(), &c)?,
        });
    }
    Ok(Report {
        tune: Side::measure("tune", TUNE_SCENES, tune_seeds, tune, &variants)?,
        report: Side::measure("report", REPORT_SCENES, report_seeds, report, &variants)?,
        tunings,
        dead_zones,
        variants,
    })
}

/// Tracks every scene of both sides for the first `seeds` seeds of each
/// ([`tune_seeds`], [`report_seeds`]) with [`track_all`], and evaluates
/// ([`evaluate_sequences`]).
///
/// # Errors
///
/// [`Error::InvalidParameter`] for `seeds` outside 1 to [`MAX_SEEDS`], and
/// as [`track_all`] and [`evaluate_sequences`].
pub fn evaluate(seeds: u64) -> Result<Report, Error> {
    if !(1..=MAX_SEEDS).contains(&seeds) {
        return Err(Error::InvalidParameter {
            name: "seeds",
            expected: "a number of seeds per side from 1 to 100",
            value: seeds.to_string(),
        });
    }
    let (tune, report) = (tune_seeds(seeds), report_seeds(seeds));
    evaluate_sequences(
        &track_all(TUNE_SCENES, &tune)?,
        &tune,
        &track_all(REPORT_SCENES, &report)?,
        &report,
    )
}
