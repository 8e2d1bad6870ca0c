//! The reference model's update (Nummiaro et al. 2003) against the scenes
//! whose light changes, and against drift on a stable one: mean error (px)
//! / % of frames off by more than 10 px, default tracker, seeds 1..=10.
//!
//! `cargo run --release --example update`

use finger_mouse::TrackerConfig;
use finger_mouse::eval::{Summary, across};

fn main() {
    let scenes = [
        "518",
        "hold",
        "circle-fast",
        "distractor",
        "white-balance",
        "blur-noise-jpeg",
    ];
    let seeds: Vec<u64> = (1..=10).collect();
    println!("| α (update above ρ = 0.9) | {} |", scenes.join(" | "));
    println!("|---|{}", "---:|".repeat(scenes.len()));
    for alpha in [0.0f32, 0.02, 0.05, 0.1] {
        let c = TrackerConfig {
            model_update: alpha,
            ..TrackerConfig::default()
        };
        let cells: Vec<String> = across(&scenes, c, &seeds)
            .expect("evaluate")
            .iter()
            .map(Summary::mean_and_off)
            .collect();
        println!("| {alpha} | {} |", cells.join(" | "));
    }
}
