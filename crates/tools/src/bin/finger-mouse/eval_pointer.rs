//! `finger-mouse eval-pointer [--seeds K]`: the pointer's tables (jitter at
//! rest, lag, path error, dwell clicks; all scenes pooled, then per scene)
//! and the one-euro tuning's trace, as Markdown, from
//! [`finger_mouse_tools::pointer_eval`].

use crate::CliError;
use crate::flags;
use finger_mouse::Mapping;
use finger_mouse_tools::pointer_eval::{
    HOLD_FRAMES, MAX_LAG, POINTER_SCENES, REST_SPEED, Report, SETTLE_FRAMES, TUNED_ONE_EURO, Tally,
    Tuning, Variant, evaluate,
};
use lexopt::Parser;
use std::io::Write;

/// Reads the flags of `eval-pointer` and prints the tables.
///
/// # Errors
///
/// A usage error, a failed evaluation, or stdout closed.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let mut seeds = None;
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "seeds" => flags::number(parser, "seeds", &mut seeds)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    let seeds = flags::seed_count(seeds, 5)?;
    let report = evaluate(&(1..=seeds).collect::<Vec<_>>())?;
    let out = std::io::stdout();
    let mut out = out.lock();
    write_preamble(&mut out, seeds, &report.tuning)?;
    write_tables(&mut out, &report)?;
    write_tuning(&mut out, &report.tuning)?;
    out.flush()?;
    Ok(())
}

/// `v` to `decimals` places, `–` for NaN (no such frame).
fn cell(v: f64, decimals: usize) -> String {
    if v.is_nan() {
        "–".to_string()
    } else {
        format!("{v:.decimals$}")
    }
}

/// The paragraph before the tables: what each metric means.
fn write_preamble(out: &mut impl Write, seeds: u64, tuning: &Tuning) -> std::io::Result<()> {
    let e = tuning.chosen;
    writeln!(
        out,
        "Pointer on the default tracker's tips (352×240 camera, 30 fps, 1280×720 page), pooled \
         over {seeds} seeds. Jitter: cursor motion per frame, page px, truth at rest \
         (< {REST_SPEED} px/frame) for more than {SETTLE_FRAMES} frames. Lag: peak of the \
         velocity cross-correlation, 0–{MAX_LAG} frames. Path error: RMS page px (relative: \
         best offset removed). False click: the mapped truth left the dwell radius in the \
         dwell time before it. Holds: rest ≥ {HOLD_FRAMES} frames, clicked exactly once. \
         One-euro: minCutoff {} Hz, beta {}, dCutoff {} Hz (the tuning procedure on these \
         seeds picks {} / {} / {}).",
        TUNED_ONE_EURO.min_cutoff,
        TUNED_ONE_EURO.beta,
        TUNED_ONE_EURO.d_cutoff,
        e.min_cutoff,
        e.beta,
        e.d_cutoff
    )
}

/// The pointer table for all scenes pooled, then one per scene.
fn write_tables(out: &mut impl Write, report: &Report) -> std::io::Result<()> {
    let tables = std::iter::once(("all scenes", &report.pooled))
        .chain(POINTER_SCENES.iter().copied().zip(&report.scenes));
    for (name, tallies) in tables {
        writeln!(out, "\n### {name}\n")?;
        writeln!(
            out,
            "| pointer | mapping | jitter at rest RMS / max | lag (frames) | path error | \
             false clicks / min of motion (count) | holds clicked once |"
        )?;
        writeln!(out, "|---|---|---:|---:|---:|---:|---:|")?;
        for (v, t) in report.variants.iter().zip(tallies.iter()) {
            writeln!(out, "{}", row(v, t))?;
        }
    }
    Ok(())
}

/// One variant's row of a pointer table.
fn row(v: &Variant, t: &Tally) -> String {
    format!(
        "| {} | {} | {} / {} | {} | {} | {} ({}) | {} of {} |",
        v.name,
        if v.config.mapping == Mapping::Relative {
            "relative"
        } else {
            "absolute"
        },
        cell(t.jitter_rms(), 2),
        if t.rest_frames == 0 {
            "–".into()
        } else {
            cell(t.jitter_max(), 2)
        },
        cell(t.lag_frames(), 2),
        cell(t.path_rms(), 1),
        cell(t.false_clicks_per_minute(), 2),
        t.false_clicks,
        t.holds_clicked_once,
        t.holds
    )
}

/// The one-euro tuning's trace: every configuration tried, in order.
fn write_tuning(out: &mut impl Write, tuning: &Tuning) -> std::io::Result<()> {
    writeln!(
        out,
        "\n### one-euro tuning (relative, N = 1, no dead zone)\n"
    )?;
    writeln!(
        out,
        "| minCutoff (Hz) | beta | jitter at rest RMS (first hold) | lag (frames) |"
    )?;
    writeln!(out, "|---:|---:|---:|---:|")?;
    for s in &tuning.steps {
        writeln!(
            out,
            "| {} | {} | {} | {} |",
            s.config.min_cutoff,
            s.config.beta,
            cell(s.jitter_rms, 4),
            cell(s.lag, 2)
        )?;
    }
    Ok(())
}
