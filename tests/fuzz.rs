//! Property tests over the public API with arbitrary input: frames, boxes,
//! options, pointer updates and YUV4MPEG2 bytes. Every call either returns an
//! error or a well-formed answer; none panics. Each property runs
//! `FUZZ_CASES` cases (default 2 000; `FUZZ_CASES=100000 cargo test --release
//! --test fuzz` for a longer run). docs/development.md records the figures.

use finger_mouse::tracking::marker_finder::{MarkerColor, MarkerFinder};
use finger_mouse::y4m::Reader;
use finger_mouse::{
    DwellConfig, Frame, Mapping, Method, OneEuroConfig, Pointer, PointerConfig, Rect, Region,
    Tracker, TrackerConfig,
};
use proptest::prelude::*;
use std::cell::Cell;

fn cases() -> u32 {
    std::env::var("FUZZ_CASES")
        .ok()
        .and_then(|v| v.parse().ok())
        .unwrap_or(2_000)
}

fn config() -> ProptestConfig {
    ProptestConfig {
        cases: cases(),
        failure_persistence: None,
        // Fixed, so that a failure is the same on every machine;
        // FUZZ_SEED picks another stream.
        rng_seed: proptest::test_runner::RngSeed::Fixed(
            std::env::var("FUZZ_SEED")
                .ok()
                .and_then(|v| v.parse().ok())
                .unwrap_or(0x0f1a_9e75),
        ),
        ..ProptestConfig::default()
    }
}

fn any_f32() -> impl Strategy<Value = f32> {
    prop_oneof![
        -1e4f32..1e4,
        Just(f32::NAN),
        Just(f32::INFINITY),
        Just(f32::NEG_INFINITY),
        Just(0.0),
        Just(f32::MAX),
        Just(-f32::MIN_POSITIVE),
    ]
}

/// Mostly a sensible value in `lo..hi`, sometimes anything.
fn mostly(lo: f32, hi: f32) -> impl Strategy<Value = f32> {
    prop_oneof![4 => lo..hi, 1 => any_f32()]
}

/// A frame size and a box: mostly one inside the frame, sometimes anything.
fn frame_and_box() -> impl Strategy<Value = ((u32, u32), (i32, i32, u32, u32))> {
    (3u32..48, 3u32..48).prop_flat_map(|(w, h)| {
        let inside = (0..w - 2, 0..h - 2)
            .prop_flat_map(move |(x, y)| (Just(x as i32), Just(y as i32), 3..=w - x, 3..=h - y));
        let anything = (-60i32..60, -60i32..60, 0u32..60, 0u32..60);
        (Just((w, h)), prop_oneof![4 => inside, 1 => anything])
    })
}

thread_local! {
    /// Trackers (pointers) built by the properties on this thread: the
    /// count is this thread's own, whatever the other test threads do.
    static TRACKED: Cell<usize> = const { Cell::new(0) };
    static POINTED: Cell<usize> = const { Cell::new(0) };
}

/// Adds one to a counter of this thread.
fn count(counter: &'static std::thread::LocalKey<Cell<usize>>) {
    counter.with(|c| c.set(c.get() + 1));
}

fn method() -> impl Strategy<Value = Method> {
    prop_oneof![
        Just(Method::Adaptive),
        Just(Method::Velocity),
        Just(Method::General),
        Just(Method::MeanShift),
    ]
}

proptest! {
    #![proptest_config(config())]

    #[test]
    fn frames_of_any_size_and_length(w in 0u32..40, h in 0u32..40, len in 0usize..8000, stride in 0usize..200) {
        let data = vec![7u8; len];
        let _ = Frame::new(&data, w, h);
        let _ = Frame::with_stride(&data, w, h, stride);
    }

    #[test]
    fn trackers_with_any_box_and_options(
        seed in any::<u64>(),
        ((w, h), (bx, by, bw, bh)) in frame_and_box(),
        method in method(),
        particles in prop_oneof![4 => 1usize..300, 1 => 0usize..1_000_000],
        sigma in mostly(0.0, 20.0),
        lambda in mostly(0.0, 50.0),
        resample in mostly(0.0, 1.0),
        speed_sigma in mostly(0.0, 1.0),
        frames in 0usize..4,
        pixels in proptest::collection::vec(any::<u8>(), 64),
    ) {
        let px: Vec<u8> = (0..(w * h * 4) as usize).map(|i| pixels[i % pixels.len()]).collect();
        let frame = Frame::new(&px, w, h).unwrap();
        let config = TrackerConfig {
            method,
            particles,
            sigma: Some(sigma),
            lambda,
            resample_below: resample,
            speed_sigma,
            seed,
            ..TrackerConfig::default()
        };
        if let Ok(mut t) = Tracker::new(&frame, Rect::new(bx, by, bw, bh), config) {
            count(&TRACKED);
            for k in 0..frames {
                let shifted: Vec<u8> = px.iter().map(|v| v.wrapping_add(k as u8 * 37)).collect();
                let e = t.track(&Frame::new(&shifted, w, h).unwrap()).unwrap();
                prop_assert!(e.x.is_finite() && e.y.is_finite());
                prop_assert!((0.0..=1.0).contains(&e.confidence));
                prop_assert!(e.x >= 0.0 && e.x <= (w - 1) as f32 || method == Method::MeanShift);
                let s: f64 = t.particles().iter().map(|p| p.weight as f64).sum();
                prop_assert!(t.particles().is_empty() || (s - 1.0).abs() < 1e-3);
            }
        }
    }

    #[test]
    fn pointer_updates_of_any_kind(
        mapping in prop_oneof![Just(Mapping::Relative), Just(Mapping::Absolute)],
        average in 0usize..10,
        dead_zone in mostly(0.0, 5.0),
        gain in mostly(0.1, 5.0),
        (pw, ph) in (mostly(1.0, 4000.0), mostly(1.0, 4000.0)),
        region in proptest::option::of((mostly(0.0, 600.0), mostly(0.0, 400.0), mostly(1.0, 600.0), mostly(1.0, 400.0))),
        mirror in any::<bool>(),
        one_euro in proptest::option::of((mostly(0.01, 10.0), mostly(0.0, 1.0), mostly(0.01, 10.0))),
        dwell in proptest::option::of((mostly(1.0, 3000.0), mostly(1.0, 100.0))),
        updates in proptest::collection::vec((any_f32(), any_f32(), any::<bool>(), -1e3f64..1e6), 0..40),
    ) {
        let config = PointerConfig {
            mapping,
            average_frames: average,
            dead_zone,
            gain,
            page_width: pw,
            page_height: ph,
            valid_region: region.map(|(x, y, width, height)| Region { x, y, width, height }),
            mirror,
            one_euro: one_euro.map(|(min_cutoff, beta, d_cutoff)| OneEuroConfig { min_cutoff: min_cutoff as f64, beta: beta as f64, d_cutoff: d_cutoff as f64 }),
            dwell: dwell.map(|(time_ms, radius)| DwellConfig { time_ms: time_ms as f64, radius, ..DwellConfig::default() }),
            ..PointerConfig::default()
        };
        if let Ok(mut p) = Pointer::new(config) {
            count(&POINTED);
            for (x, y, seen, t) in updates {
                let s = p.update(seen.then_some((x, y)), t);
                prop_assert!(s.x.is_finite() && s.y.is_finite());
                prop_assert!((0.0..=1.0).contains(&s.dwell_progress));
            }
        }
    }

    #[test]
    fn y4m_bytes_of_any_kind(
        header in prop_oneof![
            Just(b"YUV4MPEG2 W4 H2 F30:1 C420jpeg\n".to_vec()),
            Just(b"YUV4MPEG2 W3 H3\n".to_vec()),
            Just(b"YUV4MPEG2 W0 H2\n".to_vec()),
            Just(b"YUV4MPEG2 W99999999 H99999999\n".to_vec()),
            Just(b"YUV4MPEG2 W2 H2 C444\n".to_vec()),
            proptest::collection::vec(any::<u8>(), 0..64),
        ],
        body in proptest::collection::vec(any::<u8>(), 0..200),
    ) {
        let mut bytes = header;
        bytes.extend_from_slice(&body);
        if let Ok(mut r) = Reader::new(&bytes[..]) {
            let n = (r.width() * r.height() * 4) as usize;
            let mut rgba = vec![0u8; n];
            for _ in 0..4 {
                match r.read_rgba_mut(&mut rgba) {
                    Ok(true) => {}
                    Ok(false) | Err(_) => break,
                }
            }
        }
    }

    #[test]
    fn marker_search_on_any_frame(
        (w, h) in (1u32..64, 1u32..64),
        pixels in proptest::collection::vec(any::<u8>(), 64),
        (x, y) in (any_f32(), any_f32()),
    ) {
        let px: Vec<u8> = (0..(w * h * 4) as usize).map(|i| pixels[i % pixels.len()]).collect();
        let frame = Frame::new(&px, w, h).unwrap();
        let mut finder = MarkerFinder::new(w, h, MarkerColor::default()).unwrap();
        if let Some(found) = finder.find(&frame).unwrap() {
            prop_assert!(found.window.check_inside(w, h).is_ok() || found.window.width < 3 || found.window.height < 3);
        }
        let _ = finder.find_at(&frame, x, y);
    }
}

/// The tracker and pointer properties are only worth their cases if many of
/// them get past validation: a fifth at least must build a tracker, a tenth
/// a pointer (whose ten options each have their own invalid values; with
/// the fixed seed, 584 and 273 of 2 000). The counts are this thread's own
/// (the other test threads run the same properties at the same time), so
/// the figure does not depend on how many cores run them.
#[test]
fn enough_cases_reach_tracking_and_pointing() {
    trackers_with_any_box_and_options();
    pointer_updates_of_any_kind();
    let (tracked, pointed) = (TRACKED.with(Cell::get), POINTED.with(Cell::get));
    let n = cases() as usize;
    eprintln!(
        "fuzz: {n} cases per property; {tracked} trackers and {pointed} pointers built and driven"
    );
    assert!(tracked * 5 >= n, "too few valid tracker cases");
    assert!(pointed * 10 >= n, "too few valid pointer cases");
}
