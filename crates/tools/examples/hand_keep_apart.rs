//! How hard the two markers are kept apart ([`HandConfig::keep_apart`]),
//! measured on the tune side's two-marker scenes at 352×240 (seeds 1–5,
//! both tips started from their boxes): each tip's mean error / % of
//! frames > 10 px off, and the swaps, with the thumb's tape blue (the
//! default) and, as the hardest case, red like the index's: then only the
//! keeping apart tells the two filters' particles which marker is whose.
//!
//! `cargo run --release -p finger-mouse-tools --example hand_keep_apart`

use finger_mouse::HandConfig;
use finger_mouse_scenes::{BLUE_TAPE, HandScene};
use finger_mouse_tools::eval::hand::{ThumbStart, evaluate_hand};

/// The index tape's red.
const RED_TAPE: [u8; 3] = [200, 28, 34];

fn main() {
    let scenes = ["click/clean", "drag/clean", "near/clean", "occlusion/clean"];
    let seeds: Vec<u64> = (1..=5).collect();
    println!(
        "| thumb tape | keep-apart | {} |",
        scenes
            .map(|s| format!("{s}: index / thumb / swaps"))
            .join(" | ")
    );
    println!("|---|---:|{}", "---|".repeat(scenes.len()));
    for (tape_name, tape) in [("blue", BLUE_TAPE), ("red", RED_TAPE)] {
        for keep_apart in [0.0, 1.0, 3.0] {
            let config = HandConfig {
                keep_apart,
                ..HandConfig::default()
            };
            let cells: Vec<String> = scenes
                .iter()
                .map(|name| {
                    let scene =
                        |seed| HandScene::named(name, seed).map(|s| s.with_thumb_tape(tape));
                    let s =
                        evaluate_hand(scene, config, &seeds, ThumbStart::Box).expect("evaluate");
                    format!(
                        "{} / {} / {}",
                        s.index.mean_and_off(),
                        s.thumb.mean_and_off(),
                        s.swaps
                    )
                })
                .collect();
            println!("| {tape_name} | {keep_apart} | {} |", cells.join(" | "));
        }
    }
}
