//! [`FacingLook`]: the facing scenes' looks ([`FACING_LOOK_NAMES`] says
//! what they are).

use super::Stage;
use super::facing_setup::FacingSetup;
use super::light::Light;
use crate::scene_config::{Chroma, JpegCodec, SceneConfig};

/// The facing scenes' looks, in a stable order: who is seen, in what
/// light, through which camera. Every look is a webcam facing a person at
/// 30 fps with auto-exposure and auto-white-balance, and sensor noise that
/// grows with the gain; unless said, the skin tone is any of the six, the
/// clothes are not red, the lips natural, the camera settled, no codec.
/// Where a look chooses colours (clothes, lipstick), the tune side's seeds
/// choose from other colours than the report side's
/// ([`Palette`](super::Palette)).
///
/// * `light`: Fitzpatrick I–II, neutral daylight (5000–6500 K).
/// * `dark`: Fitzpatrick V–VI, warm dim light (2700–3200 K at a fifth of
///   daylight's level: high gain), talking.
/// * `tone1` … `tone6`: one Fitzpatrick type each, all else alike for a
///   seed (the same person, room, light and path): for a table per skin
///   tone.
/// * `red`: a red-family shirt (red, maroon, pink, orange; on the report
///   side a red within a few levels of the tape's), a red or pink
///   lipstick, talking, a red mug on a shelf in the room, and the hair
///   may be auburn.
/// * `backlit`: a bright window behind the person (12 × the room's white):
///   the auto-exposure meters it and the person comes out dark.
/// * `cool`: a screen's cool light (7000–9000 K) in a dark room.
/// * `awb`: the camera just opened (auto-exposure and white balance start
///   from their defaults and settle over 1–2 s) while the light drifts
///   (±30 % in level, warm to cool by ±15 %), which they follow with a lag.
/// * `mjpeg`: a webcam's MJPEG stream (real baseline JPEG, quality 80,
///   4:2:2, needs `real-jpeg`), meant for 1280×720.
/// * `dim-h264`: a dim room (3000–4500 K at a tenth of daylight's level:
///   the gain at its highest), 15 fps with the exposure over the whole
///   frame interval, talking, through H.264 at 600 kbit/s (a video call's
///   rate; needs `real-h264`).
pub const FACING_LOOK_NAMES: &[&str] = &[
    "light", "dark", "tone1", "tone2", "tone3", "tone4", "tone5", "tone6", "red", "backlit",
    "cool", "awb", "mjpeg", "dim-h264",
];

/// A facing look.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(crate) enum FacingLook {
    Light,
    Dark,
    Tone(u8),
    Red,
    Backlit,
    Cool,
    Awb,
    Mjpeg,
    DimH264,
}

/// The skin types each look draws from.
const TYPES: [&[u8]; 6] = [&[1], &[2], &[3], &[4], &[5], &[6]];
/// The MJPEG stream's quality: a webcam's stream is compressed lightly
/// (USB 2.0 carries 1280×720 at 30 fps at quality 80 in 15–25 Mbit/s).
const MJPEG_QUALITY: u8 = 80;
/// The video call's bitrate, kbit/s.
const CALL_KBPS: u32 = 600;

impl FacingLook {
    /// The look called `name` (one of [`FACING_LOOK_NAMES`]).
    pub(crate) fn from_name(name: &str) -> Option<FacingLook> {
        Some(match name {
            "light" => FacingLook::Light,
            "dark" => FacingLook::Dark,
            "red" => FacingLook::Red,
            "backlit" => FacingLook::Backlit,
            "cool" => FacingLook::Cool,
            "awb" => FacingLook::Awb,
            "mjpeg" => FacingLook::Mjpeg,
            "dim-h264" => FacingLook::DimH264,
            _ => {
                let t = name.strip_prefix("tone")?.parse::<u8>().ok()?;
                if !(1..=6).contains(&t) || name.len() != 5 {
                    return None;
                }
                FacingLook::Tone(t)
            }
        })
    }

    /// The look, on a default (352×240) frame; the palette is the seed's.
    pub(crate) fn config(self) -> SceneConfig {
        let setup = FacingSetup::default();
        let (setup, fps) = match self {
            FacingLook::Light => (
                FacingSetup {
                    skin_types: &[1, 2],
                    ..setup
                },
                30.0,
            ),
            FacingLook::Dark => (
                FacingSetup {
                    skin_types: &[5, 6],
                    light: Light::DimWarm,
                    talking: true,
                    ..setup
                },
                30.0,
            ),
            FacingLook::Tone(t) => (
                FacingSetup {
                    skin_types: TYPES[t.clamp(1, 6) as usize - 1],
                    ..setup
                },
                30.0,
            ),
            FacingLook::Red => (
                FacingSetup {
                    red_clothes: true,
                    lipstick: true,
                    talking: true,
                    ..setup
                },
                30.0,
            ),
            FacingLook::Backlit => (
                FacingSetup {
                    light: Light::Backlit,
                    ..setup
                },
                30.0,
            ),
            FacingLook::Cool => (
                FacingSetup {
                    light: Light::Cool,
                    ..setup
                },
                30.0,
            ),
            FacingLook::Awb => (
                FacingSetup {
                    camera_opens: true,
                    ..setup
                },
                30.0,
            ),
            FacingLook::Mjpeg => (setup, 30.0),
            FacingLook::DimH264 => (
                FacingSetup {
                    light: Light::Dim,
                    talking: true,
                    ..setup
                },
                15.0,
            ),
        };
        let mut c = SceneConfig {
            fps,
            motion_blur: setup.light.exposure(),
            stage: Stage::Facing(setup),
            ..SceneConfig::default()
        };
        match self {
            FacingLook::Red => c.distractor = true,
            FacingLook::Awb => {
                c.lighting_drift = 0.3;
                c.white_balance_shift = 0.15;
            }
            FacingLook::Mjpeg => {
                c.jpeg_quality = Some(MJPEG_QUALITY);
                c.jpeg_codec = JpegCodec::Real;
                c.jpeg_chroma = Chroma::S422;
            }
            FacingLook::DimH264 => c.h264_kbps = Some(CALL_KBPS),
            _ => {}
        }
        c
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_looks_are_valid() {
        let looks: Vec<FacingLook> = FACING_LOOK_NAMES
            .iter()
            .filter_map(|n| FacingLook::from_name(n))
            .collect();
        assert_eq!(looks.len(), FACING_LOOK_NAMES.len());
        assert!(looks.iter().all(|l| l.config().check().is_ok()));
        for bad in ["tone0", "tone7", "tone11", "clean", "tone"] {
            assert_eq!(FacingLook::from_name(bad), None, "{bad}");
        }
        assert_eq!(FacingLook::DimH264.config().fps, 15.0);
    }
}
