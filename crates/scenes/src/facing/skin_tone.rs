//! [`SkinTone`]: the six skin colours of the facing stage, one per
//! Fitzpatrick type, as CIELAB values in the published skin-colour
//! classes.

use super::colour::{ita_degrees, lab_to_linear};
use rand::RngExt;
use rand::rngs::Xoshiro256PlusPlus;

/// A skin colour of the facing stage: face and neck, the back of the hand,
/// the palm (and the palm side of the finger), and the natural lips, as
/// CIELAB (D65) reflectances.
///
/// The six tones are one per Fitzpatrick type I–VI, each placed in the
/// class of the *individual typology angle*, `ITA° = atan((L* − 50) / b*)`,
/// that skin-colour surveys pair with that type: very light (> 55°), light
/// (41–55°), intermediate (28–41°), tan (10–28°), brown (−30–10°) and dark
/// (< −30°). The ITA° and its classes: Chardon, Cretois and Hourseau
/// (1991), *Skin colour typology and suntanning pathways*, Int. J. Cosmet.
/// Sci. 13, 191–208; Del Bino et al. (2006), *Relationship between skin
/// response to ultraviolet exposure and skin color type*, Pigment Cell Res.
/// 19, 606–614. Within its class each tone's `L*` is chosen near the
/// class's middle and its `a*` (9–13) and `b*` (13.5–19) in the range those
/// surveys measure on facial skin; a seed moves `L*` by up to ±1.5 and
/// `a*`, `b*` by up to ±1, inside the class.
///
/// The palm is lighter than the back of the hand (palmar skin holds less
/// melanin), the more so the darker the type: `L*` higher by 3 (type I) to
/// 17 (type VI), a chosen progression. Natural lips are darker and redder
/// than the face, less so for the darker types, whose lips are closer to
/// their skin's hue (chosen).
///
/// | type | ITA° class | face L*, a*, b* | ITA° | palm ΔL* | lips ΔL*, Δa*, Δb* |
/// |---|---|---|---:|---:|---|
/// | I | very light | 72, 9, 14 | 57.5 | +3 | −12, +16, +1 |
/// | II | light | 67, 11, 16 | 46.7 | +4 | −12, +15, +1 |
/// | III | intermediate | 62, 12, 17.5 | 34.4 | +6 | −11, +13, 0 |
/// | IV | tan | 56.5, 13, 19 | 18.9 | +9 | −10, +11, −1 |
/// | V | brown | 46.5, 13, 19 | −10.4 | +13 | −8, +8, −2 |
/// | VI | dark | 34, 10, 13.5 | −49.8 | +17 | −6, +6, −2 |
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SkinTone {
    /// The Fitzpatrick type, 1 to 6.
    pub fitzpatrick: u8,
    /// Face and neck, CIELAB.
    pub face: [f32; 3],
    /// The back of the hand, CIELAB.
    pub back: [f32; 3],
    /// The palm, CIELAB.
    pub palm: [f32; 3],
    /// Natural lips, CIELAB.
    pub lips: [f32; 3],
}

/// Per type: the face's CIELAB, the palm's `ΔL*`, the lips' offsets, and
/// the ITA° class `(low, high)` (see [`SkinTone`]).
type ToneRow = ([f32; 3], f32, [f32; 3], (f32, f32));

/// The table of [`SkinTone`], types I to VI.
const TONES: [ToneRow; 6] = [
    ([72.0, 9.0, 14.0], 3.0, [-12.0, 16.0, 1.0], (55.0, 90.0)),
    ([67.0, 11.0, 16.0], 4.0, [-12.0, 15.0, 1.0], (41.0, 55.0)),
    ([62.0, 12.0, 17.5], 6.0, [-11.0, 13.0, 0.0], (28.0, 41.0)),
    ([56.5, 13.0, 19.0], 9.0, [-10.0, 11.0, -1.0], (10.0, 28.0)),
    ([46.5, 13.0, 19.0], 13.0, [-8.0, 8.0, -2.0], (-30.0, 10.0)),
    ([34.0, 10.0, 13.5], 17.0, [-6.0, 6.0, -2.0], (-90.0, -30.0)),
];

/// The back of the hand against the face, `ΔL*` (a little darker: more
/// sun).
const BACK_DL: f32 = -1.5;

impl SkinTone {
    /// The tone of Fitzpatrick type `fitzpatrick` (1 to 6, clamped), as
    /// the table gives it.
    ///
    /// ```
    /// use finger_mouse_scenes::SkinTone;
    /// let vi = SkinTone::of_type(6);
    /// assert!(vi.palm[0] > vi.back[0] + 15.0);
    /// assert!(SkinTone::of_type(1).ita() > 55.0 && vi.ita() < -30.0);
    /// ```
    pub fn of_type(fitzpatrick: u8) -> SkinTone {
        let t = fitzpatrick.clamp(1, 6);
        let (face, palm_dl, lips, _) = TONES[t as usize - 1];
        SkinTone {
            fitzpatrick: t,
            face,
            back: [face[0] + BACK_DL, face[1], face[2]],
            palm: [face[0] + palm_dl, face[1] + 1.0, face[2] - 1.0],
            lips: [face[0] + lips[0], face[1] + lips[1], face[2] + lips[2]],
        }
    }

    /// The tone of type `fitzpatrick` moved by the seed's stream `r`: the
    /// face's `L*` by up to ±1.5, `a*` and `b*` by up to ±1, the hand's and
    /// lips' with it, the face kept inside its ITA° class.
    pub(crate) fn drawn(fitzpatrick: u8, r: &mut Xoshiro256PlusPlus) -> SkinTone {
        let base = SkinTone::of_type(fitzpatrick);
        let d = [
            r.random_range(-1.5..=1.5f32),
            r.random_range(-1.0..=1.0f32),
            r.random_range(-1.0..=1.0f32),
        ];
        let moved = |lab: [f32; 3]| [lab[0] + d[0], lab[1] + d[1], lab[2] + d[2]];
        let tone = SkinTone {
            face: moved(base.face),
            back: moved(base.back),
            palm: moved(base.palm),
            lips: moved(base.lips),
            ..base
        };
        let (lo, hi) = tone.ita_class();
        if (lo + 0.5..=hi - 0.5).contains(&tone.ita()) {
            tone
        } else {
            base
        }
    }

    /// The face's ITA°, degrees.
    pub fn ita(&self) -> f32 {
        ita_degrees(self.face)
    }

    /// The ITA° class of the tone's type, `(low, high)` degrees.
    pub fn ita_class(&self) -> (f32, f32) {
        TONES[self.fitzpatrick as usize - 1].3
    }

    /// A CIELAB colour of the tone in linear sRGB.
    pub(crate) fn linear(lab: [f32; 3]) -> [f32; 3] {
        lab_to_linear(lab).map(|v| v.clamp(0.0, 1.0))
    }
}

#[cfg(test)]
mod tests {
    use super::super::colour::{linear_to_lab, srgb8_from_linear};
    use super::*;
    use crate::random::rng;

    #[test]
    fn tones_lie_in_their_published_classes_and_palms_are_lighter() {
        let mut last_l = f32::MAX;
        for t in 1..=6 {
            let tone = SkinTone::of_type(t);
            let (lo, hi) = tone.ita_class();
            assert!(
                tone.ita() > lo && tone.ita() < hi,
                "type {t}: {}",
                tone.ita()
            );
            assert!(tone.face[0] < last_l, "darker with the type");
            last_l = tone.face[0];
            assert!(tone.palm[0] > tone.back[0] + 2.0, "type {t}");
            assert!(tone.lips[1] > tone.face[1] && tone.lips[0] < tone.face[0]);
            // Representable in sRGB: the round trip keeps the colour.
            let back = linear_to_lab(SkinTone::linear(tone.face));
            assert!((back[0] - tone.face[0]).abs() < 0.1, "{back:?}");
            let rgb = srgb8_from_linear(SkinTone::linear(tone.face));
            assert!(
                rgb[0] > rgb[1] && rgb[1] > rgb[2],
                "skin is orange: {rgb:?}"
            );
            for seed in 0..50 {
                let d = SkinTone::drawn(t, &mut rng(seed, 9));
                assert!(d.ita() > lo && d.ita() < hi, "type {t} seed {seed}");
            }
        }
        let v = SkinTone::of_type(6);
        assert!(
            v.palm[0] - v.back[0] > SkinTone::of_type(1).palm[0] - SkinTone::of_type(1).back[0]
        );
        assert_eq!(SkinTone::of_type(9).fitzpatrick, 6);
    }
}
