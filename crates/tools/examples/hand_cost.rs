//! The cost of a frame: [`HandTracker::track`] (two markers) against
//! [`Tracker::track`] (the index alone), at 640×480 on the tune side's
//! `click/clean` (seeds 1–3, frames rendered beforehand, each clip tracked
//! five times, the median of the five per-frame means printed), and
//! the hand tracker while it still looks for a thumb that is not there
//! (a one-marker scene, `targets/clean` at 640×480: the marker finder runs
//! on every 8th frame by default, on every frame with
//! `find_thumb_every: 1`).
//!
//! `cargo run --release -p finger-mouse-tools --example hand_cost`

use finger_mouse::{Frame, HandConfig, HandTracker, Rect, Tracker, TrackerConfig};
use finger_mouse_scenes::{HandScene, Scene};
use std::time::Instant;

/// Frames of one clip, RGBA, and the boxes of its first frame.
struct Clip {
    width: u32,
    height: u32,
    frames: Vec<Vec<u8>>,
    index: Rect,
    thumb: Option<Rect>,
}

/// A 640×480 clip of `len` frames drawn by `render`.
fn clip(len: usize, index: Rect, thumb: Option<Rect>, render: impl Fn(usize, &mut [u8])) -> Clip {
    let frames = (0..len)
        .map(|i| {
            let mut px = vec![0u8; 640 * 480 * 4];
            render(i, &mut px);
            px
        })
        .collect();
    Clip {
        width: 640,
        height: 480,
        frames,
        index,
        thumb,
    }
}

fn hand_clip(seed: u64) -> Clip {
    let s = HandScene::named_with_size("click/clean", seed, 640, 480).expect("scene");
    let render = |i, px: &mut [u8]| s.render_mut(i, px).expect("render");
    clip(s.len(), s.initial_box(), Some(s.thumb_box()), render)
}

fn one_marker_clip(seed: u64) -> Clip {
    let s = Scene::named_with_size("targets/clean", seed, 640, 480).expect("scene");
    let render = |i, px: &mut [u8]| s.render_mut(i, px).expect("render");
    clip(s.len(), s.initial_box(), None, render)
}

/// Mean µs per frame of `track` over the clip after frame 0, the median
/// of five runs.
fn time(clip: &Clip, mut track: impl FnMut(&Frame) -> Box<dyn FnMut(&Frame)>) -> f64 {
    let frame = |i: usize| Frame::new(&clip.frames[i], clip.width, clip.height).expect("frame");
    let mut runs: Vec<f64> = (0..5)
        .map(|_| {
            let mut step = track(&frame(0));
            let t0 = Instant::now();
            for i in 1..clip.frames.len() {
                step(&frame(i));
            }
            t0.elapsed().as_secs_f64() * 1e6 / (clip.frames.len() - 1) as f64
        })
        .collect();
    runs.sort_by(f64::total_cmp);
    runs[2]
}

fn tracker(clip: &Clip) -> impl FnMut(&Frame) -> Box<dyn FnMut(&Frame)> + '_ {
    move |first| {
        let mut t = Tracker::new(first, clip.index, TrackerConfig::default()).expect("tracker");
        Box::new(move |f| {
            t.track(f).expect("track");
        })
    }
}

fn hand(clip: &Clip, config: HandConfig) -> impl FnMut(&Frame) -> Box<dyn FnMut(&Frame)> + '_ {
    move |first| {
        let mut t = HandTracker::new(first, clip.index, clip.thumb, config).expect("hand tracker");
        Box::new(move |f| {
            t.track(f).expect("track");
        })
    }
}

fn main() {
    let every = HandConfig {
        find_thumb_every: 1,
        ..HandConfig::default()
    };
    println!(
        "| clip (640×480) | Tracker::track | HandTracker::track | HandTracker, find_thumb_every 1 |"
    );
    println!("|---|---:|---:|---:|");
    for seed in 1..=3 {
        let c = hand_clip(seed);
        let a = time(&c, tracker(&c));
        let b = time(&c, hand(&c, HandConfig::default()));
        println!("| click/clean seed {seed}, both boxes | {a:.1} | {b:.1} | – |");
    }
    for seed in 1..=2 {
        let c = one_marker_clip(seed);
        let a = time(&c, tracker(&c));
        let b = time(&c, hand(&c, HandConfig::default()));
        let d = time(&c, hand(&c, every));
        println!("| targets/clean seed {seed}, no thumb | {a:.1} | {b:.1} | {d:.1} |");
    }
}
