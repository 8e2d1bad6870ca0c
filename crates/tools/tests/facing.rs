//! The facing evaluation's bookkeeping on a small facing scene: both starts
//! score every frame, the finder's start is where a marker was found and
//! is labelled, the frames off the tape are labelled, and a loss that ends
//! is counted with its frames.

use finger_mouse::TrackerConfig;
use finger_mouse_scenes::{Label, Scene};
use finger_mouse_tools::eval::OFF_PX;
use finger_mouse_tools::eval::facing::{evaluate_facing, run_facing_scene, starts_cell};

#[test]
fn both_starts_score_every_frame_and_say_where_they_were() {
    let scene = Scene::named_with_size("point/light", 201, 320, 240).unwrap();
    let run = run_facing_scene(&scene, TrackerConfig::default(), 201).unwrap();
    for r in [&run.from_box, &run.from_finder] {
        assert_eq!(r.run.frames, scene.len() - 1);
        let off = r.run.errors.iter().filter(|&&e| e > OFF_PX).count();
        assert_eq!(r.off_on.iter().sum::<usize>(), off);
        assert!(r.losses.len() <= off + r.run.lost_while_visible + 1);
    }
    let start = run.start;
    let frame = start.frame.expect("the finder finds a marker");
    assert!(frame < scene.len());
    let label = start.label.unwrap();
    if label == Label::Tape {
        assert!(start.distance < scene.tape_size(), "{start:?}");
    }
    let s = evaluate_facing(
        |seed| Scene::named_with_size("point/light", seed, 320, 240),
        TrackerConfig::default(),
        &[201],
    )
    .unwrap();
    assert_eq!(s.starts, vec![start]);
    assert!(starts_cell(&s.starts).starts_with(label.name()));
    assert!(s.from_box.recovered <= s.from_box.losses);
}
