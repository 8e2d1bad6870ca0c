//! The held-out scenes' looks ([`DEGRADATION_NAMES`] says what they are).

use super::scene_config::{JpegCodec, SceneConfig};

/// The names of the held-out scenes' degradations, what their camera does
/// to them, in a stable order:
///
/// * `clean`: read noise σ = 2.5, nothing else (the named scenes' default).
/// * `jpeg`: a real baseline JPEG round trip at quality 45 (4:2:0, needs the
///   `real-jpeg` feature), shot noise `σ² = 0.2·I + 2²` (σ ≈ 6.7 on the desk)
///   and full-exposure motion blur.
/// * `drift`: the light's brightness drifts by ±30 % over the clip and the
///   white balance from warm to cool (±12 %).
/// * `distractor`: a static red object on the desk 62 tape-scaled px from
///   the path (which keeps to the left 62 % of the frame to leave it room),
///   with a ±25 % lighting drift.
pub const DEGRADATION_NAMES: &[&str] = &["clean", "jpeg", "drift", "distractor"];

/// A look of the held-out scenes.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub(super) enum Degradation {
    Clean,
    Jpeg,
    Drift,
    Distractor,
}

impl Degradation {
    /// The degradation called `name` (one of [`DEGRADATION_NAMES`]).
    pub(super) fn from_name(name: &str) -> Option<Degradation> {
        match name {
            "clean" => Some(Degradation::Clean),
            "jpeg" => Some(Degradation::Jpeg),
            "drift" => Some(Degradation::Drift),
            "distractor" => Some(Degradation::Distractor),
            _ => None,
        }
    }

    /// The look, on a default (352×240) frame.
    pub(super) fn config(self) -> SceneConfig {
        let c = SceneConfig::default();
        match self {
            Degradation::Clean => c,
            Degradation::Jpeg => SceneConfig {
                noise_sigma: 2.0,
                shot_noise: 0.2,
                motion_blur: 1.0,
                jpeg_quality: Some(45),
                jpeg_codec: JpegCodec::Real,
                ..c
            },
            Degradation::Drift => SceneConfig {
                lighting_drift: 0.3,
                white_balance_shift: 0.12,
                ..c
            },
            Degradation::Distractor => SceneConfig {
                distractor: true,
                lighting_drift: 0.25,
                ..c
            },
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn names_round_trip_and_looks_are_valid() {
        for name in DEGRADATION_NAMES {
            let d = Degradation::from_name(name).unwrap();
            assert!(d.config().check().is_ok(), "{name}");
        }
        assert_eq!(Degradation::from_name("nope"), None);
        assert_eq!(Degradation::Clean.config(), SceneConfig::default());
    }
}
