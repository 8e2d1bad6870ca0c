//! [`HandScene`]: a two-marker scene, the index fingertip taped red and
//! the thumb tip taped blue (or green), with the exact truth of both tips
//! and of the gesture script's pinches and scrolls.

use super::degradation::Degradation;
use super::desk::place_distractor;
use super::facing::{Person, facing_look_of, linear_from_srgb8};
use super::hand_script::{HandFamily, HandStage, Script};
use super::label::Label;
use super::path::Path;
use super::render::{Pose, PoseGeom, TAPE_CENTROID_BEHIND, ThumbGeom};
use super::{DEFAULT_HEIGHT, Scene, SceneConfig};
use finger_mouse::Error;
use finger_mouse::frame::{Rect, check_dimensions};
use glam::Vec2;

/// The thumb's blue tape.
pub const BLUE_TAPE: [u8; 3] = [30, 72, 190];
/// The thumb's green tape.
pub const GREEN_TAPE: [u8; 3] = [40, 150, 60];
/// The look-alike's colour beside [`BLUE_TAPE`] (a blue lid on the desk, a
/// blue mug in a facing scene's room).
const BLUE_LOOKALIKE: [f32; 3] = [36.0, 80.0, 182.0];

/// The names of the two-marker scenes' looks: `clean` (read noise σ =
/// 2.5), `blur` (full-exposure motion blur and shot noise, no
/// compression: what the wasm module can render), `jpeg` (as the
/// single-marker `jpeg`: blur, shot noise and a real JPEG round trip at
/// quality 45, needing the `real-jpeg` feature) and `drift` (lighting and
/// white-balance drift).
pub const HAND_DEGRADATION_NAMES: &[&str] = &["clean", "blur", "jpeg", "drift"];

/// The two-marker scenes' names, `family/look`: each of
/// [`HAND_FAMILY_NAMES`](super::HAND_FAMILY_NAMES) with each of [`HAND_DEGRADATION_NAMES`].
pub const HAND_SCENE_NAMES: &[&str] = &[
    "click/clean",
    "click/blur",
    "click/jpeg",
    "click/drift",
    "drag/clean",
    "drag/blur",
    "drag/jpeg",
    "drag/drift",
    "scroll/clean",
    "scroll/blur",
    "scroll/jpeg",
    "scroll/drift",
    "near/clean",
    "near/blur",
    "near/jpeg",
    "near/drift",
    "occlusion/clean",
    "occlusion/blur",
    "occlusion/jpeg",
    "occlusion/drift",
    "pointing/clean",
    "pointing/blur",
    "pointing/jpeg",
    "pointing/drift",
    "lookalike/clean",
    "lookalike/blur",
    "lookalike/jpeg",
    "lookalike/drift",
];

/// A synthetic clip of a hand with two taped tips: the index fingertip
/// (red, the pointer) and the thumb tip (blue by default), following a
/// gesture script ([`HAND_FAMILY_NAMES`](super::HAND_FAMILY_NAMES)), with exact truth per frame.
///
/// It is a [`Scene`] (the desk, the index finger, hand and forearm, the
/// camera's degradations) with a thumb: a capsule as wide as the finger
/// from the hand's side to its tip, the tip taped over its last tape width,
/// drawn over the hand and over the finger (under it in half the
/// `occlusion` scenes). The thumb tip's position is the script's offset
/// from the index tip in the finger's own frame, so it follows the hand.
///
/// Truth, as for [`Scene`]: each tip's truth is the centroid of its tape's
/// area, `None` when less than half of that area is in view, here also
/// when the other digit covers more than half of it. [`pressed`] is the
/// script's pinch, from the frame at which the closing thumb's tape touches
/// the index's (or covers it, in `occlusion`) to the frame before it starts
/// to open; [`scroll_dy`] the index tip's vertical move during a scroll
/// (after a pinch held still for at least 300 ms).
///
/// [`pressed`]: HandScene::pressed
/// [`scroll_dy`]: HandScene::scroll_dy
///
/// # Examples
///
/// ```
/// use finger_mouse_scenes::HandScene;
/// let scene = HandScene::named("click/clean", 3).unwrap();
/// let mut rgba = vec![0u8; scene.width() as usize * scene.height() as usize * 4];
/// scene.render_mut(0, &mut rgba).unwrap();
/// let (x, y) = scene.thumb_truth(0).unwrap();
/// let i = (y.round() as usize * scene.width() as usize + x.round() as usize) * 4;
/// assert!(rgba[i + 2] > 110 && rgba[i] < 80); // the thumb's tape is blue
/// let pinched = (0..scene.len()).filter(|&i| scene.pressed(i)).count();
/// assert!(pinched > 10);
/// ```
#[derive(Debug, Clone)]
pub struct HandScene {
    /// The index finger, the hand, the desk and the camera.
    scene: Scene,
    /// The thumb's offset from the index tip, tape widths.
    thumb: Path,
    side: f32,
    thumb_on_top: bool,
    thumb_tape: [f32; 3],
    thumb_tips: Vec<Vec2>,
    index_truth: Vec<Option<Vec2>>,
    thumb_truth: Vec<Option<Vec2>>,
    presses: Vec<(f32, f32)>,
    scrolls: Vec<(f32, f32)>,
}

/// The family and look of a two-marker scene's name.
fn hand_scene(name: &str) -> Result<(HandFamily, SceneConfig), Error> {
    let unknown = || Error::UnknownName {
        kind: "hand scene",
        name: name.to_string(),
        known: HAND_SCENE_NAMES,
    };
    let (f, d) = name.split_once('/').ok_or_else(unknown)?;
    let family = HandFamily::from_name(f).ok_or_else(unknown)?;
    let config = match d {
        "blur" => SceneConfig {
            noise_sigma: 2.0,
            shot_noise: 0.2,
            motion_blur: 1.0,
            ..SceneConfig::default()
        },
        "clean" | "jpeg" | "drift" => Degradation::from_name(d).ok_or_else(unknown)?.config(),
        _ => match facing_look_of(name) {
            Some(look) => look.config(),
            None => return Err(unknown()),
        },
    };
    Ok((family, config))
}

impl HandScene {
    /// The two-marker scene `name` (one of [`HAND_SCENE_NAMES`]) at 352×240.
    ///
    /// # Errors
    ///
    /// As [`HandScene::named_with_size`].
    pub fn named(name: &str, seed: u64) -> Result<HandScene, Error> {
        HandScene::named_with_size(name, seed, 352, 240)
    }

    /// The two-marker scene `name` for a `width × height` frame: the script
    /// drawn from `seed` in design px (the frame 240 high) and scaled with
    /// the tape, `16 · height / 240` px wide (16, 32 and 48 px at 352×240,
    /// 640×480 and 1280×720).
    ///
    /// ```
    /// use finger_mouse_scenes::HandScene;
    /// let s = HandScene::named_with_size("drag/clean", 1, 640, 480).unwrap();
    /// assert_eq!((s.width(), s.tape_size()), (640, 32.0));
    /// ```
    ///
    /// # Errors
    ///
    /// [`Error::UnknownName`] for a name not in [`HAND_SCENE_NAMES`];
    /// [`Error::Dimensions`] for a frame size out of range or narrower than
    /// 4/3 of 200 design px; [`Error::InvalidParameter`] for a `…/jpeg`
    /// scene without the `real-jpeg` feature.
    pub fn named_with_size(
        name: &str,
        seed: u64,
        width: u32,
        height: u32,
    ) -> Result<HandScene, Error> {
        check_dimensions(width, height)?;
        let (family, mut config) = hand_scene(name)?;
        let k = height as f32 / DEFAULT_HEIGHT as f32;
        let frame = Vec2::new(width as f32, height as f32) / k;
        if frame.x < 200.0 || frame.y < 150.0 {
            return Err(Error::Dimensions { width, height });
        }
        config.width = width;
        config.height = height;
        config.tape_size = (16.0 * k).clamp(4.0, 128.0);
        config.check()?;
        let lookalike = family == HandFamily::Lookalike;
        let facing = config.stage.facing().copied();
        let stage = match &facing {
            Some(setup) => HandStage::facing(&Person::drawn(seed, frame, setup, 0.0), frame),
            None => HandStage::new(frame, lookalike),
        };
        let mut script = family.script(seed, &stage);
        if config.fps != 30.0 && facing.is_some() {
            script = script.retimed(config.fps / 30.0);
        }
        let index = script.index.transformed(k, Vec2::ZERO);
        let scene = Scene::build(name.to_string(), index, config, seed, k)?;
        let mut hand = HandScene::with_script(scene, script, family.thumb_on_top(seed));
        if lookalike && facing.is_some() {
            // A blue mug on a shelf in the room.
            hand.scene.set_facing_world(Some(BLUE_LOOKALIKE));
        } else if lookalike {
            let tips: Vec<Vec2> = (0..hand.len())
                .flat_map(|i| [hand.scene.pose_at(i as f32).a, hand.thumb_tips[i]])
                .collect();
            let tape = config.tape_size;
            let place = place_distractor(&tips, width, height, tape, 62.0 * k)?;
            hand.scene.redraw_desk(Some((place, BLUE_LOOKALIKE)));
        }
        Ok(hand)
    }

    /// The scene of the index's `scene` with the thumb of `script`.
    fn with_script(scene: Scene, script: Script, thumb_on_top: bool) -> HandScene {
        let mut hand = HandScene {
            scene,
            thumb: script.thumb,
            side: script.side,
            thumb_on_top,
            thumb_tape: BLUE_TAPE.map(f32::from),
            thumb_tips: Vec::new(),
            index_truth: Vec::new(),
            thumb_truth: Vec::new(),
            presses: script.presses,
            scrolls: script.scrolls,
        };
        let n = hand.scene.len();
        let r = hand.scene.body().r;
        for i in 0..n {
            let t = i as f32;
            let pose = hand.scene.pose_at(t);
            let thumb = hand.thumb_at(pose, t);
            let tp = thumb.pose();
            hand.thumb_tips
                .push(tp.a + tp.d * (TAPE_CENTROID_BEHIND * r));
            let body = hand.scene.body();
            let index_seen = hand
                .scene
                .visible_fraction_where(pose, |q| thumb_on_top && thumb.covers(q, r));
            let thumb_seen = hand
                .scene
                .visible_fraction_where(tp, |q| !thumb_on_top && body.finger_covers(pose, q));
            let index_truth = hand.scene.truth(i).map(Vec2::from);
            hand.index_truth
                .push(index_truth.filter(|_| index_seen >= 0.5));
            hand.thumb_truth
                .push((thumb_seen >= 0.5).then_some(hand.thumb_tips[i]));
        }
        hand
    }

    /// The same scene with the thumb's tape of colour `rgb` (e.g.
    /// [`GREEN_TAPE`]); the truth does not change.
    pub fn with_thumb_tape(mut self, rgb: [u8; 3]) -> HandScene {
        self.thumb_tape = rgb.map(f32::from);
        self
    }

    /// The thumb at time `t`, the index's pose then being `pose`.
    fn thumb_at(&self, pose: Pose, t: f32) -> ThumbGeom {
        let body = self.scene.body();
        let off = self.thumb.at(t) * (2.0 * body.r);
        let a = pose.a + pose.d * off.x + pose.normal() * (self.side * off.y);
        let base = body.thumb_base(pose, self.side);
        // The facing stage draws in linear light.
        let tape = match self.scene.facing_world() {
            Some(_) => linear_from_srgb8(self.thumb_tape),
            None => self.thumb_tape,
        };
        ThumbGeom::new(a, base, tape, self.thumb_on_top)
    }

    /// The scene's name, `family/look`.
    pub fn name(&self) -> &str {
        self.scene.name()
    }

    /// The seed it was made with.
    pub fn seed(&self) -> u64 {
        self.scene.seed()
    }

    /// Its look.
    pub fn config(&self) -> &SceneConfig {
        self.scene.config()
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.scene.len()
    }

    /// Always false: a scene has at least one frame.
    pub fn is_empty(&self) -> bool {
        self.scene.is_empty()
    }

    /// Frame width in pixels.
    pub fn width(&self) -> u32 {
        self.scene.width()
    }

    /// Frame height in pixels.
    pub fn height(&self) -> u32 {
        self.scene.height()
    }

    /// Frames per second.
    pub fn fps(&self) -> f32 {
        self.scene.fps()
    }

    /// Side of either tape, px.
    pub fn tape_size(&self) -> f32 {
        self.scene.tape_size()
    }

    /// The centroid of the index's tape in frame `i`; `None` when less than
    /// half of it is in view or uncovered by the thumb, or past the end.
    pub fn index_truth(&self, i: usize) -> Option<(f32, f32)> {
        self.index_truth.get(i).copied().flatten().map(Into::into)
    }

    /// The centroid of the thumb's tape in frame `i`; `None` when less than
    /// half of it is in view or uncovered by the finger, or past the end.
    pub fn thumb_truth(&self, i: usize) -> Option<(f32, f32)> {
        self.thumb_truth.get(i).copied().flatten().map(Into::into)
    }

    /// The centroid of the index's tape in frame `i`, seen or not (`None`
    /// only past the end).
    pub fn index_tip(&self, i: usize) -> Option<(f32, f32)> {
        self.scene.tip(i)
    }

    /// The centroid of the thumb's tape in frame `i`, seen or not.
    pub fn thumb_tip(&self, i: usize) -> Option<(f32, f32)> {
        self.thumb_tips.get(i).copied().map(Into::into)
    }

    /// Whether the script pinches in frame `i`.
    pub fn pressed(&self, i: usize) -> bool {
        let t = i as f32;
        self.presses.iter().any(|&(a, b)| a <= t && t < b)
    }

    /// The pinches, as `(first, last + 1)` frames: pressed from `first`
    /// through `last`.
    pub fn presses(&self) -> impl Iterator<Item = (usize, usize)> + '_ {
        self.presses
            .iter()
            .map(|&(a, b)| (a.ceil() as usize, b.ceil() as usize))
    }

    /// The intended scroll of frame `i`: the index tip's vertical move
    /// since frame `i − 1`, camera px (down positive), while the script
    /// scrolls; 0 otherwise.
    pub fn scroll_dy(&self, i: usize) -> f32 {
        if i == 0 {
            return 0.0;
        }
        let (t0, t1) = ((i - 1) as f32, i as f32);
        let path = self.scene.path();
        self.scrolls
            .iter()
            .filter(|&&(a, b)| a < t1 && t0 < b)
            .map(|&(a, b)| path.at(t1.min(b)).y - path.at(t0.max(a)).y)
            .sum()
    }

    /// The index's starting window, as [`Scene::initial_box`].
    pub fn initial_box(&self) -> Rect {
        self.scene.initial_box()
    }

    /// The thumb's starting window: a square `ceil(tape_size) + 2` px wide
    /// centred on its truth in frame 0 (inside the frame).
    pub fn thumb_box(&self) -> Rect {
        self.scene
            .box_around(self.thumb_truth[0].unwrap_or(self.thumb_tips[0]))
    }

    /// The bounding box of the look-alike of the thumb's colour, if the
    /// scene has one.
    pub fn lookalike_box(&self) -> Option<Rect> {
        self.scene.distractor_box()
    }

    /// Whether the thumb is drawn over the finger.
    pub fn thumb_on_top(&self) -> bool {
        self.thumb_on_top
    }

    /// Renders frame `i` into `rgba` (tightly packed, `width × height × 4`
    /// bytes, alpha 255), allocating nothing but what [`Scene::render_mut`]
    /// does.
    ///
    /// # Errors
    ///
    /// As [`Scene::render_mut`].
    pub fn render_mut(&self, i: usize, rgba: &mut [u8]) -> Result<(), Error> {
        self.scene.render_with(i, rgba, &|t| self.pose_geom(t))
    }

    /// The index's and thumb's shapes at time `t`.
    fn pose_geom(&self, t: f32) -> PoseGeom {
        let pose = self.scene.pose_at(t);
        PoseGeom::new(pose, self.scene.body()).with_thumb(self.thumb_at(pose, t))
    }

    /// What the pixel at `(x, y)` of frame `i` shows, as
    /// [`Scene::label_at`], the thumb and its tape included.
    ///
    /// ```
    /// use finger_mouse_scenes::{HandScene, Label};
    /// let s = HandScene::named("click/clean", 3).unwrap();
    /// let (x, y) = s.thumb_truth(0).unwrap();
    /// assert_eq!(s.label_at(0, x, y), Label::ThumbTape);
    /// ```
    pub fn label_at(&self, i: usize, x: f32, y: f32) -> Label {
        self.scene
            .label_with(i, Vec2::new(x, y), &|t| self.pose_geom(t))
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;

    fn frame(s: &HandScene, i: usize) -> Vec<u8> {
        let mut rgba = vec![0u8; s.width() as usize * s.height() as usize * 4];
        s.render_mut(i, &mut rgba).unwrap();
        rgba
    }

    fn at(s: &HandScene, rgba: &[u8], p: (f32, f32)) -> [u8; 3] {
        let k = (p.1.round() as usize * s.width() as usize + p.0.round() as usize) * 4;
        [rgba[k], rgba[k + 1], rgba[k + 2]]
    }

    #[test]
    fn truths_lie_on_their_tapes() {
        for name in [
            "click/clean",
            "occlusion/clean",
            "scroll/clean",
            "lookalike/clean",
        ] {
            for seed in 1..=2 {
                let s = HandScene::named(name, seed).unwrap();
                let (mut red, mut blue) = (0, 0);
                for i in (0..s.len()).step_by(4) {
                    let rgba = frame(&s, i);
                    if let Some(p) = s.index_truth(i) {
                        let [r, g, b] = at(&s, &rgba, p);
                        assert!(r > 100 && r > 2 * g && r > 2 * b, "{name}/{seed} {i}");
                        red += 1;
                    }
                    if let Some(p) = s.thumb_truth(i) {
                        let [r, g, b] = at(&s, &rgba, p);
                        assert!(
                            b > 100 && b > 2 * r && b > g,
                            "{name}/{seed} {i}: {r} {g} {b}"
                        );
                        blue += 1;
                    }
                }
                assert!(
                    red > s.len() / 8 && blue > s.len() / 8,
                    "{name}: {red} {blue}"
                );
            }
        }
    }

    #[test]
    fn occlusion_hides_one_marker_and_pinches_are_close() {
        for seed in 1..=2 {
            let s = HandScene::named("occlusion/clean", seed).unwrap();
            let hidden = (0..s.len())
                .filter(|&i| match s.thumb_on_top() {
                    true => s.index_truth(i).is_none(),
                    false => s.thumb_truth(i).is_none(),
                })
                .count();
            assert!(hidden > 15, "{seed}: {hidden}");
        }
        let s = HandScene::named("click/clean", 1).unwrap();
        for i in 0..s.len() {
            let (a, b) = (s.index_tip(i).unwrap(), s.thumb_tip(i).unwrap());
            let d = (a.0 - b.0).hypot(a.1 - b.1) / s.tape_size();
            if s.pressed(i) {
                assert!(d < 1.3, "frame {i}: {d}");
            } else {
                assert!(d > 0.95, "frame {i}: {d}");
            }
        }
        assert_eq!(s.presses().count(), 5);
    }

    #[test]
    fn scroll_dy_sums_to_the_scrolls_and_needs_a_still_pinch() {
        let s = HandScene::named("scroll/clean", 2).unwrap();
        let total: f32 = (0..s.len()).map(|i| s.scroll_dy(i).abs()).sum();
        assert!(total > 100.0, "{total}");
        for i in 1..s.len() {
            if s.scroll_dy(i) != 0.0 {
                assert!(s.pressed(i) && s.pressed(i - 1), "frame {i}");
                assert!(
                    (0..10).all(|k| s.pressed(i - 1 - k)),
                    "a still pinch before {i}"
                );
            }
        }
        let names: Vec<_> = HAND_SCENE_NAMES
            .iter()
            .filter(|n| !n.ends_with("jpeg"))
            .collect();
        for name in names {
            let s = HandScene::named_with_size(name, 3, 640, 480).unwrap();
            assert!(
                s.index_truth(0).is_some() && s.thumb_truth(0).is_some(),
                "{name}"
            );
            assert_eq!(s.lookalike_box().is_some(), name.starts_with("lookalike"));
        }
        assert!(HandScene::named("nope/clean", 1).is_err());
        assert!(HandScene::named("click/nope", 1).is_err());
    }

    #[test]
    fn rendering_is_deterministic_and_green_is_green() {
        let s = HandScene::named("drag/blur", 4).unwrap();
        assert_eq!(frame(&s, 30), frame(&s.clone(), 30));
        let g = s.clone().with_thumb_tape(GREEN_TAPE);
        let rgba = frame(&g, 0);
        let [r, gr, b] = at(&g, &rgba, g.thumb_truth(0).unwrap());
        assert!(gr > 100 && gr > 2 * r && gr > 2 * b, "{r} {gr} {b}");
    }
}
