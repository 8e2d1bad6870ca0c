//! The named scenes: the situations of the thesis and of its future work,
//! each a path designed at 352×240 and a default look; and the held-out
//! scenes, `family/degradation`, a path drawn from the seed for the frame
//! size and a look.

use super::degradation::{DEGRADATION_NAMES, Degradation};
use super::facing::{FacingFamily, FacingStage, Person, facing_scene};
use super::family::{FAMILY_NAMES, Family, Stage};
use super::path::on_circle;
use super::random::rng;
use super::{DEFAULT_HEIGHT, DEFAULT_WIDTH, Path, Scene, SceneConfig};
use finger_mouse::Error;
use finger_mouse::frame::check_dimensions;
use glam::Vec2;
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;
use std::f32::consts::{PI, TAU};

/// The named scenes, the regression cases, in a stable order. [`Scene::named`]
/// also takes the held-out scenes' names, [`FAMILY_SCENE_NAMES`].
pub const SCENE_NAMES: &[&str] = &[
    "518",
    "osu",
    "circle-fast",
    "jump",
    "exit-reenter",
    "distractor",
    "blur-noise-jpeg",
    "blur-fast",
    "white-balance",
    "hold",
];

/// The held-out scenes' names, `family/degradation`: each of the families
/// (`scribble`, `targets`, `orbits`, `edge`, `margins`) with each degradation
/// (`clean`, `jpeg`, `drift`, `distractor`). See the
/// [module documentation](super) and [`Split`](super::Split).
pub const FAMILY_SCENE_NAMES: &[&str] = &[
    "scribble/clean",
    "scribble/jpeg",
    "scribble/drift",
    "scribble/distractor",
    "targets/clean",
    "targets/jpeg",
    "targets/drift",
    "targets/distractor",
    "orbits/clean",
    "orbits/jpeg",
    "orbits/drift",
    "orbits/distractor",
    "edge/clean",
    "edge/jpeg",
    "edge/drift",
    "edge/distractor",
    "margins/clean",
    "margins/jpeg",
    "margins/drift",
    "margins/distractor",
];

/// Smallest frame of a held-out scene, in design px (the tape 16 px wide).
const MIN_DESIGN_FRAME: Vec2 = Vec2::new(160.0, 120.0);

/// One degree in radians.
const DEG: f32 = PI / 180.0;

fn unknown_scene(name: &str) -> Error {
    Error::UnknownName {
        kind: "scene",
        name: name.to_string(),
        known: SCENE_NAMES,
    }
}

/// The family and degradation of a held-out scene's name, or `None` for a
/// name without a `/`.
fn family_scene(name: &str) -> Result<Option<(Family, Degradation)>, Error> {
    let Some((f, d)) = name.split_once('/') else {
        return Ok(None);
    };
    let family = Family::from_name(f).ok_or_else(|| Error::UnknownName {
        kind: "scene family",
        name: f.to_string(),
        known: FAMILY_NAMES,
    })?;
    let degradation = Degradation::from_name(d).ok_or_else(|| Error::UnknownName {
        kind: "degradation",
        name: d.to_string(),
        known: DEGRADATION_NAMES,
    })?;
    Ok(Some((family, degradation)))
}

impl SceneConfig {
    /// The default look of a named scene or of a held-out scene (at
    /// 352×240).
    ///
    /// # Errors
    ///
    /// [`Error::UnknownName`] if `name` is not one of [`SCENE_NAMES`] or
    /// [`FAMILY_SCENE_NAMES`].
    pub fn named(name: &str) -> Result<SceneConfig, Error> {
        if let Some((_, look)) = facing_scene(name) {
            return Ok(look.config());
        }
        if let Some((_, degradation)) = family_scene(name)? {
            return Ok(degradation.config());
        }
        let mut c = SceneConfig::default();
        match name {
            "518" | "osu" | "circle-fast" | "jump" | "exit-reenter" | "hold" => {}
            "distractor" => {
                c.distractor = true;
                c.lighting_drift = 0.3;
            }
            "blur-noise-jpeg" | "blur-fast" => {
                c.motion_blur = 1.0;
                c.noise_sigma = 6.0;
                c.jpeg_quality = Some(40);
            }
            "white-balance" => c.white_balance_shift = 0.15,
            _ => return Err(unknown_scene(name)),
        }
        Ok(c)
    }
}

impl Scene {
    /// The named scene (one of [`SCENE_NAMES`]) or held-out scene (one of
    /// [`FAMILY_SCENE_NAMES`]) at 352×240 with its default look
    /// ([`SceneConfig::named`]).
    ///
    /// ```
    /// use finger_mouse_scenes::Scene;
    /// let a = Scene::named("targets/clean", 101).unwrap();
    /// assert_eq!((a.width(), a.height(), a.tape_size()), (352, 240, 16.0));
    /// // Another seed, another path.
    /// let b = Scene::named("targets/clean", 102).unwrap();
    /// assert_ne!(a.path(), b.path());
    /// ```
    ///
    /// # Errors
    ///
    /// [`Error::UnknownName`] if `name` is not one of [`SCENE_NAMES`] or
    /// [`FAMILY_SCENE_NAMES`]; [`Error::InvalidParameter`] for a `…/jpeg`
    /// scene without the `real-jpeg` feature.
    pub fn named(name: &str, seed: u64) -> Result<Scene, Error> {
        Scene::with_config(name, seed, SceneConfig::named(name)?)
    }

    /// The scene at another frame size. A named scene's path is scaled
    /// uniformly by `k = min(width / 352, height / 240)` and centred, and so
    /// is the tape (`16·k` px). A held-out scene's path is drawn for the
    /// frame, with the tape `16 · height / 240` px wide (16, 32 and 48 px at
    /// 352×240, 640×480 and 1280×720).
    ///
    /// # Errors
    ///
    /// [`Error::Dimensions`] if the size is outside 32 to
    /// [`finger_mouse::frame::MAX_DIMENSION`] on either side, and as
    /// [`Scene::with_config`].
    pub fn named_with_size(name: &str, seed: u64, width: u32, height: u32) -> Result<Scene, Error> {
        check_dimensions(width, height)?;
        let mut c = SceneConfig::named(name)?;
        let (kw, kh) = (
            width as f32 / DEFAULT_WIDTH as f32,
            height as f32 / DEFAULT_HEIGHT as f32,
        );
        let k = if facing_scene(name).is_some() || family_scene(name)?.is_some() {
            kh
        } else {
            kw.min(kh)
        };
        c.width = width;
        c.height = height;
        c.tape_size = (c.tape_size * k).clamp(4.0, 128.0);
        Scene::with_config(name, seed, c)
    }

    /// The named scene's path (scaled and centred as in
    /// [`Scene::named_with_size`]) with any look; or the held-out scene's
    /// path drawn for `config`'s frame and tape size (the tape's scale
    /// `tape_size / 16` scales the path's sizes and speeds too), keeping to
    /// the left 62 % of the frame if `config` asks for a distractor. The tape
    /// size is taken from `config` as given.
    ///
    /// # Errors
    ///
    /// [`Error::Dimensions`] or [`Error::InvalidParameter`] if `config` is out
    /// of its documented ranges, [`Error::UnknownName`] if `name` is not one of
    /// [`SCENE_NAMES`] or [`FAMILY_SCENE_NAMES`], [`Error::InvalidParameter`]
    /// if a distractor is asked for and the frame leaves no room for it
    /// ≥ 60 px (for a held-out scene: 60 px times the tape's scale) from the
    /// path, if a held-out scene's tape is wider than a tenth of the frame
    /// or 2/15 of its height, or if [`JpegCodec::Real`](super::JpegCodec) is
    /// asked for without the `real-jpeg` feature.
    pub fn with_config(name: &str, seed: u64, config: SceneConfig) -> Result<Scene, Error> {
        config.check()?;
        if let Some((family, _)) = facing_scene(name) {
            return Scene::of_facing_family(name, family, seed, config);
        }
        if let Some((family, _)) = family_scene(name)? {
            return Scene::of_family(name, family, seed, config);
        }
        let base = named_path(name, seed)?;
        let k = (config.width as f32 / DEFAULT_WIDTH as f32)
            .min(config.height as f32 / DEFAULT_HEIGHT as f32);
        let off = Vec2::new(
            (config.width as f32 - DEFAULT_WIDTH as f32 * k) * 0.5,
            (config.height as f32 - DEFAULT_HEIGHT as f32 * k) * 0.5,
        );
        Scene::build(
            name.to_string(),
            base.transformed(k, off),
            config,
            seed,
            1.0,
        )
    }

    /// The held-out scene `name` of `family` with a checked `config`.
    fn of_family(
        name: &str,
        family: Family,
        seed: u64,
        config: SceneConfig,
    ) -> Result<Scene, Error> {
        let room = config.distractor;
        Scene::drawn(name, seed, config, |frame| {
            family.path(seed, &Stage::new(frame, room))
        })
    }

    /// The facing scene `name` of `family` with a checked `config` (whose
    /// stage should be the facing one; a desk config shows the path on the
    /// desk): the person drawn from `seed`, the path drawn about them at
    /// 30 fps and run at the config's frame rate.
    fn of_facing_family(
        name: &str,
        family: FacingFamily,
        seed: u64,
        c: SceneConfig,
    ) -> Result<Scene, Error> {
        let setup = c.stage.facing().copied().unwrap_or_default();
        let rate = c.fps / 30.0;
        Scene::drawn(name, seed, c, |frame| {
            let person = Person::drawn(seed, frame, &setup, 0.0);
            let path = family.path(seed, &FacingStage::new(&person, frame));
            if rate == 1.0 {
                path
            } else {
                path.retimed(rate)
            }
        })
    }

    /// The scene `name` whose path `draw(frame)` draws in design px for
    /// the checked `config`'s frame (`frame` design px large), scaled with
    /// the tape.
    fn drawn(
        name: &str,
        seed: u64,
        config: SceneConfig,
        draw: impl FnOnce(Vec2) -> Path,
    ) -> Result<Scene, Error> {
        let (k, frame) = design_frame(&config)?;
        let path = draw(frame).transformed(k, Vec2::ZERO);
        Scene::build(name.to_string(), path, config, seed, k)
    }
}

/// The tape's scale `tape_size / 16` of a scene family's `config`, and its
/// frame in design px.
///
/// # Errors
///
/// [`Error::InvalidParameter`] if the tape is wider than a tenth of the
/// frame or 2/15 of its height.
fn design_frame(config: &SceneConfig) -> Result<(f32, Vec2), Error> {
    let k = config.tape_size / 16.0;
    let frame = Vec2::new(config.width as f32, config.height as f32) / k;
    if frame.cmplt(MIN_DESIGN_FRAME).any() {
        return Err(Error::InvalidParameter {
            name: "tape_size",
            expected: "for a scene family, at most a tenth of the frame's width and \
                       2/15 of its height",
            value: finger_mouse::error::f32_text(config.tape_size),
        });
    }
    Ok((k, frame))
}

/// Small seeded perturbations of waypoints and durations.
struct Jitter {
    rng: Xoshiro256PlusPlus,
    px: f32,
}

impl Jitter {
    /// The waypoint `(x, y)`, moved by up to `px` on each axis.
    #[inline(never)]
    fn p(&mut self, x: f32, y: f32) -> (f32, f32) {
        let a = self.px;
        (
            x + self.rng.random_range(-a..=a),
            y + self.rng.random_range(-a..=a),
        )
    }

    /// The duration `frames`, stretched or shrunk by up to 5 %.
    #[inline(never)]
    fn f(&mut self, frames: f32) -> f32 {
        frames * self.rng.random_range(0.95..=1.05f32)
    }

    /// `p` followed by minimum-jerk strokes through the jittered waypoints
    /// `(x, y, frames)`, in order.
    fn lines(&mut self, mut p: Path, waypoints: &[(f32, f32, f32)]) -> Path {
        for &(x, y, frames) in waypoints {
            p = p.line_to(self.p(x, y), self.f(frames));
        }
        p
    }
}

/// The path of the named scene, at 352×240.
#[inline(never)]
fn named_path(name: &str, seed: u64) -> Result<Path, Error> {
    let mut j = Jitter {
        rng: rng(seed, 0x5041_5448),
        px: 2.5,
    };
    let p = match name {
        "518" => handwriting_518(&mut j),
        "osu" => letters_osu(&mut j),
        "circle-fast" => circle_fast(&mut j),
        "jump" => jump(&mut j),
        "exit-reenter" => exit_reenter(&mut j),
        "distractor" => beside_distractor(&mut j),
        "blur-noise-jpeg" => fast_strokes(&mut j, 65.0),
        "blur-fast" => fast_strokes(&mut j, 45.0),
        "white-balance" => figure_of_eight(&mut j),
        "hold" => hold(&mut j),
        _ => return Err(unknown_scene(name)),
    };
    Ok(p)
}

/// Slow handwriting of the digits 5, 1, 8 (peak ≈ 5–6 px/frame).
fn handwriting_518(j: &mut Jitter) -> Path {
    let s0 = j.p(108.0, 62.0);
    let mut p = Path::new(s0).pause(4.0);
    // 5: top bar, down stroke, bowl.
    p = j.lines(p, &[(58.0, 62.0, 25.0), (56.0, 108.0, 25.0)]);
    let c = j.p(82.0, 136.0);
    p = p.arc(c, 250.0 * DEG, j.f(66.0)).pause(4.0);
    // 1: lead-in flick and down stroke.
    let one = [
        (160.0, 75.0, 44.0),
        (172.0, 60.0, 12.0),
        (172.0, 172.0, 45.0),
    ];
    p = j.lines(p, &one);
    // 8: loop above the waist, then loop below.
    p = p.line_to(j.p(255.0, 114.0), j.f(42.0));
    let c = j.p(255.0, 88.0);
    p = p.arc(c, -TAU, j.f(60.0));
    let c = j.p(255.0, 142.0);
    p.arc(c, TAU, j.f(65.0)).pause(3.0)
}

/// The letters O, S, U at moderate speed (peak ≈ 10–14 px/frame).
fn letters_osu(j: &mut Jitter) -> Path {
    let mut p = Path::new(j.p(75.0, 70.0)).pause(5.0);
    let c = j.p(75.0, 115.0);
    p = p.arc(c, -TAU, j.f(40.0)).pause(4.0);
    // S: upper bowl anticlockwise, lower bowl clockwise.
    let c = j.p(175.0, 92.0);
    let r = 24.0;
    let start = on_circle(c.into(), r, -20.0 * DEG);
    p = p.line_to(start.into(), j.f(20.0));
    p = p.arc(c, -250.0 * DEG, j.f(30.0));
    let e = p.end();
    p = p.arc((e.0, e.1 + r), 250.0 * DEG, j.f(30.0)).pause(4.0);
    // U: down, round the bottom, up.
    p = j.lines(p, &[(250.0, 70.0, 20.0), (250.0, 125.0, 15.0)]);
    let e = p.end();
    p = p.arc((e.0 + 30.0, e.1), -PI, j.f(20.0));
    let e = p.end();
    p.line_to((e.0, 70.0), j.f(15.0)).pause(10.0)
}

/// A circle of radius 65 with changing speed and reversals
/// (peak ≈ 26–34 px/frame).
fn circle_fast(j: &mut Jitter) -> Path {
    let c = (176.0, 120.0);
    let s0 = j.p(241.0, 120.0);
    let mut p = Path::new(s0).pause(10.0);
    let arcs: [(f32, f32); 13] = [
        (1.0, 60.0),
        (1.5, 40.0),
        (-1.0, 30.0),
        (-1.25, 28.0),
        (2.0, 60.0),
        (-0.5, 25.0),
        (1.0, 80.0),
        (-1.5, 40.0),
        (1.0, 30.0),
        (0.5, 17.0),
        (-1.0, 45.0),
        (1.25, 28.0),
        (-0.75, 50.0),
    ];
    for (turns, frames) in arcs {
        p = p.arc(c, turns * TAU, j.f(frames));
    }
    p.pause(10.0)
}

/// Slow motion, a 40 px jump between two frames, slow motion.
fn jump(j: &mut Jitter) -> Path {
    let mut p = Path::new(j.p(100.0, 130.0)).pause(5.0);
    p = j.lines(p, &[(150.0, 105.0, 30.0), (165.0, 125.0, 25.0)]);
    p = p.pause(3.5);
    let a = j.rng.random_range(-0.2..=0.2f32) - 0.55;
    let to = on_circle(p.end_point(), 40.0, a);
    p = p.jump_to(to.into());
    p = p.pause(3.5);
    let after = [
        (240.0, 110.0, 30.0),
        (200.0, 160.0, 30.0),
        (150.0, 150.0, 25.0),
    ];
    j.lines(p, &after).pause(5.0)
}

/// Leaves through the left edge, travels outside, re-enters from the top.
fn exit_reenter(j: &mut Jitter) -> Path {
    let p = Path::new(j.p(180.0, 130.0)).pause(5.0);
    let waypoints = [
        (120.0, 110.0, 30.0),
        (-45.0, 100.0, 18.0),
        (-45.0, -45.0, 9.0),
        (230.0, -45.0, 12.0),
        (230.0, 95.0, 20.0),
        (290.0, 150.0, 30.0),
        (200.0, 170.0, 30.0),
    ];
    j.lines(p, &waypoints).pause(5.0)
}

/// Wanders over the left two thirds, leaving room for the distractor.
fn beside_distractor(j: &mut Jitter) -> Path {
    let mut p = Path::new(j.p(60.0, 80.0)).pause(5.0);
    p = p.line_to(j.p(180.0, 70.0), j.f(30.0));
    let c = j.p(180.0, 120.0);
    p = p.arc(c, PI, j.f(35.0));
    p = j.lines(p, &[(70.0, 190.0, 30.0), (110.0, 130.0, 25.0)]);
    let c = j.p(140.0, 130.0);
    p = p.arc(c, -1.5 * PI, j.f(40.0));
    j.lines(p, &[(200.0, 190.0, 25.0), (90.0, 100.0, 35.0)])
        .pause(5.0)
}

/// Fast strokes and arcs (peak ≈ 20–25 px/frame), the first arc drawn in
/// `arc_frames`: "blur-noise-jpeg" takes 65 frames, "blur-fast" 45 (peak
/// ≈ 35 px/frame, the tape smeared over three times its length).
fn fast_strokes(j: &mut Jitter, arc_frames: f32) -> Path {
    let mut p = Path::new(j.p(80.0, 80.0)).pause(5.0);
    p = j.lines(p, &[(270.0, 90.0, 15.0), (100.0, 170.0, 15.0)]);
    let c = j.p(176.0, 120.0);
    p = p.arc(c, 1.5 * TAU, j.f(arc_frames));
    p = p.line_to(j.p(290.0, 180.0), j.f(14.0)).pause(3.0);
    p = p.line_to(j.p(60.0, 60.0), j.f(22.0));
    let c = j.p(110.0, 90.0);
    p = p.arc(c, -TAU, j.f(30.0));
    p.line_to(j.p(176.0, 120.0), j.f(15.0)).pause(5.0)
}

/// A figure of eight drawn twice at moderate speed.
fn figure_of_eight(j: &mut Jitter) -> Path {
    let mut p = Path::new(j.p(176.0, 120.0)).pause(5.0);
    for _ in 0..2 {
        let c = j.p(126.0, 120.0);
        p = p.arc(c, -TAU, j.f(55.0));
        let c = j.p(226.0, 120.0);
        p = p.arc(c, TAU, j.f(55.0));
    }
    p.pause(5.0)
}

/// A slow stroke to the right, then the tip held still for 4 s (a dwell
/// click), and back: the page's dwell test.
fn hold(j: &mut Jitter) -> Path {
    let mut p = Path::new(j.p(150.0, 120.0)).pause(10.0);
    p = p.line_to(j.p(200.0, 120.0), j.f(30.0)).pause(120.0);
    p.line_to(j.p(150.0, 120.0), j.f(30.0)).pause(10.0)
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    fn speeds(s: &Scene) -> Vec<f32> {
        (1..s.len())
            .map(|i| {
                let (a, b) = (s.tip(i - 1).unwrap(), s.tip(i).unwrap());
                ((b.0 - a.0).powi(2) + (b.1 - a.1).powi(2)).sqrt()
            })
            .collect()
    }

    fn red_pixels(rgba: &[u8]) -> usize {
        rgba.chunks_exact(4)
            .filter(|p| {
                p[0] > 100 && p[0] as u32 > 2 * p[1] as u32 + 20 && p[0] > 2 * (p[2] / 2) + 20
            })
            .count()
    }

    #[test]
    fn all_scenes_build_and_start_visible() {
        for &name in SCENE_NAMES {
            let s = Scene::named(name, 1).unwrap();
            assert!(s.truth(0).is_some(), "{name}");
            let b = s.initial_box();
            assert!(b.check_inside(s.width(), s.height()).is_ok());
            assert_eq!(b.width, 18);
            let (cx, cy) = b.center();
            let (tx, ty) = s.truth(0).unwrap();
            assert!((cx - tx).abs() <= 0.5 && (cy - ty).abs() <= 0.5);
            assert_eq!(s.truth(s.len()), None);
        }
    }

    #[test]
    fn exit_reenter_truth_is_none_exactly_when_out_of_view() {
        let s = Scene::named("exit-reenter", 5).unwrap();
        let mut rgba = s.blank_frame();
        let area = 16.0 * 8.0 + PI * 32.0; // rectangle half + cap
        let mut out = 0;
        let mut seen_out = false;
        let mut came_back = false;
        for i in 0..s.len() {
            s.render_mut(i, &mut rgba).unwrap();
            let red = red_pixels(&rgba) as f32;
            match s.truth(i) {
                None => {
                    out += 1;
                    seen_out = true;
                    assert!(red < 0.5 * area, "frame {i}: {red} red pixels while out");
                }
                Some(_) => {
                    if seen_out {
                        came_back = true;
                    }
                    assert!(red > 0.4 * area, "frame {i}: {red} red pixels while in");
                }
            }
        }
        assert!(came_back);
        assert!((20..=45).contains(&out), "{out} frames out of view");
        // Out frames form one run; the re-entry is far from the exit.
        let first = (0..s.len()).find(|&i| s.truth(i).is_none()).unwrap();
        let last = (0..s.len()).rev().find(|&i| s.truth(i).is_none()).unwrap();
        assert_eq!(last - first + 1, out);
        let a = s.tip(first - 1).unwrap();
        let b = s.tip(last + 1).unwrap();
        assert!(((a.0 - b.0).powi(2) + (a.1 - b.1).powi(2)).sqrt() > 100.0);
    }

    #[test]
    fn circle_fast_is_fast_and_reverses() {
        for seed in [0, 1, 2] {
            let s = Scene::named("circle-fast", seed).unwrap();
            assert!((400..=600).contains(&s.len()), "{}", s.len());
            let peak = speeds(&s).into_iter().fold(0.0, f32::max);
            assert!(peak >= 25.0, "peak {peak}");
            let mut signs = Vec::new();
            for i in 2..s.len() {
                let (a, b, c) = (
                    s.tip(i - 2).unwrap(),
                    s.tip(i - 1).unwrap(),
                    s.tip(i).unwrap(),
                );
                let v1 = (b.0 - a.0, b.1 - a.1);
                let v2 = (c.0 - b.0, c.1 - b.1);
                let cross = v1.0 * v2.1 - v1.1 * v2.0;
                if cross.abs() > 0.5 {
                    signs.push(cross > 0.0);
                }
            }
            let flips = signs.windows(2).filter(|w| w[0] != w[1]).count();
            assert!(flips >= 6, "{flips} reversals");
            for i in 0..s.len() {
                assert!(s.truth(i).is_some());
            }
        }
    }

    #[test]
    fn jump_has_one_big_step_after_slow_motion() {
        for seed in [0, 9, 42] {
            let s = Scene::named("jump", seed).unwrap();
            let v = speeds(&s);
            let big: Vec<usize> = (0..v.len()).filter(|&i| v[i] > 10.0).collect();
            assert_eq!(big.len(), 1, "{big:?}");
            let k = big[0];
            assert!((35.0..=45.0).contains(&v[k]), "{}", v[k]);
            assert!(v[..k].iter().all(|&x| x < 5.0));
            assert!(v[k + 1..].iter().all(|&x| x < 5.0));
            assert!(k > 30);
        }
    }

    #[test]
    fn slow_scenes_are_slow() {
        let s = Scene::named("518", 4).unwrap();
        assert!((300..=420).contains(&s.len()), "{}", s.len());
        let peak = speeds(&s).into_iter().fold(0.0, f32::max);
        assert!(peak < 7.0 && peak > 2.0, "{peak}");
    }

    #[test]
    fn family_scene_names_are_every_family_with_every_degradation() {
        let mut want = Vec::new();
        for f in FAMILY_NAMES {
            for d in DEGRADATION_NAMES {
                want.push(format!("{f}/{d}"));
            }
        }
        assert_eq!(FAMILY_SCENE_NAMES, want);
        for name in SCENE_NAMES {
            assert!(!FAMILY_SCENE_NAMES.contains(name));
        }
    }

    #[test]
    fn family_scenes_are_deterministic_per_seed_and_differ_across_seeds() {
        for &name in FAMILY_SCENE_NAMES {
            let a = Scene::named(name, 7).unwrap();
            let b = Scene::named(name, 7).unwrap();
            let c = Scene::named(name, 8).unwrap();
            assert_eq!(a.name(), name);
            assert_eq!(a.path(), b.path(), "{name}");
            assert_ne!(a.path(), c.path(), "{name}");
            assert_eq!(a.config(), &SceneConfig::named(name).unwrap());
            let (mut x, mut y, mut z) = (a.blank_frame(), a.blank_frame(), a.blank_frame());
            let i = a.len().min(c.len()) / 2;
            a.render_mut(i, &mut x).unwrap();
            b.render_mut(i, &mut y).unwrap();
            c.render_mut(i, &mut z).unwrap();
            assert_eq!(x, y, "{name}");
            assert_ne!(x, z, "{name}");
            assert_eq!(a.distractor_box().is_some(), name.ends_with("/distractor"));
        }
    }

    #[test]
    fn family_scenes_scale_with_the_frame_height() {
        for (w, h, tape) in [(352, 240, 16.0), (640, 480, 32.0), (1280, 720, 48.0)] {
            let s = Scene::named_with_size("orbits/clean", 3, w, h).unwrap();
            assert_eq!((s.width(), s.height(), s.tape_size()), (w, h, tape));
            // Speeds scale with the tape: at most 28 px/frame at 16 px.
            let peak = speeds(&s).into_iter().fold(0.0, f32::max);
            let k = tape / 16.0;
            assert!(peak > 15.0 * k && peak <= 28.5 * k, "{w}×{h}: {peak}");
            let d = Scene::named_with_size("edge/distractor", 3, w, h).unwrap();
            let b = d.distractor_box().unwrap();
            for i in 0..d.len() {
                let p = d.tip(i).unwrap();
                let gap = super::super::desk::rect_distance(&b, p.into());
                assert!(gap >= 60.0 * k, "{w}×{h} frame {i}: {gap}");
            }
        }
    }

    #[test]
    fn family_names_are_checked() {
        let unknown = |name: &str| match Scene::named(name, 1) {
            Err(Error::UnknownName { kind, .. }) => kind,
            other => panic!("{name}: {other:?}"),
        };
        assert_eq!(unknown("spiral/clean"), "scene family");
        assert_eq!(unknown("orbits/fog"), "degradation");
        assert_eq!(unknown("orbits"), "scene");
        let big = SceneConfig {
            tape_size: 40.0,
            ..SceneConfig::default()
        };
        assert!(matches!(
            Scene::with_config("targets/clean", 1, big),
            Err(Error::InvalidParameter {
                name: "tape_size",
                ..
            })
        ));
    }

    #[test]
    fn scales_to_other_sizes() {
        let s = Scene::named_with_size("circle-fast", 0, 640, 480).unwrap();
        let base = Scene::named("circle-fast", 0).unwrap();
        assert_eq!(s.len(), base.len());
        let k = 640.0 / 352.0;
        assert!((s.tape_size() - 16.0 * k).abs() < 1e-3);
        let (a, b) = (s.truth(100).unwrap(), base.truth(100).unwrap());
        assert!((a.0 - (b.0 * k)).abs() < 1e-2);
        assert!((a.1 - (b.1 * k + (480.0 - 240.0 * k) / 2.0)).abs() < 1e-2);
        let mut rgba = s.blank_frame();
        s.render_mut(100, &mut rgba).unwrap();
        let e = Scene::named_with_size("exit-reenter", 0, 1280, 720).unwrap();
        assert!((0..e.len()).any(|i| e.truth(i).is_none()));
    }
}
