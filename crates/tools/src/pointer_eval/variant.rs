//! [`Variant`]: the pointer configurations of the evaluation's rows.

use super::{PAGE_HEIGHT, PAGE_WIDTH};
use finger_mouse::pointer::{Mapping, PointerConfig};

/// A named pointer configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// `raw`, `thesis` or `default`.
    pub name: &'static str,
    /// The configuration, for a 640×480 camera and the evaluation's page
    /// ([`measure`](super::measure) puts in each sequence's camera size and
    /// switches dwell on).
    pub config: PointerConfig,
}

/// The pointer's defaults ([`PointerConfig::new`]) for the evaluation's page
/// in `mapping`.
pub fn defaults(mapping: Mapping) -> PointerConfig {
    PointerConfig {
        mapping,
        ..PointerConfig::new(640, 480, PAGE_WIDTH, PAGE_HEIGHT)
    }
}

/// [`defaults`] with the smoothing off: `average_frames = 1`, `dead_zone =
/// 0`, no one-euro filter (the tip itself, unsmoothed, as the cursor's
/// displacement or position).
pub fn raw(mapping: Mapping) -> PointerConfig {
    PointerConfig {
        average_frames: 1,
        dead_zone: 0.0,
        one_euro: None,
        ..defaults(mapping)
    }
}

/// The pointer variants, relative mapping first, then absolute, each as
/// `raw` ([`raw`]), `thesis` (the thesis rule as published,
/// [`PointerConfig::thesis`]: 4 frames averaged, 1.5 px dead zone; in
/// absolute mapping the mean of 4 tips with 1.5 px hysteresis) and
/// `default` ([`defaults`]).
pub fn variants() -> Vec<Variant> {
    let mut out = Vec::new();
    for mapping in [Mapping::Relative, Mapping::Absolute] {
        let thesis = PointerConfig {
            mapping,
            ..PointerConfig::thesis(640, 480, PAGE_WIDTH, PAGE_HEIGHT)
        };
        for (name, config) in [
            ("raw", raw(mapping)),
            ("thesis", thesis),
            ("default", defaults(mapping)),
        ] {
            out.push(Variant { name, config });
        }
    }
    out
}
