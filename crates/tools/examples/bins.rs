//! Colour bins (hue × saturation + value) against motion blur: mean error
//! (px) / % of frames off by more than 10 px for the default tracker, seeds
//! 1..=10. Pérez et al.'s 10 × 10 + 10 is the thesis's model.
//!
//! `cargo run --release --example bins`

use finger_mouse::TrackerConfig;
use finger_mouse_tools::eval::{Summary, across};

fn main() {
    let scenes = [
        "518",
        "circle-fast",
        "distractor",
        "blur-noise-jpeg",
        "white-balance",
    ];
    let seeds: Vec<u64> = (1..=10).collect();
    println!("| hue × saturation + value bins | {} |", scenes.join(" | "));
    println!("|---|{}", "---:|".repeat(scenes.len()));
    for (h, s, v) in [
        (10u8, 10u8, 10u8),
        (10, 6, 10),
        (10, 5, 10),
        (10, 4, 10),
        (12, 4, 8),
        (8, 4, 8),
    ] {
        let mut c = TrackerConfig::default();
        c.color.hue_bins = h;
        c.color.saturation_bins = s;
        c.color.value_bins = v;
        let cells: Vec<String> = across(&scenes, c, &seeds)
            .expect("evaluate")
            .iter()
            .map(Summary::mean_and_off)
            .collect();
        println!("| {h} × {s} + {v} | {} |", cells.join(" | "));
    }
}
