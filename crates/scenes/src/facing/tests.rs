//! The facing stage's scenes as a whole: truth, labels against the
//! rendered colours, skin and hands, codecs, the camera over time,
//! determinism and the frame rate.
#![allow(clippy::disallowed_methods)] // tests run natively only

use super::colour::{linear_to_lab, luminance, srgb_to_linear};
use super::{
    FACING_FAMILY_NAMES, FACING_LOOK_NAMES, FACING_SCENE_NAMES, FacingSetup, Stage, facing_scene,
};
use crate::{HandScene, Label, Scene, SceneConfig};
use glam::Vec2;

#[test]
fn facing_scene_names_are_every_family_with_every_look() {
    let want: Vec<String> = FACING_FAMILY_NAMES
        .iter()
        .flat_map(|f| FACING_LOOK_NAMES.iter().map(move |l| format!("{f}/{l}")))
        .collect();
    assert_eq!(FACING_SCENE_NAMES, want);
    for name in FACING_SCENE_NAMES {
        assert!(facing_scene(name).is_some(), "{name}");
        assert!(!crate::FAMILY_SCENE_NAMES.contains(name) && !crate::SCENE_NAMES.contains(name));
    }
    assert!(facing_scene("targets/red").is_none() && facing_scene("point/clean").is_none());
}

fn frame(s: &Scene, i: usize) -> Vec<u8> {
    let mut rgba = vec![0u8; s.width() as usize * s.height() as usize * 4];
    s.render_mut(i, &mut rgba).unwrap();
    rgba
}

/// The facing scene `name` at 640×480 without noise or codec.
fn noiseless(name: &str, seed: u64) -> Scene {
    let mut c = SceneConfig::named(name).unwrap();
    let Stage::Facing(setup) = c.stage else {
        panic!("{name} is not facing")
    };
    c.stage = Stage::Facing(FacingSetup {
        read_noise: 0.0,
        shot_noise: 0.0,
        ..setup
    });
    c.jpeg_quality = None;
    c.h264_kbps = None;
    c.width = 640;
    c.height = 480;
    c.tape_size = 32.0;
    Scene::with_config(name, seed, c).unwrap()
}

fn px(s: &Scene, rgba: &[u8], x: usize, y: usize) -> [f32; 3] {
    let i = (y * s.width() as usize + x) * 4;
    [rgba[i] as f32, rgba[i + 1] as f32, rgba[i + 2] as f32]
}

#[test]
fn the_truth_is_the_tapes_centroid_and_always_in_view() {
    for (name, seed) in [
        ("point/light", 201),
        ("reach/backlit", 2),
        ("wave/tone6", 203),
    ] {
        let s = noiseless(name, seed);
        let rgba_w = s.width() as usize;
        let (mut along, mut across, mut frames) = (0.0, 0.0, 0.0);
        for i in (0..s.len()).step_by(9) {
            let truth = Vec2::from(s.truth(i).unwrap_or_else(|| panic!("{name} {i}")));
            // At rest only (no blur), the whole tape in view.
            if i > 0 && (Vec2::from(s.tip(i - 1).unwrap()) - truth).length() > 0.5 {
                continue;
            }
            let rgba = frame(&s, i);
            let reach = 2.0 * s.tape_size();
            let (mut n, mut sum) = (0.0f32, Vec2::ZERO);
            for y in (truth.y - reach).max(0.0) as usize..((truth.y + reach) as usize).min(480) {
                for x in
                    (truth.x - reach).max(0.0) as usize..((truth.x + reach) as usize).min(rgba_w)
                {
                    let [r, g, b] = px(&s, &rgba, x, y);
                    if r > 40.0
                        && r > 2.5 * g
                        && r > 2.5 * b
                        && s.label_at(i, x as f32, y as f32) != Label::Lips
                    {
                        n += 1.0;
                        sum += Vec2::new(x as f32, y as f32);
                    }
                }
            }
            let p = s.tip(i).map(Vec2::from).unwrap();
            let d = (Vec2::from(s.path().position(i as f32)) - p).normalize();
            let off = sum / n - truth;
            along += off.dot(d);
            across += off.dot(d.perp());
            frames += 1.0;
        }
        assert!(frames >= 5.0, "{name}: {frames}");
        let t = s.tape_size() * frames;
        assert!((along / t).abs() < 0.04, "{name}: {} along", along / t);
        assert!((across / t).abs() < 0.06, "{name}: {} across", across / t);
    }
}

/// The mean colour of the pixels of each label over some frames, 8-bit.
fn colours_by_label(s: &Scene, frames: &[usize]) -> Vec<(Label, [f32; 3], usize)> {
    let mut sums = vec![([0.0f32; 3], 0usize); Label::ALL.len()];
    for &i in frames {
        let rgba = frame(s, i);
        for y in (1..s.height() as usize).step_by(3) {
            for x in (1..s.width() as usize).step_by(3) {
                let l = s.label_at(i, x as f32, y as f32);
                let c = px(s, &rgba, x, y);
                let e = &mut sums[l.index()];
                for (s, v) in e.0.iter_mut().zip(c) {
                    *s += v;
                }
                e.1 += 1;
            }
        }
    }
    Label::ALL
        .iter()
        .zip(sums)
        .filter(|(_, (_, n))| *n > 0)
        .map(|(l, (c, n))| (*l, c.map(|v| v / n as f32), n))
        .collect()
}

fn mean_of(table: &[(Label, [f32; 3], usize)], label: Label) -> Option<[f32; 3]> {
    table.iter().find(|e| e.0 == label).map(|e| e.1)
}

#[test]
fn labels_agree_with_the_rendered_colours() {
    for seed in [201, 202, 203] {
        let s = noiseless("point/red", seed);
        let t = colours_by_label(&s, &[0, 40, 80]);
        let tape = mean_of(&t, Label::Tape).unwrap();
        assert!(
            tape[0] > 2.0 * tape[1] && tape[0] > 2.0 * tape[2],
            "{seed} tape {tape:?}"
        );
        let lips = mean_of(&t, Label::Lips).unwrap();
        let face = mean_of(&t, Label::Face).unwrap();
        let redness = |c: [f32; 3]| c[0] / c[1].max(1.0);
        assert!(
            redness(lips) > 1.15 * redness(face),
            "{seed} lips {lips:?} face {face:?}"
        );
        let clothes = mean_of(&t, Label::Clothes).unwrap();
        assert!(
            clothes[0] > 1.3 * clothes[1],
            "{seed} red clothes {clothes:?}"
        );
        let hand = mean_of(&t, Label::Hand).unwrap();
        assert!(
            hand[0] > hand[1] && hand[1] > hand[2],
            "{seed} hand {hand:?}"
        );
        let mug = mean_of(&t, Label::Lookalike).unwrap();
        assert!(mug[0] > 2.0 * mug[1], "{seed} mug {mug:?}");
        let eyes = mean_of(&t, Label::Eyes).unwrap();
        assert!(
            luminance(eyes) < 1.1 * luminance(face) + 30.0,
            "{seed} eyes {eyes:?}"
        );
        for l in [Label::Room, Label::Hair] {
            assert!(mean_of(&t, l).is_some(), "{seed} {l}");
        }
    }
    // A backlit window is far brighter than the room.
    let s = noiseless("point/backlit", 204);
    let t = colours_by_label(&s, &[0]);
    let (window, room) = (
        mean_of(&t, Label::Window).unwrap(),
        mean_of(&t, Label::Room).unwrap(),
    );
    assert!(
        luminance(window) > luminance(room) + 60.0,
        "{window:?} {room:?}"
    );
    let face = mean_of(&t, Label::Face).unwrap();
    assert!(
        luminance(face) < 90.0,
        "the backlit person is dark: {face:?}"
    );
}

#[test]
fn skin_tones_render_in_order_and_palms_are_lighter() {
    // The same person, room, light and path with each skin tone: the
    // face's lightness falls with the type, within a few L* of the tone.
    let mut last = f32::MAX;
    for t in 1..=6 {
        let s = noiseless(&format!("point/tone{t}"), 205);
        let table = colours_by_label(&s, &[0]);
        let face = mean_of(&table, Label::Face).unwrap();
        let lab = linear_to_lab(face.map(|c| srgb_to_linear(c / 255.0)));
        assert!(lab[0] < last, "type {t}: L* {}", lab[0]);
        last = lab[0];
    }
    // The palm towards the camera is lighter than the back of the hand.
    let (mut palms, mut backs) = (Vec::new(), Vec::new());
    for seed in 1..=16 {
        let s = Scene::named_with_size("reach/tone6", seed, 320, 240).unwrap();
        let world = s.facing_world().unwrap();
        let paint = world.paint();
        let back = world.person().back;
        let ratio = luminance(paint.finger) / luminance(back);
        if ratio > 1.0001 {
            palms.push(ratio);
        } else {
            backs.push(ratio);
        }
    }
    assert!(
        !palms.is_empty() && !backs.is_empty(),
        "{palms:?} {backs:?}"
    );
    assert!(palms.iter().all(|&r| r > 1.5), "{palms:?}");
}

#[test]
fn lips_and_eyes_move_and_the_head_sways() {
    let s = noiseless("point/red", 206);
    let talking = (0..s.len())
        .filter(|&i| {
            s.facing_world()
                .unwrap()
                .person()
                .mouth_open(i as f32 / 30.0)
                > 1.0
        })
        .count();
    assert!(talking > 10, "{talking}");
    let (a, b) = (s.lips(0).unwrap(), s.lips(45).unwrap());
    let moved = Vec2::from(a) - Vec2::from(b);
    assert!(moved.length() > 0.3 && moved.length() < 12.0, "{moved}");
    assert!(s.facing_world().unwrap().talks());
}

/// The least and the largest exposure gain over a facing scene's frames.
fn gain_span(s: &Scene) -> (f32, f32) {
    let cam = s.facing_world().unwrap().camera();
    (0..s.len())
        .map(|i| cam.gain(i))
        .fold((f32::MAX, f32::MIN), |(a, b), g| (a.min(g), b.max(g)))
}

#[test]
fn the_camera_adapts_over_time() {
    // `awb`: opened unadapted, the light drifting: exposure and balance
    // change by tens of percent.
    let s = Scene::named_with_size("point/awb", 207, 320, 240).unwrap();
    let cam = s.facing_world().unwrap().camera();
    let (lo, hi) = gain_span(&s);
    assert!(hi / lo > 1.4, "{lo} {hi}");
    let z: Vec<f32> = (0..s.len()).map(|i| cam.balance(i).z).collect();
    assert!(
        (z[0] - z[s.len() / 2]).abs() > 0.05,
        "{} {}",
        z[0],
        z[s.len() / 2]
    );
    // A settled camera still follows the hand a little.
    let s = Scene::named_with_size("point/light", 207, 320, 240).unwrap();
    let (lo, hi) = gain_span(&s);
    assert!(hi / lo > 1.005 && hi / lo < 1.5, "{lo} {hi}");
    // Frames show it: the first frames of `awb` differ in brightness from
    // the later ones.
    let s = Scene::named_with_size("point/awb", 207, 320, 240).unwrap();
    let mean =
        |i: usize| frame(&s, i).iter().map(|&v| v as f32).sum::<f32>() / (320.0 * 240.0 * 4.0);
    assert!((mean(0) - mean(60)).abs() > 5.0, "{} {}", mean(0), mean(60));
}

#[test]
fn fifteen_fps_is_the_same_motion_over_half_the_frames() {
    let fast =
        Scene::named_with_size("point/dim-h264", 208, 320, 240).unwrap_or_else(|e| panic!("{e}"));
    let mut c = SceneConfig::named("point/dim-h264").unwrap();
    c.fps = 30.0;
    c.h264_kbps = None;
    c.width = 320;
    c.tape_size = 16.0;
    let slow = Scene::with_config("point/dim-h264", 208, c).unwrap();
    assert_eq!(fast.fps(), 15.0);
    assert!(
        (fast.len() as f32 - 0.5 * slow.len() as f32).abs() <= 1.0,
        "{} {}",
        fast.len(),
        slow.len()
    );
    for i in (0..fast.len()).step_by(7) {
        let (a, b) = (
            fast.path().position(i as f32),
            slow.path().position(2.0 * i as f32),
        );
        assert!((a.0 - b.0).abs() < 1e-3 && (a.1 - b.1).abs() < 1e-3, "{i}");
    }
}

#[test]
fn facing_scenes_are_deterministic_in_any_order() {
    for name in ["point/red", "wave/dim-h264"] {
        let a = Scene::named_with_size(name, 209, 320, 240).unwrap();
        let b = Scene::named_with_size(name, 209, 320, 240).unwrap();
        let late = frame(&a, 25);
        let _ = frame(&b, 3);
        assert_eq!(frame(&b, 25), late, "{name}");
        assert_eq!(frame(&a, 25), late, "{name}: again");
        // Back to an earlier frame, then forward again.
        let early = frame(&a, 4);
        assert_eq!(frame(&b.clone(), 4), early, "{name}");
        assert_eq!(frame(&a, 25), late, "{name}: after going back");
        let c = Scene::named_with_size(name, 210, 320, 240).unwrap();
        assert_ne!(frame(&c, 25), late, "{name}");
    }
}

/// PSNR in dB between two RGBA frames (colour channels).
fn psnr(a: &[u8], b: &[u8]) -> f32 {
    let (mut se, mut n) = (0.0f64, 0.0f64);
    for (p, q) in a.chunks_exact(4).zip(b.chunks_exact(4)) {
        for k in 0..3 {
            let d = p[k] as f64 - q[k] as f64;
            se += d * d;
            n += 1.0;
        }
    }
    (10.0 * (255.0f64 * 255.0 / (se / n)).log10()) as f32
}

#[test]
fn h264_round_trips_at_its_bitrate() {
    // The look as it is: the bitrate over the clip is the one asked for.
    let name = "point/dim-h264";
    let s = Scene::named_with_size(name, 201, 640, 480).unwrap();
    let frames = s.len().min(150);
    let bytes = s.h264_bytes(frames).unwrap().unwrap();
    let kbps = bytes as f32 * 8.0 / (frames as f32 / s.fps()) / 1000.0;
    assert!((kbps / 600.0 - 1.0).abs() < 0.25, "{kbps} kbit/s");
    // Without the sensor's noise, what the codec loses: PSNR against the
    // frames before it.
    let raw = noiseless(name, 201);
    let mut c = *raw.config();
    c.h264_kbps = Some(600);
    let coded = Scene::with_config(name, 201, c).unwrap();
    let mut psnrs = Vec::new();
    for i in 0..frames {
        let f = frame(&coded, i);
        assert!(f.chunks_exact(4).all(|p| p[3] == 255));
        if i % 10 == 0 {
            psnrs.push(psnr(&f, &frame(&raw, i)));
        }
    }
    let mean = psnrs.iter().sum::<f32>() / psnrs.len() as f32;
    assert!(mean > 30.0 && mean < 50.0, "PSNR {psnrs:?}");
    // The truth does not depend on the codec.
    assert_eq!(coded.truth(40), raw.truth(40));
}

#[test]
fn mjpeg_round_trips_at_webcam_quality() {
    let s = Scene::named_with_size("point/mjpeg", 201, 640, 480).unwrap();
    let mut c = *s.config();
    c.jpeg_quality = None;
    let raw = Scene::with_config("point/mjpeg", 201, c).unwrap();
    let p = psnr(&frame(&s, 30), &frame(&raw, 30));
    assert!(p > 30.0 && p < 50.0, "{p}");
}

#[test]
fn two_markers_on_the_facing_stage() {
    for (name, seed) in [
        ("click/red", 201u64),
        ("lookalike/cool", 202),
        ("pointing/dim-h264", 3),
    ] {
        let h = HandScene::named_with_size(name, seed, 640, 480).unwrap();
        let mut rgba = vec![0u8; 640 * 480 * 4];
        let mut blue = 0;
        for i in (0..h.len()).step_by(6) {
            h.render_mut(i, &mut rgba).unwrap();
            if let Some((x, y)) = h.thumb_truth(i) {
                assert_eq!(h.label_at(i, x, y), Label::ThumbTape, "{name} {i}");
                let k = (y.round() as usize * 640 + x.round() as usize) * 4;
                if rgba[k + 2] as i32 > rgba[k] as i32 + 30 {
                    blue += 1;
                }
            }
            if let Some((x, y)) = h.index_truth(i) {
                assert_eq!(h.label_at(i, x, y), Label::Tape, "{name} {i}");
            }
        }
        assert!(blue > h.len() / 12, "{name}: {blue}");
        assert_eq!(
            h.lookalike_box().is_some(),
            name.starts_with("lookalike") || name.ends_with("red")
        );
    }
    let h = HandScene::named_with_size("pointing/dim-h264", 3, 640, 480).unwrap();
    assert_eq!(h.fps(), 15.0);
}

#[test]
fn desk_labels_come_from_the_geometry() {
    let s = Scene::named("distractor", 11).unwrap();
    let (x, y) = s.truth(0).unwrap();
    assert_eq!(s.label_at(0, x, y), Label::Tape);
    let d = s.distractor_box().unwrap();
    let (cx, cy) = d.center();
    assert_eq!(s.label_at(0, cx, cy), Label::Lookalike);
    assert_eq!(s.label_at(0, 1.0, 1.0), Label::Desk);
    let p = s.path().position(0.0);
    let (dx, dy) = (p.0 - x, p.1 - y);
    // Along the finger, past the tape: skin.
    assert_eq!(
        s.label_at(0, x - 3.0 * dx / 0.75, y - 3.0 * dy / 0.75),
        Label::Tape
    );
    assert_eq!(s.label_at(0, x - 20.0 * dx, y - 20.0 * dy), Label::Hand);
}
