//! `finger-mouse eval-pointing [--split tune|report] [--seeds K]
//! [--widths W,…] [--amplitude D]`: the model user's pointing through each
//! chain and click method, as Markdown, from
//! [`finger_mouse_tools::pointing_eval`].

use crate::CliError;
use crate::flags;
use finger_mouse::fitts::Summary;
use finger_mouse_scenes::Split;
use finger_mouse_tools::pointing_eval::{
    CAMERA, Chain, ClickBy, FPS, ModelUser, PAGE, Run, TARGETS, TRIAL_TIMEOUT_MS, Targeting, Task,
    looks, run,
};
use std::io::Write;

/// The pooled figures of one chain and click method over the widths.
struct Row {
    chain: String,
    click: ClickBy,
    targeting: Targeting,
    /// Throughput, bits/s, the mean over the widths.
    throughput: f64,
    effective_width: f64,
    movement_ms: f64,
    error_rate: f64,
    re_entries: f64,
    failed: f64,
    lost: f64,
}

/// Reads the flags of `eval-pointing` and prints the table.
///
/// # Errors
///
/// A usage error, a failed evaluation, or stdout closed.
pub fn run_command(parser: &mut lexopt::Parser) -> Result<(), CliError> {
    let (mut split, mut seeds, mut widths, mut amplitude, mut reach, mut only) =
        (None, None, None, None, None, None);
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "split" => flags::parsed(parser, "split", &mut split, |s| {
                Split::from_name(s).map_err(|e| CliError::usage(format!("--split {s}: {e}")))
            })?,
            "seeds" => flags::number(parser, "seeds", &mut seeds)?,
            "widths" => flags::parsed(parser, "widths", &mut widths, parse_widths)?,
            "amplitude" => flags::number(parser, "amplitude", &mut amplitude)?,
            "reach" => flags::parsed(parser, "reach", &mut reach, parse_reach)?,
            "chains" => flags::value(parser, "chains", &mut only)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    let split = split.unwrap_or(Split::Report);
    let seeds = flags::seed_count(seeds, 3)?;
    let widths = widths.unwrap_or_else(|| vec![24.0, 48.0, 72.0]);
    let amplitude: f64 = amplitude.unwrap_or(512.0);
    if !(amplitude.is_finite()
        && amplitude > 0.0
        && amplitude + widths.iter().fold(0.0, |a: f64, &b| a.max(b)) < PAGE.1)
    {
        return Err(CliError::usage(format!(
            "--amplitude {amplitude}: the ring and its targets must fit the {}×{} page",
            PAGE.0, PAGE.1
        )));
    }
    let seeds: Vec<u64> = split.seeds().take(seeds as usize).collect();
    let mut chains = vec![("mouse (no camera)".to_string(), Chain::Mouse)];
    for (name, config) in looks(split)? {
        chains.push((format!("camera: {name}"), Chain::Camera(config)));
    }
    if let Some(only) = &only {
        let names: Vec<&str> = only.split(',').map(str::trim).collect();
        let known = ["mouse", "desk", "light", "red"];
        if let Some(bad) = names.iter().find(|n| !known.contains(n)) {
            return Err(CliError::usage(format!(
                "--chains {only}: no chain '{bad}'; the chains are {}",
                known.join(", ")
            )));
        }
        // The chains in the order of `known`: mouse, then the side's looks.
        let mut kept = Vec::new();
        for (i, chain) in chains.into_iter().enumerate() {
            if known.get(i).is_some_and(|k| names.contains(k)) {
                kept.push(chain);
            }
        }
        chains = kept;
    }
    let mut targetings = vec![Targeting::Plain];
    targetings.extend(
        reach
            .unwrap_or_else(|| vec![CAPTURE_REACH])
            .into_iter()
            .map(|reach| Targeting::Capture { reach }),
    );
    let user = ModelUser::DEFAULT;
    let mut rows = Vec::new();
    for (name, chain) in &chains {
        for click in [ClickBy::Switch, ClickBy::Dwell] {
            for &targeting in &targetings {
                eprint!(
                    "eval-pointing: {name}, {}, {}…",
                    click.name(),
                    targeting_name(targeting)
                );
                let started = std::time::Instant::now();
                let setup = (*chain, click, targeting);
                rows.push(row(name, setup, &widths, amplitude, &seeds, &user)?);
                eprintln!(" {:.0} s", started.elapsed().as_secs_f64());
            }
        }
    }
    let out = std::io::stdout();
    let mut out = out.lock();
    write_table(&mut out, split, &seeds, &widths, amplitude, &rows)?;
    out.flush()?;
    Ok(())
}

/// The capture reach rows are shown with when `--reach` is not given,
/// page px.
const CAPTURE_REACH: f64 = 48.0;

/// `plain`, or `capture R px`.
fn targeting_name(t: Targeting) -> String {
    match t {
        Targeting::Plain => "plain".into(),
        Targeting::Capture { reach } if reach.is_infinite() => "capture (bubble)".into(),
        Targeting::Capture { reach } => format!("capture {reach} px"),
    }
}

/// One chain, click method and targeting over every width and seed.
fn row(
    name: &str,
    (chain, click, targeting): (Chain, ClickBy, Targeting),
    widths: &[f64],
    amplitude: f64,
    seeds: &[u64],
    user: &ModelUser,
) -> Result<Row, CliError> {
    let mut summaries: Vec<Summary> = Vec::new();
    let (mut re_entries, mut failed, mut misses, mut trials, mut lost, mut frames) =
        (0, 0, 0, 0, 0, 0);
    for &width in widths {
        let mut pooled = Run::default();
        for &seed in seeds {
            pooled.pool(run(
                chain,
                click,
                targeting,
                Task { width, amplitude },
                user,
                seed,
            )?);
        }
        summaries.push(pooled.summary(width)?);
        re_entries += pooled.re_entries;
        failed += pooled.failures;
        misses += pooled.misses;
        trials += pooled.trials.len();
        lost += pooled.lost_frames;
        frames += pooled.frames;
    }
    let n = summaries.len() as f64;
    let mean = |f: fn(&Summary) -> f64| summaries.iter().map(f).sum::<f64>() / n;
    Ok(Row {
        chain: name.to_string(),
        click,
        targeting,
        throughput: mean(|s| s.throughput),
        effective_width: mean(|s| s.effective_width),
        movement_ms: mean(|s| s.movement_time_ms),
        error_rate: misses as f64 / trials as f64,
        re_entries: re_entries as f64 / trials as f64,
        failed: failed as f64 / trials as f64,
        lost: if frames == 0 {
            0.0
        } else {
            lost as f64 / frames as f64
        },
    })
}

fn write_table(
    out: &mut impl Write,
    split: Split,
    seeds: &[u64],
    widths: &[f64],
    amplitude: f64,
    rows: &[Row],
) -> std::io::Result<()> {
    let u = ModelUser::DEFAULT;
    let list = |v: &[f64]| {
        v.iter()
            .map(|w| format!("{w}"))
            .collect::<Vec<_>>()
            .join(", ")
    };
    writeln!(
        out,
        "## pointing, {} side, seeds {}–{}: the model user, {TARGETS} targets of {} page px on a {amplitude} px ring, \
         {}×{} page, {}×{} camera at {FPS} fps\n",
        split.name(),
        seeds[0],
        seeds[seeds.len() - 1],
        list(widths),
        PAGE.0,
        PAGE.1,
        CAMERA.0,
        CAMERA.1,
    )?;
    writeln!(
        out,
        "model user: reaction {} ms, submovements {} + {}·√(d/W) ms, endpoint σ = {} s · d/T, tremor {} camera px; \
         a trial not selected in {} s fails\n",
        u.reaction_ms,
        u.submovement_base_ms,
        u.submovement_slope_ms,
        u.noise_per_speed_s,
        u.tremor_px,
        TRIAL_TIMEOUT_MS / 1000.0
    )?;
    writeln!(
        out,
        "| chain | click | targeting | throughput bits/s | ÷ mouse's | ÷ plain | We px | movement ms | errors % | re-entries / trial | failed % | tracker lost % |"
    )?;
    writeln!(
        out,
        "|---|---|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|"
    )?;
    for r in rows {
        let of = |chain: &dyn Fn(&Row) -> bool| {
            rows.iter()
                .find(|m| m.click == r.click && chain(m))
                .map_or(f64::NAN, |m| r.throughput / m.throughput)
        };
        let mouse = of(&|m| m.chain.starts_with("mouse") && m.targeting == r.targeting);
        let plain = of(&|m| m.chain == r.chain && m.targeting == Targeting::Plain);
        writeln!(
            out,
            "| {} | {} | {} | {:.2} | {:.0} % | {:.2}× | {:.1} | {:.0} | {:.1} | {:.2} | {:.1} | {:.1} |",
            r.chain,
            r.click.name(),
            targeting_name(r.targeting),
            r.throughput,
            100.0 * mouse,
            plain,
            r.effective_width,
            r.movement_ms,
            100.0 * r.error_rate,
            r.re_entries,
            100.0 * r.failed,
            100.0 * r.lost
        )?;
    }
    Ok(())
}

/// `R,…`: capture reaches in page px, each 0 or more, `inf` for the bubble
/// cursor's.
fn parse_reach(s: &str) -> Result<Vec<f64>, CliError> {
    let reach: Vec<f64> = s
        .split(',')
        .map(|w| w.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| CliError::usage(format!("--reach {s}: expected page px, e.g. 24,48,inf")))?;
    if reach.is_empty() || reach.iter().any(|r| r.is_nan() || *r < 0.0) {
        return Err(CliError::usage(format!(
            "--reach {s}: each reach must be 0 or more page px (inf: no limit)"
        )));
    }
    Ok(reach)
}

/// `W,…`: target widths in page px, each 4 to 200.
fn parse_widths(s: &str) -> Result<Vec<f64>, CliError> {
    let widths: Vec<f64> = s
        .split(',')
        .map(|w| w.trim().parse::<f64>())
        .collect::<Result<_, _>>()
        .map_err(|_| CliError::usage(format!("--widths {s}: expected page px, e.g. 24,48,72")))?;
    if widths.is_empty() || widths.iter().any(|w| !(4.0..=200.0).contains(w)) {
        return Err(CliError::usage(format!(
            "--widths {s}: each width must be from 4 to 200 page px"
        )));
    }
    Ok(widths)
}
