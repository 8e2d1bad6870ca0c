//! What `benches/track.rs`'s `adaptive-50` case times, frame by frame: the
//! default tracker on the "518" scene (seed 1) scaled to each size, frames
//! 40–99 played forwards then backwards (120 frames a cycle), as the bench
//! plays them. For each size: how many frames of a cycle search the whole
//! frame (their best particle matched below `search_below`, so that the
//! next region is the whole frame), at which places of the cycle, and the
//! cost per frame of the tracking frames and of the searching frames apart
//! (each frame timed alone, the median over the cycles of each frame's
//! cost, then the mean over the frames of each kind).
//!
//! `taskset -c 1 cargo run --release -p finger-mouse-tools --example bench_cycle [cycles]`

use finger_mouse::{Frame, Rect, Tracker, TrackerConfig};
use finger_mouse_scenes::Scene;
use std::time::Instant;

const FRAMES: usize = 60;

fn median(v: &mut [f64]) -> f64 {
    v.sort_by(|a, b| a.total_cmp(b));
    v[v.len() / 2]
}

fn main() {
    let cycles: usize = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(100);
    let warm = std::env::var("WARM").is_ok();
    for (w, h) in [(352u32, 240u32), (640, 480), (1280, 720), (1920, 1080)] {
        let scene = Scene::named_with_size("518", 1, w, h).expect("scene");
        let frames: Vec<Vec<u8>> = (0..FRAMES)
            .map(|i| {
                let mut px = vec![0u8; (w * h * 4) as usize];
                scene.render_mut(40 + i, &mut px).expect("render");
                px
            })
            .collect();
        let first = Frame::new(&frames[0], w, h).expect("frame");
        let window = scene.initial_box();
        let (tx, ty) = scene.truth(40).expect("tip in view");
        let window = Rect::centered(tx, ty, window.width, window.height);
        let mut tracker = Tracker::new(&first, window, TrackerConfig::default()).expect("tracker");
        let order: Vec<usize> = (0..FRAMES).chain((0..FRAMES).rev()).collect();
        let whole = Rect::new(0, 0, w, h);
        let n = order.len();
        // Per place in the cycle: each cycle's cost (µs) and how often it searched.
        let mut cost = vec![Vec::with_capacity(cycles); n];
        let mut searched = vec![0usize; n];
        let mut per_cycle = Vec::with_capacity(cycles);
        let mut k = 0usize;
        let mut total = 0.0f64;
        // A warm-up of a few cycles, then the timed ones.
        for c in 0..cycles + 5 {
            let mut count = 0;
            for _ in 0..n {
                k = (k + 1) % n;
                let f = Frame::new(&frames[order[k]], w, h).expect("frame");
                if warm {
                    // Untimed: the region the next track reads, brought into the cache.
                    let r = tracker.next_region();
                    let mut s = 0u32;
                    for y in r.y..r.y + r.height as i32 {
                        let row = &frames[order[k]][(y as usize * w as usize + r.x as usize) * 4..]
                            [..r.width as usize * 4];
                        s = row
                            .iter()
                            .step_by(16)
                            .fold(s, |a, &b| a.wrapping_add(b as u32));
                    }
                    std::hint::black_box(s);
                }
                let t = Instant::now();
                let e = tracker.track(&f).expect("track");
                let dt = t.elapsed().as_secs_f64() * 1e6;
                std::hint::black_box(e);
                let s = tracker.next_region() == whole;
                if c >= 5 {
                    total += dt;
                    cost[k].push(dt);
                    searched[k] += s as usize;
                    count += s as usize;
                }
            }
            if c >= 5 {
                per_cycle.push(count);
            }
        }
        let med: Vec<f64> = cost.iter_mut().map(|v| median(v)).collect();
        let (mut track, mut search) = (Vec::new(), Vec::new());
        for (i, &m) in med.iter().enumerate() {
            if searched[i] * 2 > cycles {
                search.push(m);
            } else {
                track.push(m);
            }
        }
        let mean = |v: &[f64]| v.iter().sum::<f64>() / v.len().max(1) as f64;
        let places: Vec<String> = (0..n)
            .filter(|&i| searched[i] > 0)
            .map(|i| format!("{i}(frame {}, {}/{cycles})", order[i], searched[i]))
            .collect();
        println!(
            "{w}x{h}: searching frames per cycle {}–{} (mean {:.2}); at {}",
            per_cycle.iter().min().unwrap_or(&0),
            per_cycle.iter().max().unwrap_or(&0),
            per_cycle.iter().sum::<usize>() as f64 / cycles as f64,
            places.join(", ")
        );
        println!(
            "  µs/frame: mean of all {:.1}, median frame {:.1}, tracking frames {:.1} ({}), searching frames {:.1} ({})",
            total / (cycles * n) as f64,
            mean(&med),
            mean(&track),
            track.len(),
            mean(&search),
            search.len()
        );
    }
}
