//! The hand tracker on single- and two-marker scenes.

#![allow(clippy::disallowed_methods)] // tests run natively only

use finger_mouse::tracking::{HandConfig, HandTracker, MarkerColor, Tracker};
use finger_mouse::{Frame, Rect};
use finger_mouse_scenes::{HandScene, Scene};

fn rgba_for(w: u32, h: u32) -> Vec<u8> {
    vec![0u8; (w * h * 4) as usize]
}

/// Only `region` of the `w`-wide frame `px`, the rest a fixed grey.
fn only(px: &[u8], w: u32, region: Rect) -> Vec<u8> {
    let mut partial = vec![0x55u8; px.len()];
    for y in region.y..region.y + region.height as i32 {
        let row = (y as usize * w as usize + region.x as usize) * 4;
        let len = region.width as usize * 4;
        partial[row..row + len].copy_from_slice(&px[row..row + len]);
    }
    partial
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
    }
}

#[test]
fn track_reads_only_the_next_region() {
    for (name, thumb_box) in [("click/clean", false), ("occlusion/blur", true)] {
        let s = HandScene::named(name, 2).unwrap();
        let (w, h) = (s.width(), s.height());
        let mut px = rgba_for(w, h);
        s.render_mut(0, &mut px).unwrap();
        let first = Frame::new(&px, w, h).unwrap();
        let thumb = thumb_box.then(|| s.thumb_box());
        let config = HandConfig::default();
        let mut hand = HandTracker::new(&first, s.initial_box(), thumb, config).unwrap();
        let mut twin = hand.clone();
        let mut partial_frames = 0;
        for i in 1..s.len() {
            s.render_mut(i, &mut px).unwrap();
            let region = twin.next_region();
            partial_frames += (region != Rect::new(0, 0, w, h)) as usize;
            let part = only(&px, w, region);
            let e = hand.track(&Frame::new(&px, w, h).unwrap()).unwrap();
            let t = twin.track(&Frame::new(&part, w, h).unwrap()).unwrap();
            assert_eq!(e, t, "{name} frame {i}");
        }
        assert!(partial_frames > s.len() / 2, "{name}: {partial_frames}");
    }
    // No thumb in view: the whole frame only before the finder's frames.
    let s = Scene::named("518", 1).unwrap();
    let (w, h) = (s.width(), s.height());
    let mut px = rgba_for(w, h);
    s.render_mut(0, &mut px).unwrap();
    let f = Frame::new(&px, w, h).unwrap();
    let mut hand = HandTracker::new(&f, s.initial_box(), None, HandConfig::default()).unwrap();
    let whole = (1..33)
        .filter(|_| {
            hand.track(&f).unwrap();
            hand.next_region() == Rect::new(0, 0, w, h)
        })
        .count();
    assert_eq!(whole, 4, "one frame in 8");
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
        .with_thumb_tape(finger_mouse_scenes::GREEN_TAPE);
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

#[test]
fn a_pinch_shows_in_the_estimate_even_when_one_tape_covers_the_other() {
    // On every pressed frame the tips are within 1.5 times the markers'
    // mean size along the line between them of each other (a tape partly
    // covered by the other measures only what shows of it), or one is
    // hidden behind the other; on no frame where the tapes are more than
    // two tape widths apart.
    for (name, seed) in [
        ("occlusion/clean", 1),
        ("occlusion/clean", 2),
        ("click/clean", 1),
    ] {
        let s = HandScene::named(name, seed).unwrap();
        let (w, h) = (s.width(), s.height());
        let mut px = rgba_for(w, h);
        s.render_mut(0, &mut px).unwrap();
        let f = Frame::new(&px, w, h).unwrap();
        let mut hand = HandTracker::new(&f, s.initial_box(), None, HandConfig::default()).unwrap();
        let (mut pressed, mut shown, mut open_shown) = (0, 0, 0);
        for i in 1..s.len() {
            s.render_mut(i, &mut px).unwrap();
            let e = hand.track(&Frame::new(&px, w, h).unwrap()).unwrap();
            let size = 0.5 * (e.index_size + e.thumb_size);
            let close = e.tip_distance().is_some_and(|d| d <= 1.5 * size);
            let pinch = close || e.one_covers_the_other();
            if s.pressed(i) {
                pressed += 1;
                shown += pinch as usize;
            } else {
                let (a, b) = (s.index_tip(i).unwrap(), s.thumb_tip(i).unwrap());
                let apart = (a.0 - b.0).hypot(a.1 - b.1) > 2.0 * s.tape_size();
                open_shown += (pinch && apart) as usize;
            }
        }
        assert_eq!(shown, pressed, "{name}/{seed}");
        assert_eq!(open_shown, 0, "{name}/{seed}");
    }
}

/// A `w × h` frame of skin with two taped tips: `tapes` of (centre, the
/// unit vector of its long side, colour), each a rectangle 24 × 12 px,
/// anti-aliased (4 × 4 samples a pixel).
fn two_tapes(w: u32, h: u32, tapes: [(glam::Vec2, glam::Vec2, [u8; 3]); 2]) -> Vec<u8> {
    const SKIN: [f32; 3] = [205.0, 150.0, 125.0];
    let mut px = Vec::with_capacity((w * h * 4) as usize);
    for y in 0..h {
        for x in 0..w {
            let mut c = SKIN;
            for (centre, along, rgb) in tapes {
                let across = glam::Vec2::new(-along.y, along.x);
                let mut inside = 0.0;
                for k in 0..16 {
                    let q = glam::Vec2::new(
                        x as f32 - 0.375 + 0.25 * (k % 4) as f32,
                        y as f32 - 0.375 + 0.25 * (k / 4) as f32,
                    ) - centre;
                    inside +=
                        (q.dot(along).abs() <= 12.0 && q.dot(across).abs() <= 6.0) as u8 as f32;
                }
                for (ch, t) in c.iter_mut().zip(rgb) {
                    *ch += (t as f32 - *ch) * inside / 16.0;
                }
            }
            px.extend(c.map(|v| v.round() as u8));
            px.push(255);
        }
    }
    px
}

#[test]
fn the_same_touch_reads_the_same_at_every_angle() {
    // Two tapes 24 × 12 px side by side, the thumb's coming in along their
    // short sides' normal until they touch (their centres 12 px apart),
    // both turned by 0° to 90°. The windows are the tapes' bounding boxes
    // and 2 px round them in the first frame (as the marker finder makes
    // them), which grow on the diagonal: the distance over the windows'
    // widths reads 0.39 to 0.73; over the tapes' sizes along the line
    // between them it reads 1 at every angle (issue 28).
    let (w, h) = (160u32, 120u32);
    let mut by_window = Vec::new();
    for degrees in [0.0f32, 30.0, 45.0, 60.0, 90.0] {
        let along = glam::Vec2::from_angle(degrees.to_radians());
        let normal = glam::Vec2::new(-along.y, along.x);
        let centre = glam::Vec2::new(80.0, 50.0);
        let frame = |gap: f32| {
            two_tapes(
                w,
                h,
                [
                    (centre, along, [200, 25, 35]),
                    (centre + normal * (12.0 + gap), along, [30, 72, 190]),
                ],
            )
        };
        let bw = (24.0 * along.x.abs() + 12.0 * along.y.abs()).ceil() as u32 + 4;
        let bh = (24.0 * along.y.abs() + 12.0 * along.x.abs()).ceil() as u32 + 4;
        let bounding = |c: glam::Vec2| Rect::centered(c.x, c.y, bw, bh);
        let first = frame(30.0);
        let f = Frame::new(&first, w, h).unwrap();
        let thumb_box = bounding(centre + normal * 42.0);
        let mut hand =
            HandTracker::new(&f, bounding(centre), Some(thumb_box), HandConfig::default()).unwrap();
        // In over 10 frames, then held for 5.
        let mut e = hand.last();
        for k in 1..=15 {
            let px = frame(30.0 * (1.0 - k as f32 / 10.0).max(0.0));
            e = hand.track(&Frame::new(&px, w, h).unwrap()).unwrap();
        }
        let d = e.tip_distance().expect("both seen");
        assert!((d - 12.0).abs() < 0.5, "{degrees}°: {d}");
        let ratio = d / (0.5 * (e.index_size + e.thumb_size));
        assert!((ratio - 1.0).abs() < 0.05, "{degrees}°: {ratio} ({e:?})");
        let windows =
            [hand.index_tracker(), hand.thumb_tracker().unwrap()].map(|t| t.window_size().0 as f32);
        by_window.push(d / (0.5 * (windows[0] + windows[1])));
    }
    let (lo, hi) = by_window
        .iter()
        .fold((f32::INFINITY, 0.0f32), |(l, u), &r| (l.min(r), u.max(r)));
    assert!(
        hi > 1.4 * lo,
        "the windows' widths do change with the angle: {by_window:?}"
    );
}
