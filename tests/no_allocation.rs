//! After construction, `Tracker::track` allocates nothing, whatever the
//! method, including frames that trigger re-acquisition; and neither does
//! `Pointer::update` nor `Scene::render_mut` (held-out scenes, shot noise
//! and the simulated JPEG included). Counted with a global allocator (this
//! file is its own test binary with a single test, so that no other thread
//! allocates meanwhile).
//!
//! Exempt: scenes with the real JPEG codec (`JpegCodec::Real`, the held-out
//! `…/jpeg` scenes). `jpeg-encoder` and `jpeg-decoder` allocate their
//! working buffers and the decoded image on every call, which the scene
//! cannot hand them; that path is native tooling only (feature `real-jpeg`),
//! never in the wasm module or the tracker.

// A global allocator is an `unsafe impl`: this test binary, not the core
// (which forbids unsafe code), is where it lives.
#![allow(unsafe_code)]

use finger_mouse::{
    Frame, GestureConfig, Gestures, HandConfig, HandTips, HandTracker, Method, Pointer,
    PointerConfig, Tracker, TrackerConfig,
};
use finger_mouse_scenes::{HandScene, Scene, SceneConfig};
use std::alloc::{GlobalAlloc, Layout, System};
use std::sync::atomic::{AtomicUsize, Ordering};

struct Counting;

static ALLOCATIONS: AtomicUsize = AtomicUsize::new(0);

unsafe impl GlobalAlloc for Counting {
    unsafe fn alloc(&self, layout: Layout) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.alloc(layout) }
    }
    unsafe fn dealloc(&self, ptr: *mut u8, layout: Layout) {
        unsafe { System.dealloc(ptr, layout) }
    }
    unsafe fn realloc(&self, ptr: *mut u8, layout: Layout, new_size: usize) -> *mut u8 {
        ALLOCATIONS.fetch_add(1, Ordering::Relaxed);
        unsafe { System.realloc(ptr, layout, new_size) }
    }
}

#[global_allocator]
static GLOBAL: Counting = Counting;

/// One test, so that the harness (which allocates when it reports a test
/// done) runs nothing meanwhile: with two, the second counted the first's
/// report now and then.
#[test]
fn tracking_allocates_nothing_per_frame() {
    tracking_a_clip_allocates_nothing_per_frame();
    tracking_two_markers_and_their_gestures_allocates_nothing_per_frame();
}

fn tracking_a_clip_allocates_nothing_per_frame() {
    // The jump and the exit/re-entry make the default tracker search; the
    // fast blur makes it centre on smears.
    for (scene, method) in [
        ("jump", Method::Adaptive),
        ("exit-reenter", Method::Adaptive),
        ("blur-fast", Method::Adaptive),
        ("518", Method::Velocity),
        ("518", Method::General),
        ("518", Method::MeanShift),
    ] {
        let s = Scene::named(scene, 3).unwrap();
        let (w, h) = (s.width(), s.height());
        let mut px = vec![0u8; (w * h * 4) as usize];
        s.render_mut(0, &mut px).unwrap();
        let mut t = Tracker::new(
            &Frame::new(&px, w, h).unwrap(),
            s.initial_box(),
            TrackerConfig::with_method(method, 50),
        )
        .unwrap();
        let mut pointer = Pointer::new(PointerConfig::new(w, h, 1280.0, 720.0)).unwrap();
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        let mut reacquired = 0;
        for i in 1..s.len() {
            s.render_mut(i, &mut px).unwrap();
            let e = t.track(&Frame::new(&px, w, h).unwrap()).unwrap();
            reacquired += e.reacquired as usize;
            let tip = (!e.lost).then_some((e.x, e.y));
            pointer.update(tip, i as f64 * 33.3);
        }
        let after = ALLOCATIONS.load(Ordering::Relaxed);
        assert_eq!(
            after - before,
            0,
            "{scene} / {method:?}: allocations while tracking"
        );
        if scene == "jump" || scene == "exit-reenter" {
            assert!(reacquired > 0, "{scene}: the search path was exercised");
        }
    }
    // Rendering a held-out scene with every effect but the real JPEG codec.
    let look = SceneConfig {
        width: 640,
        height: 480,
        tape_size: 32.0,
        shot_noise: 0.2,
        motion_blur: 1.0,
        lighting_drift: 0.3,
        distractor: true,
        jpeg_quality: Some(45),
        ..SceneConfig::default()
    };
    for name in ["edge/distractor", "orbits/distractor"] {
        let s = Scene::with_config(name, 3, look).unwrap();
        let mut px = vec![0u8; (s.width() * s.height() * 4) as usize];
        s.render_mut(0, &mut px).unwrap();
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        for i in 1..s.len() {
            s.render_mut(i, &mut px).unwrap();
        }
        let after = ALLOCATIONS.load(Ordering::Relaxed);
        assert_eq!(after - before, 0, "{name}: allocations while rendering");
    }
}

fn tracking_two_markers_and_their_gestures_allocates_nothing_per_frame() {
    // Both boxes given, one marker hiding the other; the thumb found by its
    // colour (looked for every few frames until seen), once with a
    // look-alike of it on the desk.
    for (name, thumb_box) in [
        ("occlusion/blur", true),
        ("occlusion/clean", false),
        ("lookalike/blur", false),
    ] {
        let s = HandScene::named(name, 3).unwrap();
        let (w, h) = (s.width(), s.height());
        let mut px = vec![0u8; (w * h * 4) as usize];
        s.render_mut(0, &mut px).unwrap();
        let mut hand = HandTracker::new(
            &Frame::new(&px, w, h).unwrap(),
            s.initial_box(),
            thumb_box.then(|| s.thumb_box()),
            HandConfig::default(),
        )
        .unwrap();
        let mut pointer = Pointer::new(PointerConfig::new(w, h, 1280.0, 720.0)).unwrap();
        let mut gestures = Gestures::new(GestureConfig::default()).unwrap();
        let before = ALLOCATIONS.load(Ordering::Relaxed);
        let mut pinched = 0;
        for i in 1..s.len() {
            s.render_mut(i, &mut px).unwrap();
            let e = hand.track(&Frame::new(&px, w, h).unwrap()).unwrap();
            let seen =
                |m: Option<finger_mouse::Estimate>| m.filter(|m| !m.lost).map(|m| (m.x, m.y));
            let tips = HandTips {
                index: seen(Some(e.index)),
                thumb: seen(e.thumb),
                index_size: e.index_size,
                thumb_size: e.thumb_size,
            };
            pinched += gestures
                .update(&mut pointer, tips, i as f64 * 33.3)
                .pinched() as usize;
        }
        let after = ALLOCATIONS.load(Ordering::Relaxed);
        assert_eq!(
            after - before,
            0,
            "{name}: allocations while tracking two markers"
        );
        assert!(
            pinched > 0,
            "{name}: no pinch seen (the gestures' path was not exercised)"
        );
    }
}
