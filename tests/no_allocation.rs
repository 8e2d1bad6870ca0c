//! After construction, `Tracker::track` allocates nothing, whatever the
//! method, including frames that trigger re-acquisition; and neither does
//! `Pointer::update` nor `Scene::render_mut`. Counted with a global
//! allocator (this file is its own test binary with a single test, so that
//! no other thread allocates meanwhile).

// A global allocator is an `unsafe impl`: this test binary, not the core
// (which forbids unsafe code), is where it lives.
#![allow(unsafe_code)]

use finger_mouse::scenes::Scene;
use finger_mouse::{Frame, Method, Pointer, PointerConfig, Tracker, TrackerConfig};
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

#[test]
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
}
