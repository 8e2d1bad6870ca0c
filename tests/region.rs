//! `Tracker::track` reads only `Tracker::next_region()`: a tracker fed
//! buffers in which only that region was written (the rest 0x55) gives
//! bit-identical estimates, frame after frame, to one fed the same frames
//! whole — over scenes that search (a jump, an exit and re-entry), smear
//! (fast blur) and track plainly, several seeds, and every method. (The
//! test profile keeps debug assertions, under which reading a row or a pixel
//! outside a frame's readable bounds panics.)

use finger_mouse::{Estimate, Frame, Method, Rect, Tracker, TrackerConfig};
use finger_mouse_scenes::Scene;

/// The estimate's fields as bits, so that equality is bit-for-bit.
fn bits(e: &Estimate) -> [u32; 6] {
    [
        e.x.to_bits(),
        e.y.to_bits(),
        e.vx.to_bits(),
        e.vy.to_bits(),
        e.confidence.to_bits(),
        e.n_eff.to_bits(),
    ]
}

/// `partial` := 0x55 everywhere but `region`, which is copied from `whole`.
fn copy_region(whole: &[u8], partial: &mut [u8], width: u32, region: Rect) {
    partial.fill(0x55);
    let len = region.width as usize * 4;
    for y in region.y..region.y + region.height as i32 {
        let start = (y as usize * width as usize + region.x as usize) * 4;
        partial[start..start + len].copy_from_slice(&whole[start..start + len]);
    }
}

/// Runs `scene` through two trackers, one fed whole frames and one fed
/// region-only buffers; returns (frames, frames whose region was the whole
/// frame).
fn run_twin(name: &str, seed: u64, config: TrackerConfig) -> (usize, usize) {
    let s = Scene::named(name, seed).unwrap();
    let (w, h) = (s.width(), s.height());
    let whole_frame = Rect::new(0, 0, w, h);
    let mut px = vec![0u8; (w * h * 4) as usize];
    let mut partial = px.clone();
    s.render_mut(0, &mut px).unwrap();
    let first = Frame::new(&px, w, h).unwrap();
    let mut whole = Tracker::new(&first, s.initial_box(), config).unwrap();
    let mut confined = whole.clone();
    let mut full_frames = 0;
    for i in 1..s.len() {
        s.render_mut(i, &mut px).unwrap();
        let region = confined.next_region();
        assert_eq!(region, whole.next_region(), "{name}/{seed} frame {i}");
        assert_eq!(region.intersection(&whole_frame), region);
        full_frames += (region == whole_frame) as usize;
        copy_region(&px, &mut partial, w, region);
        let a = whole.track(&Frame::new(&px, w, h).unwrap()).unwrap();
        let b = confined
            .track(&Frame::new(&partial, w, h).unwrap())
            .unwrap();
        assert_eq!(
            bits(&a),
            bits(&b),
            "{name}/{seed} frame {i}: {a:?} vs {b:?}"
        );
        assert_eq!((a.lost, a.reacquired), (b.lost, b.reacquired));
    }
    (s.len() - 1, full_frames)
}

#[test]
fn region_only_buffers_give_the_same_estimates_bit_for_bit() {
    for name in ["jump", "exit-reenter", "blur-fast", "518"] {
        for seed in [1, 2, 3] {
            let (frames, full) = run_twin(name, seed, TrackerConfig::default());
            // The region is the point: most frames read a small part (under
            // fast blur the particles match below `search_below` on about a
            // quarter of the frames, and the next frame reads the whole).
            assert!(full * 3 < frames, "{name}/{seed}: {full} of {frames} whole");
            if name == "jump" || name == "exit-reenter" {
                assert!(
                    full > 1,
                    "{name}/{seed}: the search asks for the whole frame"
                );
            }
        }
    }
}

#[test]
fn every_method_reads_only_its_region() {
    for method in Method::ALL {
        for config in [
            TrackerConfig::with_method(method, 50),
            TrackerConfig::published(method, 50),
        ] {
            let (frames, full) = run_twin("jump", 4, config);
            assert!(full * 4 < frames, "{method:?}: {full} of {frames} whole");
        }
    }
}

#[test]
fn a_region_inside_the_bounds_given_reads_only_their_intersection() {
    // The caller narrows the frame itself: the tracker reads the
    // intersection of its region and the bounds, and still matches a
    // tracker given the same bounds over real pixels.
    let s = Scene::named("518", 2).unwrap();
    let (w, h) = (s.width(), s.height());
    let mut px = vec![0u8; (w * h * 4) as usize];
    let mut partial = px.clone();
    s.render_mut(0, &mut px).unwrap();
    let config = TrackerConfig::default();
    let mut a = Tracker::new(&Frame::new(&px, w, h).unwrap(), s.initial_box(), config).unwrap();
    let mut b = a.clone();
    let bounds = Rect::new(0, 0, w, h / 2 + 40);
    for i in 1..60 {
        s.render_mut(i, &mut px).unwrap();
        let region = b.next_region().intersection(&bounds);
        copy_region(&px, &mut partial, w, region);
        let ea = a.track(&Frame::new(&px, w, h).unwrap().with_bounds(bounds));
        let eb = b.track(&Frame::new(&partial, w, h).unwrap().with_bounds(bounds));
        assert_eq!(bits(&ea.unwrap()), bits(&eb.unwrap()), "frame {i}");
    }
}
