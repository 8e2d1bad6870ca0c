//! The pointer goals of issue 11, measured on the default tracker's real
//! output as `finger-mouse eval-pointer` prints it: the defaults tuned on
//! the tune side (`hold`, `strokes`, seeds 1..=5) and checked on the
//! held-out report side (`targets`, `osu`, seeds 101..=105). See
//! `src/pointer_eval/mod.rs` for the metrics' definitions.

use finger_mouse::{Mapping, OneEuroConfig, PointerConfig};
use finger_mouse_tools::pointer_eval::{
    JITTER_OK, JITTER_TARGET, LAG_OK, LAG_TARGET, Report, Side, Tally, evaluate,
};
use std::sync::OnceLock;

/// Tracking is the costly part: done once, shared by every test.
fn report() -> &'static Report {
    static R: OnceLock<Report> = OnceLock::new();
    R.get_or_init(|| evaluate(5).expect("pointer evaluation runs"))
}

/// The tally of variant `name` in `mapping` on `side`, pooled (`scene =
/// None`) or for one scene.
fn tally(side: &'static Side, scene: Option<&str>, name: &str, mapping: Mapping) -> &'static Tally {
    let v = report().variant(name, mapping).expect("a variant");
    side.tally(scene, v).expect("a scene of the side")
}

fn tune() -> &'static Side {
    &report().tune
}

fn held_out() -> &'static Side {
    &report().report
}

const MAPPINGS: [Mapping; 2] = [Mapping::Relative, Mapping::Absolute];

#[test]
fn the_sides_do_not_share_scenes_or_seeds() {
    let (t, r) = (tune(), held_out());
    assert!(t.scenes.iter().all(|s| !r.scenes.contains(s)));
    assert!(t.seeds.iter().all(|s| !r.seeds.contains(s)));
    assert_eq!((t.seeds.len(), r.seeds.len()), (5, 5));
}

/// The goal, on the held-out side: jitter at rest ≤ 0.5 page px RMS
/// and lag ≤ 1 frame together, no false dwell click, every hold clicked
/// once, with the defaults (in either mapping).
#[test]
fn the_defaults_meet_the_goals_on_the_held_out_side() {
    for mapping in MAPPINGS {
        let t = tally(held_out(), None, "default", mapping);
        assert!(
            t.rest_frames >= 1000,
            "{mapping:?}: {} rest frames",
            t.rest_frames
        );
        assert!(
            t.jitter_rms() <= JITTER_OK,
            "{mapping:?}: jitter {:.3}",
            t.jitter_rms()
        );
        assert!(
            t.lag_frames() <= LAG_OK,
            "{mapping:?}: lag {:.2}",
            t.lag_frames()
        );
        assert_eq!(t.false_clicks, 0, "{mapping:?}");
        let targets = tally(held_out(), Some("targets"), "default", mapping);
        assert_eq!(targets.holds, 5 * 5, "{mapping:?}: five rests per seed");
        assert_eq!(
            targets.holds_clicked_once, targets.holds,
            "{mapping:?}: {targets:?}"
        );
    }
}

/// What the defaults buy, on both sides: steadier at rest than the raw tip,
/// later than it by under a frame, and faster and closer to the finger's
/// path than the thesis rule.
#[test]
fn the_defaults_sit_between_raw_and_the_thesis_rule() {
    for side in [tune(), held_out()] {
        for mapping in MAPPINGS {
            let d = tally(side, None, "default", mapping);
            let raw = tally(side, None, "raw", mapping);
            let thesis = tally(side, None, "thesis", mapping);
            let at = format!("{} {mapping:?}", side.name);
            assert!(d.jitter_rms() < raw.jitter_rms(), "{at}");
            assert!(d.lag_frames() < thesis.lag_frames(), "{at}");
            assert!(d.path_rms() < thesis.path_rms(), "{at}");
            assert_eq!(d.false_clicks, 0, "{at}: judged on the observed tip");
        }
    }
}

/// The procedure of Casiez et al. on the tune side, aimed at half the goals,
/// picks the defaults' one-euro parameters, and runs as it says: β = 0 with
/// the cutoff going down until the jitter is on target, then β up until the
/// lag is, the last step meeting both targets and every step before it
/// missing one.
#[test]
fn the_tuning_procedure_picks_the_defaults_one_euro_parameters() {
    let check = &report().tunings[0];
    let t = &check.tuning;
    assert_eq!((t.jitter_target, t.lag_target), (JITTER_TARGET, LAG_TARGET));
    assert_eq!(t.chosen, OneEuroConfig::default(), "{:#?}", t.steps);
    assert_eq!(PointerConfig::default().one_euro, Some(t.chosen));
    let first_ok = t.steps.iter().position(|s| s.jitter_rms <= t.jitter_target);
    let first_ok = first_ok.expect("some min cutoff is steady enough");
    assert!(t.steps[..=first_ok].iter().all(|s| s.config.beta == 0.0));
    let last = t.steps.last().unwrap();
    assert_eq!(last.config, t.chosen);
    assert!(
        last.lag <= t.lag_target && last.jitter_rms <= t.jitter_target,
        "{last:?}"
    );
    assert!(
        t.steps[..t.steps.len() - 1]
            .iter()
            .all(|s| s.lag > t.lag_target || s.jitter_rms > t.jitter_target)
    );
    // The same run aimed at the goals themselves also meets them on the
    // tune side, with less smoothing to spare (a lower β).
    let at_goals = &report().tunings[1].tuning;
    assert_eq!(
        (at_goals.jitter_target, at_goals.lag_target),
        (JITTER_OK, LAG_OK)
    );
    let s = at_goals.chosen_step().unwrap();
    assert!(s.lag <= LAG_OK && s.jitter_rms <= JITTER_OK, "{s:?}");
    assert!(at_goals.chosen.beta < t.chosen.beta);
}

/// The thesis rule as published, on both sides: the cursor does not move
/// at rest at all (while the raw tip does), and its 4-frame average lags
/// by about (N − 1) / 2 = 1.5 frames.
#[test]
fn thesis_rule_does_not_move_at_rest_and_lags_by_its_averaging() {
    for side in [tune(), held_out()] {
        let t = tally(side, None, "thesis", Mapping::Relative);
        assert!(
            t.rest_frames >= 1000,
            "{}: {} rest frames",
            side.name,
            t.rest_frames
        );
        assert_eq!(
            t.jitter_max(),
            0.0,
            "{}: thesis rule moved at rest",
            side.name
        );
        let raw = tally(side, None, "raw", Mapping::Relative);
        assert!(
            raw.jitter_rms() > 0.0,
            "{}: the zero is the rule's doing",
            side.name
        );
        for mapping in MAPPINGS {
            let lag = tally(side, None, "thesis", mapping).lag_frames();
            assert!(
                (1.3..=1.8).contains(&lag),
                "{} {mapping:?}: lag {lag:.2}",
                side.name
            );
        }
    }
}

#[test]
fn dwell_clicks_once_at_every_hold() {
    for (side, scene, holds) in [(tune(), "hold", 4 * 5), (held_out(), "targets", 5 * 5)] {
        for mapping in MAPPINGS {
            for name in ["thesis", "default"] {
                let t = tally(side, Some(scene), name, mapping);
                let at = format!("{scene} {name} {mapping:?}");
                assert_eq!(t.holds, holds, "{at}");
                assert_eq!(t.holds_clicked_once, t.holds, "{at}: {t:?}");
                assert_eq!(t.false_clicks, 0, "{at}");
            }
        }
    }
}

/// No false dwell clicks with the thesis rule where the finger holds or
/// writes: since dwell judges stillness on where the fingertip points,
/// before the dead zone (see `DwellConfig`); judged on the dead-zoned
/// cursor, slow strokes made about 6 false clicks per minute. (On the
/// `strokes` scene, whose pauses are shorter than a dwell, its 4-frame
/// average still makes one.)
#[test]
fn thesis_rule_makes_no_false_dwell_clicks_on_holds_targets_and_osu() {
    for (side, scene) in [
        (tune(), "hold"),
        (held_out(), "targets"),
        (held_out(), "osu"),
    ] {
        let t = tally(side, Some(scene), "thesis", Mapping::Relative);
        assert!(t.moving_frames > 0);
        assert_eq!(t.false_clicks, 0, "{scene}");
    }
}
