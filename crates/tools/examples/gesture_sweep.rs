//! The tuning of the gesture defaults (docs/results.md, "Gestures"), on the
//! tune side only: the gestures with some thresholds changed, over the
//! tune side's scenes of the given families and its first seeds, pooled.
//!
//! ```text
//! cargo run --release -p finger-mouse-tools --example gest_sweep -- \
//!     click,drag,scroll,near,occlusion,pointing 2 drag=0.35 hold=300
//! ```
//!
//! Keys: enter, leave, freeze, speed, drag, hold, min (GestureConfig's
//! pinch_enter, pinch_leave, freeze_ratio, freeze_speed, drag_start,
//! scroll_hold_ms, min_frames).
use finger_mouse::pointer::GestureConfig;
use finger_mouse::scenes::Split;
use finger_mouse_tools::gesture_eval::{Tally, run, score};
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let families: Vec<&str> = a[1].split(',').collect();
    let seeds: usize = a[2].parse().unwrap();
    let mut c = GestureConfig::default();
    for kv in &a[3..] {
        let (k, v) = kv.split_once('=').unwrap();
        let v: f64 = v.parse().unwrap();
        match k {
            "enter" => c.pinch_enter = v as f32,
            "leave" => c.pinch_leave = v as f32,
            "freeze" => c.freeze_ratio = v as f32,
            "speed" => c.freeze_speed = v as f32,
            "drag" => c.drag_start = v as f32,
            "hold" => c.scroll_hold_ms = v,
            "min" => c.min_frames = v as u32,
            _ => panic!("{k}"),
        }
    }
    let mut all = Tally::default();
    for case in Split::Tune.hand_cases() {
        if !families.iter().any(|f| case.scene.starts_with(f)) {
            continue;
        }
        for seed in Split::Tune.seeds().take(seeds) {
            let scene = case.hand_scene(seed).unwrap();
            all.add(&score(&scene, &run(&scene, c).unwrap()));
        }
    }
    println!(
        "{:?} missed={} false={} fpm={:.2} press={:.2}/{} rel={:.2}/{} drift={:.2}/{:.2} drags={}/{} dragerr={:.1}/{:.1} scroll={:.3} fs={} fd={}",
        &a[3..],
        all.missed(),
        all.false_presses,
        all.false_per_minute(),
        all.press_latency_mean(),
        all.press_latency.1,
        all.release_latency_mean(),
        all.release_latency.1,
        all.drift_mean(),
        all.drift.1,
        all.drags_completed,
        all.drags,
        all.drag_error.0 / all.drags.max(1) as f64,
        all.drag_error.1,
        all.scroll_error_ratio(),
        all.false_scrolls,
        all.false_drags
    );
}
