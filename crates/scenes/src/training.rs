//! Handwriting-like strokes for pre-learning a motion model.

use super::path::{Path, on_circle};
use super::random::rng;
use super::scene_config::{DEFAULT_HEIGHT, DEFAULT_WIDTH};
use finger_mouse::num::clamp;
use glam::Vec2;
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;
use std::f32::consts::{PI, TAU};

/// Random handwriting-like strokes for pre-learning a motion model: `count`
/// strokes of 3 to 8 minimum-jerk segments (lines and arcs, peak speeds from
/// about 1 to 25 px/frame, occasional short pauses) within a 352×240 frame,
/// each sampled once per frame.
pub fn training_strokes(seed: u64, count: usize) -> Vec<Vec<(f32, f32)>> {
    let mut r = rng(seed, 0x5452_4149);
    let (w, h) = (DEFAULT_WIDTH as f32, DEFAULT_HEIGHT as f32);
    let mut strokes = Vec::with_capacity(count);
    for _ in 0..count {
        let start = (
            r.random_range(40.0..w - 40.0),
            r.random_range(40.0..h - 40.0),
        );
        let mut p = Path::new(start);
        let segments = r.random_range(3..=8);
        for _ in 0..segments {
            p = stroke_segment(&mut r, p, w, h);
        }
        let n = p.duration().floor() as usize + 1;
        strokes.push((0..n).map(|i| p.position(i as f32)).collect());
    }
    strokes
}

/// `p` followed by a random arc (35 %) or line within the `w`×`h` frame,
/// timed for a random peak speed, sometimes with a short pause after it.
fn stroke_segment(r: &mut Xoshiro256PlusPlus, p: Path, w: f32, h: f32) -> Path {
    let peak: f32 = r.random_range(1.0..25.0);
    let e = p.end_point();
    let mut p = if r.random_bool(0.35) {
        let radius: f32 = r.random_range(15.0..60.0);
        let a: f32 = r.random_range(0.0..TAU);
        let c = on_circle(e, radius, a);
        let c = (
            clamp(c.x, radius, w - radius),
            clamp(c.y, radius, h - radius),
        );
        let sweep = r.random_range(0.5..1.5f32) * PI * if r.random_bool(0.5) { 1.0 } else { -1.0 };
        let len = sweep.abs() * radius;
        p.arc(c, sweep, (1.875 * len / peak).max(4.0))
    } else {
        let to = Vec2::new(
            r.random_range(20.0..w - 20.0),
            r.random_range(20.0..h - 20.0),
        );
        let len = (to - e).length();
        p.line_to(to.into(), (1.875 * len / peak).max(4.0))
    };
    if r.random_bool(0.2) {
        p = p.pause(r.random_range(1.0..8.0));
    }
    p
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    #[test]
    fn training_strokes_are_deterministic_and_smooth() {
        let a = training_strokes(1, 20);
        assert_eq!(a, training_strokes(1, 20));
        assert_ne!(a, training_strokes(2, 20));
        assert_eq!(a.len(), 20);
        for s in &a {
            assert!(s.len() > 10);
            for w in s.windows(2) {
                let d = ((w[1].0 - w[0].0).powi(2) + (w[1].1 - w[0].1).powi(2)).sqrt();
                assert!(d < 30.0, "{d}");
            }
        }
    }
}
