//! The tracker never takes a look-alike for the tape: red lips beside which
//! the tape rested, and from which it moves away faster than the particles
//! follow. The lips match the tape's reference as well as the tape does,
//! skin all round them, and lie where the tip last was: before the
//! tracker kept a memory of where the tape's colours stay
//! (`src/tracking/tracker/look_alikes.rs`), the search took them and the
//! track stayed there, confident, for good.

use finger_mouse::{Frame, Rect, Tracker, TrackerConfig};

const W: u32 = 160;
const H: u32 = 120;
const WALL: [u8; 3] = [120, 130, 140];
const SKIN: [u8; 3] = [200, 140, 100];
const RED: [u8; 3] = [200, 25, 35];

/// A face (skin) with red lips 20 × 8 at (40, 56), and a finger (skin)
/// coming up from below with an 8 × 8 red tape whose top-left is `tape`.
fn frame_with_tape(tape: (u32, u32)) -> Vec<u8> {
    let mut px: Vec<u8> = (0..W * H)
        .flat_map(|_| [WALL[0], WALL[1], WALL[2], 255])
        .collect();
    let mut fill = |x0: u32, y0: u32, w: u32, h: u32, c: [u8; 3]| {
        for y in y0..(y0 + h).min(H) {
            for x in x0..(x0 + w).min(W) {
                let i = ((y * W + x) * 4) as usize;
                px[i..i + 3].copy_from_slice(&c);
            }
        }
    };
    fill(20, 30, 60, 60, SKIN);
    fill(40, 56, 20, 8, RED);
    fill(tape.0 - 1, tape.1, 10, H - tape.1, SKIN);
    fill(tape.0, tape.1, 8, 8, RED);
    px
}

#[test]
fn lips_beside_which_the_tape_rested_never_take_the_track() {
    let config = TrackerConfig {
        seed: 3,
        ..TrackerConfig::default()
    };
    // At rest just right of the lips for 20 frames, then away to the right
    // by 50 px in one frame, and on at 3 px a frame.
    let path = |i: u32| -> (u32, u32) {
        if i < 20 {
            (64, 55)
        } else {
            (114 + 3 * (i - 20).min(10), 55)
        }
    };
    let first = frame_with_tape(path(0));
    let mut tracker = Tracker::new(
        &Frame::new(&first, W, H).unwrap(),
        Rect::new(62, 53, 12, 12),
        config,
    )
    .unwrap();
    let mut on_lips = 0;
    let mut last = None;
    for i in 1..40 {
        let px = frame_with_tape(path(i));
        let e = tracker.track(&Frame::new(&px, W, H).unwrap()).unwrap();
        if (40.0..60.0).contains(&e.x) && (52.0..68.0).contains(&e.y) {
            on_lips += 1;
        }
        last = Some((i, e));
    }
    assert_eq!(on_lips, 0, "frames whose estimate lay on the lips");
    let (i, e) = last.unwrap();
    let (tx, ty) = path(i);
    let (tx, ty) = (tx as f32 + 3.5, ty as f32 + 3.5);
    assert!(
        libm::hypotf(e.x - tx, e.y - ty) < 2.0 && !e.lost,
        "the tape at the end: {e:?}, truth ({tx}, {ty})"
    );
}
