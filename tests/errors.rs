//! Bad input gives a typed error whose message a person can act on, never a
//! panic; and a tracker that refused a frame goes on working.

use finger_mouse::{Error, Frame, Method, Rect, Tracker, TrackerConfig};

fn desk(w: u32, h: u32) -> Vec<u8> {
    let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
    for y in 10..22 {
        for x in 10..22 {
            let i = ((y * w + x) * 4) as usize;
            px[i..i + 3].copy_from_slice(&[200, 25, 35]);
        }
    }
    px
}

fn window() -> Rect {
    Rect::new(9, 9, 14, 14)
}

#[test]
fn buffer_length_must_match() {
    let px = vec![0u8; 100];
    let e = Frame::new(&px, 10, 10).unwrap_err();
    assert!(matches!(
        e,
        Error::BufferLength {
            expected: 400,
            actual: 100
        }
    ));
    assert!(e.to_string().contains("400"), "{e}");
}

#[test]
fn zero_or_huge_dimensions() {
    for (w, h) in [(0, 10), (10, 0), (9000, 10), (10, 100_000)] {
        let e = Frame::new(&[], w, h).unwrap_err();
        assert!(matches!(e, Error::Dimensions { .. }), "{w}x{h}: {e}");
        assert!(e.to_string().contains("8192"));
    }
}

#[test]
fn box_outside_or_too_small() {
    let px = desk(40, 30);
    let f = Frame::new(&px, 40, 30).unwrap();
    for r in [
        Rect::new(30, 5, 14, 14),
        Rect::new(-1, 5, 5, 5),
        Rect::new(5, 20, 5, 11),
    ] {
        let e = Tracker::new(&f, r, TrackerConfig::default()).unwrap_err();
        assert!(matches!(e, Error::WindowOutsideFrame { .. }), "{r}: {e}");
        assert!(e.to_string().contains("40×30"), "{e}");
    }
    let e = Tracker::new(&f, Rect::new(5, 5, 2, 8), TrackerConfig::default()).unwrap_err();
    assert!(matches!(e, Error::WindowTooSmall { .. }));
    assert!(e.to_string().contains("at least 3"), "{e}");
}

#[test]
fn particle_counts_and_parameters() {
    let px = desk(40, 30);
    let f = Frame::new(&px, 40, 30).unwrap();
    let bad = [
        TrackerConfig {
            particles: 0,
            ..TrackerConfig::default()
        },
        TrackerConfig {
            particles: 10_000_000,
            ..TrackerConfig::default()
        },
        TrackerConfig {
            sigma: Some(f32::NAN),
            ..TrackerConfig::default()
        },
        TrackerConfig {
            sigma: Some(-1.0),
            ..TrackerConfig::default()
        },
        TrackerConfig {
            lambda: f32::INFINITY,
            ..TrackerConfig::default()
        },
        TrackerConfig {
            resample_below: 1.5,
            ..TrackerConfig::default()
        },
        TrackerConfig {
            speed_sigma: f32::NAN,
            ..TrackerConfig::default()
        },
        TrackerConfig {
            lost_after: 0,
            ..TrackerConfig::default()
        },
        TrackerConfig {
            lost_below: f32::NEG_INFINITY,
            ..TrackerConfig::default()
        },
    ];
    for c in bad {
        let e = Tracker::new(&f, window(), c).unwrap_err();
        assert!(matches!(e, Error::InvalidParameter { .. }), "{c:?}: {e}");
        assert!(e.to_string().contains("must be"), "{e}");
    }
    let e = Method::parse("kalman").unwrap_err();
    assert!(
        e.to_string()
            .contains("adaptive, velocity, general, mean-shift"),
        "{e}"
    );
}

#[test]
fn a_wrong_sized_frame_is_refused_and_the_tracker_goes_on() {
    let px = desk(40, 30);
    let f = Frame::new(&px, 40, 30).unwrap();
    for method in Method::ALL {
        let mut t = Tracker::new(&f, window(), TrackerConfig::with_method(method, 30)).unwrap();
        let small = desk(30, 30);
        let e = t.track(&Frame::new(&small, 30, 30).unwrap()).unwrap_err();
        assert!(matches!(e, Error::FrameSizeChanged { .. }), "{e}");
        assert!(e.to_string().contains("reset"), "{e}");
        let est = t.track(&f).unwrap();
        assert!(
            (est.x - 15.5).abs() < 2.0 && (est.y - 15.5).abs() < 2.0,
            "{method:?} {est:?}"
        );
    }
}

#[test]
fn a_grey_box_has_a_reference_and_a_blank_frame_is_survived() {
    // A uniform grey window is a valid (if useless) reference; tracking a
    // black frame then reports the tip lost rather than failing.
    let (w, h) = (40u32, 30u32);
    let grey: Vec<u8> = (0..w * h).flat_map(|_| [128, 128, 128, 255]).collect();
    let f = Frame::new(&grey, w, h).unwrap();
    let mut t = Tracker::new(&f, window(), TrackerConfig::default()).unwrap();
    let black = vec![0u8; (w * h * 4) as usize];
    let mut last = None;
    for _ in 0..5 {
        last = Some(t.track(&Frame::new(&black, w, h).unwrap()).unwrap());
    }
    let e = last.unwrap();
    assert!(e.lost && e.x.is_finite() && e.y.is_finite(), "{e:?}");
}

#[test]
fn the_window_carries_over_to_another_resolution_inside_the_frame() {
    let px = desk(40, 30);
    let f = Frame::new(&px, 40, 30).unwrap();
    let t = Tracker::new(&f, Rect::new(26, 16, 14, 14), TrackerConfig::default()).unwrap();
    // Halved: centre and size halve.
    assert_eq!(t.window_in(20, 15).unwrap(), Rect::new(13, 8, 7, 7));
    // To a tiny frame: kept inside and at least 3 px (or the frame) a side.
    for (w, h) in [(4u32, 3u32), (1, 1), (3, 200)] {
        let r = t.window_in(w, h).unwrap();
        assert!(r.x >= 0 && r.y >= 0, "{w}x{h}: {r}");
        assert!(
            r.x as u32 + r.width <= w && r.y as u32 + r.height <= h,
            "{w}x{h}: {r}"
        );
        assert!(r.width >= 3.min(w) && r.height >= 3.min(h), "{w}x{h}: {r}");
    }
    assert!(matches!(t.window_in(0, 10), Err(Error::Dimensions { .. })));
}
