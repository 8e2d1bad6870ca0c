//! Synthetic webcam scenes with exact ground truth: the tests, the
//! benchmarks, the evaluations and the page's no-camera demo all run on
//! them.
//!
//! A [`Scene`] is a short clip of a light desk seen from above, a skin-coloured
//! finger coming from a hand at the bottom of the view, and the fingertip
//! wrapped in red electrical tape, moving along a [`Path`] made of
//! minimum-jerk segments ([`min_jerk`]). Every frame comes with the exact
//! position of the tape ([`Scene::truth`]), so trackers can be scored without
//! hand labelling.
//!
//! The named scenes ([`SCENE_NAMES`]) reproduce the situations of the thesis
//! (slow handwriting "518", a fast circle with reversals, a sudden jump) and of
//! its future work (the tip leaving the view, a red distractor, lighting and
//! white-balance drift, blur, noise and JPEG blocking). They are the
//! regression cases: each is one designed path, and the tests guard them.
//!
//! # Held-out scenes
//!
//! The held-out scenes ([`FAMILY_SCENE_NAMES`], `family/degradation`, e.g.
//! `Scene::named("targets/jpeg", 101)`) are drawn from their seed: a
//! *family* of paths (`scribble`: handwriting; `targets`: point-to-point
//! moves with rests; `orbits`: circles and ellipses with reversals; `edge`:
//! to and past the frame's borders, out, a fast sweep across, and back;
//! `margins`: the same situations by other shapes, loops past a border and
//! diagonal sweeps past a corner), with strokes up to 25–28 px/frame at
//! 352×240 (the `edge` sweeps 45–55, the `margins` sweeps 40–60),
//! seen with a *degradation* (`clean`; `jpeg`: a real JPEG round trip at
//! quality 45 with signal-dependent noise and full motion blur; `drift`:
//! lighting and white-balance drift; `distractor`: a red object on the desk
//! and lighting drift). [`Scene::named_with_size`] draws them for any frame
//! size, with the tape `16 · height / 240` px wide; speeds and sizes scale
//! with it. [`Split`] says which of them may be tuned on and which are
//! reported: the tuning never sees the report's families, seeds or
//! distractor.
//!
//! # The facing stage
//!
//! The same machinery ([`Scene`], [`HandScene`]) also renders a webcam
//! facing the person who points ([`Stage::Facing`], module `facing`): a
//! room behind, head and shoulders (face, eyes, eyebrows, nose, ears,
//! hair, lips natural or with lipstick, neck, clothes of many colours), the
//! hand raised in front with the forearm coming up from below, six skin
//! tones across Fitzpatrick I–VI ([`SkinTone`]), daylight, warm, cool, dim
//! and backlit rooms ([`Light`]), auto-exposure and auto-white-balance
//! over the clip, 15 and 30 fps, and real codecs natively (MJPEG; H.264
//! behind the feature `real-h264`). Its scenes are named `family/look`
//! ([`FACING_SCENE_NAMES`]). [`Scene::label_at`] says what any pixel shows
//! ([`Label`]), on either stage.
//!
//! # What is rendered on the desk
//!
//! * The desk: off-white/beige, a smooth low-frequency texture (summed
//!   sinusoids and value noise), static fine grain and a slight vignette. It
//!   is computed once per scene.
//! * A shadow of finger, hand and forearm, offset down-right and soft.
//! * The hand (an ellipse) and forearm (a wide capsule leaving the view), and
//!   the finger: a capsule `tape_size` wide with cylindrical shading. The
//!   hand follows the tip with a lag, so the finger's direction changes
//!   naturally with the motion.
//! * The tape: the last `tape_size` pixels of the finger (its rounded cap and
//!   the cylinder behind it), red with cylindrical shading and a specular
//!   stripe.
//! * Optional: motion blur (the moving parts are averaged over sub-frame
//!   positions within the exposure), lighting drift, white-balance drift, a
//!   static red distractor, JPEG compression ([`JpegCodec`]): either
//!   JPEG-like blocking (a real 8×8 DCT quantisation of Y and 4:2:0 Cb/Cr
//!   with the JPEG Annex K tables, what the named scenes use), or, with the
//!   crate feature `real-jpeg` (native only, not in the wasm module), a real
//!   baseline JPEG encode and decode of each frame.
//! * Sensor noise: Gaussian per channel, from a generator seeded by
//!   `(scene seed, frame index)`, so frame `i` does not depend on render
//!   order: read noise of a fixed σ, and optionally shot noise that grows
//!   with the signal (`σ² = a·I + b`, [`SceneConfig::shot_noise`]).
//!
//! # Ground truth
//!
//! The truth of a frame is the centroid of the tape's area: what a colour
//! tracker sees is the marker, not the finger's end. The tape is the
//! finger's rounded cap (a half disc of radius `r = tape_size / 2` about the
//! point on the [`Path`]) and the band `tape_size` wide and `r` long behind
//! it, so its centroid lies on the finger's axis `r / (3π/2 + 6)` ≈ 0.093 r
//! behind the cap's centre, towards the hand (0.75 px for 16 px tape, 2.2 px
//! for 48 px). The shading and the specular stripe are left out on purpose:
//! the truth is the marker's shape, whatever a tracker's colour model makes
//! of its brighter and darker parts. On noiseless frames the centroid of the
//! clearly red pixels lies within 0.003 tape widths of it along the finger
//! (the cap's centre is 0.047 away) and 0.015 across, where the specular
//! stripe on one side is too pale to count; other red classifiers put
//! their centroid 0.044 to 0.063 tape widths behind the cap's centre. A
//! window of `tape_size + 2` pixels centred there covers the tape.
//!
//! The truth is `None` when less than half of the tape's area lies inside
//! the frame (the area is measured on the tape's shape at the frame time,
//! with pixel `(x, y)` covering `[x − ½, x + ½) × [y − ½, y + ½)`); so the
//! truth point itself may lie up to a few pixels outside the frame while the
//! truth is still `Some`. With motion blur the truth is the centroid at the
//! middle of the exposure. [`Scene::tip`] is the same point in every frame,
//! in view or not.
//!
//! # Determinism
//!
//! A scene is a pure function of `(name, seed, config)`. For a named scene
//! the seed changes the noise, the desk grain and small jitter of the path (a
//! few pixels, a few percent of each segment's duration), never the overall
//! shape; a held-out scene's seed draws its whole path as well. Random
//! numbers come from `Xoshiro256PlusPlus`, which gives the same stream on
//! 32- and 64-bit targets (`SmallRng` does not), and the transcendental
//! functions from the pure-Rust `libm` crate on every target, so native and
//! wasm renders do the same arithmetic.
//!
//! # Where each part lives
//!
//! * [`Path`] and [`min_jerk`] (`path.rs`): the trajectory.
//! * [`SCENE_NAMES`], [`FAMILY_SCENE_NAMES`], [`Scene::named`] and
//!   [`SceneConfig::named`] (`named.rs`): the named scenes' paths and looks,
//!   and the held-out scenes' names.
//! * `facing/`: the facing stage (see its module documentation);
//!   `label.rs` ([`Label`]); `h264_round_trip.rs`: H.264 (feature
//!   `real-h264`).
//! * `family.rs` ([`FAMILY_NAMES`]): the held-out scenes' paths;
//!   `degradation.rs` ([`DEGRADATION_NAMES`]): their looks; [`Split`]
//!   (`split.rs`): the tune and report sides.
//! * [`SceneConfig`] (`scene_config.rs`): the look, checked.
//! * [`Scene`] (`scene.rs`): per-frame poses and truth, rendering a frame.
//! * `render.rs`: the geometry and shading of finger, hand and forearm;
//!   `desk.rs`: the static desk and the distractor; `degrade.rs`: motion
//!   blur, lighting and white-balance drift, sensor noise; `jpeg.rs`: the
//!   JPEG simulator; `jpeg_round_trip.rs`: the real JPEG codec (feature
//!   `real-jpeg`); `random.rs`: the seeded random streams.
//! * [`training_strokes`] (`training.rs`): strokes for pre-learning a
//!   motion model.
//! * [`frame_stamp`]: a frame's index written into its pixels, so that a
//!   browser test can tell which frame a camera (or the page's demo)
//!   delivered.

#![forbid(unsafe_code)]

mod clip;
mod degradation;
mod degrade;
mod desk;
mod facing;
mod family;
pub mod frame_stamp;
#[cfg(feature = "real-h264")]
mod h264_round_trip;
mod hand_scene;
mod hand_script;
mod jpeg;
#[cfg(feature = "real-jpeg")]
mod jpeg_round_trip;
mod label;
mod named;
mod path;
mod random;
mod render;
mod scene;
mod scene_config;
mod split;
mod training;

pub use clip::{write_scene, write_scene_with};
pub use degradation::DEGRADATION_NAMES;
pub use facing::{
    Cloth, FACING_FAMILY_NAMES, FACING_LOOK_NAMES, FACING_SCENE_NAMES, FacingSetup, Light, Palette,
    Pattern, SkinTone, Stage,
};
pub use family::FAMILY_NAMES;
pub use hand_scene::{BLUE_TAPE, GREEN_TAPE, HAND_DEGRADATION_NAMES, HAND_SCENE_NAMES, HandScene};
pub use hand_script::HAND_FAMILY_NAMES;
pub use label::Label;
pub use named::{FAMILY_SCENE_NAMES, SCENE_NAMES};
pub use path::{Path, min_jerk};
pub use scene::Scene;
pub use scene_config::{Chroma, DEFAULT_HEIGHT, DEFAULT_WIDTH, JpegCodec, SceneConfig};
pub use split::{SPLIT_NAMES, SPLIT_SIZES, Split, SplitCase};
pub use training::training_strokes;
