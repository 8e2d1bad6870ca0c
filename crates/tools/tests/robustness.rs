//! The weaknesses the thesis names as future work (ch. 5.2), measured on the
//! synthetic scenes made for them: the tip leaving the view and coming back,
//! a red object on the desk with the light drifting, a white-balance shift,
//! fast motion with blur, noise and JPEG blocking. Default tracker, 50
//! particles, 352×240, pooled over seeds 1..=10.

use finger_mouse::TrackerConfig;
use finger_mouse_tools::eval::{Summary, evaluate};

fn default_on(scene: &str) -> Summary {
    let seeds: Vec<u64> = (1..=10).collect();
    evaluate(scene, &[TrackerConfig::default()], &seeds).expect("evaluation runs")[0]
}

#[test]
fn exit_and_reentry_is_reported_lost_then_found_within_5_frames() {
    let s = default_on("exit-reenter");
    assert!(s.mean <= 2.0 && s.off_percent <= 1.0, "{s:?}");
    assert_eq!(s.events, 10, "one re-entry per seed");
    assert_eq!(s.never_recovered, 0, "{s:?}");
    assert!(s.recovery_worst <= 5.0, "{s:?}");
    // Out of view the tip is reported lost (after the three frames that a
    // loss takes to declare). A frame counts as hidden once less than half
    // of the tape is in view, and the refined tracker follows the visible
    // part to the border, so not every hidden frame is reported lost.
    assert!(s.lost_hidden_percent >= 80.0, "{s:?}");
    assert_eq!(s.lost_visible_percent, 0.0, "{s:?}");
}

#[test]
fn a_red_distractor_never_captures_the_tracker() {
    let s = default_on("distractor");
    assert_eq!(s.on_distractor, 0, "{s:?}");
    assert!(s.mean <= 2.0 && s.off_percent <= 1.0, "{s:?}");
}

#[test]
fn a_white_balance_shift_does_not_lose_the_tip() {
    let s = default_on("white-balance");
    assert!(s.mean <= 2.0 && s.off_percent <= 1.0, "{s:?}");
}

/// Fast strokes and arcs (peak about 25 px/frame) under full-exposure motion
/// blur, sensor noise σ = 6 and JPEG blocking at quality 40; and the same
/// with the first arc at 36 px/frame ("blur-fast"), the tape smeared over
/// three times its length, which the centring on the smear keeps within the
/// bounds (docs/results.md, "Robustness").
#[test]
fn blur_noise_and_jpeg_do_not_lose_the_tip() {
    for scene in ["blur-noise-jpeg", "blur-fast"] {
        let s = default_on(scene);
        assert!(s.mean <= 2.0 && s.off_percent <= 1.0, "{scene}: {s:?}");
        // At most about one visible frame in a thousand reported lost: a
        // tape smeared over three times its length matches poorly on its
        // fastest frames.
        assert!(s.lost_visible_percent <= 0.15, "{scene}: {s:?}");
    }
}

/// The thesis's worst case (ch. 5.2): the tip leaves the view while a red
/// object lies on the desk, then comes back. The search takes only
/// candidates that skin touches, and a match after a loss counts only with
/// skin around it, so the look-alike never captures the tracker.
#[test]
fn a_look_alike_does_not_capture_the_tracker_while_the_tip_is_away() {
    use finger_mouse_scenes::{Scene, SceneConfig};
    use finger_mouse_tools::eval::evaluate_with;
    let scene = |seed| {
        let config = SceneConfig {
            distractor: true,
            ..SceneConfig::named("exit-reenter")?
        };
        Scene::with_config("exit-reenter", seed, config)
    };
    let seeds: Vec<u64> = (1..=10).collect();
    let s = evaluate_with(scene, &[TrackerConfig::default()], &seeds).expect("evaluation")[0];
    assert_eq!(s.on_distractor, 0, "{s:?}");
    assert_eq!(s.never_recovered, 0, "{s:?}");
    assert!(s.recovery_worst <= 5.0, "{s:?}");
    assert!(s.mean <= 2.0 && s.off_percent <= 1.0, "{s:?}");
}

/// The reference model's update (after Nummiaro et al., on the marker's
/// colours only), off by default: on the stable scenes it does not drift
/// (blending every bin, as Nummiaro et al. do, took in skin and the window
/// slid along the finger), and under a white-balance shift three times the
/// "white-balance" scene's it helps (docs/method.md, `cargo run --release
/// --example update`). On
/// the named scenes it gains nothing, so the default keeps the first
/// frame's model, as the thesis does.
#[test]
fn the_reference_update_does_not_drift_and_follows_a_harsh_white_balance() {
    use finger_mouse_scenes::{Scene, SceneConfig};
    use finger_mouse_tools::eval::evaluate_with;
    let seeds: Vec<u64> = (1..=10).collect();
    let off = TrackerConfig::default();
    assert_eq!(off.model_update, 0.0);
    let on = TrackerConfig {
        model_update: 0.05,
        ..off
    };
    for scene in ["518", "hold"] {
        let r = evaluate(scene, &[off, on], &seeds).expect("evaluation");
        assert_eq!(r[1].off_percent, 0.0, "{scene}: {:?}", r[1]);
        assert!(
            (r[1].mean - r[0].mean).abs() <= 0.1,
            "{scene}: {:?} vs {:?}",
            r[1],
            r[0]
        );
    }
    let harsh = |seed| {
        let config = SceneConfig {
            white_balance_shift: 0.45,
            ..SceneConfig::named("white-balance")?
        };
        Scene::with_config("white-balance", seed, config)
    };
    let r = evaluate_with(harsh, &[off, on], &seeds).expect("evaluation");
    assert!(
        r[1].off_percent <= 1.0 && r[1].mean < r[0].mean,
        "{:?} vs {:?}",
        r[1],
        r[0]
    );
}

/// The frame's borders, the tune side's way (`margins`, 352×240, seeds
/// 1–5): loops with part of the tape past a border, exits, diagonal sweeps
/// back across the frame at 40 to 60 px/frame while the tip is reported
/// lost, and re-entries. With `jpeg`'s full-exposure motion blur, a sweep
/// is a streak of the marker's colour mixed with the desk, that the search
/// takes for the tip once it lies away from the particles or matches 1.3
/// times better than the window at their mean; without streaks the sweep
/// lost the tip for frames at a time.
#[test]
fn the_borders_and_a_blurred_sweep_do_not_lose_the_tip() {
    let clean = on_margins("margins/clean", 352, 240);
    assert!(clean.mean <= 0.25 && clean.off_percent <= 0.2, "{clean:?}");
    assert!(clean.lost_visible_percent <= 0.2, "{clean:?}");
    assert!(clean.recovery_worst <= 1.0, "{clean:?}");
    let jpeg = on_margins("margins/jpeg", 352, 240);
    assert!(jpeg.mean <= 0.9 && jpeg.off_percent <= 0.4, "{jpeg:?}");
    assert!(jpeg.lost_visible_percent <= 0.3, "{jpeg:?}");
    assert!(jpeg.recovery_worst <= 3.0, "{jpeg:?}");
    // At 640×480 the sweep is 100 px/frame, its streak four tapes long.
    let jpeg = on_margins("margins/jpeg", 640, 480);
    assert!(jpeg.mean <= 1.1 && jpeg.off_percent <= 0.5, "{jpeg:?}");
    assert!(jpeg.lost_visible_percent <= 0.2, "{jpeg:?}");
    assert!(jpeg.recovery_worst <= 3.0, "{jpeg:?}");
}

/// A red object near the frame's border (`margins/distractor` at 1280×720,
/// seeds 1–5: the object 4 px from the top border, the light drifting ±25
/// %) is not taken for the tip coming into view. Its ring for the skin test
/// leaves the frame; a rule that skipped the skin test there sent the
/// tracker to the object. Now the frame's edge must show the tape cut by
/// the border, or skin.
#[test]
fn a_red_object_near_the_border_is_not_taken_for_the_tip() {
    let s = on_margins("margins/distractor", 1280, 720);
    assert!(s.mean <= 1.0 && s.off_percent <= 0.2, "{s:?}");
    assert!(s.lost_visible_percent <= 0.2, "{s:?}");
}

/// The default tracker on a `margins` scene at `width`×`height`, seeds 1–5
/// (the tune side's).
fn on_margins(name: &'static str, width: u32, height: u32) -> Summary {
    use finger_mouse_scenes::Scene;
    use finger_mouse_tools::eval::evaluate_with;
    let seeds: Vec<u64> = (1..=5).collect();
    let scene = |seed| Scene::named_with_size(name, seed, width, height);
    evaluate_with(scene, &[TrackerConfig::default()], &seeds).expect("evaluation")[0]
}
