//! The reference model's update (after Nummiaro et al. 2003, on the marker's
//! colours) against the scenes whose light changes (and two harsher
//! variants: the white balance shifting ±45 % instead of ±15 %, "518" with
//! the light drifting ±50 % and the white balance ±30 %), and against drift
//! on the stable ones: mean error (px) / % of frames off by more than 10 px,
//! default tracker, seeds 1..=10.
//!
//! `cargo run --release --example update`

use finger_mouse::TrackerConfig;
use finger_mouse_scenes::{Scene, SceneConfig};
use finger_mouse_tools::eval::{Summary, across, evaluate_with};

/// A harsher variant of a named scene: `(white-balance shift, light drift)`.
const HARSH: [(&str, f32, f32); 2] = [("white-balance", 0.45, 0.0), ("518", 0.3, 0.5)];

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
    println!(
        "| α (update above ρ = 0.9) | {} | white-balance ±45 % | 518, light ±50 %, white balance ±30 % |",
        scenes.join(" | ")
    );
    println!("|---|{}", "---:|".repeat(scenes.len() + HARSH.len()));
    for alpha in [0.0f32, 0.02, 0.05, 0.1] {
        let c = TrackerConfig {
            model_update: alpha,
            ..TrackerConfig::default()
        };
        let mut cells: Vec<String> = across(&scenes, c, &seeds)
            .expect("evaluate")
            .iter()
            .map(Summary::mean_and_off)
            .collect();
        for (name, white_balance_shift, lighting_drift) in HARSH {
            let scene = |seed| {
                let config = SceneConfig {
                    white_balance_shift,
                    lighting_drift,
                    ..SceneConfig::named(name)?
                };
                Scene::with_config(name, seed, config)
            };
            let s = evaluate_with(scene, &[c], &seeds).expect("evaluate")[0];
            cells.push(s.mean_and_off());
        }
        println!("| {alpha} | {} |", cells.join(" | "));
    }
}
