//! The gestures' tests, on constructed sequences of both markers.
#![allow(clippy::disallowed_methods)] // tests run natively only

use super::test_support::{DT, Rng, SCALE, close, dwell};
use super::{
    ClickSource, GestureConfig, GesturePhase, GestureState, Gestures, HandTips, Pointer,
    PointerConfig,
};

/// Marker size in the tests, camera px.
const SIZE: f32 = 20.0;

/// A hand: the index tip at `(x, y)`, the thumb `gap` marker sizes to its
/// right.
fn hand(x: f32, y: f32, gap: f32) -> HandTips {
    HandTips {
        index: Some((x, y)),
        thumb: Some((x + gap * SIZE, y)),
        index_size: SIZE,
        thumb_size: SIZE,
    }
}

/// Runs `frames` through new gestures and a pointer (default settings but no
/// one-euro filter when `exact`), returning every state.
fn run(
    frames: &[HandTips],
    exact: bool,
    edit: impl FnOnce(&mut GestureConfig, &mut PointerConfig),
) -> (Vec<GestureState>, Pointer) {
    let mut gc = GestureConfig::default();
    let mut pc = PointerConfig::default();
    if exact {
        pc.one_euro = None;
    }
    edit(&mut gc, &mut pc);
    let mut pointer = Pointer::new(pc).unwrap();
    let mut g = Gestures::new(gc).unwrap();
    let states = frames
        .iter()
        .enumerate()
        .map(|(i, &f)| g.update(&mut pointer, f, i as f64 * DT))
        .collect();
    (states, pointer)
}

/// A pinch at `(x, y)`: `open` frames apart, the index closing on the thumb
/// over 4 frames (it moves, as it does when fingers pinch), `held` frames
/// pinched with the hand moved by `path(k)`, then opening over 4 frames and
/// `open` frames apart again.
fn pinch(
    x: f32,
    y: f32,
    open: usize,
    held: usize,
    path: impl Fn(usize) -> (f32, f32),
) -> Vec<HandTips> {
    let mut v = vec![hand(x, y, 3.0); open];
    // Closing: the index moves right towards the thumb, the gap shrinks.
    for k in 1..=4 {
        let g = 3.0 - 0.6 * k as f32; // 2.4 … 0.6
        v.push(hand(x + (3.0 - g) * SIZE * 0.5, y, g));
    }
    let pinched_x = x + 1.2 * SIZE;
    for k in 0..held {
        let (dx, dy) = path(k);
        v.push(hand(pinched_x + dx, y + dy, 0.6));
    }
    let (dx, dy) = if held > 0 { path(held - 1) } else { (0.0, 0.0) };
    for k in (0..4).rev() {
        let g = 3.0 - 0.6 * k as f32;
        v.push(hand(x + dx + (3.0 - g) * SIZE * 0.5, y + dy, g));
    }
    v.extend(vec![hand(x + dx, y + dy, 3.0); open]);
    v
}

fn count(states: &[GestureState], f: impl Fn(&GestureState) -> bool) -> usize {
    states.iter().filter(|s| f(s)).count()
}

#[test]
fn a_quick_pinch_is_one_click_where_the_cursor_was_aimed() {
    // The hand moves to (300, 200), then pinches for 3 frames.
    let mut frames: Vec<HandTips> = (0..10)
        .map(|i| hand(250.0 + 5.0 * i as f32, 200.0, 3.0))
        .collect();
    frames.extend(pinch(300.0, 200.0, 5, 3, |_| (0.0, 0.0)));
    let (states, _) = run(&frames, false, |_, _| {});
    let aimed = states[14];
    let clicks: Vec<_> = states.iter().filter(|s| s.press || s.release).collect();
    assert_eq!(clicks.len(), 1);
    assert!(clicks[0].click());
    // The cursor did not move from the moment the markers closed in.
    let frozen_from = 15;
    for s in &states[frozen_from..] {
        assert_eq!(
            (s.pointer.x, s.pointer.y),
            (aimed.pointer.x, aimed.pointer.y)
        );
    }
    assert!(states[frozen_from].frozen);
    assert!(count(&states, |s| s.pinched()) >= 3);
    assert_eq!(count(&states, |s| s.scroll_dy != 0.0), 0);
    // Unfrozen once open again.
    assert!(!states.last().unwrap().frozen);
}

#[test]
fn a_pinch_moved_is_a_drag_from_the_aimed_point_over_the_whole_motion() {
    // Pinched, the hand moves 100 px right and 40 down over 20 frames,
    // holds for 5, and lets go.
    let path = |k: usize| {
        let f = (k as f32 / 19.0).min(1.0);
        (100.0 * f, 40.0 * f)
    };
    let frames = pinch(300.0, 200.0, 5, 25, path);
    let (states, _) = run(&frames, true, |_, _| {});
    let start = (states[4].pointer.x, states[4].pointer.y);
    let presses: Vec<_> = states.iter().enumerate().filter(|(_, s)| s.press).collect();
    let releases: Vec<_> = states
        .iter()
        .enumerate()
        .filter(|(_, s)| s.release)
        .collect();
    assert_eq!((presses.len(), releases.len()), (1, 1));
    let (pi, p) = presses[0];
    let (ri, r) = releases[0];
    assert!(!p.click() && pi < ri);
    assert_eq!((p.pointer.x, p.pointer.y), start, "pressed where aimed");
    assert!(
        states[pi + 1..ri]
            .iter()
            .all(|s| s.button && s.phase == GesturePhase::Drag)
    );
    // The drag covers the hand's motion: 100 × 40 camera px.
    let (dx, dy) = (r.pointer.x - start.0, r.pointer.y - start.1);
    assert!(
        close(dx, 100.0 * SCALE, 1e-3) && close(dy, 40.0 * SCALE, 1e-3),
        "{dx} {dy}"
    );
    // No jump: no update moves the cursor more than the largest hand step.
    let step = 100.0 / 19.0 * SCALE * 2.0;
    for w in states.windows(2) {
        let d = ((w[1].pointer.x - w[0].pointer.x).powi(2)
            + (w[1].pointer.y - w[0].pointer.y).powi(2))
        .sqrt();
        assert!(d <= 2.0 * step, "{d}");
    }
    // After the release the cursor holds while the fingers open.
    assert!(
        states[ri..]
            .iter()
            .take(3)
            .all(|s| s.pointer.x == r.pointer.x)
    );
}

#[test]
fn a_pinch_held_then_moved_scrolls_and_never_presses() {
    // Held still for 12 frames (480 ms), then 60 px down over 15 frames.
    let path = |k: usize| {
        (
            0.0,
            if k < 12 {
                0.0
            } else {
                4.0 * (k - 11).min(15) as f32
            },
        )
    };
    let frames = pinch(300.0, 200.0, 5, 30, path);
    for gain in [1.0f32, -2.5] {
        let (states, _) = run(&frames, true, |g, _| g.scroll_gain = gain);
        assert_eq!(count(&states, |s| s.press || s.release || s.button), 0);
        assert!(count(&states, |s| s.phase == GesturePhase::Scroll) >= 15);
        let dy: f32 = states.iter().map(|s| s.scroll_dy).sum();
        let wheel: f32 = states.iter().map(|s| s.wheel_dy).sum();
        assert!(close(dy, 60.0, 1e-3), "{dy}");
        assert!(close(wheel, 60.0 * SCALE * gain, 1e-2), "{wheel}");
        // The cursor stays where it was aimed.
        let at = states[4].pointer;
        assert!(
            states
                .iter()
                .skip(5)
                .take(40)
                .all(|s| (s.pointer.x, s.pointer.y) == (at.x, at.y))
        );
    }
    // Moved at once, the same pinch is a drag.
    let frames = pinch(300.0, 200.0, 5, 30, |k| (0.0, 4.0 * k.min(15) as f32));
    let (states, _) = run(&frames, true, |_, _| {});
    assert_eq!(count(&states, |s| s.press), 1);
    assert_eq!(count(&states, |s| s.scroll_dy != 0.0), 0);
}

#[test]
fn a_pinch_held_then_moved_sideways_is_a_drag() {
    // Held still for 12 frames (480 ms), then 60 px right, or up and right
    // at 45°: only a move nearly straight up or down scrolls.
    for (sx, sy) in [(4.0, 0.0), (3.0, -3.0)] {
        let path = |k: usize| {
            let f = k.saturating_sub(11).min(15) as f32;
            (sx * f, sy * f)
        };
        let frames = pinch(300.0, 200.0, 5, 30, path);
        let (states, _) = run(&frames, true, |_, _| {});
        assert_eq!(count(&states, |s| s.press), 1, "{sx},{sy}");
        assert_eq!(count(&states, |s| s.release), 1);
        assert_eq!(count(&states, |s| s.phase == GesturePhase::Scroll), 0);
        assert_eq!(count(&states, |s| s.scroll_dy != 0.0), 0);
        // The drag covers the whole move, from the aimed point.
        let press = states.iter().find(|s| s.press).unwrap().pointer;
        let release = states.iter().find(|s| s.release).unwrap().pointer;
        let want = (15.0 * sx * SCALE, 15.0 * sy * SCALE);
        let got = (release.x - press.x, release.y - press.y);
        assert!(
            close(got.0, want.0, 1.0) && close(got.1, want.1, 1.0),
            "{got:?}"
        );
    }
}

#[test]
fn a_pinch_held_long_and_released_unmoved_is_a_click() {
    // Held still for 30 frames (1.2 s, well past scrollHoldMs), then let
    // go: a mouse button held and released clicks too.
    let frames = pinch(300.0, 200.0, 5, 30, |_| (0.0, 0.0));
    let (states, _) = run(&frames, true, |_, _| {});
    let presses: Vec<_> = states.iter().filter(|s| s.press).collect();
    assert_eq!(presses.len(), 1);
    assert!(presses[0].click());
    assert_eq!(count(&states, |s| s.phase == GesturePhase::Scroll), 0);
}

#[test]
fn tips_shifting_against_each_other_are_no_drag() {
    // Pinched, the index slides up and the thumb down by 0.45 sizes each
    // (one marker sliding over the other, the hand still): each tip moves
    // more than dragStart, together they do not.
    let mut frames = pinch(300.0, 200.0, 5, 0, |_| (0.0, 0.0));
    let tail = frames.split_off(5 + 4);
    let (x, y) = (300.0 + 1.2 * SIZE, 200.0);
    for k in 0..20 {
        let d = 0.45 * SIZE * (k as f32 / 9.0).min(1.0);
        let mut t = hand(x, y - d, 0.6);
        t.thumb = Some((x + 0.6 * SIZE, y + d));
        frames.push(t);
    }
    frames.extend(tail);
    let (states, _) = run(&frames, true, |_, _| {});
    let presses: Vec<_> = states.iter().filter(|s| s.press).collect();
    assert_eq!(presses.len(), 1);
    assert!(presses[0].click(), "a click, not a drag");
    assert_eq!(count(&states, |s| s.button), 0);
}

#[test]
fn a_near_miss_presses_nothing_and_frees_the_cursor() {
    // The tips come to 1.9 sizes (inside the freeze ratio, outside the
    // pinch) and stay there for 2 s.
    let mut frames = vec![hand(300.0, 200.0, 3.0); 5];
    frames.extend((0..50).map(|i| hand(300.0 + i as f32, 200.0, 1.9)));
    let (states, _) = run(&frames, true, |_, _| {});
    assert_eq!(count(&states, |s| s.press || s.release || s.pinched()), 0);
    // Frozen for at most freezeMaxMs (400 ms = 10 frames), then moving.
    let frozen = count(&states, |s| s.frozen);
    assert!((1..=11).contains(&frozen), "{frozen}");
    assert!(states.last().unwrap().pointer.moved);
}

#[test]
fn losing_a_marker_releases_a_drag_once_and_short_losses_are_bridged() {
    let path = |k: usize| (5.0 * k.min(10) as f32, 0.0);
    let base = pinch(300.0, 200.0, 5, 30, path);
    // Thumb hidden for 3 frames (lostFrames 3 here) in the drag: bridged.
    let lost3 = |g: &mut GestureConfig, _: &mut PointerConfig| g.lost_frames = 3;
    let mut short = base.clone();
    for f in &mut short[22..25] {
        f.thumb = None;
    }
    let (states, _) = run(&short, true, lost3);
    assert_eq!(
        (count(&states, |s| s.press), count(&states, |s| s.release)),
        (1, 1)
    );
    assert!(states[22..25].iter().all(|s| s.button));
    for lose in ["thumb", "index"] {
        let mut long = base.clone();
        for f in &mut long[22..] {
            if lose == "thumb" {
                f.thumb = None;
            } else {
                f.index = None;
            }
        }
        let (states, _) = run(&long, true, lost3);
        let r: Vec<_> = (0..states.len()).filter(|&i| states[i].release).collect();
        assert_eq!(r, [25], "{lose}: released on the 4th missing frame");
        assert_eq!(count(&states, |s| s.press), 1);
        assert!(!states.last().unwrap().button);
        assert!(!states.last().unwrap().frozen);
    }
    // The index alone keeps pointing.
    let alone: Vec<_> = (0..10)
        .map(|i| HandTips {
            thumb: None,
            ..hand(300.0 + 5.0 * i as f32, 200.0, 0.0)
        })
        .collect();
    let (states, _) = run(&alone, true, |_, _| {});
    assert!(states.last().unwrap().pointer.x > states[0].pointer.x);
    assert_eq!(count(&states, |s| s.frozen || s.pinched()), 0);
}

#[test]
fn the_click_source_picks_dwell_pinch_or_both() {
    // Held still for 2 s (a dwell), then a quick pinch.
    let mut frames = vec![hand(300.0, 200.0, 3.0); 50];
    frames.extend(pinch(300.0, 200.0, 2, 3, |_| (0.0, 0.0)));
    let cases = [
        (ClickSource::Dwell, 1, 0),
        (ClickSource::Pinch, 0, 1),
        (ClickSource::Both, 1, 1),
    ];
    for (source, dwells, pinches) in cases {
        let (states, _) = run(&frames, true, |g, p| {
            g.clicks = source;
            p.dwell = Some(dwell(1000.0, 500.0, 0.0));
        });
        assert_eq!(count(&states, |s| s.pointer.click), dwells, "{source:?}");
        assert_eq!(count(&states, |s| s.click()), pinches, "{source:?}");
    }
}

#[test]
fn pausing_releases_a_drag() {
    let frames = pinch(300.0, 200.0, 5, 30, |k| (5.0 * k.min(10) as f32, 0.0));
    let mut pointer = Pointer::new(PointerConfig::default()).unwrap();
    let mut g = Gestures::new(GestureConfig::default()).unwrap();
    let mut released = 0;
    for (i, &f) in frames.iter().enumerate() {
        if i == 20 {
            assert!(g.button());
            pointer.pause();
        }
        released += g.update(&mut pointer, f, i as f64 * DT).release as u32;
    }
    assert_eq!((released, g.button()), (1, false));
}

#[test]
fn the_button_is_never_stuck_and_nothing_panics_on_wild_input() {
    let wild = [f32::NAN, f32::INFINITY, -1e30, 0.0, 5.0, 300.0];
    let mut rng = Rng(7);
    let mut pick = |n: usize| (((rng.next() + 1.0) * 0.5 * n as f32) as usize).min(n - 1);
    let mut pointer = Pointer::new(PointerConfig::default()).unwrap();
    let mut g = Gestures::new(GestureConfig::default()).unwrap();
    let mut down = false;
    let mut t = 0.0;
    for i in 0..20_000 {
        let gap = [0.2f32, 0.8, 1.5, 2.0, 3.0][pick(5)];
        let mut f = hand(300.0 + pick(40) as f32, 200.0 + pick(40) as f32, gap);
        match pick(8) {
            0 => f.thumb = None,
            1 => f.index = None,
            2 => f.index_size = wild[pick(6)],
            3 => f.thumb = Some((wild[pick(6)], wild[pick(6)])),
            _ => {}
        }
        t = if i % 97 == 0 {
            [f64::NAN, -1e9, 1e12][pick(3)]
        } else {
            t + 33.0
        };
        let s = g.update(&mut pointer, f, t);
        if s.press {
            assert!(!down, "{i}: a press while the button is down");
            down = true;
        }
        if s.release {
            assert!(down, "{i}: a release with the button up");
            down = false;
        }
        assert_eq!(down, s.button, "{i}");
        assert!(s.scroll_dy.is_finite() && s.wheel_dy.is_finite());
        assert!(s.pointer.x.is_finite() && s.pointer.y.is_finite());
    }
}

#[test]
fn a_frozen_pointer_holds_and_resumes_without_a_jump() {
    let pc = PointerConfig {
        one_euro: None,
        ..PointerConfig::default()
    };
    let mut p = Pointer::new(pc).unwrap();
    p.update(Some((100.0, 100.0)), 0.0);
    p.set_frozen(true);
    for i in 1..=5 {
        let s = p.update(Some((100.0 + 10.0 * i as f32, 100.0)), i as f64 * DT);
        assert!(!s.moved);
    }
    p.set_frozen(false);
    let x0 = p.position().0;
    // The first tip after unfreezing starts afresh: no jump by the 50 px
    // moved while frozen; the next moves by its own displacement.
    let s = p.update(Some((152.0, 100.0)), 6.0 * DT);
    assert_eq!(s.x, x0);
    let s = p.update(Some((154.0, 100.0)), 7.0 * DT);
    assert!(close(s.x - x0, 2.0 * SCALE, 1e-3), "{}", s.x - x0);
    p.nudge(-10.0, 5.0);
    assert!(close(p.position().0 - s.x, -10.0 * SCALE, 1e-3));
    assert!(close(p.position().1 - s.y, 5.0 * SCALE, 1e-3));
}

#[test]
fn with_both_ways_a_pinch_held_at_rest_is_no_dwell_click() {
    // Resting shorter than the dwell, then a pinch held still longer than
    // it (the cursor frozen, so still), then opened: the dwell starts over
    // through the pinch, and no dwell click comes during it.
    let mut frames = vec![hand(300.0, 200.0, 3.0); 20];
    frames.extend(pinch(300.0, 200.0, 0, 45, |_| (0.0, 0.0)));
    let end = frames.len();
    let (states, _) = run(&frames, true, |g, p| {
        g.clicks = ClickSource::Both;
        p.dwell = Some(dwell(1000.0, 500.0, 0.0));
    });
    assert!(
        states[20..end]
            .iter()
            .any(|s| s.phase != GesturePhase::Open)
    );
    assert_eq!(count(&states, |s| s.pointer.click), 0);
}
