//! `finger-mouse eval-pointer [--seeds K]`: the pointer's tables (jitter at
//! rest, lag, path error, dwell clicks), first for the tune side, then for
//! the held-out report side (all scenes pooled, then per scene), and the
//! one-euro tuning's trace, as Markdown, from
//! [`finger_mouse_tools::pointer_eval`].

use crate::CliError;
use crate::flags;
use finger_mouse::{Mapping, OneEuroConfig, PointerConfig};
use finger_mouse_tools::pointer_eval::{
    DeadZoneCheck, HOLD_FRAMES, MAX_LAG, REST_SPEED, SETTLE_FRAMES, Side, TARGETS_HEIGHT,
    TARGETS_WIDTH, Tally, TuningCheck, Variant, evaluate,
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
    let report = evaluate(seeds)?;
    let out = std::io::stdout();
    let mut out = out.lock();
    write_preamble(&mut out)?;
    for side in [&report.tune, &report.report] {
        write_side(&mut out, &report.variants, side, true)?;
    }
    writeln!(
        out,
        "\n### one-euro tuning (tune side; relative, N = 1, no dead zone)"
    )?;
    for check in &report.tunings {
        write_tuning(&mut out, check)?;
    }
    write_dead_zones(&mut out, &report.dead_zones)?;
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

/// A one-euro filter's parameters, `minCutoff / beta / dCutoff`.
fn one_euro(e: &OneEuroConfig) -> String {
    format!(
        "minCutoff {} Hz, beta {}, dCutoff {} Hz",
        e.min_cutoff, e.beta, e.d_cutoff
    )
}

/// The paragraph before the tables: the sides, what each metric means and
/// the variants.
fn write_preamble(out: &mut impl Write) -> std::io::Result<()> {
    let d = PointerConfig::default();
    let filter = d
        .one_euro
        .as_ref()
        .map_or("no one-euro filter".into(), one_euro);
    writeln!(
        out,
        "Pointer on the default tracker's tips (30 fps, 1280×720 page). **Tune** side: \
         \"hold\" and \"strokes\", 352×240 (the one-euro tuning runs here). **Report** side, \
         held out (nothing is tuned on it): \"targets\", {TARGETS_WIDTH}×{TARGETS_HEIGHT}, five \
         2-s rests at random targets, and \"osu\", 352×240, other seeds. Jitter: cursor motion \
         per frame, page px, truth at rest (< {REST_SPEED} px/frame) for more than \
         {SETTLE_FRAMES} frames. Lag: peak of the velocity cross-correlation, 0–{MAX_LAG} \
         frames. Path error: RMS page px (relative: best offset removed). False click: the \
         mapped truth left the dwell radius in the dwell time before it. Holds: rest ≥ \
         {HOLD_FRAMES} frames, clicked exactly once. Rows: raw (N = 1, no dead zone, no \
         filter), thesis (N = 4, dead zone 1.5 camera px, no filter, as published), default \
         (`PointerConfig::new`: N = {}, dead zone {} camera px, {filter}).",
        d.average_frames, d.dead_zone
    )
}

/// One side: its pooled table, then (with `per_scene`) one per scene.
pub(crate) fn write_side(
    out: &mut impl Write,
    variants: &[Variant],
    side: &Side,
    per_scene: bool,
) -> std::io::Result<()> {
    let held_out = if side.name == "report" {
        ", held out"
    } else {
        ""
    };
    let seeds = match (side.seeds.first(), side.seeds.last()) {
        (Some(a), Some(b)) => format!("{a}–{b}"),
        _ => "none".into(),
    };
    writeln!(
        out,
        "\n### {} side{held_out}: {}, seeds {seeds}",
        side.name,
        side.scenes.join(", ")
    )?;
    write_table(out, variants, &side.pooled)?;
    if !per_scene {
        return Ok(());
    }
    for (scene, tallies) in side.scenes.iter().zip(&side.per_scene) {
        writeln!(out, "\n#### {}: {scene}", side.name)?;
        write_table(out, variants, tallies)?;
    }
    Ok(())
}

/// A pointer table: one row per variant.
pub(crate) fn write_table(
    out: &mut impl Write,
    variants: &[Variant],
    tallies: &[Tally],
) -> std::io::Result<()> {
    writeln!(
        out,
        "\n| pointer | mapping | jitter at rest RMS / max | lag (frames) | path error | \
         false clicks / min of motion (count) | holds clicked once |"
    )?;
    writeln!(out, "|---|---|---:|---:|---:|---:|---:|")?;
    for (v, t) in variants.iter().zip(tallies) {
        let mapping = if v.config.mapping == Mapping::Relative {
            "relative"
        } else {
            "absolute"
        };
        writeln!(out, "| {} | {mapping} | {} |", v.name, cells(t))?;
    }
    Ok(())
}

/// A tally's metric cells, `|`-separated.
fn cells(t: &Tally) -> String {
    format!(
        "{} / {} | {} | {} | {} ({}) | {} of {}",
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

/// One run of the one-euro tuning: its targets, its trace, its pick and
/// the pick on the report side.
pub(crate) fn write_tuning(out: &mut impl Write, check: &TuningCheck) -> std::io::Result<()> {
    let t = &check.tuning;
    let is_default = PointerConfig::default().one_euro == Some(t.chosen);
    writeln!(
        out,
        "\n#### aimed at jitter ≤ {} and lag ≤ {}: picks {}{}\n",
        t.jitter_target,
        t.lag_target,
        one_euro(&t.chosen),
        if is_default { " (the default)" } else { "" }
    )?;
    writeln!(
        out,
        "| minCutoff (Hz) | beta | jitter at rest RMS (first holds) | lag (frames) |"
    )?;
    writeln!(out, "|---:|---:|---:|---:|")?;
    for s in &t.steps {
        writeln!(
            out,
            "| {} | {} | {} | {} |",
            s.config.min_cutoff,
            s.config.beta,
            cell(s.jitter_rms, 4),
            cell(s.lag, 2)
        )?;
    }
    writeln!(
        out,
        "\nThe pick on the report side (relative, N = 1, no dead zone): jitter at rest RMS / max, \
         lag, path error, false clicks / min (count), holds clicked once: {}.",
        cells(&check.report).replace(" | ", "; ")
    )
}

/// The defaults with a dead zone on top, both sides (relative).
pub(crate) fn write_dead_zones(
    out: &mut impl Write,
    checks: &[DeadZoneCheck],
) -> std::io::Result<()> {
    writeln!(out, "\n### a dead zone on top of the defaults (relative)\n")?;
    writeln!(
        out,
        "| dead zone (camera px) | side | jitter at rest RMS / max | lag (frames) | path error | \
         false clicks / min of motion (count) | holds clicked once |"
    )?;
    writeln!(out, "|---:|---|---:|---:|---:|---:|---:|")?;
    for c in checks {
        for (side, t) in [("tune", &c.tune), ("report", &c.report)] {
            writeln!(out, "| {} | {side} | {} |", c.dead_zone, cells(t))?;
        }
    }
    Ok(())
}

/// `finger-mouse report`'s pointer table: the tune side pooled, the report
/// side pooled and per scene, the one-euro tuning's trace, the dead zones.
pub(crate) fn report_table(k: u64) -> Result<String, CliError> {
    let report = finger_mouse_tools::pointer_eval::evaluate(k)?;
    let mut out = Vec::new();
    write_side(&mut out, &report.variants, &report.tune, false)?;
    write_side(&mut out, &report.variants, &report.report, true)?;
    for check in &report.tunings {
        write_tuning(&mut out, check)?;
    }
    write_dead_zones(&mut out, &report.dead_zones)?;
    crate::report::utf8(out)
}
