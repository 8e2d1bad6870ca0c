//! The core on the synthetic scenes (the `finger-mouse-scenes` crate, a
//! dev-dependency): what a unit test cannot show without a rendered clip.
#![allow(clippy::disallowed_methods)] // tests run natively only

use finger_mouse::tracking::motion::AdaptiveAr;
use finger_mouse::tracking::{MarkerColor, MarkerFinder};
use finger_mouse::{Frame, Tracker, TrackerConfig, Vec2};
use finger_mouse_scenes::{SCENE_NAMES, Scene, training_strokes};

#[test]
fn pre_learned_coefficients_are_the_fit_of_the_training_strokes() {
    let strokes = training_strokes(7, 200);
    let fitted = AdaptiveAr::learned(&strokes, 3).unwrap();
    let stored = AdaptiveAr::pre_learned();
    for (f, s) in [
        (fitted.linear, stored.linear),
        (fitted.curved, stored.curved),
    ] {
        for (a, b) in f.coefficients().iter().zip(s.coefficients()) {
            assert!((a - b).abs() < 1e-3, "{:?} vs {:?}", f, s);
        }
        // Translation invariant, as the fit guarantees.
        assert!((s.coefficients().iter().sum::<f32>() - 1.0).abs() < 1e-4);
    }
}

#[test]
fn finds_the_tape_in_every_scene_start() {
    for name in SCENE_NAMES {
        for seed in 1..=3 {
            let s = Scene::named(name, seed).unwrap();
            let (w, h) = (s.width(), s.height());
            let mut px = vec![0u8; (w * h * 4) as usize];
            s.render_mut(0, &mut px).unwrap();
            let f = Frame::new(&px, w, h).unwrap();
            let mut finder = MarkerFinder::new(w, h, MarkerColor::default()).unwrap();
            let found = finder.find(&f).unwrap().expect("a marker");
            assert!(found.on_skin, "{name}/{seed}");
            let (cx, cy) = found.window.center();
            let (tx, ty) = s.truth(0).unwrap();
            assert!(
                (cx - tx).hypot(cy - ty) < 3.0,
                "{name}/{seed}: found {:?}, truth ({tx}, {ty})",
                found.window
            );
            let side = s.tape_size();
            assert!(
                (found.window.width as f32 - side).abs() <= 5.0,
                "{name}: {:?}",
                found.window
            );
            // Clicking near the tape finds the same region.
            let at = finder
                .find_at(&f, tx + 6.0, ty - 5.0)
                .unwrap()
                .expect("a click");
            assert_eq!(at.window, found.window, "{name}/{seed}");
        }
    }
}

#[test]
fn a_jump_in_a_scene_is_reacquired_and_the_prior_restarts() {
    let scene = Scene::named("jump", 1).unwrap();
    let (w, h) = (scene.width(), scene.height());
    let mut px = vec![0u8; (w * h * 4) as usize];
    scene.render_mut(0, &mut px).unwrap();
    let first = Frame::new(&px, w, h).unwrap();
    let mut t = Tracker::new(&first, scene.initial_box(), TrackerConfig::default()).unwrap();
    let mut jumps = 0;
    for i in 1..scene.len() {
        scene.render_mut(i, &mut px).unwrap();
        let e = t.track(&Frame::new(&px, w, h).unwrap()).unwrap();
        if e.reacquired && e.velocity() == Vec2::ZERO {
            jumps += 1;
            let (tx, ty) = scene.truth(i).expect("tip in view");
            assert!(
                (e.position() - Vec2::new(tx, ty)).length() < 5.0,
                "frame {i}"
            );
        }
    }
    assert!(jumps > 0);
}
