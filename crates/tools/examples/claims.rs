//! The thesis's claims re-checked on the report side of the held-out split
//! (`finger_mouse_scenes::Split::Report`: scenes, path shapes and seeds
//! that nothing was tuned on): the adaptive prior with 50 particles against
//! the velocity prior with 200, and the curvature switching of the adaptive
//! prior against one coefficient set everywhere. Prints a Markdown table of
//! mean error (px) / % of frames more than 10 px off, per frame size, pooled
//! over the side's scenes and the seeds given (default: the first 3 of the
//! side's).
//!
//! `cargo run --release --example claims [SEEDS]`

use finger_mouse::tracking::motion::AdaptiveAr;
use finger_mouse::{Method, TrackerConfig};
use finger_mouse_scenes::{SPLIT_SIZES, Split};
use finger_mouse_tools::eval::{Summary, evaluate_with};

fn main() {
    let count: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(3);
    let seeds: Vec<u64> = Split::Report.seeds().take(count).collect();
    let learned = AdaptiveAr::pre_learned();
    let one_set = |set| AdaptiveAr {
        linear: set,
        curved: set,
        ..learned
    };
    let with = |config: TrackerConfig, adaptive: AdaptiveAr| TrackerConfig { adaptive, ..config };
    let published = TrackerConfig::published(Method::Adaptive, 50);
    let rows: Vec<(&str, TrackerConfig)> = vec![
        ("adaptive-50, switching (published)", published),
        (
            "adaptive-50, the straight set everywhere",
            with(published, one_set(learned.linear)),
        ),
        (
            "adaptive-50, the curved set everywhere",
            with(published, one_set(learned.curved)),
        ),
        (
            "velocity-200 (published)",
            TrackerConfig::published(Method::Velocity, 200),
        ),
        ("default tracker, switching", TrackerConfig::default()),
        (
            "default tracker, the straight set everywhere",
            with(TrackerConfig::default(), one_set(learned.linear)),
        ),
    ];
    let configs: Vec<TrackerConfig> = rows.iter().map(|r| r.1).collect();
    println!(
        "Report side, seeds {}–{}: mean error px / % > 10 px, pooled over {}",
        seeds[0],
        seeds[seeds.len() - 1],
        Split::Report.scene_names().join(", ")
    );
    println!();
    let sizes: Vec<String> = SPLIT_SIZES
        .iter()
        .map(|(w, h)| format!("{w}×{h}"))
        .collect();
    println!("| tracker | {} |", sizes.join(" | "));
    println!("|---|{}", "---:|".repeat(sizes.len()));
    let mut cells: Vec<Vec<String>> = vec![Vec::new(); rows.len()];
    for &(w, h) in SPLIT_SIZES {
        let mut per_row: Vec<Vec<Summary>> = vec![Vec::new(); rows.len()];
        for name in Split::Report.scene_names() {
            let summaries = evaluate_with(
                |seed| finger_mouse_scenes::Scene::named_with_size(name, seed, w, h),
                &configs,
                &seeds,
            )
            .expect("evaluate");
            for (acc, s) in per_row.iter_mut().zip(summaries) {
                acc.push(s);
            }
        }
        for (cell, summaries) in cells.iter_mut().zip(&per_row) {
            let n = summaries.len() as f32;
            let mean = summaries.iter().map(|s| s.mean).sum::<f32>() / n;
            let off = summaries.iter().map(|s| s.off_percent).sum::<f32>() / n;
            cell.push(format!("{mean:.2} / {off:.1}"));
        }
    }
    for ((name, _), cell) in rows.iter().zip(&cells) {
        println!("| {name} | {} |", cell.join(" | "));
    }
}
