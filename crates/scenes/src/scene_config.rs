//! How a scene looks, apart from its path.

use super::facing::stage::Stage;
use finger_mouse::error::{Error, check_range};
use finger_mouse::frame::check_dimensions;

/// Width of the default frame, the thesis's 352×240.
pub const DEFAULT_WIDTH: u32 = 352;
/// Height of the default frame.
pub const DEFAULT_HEIGHT: u32 = 240;

/// How a scene looks, apart from its path.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneConfig {
    /// Frame width in pixels (32 to [`finger_mouse::frame::MAX_DIMENSION`]).
    pub width: u32,
    /// Frame height in pixels (32 to [`finger_mouse::frame::MAX_DIMENSION`]).
    pub height: u32,
    /// Frames per second (1 to 240): on the desk only reported, e.g. to the
    /// y4m header; on the facing stage also the clock of the person's
    /// motion and of the camera's adaptation (a facing family's path is
    /// drawn at 30 fps and runs the same motion over fewer frames at 15).
    pub fps: f32,
    /// Side of the red tape band, in pixels (4 to 128); the finger is as wide,
    /// and hand, forearm and shadow scale with it.
    pub tape_size: f32,
    /// Standard deviation of the per-channel Gaussian sensor noise, in 8-bit
    /// levels (0 to 64): the read noise, the same at every level. (The
    /// facing stage's camera has its own noise model,
    /// [`FacingSetup`](super::FacingSetup).)
    pub noise_sigma: f32,
    /// Shot noise, the part of the sensor noise that grows with the signal
    /// (0 to 4): the noise's variance in a channel of level `I` (after the
    /// lighting gains) is `shot_noise · I + noise_sigma²`. 0.2 gives σ ≈ 6.7
    /// on the desk (`I` ≈ 220) and ≈ 2.5 in the tape's green.
    pub shot_noise: f32,
    /// Exposure time as a fraction of the frame interval (0 to 1); 0 means no
    /// motion blur.
    pub motion_blur: f32,
    /// Amplitude of the global brightness drift over the clip (0 to 0.5):
    /// brightness is `1 + a·sin(2π·i/(n−1))`. On the facing stage it is the
    /// room light's drift, which the camera's auto-exposure follows.
    pub lighting_drift: f32,
    /// Amplitude of the white-balance drift (0 to 0.5): red gain goes from
    /// `1 + s` to `1 − s` and blue gain from `1 − s` to `1 + s` (warm → cool).
    /// On the facing stage it is the room light's colour drifting (the long
    /// and short cones' responses), which the camera's auto-white-balance
    /// follows.
    pub white_balance_shift: f32,
    /// Whether to place a static red object ≥ 60 px from every point of the
    /// path (for a held-out scene, 60 px times `tape_size / 16`); on the
    /// facing stage, a red mug on a shelf in the room.
    pub distractor: bool,
    /// JPEG compression at this quality (1 to 100), or none;
    /// [`SceneConfig::jpeg_codec`] says which codec.
    pub jpeg_quality: Option<u8>,
    /// The codec of [`SceneConfig::jpeg_quality`].
    pub jpeg_codec: JpegCodec,
    /// The chroma subsampling of the real JPEG codec ([`JpegCodec::Real`]):
    /// 4:2:0 (the default, and the simulated codec's only one) or 4:2:2
    /// (as many webcams' MJPEG).
    pub jpeg_chroma: Chroma,
    /// H.264 at this bitrate, kbit/s (50 to 20 000), over the whole clip
    /// (one rate-controlled encoder, the frames in order, decoded back), or
    /// none. Needs the crate feature `real-h264` (native only: OpenH264,
    /// built from source) and an even frame size; not with
    /// [`SceneConfig::jpeg_quality`].
    pub h264_kbps: Option<u32>,
    /// What the camera looks at: the desk (the default) or a person facing
    /// it.
    pub stage: Stage,
}

/// The chroma subsampling of a JPEG codec.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Chroma {
    /// Chroma at half the resolution both ways.
    #[default]
    S420,
    /// Chroma at half the resolution across, full down.
    S422,
}

/// The codec that compresses a scene's frames.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum JpegCodec {
    /// JPEG-like blocking: the 8×8 DCT quantisation of Y and 4:2:0 Cb/Cr
    /// with the JPEG Annex K tables, without the entropy coding. Allocates
    /// nothing per frame; the named scenes use it.
    #[default]
    Simulated,
    /// A real baseline JPEG encode and decode of every frame (4:2:0 chroma,
    /// box-averaged, the Annex K tables at the IJG quality scaling), by the
    /// pure-Rust `jpeg-encoder` and `jpeg-decoder`. Needs the crate feature
    /// `real-jpeg` (native tools and tests; not in the wasm module); without
    /// it a scene asking for it is an error. The codecs allocate on every
    /// frame.
    Real,
}

impl Default for SceneConfig {
    /// 352×240 at 30 fps, 16 px tape, read noise σ = 2.5, no effects.
    fn default() -> Self {
        SceneConfig {
            width: DEFAULT_WIDTH,
            height: DEFAULT_HEIGHT,
            fps: 30.0,
            tape_size: 16.0,
            noise_sigma: 2.5,
            shot_noise: 0.0,
            motion_blur: 0.0,
            lighting_drift: 0.0,
            white_balance_shift: 0.0,
            distractor: false,
            jpeg_quality: None,
            jpeg_codec: JpegCodec::Simulated,
            jpeg_chroma: Chroma::S420,
            h264_kbps: None,
            stage: Stage::Desk,
        }
    }
}

impl SceneConfig {
    /// Checks every field against its documented range.
    pub(super) fn check(&self) -> Result<(), Error> {
        check_dimensions(self.width, self.height)?;
        if self.width < 32 || self.height < 32 {
            return Err(Error::Dimensions {
                width: self.width,
                height: self.height,
            });
        }
        let ranges = [
            ("fps", self.fps, 1.0, 240.0, "a number from 1 to 240"),
            (
                "tape_size",
                self.tape_size,
                4.0,
                128.0,
                "a number of pixels from 4 to 128",
            ),
            (
                "noise_sigma",
                self.noise_sigma,
                0.0,
                64.0,
                "a number from 0 to 64",
            ),
            (
                "shot_noise",
                self.shot_noise,
                0.0,
                4.0,
                "a number from 0 to 4",
            ),
            (
                "motion_blur",
                self.motion_blur,
                0.0,
                1.0,
                "a fraction of the frame interval from 0 to 1",
            ),
            (
                "lighting_drift",
                self.lighting_drift,
                0.0,
                0.5,
                "a number from 0 to 0.5",
            ),
            (
                "white_balance_shift",
                self.white_balance_shift,
                0.0,
                0.5,
                "a number from 0 to 0.5",
            ),
        ];
        for (name, v, lo, hi, expected) in ranges {
            check_range(name, v, lo, hi, expected)?;
        }
        if let Some(q) = self.jpeg_quality
            && !(1..=100).contains(&q)
        {
            return Err(Error::InvalidParameter {
                name: "jpeg_quality",
                expected: "a whole number from 1 to 100",
                value: q.to_string(),
            });
        }
        if self.jpeg_chroma == Chroma::S422 && self.jpeg_codec == JpegCodec::Simulated {
            return Err(Error::InvalidParameter {
                name: "jpeg_chroma",
                expected: "4:2:0 with the simulated codec (4:2:2 needs the real one)",
                value: "S422".to_string(),
            });
        }
        if let Some(kbps) = self.h264_kbps {
            let invalid = |expected| Error::InvalidParameter {
                name: "h264_kbps",
                expected,
                value: kbps.to_string(),
            };
            if !(50..=20_000).contains(&kbps) {
                return Err(invalid("a bitrate from 50 to 20000 kbit/s"));
            }
            if self.jpeg_quality.is_some() {
                return Err(invalid("no H.264 together with JPEG compression"));
            }
            if !self.width.is_multiple_of(2) || !self.height.is_multiple_of(2) {
                return Err(invalid("an even frame size for H.264 (4:2:0)"));
            }
        }
        if let Stage::Facing(setup) = &self.stage {
            setup.check()?;
        }
        Ok(())
    }
}
