//! The facing stage: a webcam on a laptop or a monitor facing the person
//! who points, as someone who opens the page sits ([`Stage::Facing`]).
//!
//! # What is rendered
//!
//! Back to front, every size in *design px* (the tape 16 px wide, the
//! frame 240 high) scaled with the tape, every colour a reflectance under
//! D65 (8-bit sRGB, as a colour chart gives it) turned to linear light:
//!
//! * the room (`room.rs`, static, rendered once): a painted wall (six
//!   paints) under the light's fall-off, maybe a corner; on each side of
//!   the person a window (daylight outside, or the night's dark glass), a
//!   door, a shelf of books or a picture; and in some looks a look-alike,
//!   a mug of a tape's colour on a shelf;
//! * the person (`person.rs`): the body (shoulders, chest, a round neck, a
//!   V neck or an open collar, clothes solid, striped or checked, with
//!   folds) and the neck, then the head (hair behind, ears, the face with
//!   its shading, cheeks, eye sockets and nose, nostrils, eyes with white,
//!   iris, pupil, catchlight and lashes, eyebrows, lips, hair in front),
//!   each rendered once as a sprite (`sprite.rs`) and composited every
//!   frame where the head has swayed and the shoulders risen, the mouth
//!   drawn again each frame while the person talks;
//! * the hand (the desk's shapes and shading, `render.rs`): the index
//!   finger up with the tape on its tip, a fist, the forearm coming up from
//!   below the view, bare or in a sleeve of the clothes, the palm or the
//!   back of the hand towards the camera (lighter or darker), following
//!   the tip with a lag, averaged over the exposure (motion blur);
//! * the camera (`camera.rs`): the room light (its level and colour
//!   temperature as a Bradford von Kries scaling, `colour.rs`), the
//!   auto-white-balance and the auto-exposure over the clip, the sensor's
//!   shot and read noise grown by the gain, sRGB's transfer function; then
//!   the codec: none, MJPEG (the real JPEG round trip at 4:2:0 or 4:2:2)
//!   or H.264 (OpenH264, one rate-controlled encoder over the clip, native
//!   only).
//!
//! Skin tones: [`SkinTone`], one per Fitzpatrick type, in the published
//! ITA° classes. Lights: [`Light`]. Who wears what: [`Palette`], whose
//! colours differ between the split's sides. The looks and the path
//! families: [`FACING_LOOK_NAMES`], [`FACING_FAMILY_NAMES`].
//!
//! # Determinism
//!
//! A facing scene is a pure function of its name, seed and config, as a
//! desk scene is: every choice is drawn from the seed's streams (the
//! person's shape, their colours, their motion, the room, the hand and
//! the path each from a stream of its own, so that a look that changes one
//! choice, such as `tone1` … `tone6` the skin, keeps the others), and every
//! transcendental function is `libm`'s. H.264 is OpenH264's C++ and runs
//! natively only: a build gives the same clip on every run, in any order
//! of frames asked for, but two builds of the same source have been seen
//! to code a clip differently from some frame on (`wave/dim-h264`, seed
//! 205, from frame 34: a rate-control decision, the C++ code's own
//! floating point being outside this crate's control); the truth does not
//! change.

mod camera;
mod colour;
mod facing_family;
mod facing_look;
mod facing_setup;
mod facing_world;
mod light;
mod palette;
mod person;
mod room;
mod shape;
mod skin_tone;
mod sprite;
pub(crate) mod stage;

pub(crate) use colour::linear_from_srgb8;
pub use facing_family::FACING_FAMILY_NAMES;
pub(crate) use facing_family::{FacingFamily, FacingStage};
pub use facing_look::FACING_LOOK_NAMES;
pub(crate) use facing_look::FacingLook;
pub use facing_setup::FacingSetup;
pub(crate) use facing_world::{FacingWorld, facing_body};
pub use light::Light;
pub use palette::{Cloth, Palette, Pattern};
pub(crate) use person::Person;
pub use skin_tone::SkinTone;
pub use stage::Stage;

/// The facing scenes' names, `family/look`: each of
/// [`FACING_FAMILY_NAMES`] with each of [`FACING_LOOK_NAMES`].
pub const FACING_SCENE_NAMES: &[&str] = &[
    "reach/light",
    "reach/dark",
    "reach/tone1",
    "reach/tone2",
    "reach/tone3",
    "reach/tone4",
    "reach/tone5",
    "reach/tone6",
    "reach/red",
    "reach/backlit",
    "reach/cool",
    "reach/awb",
    "reach/mjpeg",
    "reach/dim-h264",
    "trace/light",
    "trace/dark",
    "trace/tone1",
    "trace/tone2",
    "trace/tone3",
    "trace/tone4",
    "trace/tone5",
    "trace/tone6",
    "trace/red",
    "trace/backlit",
    "trace/cool",
    "trace/awb",
    "trace/mjpeg",
    "trace/dim-h264",
    "point/light",
    "point/dark",
    "point/tone1",
    "point/tone2",
    "point/tone3",
    "point/tone4",
    "point/tone5",
    "point/tone6",
    "point/red",
    "point/backlit",
    "point/cool",
    "point/awb",
    "point/mjpeg",
    "point/dim-h264",
    "wave/light",
    "wave/dark",
    "wave/tone1",
    "wave/tone2",
    "wave/tone3",
    "wave/tone4",
    "wave/tone5",
    "wave/tone6",
    "wave/red",
    "wave/backlit",
    "wave/cool",
    "wave/awb",
    "wave/mjpeg",
    "wave/dim-h264",
];

/// The family and look of a facing scene's name `family/look`, or `None`
/// when the name is not one.
pub(crate) fn facing_scene(name: &str) -> Option<(FacingFamily, FacingLook)> {
    let (f, l) = name.split_once('/')?;
    Some((FacingFamily::from_name(f)?, FacingLook::from_name(l)?))
}

/// The look of a two-marker facing scene's name `family/look` (the family
/// one of the gesture scripts'), or `None`.
pub(crate) fn facing_look_of(name: &str) -> Option<FacingLook> {
    FacingLook::from_name(name.split_once('/')?.1)
}

#[cfg(test)]
mod tests;
