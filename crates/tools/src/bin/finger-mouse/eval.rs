//! `finger-mouse eval [--scene NAME | --all | --split tune|report|seen]
//! [--seeds K] [--redetect]`: the trackers' error table (px) per scene, as
//! Markdown, from [`finger_mouse_tools::eval`]; with `--split`, one table
//! over a side's desk scenes ([`Split`]): a row per scene and frame size, a
//! column per tracker. `--split … --facing`: the default tracker on the
//! side's facing scenes ([`finger_mouse_tools::eval::facing`]), started
//! from the marker finder (as the page's `init=auto`) and from the truth
//! box, a row per scene and start. `finger-mouse eval --hand --split
//! tune|report|seen [--facing] [--seeds K] [--thumb-box] [--keep-apart W]`:
//! the two-marker tracker ([`finger_mouse::HandTracker`]) on the side's
//! two-marker desk (or facing) scenes ([`finger_mouse_tools::eval::hand`]),
//! a row per scene and size.

use crate::CliError;
use crate::flags;
use finger_mouse::tracking::tracker::METHOD_NAMES;
use finger_mouse::{HandConfig, Method, TrackerConfig};
use finger_mouse_scenes::{SCENE_NAMES, Split};
use finger_mouse_tools::eval::facing::{StartSummary, evaluate_facing, starts_cell};
use finger_mouse_tools::eval::hand::{HandSummary, ThumbStart, evaluate_hand};
use finger_mouse_tools::eval::{Summary, evaluate, evaluate_with};
use lexopt::Parser;
use std::io::Write;
use std::time::Instant;

/// The flags of `eval`.
struct Options {
    /// What to evaluate: named scenes, or a side of the held-out split.
    what: What,
    /// `--seeds`: seeds `1..=seeds` (default 10), or a split's first
    /// `seeds` seeds (default all).
    seeds: u64,
    /// `--redetect`: the project's additions (re-acquisition, smear
    /// centring, refinement) on for every particle filter; off, they run as
    /// published ([`TrackerConfig::published`]).
    redetect: bool,
    /// `--hand`: the two-marker tracker on the split's two-marker scenes,
    /// with `--thumb-box` (start the thumb from its box) and
    /// `--keep-apart W` ([`HandConfig::keep_apart`]).
    hand: Option<(ThumbStart, HandConfig)>,
    /// `--facing`: the split's facing scenes rather than its desk scenes.
    facing: bool,
}

/// The scenes of an evaluation.
enum What {
    /// `--scene NAME`, or every named scene (`--all`, the default).
    Scenes(Vec<String>),
    /// `--split tune|report`.
    Split(Split),
}

/// Reads the flags of `eval` and prints a table per scene.
///
/// # Errors
///
/// A usage error, an unknown scene, or stdout closed.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let options = parse(parser)?;
    let rows = rows(options.redetect);
    let out = std::io::stdout();
    let mut out = out.lock();
    if let (What::Split(split), Some(hand)) = (&options.what, options.hand) {
        return run_hand_split(&mut out, *split, options.seeds, hand, options.facing);
    }
    if let (What::Split(split), true) = (&options.what, options.facing) {
        return run_facing_split(&mut out, *split, options.seeds);
    }
    let scenes = match options.what {
        What::Split(split) => return run_split(&mut out, split, &options, &rows),
        What::Scenes(scenes) => scenes,
    };
    let configs: Vec<TrackerConfig> = rows.iter().map(|r| r.1).collect();
    let seed_list: Vec<u64> = (1..=options.seeds).collect();
    writeln!(
        out,
        "Error in px against exact truth, pooled over {} seeds; re-acquisition {} for the \
         method rows. methods: {}",
        options.seeds,
        if options.redetect { "on" } else { "off" },
        METHOD_NAMES.join(", ")
    )?;
    for scene in &scenes {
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
    let mut split = None;
    let (mut hand, mut thumb_box, mut keep_apart) = (false, false, None);
    let mut facing = false;
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "hand" => flags::switch("hand", &mut hand)?,
            "facing" => flags::switch("facing", &mut facing)?,
            "thumb-box" => flags::switch("thumb-box", &mut thumb_box)?,
            "keep-apart" => flags::number(parser, "keep-apart", &mut keep_apart)?,
            "scene" => flags::value(parser, "scene", &mut scene)?,
            "all" => flags::switch("all", &mut all)?,
            "split" => flags::parsed(parser, "split", &mut split, |name| {
                Split::from_name(name).map_err(|e| CliError::usage(format!("--split {e}")))
            })?,
            "seeds" => flags::number(parser, "seeds", &mut seeds)?,
            "redetect" => flags::switch("redetect", &mut redetect)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    let (what, seeds) = match (scene, all, split) {
        (Some(_), true, _) => {
            return Err(CliError::usage("give --scene NAME or --all, not both"));
        }
        (Some(_), _, Some(_)) | (_, true, Some(_)) => {
            return Err(CliError::usage(
                "give --split alone, without --scene or --all",
            ));
        }
        (_, _, Some(split)) => {
            let most = split.seeds().count() as u64;
            match seeds.unwrap_or(most) {
                k @ 1.. if k <= most => (What::Split(split), k),
                _ => {
                    return Err(CliError::usage(format!(
                        "--seeds must be from 1 to {most} for the {} split",
                        split.name()
                    )));
                }
            }
        }
        (Some(s), false, None) => (What::Scenes(vec![s]), flags::seed_count(seeds, 10)?),
        (None, _, None) => (
            What::Scenes(SCENE_NAMES.iter().map(|s| s.to_string()).collect()),
            flags::seed_count(seeds, 10)?,
        ),
    };
    if (thumb_box || keep_apart.is_some()) && !hand {
        return Err(CliError::usage(
            "--thumb-box and --keep-apart go with --hand",
        ));
    }
    if hand && (!matches!(what, What::Split(_)) || redetect) {
        return Err(CliError::usage(
            "--hand goes with --split, without --redetect",
        ));
    }
    if facing && (!matches!(what, What::Split(_)) || redetect) {
        return Err(CliError::usage(
            "--facing goes with --split, without --redetect",
        ));
    }
    if facing && matches!(what, What::Split(Split::Seen)) {
        return Err(CliError::usage(
            "--facing: the seen side has no facing scenes (they were never looked at)",
        ));
    }
    let start = if thumb_box {
        ThumbStart::Box
    } else {
        ThumbStart::Found
    };
    let config = HandConfig {
        keep_apart: keep_apart.unwrap_or(HandConfig::default().keep_apart),
        ..HandConfig::default()
    };
    config.validate()?;
    Ok(Options {
        what,
        seeds,
        redetect,
        hand: hand.then_some((start, config)),
        facing,
    })
}

/// Prints the two-marker table of a side: a row per scene and size, each
/// tip's mean error / % of frames more than 10 px off, the thumb's visible
/// frames reported lost, the recovery events of both tips (a tape that
/// reappears, or a jump of more than 20 px in a frame: mean frames to be
/// back within 5 px / never of all), the swaps, and the cost of a frame.
fn run_hand_split(
    out: &mut impl Write,
    split: Split,
    seeds: u64,
    (start, config): (ThumbStart, HandConfig),
    facing: bool,
) -> Result<(), CliError> {
    let seeds: Vec<u64> = split.seeds().take(seeds as usize).collect();
    let (first, last) = (seeds[0], seeds[seeds.len() - 1]);
    let how = match start {
        ThumbStart::Box => "from its box",
        ThumbStart::Found => "found by its colour (blue)",
    };
    let stage = if facing { "facing scenes, " } else { "" };
    writeln!(
        out,
        "Two markers, {stage}{} side: mean error in px / % of frames > 10 px off per tip, pooled \
         over seeds {first}–{last}; the thumb {how}; keep-apart {}.\n",
        split.name(),
        config.keep_apart
    )?;
    writeln!(
        out,
        "| scene | size | index | thumb | thumb lost % | recoveries (frames / never of all) | swaps | µs/frame |"
    )?;
    writeln!(out, "|---|---|---:|---:|---:|---|---:|---:|")?;
    let start_time = Instant::now();
    let mut total = (0.0f32, 0.0f32, 0usize);
    let cases = if facing {
        split.facing_hand_cases()
    } else {
        split.hand_cases()
    };
    for case in &cases {
        let s = evaluate_hand(|seed| case.hand_scene(seed), config, &seeds, start)?;
        total.0 += s.index.mean;
        total.1 += s.thumb.mean;
        total.2 += s.swaps;
        let size = format!("{}×{}", case.width, case.height);
        writeln!(out, "| {} | {size} | {} |", case.scene, hand_cells(&s))?;
        out.flush()?;
    }
    let n = cases.len() as f32;
    writeln!(
        out,
        "| mean of the rows | | {:.2} | {:.2} | | | {} (total) | |",
        total.0 / n,
        total.1 / n,
        total.2
    )?;
    writeln!(out, "\n({:.0} s)", start_time.elapsed().as_secs_f64())?;
    Ok(())
}

/// The cells of a two-marker row after the scene and size.
fn hand_cells(s: &HandSummary) -> String {
    format!("{} | {:.0}", hand_cells_untimed(s), s.index.us_per_frame)
}

/// [`hand_cells`] without the cost of a frame (the clock's, which no two
/// runs share): the generated tables' ([`crate::report`]).
pub(crate) fn hand_cells_untimed(s: &HandSummary) -> String {
    let events = s.index.events + s.thumb.events;
    let never = s.index.never_recovered + s.thumb.never_recovered;
    let recovered = (events - never) as f32;
    let frames = [s.index, s.thumb]
        .iter()
        .filter(|t| !t.recovery_frames.is_nan())
        .map(|t| t.recovery_frames * (t.events - t.never_recovered) as f32)
        .sum::<f32>();
    let reappear = if events == 0 {
        "–".to_string()
    } else {
        format!("{:.1} / {never} of {events}", frames / recovered.max(1.0))
    };
    format!(
        "{} | {} | {:.1} | {reappear} | {}",
        s.index.mean_and_off(),
        s.thumb.mean_and_off(),
        s.thumb.lost_visible_percent,
        s.swaps,
    )
}

/// Prints the table of a side of the held-out split: a row per scene and
/// frame size, a column per tracker, each cell the mean error in px and the
/// percentage of frames more than 10 px off, pooled over the side's first
/// `options.seeds` seeds; and the mean over the rows.
fn run_split(
    out: &mut impl Write,
    split: Split,
    options: &Options,
    rows: &[(String, TrackerConfig)],
) -> Result<(), CliError> {
    let configs: Vec<TrackerConfig> = rows.iter().map(|r| r.1).collect();
    let seeds: Vec<u64> = split.seeds().take(options.seeds as usize).collect();
    let (first, last) = (seeds[0], seeds[seeds.len() - 1]);
    writeln!(
        out,
        "Held-out evaluation, {} side: mean error in px / % of frames > 10 px off, pooled \
         over seeds {first}–{last}; re-acquisition {} for the method rows.\n",
        split.name(),
        if options.redetect { "on" } else { "off" },
    )?;
    let names: Vec<&str> = rows.iter().map(|r| short_name(&r.0)).collect();
    writeln!(out, "| scene | size | {} |", names.join(" | "))?;
    writeln!(out, "|---|---|{}", "---:|".repeat(names.len()))?;
    let mut sums = vec![(0.0f32, 0.0f32); rows.len()];
    let cases = split.cases();
    let start = Instant::now();
    for case in &cases {
        let summaries = evaluate_with(|seed| case.scene(seed), &configs, &seeds)?;
        let cells: Vec<String> = summaries.iter().map(Summary::mean_and_off).collect();
        for (sum, s) in sums.iter_mut().zip(&summaries) {
            sum.0 += s.mean;
            sum.1 += s.off_percent;
        }
        let size = format!("{}×{}", case.width, case.height);
        writeln!(out, "| {} | {size} | {} |", case.scene, cells.join(" | "))?;
        out.flush()?;
    }
    let n = cases.len() as f32;
    let means: Vec<String> = sums
        .iter()
        .map(|&(m, o)| format!("{:.2} / {:.1}", m / n, o / n))
        .collect();
    writeln!(out, "| mean of the rows | | {} |", means.join(" | "))?;
    writeln!(out, "\n({:.0} s)", start.elapsed().as_secs_f64())?;
    Ok(())
}

/// Prints the facing table of a side: a row per scene and start (the
/// marker finder, as the page's `init=auto`, and the truth box), the
/// default tracker's mean error, frames more than 10 px off, visible frames
/// reported lost, frames to recover after a loss, what the estimate sat on
/// while off, and where the finder started in frame 0, pooled over the
/// side's first `seeds` seeds; and the mean over each start's rows.
fn run_facing_split(out: &mut impl Write, split: Split, seeds: u64) -> Result<(), CliError> {
    let seeds: Vec<u64> = split.seeds().take(seeds as usize).collect();
    let range = format!("{}–{}", seeds[0], seeds[seeds.len() - 1]);
    writeln!(
        out,
        "Facing scenes, {} side: the default tracker, pooled over seeds {range}; started \
         from the marker finder (the page's init=auto: the first frame it finds a marker in) \
         and from the truth box. Off: more than 10 px from the truth; lost: reported lost \
         while the tape is in view; recovery: frames from a loss (off or lost) to within \
         5 px, mean / worst, and the losses never recovered.\n",
        split.name()
    )?;
    let head = "| scene | size | start | mean px | % > 10 px | % lost | recovery after a loss \
                | off frames on | finder in frame 0 |";
    writeln!(out, "{head}\n|---|---|---|---:|---:|---:|---|---|---|")?;
    let start_time = Instant::now();
    let mut sums = [(0.0f32, 0.0f32, 0.0f32); 2];
    let cases = split.facing_cases();
    for case in &cases {
        let s = evaluate_facing(|seed| case.scene(seed), TrackerConfig::default(), &seeds)?;
        let size = format!("{}×{}", case.width, case.height);
        for (k, (name, st)) in [("finder", &s.from_finder), ("box", &s.from_box)]
            .into_iter()
            .enumerate()
        {
            let starts = if k == 0 {
                starts_cell(&s.starts)
            } else {
                "–".to_string()
            };
            writeln!(
                out,
                "| {} | {size} | {name} | {} | {starts} |",
                case.scene,
                facing_cells(st)
            )?;
            sums[k].0 += st.summary.mean;
            sums[k].1 += st.summary.off_percent;
            sums[k].2 += st.summary.lost_visible_percent;
        }
        out.flush()?;
    }
    let n = cases.len() as f32;
    for (k, name) in ["finder", "box"].into_iter().enumerate() {
        let (m, o, l) = sums[k];
        writeln!(
            out,
            "| mean of the rows | | {name} | {:.2} | {:.1} | {:.1} | | | |",
            m / n,
            o / n,
            l / n
        )?;
    }
    writeln!(out, "\n({:.0} s)", start_time.elapsed().as_secs_f64())?;
    Ok(())
}

/// A facing row's cells from the mean error to the labels off the tape.
fn facing_cells(s: &StartSummary) -> String {
    format!(
        "{:.2} | {:.1} | {:.1} | {} | {}",
        s.summary.mean,
        s.summary.off_percent,
        s.summary.lost_visible_percent,
        s.recovery_cell(),
        s.off_cell()
    )
}

/// A row's name without its parenthesised note.
fn short_name(name: &str) -> &str {
    name.split(" (").next().unwrap_or(name)
}

/// The table's rows: every particle filter at 50 and 200 particles
/// (re-acquisition as `redetect`), mean shift, and the default tracker.
pub(crate) fn rows(redetect: bool) -> Vec<(String, TrackerConfig)> {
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
    format!("{} {:.1} |", untimed_row(name, s), s.us_per_frame)
}

/// [`row`] without the µs/frame column (the clock's, which no two runs
/// share): the generated tables' ([`crate::report`]).
pub(crate) fn untimed_row(name: &str, s: &Summary) -> String {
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
        "| {name} | {:.2} | {:.2} | {:.2} | {:.1} | {recovery} |",
        s.mean, s.median, s.p90, s.off_percent
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn options(args: &[&str]) -> Result<Options, CliError> {
        parse(&mut Parser::from_args(args.iter().copied()))
    }

    fn usage(args: &[&str]) -> String {
        match options(args) {
            Err(CliError::Usage(m)) => m,
            other => panic!("{args:?}: {:?}", other.map(|o| o.seeds)),
        }
    }

    #[test]
    fn split_takes_a_side_and_its_seeds() {
        let o = options(&["--split", "report"]).unwrap();
        assert!(matches!(o.what, What::Split(Split::Report)));
        assert_eq!(o.seeds, 10);
        let o = options(&["--split=tune", "--seeds", "2"]).unwrap();
        assert!(matches!(o.what, What::Split(Split::Tune)));
        assert_eq!(o.seeds, 2);
        assert!(usage(&["--split", "tune", "--seeds", "6"]).contains("from 1 to 5"));
        assert!(usage(&["--split", "both"]).contains("--split"));
        let o = options(&["--split", "seen"]).unwrap();
        assert!(matches!(o.what, What::Split(Split::Seen)));
        let o = options(&["--split", "report", "--facing"]).unwrap();
        assert!(o.facing && matches!(o.what, What::Split(Split::Report)));
        assert!(usage(&["--facing", "--scene", "518"]).contains("--split"));
        assert!(usage(&["--facing", "--split", "seen"]).contains("seen side"));
        assert!(usage(&["--split", "tune", "--all"]).contains("alone"));
        assert!(usage(&["--scene", "518", "--split", "tune"]).contains("alone"));
        let o = options(&[]).unwrap();
        assert!(matches!(o.what, What::Scenes(ref s) if s.len() == SCENE_NAMES.len()));
        assert_eq!(o.seeds, 10);
    }

    #[test]
    fn hand_goes_with_a_split() {
        let o = options(&["--hand", "--split", "tune", "--keep-apart", "2"]).unwrap();
        let (start, config) = o.hand.unwrap();
        assert_eq!((start, config.keep_apart), (ThumbStart::Found, 2.0));
        let o = options(&["--hand", "--thumb-box", "--split", "report"]).unwrap();
        assert_eq!(o.hand.unwrap().0, ThumbStart::Box);
        assert!(usage(&["--hand", "--scene", "518"]).contains("--split"));
        assert!(usage(&["--thumb-box", "--split", "tune"]).contains("--hand"));
        assert!(options(&["--hand", "--split", "tune", "--keep-apart", "-1"]).is_err());
    }
}
