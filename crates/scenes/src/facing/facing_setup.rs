//! [`FacingSetup`]: what a facing scene's seed chooses from, and how its
//! camera behaves.

use super::light::Light;
use super::palette::Palette;
use finger_mouse::error::{Error, check_range};

/// A facing scene's choices: the person, the light and the camera. The
/// scene's seed draws the concrete person (skin tone, face, hair, clothes,
/// lips), room and light from them ([`Stage::Facing`](super::Stage)).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FacingSetup {
    /// The Fitzpatrick types (1 to 6) the seed draws the skin tone from
    /// ([`SkinTone`](super::SkinTone)).
    pub skin_types: &'static [u8],
    /// The room's light.
    pub light: Light,
    /// Whether the clothes are of the red family (red, maroon, pink,
    /// orange, …) rather than the others.
    pub red_clothes: bool,
    /// Whether the lips wear a lipstick (a red or pink of the palette)
    /// rather than their natural colour.
    pub lipstick: bool,
    /// Whether the person talks (the lips part and close, 3–5 syllables a
    /// second, in bursts).
    pub talking: bool,
    /// Which side's colours the seed chooses from; `None`: the seed's own
    /// ([`Palette::of_seed`]).
    pub palette: Option<Palette>,
    /// Whether the camera has just been opened: its auto-exposure and
    /// auto-white-balance start from their defaults and settle over the
    /// first second or two, rather than settled from frame 0.
    pub camera_opens: bool,
    /// The sensor's read noise at unit gain, linear light (0 to 0.05); it
    /// grows with the gain the auto-exposure sets.
    pub read_noise: f32,
    /// The sensor's shot noise at unit gain (0 to 0.01): the variance of a
    /// channel of linear level `v` is `shot_noise · gain · v` (plus the
    /// read noise's).
    pub shot_noise: f32,
}

impl Default for FacingSetup {
    /// Any skin tone, daylight, other clothes, natural lips, silent, the
    /// seed's side's colours, the camera settled, a webcam's noise.
    fn default() -> Self {
        FacingSetup {
            skin_types: &[1, 2, 3, 4, 5, 6],
            light: Light::Daylight,
            red_clothes: false,
            lipstick: false,
            talking: false,
            palette: None,
            camera_opens: false,
            read_noise: READ_NOISE,
            shot_noise: SHOT_NOISE,
        }
    }
}

/// A webcam's read noise at unit gain, linear light: 0.0015, about 0.5 of
/// an 8-bit level at mid grey; with [`SHOT_NOISE`], a small sensor's read
/// noise of about 2 electrons against a full well of about 1250.
pub(crate) const READ_NOISE: f32 = 0.0015;
/// A webcam's shot noise at unit gain: 0.0008, σ ≈ 3.6 8-bit levels at mid
/// grey (linear 0.18): the ~225 electrons a full well of ~1250 holds at
/// that level (σ/level = 1/√225).
pub(crate) const SHOT_NOISE: f32 = 0.0008;

impl FacingSetup {
    /// Checks every field against its documented range.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first field out of range.
    pub(crate) fn check(&self) -> Result<(), Error> {
        if self.skin_types.is_empty() || self.skin_types.iter().any(|t| !(1..=6).contains(t)) {
            return Err(Error::InvalidParameter {
                name: "skin_types",
                expected: "Fitzpatrick types from 1 to 6, at least one",
                value: format!("{:?}", self.skin_types),
            });
        }
        check_range(
            "read_noise",
            self.read_noise,
            0.0,
            0.05,
            "a number from 0 to 0.05",
        )?;
        check_range(
            "shot_noise",
            self.shot_noise,
            0.0,
            0.01,
            "a number from 0 to 0.01",
        )?;
        Ok(())
    }
}
