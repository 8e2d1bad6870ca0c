//! `finger-mouse eval [--scene NAME | --all] [--seeds K] [--redetect]`: the
//! trackers' error table (px) per scene, as Markdown, from
//! [`finger_mouse_tools::eval`].

use crate::CliError;
use crate::flags;
use finger_mouse::scenes::SCENE_NAMES;
use finger_mouse::tracking::tracker::METHOD_NAMES;
use finger_mouse::{Method, TrackerConfig};
use finger_mouse_tools::eval::{Summary, evaluate};
use lexopt::Parser;
use std::io::Write;

/// The flags of `eval`.
struct Options {
    /// The scenes: `--scene NAME`, or every scene (`--all`, the default).
    scenes: Vec<String>,
    /// `--seeds` (default 10): seeds `1..=seeds`.
    seeds: u64,
    /// `--redetect`: the project's additions (re-acquisition, smear
    /// centring, refinement) on for every particle filter; off, they run as
    /// published ([`TrackerConfig::published`]).
    redetect: bool,
}

/// Reads the flags of `eval` and prints a table per scene.
///
/// # Errors
///
/// A usage error, an unknown scene, or stdout closed.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let options = parse(parser)?;
    let rows = rows(options.redetect);
    let configs: Vec<TrackerConfig> = rows.iter().map(|r| r.1).collect();
    let seed_list: Vec<u64> = (1..=options.seeds).collect();
    let out = std::io::stdout();
    let mut out = out.lock();
    writeln!(
        out,
        "Error in px against exact truth, pooled over {} seeds; re-acquisition {} for the \
         method rows. methods: {}",
        options.seeds,
        if options.redetect { "on" } else { "off" },
        METHOD_NAMES.join(", ")
    )?;
    for scene in &options.scenes {
        let summaries = evaluate(scene, &configs, &seed_list)?;
        writeln!(out, "\n### {scene}\n")?;
        writeln!(
            out,
            "| tracker | mean | median | p90 | % > 10 px | recovery (frames, mean / worst / never) | µs/frame |"
        )?;
        writeln!(out, "|---|---:|---:|---:|---:|---|---:|")?;
        for ((name, _), s) in rows.iter().zip(&summaries) {
            writeln!(out, "{}", row(name, s))?;
        }
        out.flush()?;
    }
    Ok(())
}

/// Reads the flags of `eval`.
fn parse(parser: &mut Parser) -> Result<Options, CliError> {
    let (mut scene, mut all, mut seeds, mut redetect) = (None, false, None, false);
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "scene" => flags::value(parser, "scene", &mut scene)?,
            "all" => flags::switch("all", &mut all)?,
            "seeds" => flags::number(parser, "seeds", &mut seeds)?,
            "redetect" => flags::switch("redetect", &mut redetect)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    let seeds = flags::seed_count(seeds, 10)?;
    let scenes = match (scene, all) {
        (Some(_), true) => {
            return Err(CliError::usage("give --scene NAME or --all, not both"));
        }
        (Some(s), false) => vec![s],
        (None, _) => SCENE_NAMES.iter().map(|s| s.to_string()).collect(),
    };
    Ok(Options {
        scenes,
        seeds,
        redetect,
    })
}

/// The table's rows: every particle filter at 50 and 200 particles
/// (re-acquisition as `redetect`), mean shift, and the default tracker.
fn rows(redetect: bool) -> Vec<(String, TrackerConfig)> {
    let mut rows: Vec<(String, TrackerConfig)> = Vec::new();
    for m in [Method::Adaptive, Method::Velocity, Method::General] {
        for n in [50, 200] {
            let config = if redetect {
                TrackerConfig::with_method(m, n)
            } else {
                TrackerConfig::published(m, n)
            };
            rows.push((format!("{}-{n}", m.name()), config));
        }
    }
    rows.push((
        "mean-shift".into(),
        TrackerConfig::published(Method::MeanShift, 1),
    ));
    rows.push((
        "default (adaptive-50 + re-acquisition)".into(),
        TrackerConfig::default(),
    ));
    rows
}

/// One row of the table.
fn row(name: &str, s: &Summary) -> String {
    let recovery = if s.events == 0 {
        "–".to_string()
    } else if s.recovery_frames.is_nan() {
        format!("never ({} events)", s.events)
    } else {
        format!(
            "{:.1} / {:.0} / {} of {}",
            s.recovery_frames, s.recovery_worst, s.never_recovered, s.events
        )
    };
    format!(
        "| {name} | {:.2} | {:.2} | {:.2} | {:.1} | {recovery} | {:.1} |",
        s.mean, s.median, s.p90, s.off_percent, s.us_per_frame
    )
}
