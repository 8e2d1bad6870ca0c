//! The two-marker tracker on the tune side's two-marker scenes (exact
//! truth, seeds 1–3 pooled, the thumb found by its colour): both tips'
//! error is bounded, and neither tip ever takes the other's place, through
//! pinches where the tapes touch and where one covers the other. The
//! held-out figures are in docs/results.md
//! (`finger-mouse eval --hand --split report|seen`). And `synth --hand` writes
//! a scene with its gesture truth.

use finger_mouse::HandConfig;
use finger_mouse_scenes::HandScene;
use finger_mouse_tools::eval::hand::{HandSummary, ThumbStart, evaluate_hand};

fn run(name: &str, (w, h): (u32, u32)) -> HandSummary {
    let scene = |seed| HandScene::named_with_size(name, seed, w, h);
    evaluate_hand(scene, HandConfig::default(), &[1, 2, 3], ThumbStart::Found)
        .expect("evaluation runs")
}

/// Asserts the bounds of one scene: each tip's mean error and frames off,
/// no swap, and every reappearance of a hidden tip recovered.
fn check(name: &str, size: (u32, u32), index_mean: f32, thumb_mean: f32) {
    let s = run(name, size);
    let label = format!("{name} {}×{}", size.0, size.1);
    assert!(s.index.mean <= index_mean, "{label}: index {:?}", s.index);
    assert!(s.thumb.mean <= thumb_mean, "{label}: thumb {:?}", s.thumb);
    assert!(s.index.off_percent <= 2.0, "{label}: index {:?}", s.index);
    assert!(s.thumb.off_percent <= 2.0, "{label}: thumb {:?}", s.thumb);
    assert_eq!(s.swaps, 0, "{label}: swaps");
    assert_eq!(s.index.never_recovered, 0, "{label}: index {:?}", s.index);
    assert_eq!(s.thumb.never_recovered, 0, "{label}: thumb {:?}", s.thumb);
}

#[test]
fn pinches_where_the_tapes_touch_keep_both_tips() {
    // Measured: 0.17 / 0.12 and 0.22 / 0.13 px.
    check("click/clean", (352, 240), 0.5, 0.5);
    check("drag/clean", (352, 240), 0.5, 0.5);
}

#[test]
fn one_marker_covering_the_other_swaps_nothing_and_both_come_back() {
    // Measured: 0.19 / 0.17 px; 0.39 / 0.18 px with 0.8 % of the index's
    // frames off (a half-covered tape: the tracker sees the visible part).
    check("occlusion/clean", (352, 240), 0.5, 0.5);
    check("occlusion/clean", (640, 480), 1.0, 1.0);
}

#[test]
fn blur_noise_and_real_jpeg_keep_both_tips() {
    // Measured: 0.74 / 0.49 and 0.71 / 0.43 px.
    check("occlusion/jpeg", (352, 240), 1.5, 1.5);
    check("scroll/jpeg", (352, 240), 1.5, 1.5);
}

#[test]
fn synth_hand_writes_the_scene_and_its_gesture_truth() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("hand");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    let (clip, truth) = (dir.join("occlusion.y4m"), dir.join("occlusion.json"));
    let out = std::process::Command::new(env!("CARGO_BIN_EXE_finger-mouse"))
        .args([
            "synth",
            "--hand",
            "occlusion/clean",
            "--seed",
            "3",
            "--size",
            "176x120",
        ])
        .args(["--thumb-tape", "green", "--stamp", "--out"])
        .arg(&clip)
        .arg("--truth")
        .arg(&truth)
        .output()
        .expect("finger-mouse runs");
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = std::fs::read_to_string(&truth).expect("truth file");
    let json: serde_json::Value = serde_json::from_str(&text).expect("JSON");
    let scene = HandScene::named_with_size("occlusion/clean", 3, 176, 120).unwrap();
    let n = scene.len();
    let pressed = (0..n).filter(|&i| scene.pressed(i)).count();
    let hidden = (0..n).filter(|&i| scene.index_truth(i).is_none()).count();
    let list = |key: &str| {
        json[key]
            .as_array()
            .unwrap_or_else(|| panic!("{key}"))
            .clone()
    };
    assert_eq!(list("truth").len(), n);
    assert_eq!(list("thumb").len(), n);
    assert_eq!(list("scrollDy").len(), n);
    let ones = list("pressed")
        .iter()
        .filter(|v| v.as_u64() == Some(1))
        .count();
    assert!(pressed > 10 && ones == pressed, "{ones} of {pressed}");
    let nulls = list("truth").iter().filter(|v| v.is_null()).count();
    assert!(
        hidden > 5 && nulls == hidden,
        "{nulls} of {hidden}: the thumb covers the index"
    );
    assert_eq!(json["thumbBox"]["width"], scene.thumb_box().width);
    let y4m = std::fs::metadata(&clip).expect("clip").len() as usize;
    assert!(y4m > n * 176 * 120 * 3 / 2, "{y4m} bytes");
}
