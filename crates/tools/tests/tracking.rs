//! Accuracy on the project's synthetic scenes (exact truth, 352×240, tape
//! 16 px across), pooled over seeds 1..=10: the claims of the thesis's
//! chapter 4.2 as this implementation measures them. docs/results.md has
//! the full figures (`finger-mouse eval --all`).

use finger_mouse::{Method, TrackerConfig};
use finger_mouse_tools::eval::{Summary, evaluate};

const SEEDS: std::ops::RangeInclusive<u64> = 1..=10;

fn seeds() -> Vec<u64> {
    SEEDS.collect()
}

fn thesis(method: Method, particles: usize) -> TrackerConfig {
    TrackerConfig::published(method, particles)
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

/// The thesis's central claim, each method at its default σ (the σ that
/// suits it best, docs/method.md), re-acquisition off. What holds: with 50 particles
/// the adaptive prior is more accurate than the velocity prior on both the
/// slow and the fast sequence, and the random walk loses the fast circle.
/// What does not: velocity with 200 particles is still a little more
/// accurate than adaptive with 50 (docs/results.md gives the numbers); the test
/// pins "within 0.3 px".
#[test]
fn adaptive_prior_earns_its_place() {
    let configs = [
        thesis(Method::Adaptive, 50),
        thesis(Method::Velocity, 50),
        thesis(Method::Velocity, 200),
        thesis(Method::General, 50),
    ];
    for scene in ["518", "circle-fast"] {
        let r = run(scene, &configs);
        let (a50, v50, v200) = (r[0], r[1], r[2]);
        assert!(a50.off_percent <= 1.0, "{scene}: adaptive-50 {a50:?}");
        assert!(
            a50.mean < 0.9 * v50.mean,
            "{scene}: {a50:?} vs velocity-50 {v50:?}"
        );
        assert!(
            a50.mean <= v200.mean + 0.3,
            "{scene}: {a50:?} vs velocity-200 {v200:?}"
        );
        if scene == "circle-fast" {
            assert!(r[3].off_percent > 10.0, "general-50 {:?}", r[3]);
        }
    }
}
