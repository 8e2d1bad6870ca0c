//! The scenes of the pointer evaluation: the `hold` and `strokes` paths (the
//! tune side), the `targets` path (the report side), and [`scene`] for every
//! name of [`POINTER_SCENES`].

use super::POINTER_SCENES;
use finger_mouse::error::Error;
use finger_mouse_scenes::{DEFAULT_WIDTH, Path, Scene, SceneConfig};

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

/// Frame width of the `targets` scene, px (640).
pub const TARGETS_WIDTH: u32 = 640;
/// Frame height of the `targets` scene, px (480).
pub const TARGETS_HEIGHT: u32 = 480;

/// Rests of the `targets` path (5).
const TARGET_RESTS: usize = 5;
/// Frames of each rest of the `targets` path (60: 2 s at 30 fps).
const TARGET_REST_FRAMES: f32 = 60.0;

/// The `targets` path (640×480 px, frames at 30 fps), a different generator
/// from [`hold_path`] and [`strokes_path`]: five rests of 60 frames (2 s)
/// at random targets in `[70, 570] × [70, 340]`, each at least 120 px from
/// the one before, joined by minimum-jerk moves whose peak speed is drawn
/// from 4 to 16 px per frame (so they last `1.875 L / v` frames, at least
/// 12), then 10 frames of rest more, so that the last rest is followed by a
/// frame like the others.
pub fn targets_path(seed: u64) -> Path {
    let mut r = Mix(seed ^ 0x5447_5453);
    let target = |r: &mut Mix| (r.range(70.0, 570.0), r.range(70.0, 340.0));
    let mut at = target(&mut r);
    let mut p = Path::new(at).pause(TARGET_REST_FRAMES);
    for _ in 1..TARGET_RESTS {
        let to = loop {
            let t = target(&mut r);
            if (t.0 - at.0).hypot(t.1 - at.1) >= 120.0 {
                break t;
            }
        };
        let l = (to.0 - at.0).hypot(to.1 - at.1);
        let frames = (1.875 * l / r.range(4.0, 16.0)).max(12.0).round();
        p = p.line_to(to, frames).pause(TARGET_REST_FRAMES);
        at = to;
    }
    p.pause(10.0)
}

/// The look of the `targets` scene: [`SceneConfig::default`] at
/// [`TARGETS_WIDTH`] × [`TARGETS_HEIGHT`], the tape scaled with the width
/// (16 px at 352 px: 29 px).
pub fn targets_config() -> SceneConfig {
    let c = SceneConfig::default();
    SceneConfig {
        width: TARGETS_WIDTH,
        height: TARGETS_HEIGHT,
        tape_size: c.tape_size * TARGETS_WIDTH as f32 / DEFAULT_WIDTH as f32,
        ..c
    }
}

/// The scene `name` of [`POINTER_SCENES`] with `seed`, at 30 fps: `hold`,
/// `strokes` and `osu` at 352×240, `targets` at 640×480.
///
/// # Errors
///
/// [`Error::UnknownName`] for a name not in [`POINTER_SCENES`].
pub fn scene(name: &str, seed: u64) -> Result<Scene, Error> {
    match name {
        "hold" => Scene::from_path(hold_path(seed), SceneConfig::default(), seed),
        "strokes" => Scene::from_path(strokes_path(seed), SceneConfig::default(), seed),
        "targets" => Scene::from_path(targets_path(seed), targets_config(), seed),
        "osu" => Scene::named("osu", seed),
        _ => Err(Error::UnknownName {
            kind: "pointer scene",
            name: name.to_string(),
            known: POINTER_SCENES,
        }),
    }
}
