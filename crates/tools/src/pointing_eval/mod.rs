//! Pointing measured end to end with a model user: what the whole chain
//! (camera, tracker, pointer, dwell) does to someone's pointing, in the
//! ISO 9241-411 multidirectional task of the page's practice
//! ([`finger_mouse::fitts`]). What `finger-mouse eval-pointing` prints.
//!
//! A [`ModelUser`] moves a fingertip to put the cursor on each target in
//! turn, looking at the cursor, not at the fingertip. Through a
//! [`Chain::Camera`], the fingertip is rendered in a scene (the look of one
//! of the split's scenes, desk or facing, at 640×480 and 30 fps), frame by
//! frame as the person moves; the default [`Tracker`] tracks it and the
//! default [`Pointer`] (one-euro filter, relative mapping) moves the cursor
//! on a 1280×720 page. Through [`Chain::Mouse`], the same person's hand
//! moves the cursor directly, with no camera, tracker or filter: the
//! ceiling, a mouse driven by the same model. A selection is a dwell
//! ([`DwellConfig::default`], the pointer's own) or a switch press made the
//! moment the person sees the cursor inside the target ([`ClickBy`]).
//!
//! The scene is rebuilt from the path so far each time the person plans a
//! submovement (the person reacts to the cursor, so the path cannot be
//! drawn in advance); the frames already shown do not change, because a
//! scene's frame depends only on the path up to it and its fixed length.
//!
//! Each trial runs from one selection to the next ([`Trial`]); one not
//! selected within [`TRIAL_TIMEOUT_MS`] ends there, as an error and a
//! failed selection. The statistics are the effective-width method's
//! ([`finger_mouse::fitts::summarize`]), plus the target re-entries (the
//! cursor entering the target again after leaving it, per trial).

mod model_user;

pub use model_user::ModelUser;

use finger_mouse::fitts::{Summary, Trial, layout, sequence, summarize};
use finger_mouse::pointer::{DwellConfig, Pointer, PointerConfig};
use finger_mouse::{Error, Frame, Tracker, TrackerConfig};
use finger_mouse_scenes::{Path, Scene, SceneConfig, Split};
use rand::SeedableRng;
use rand::rngs::Xoshiro256PlusPlus;

/// The page, CSS px.
pub const PAGE: (f64, f64) = (1280.0, 720.0);
/// The camera's frame, px.
pub const CAMERA: (u32, u32) = (640, 480);
/// The camera's frame rate.
pub const FPS: f64 = 30.0;
/// A trial not selected within this long ends unselected, ms.
pub const TRIAL_TIMEOUT_MS: f64 = 8000.0;
/// Targets on the ring (odd, as ISO 9241-411 has it).
pub const TARGETS: usize = 9;

/// What carries the person's movement to the cursor.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Chain {
    /// The hand moves the cursor directly, at the pointer's gain, with no
    /// camera, tracker or filter: a mouse driven by the same model user.
    Mouse,
    /// The fingertip rendered in a scene with this look, tracked by the
    /// default tracker, through the default pointer.
    Camera(SceneConfig),
}

/// How a selection is made.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ClickBy {
    /// The pointer's dwell: holding the cursor still.
    Dwell,
    /// A switch (a key, a pedal) pressed as soon as the person sees the
    /// cursor inside the target.
    Switch,
}

impl ClickBy {
    /// `dwell` or `switch`.
    pub fn name(self) -> &'static str {
        match self {
            ClickBy::Dwell => "dwell",
            ClickBy::Switch => "switch",
        }
    }
}

/// What the pointer knows of the targets.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Targeting {
    /// Nothing: a selection acts where the cursor is.
    Plain,
    /// The target nearest the cursor by its edge, within `reach` page px
    /// of it, is the one a selection acts on, outlined so the person sees
    /// it (an area cursor: the bubble cursor, Grossman and Balakrishnan
    /// 2005, with a reach; infinite reach is the bubble cursor itself).
    Capture {
        /// How far from a target's edge the cursor still captures it,
        /// page px.
        reach: f64,
    },
}

impl Targeting {
    /// The target `targeting` takes the cursor to be on, of `centres` of
    /// diameter `width`.
    fn on(self, cursor: (f64, f64), centres: &[(f64, f64)], width: f64) -> Option<usize> {
        let edge = |c: &(f64, f64)| distance(cursor, *c) - width / 2.0;
        let reach = match self {
            Targeting::Plain => 0.0,
            Targeting::Capture { reach } => reach,
        };
        centres
            .iter()
            .enumerate()
            .min_by(|a, b| edge(a.1).total_cmp(&edge(b.1)))
            .filter(|(_, c)| edge(c) <= reach)
            .map(|(i, _)| i)
    }
}

/// One run of the task: targets of one width on a ring of one diameter.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Task {
    /// The targets' diameter `W`, page px.
    pub width: f64,
    /// The ring's diameter `D`, page px.
    pub amplitude: f64,
}

/// What one run gave (or several pooled, [`Run::pool`]).
#[derive(Debug, Clone, PartialEq, Default)]
pub struct Run {
    /// Every trial, from one selection to the next.
    pub trials: Vec<Trial>,
    /// Trials that ended unselected after [`TRIAL_TIMEOUT_MS`].
    pub failures: usize,
    /// Selections that acted on no target or another one (outside the
    /// target, with [`Targeting::Plain`]).
    pub misses: usize,
    /// Times the cursor entered its target again after leaving it.
    pub re_entries: usize,
    /// Camera frames in which the tracker said it was lost.
    pub lost_frames: usize,
    /// Camera frames shown.
    pub frames: usize,
}

impl Run {
    /// Adds `other`'s trials and counts to these.
    pub fn pool(&mut self, other: Run) {
        self.trials.extend(other.trials);
        self.failures += other.failures;
        self.misses += other.misses;
        self.re_entries += other.re_entries;
        self.lost_frames += other.lost_frames;
        self.frames += other.frames;
    }

    /// The effective-width statistics of the trials.
    ///
    /// # Errors
    ///
    /// As [`summarize`]: fewer than two trials.
    pub fn summary(&self, width: f64) -> Result<Summary, Error> {
        summarize(&self.trials, width)
    }
}

/// The scene looks `eval-pointing` measures on a side: its first desk
/// scene with JPEG at 640×480, and its first facing scenes in neutral
/// light and with red clothes and lipstick, each as `(name, config)`.
///
/// # Errors
///
/// A scene that cannot be built.
pub fn looks(split: Split) -> Result<Vec<(&'static str, SceneConfig)>, Error> {
    let mut out = Vec::new();
    let seed = split.seeds().next().unwrap_or(1);
    let desk = split
        .cases()
        .into_iter()
        .find(|c| c.scene.ends_with("/jpeg") && (c.width, c.height) == CAMERA);
    let facing = split.facing_cases();
    let light = facing.iter().find(|c| c.scene.ends_with("/light"));
    let red = facing.iter().find(|c| c.scene.ends_with("/red"));
    for case in [desk.as_ref(), light, red].into_iter().flatten() {
        let scene = Scene::named_with_size(case.scene, seed, CAMERA.0, CAMERA.1)?;
        out.push((case.scene, *scene.config()));
    }
    Ok(out)
}

/// The pointer of a chain: the default one with dwell, on a 640×480 camera
/// and the page; the mouse's with no filter.
fn pointer_config(chain: Chain) -> PointerConfig {
    let base = PointerConfig {
        dwell: Some(DwellConfig::default()),
        ..PointerConfig::new(CAMERA.0, CAMERA.1, PAGE.0 as f32, PAGE.1 as f32)
    };
    match chain {
        Chain::Camera(_) => base,
        Chain::Mouse => PointerConfig {
            one_euro: None,
            ..base
        },
    }
}

/// The fingertip's way through the camera: either the scene, rendered
/// and tracked, or nothing (the mouse).
struct Camera {
    config: SceneConfig,
    seed: u64,
    scene: Option<Scene>,
    tracker: Option<Tracker>,
    rgba: Vec<u8>,
    length: usize,
}

impl Camera {
    /// Renders frame `i` of the scene of `path` (the path of every frame
    /// so far and those planned, padded to the run's fixed length) and
    /// tracks it: the tip, or `None` when the tracker is lost.
    fn tip(
        &mut self,
        i: usize,
        path: &[(f64, f64)],
        replan: bool,
    ) -> Result<(Option<(f32, f32)>, bool), Error> {
        if replan || self.scene.is_none() {
            self.scene = Some(Scene::from_path(
                path_of(path, self.length),
                self.config,
                self.seed,
            )?);
        }
        let Some(scene) = self.scene.as_ref() else {
            return Ok((None, true));
        };
        scene.render_mut(i, &mut self.rgba)?;
        let frame = Frame::new(&self.rgba, CAMERA.0, CAMERA.1)?;
        let Some(tracker) = self.tracker.as_mut() else {
            self.tracker = Some(Tracker::new(
                &frame,
                scene.initial_box(),
                TrackerConfig::default(),
            )?);
            return Ok((scene.tip(0), false));
        };
        let e = tracker.track(&frame)?;
        Ok(((!e.lost).then_some((e.x, e.y)), e.lost))
    }
}

/// A path through `points` (one per frame), then still to frame `length`.
fn path_of(points: &[(f64, f64)], length: usize) -> Path {
    let f = |p: (f64, f64)| (p.0 as f32, p.1 as f32);
    let mut path = Path::new(f(points[0]));
    for &p in &points[1..] {
        path = path.line_to(f(p), 1.0);
    }
    let rest = length.saturating_sub(points.len());
    if rest > 0 {
        path = path.pause(rest as f32);
    }
    path
}

/// The fingertip's positions (camera px, tremor included), one per frame:
/// those shown and those the person has planned.
struct Hand<'a> {
    points: Vec<(f64, f64)>,
    tremor: (f64, f64),
    user: &'a ModelUser,
}

impl Hand<'_> {
    /// Where the hand will be at the end of its plan, tremor aside.
    fn rest(&self) -> (f64, f64) {
        let last = self.points[self.points.len() - 1];
        (last.0 - self.tremor.0, last.1 - self.tremor.1)
    }

    /// Plans `frames` more at `at` (tremor aside).
    fn push(&mut self, at: (f64, f64), rng: &mut Xoshiro256PlusPlus) {
        self.tremor = self.user.tremor(self.tremor, rng);
        self.points
            .push((at.0 + self.tremor.0, at.1 + self.tremor.1));
    }

    /// Plans a still hold of `frames`.
    fn hold(&mut self, frames: usize, rng: &mut Xoshiro256PlusPlus) {
        let at = self.rest();
        for _ in 0..frames {
            self.push(at, rng);
        }
    }

    /// Plans a minimum-jerk stroke to `to` over `frames`.
    fn stroke(&mut self, to: (f64, f64), frames: usize, rng: &mut Xoshiro256PlusPlus) {
        let here = self.rest();
        for j in 1..=frames {
            let tau = j as f64 / frames as f64;
            let s = tau * tau * tau * (10.0 - 15.0 * tau + 6.0 * tau * tau);
            self.push(
                (here.0 + s * (to.0 - here.0), here.1 + s * (to.1 - here.1)),
                rng,
            );
        }
    }
}

/// One run of `task` through `chain`, selected by `click` with
/// `targeting`, for the model user `user`; `seed` seeds the person's noise
/// and the scene.
///
/// # Errors
///
/// A scene, tracker or pointer that cannot be made (none is expected with
/// the project's own looks).
pub fn run(
    chain: Chain,
    click: ClickBy,
    targeting: Targeting,
    task: Task,
    user: &ModelUser,
    seed: u64,
) -> Result<Run, Error> {
    let config = pointer_config(chain);
    let mut pointer = Pointer::new(config)?;
    let gain = f64::from(pointer.pixel_gain());
    let sign_x = if config.mirror { -1.0 } else { 1.0 };
    let mut rng = Xoshiro256PlusPlus::seed_from_u64(
        seed.wrapping_mul(0x9E37_79B9_7F4A_7C15) ^ 0x6d6f_6465_6c5f_7573,
    );
    let centres = layout(TARGETS, PAGE.0 / 2.0, PAGE.1 / 2.0, task.amplitude);
    let order = sequence(TARGETS);
    let frame_ms = 1000.0 / FPS;
    let reaction = (user.reaction_ms / frame_ms).round().max(1.0) as usize;
    let timeout = (TRIAL_TIMEOUT_MS / frame_ms).round() as usize;
    // The scene's fixed length: every trial timing out, with its waits.
    let length = order.len() * (timeout + 4 * reaction) + 1;
    let mut camera = match chain {
        Chain::Mouse => None,
        Chain::Camera(config) => Some(Camera {
            config,
            seed,
            scene: None,
            tracker: None,
            rgba: vec![0; (CAMERA.0 * CAMERA.1 * 4) as usize],
            length,
        }),
    };
    let start = (f64::from(CAMERA.0) / 2.0, f64::from(CAMERA.1) / 2.0);
    let mut hand = Hand {
        points: vec![start],
        tremor: (0.0, 0.0),
        user,
    };
    hand.hold(reaction, &mut rng);

    let mut out = Run::default();
    let mut k = 0; // the index into `order` of the target aimed at
    let mut trial_start = 0;
    let mut from = centres[order[0]];
    let (mut inside_before, mut entries) = (false, 0usize);
    let mut replan = true;
    let mut i = 0;
    while k < order.len() && i < length {
        let tip = match camera.as_mut() {
            None => Some((hand.points[i].0 as f32, hand.points[i].1 as f32)),
            Some(cam) => {
                let (tip, lost) = cam.tip(i, &hand.points, replan)?;
                out.lost_frames += usize::from(lost);
                tip
            }
        };
        replan = false;
        let s = pointer.update(tip, i as f64 * frame_ms);
        out.frames += 1;
        let target = centres[order[k]];
        let cursor = (f64::from(s.x), f64::from(s.y));
        let on = targeting.on(cursor, &centres, task.width);
        let inside = on == Some(order[k]);
        entries += usize::from(inside && !inside_before);
        inside_before = inside;

        // The person looks when their plan has run out.
        let looks = i + 1 == hand.points.len();
        let by_dwell = click == ClickBy::Dwell && s.click;
        let by_switch = click == ClickBy::Switch && looks && inside;
        let timed_out = i - trial_start >= timeout;
        if by_dwell || by_switch || timed_out {
            if k > 0 {
                out.trials.push(Trial {
                    from,
                    to: target,
                    select: cursor,
                    time_ms: (i - trial_start) as f64 * frame_ms,
                });
                out.re_entries += entries.saturating_sub(1);
                out.misses += usize::from(!inside);
                out.failures += usize::from(!(by_dwell || by_switch));
            }
            from = cursor;
            k += 1;
            trial_start = i;
            (inside_before, entries) = (false, 0);
            // The next target is known before this one is selected (the
            // ring shows it): its first look comes at once.
            hand.points.truncate(i + 1);
            hand.hold(1, &mut rng);
            replan = true;
        } else if looks {
            if inside {
                hand.hold(reaction, &mut rng);
            } else {
                // A submovement from where the cursor is seen to the target.
                let ms = user.submovement_ms(distance(cursor, target), task.width);
                let end = user.aim(cursor, target, ms, &mut rng);
                let here = hand.rest();
                let to = keep_in_view((
                    here.0 + sign_x * (end.0 - cursor.0) / gain,
                    here.1 + (end.1 - cursor.1) / gain,
                ));
                hand.stroke(to, (ms / frame_ms).round().max(1.0) as usize, &mut rng);
                hand.hold(reaction, &mut rng);
            }
            replan = true;
        }
        i += 1;
    }
    Ok(out)
}

/// Keeps a planned fingertip at least a tape's reach inside the camera's
/// frame (a person keeps their hand in view).
fn keep_in_view(p: (f64, f64)) -> (f64, f64) {
    let margin = 40.0;
    (
        p.0.clamp(margin, f64::from(CAMERA.0) - margin),
        p.1.clamp(margin, f64::from(CAMERA.1) - margin),
    )
}

fn distance(a: (f64, f64), b: (f64, f64)) -> f64 {
    (a.0 - b.0).hypot(a.1 - b.1)
}
