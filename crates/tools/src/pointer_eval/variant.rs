//! [`Variant`]: the pointer configurations of the evaluation's rows.

use super::{PAGE_HEIGHT, PAGE_WIDTH, TUNED_ONE_EURO};
use finger_mouse::pointer::{Mapping, OneEuroConfig, PointerConfig};

/// A named pointer configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// Smoothing: `raw`, `thesis`, `one-euro` or `both`.
    pub name: &'static str,
    /// The configuration (dwell is switched on by [`measure`](super::measure)).
    pub config: PointerConfig,
}

/// The pointer variants, relative mapping first, then absolute, each as
/// `raw` (`average_frames = 1`, `dead_zone = 0`, no filter: the tip itself,
/// unsmoothed, as the cursor's displacement or position), `thesis` (the
/// defaults of [`PointerConfig::new`]: 4 frames averaged, 1.5 px dead zone;
/// in absolute mapping the mean of 4 tips with 1.5 px hysteresis),
/// `one-euro` (raw plus [`TUNED_ONE_EURO`]) and `both` (thesis plus
/// [`TUNED_ONE_EURO`]).
pub fn variants(camera_width: u32, camera_height: u32) -> Vec<Variant> {
    variants_with(camera_width, camera_height, TUNED_ONE_EURO)
}

fn variants_with(camera_width: u32, camera_height: u32, euro: OneEuroConfig) -> Vec<Variant> {
    let mut out = Vec::new();
    for mapping in [Mapping::Relative, Mapping::Absolute] {
        let thesis = PointerConfig {
            mapping,
            ..PointerConfig::new(camera_width, camera_height, PAGE_WIDTH, PAGE_HEIGHT)
        };
        let raw = PointerConfig {
            average_frames: 1,
            dead_zone: 0.0,
            ..thesis
        };
        let with = |c: PointerConfig| PointerConfig {
            one_euro: Some(euro),
            ..c
        };
        out.push(Variant {
            name: "raw",
            config: raw,
        });
        out.push(Variant {
            name: "thesis",
            config: thesis,
        });
        out.push(Variant {
            name: "one-euro",
            config: with(raw),
        });
        out.push(Variant {
            name: "both",
            config: with(thesis),
        });
    }
    out
}
