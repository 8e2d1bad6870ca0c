//! `finger-mouse eval-gestures [--split tune|report] [--seeds K]`: the
//! gesture table per scene and pooled, as Markdown, from
//! [`finger_mouse_tools::gesture_eval`].

use crate::CliError;
use crate::flags;
use finger_mouse::pointer::GestureConfig;
use finger_mouse_scenes::Split;
use finger_mouse_tools::gesture_eval::{CaseReport, DRAG_TOLERANCE, MATCH_FRAMES, Tally, evaluate};
use lexopt::Parser;
use std::io::Write;

/// Reads the flags of `eval-gestures` and prints the table.
///
/// # Errors
///
/// A usage error, a failed evaluation, or stdout closed.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let (mut split, mut seeds) = (None, None);
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "split" => flags::parsed(parser, "split", &mut split, |s| {
                Split::from_name(s).map_err(|e| CliError::usage(format!("--split {s}: {e}")))
            })?,
            "seeds" => flags::number(parser, "seeds", &mut seeds)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    let split = split.unwrap_or(Split::Tune);
    let seeds = flags::seed_count(seeds, split.seeds().count() as u64)?;
    let cases = evaluate(split, seeds, GestureConfig::default())?;
    let out = std::io::stdout();
    let mut out = out.lock();
    write_table(&mut out, split, seeds, &cases)?;
    out.flush()?;
    Ok(())
}

/// The table: one row per case, then one per family and the whole side.
fn write_table(
    out: &mut impl Write,
    split: Split,
    seeds: u64,
    cases: &[CaseReport],
) -> std::io::Result<()> {
    writeln!(
        out,
        "## gestures, {} side ({seeds} seeds; default HandTracker, Pointer and Gestures, 1280×720 page)\n",
        split.name()
    )?;
    writeln!(
        out,
        "a pinch matches when it starts ≤ {MATCH_FRAMES} frames early or before the scripted end; \
         drift: click pinches, page px from where the cursor was when the markers began closing; \
         drags within {DRAG_TOLERANCE} page px; scroll error: |wheel − scripted| over scripted, page px\n"
    )?;
    writeln!(
        out,
        "| scene | pinches | missed | false | false/min | press lat. mean/max | release lat. mean/max | drift mean/max | drags ok | scroll err | false scrolls | false drags |"
    )?;
    writeln!(out, "|---|---|---|---|---|---|---|---|---|---|---|---|")?;
    for c in cases {
        write_row(out, &c.label, &c.tally)?;
    }
    write_families(out, split, cases)
}

/// The table's rows for each family (every size) and for the whole side:
/// the generated table of [`crate::report`] is these alone.
pub(crate) fn write_families(
    out: &mut impl Write,
    split: Split,
    cases: &[CaseReport],
) -> std::io::Result<()> {
    let mut families: Vec<&str> = cases.iter().map(|c| c.family.as_str()).collect();
    families.dedup();
    let mut all = Tally::default();
    for family in families {
        let mut t = Tally::default();
        cases
            .iter()
            .filter(|c| c.family == family)
            .for_each(|c| t.add(&c.tally));
        write_row(out, &format!("**{family}** (all sizes)"), &t)?;
        all.add(&t);
    }
    write_row(out, &format!("**{} side**", split.name()), &all)
}

/// One row of the table.
fn write_row(out: &mut impl Write, label: &str, t: &Tally) -> std::io::Result<()> {
    writeln!(
        out,
        "| {label} | {} | {} | {} | {} | {}/{} | {}/{} | {}/{} | {}/{} | {} | {} | {} |",
        t.pinches,
        t.missed(),
        t.false_presses,
        cell(t.false_per_minute(), 2),
        cell(t.press_latency_mean(), 2),
        if t.detected > 0 {
            t.press_latency.1.to_string()
        } else {
            "–".into()
        },
        cell(t.release_latency_mean(), 2),
        if t.detected > 0 {
            t.release_latency.1.to_string()
        } else {
            "–".into()
        },
        cell(t.drift_mean(), 2),
        if t.clicks > 0 {
            format!("{:.2}", t.drift.1)
        } else {
            "–".into()
        },
        t.drags_completed,
        t.drags,
        if t.scrolls > 0 {
            format!("{:.1} %", 100.0 * t.scroll_error_ratio())
        } else {
            "–".into()
        },
        t.false_scrolls,
        t.false_drags,
    )
}

/// `v` to `decimals` places, `–` for NaN or infinite (nothing to divide).
fn cell(v: f64, decimals: usize) -> String {
    if v.is_finite() {
        format!("{v:.decimals$}")
    } else {
        "–".to_string()
    }
}

/// `finger-mouse report`'s gesture table for a side's two-marker scenes: a
/// row per family (every size) and one for the side.
pub(crate) fn report_table(split: Split, k: u64) -> Result<String, CliError> {
    let (_, range) = crate::report::side_seeds(split, k);
    let cases = evaluate(split, k, GestureConfig::default())?;
    let mut out = format!(
        "The default `HandTracker`, `Pointer` and `Gestures`, {} side, seeds {range}, 1280×720 page.\n\n\
         | scene | pinches | missed | false | false/min | press lat. mean/max | release lat. mean/max | drift mean/max | drags ok | scroll err | false scrolls | false drags |\n\
         |---|---|---|---|---|---|---|---|---|---|---|---|\n",
        split.name()
    )
    .into_bytes();
    write_families(&mut out, split, &cases)?;
    crate::report::utf8(out)
}
