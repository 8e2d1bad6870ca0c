//! The tip leaves the view while a red object lies on the desk, then comes
//! back: does re-acquisition lock onto the look-alike? Default tracker,
//! "exit-reenter" with a distractor, seeds 1..=10.
//!
//! `cargo run --release --example lookalike`

use finger_mouse::TrackerConfig;
use finger_mouse::eval::{run_scene, summarize};
use finger_mouse::synth::{Scene, SceneConfig};

fn main() {
    let mut runs = Vec::new();
    for seed in 1..=10u64 {
        let config = SceneConfig {
            distractor: true,
            ..SceneConfig::named("exit-reenter").expect("scene")
        };
        let scene = Scene::with_config("exit-reenter", seed, config).expect("scene");
        runs.extend(run_scene(&scene, &[TrackerConfig::default()], seed).expect("run"));
    }
    let s = summarize(&runs);
    println!(
        "mean {:.2} px, {:.1} % > 10 px, frames on the distractor {}, recovery {:.1} / {} / never {} of {}, lost while hidden {:.0} %",
        s.mean,
        s.off_percent,
        s.on_distractor,
        s.recovery_frames,
        s.recovery_worst,
        s.never_recovered,
        s.events,
        s.lost_hidden_percent
    );
}
