//! The pointer targets of issue 4, measured on the default tracker's real
//! output over the pointer scenes (`hold`, `strokes`, `osu`), seeds 1..=5,
//! as `finger-mouse eval-pointer` prints them. See `src/pointer_eval/mod.rs` for
//! the metrics' definitions.

use finger_mouse::Mapping;
use finger_mouse_tools::pointer_eval::{
    JITTER_OK, LAG_OK, POINTER_SCENES, Report, TUNED_ONE_EURO, Tally, evaluate,
};
use std::sync::OnceLock;

/// Tracking is the costly part: done once, shared by every test.
fn report() -> &'static Report {
    static R: OnceLock<Report> = OnceLock::new();
    R.get_or_init(|| evaluate(&[1, 2, 3, 4, 5]).expect("pointer evaluation runs"))
}

fn scene_index(name: &str) -> usize {
    POINTER_SCENES.iter().position(|s| *s == name).unwrap()
}

/// The tally of variant `name` in `mapping`, pooled (`scene = None`) or for
/// one scene.
fn tally(scene: Option<&str>, name: &str, mapping: Mapping) -> &'static Tally {
    let r = report();
    let i = r
        .variants
        .iter()
        .position(|v| v.name == name && v.config.mapping == mapping)
        .unwrap();
    match scene {
        None => &r.pooled[i],
        Some(s) => &r.scenes[scene_index(s)][i],
    }
}

#[test]
fn thesis_rule_does_not_move_at_rest_on_real_tracker_noise() {
    let t = tally(None, "thesis", Mapping::Relative);
    assert!(t.rest_frames >= 1000, "{} rest frames", t.rest_frames);
    assert_eq!(t.jitter_max(), 0.0, "thesis rule moved at rest");
    // While the raw tip does move: the zero is the rule's doing.
    let raw = tally(None, "raw", Mapping::Relative);
    assert!(raw.jitter_rms() > 1.0, "raw jitter {:.2}", raw.jitter_rms());
}

#[test]
fn tuned_one_euro_lags_at_most_one_frame_at_30_fps_and_is_sub_pixel_at_rest() {
    for mapping in [Mapping::Relative, Mapping::Absolute] {
        let t = tally(None, "one-euro", mapping);
        assert!(
            t.lag_frames() <= LAG_OK,
            "{mapping:?}: lag {:.2}",
            t.lag_frames()
        );
        assert!(
            t.jitter_rms() <= JITTER_OK,
            "{mapping:?}: jitter {:.2}",
            t.jitter_rms()
        );
    }
    // The thesis rule's 4-frame average lags by about (N − 1) / 2 = 1.5.
    let lag = tally(None, "thesis", Mapping::Relative).lag_frames();
    assert!((1.3..=1.8).contains(&lag), "thesis lag {lag:.2}");
}

#[test]
fn the_tuning_procedure_picks_the_published_one_euro_parameters() {
    let t = &report().tuning;
    assert_eq!(t.chosen, TUNED_ONE_EURO, "{:#?}", t.steps);
    // Beta = 0 first, min cutoff going down until the jitter is acceptable…
    let first_ok = t.steps.iter().position(|s| s.jitter_rms <= JITTER_OK);
    let first_ok = first_ok.expect("some min cutoff is steady enough");
    assert!(t.steps[..=first_ok].iter().all(|s| s.config.beta == 0.0));
    // …then beta up until the lag is, the last step meeting both criteria
    // and every step before it missing one.
    let last = t.steps.last().unwrap();
    assert!(
        last.lag <= LAG_OK && last.jitter_rms <= JITTER_OK,
        "{last:?}"
    );
    assert!(
        t.steps[..t.steps.len() - 1]
            .iter()
            .all(|s| s.lag > LAG_OK || s.jitter_rms > JITTER_OK)
    );
}

#[test]
fn dwell_clicks_once_at_every_hold() {
    for mapping in [Mapping::Relative, Mapping::Absolute] {
        for name in ["thesis", "one-euro", "both"] {
            let t = tally(Some("hold"), name, mapping);
            assert_eq!(t.holds, 4 * 5, "{name} {mapping:?}: four holds per seed");
            assert_eq!(t.holds_clicked_once, t.holds, "{name} {mapping:?}: {t:?}");
            assert_eq!(t.false_clicks, 0, "{name} {mapping:?}");
        }
    }
}

#[test]
fn thesis_rule_makes_no_false_dwell_clicks_on_holds_and_osu() {
    for scene in ["hold", "osu"] {
        let t = tally(Some(scene), "thesis", Mapping::Relative);
        assert!(t.moving_frames > 0);
        assert_eq!(t.false_clicks, 0, "{scene}");
    }
}

/// The target over every scene: no false dwell clicks with the
/// thesis rule. Met since dwell judges stillness on where the fingertip
/// points, before the dead zone (see `DwellConfig`); judged on the
/// dead-zoned cursor, slow strokes made about 6 false clicks per minute.
#[test]
fn thesis_rule_makes_no_false_dwell_clicks() {
    let t = tally(None, "thesis", Mapping::Relative);
    assert_eq!(
        t.false_clicks,
        0,
        "{:.2} false clicks per minute of motion",
        t.false_clicks_per_minute()
    );
}
