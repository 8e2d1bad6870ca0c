//! The default tracker alone on some cases of one side of the held-out
//! split: a quicker loop than `finger-mouse eval --split`, which runs every
//! method. Mean error px / % of frames > 10 px off / % of visible frames
//! reported lost / worst recovery (frames), pooled over the seeds.
//!
//! `cargo run --release -p finger-mouse-tools --example split_default -- tune [SCENE,...] [WxH,...] [SEEDS]`
//!
//! e.g. `... -- tune margins/jpeg 640x480 3`; without scenes or sizes, all
//! of the side's; SEEDS the side's first K (default all).

use finger_mouse::TrackerConfig;
use finger_mouse_scenes::Split;
use finger_mouse_tools::eval::evaluate_with;
use std::time::Instant;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let split = match Split::from_name(args.first().map_or("tune", |s| s.as_str())) {
        Ok(s) => s,
        Err(e) => return eprintln!("{e}"),
    };
    let list = |i: usize| -> Vec<String> {
        args.get(i)
            .filter(|s| s.as_str() != "-")
            .map(|s| s.split(',').map(str::to_string).collect())
            .unwrap_or_default()
    };
    let (scenes, sizes) = (list(1), list(2));
    let k: usize = args
        .get(3)
        .and_then(|s| s.parse().ok())
        .unwrap_or(usize::MAX);
    let seeds: Vec<u64> = split.seeds().take(k).collect();
    let start = Instant::now();
    let (mut sum, mut rows) = (0.0f32, 0);
    for case in split.cases() {
        let size = format!("{}x{}", case.width, case.height);
        if !scenes.is_empty() && !scenes.iter().any(|s| s == case.scene) {
            continue;
        }
        if !sizes.is_empty() && !sizes.contains(&size) {
            continue;
        }
        let summary =
            match evaluate_with(|seed| case.scene(seed), &[TrackerConfig::default()], &seeds) {
                Ok(s) => s[0],
                Err(e) => return eprintln!("{e}"),
            };
        sum += summary.mean;
        rows += 1;
        println!(
            "| {} | {size} | {:.2} / {:.1} | lost {:.1} % | worst recovery {} | {:.0} µs |",
            case.scene,
            summary.mean,
            summary.off_percent,
            summary.lost_visible_percent,
            summary.recovery_worst,
            summary.us_per_frame
        );
    }
    println!(
        "mean of {rows} rows {:.2} ({:.0} s)",
        sum / rows.max(1) as f32,
        start.elapsed().as_secs_f64()
    );
}
