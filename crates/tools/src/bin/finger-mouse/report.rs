//! `finger-mouse report [--only NAME,…] [--seeds K] [--file PATH]`: re-runs
//! the evaluations whose tables `docs/results.md` shows and writes each
//! between its markers ([`finger_mouse_tools::report`]), with the
//! fingerprint of the sources it was made from; the prose is left alone.
//!
//! The tables hold no clock's figure (µs per frame, seconds), so that the
//! same code writes the same text on any machine: a table regenerated from
//! unchanged code is the same byte for byte.

use crate::CliError;
use crate::eval::{hand_cells_untimed, rows, untimed_row};
use crate::flags;
use finger_mouse::{HandConfig, TrackerConfig};
use finger_mouse_scenes::{SCENE_NAMES, Split, SplitCase};
use finger_mouse_tools::eval::facing::{evaluate_facing, starts_cell};
use finger_mouse_tools::eval::hand::{ThumbStart, evaluate_hand};
use finger_mouse_tools::eval::{Summary, evaluate, evaluate_with};
use finger_mouse_tools::report::{SECTIONS, Section, fingerprint, replace_block, repository_root};
use lexopt::Parser;
use std::fmt::Write as _;
use std::path::PathBuf;
use std::time::Instant;

/// Reads the flags of `report`, runs the chosen evaluations and writes
/// their tables into the file.
///
/// # Errors
///
/// A usage error (an unknown table, a bad seed count), a failed
/// evaluation, or the file missing, without a chosen block, or unwritable.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let (mut only, mut seeds, mut file) = (None, None, None);
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "only" => flags::value(parser, "only", &mut only)?,
            "seeds" => flags::number(parser, "seeds", &mut seeds)?,
            "file" => flags::value(parser, "file", &mut file)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    let chosen: Vec<&Section> = match &only {
        None => SECTIONS.iter().collect(),
        Some(list) => list
            .split(',')
            .map(|name| {
                SECTIONS.iter().find(|s| s.name == name).ok_or_else(|| {
                    let names: Vec<&str> = SECTIONS.iter().map(|s| s.name).collect();
                    CliError::usage(format!(
                        "--only {name}: no such table; the tables are {}",
                        names.join(", ")
                    ))
                })
            })
            .collect::<Result<_, _>>()?,
    };
    if let Some(k) = seeds {
        flags::seed_count(Some(k), k)?;
    }
    let root = repository_root();
    let path = file.map_or_else(|| root.join("docs/results.md"), PathBuf::from);
    let mut doc = std::fs::read_to_string(&path).map_err(|e| run_error(&path, &e.to_string()))?;
    // Every chosen block must be there before hours are spent on it.
    for s in &chosen {
        replace_block(&doc, s.name, "", "").map_err(|e| run_error(&path, &e))?;
    }
    // Stamped with the code as it is when the run begins.
    let stamps = chosen
        .iter()
        .map(|s| fingerprint(&root, s))
        .collect::<Result<Vec<_>, _>>()?;
    for (s, sources) in chosen.into_iter().zip(stamps) {
        let k = seeds.unwrap_or(s.seeds);
        let start = Instant::now();
        eprint!("report: {} ({k} seeds)…", s.name);
        let body = generate(s.name, k)?;
        eprintln!(" {:.0} s", start.elapsed().as_secs_f64());
        doc = replace_block(&doc, s.name, &body, &sources).map_err(|e| run_error(&path, &e))?;
        // Written after each table, so that a long run stopped half-way
        // keeps what it finished.
        std::fs::write(&path, &doc)?;
    }
    Ok(())
}

/// A failure about the file at `path`.
fn run_error(path: &std::path::Path, message: &str) -> CliError {
    std::io::Error::other(format!("{}: {message}", path.display())).into()
}

/// The table `name` over `seeds` seeds, as Markdown ending in a newline.
fn generate(name: &str, seeds: u64) -> Result<String, CliError> {
    match name {
        "named" => named(seeds),
        "desk-tune" => desk(Split::Tune, seeds),
        "desk-report" => desk(Split::Report, seeds),
        "desk-seen" => desk(Split::Seen, seeds),
        "facing-report" => facing(Split::Report, seeds),
        "pointer" => crate::eval_pointer::report_table(seeds),
        "hand-tune" => hand(Split::Tune, seeds),
        "hand-seen" => hand(Split::Seen, seeds),
        "gestures-tune" => crate::eval_gestures::report_table(Split::Tune, seeds),
        "gestures-seen" => crate::eval_gestures::report_table(Split::Seen, seeds),
        _ => Err(CliError::usage(format!("no table '{name}'"))),
    }
}

/// A side's first `k` seeds (all of them when `k` is more), and their range
/// as the tables say it.
pub(crate) fn side_seeds(split: Split, k: u64) -> (Vec<u64>, String) {
    let seeds: Vec<u64> = split.seeds().take(k as usize).collect();
    let range = format!("{}–{}", seeds[0], seeds[seeds.len() - 1]);
    (seeds, range)
}

/// What `f` writes into a string (which cannot fail, though `fmt::Write`
/// says it could).
fn text(f: impl FnOnce(&mut String) -> std::fmt::Result) -> String {
    let mut s = String::new();
    let _ = f(&mut s);
    s
}

/// The named scenes: a table per scene, every tracker, pooled over seeds
/// `1..=k`.
fn named(k: u64) -> Result<String, CliError> {
    let rows = rows(false);
    let configs: Vec<TrackerConfig> = rows.iter().map(|r| r.1).collect();
    let seeds: Vec<u64> = (1..=k).collect();
    let mut out = text(|o| {
        writeln!(
            o,
            "Seeds 1–{k}; error in px; the method rows are the thesis's filters as published."
        )
    });
    for scene in SCENE_NAMES {
        let summaries = evaluate(scene, &configs, &seeds)?;
        out += &text(|o| {
            writeln!(o, "\n**{scene}**\n")?;
            writeln!(
                o,
                "| tracker | mean | median | p90 | % > 10 px | recovery (frames, mean / worst / never) |"
            )?;
            writeln!(o, "|---|---:|---:|---:|---:|---|")?;
            for ((name, _), s) in rows.iter().zip(&summaries) {
                writeln!(o, "{}", untimed_row(name, s))?;
            }
            Ok(())
        });
    }
    Ok(out)
}

/// The cases of `cases` grouped by scene, each scene's sizes in order.
fn by_scene(cases: &[SplitCase]) -> (Vec<&'static str>, Vec<String>) {
    let (mut scenes, mut sizes) = (Vec::new(), Vec::new());
    for c in cases {
        if !scenes.contains(&c.scene) {
            scenes.push(c.scene);
        }
        let size = format!("{}×{}", c.width, c.height);
        if !sizes.contains(&size) {
            sizes.push(size);
        }
    }
    (scenes, sizes)
}

/// The default tracker on a side's desk scenes: a row per scene, a column
/// per size, mean error px / % of frames more than 10 px off.
fn desk(split: Split, k: u64) -> Result<String, CliError> {
    let (seeds, range) = side_seeds(split, k);
    let cases = split.cases();
    let (scenes, sizes) = by_scene(&cases);
    let mut cells = vec![vec!["–".to_string(); sizes.len()]; scenes.len()];
    let mut sum = 0.0f32;
    for case in &cases {
        let s: Summary =
            evaluate_with(|seed| case.scene(seed), &[TrackerConfig::default()], &seeds)?[0];
        sum += s.mean;
        let row = scenes.iter().position(|&n| n == case.scene).unwrap_or(0);
        let size = format!("{}×{}", case.width, case.height);
        let col = sizes.iter().position(|z| *z == size).unwrap_or(0);
        cells[row][col] = s.mean_and_off();
    }
    Ok(text(|o| {
        writeln!(
            o,
            "Default tracker, {} side, seeds {range}: mean error px / % of frames more than 10 px off.\n",
            split.name()
        )?;
        writeln!(o, "| scene | {} |", sizes.join(" | "))?;
        writeln!(o, "|---|{}", "---:|".repeat(sizes.len()))?;
        for (scene, row) in scenes.iter().zip(&cells) {
            writeln!(o, "| {scene} | {} |", row.join(" | "))?;
        }
        writeln!(
            o,
            "\nMean of the {} rows: {:.2} px.",
            cases.len(),
            sum / cases.len() as f32
        )
    }))
}

/// The default tracker on a side's facing scenes, from the truth box and
/// from the marker finder (as the page's `init=auto`).
fn facing(split: Split, k: u64) -> Result<String, CliError> {
    let (seeds, range) = side_seeds(split, k);
    let cases = split.facing_cases();
    let mut rows = String::new();
    let mut sums = [0.0f32; 5];
    for case in &cases {
        let s = evaluate_facing(|seed| case.scene(seed), TrackerConfig::default(), &seeds)?;
        let (b, f) = (&s.from_box.summary, &s.from_finder.summary);
        for (sum, v) in sums.iter_mut().zip([
            b.mean,
            b.off_percent,
            b.lost_visible_percent,
            f.mean,
            f.off_percent,
        ]) {
            *sum += v;
        }
        let _ = writeln!(
            rows,
            "| {} | {}×{} | {} | {:.1} | {} | {} |",
            case.scene,
            case.width,
            case.height,
            b.mean_and_off(),
            b.lost_visible_percent,
            f.mean_and_off(),
            starts_cell(&s.starts)
        );
    }
    let n = cases.len() as f32;
    Ok(text(|o| {
        writeln!(
            o,
            "Default tracker, facing scenes, {} side, seeds {range}: mean error px / % of frames \
             more than 10 px off; % lost: visible frames reported lost (from the box).\n",
            split.name()
        )?;
        writeln!(
            o,
            "| scene | size | from the box | % lost | from the finder | the finder in frame 0 |"
        )?;
        writeln!(o, "|---|---|---:|---:|---:|---|")?;
        o.push_str(&rows);
        writeln!(
            o,
            "| **mean of the rows** | | {:.2} / {:.1} | {:.1} | {:.2} / {:.1} | |",
            sums[0] / n,
            sums[1] / n,
            sums[2] / n,
            sums[3] / n,
            sums[4] / n
        )
    }))
}

/// Two markers on a side's two-marker desk scenes, the thumb found by its
/// colour.
fn hand(split: Split, k: u64) -> Result<String, CliError> {
    let (seeds, range) = side_seeds(split, k);
    let cases = split.hand_cases();
    let mut rows = String::new();
    let mut total = (0.0f32, 0.0f32, 0usize);
    for case in &cases {
        let s = evaluate_hand(
            |seed| case.hand_scene(seed),
            HandConfig::default(),
            &seeds,
            ThumbStart::Found,
        )?;
        total.0 += s.index.mean;
        total.1 += s.thumb.mean;
        total.2 += s.swaps;
        let _ = writeln!(
            rows,
            "| {} | {}×{} | {} |",
            case.scene,
            case.width,
            case.height,
            hand_cells_untimed(&s)
        );
    }
    let n = cases.len() as f32;
    Ok(text(|o| {
        writeln!(
            o,
            "The default `HandTracker`, {} side, seeds {range}: mean error px / % of frames more \
             than 10 px off per tip; the thumb found by its colour.\n",
            split.name()
        )?;
        writeln!(
            o,
            "| scene | size | index | thumb | thumb lost % | recoveries (frames / never of all) | swaps |"
        )?;
        writeln!(o, "|---|---|---:|---:|---:|---|---:|")?;
        o.push_str(&rows);
        writeln!(
            o,
            "| mean of the rows | | {:.2} | {:.2} | | | {} (total) |",
            total.0 / n,
            total.1 / n,
            total.2
        )
    }))
}

/// The writers' bytes as text (they write only UTF-8).
pub(crate) fn utf8(bytes: Vec<u8>) -> Result<String, CliError> {
    String::from_utf8(bytes).map_err(|e| std::io::Error::other(e.to_string()).into())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_usage_names_every_table() {
        let usage = crate::usage::of("report").unwrap();
        for s in &SECTIONS {
            assert!(usage.contains(s.name), "{}", s.name);
        }
    }
}
