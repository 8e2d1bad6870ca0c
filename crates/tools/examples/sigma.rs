//! σ of the prior's Gaussian, per method: mean error (px) / % of frames off
//! by more than 10 px, re-acquisition off, pooled over seeds 1..=5. The
//! defaults of `Method::default_sigma` come from this table.
//!
//! `cargo run --release --example sigma`

use finger_mouse::{Method, TrackerConfig};
use finger_mouse_tools::eval::{Summary, evaluate};

fn main() {
    let sigmas = [1.5f32, 2.0, 3.0, 4.0, 6.0, 8.0];
    let seeds: Vec<u64> = (1..=5).collect();
    println!(
        "| method | scene | {} |",
        sigmas.map(|s| format!("σ = {s}")).join(" | ")
    );
    println!("|---|---|{}", "---:|".repeat(sigmas.len()));
    for method in [Method::Adaptive, Method::Velocity, Method::General] {
        for n in [50, 200] {
            for scene in ["518", "circle-fast"] {
                let configs: Vec<TrackerConfig> = sigmas
                    .iter()
                    .map(|&s| TrackerConfig {
                        sigma: Some(s),
                        ..TrackerConfig::published(method, n)
                    })
                    .collect();
                let r = evaluate(scene, &configs, &seeds).expect("evaluate");
                let cells: Vec<String> = r.iter().map(Summary::mean_and_off).collect();
                println!(
                    "| {}-{n} | {scene} | {} |",
                    method.name(),
                    cells.join(" | ")
                );
            }
        }
    }
}
