//! Accuracy on the project's synthetic scenes (exact truth, 352×240, tape
//! 16 px across), pooled over seeds 1..=10: the claims of the thesis's
//! chapter 4.2 as this implementation measures them. See the README's tables
//! for the full figures (`finger-mouse eval --all`).

#![cfg(not(target_arch = "wasm32"))]

use finger_mouse::eval::{Summary, evaluate};
use finger_mouse::{Method, TrackerConfig};

const SEEDS: std::ops::RangeInclusive<u64> = 1..=10;

fn seeds() -> Vec<u64> {
    SEEDS.collect()
}

fn thesis(method: Method, particles: usize) -> TrackerConfig {
    TrackerConfig {
        redetect: false,
        ..TrackerConfig::with_method(method, particles)
    }
}

fn run(scene: &str, configs: &[TrackerConfig]) -> Vec<Summary> {
    evaluate(scene, configs, &seeds()).expect("evaluation runs")
}

#[test]
fn slow_518_adaptive_50_is_accurate_and_never_off() {
    let [default, pure] = run(
        "518",
        &[TrackerConfig::default(), thesis(Method::Adaptive, 50)],
    )[..] else {
        unreachable!()
    };
    for s in [default, pure] {
        assert!(s.mean <= 2.0, "mean error {:.2} px", s.mean);
        assert_eq!(s.off_percent, 0.0, "{s:?}");
        assert_eq!(s.lost_visible_percent, 0.0, "{s:?}");
    }
}

#[test]
fn fast_circle_default_adaptive_50_stays_on_the_tip() {
    let s = run("circle-fast", &[TrackerConfig::default()])[0];
    assert!(s.off_percent <= 1.0, "{:.2} % of frames off", s.off_percent);
    assert!(s.mean <= 2.0, "mean error {:.2} px", s.mean);
}

#[test]
fn sudden_jump_default_is_back_within_3_frames_and_mean_shift_never() {
    let r = run(
        "jump",
        &[
            TrackerConfig::default(),
            TrackerConfig::with_method(Method::MeanShift, 1),
        ],
    );
    let (default, ms) = (r[0], r[1]);
    assert_eq!(default.events, SEEDS.count(), "one jump per seed");
    assert_eq!(default.never_recovered, 0, "{default:?}");
    assert!(default.recovery_worst <= 3.0, "{default:?}");
    // The thesis's claim (ch. 4.2.2): mean shift converges on the background
    // after the jump and never comes back.
    assert_eq!(ms.never_recovered, ms.events, "{ms:?}");
}

/// The thesis's central claim, at each method's default σ, re-acquisition
/// off: the adaptive prior with 50 particles tracks the fast circle, which
/// the first-order priors with 50 particles do not; with 200 particles the
/// velocity prior catches up. On mean error the adaptive-50 filter is within
/// 0.3 px of velocity-200 (it is not strictly more accurate: see README).
#[test]
fn adaptive_50_matches_velocity_200_where_velocity_50_fails() {
    let configs = [
        thesis(Method::Adaptive, 50),
        thesis(Method::Velocity, 50),
        thesis(Method::Velocity, 200),
        thesis(Method::General, 50),
    ];
    let circle = run("circle-fast", &configs);
    let (a50, v50, v200, g50) = (circle[0], circle[1], circle[2], circle[3]);
    assert!(a50.off_percent <= 1.0, "adaptive-50 {a50:?}");
    assert!(
        v50.off_percent > 5.0 * a50.off_percent.max(0.2),
        "velocity-50 {v50:?}"
    );
    assert!(g50.off_percent > 10.0, "general-50 {g50:?}");
    assert!(a50.mean <= v200.mean + 0.3, "{a50:?} vs {v200:?}");
    let slow = run("518", &configs[..3]);
    assert!(
        slow[0].mean <= slow[2].mean + 0.3,
        "{:?} vs {:?}",
        slow[0],
        slow[2]
    );
}
