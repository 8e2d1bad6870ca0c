//! The hand tracker on single- and two-marker scenes.

#![allow(clippy::disallowed_methods)] // tests run natively only

use super::*;
use crate::frame::{Frame, Rect};
use crate::scenes::{HandScene, Scene};
use crate::tracking::{MarkerColor, Tracker};

fn rgba_for(w: u32, h: u32) -> Vec<u8> {
    vec![0u8; (w * h * 4) as usize]
}

#[test]
fn without_a_thumb_the_index_tracks_as_tracker_does_bit_for_bit() {
    for name in ["518", "distractor", "exit-reenter", "blur-fast"] {
        let s = Scene::named(name, 2).unwrap();
        let (w, h) = (s.width(), s.height());
        let mut px = rgba_for(w, h);
        s.render_mut(0, &mut px).unwrap();
        let first = Frame::new(&px, w, h).unwrap();
        let config = HandConfig::default();
        let mut alone = Tracker::new(&first, s.initial_box(), config.index).unwrap();
        let mut hand = HandTracker::new(&first, s.initial_box(), None, config).unwrap();
        for i in 1..s.len() {
            s.render_mut(i, &mut px).unwrap();
            let f = Frame::new(&px, w, h).unwrap();
            let a = alone.track(&f).unwrap();
            let e = hand.track(&f).unwrap();
            assert_eq!(a, e.index, "{name} frame {i}");
            assert_eq!(
                e.thumb, None,
                "{name} frame {i}: no blue in a one-marker scene"
            );
        }
        assert_eq!(hand.next_region(), Rect::new(0, 0, w, h));
    }
}

/// Mean error of both tips over the frames where each is seen and tracked
/// (not lost), the frames where a seen tip is reported lost, and the
/// frames where a tip reported seen is nearer the other's truth (a swap).
fn run(s: &HandScene, thumb_box: bool) -> ([f32; 2], [usize; 2], usize) {
    let (w, h) = (s.width(), s.height());
    let mut px = rgba_for(w, h);
    s.render_mut(0, &mut px).unwrap();
    let first = Frame::new(&px, w, h).unwrap();
    let thumb = thumb_box.then(|| s.thumb_box());
    let mut hand = HandTracker::new(&first, s.initial_box(), thumb, HandConfig::default()).unwrap();
    let (mut err, mut n, mut lost, mut swaps) = ([0.0f32; 2], [0usize; 2], [0usize; 2], 0);
    let dist = |a: (f32, f32), b: (f32, f32)| (a.0 - b.0).hypot(a.1 - b.1);
    for i in 1..s.len() {
        s.render_mut(i, &mut px).unwrap();
        let e = hand.track(&Frame::new(&px, w, h).unwrap()).unwrap();
        let estimates = [Some(e.index), e.thumb];
        let truths = [s.index_truth(i), s.thumb_truth(i)];
        let tips = [s.index_tip(i).unwrap(), s.thumb_tip(i).unwrap()];
        for k in 0..2 {
            let (Some(est), Some(truth)) = (estimates[k], truths[k]) else {
                continue;
            };
            if est.lost {
                lost[k] += 1;
                continue;
            }
            let p = (est.x, est.y);
            err[k] += dist(p, truth);
            n[k] += 1;
            if dist(p, tips[1 - k]) < 0.5 * dist(p, truth) {
                swaps += 1;
            }
        }
    }
    (
        [err[0] / n[0] as f32, err[1] / n[1].max(1) as f32],
        lost,
        swaps,
    )
}

#[test]
fn both_tips_are_tracked_through_clicks_and_drags() {
    for name in ["click/clean", "drag/clean"] {
        for seed in 1..=2 {
            let s = HandScene::named(name, seed).unwrap();
            let (err, lost, swaps) = run(&s, true);
            assert!(err[0] < 2.0 && err[1] < 2.5, "{name}/{seed}: {err:?}");
            assert!(lost[0] + lost[1] < s.len() / 50, "{name}/{seed}: {lost:?}");
            assert_eq!(swaps, 0, "{name}/{seed}");
        }
    }
}

#[test]
fn the_thumb_is_found_by_its_colour_and_survives_occlusion() {
    for seed in 1..=2 {
        let s = HandScene::named("occlusion/clean", seed).unwrap();
        let (err, _, swaps) = run(&s, false);
        assert!(err[0] < 2.5 && err[1] < 3.0, "{seed}: {err:?}");
        assert_eq!(swaps, 0, "{seed}");
    }
}

#[test]
fn a_green_thumb_is_found_with_the_green_preset() {
    let s = HandScene::named("click/clean", 3)
        .unwrap()
        .with_thumb_tape(crate::scenes::GREEN_TAPE);
    let (w, h) = (s.width(), s.height());
    let mut px = rgba_for(w, h);
    s.render_mut(0, &mut px).unwrap();
    let f = Frame::new(&px, w, h).unwrap();
    let blue = HandTracker::new(&f, s.initial_box(), None, HandConfig::default()).unwrap();
    assert!(blue.thumb_tracker().is_none());
    let config = HandConfig {
        thumb_color: MarkerColor::GREEN,
        ..HandConfig::default()
    };
    let green = HandTracker::new(&f, s.initial_box(), None, config).unwrap();
    let e = green.last();
    let (tx, ty) = s.thumb_truth(0).unwrap();
    let t = e.thumb.unwrap();
    assert!((t.x - tx).hypot(t.y - ty) < 3.0, "{t:?} vs ({tx}, {ty})");
    assert!(e.thumb_size >= s.tape_size());
}

#[test]
fn a_frame_of_another_size_is_an_error_and_changes_nothing() {
    let s = HandScene::named("click/clean", 1).unwrap();
    let (w, h) = (s.width(), s.height());
    let mut px = rgba_for(w, h);
    s.render_mut(0, &mut px).unwrap();
    let f = Frame::new(&px, w, h).unwrap();
    let mut hand = HandTracker::new(
        &f,
        s.initial_box(),
        Some(s.thumb_box()),
        HandConfig::default(),
    )
    .unwrap();
    let before = hand.last();
    let small = rgba_for(64, 48);
    assert!(hand.track(&Frame::new(&small, 64, 48).unwrap()).is_err());
    assert_eq!(hand.last(), before);
    let bad = HandConfig {
        keep_apart: -1.0,
        ..HandConfig::default()
    };
    assert!(HandTracker::new(&f, s.initial_box(), None, bad).is_err());
    assert_eq!(hand.next_region(), Rect::new(0, 0, w, h)); // the first frame
    hand.track(&f).unwrap();
    let region = hand.next_region();
    assert!(region.width < w && region.height < h, "{region:?}");
}
