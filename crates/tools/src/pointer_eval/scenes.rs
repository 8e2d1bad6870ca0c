//! The scenes of the pointer evaluation: the `hold` and `strokes` paths, and
//! [`scene`] for every name of [`POINTER_SCENES`].

use super::POINTER_SCENES;
use finger_mouse::error::Error;
use finger_mouse::scenes::{Path, Scene, SceneConfig};

/// A small seeded generator (splitmix64), for the paths' perturbations.
struct Mix(u64);

impl Mix {
    fn unit(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 40) as f32 / (1u64 << 24) as f32
    }

    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
}

/// The `hold` path (352×240 px, frames at 30 fps): four holds of 90 frames
/// (3 s) at spots perturbed by up to ±10 px with the seed, joined by
/// 20-frame minimum-jerk moves of 90–180 px.
pub fn hold_path(seed: u64) -> Path {
    let mut r = Mix(seed ^ 0x484F_4C44);
    let spots = [(80.0, 80.0), (260.0, 90.0), (220.0, 165.0), (100.0, 150.0)];
    let mut jit = |(x, y): (f32, f32)| (x + r.range(-10.0, 10.0), y + r.range(-10.0, 10.0));
    let mut p = Path::new(jit(spots[0])).pause(90.0);
    for &s in &spots[1..] {
        p = p.line_to(jit(s), 20.0).pause(90.0);
    }
    p
}

/// Peak speeds of the `strokes` strokes, camera px per frame, in turn.
const STROKE_PEAKS: [f32; 6] = [2.0, 4.0, 6.0, 9.0, 12.0, 15.0];

/// The `strokes` path (352×240 px, frames at 30 fps): after 10 frames of
/// rest, twelve minimum-jerk strokes in seeded directions, 30–120 px long,
/// at peak speeds of 2, 4, 6, 9, 12 and 15 px per frame in turn (a
/// minimum-jerk stroke of length `L` over `T` frames peaks at `1.875 L / T`),
/// each followed by a pause of 2–10 frames (at most a third of the dwell
/// time); kept within `[40, 312] × [50, 180]`.
pub fn strokes_path(seed: u64) -> Path {
    let mut r = Mix(seed ^ 0x5354_524B);
    let mut at = (176.0f32, 115.0f32);
    let mut p = Path::new(at).pause(10.0);
    for k in 0..12 {
        let len = r.range(30.0, 120.0);
        let a = r.range(0.0, std::f32::consts::TAU);
        let mut to = (at.0 + len * a.cos(), at.1 + len * a.sin());
        // Reflect into the box.
        let refl = |v: f32, lo: f32, hi: f32| {
            if v < lo {
                2.0 * lo - v
            } else if v > hi {
                2.0 * hi - v
            } else {
                v
            }
        };
        to = (refl(to.0, 40.0, 312.0), refl(to.1, 50.0, 180.0));
        let l = (to.0 - at.0).hypot(to.1 - at.1);
        let frames = (1.875 * l / STROKE_PEAKS[k % STROKE_PEAKS.len()]).max(6.0);
        p = p.line_to(to, frames.round());
        p = p.pause(r.range(2.0, 10.0).round());
        at = to;
    }
    p.pause(10.0)
}

/// The scene `name` of [`POINTER_SCENES`] with `seed`, at 352×240, 30 fps.
///
/// # Errors
///
/// [`Error::UnknownName`] for a name not in [`POINTER_SCENES`].
pub fn scene(name: &str, seed: u64) -> Result<Scene, Error> {
    match name {
        "hold" => Scene::from_path(hold_path(seed), SceneConfig::default(), seed),
        "strokes" => Scene::from_path(strokes_path(seed), SceneConfig::default(), seed),
        "osu" => Scene::named("osu", seed),
        _ => Err(Error::UnknownName {
            kind: "pointer scene",
            name: name.to_string(),
            known: POINTER_SCENES,
        }),
    }
}
