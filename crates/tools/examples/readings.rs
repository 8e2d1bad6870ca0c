//! Which reading of the thesis's adaptive prior (eq. 3.8) tracks best: the
//! coefficient sets, and whose history feeds them. Prints a Markdown table
//! of mean error (px) and % of frames off by more than 10 px, 50 particles,
//! re-acquisition off, pooled over seeds 1..=10.
//!
//! `cargo run --release --example readings`

use finger_mouse::tracking::motion::AdaptiveAr;
use finger_mouse::{History, Method, TrackerConfig};
use finger_mouse_scenes::training_strokes;
use finger_mouse_tools::eval::{Summary, across};

fn main() {
    let strokes = training_strokes(7, 200);
    let mut readings: Vec<(String, AdaptiveAr)> = vec![
        (
            "literal: straight [2,-1], curved [3,-2]".into(),
            AdaptiveAr::thesis_literal(),
        ),
        (
            "parabolic: straight [2,-1], curved [3,-3,1]".into(),
            AdaptiveAr::parabolic(),
        ),
    ];
    for order in [2, 3] {
        match AdaptiveAr::learned(&strokes, order) {
            Ok(a) => readings.push((
                format!(
                    "learned order {order}: straight {:?}, curved {:?}",
                    rounded(a.linear.coefficients()),
                    rounded(a.curved.coefficients())
                ),
                a,
            )),
            Err(e) => eprintln!("learned order {order}: {e}"),
        }
    }
    let scenes = ["518", "osu", "circle-fast"];
    let seeds: Vec<u64> = (1..=10).collect();
    println!(
        "| reading | history | {} |",
        scenes.map(|s| format!("{s} mean / % > 10 px")).join(" | ")
    );
    println!("|---|---|{}", "---:|".repeat(scenes.len()));
    for (name, a) in &readings {
        for history in [History::Estimate, History::Particle] {
            let config = TrackerConfig {
                adaptive: *a,
                history,
                ..TrackerConfig::published(Method::Adaptive, 50)
            };
            let cells: Vec<String> = across(&scenes, config, &seeds)
                .expect("evaluate")
                .iter()
                .map(Summary::mean_and_off)
                .collect();
            println!("| {name} | {history:?} | {} |", cells.join(" | "));
        }
    }
}

fn rounded(c: &[f32]) -> Vec<f32> {
    c.iter().map(|v| (v * 100.0).round() / 100.0).collect()
}
