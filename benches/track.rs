//! Per-frame cost of `Tracker::track` at four camera resolutions and three
//! particle counts, on frames of the synthetic "518" scene scaled to the
//! resolution. The frames are rendered before timing and played forwards
//! then backwards, so that the motion stays continuous. `lost-adaptive-50`
//! is the default tracker (re-acquisition on) on frames of "exit-reenter"
//! with the tip out of view, so that every frame searches the whole frame:
//! the cost while lost. `hand-50` is the default `HandTracker` (index and
//! thumb, 50 particles each) on the first frames of the two-marker scene
//! `click/clean` from both of its boxes, the hand moving to its first
//! target; `index-50` the default `Tracker` on the same frames, the index
//! alone.
//!
//! `cargo bench --bench track` prints criterion's figures; the table in docs/results.md
//! comes from it.

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use finger_mouse::{Frame, HandConfig, HandTracker, Method, Tracker, TrackerConfig};
use finger_mouse_scenes::{HandScene, Scene};
use std::hint::black_box;

const FRAMES: usize = 60;

type Group<'a> = criterion::BenchmarkGroup<'a, criterion::measurement::WallTime>;

/// Times `track` on `frames` (each `w`×`h` RGBA) played forwards, then
/// backwards, so that the motion stays continuous.
fn time_frames<T>(
    group: &mut Group,
    name: &str,
    (w, h): (u32, u32),
    frames: &[Vec<u8>],
    mut track: impl FnMut(&Frame) -> T,
) {
    let order: Vec<usize> = (0..frames.len()).chain((0..frames.len()).rev()).collect();
    let mut k = 0usize;
    group.bench_with_input(BenchmarkId::new(name, format!("{w}x{h}")), &(), |b, _| {
        b.iter(|| {
            k = (k + 1) % order.len();
            let f = Frame::new(&frames[order[k]], w, h).expect("frame");
            black_box(track(&f))
        })
    });
}

fn bench_track(c: &mut Criterion) {
    let mut group = c.benchmark_group("track");
    for (w, h) in [(352u32, 240u32), (640, 480), (1280, 720), (1920, 1080)] {
        let scene = Scene::named_with_size("518", 1, w, h).expect("scene");
        let frames: Vec<Vec<u8>> = (0..FRAMES)
            .map(|i| {
                let mut px = vec![0u8; (w * h * 4) as usize];
                scene.render_mut(40 + i, &mut px).expect("render");
                px
            })
            .collect();
        for (method, n) in [
            (Method::Adaptive, 50),
            (Method::Adaptive, 200),
            (Method::Adaptive, 1000),
            (Method::MeanShift, 1),
        ] {
            let first = Frame::new(&frames[0], w, h).expect("frame");
            let window = scene.initial_box();
            // Start from the truth of the first timed frame.
            let (tx, ty) = scene.truth(40).expect("tip in view");
            let window = finger_mouse::Rect::centered(tx, ty, window.width, window.height);
            let config = TrackerConfig::with_method(method, n);
            let mut tracker = Tracker::new(&first, window, config).expect("tracker");
            let label = if method == Method::MeanShift {
                "mean-shift".to_string()
            } else {
                format!("{}-{n}", method.name())
            };
            time_frames(&mut group, &label, (w, h), &frames, |f| {
                tracker.track(f).expect("track")
            });
        }
    }
    bench_lost(&mut group);
    bench_hand(&mut group);
    group.finish();
}

/// `lost-adaptive-50`: the default tracker on frames with the tip out of
/// view, so that every frame searches the whole frame.
fn bench_lost(group: &mut Group) {
    for (w, h) in [(352u32, 240u32), (640, 480), (1280, 720), (1920, 1080)] {
        let scene = Scene::named_with_size("exit-reenter", 1, w, h).expect("scene");
        let render = |i: usize| {
            let mut px = vec![0u8; (w * h * 4) as usize];
            scene.render_mut(i, &mut px).expect("render");
            px
        };
        // Frames whose tip is a whole tape size outside the frame, so that no
        // part of the marker shows at the edge and every frame searches.
        let margin = scene.tape_size();
        let far_out = |i: usize| {
            scene.tip(i).is_some_and(|(x, y)| {
                x < -margin || y < -margin || x > w as f32 + margin || y > h as f32 + margin
            })
        };
        let hidden: Vec<Vec<u8>> = (0..scene.len())
            .filter(|&i| far_out(i))
            .take(FRAMES)
            .map(render)
            .collect();
        assert!(!hidden.is_empty(), "exit-reenter takes the tip out of view");
        let first = render(0);
        let first = Frame::new(&first, w, h).expect("frame");
        let mut tracker =
            Tracker::new(&first, scene.initial_box(), TrackerConfig::default()).expect("tracker");
        let mut k = 0usize;
        group.bench_with_input(
            BenchmarkId::new("lost-adaptive-50", format!("{w}x{h}")),
            &(),
            |b, _| {
                b.iter(|| {
                    k = (k + 1) % hidden.len();
                    let f = Frame::new(&hidden[k], w, h).expect("frame");
                    black_box(tracker.track(&f).expect("track"))
                })
            },
        );
        // Lost on those frames (whether or not a filter skipped the timing).
        let last = hidden.iter().fold(None, |_, px| {
            Some(
                tracker
                    .track(&Frame::new(px, w, h).expect("frame"))
                    .expect("track"),
            )
        });
        assert!(last.is_some_and(|e| e.lost));
    }
}

/// `hand-50`: the default `HandTracker` on two-marker frames, both markers
/// tracked.
fn bench_hand(group: &mut Group) {
    for (w, h) in [(352u32, 240u32), (640, 480), (1280, 720)] {
        let scene = HandScene::named_with_size("click/clean", 1, w, h).expect("scene");
        let frames: Vec<Vec<u8>> = (0..FRAMES)
            .map(|i| {
                let mut px = vec![0u8; (w * h * 4) as usize];
                scene.render_mut(i, &mut px).expect("render");
                px
            })
            .collect();
        let first = Frame::new(&frames[0], w, h).expect("frame");
        let mut tracker = HandTracker::new(
            &first,
            scene.initial_box(),
            Some(scene.thumb_box()),
            HandConfig::default(),
        )
        .expect("tracker");
        time_frames(group, "hand-50", (w, h), &frames, |f| {
            tracker.track(f).expect("track")
        });
        let e = tracker.last();
        assert!(
            !e.index.lost && e.thumb.is_some_and(|t| !t.lost),
            "both markers tracked"
        );
        // The index alone on the same frames, for the ratio.
        let mut index =
            Tracker::new(&first, scene.initial_box(), TrackerConfig::default()).expect("tracker");
        time_frames(group, "index-50", (w, h), &frames, |f| {
            index.track(f).expect("track")
        });
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default()
        .sample_size(30)
        .warm_up_time(std::time::Duration::from_millis(500))
        .measurement_time(std::time::Duration::from_secs(2));
    targets = bench_track
}
criterion_main!(benches);
