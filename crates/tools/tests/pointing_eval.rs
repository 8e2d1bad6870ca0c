//! The model user's pointing ([`finger_mouse_tools::pointing_eval`]): the
//! ceiling is mouse-like, a run is reproducible, the camera's chain is
//! measured through the real scene and tracker, errors and failed
//! selections are counted, and a capturing cursor ends movements sooner.

use finger_mouse_scenes::Split;
use finger_mouse_tools::pointing_eval::{
    Chain, ClickBy, ModelUser, Run, TARGETS, Targeting, Task, looks, run,
};

/// A run through the mouse (no camera).
fn mouse(click: ClickBy, targeting: Targeting, task: Task, user: &ModelUser, seed: u64) -> Run {
    run(Chain::Mouse, click, targeting, task, user, seed).unwrap()
}

const TASK: Task = Task {
    width: 48.0,
    amplitude: 512.0,
};

#[test]
fn the_mouse_ceiling_is_mouse_like_and_reproducible() {
    let user = ModelUser::DEFAULT;
    let a = mouse(ClickBy::Switch, Targeting::Plain, TASK, &user, 1);
    assert_eq!(
        a.trials.len(),
        TARGETS,
        "a trial per target after the first"
    );
    assert_eq!(a.failures, 0);
    assert_eq!(a.lost_frames, 0);
    let s = a.summary(TASK.width).unwrap();
    assert!(
        (2.5..6.0).contains(&s.throughput),
        "a switch-clicked mouse: {:.2} bits/s",
        s.throughput
    );
    assert!(s.error_rate <= 0.2, "{}", s.error_rate);
    assert_eq!(a, mouse(ClickBy::Switch, Targeting::Plain, TASK, &user, 1));
    assert_ne!(a, mouse(ClickBy::Switch, Targeting::Plain, TASK, &user, 2));
    // A dwell waits: slower than the switch.
    let d = mouse(ClickBy::Dwell, Targeting::Plain, TASK, &user, 1);
    let sd = d.summary(TASK.width).unwrap();
    assert!(sd.movement_time_ms > s.movement_time_ms + 500.0, "{sd:?}");
}

#[test]
fn the_camera_chain_renders_and_tracks_each_frame() {
    let user = ModelUser::DEFAULT;
    let (name, desk) = looks(Split::Tune).unwrap()[0];
    assert!(name.ends_with("/jpeg"), "{name}");
    let camera = run(
        Chain::Camera(desk),
        ClickBy::Switch,
        Targeting::Plain,
        TASK,
        &user,
        3,
    )
    .unwrap();
    let mouse = mouse(ClickBy::Switch, Targeting::Plain, TASK, &user, 3);
    assert_eq!(camera.trials.len(), TARGETS);
    assert_eq!(camera.lost_frames, 0, "a clean desk loses nothing");
    assert!(camera.frames > 100);
    // The cursor went through the tracker: its selections are not the
    // mouse's to the bit, but near them.
    assert_ne!(camera.trials, mouse.trials);
    let (c, m) = (
        camera.summary(TASK.width).unwrap().throughput,
        mouse.summary(TASK.width).unwrap().throughput,
    );
    assert!(c > 0.7 * m, "camera {c:.2} against mouse {m:.2} bits/s");
}

#[test]
fn failed_selections_and_misses_are_counted() {
    // A hand shaking by 40 camera px never holds a dwell: every trial
    // times out, where the cursor happens to be.
    let shaking = ModelUser {
        tremor_px: 40.0,
        ..ModelUser::DEFAULT
    };
    let r = mouse(ClickBy::Dwell, Targeting::Plain, TASK, &shaking, 4);
    assert!(r.failures > 0);
    assert_eq!(r.failures, r.trials.len());
    assert!(r.summary(TASK.width).unwrap().errors > 0);
    assert!(
        r.trials.iter().all(|t| t.time_ms >= 7900.0),
        "{:?}",
        r.trials
    );
}

#[test]
fn a_capturing_cursor_selects_sooner_and_never_another_target() {
    let user = ModelUser::DEFAULT;
    let (mut plain_ms, mut capture_ms, mut misses) = (0.0, 0.0, 0);
    for seed in 1..=3 {
        let plain = mouse(ClickBy::Switch, Targeting::Plain, TASK, &user, seed);
        let capture = Targeting::Capture { reach: 48.0 };
        let c = mouse(ClickBy::Switch, capture, TASK, &user, seed);
        plain_ms += plain.summary(TASK.width).unwrap().movement_time_ms;
        capture_ms += c.summary(TASK.width).unwrap().movement_time_ms;
        misses += c.misses;
        // A reach of 0 is the plain cursor.
        let zero = mouse(
            ClickBy::Switch,
            Targeting::Capture { reach: 0.0 },
            TASK,
            &user,
            seed,
        );
        assert_eq!(zero, plain);
    }
    assert!(capture_ms < 0.9 * plain_ms, "{capture_ms} vs {plain_ms}");
    assert_eq!(misses, 0);
}
