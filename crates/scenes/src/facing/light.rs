//! [`Light`]: the room's light in a facing scene, and what it sets.

use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;

/// The light of a facing scene's room: its colour temperature (drawn by the
/// seed from the kind's range), its level (the room's white, in linear
/// light, against the level a normally lit room gives), and the window.
///
/// | kind | colour temperature | level | window | exposure (of the frame interval) |
/// |---|---|---:|---|---:|
/// | [`Light::Daylight`] | 5000–6500 K | 1 | beside the person half the time, 1.8 × the room's white | 0.5 |
/// | [`Light::Warm`] | 2700–3200 K | 0.6 | dark (evening), or none | 0.7 |
/// | [`Light::Cool`] | 7000–9000 K (a screen's light) | 0.35 | dark, or none | 0.8 |
/// | [`Light::Dim`] | 3000–4500 K | 0.1 | dark, or none | 1 |
/// | [`Light::DimWarm`] | 2700–3200 K | 0.22 | dark, or none | 1 |
/// | [`Light::Backlit`] | 5500–6500 K | 0.5 | behind the person, 12 × the room's white (daylight, 6500 K) | 0.4 |
///
/// The ranges: daylight is CIE D50–D65; warm indoor light is incandescent
/// and warm-white LED (2700–3200 K, e.g. ANSI C78.377's 2700 K and 3000 K
/// bins); a computer screen's white is 6500 K by default and 7000–9300 K on
/// many laptops' and monitors' "cool" settings. The levels are chosen so
/// that the camera's auto-exposure ends from short
/// and clean (daylight) to long with high gain (dim: about 8 × the gain of
/// daylight, with the noise that brings). The exposure is the motion blur's
/// share of the frame interval: longer as the light falls.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Light {
    /// Neutral daylight from a window.
    Daylight,
    /// Warm indoor light in the evening.
    Warm,
    /// A cool screen's light in a dark room.
    Cool,
    /// A dim room at night: high gain and noise.
    Dim,
    /// Warm and dim.
    DimWarm,
    /// A bright window behind the person: the person underexposed.
    Backlit,
}

/// What a [`Light`] sets: colour temperatures (K), level, window
/// brightness (0: dark glass), whether the window may be beside the
/// person, whether it is behind, the exposure.
struct LightSpec {
    kelvin: (f32, f32),
    level: f32,
    window: f32,
    beside: bool,
    behind: bool,
    exposure: f32,
}

const fn spec(kelvin: (f32, f32), level: f32, window: f32, exposure: f32) -> LightSpec {
    LightSpec {
        kelvin,
        level,
        window,
        beside: window > 0.0,
        behind: false,
        exposure,
    }
}

impl Light {
    fn spec(self) -> LightSpec {
        match self {
            Light::Daylight => spec((5000.0, 6500.0), 1.0, 1.8, 0.5),
            Light::Warm => spec((2700.0, 3200.0), 0.6, 0.0, 0.7),
            Light::Cool => spec((7000.0, 9000.0), 0.35, 0.0, 0.8),
            Light::Dim => spec((3000.0, 4500.0), 0.1, 0.0, 1.0),
            Light::DimWarm => spec((2700.0, 3200.0), 0.22, 0.0, 1.0),
            Light::Backlit => LightSpec {
                behind: true,
                beside: false,
                ..spec((5500.0, 6500.0), 0.5, 12.0, 0.4)
            },
        }
    }

    /// The room light's colour temperature for the seed's stream `r`, K.
    pub(crate) fn kelvin(self, r: &mut Xoshiro256PlusPlus) -> f32 {
        let (lo, hi) = self.spec().kelvin;
        r.random_range(lo..=hi)
    }

    /// The room's white, linear light.
    pub fn level(self) -> f32 {
        self.spec().level
    }

    /// The window's brightness against the room's white (0: dark glass).
    pub(crate) fn window(self) -> f32 {
        self.spec().window
    }

    /// Whether the window may be beside the person (the seed decides).
    pub(crate) fn window_beside(self) -> bool {
        self.spec().beside
    }

    /// Whether the window is behind the person.
    pub fn backlit(self) -> bool {
        self.spec().behind
    }

    /// The exposure time, as a share of the frame interval.
    pub fn exposure(self) -> f32 {
        self.spec().exposure
    }

    /// The colour temperature range, K.
    pub fn kelvin_range(self) -> (f32, f32) {
        self.spec().kelvin
    }
}
