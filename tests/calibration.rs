//! The calibration of `init=auto` ([`Calibration`]) on the tune side's
//! facing scenes (families `reach` and `trace`, seeds 1–2): a view with a
//! red shirt, lipstick and a red mug says so and asks for the circle, and
//! never starts by itself; a neutral view starts by itself, on the tape.
//! Wherever it starts by itself, it is on the tape, never on the lips or
//! the clothes.
#![allow(clippy::disallowed_methods)] // tests run natively only

use finger_mouse::Frame;
use finger_mouse::tracking::{Calibration, MarkerColor, TapeColor, Verdict};
use finger_mouse_scenes::{Label, Scene, Split};

/// The tune side's case `name` with `seed`.
fn scene(name: &str, seed: u64) -> Scene {
    let case = Split::Tune
        .facing_cases()
        .into_iter()
        .find(|c| c.scene == name)
        .unwrap();
    case.scene(seed).unwrap()
}

/// Each verdict of the calibration over the clip's first `frames` frames
/// until it starts by itself, and the label under the start.
fn calibrate(scene: &Scene, frames: usize) -> (Vec<Verdict>, Option<Label>) {
    let (w, h) = (scene.width(), scene.height());
    let mut rgba = vec![0u8; (w * h * 4) as usize];
    let mut cal = Calibration::new(w, h, MarkerColor::RED).unwrap();
    let mut seen = Vec::new();
    for i in 0..frames {
        scene.render_mut(i, &mut rgba).unwrap();
        let v = cal.see(&Frame::new(&rgba, w, h).unwrap()).unwrap();
        seen.push(v);
        if let Verdict::Clear { window } = v {
            let (x, y) = window.center();
            return (seen, Some(scene.label_at(i, x, y)));
        }
    }
    (seen, None)
}

#[test]
fn a_red_shirt_and_lipstick_ask_for_the_circle_and_never_start_by_themselves() {
    for name in ["reach/red", "trace/red"] {
        for seed in 1..=2 {
            let (seen, start) = calibrate(&scene(name, seed), 40);
            assert_eq!(start, None, "{name} seed {seed}: {seen:?}");
            let last = seen.last().unwrap();
            assert!(
                matches!(last, Verdict::LookAlikes { .. } | Verdict::TooClose { .. }),
                "{name} seed {seed}: {last:?}"
            );
        }
    }
    // Seed 1 of both shows the shirt: too close, blue or green suggested.
    for name in ["reach/red", "trace/red"] {
        let (seen, _) = calibrate(&scene(name, 1), 1);
        assert!(
            matches!(
                seen[0],
                Verdict::TooClose {
                    suggest: TapeColor::Blue,
                    also: Some(TapeColor::Green),
                    ..
                }
            ),
            "{name}: {:?}",
            seen[0]
        );
    }
}

#[test]
fn a_neutral_view_starts_by_itself_on_the_tape() {
    for name in ["trace/light", "trace/dark", "trace/tone6"] {
        for seed in 1..=2 {
            let (seen, start) = calibrate(&scene(name, seed), 40);
            assert_eq!(start, Some(Label::Tape), "{name} seed {seed}: {seen:?}");
            assert!(
                seen.iter()
                    .all(|v| matches!(v, Verdict::Waiting { .. } | Verdict::Clear { .. })),
                "{name} seed {seed}: {seen:?}"
            );
        }
    }
}

#[test]
fn the_tape_held_in_the_circle_is_learnt_on_a_red_shirts_view() {
    let scene = scene("reach/red", 1);
    let (w, h) = (scene.width(), scene.height());
    let mut rgba = vec![0u8; (w * h * 4) as usize];
    scene.render_mut(0, &mut rgba).unwrap();
    let mut cal = Calibration::new(w, h, MarkerColor::RED).unwrap();
    let v = cal.see(&Frame::new(&rgba, w, h).unwrap()).unwrap();
    assert!(matches!(v, Verdict::TooClose { .. }), "{v:?}");
    let c = cal.circle().unwrap();
    // The circle is off the shirt, the lips and the mug.
    for label in [Label::Clothes, Label::Lips, Label::Lookalike, Label::Face] {
        assert_ne!(scene.label_at(0, c.x, c.y), label, "{c:?}");
    }
    // The tape's own pixels (as the scene labels them) moved into the circle.
    let (tx, ty) = scene.truth(0).unwrap();
    let mut held = rgba.clone();
    let reach = scene.tape_size() as i32;
    for dy in -reach..=reach {
        for dx in -reach..=reach {
            let (sx, sy) = (tx as i32 + dx, ty as i32 + dy);
            let (px, py) = (c.x as i32 + dx, c.y as i32 + dy);
            let inside = |x: i32, y: i32| x >= 0 && y >= 0 && x < w as i32 && y < h as i32;
            if !inside(sx, sy) || !inside(px, py) {
                continue;
            }
            if scene.label_at(0, sx as f32, sy as f32) == Label::Tape {
                let (s, d) = (
                    ((sy as u32 * w + sx as u32) * 4) as usize,
                    ((py as u32 * w + px as u32) * 4) as usize,
                );
                let p: [u8; 4] = rgba[s..s + 4].try_into().unwrap();
                held[d..d + 4].copy_from_slice(&p);
            }
        }
    }
    let frame = Frame::new(&held, w, h).unwrap();
    let mut window = None;
    for i in 1..=finger_mouse::tracking::calibration::HOLD_FRAMES {
        let v = cal.see(&frame).unwrap();
        if let Verdict::Held { window: got } = v {
            assert_eq!(i, finger_mouse::tracking::calibration::HOLD_FRAMES);
            window = Some(got);
        }
    }
    let window = window.expect("held");
    let (wx, wy) = window.center();
    assert!((wx - c.x).hypot(wy - c.y) < c.radius, "{window:?} vs {c:?}");
    let side = window.width.max(window.height) as f32;
    assert!(
        (0.6 * scene.tape_size()..=1.6 * scene.tape_size()).contains(&side),
        "{window:?}, tape {}",
        scene.tape_size()
    );
}
