//! [`TapeShare`]: how much of a pixel is the marker, by unmixing its colour
//! between the marker's colour and the colour of what lies around it.
//!
//! A pixel on the marker's rim (anti-aliased, motion-blurred, or smeared by
//! a JPEG's chroma subsampling) mixes the tape with what is next to it: skin
//! towards the hand, the desk elsewhere. A weight by colour bin alone
//! ([`LocalCentroid`](super::local_centroid)'s `2r − 1`) treats the two
//! rims differently: a red-and-skin mixture falls in bins that only the
//! tape showed in the first frame and weighs fully, a red-and-desk one in
//! bins the desk shares and weighs nothing, so the centroid slides towards
//! the hand, the more so the more the tape is blurred: the error grows with
//! speed, along the finger.
//!
//! Unmixing weighs both rims alike: a colour that is a mixture of the
//! tape's mean colour with its surroundings' weighs by the share of the tape
//! in the pixel. Under motion blur a pixel behind the moving tip mixes all
//! three (tape, skin and desk), and a change of light scales them: a colour
//! that is a mixture of the three at a brightness within
//! [`BRIGHTNESS_RANGE`] of the first frame's is unmixed between them; any
//! other falls back to the segment between the tape and one surrounding.

use crate::frame::{Frame, Rect};
use crate::tracking::constants::{BRIGHTNESS_RANGE, MARKER_WEIGHT, NOISE_SHARE, OFF_SEGMENT};
use crate::tracking::marker_finder::is_skin;
use glam::{Mat3, Vec3};

/// The weight (0–255) of an even mixture of the tape with its surroundings,
/// a pixel that the tape's edge halves: where a marker ends
/// ([`LocalCentroid::reaches`](super::local_centroid::LocalCentroid::reaches)).
pub(super) const EDGE_WEIGHT: f32 = 255.0 * (0.5 - NOISE_SHARE) / (1.0 - NOISE_SHARE);

/// The marker's mean colour and its surroundings' (skin; the rest), as the
/// first frame shows them.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct TapeShare {
    tape: Vec3,
    skin: Option<Vec3>,
    desk: Option<Vec3>,
    /// The colour → (tape, skin, desk) shares map: the inverse of the
    /// matrix whose columns are the three colours, when both surroundings
    /// are known and the three are not nearly coplanar with black.
    unmix: Option<Mat3>,
}

/// Sums of RGB and a count.
#[derive(Default, Clone, Copy)]
struct Mean {
    sum: Vec3,
    count: u32,
}

impl Mean {
    fn add(&mut self, c: Vec3) {
        self.sum += c;
        self.count += 1;
    }

    fn get(self) -> Option<Vec3> {
        (self.count > 0).then(|| self.sum / self.count as f32)
    }
}

impl TapeShare {
    /// The colours of `first` in `window` (the marker: pixels whose bin
    /// `weight` is at least [`MARKER_WEIGHT`]) and in the ring one window
    /// wide around it (skin by [`is_skin`], the rest where the bin weighs
    /// nothing). `None` when the window shows no marker colour.
    pub(super) fn measure(
        first: &Frame,
        window: Rect,
        weight: impl Fn(u8, u8, u8) -> u8,
    ) -> Option<Self> {
        let (w, h) = (window.width as i32, window.height as i32);
        let (bx0, bx1, by0, by1) = first.readable_span();
        let (mut tape, mut skin, mut desk) = (Mean::default(), Mean::default(), Mean::default());
        let ys = (window.y - h).max(by0 as i32)..(window.y + 2 * h).min(by1 as i32);
        for y in ys {
            let row = first.row(y as u32);
            for x in (window.x - w).max(bx0 as i32)..(window.x + 2 * w).min(bx1 as i32) {
                let p = &row[x as usize * 4..x as usize * 4 + 3];
                let c = Vec3::new(p[0] as f32, p[1] as f32, p[2] as f32);
                let inside =
                    (window.x..window.x + w).contains(&x) && (window.y..window.y + h).contains(&y);
                let bin_weight = weight(p[0], p[1], p[2]);
                if inside {
                    if bin_weight >= MARKER_WEIGHT {
                        tape.add(c);
                    }
                } else if is_skin(p[0], p[1], p[2]) {
                    skin.add(c);
                } else if bin_weight == 0 {
                    desk.add(c);
                }
            }
        }
        let tape = tape.get()?;
        let (skin, desk) = (skin.get(), desk.get());
        let unmix = skin.zip(desk).and_then(|(skin, desk)| {
            let m = Mat3::from_cols(tape, skin, desk);
            let scale = tape.length() * skin.length() * desk.length();
            (m.determinant().abs() > 1e-3 * scale).then(|| m.inverse())
        });
        Some(TapeShare {
            tape,
            skin,
            desk,
            unmix,
        })
    }

    /// The tape's share in `c` as a mixture of tape, skin and desk at a
    /// brightness within [`BRIGHTNESS_RANGE`] of theirs, no share below
    /// `−slack` of the brightness; `None` when `c` is no such mixture.
    fn share_of_three(&self, c: Vec3, slack: f32) -> Option<f32> {
        let shares = self.unmix? * c;
        let brightness = shares.x + shares.y + shares.z;
        let slack = -slack * brightness;
        ((brightness - 1.0).abs() <= BRIGHTNESS_RANGE && shares.min_element() >= slack)
            .then(|| (shares.x / brightness).clamp(0.0, 1.0))
    }

    /// The weight (0–255) of colour `c`: its share of the tape as a mixture
    /// of tape, skin and desk ([`BRIGHTNESS_RANGE`], with `slack`:
    /// [`SHARE_SLACK`](crate::tracking::constants::SHARE_SLACK) or [`MOVING_SHARE_SLACK`](crate::tracking::constants::MOVING_SHARE_SLACK)), else on the nearer of
    /// the segments from the tape's colour to the surroundings', shares
    /// below [`NOISE_SHARE`] weighing nothing; `None` for a colour that is
    /// no mixture of the three and further than [`OFF_SEGMENT`] from both
    /// segments.
    pub(super) fn weight(&self, c: Vec3, slack: f32) -> Option<u8> {
        let stretch = |share: f32| {
            let stretched = ((share - NOISE_SHARE) / (1.0 - NOISE_SHARE)).clamp(0.0, 1.0);
            (255.0 * stretched) as u8
        };
        if let Some(share) = self.share_of_three(c, slack) {
            return Some(stretch(share));
        }
        let mut nearest: Option<(f32, f32)> = None;
        for around in [self.skin, self.desk].into_iter().flatten() {
            let along = self.tape - around;
            let length2 = along.length_squared();
            if length2 <= 0.0 {
                continue;
            }
            let share = ((c - around).dot(along) / length2).clamp(0.0, 1.0);
            let off = (c - around - share * along).length();
            if nearest.is_none_or(|(d, _)| off < d) {
                nearest = Some((off, share));
            }
        }
        let (off, share) = nearest?;
        (off < OFF_SEGMENT).then(|| stretch(share))
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::constants::{MOVING_SHARE_SLACK, SHARE_SLACK};

    const DESK: [u8; 3] = [211, 201, 186];
    const SKIN: [u8; 3] = [199, 147, 118];
    const TAPE: [u8; 3] = [182, 39, 43];

    fn v(c: [u8; 3]) -> Vec3 {
        Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32)
    }

    /// A 60×60 frame: desk, a skin bar from the bottom up to the middle,
    /// and a 10×10 tape square at (25, 25).
    fn frame() -> Vec<u8> {
        let mut px = Vec::new();
        for y in 0..60 {
            for x in 0..60 {
                let c = if (25..35).contains(&x) && (25..35).contains(&y) {
                    TAPE
                } else if (25..35).contains(&x) && y >= 35 {
                    SKIN
                } else {
                    DESK
                };
                px.extend_from_slice(&[c[0], c[1], c[2], 255]);
            }
        }
        px
    }

    fn share() -> TapeShare {
        let px = frame();
        let f = Frame::new(&px, 60, 60).unwrap();
        let by_bin = |r: u8, g: u8, b: u8| if [r, g, b] == TAPE { 255 } else { 0 };
        TapeShare::measure(&f, Rect::new(25, 25, 10, 10), by_bin).unwrap()
    }

    #[test]
    fn measures_the_tape_and_both_surroundings() {
        let s = share();
        assert_eq!(s.tape, v(TAPE));
        assert_eq!(s.skin, Some(v(SKIN)));
        assert_eq!(s.desk, Some(v(DESK)));
    }

    #[test]
    fn a_half_mixture_weighs_the_same_on_either_rim() {
        let s = share();
        let half = |a: [u8; 3]| 0.5 * (v(TAPE) + v(a));
        let (on_skin, on_desk) = (
            s.weight(half(SKIN), SHARE_SLACK).unwrap(),
            s.weight(half(DESK), SHARE_SLACK).unwrap(),
        );
        assert_eq!(on_skin, on_desk);
        // (0.5 − 0.3) / 0.7 of 255.
        assert_eq!(on_skin, 72);
        assert_eq!(s.weight(v(TAPE), SHARE_SLACK), Some(255));
        assert_eq!(s.weight(v(SKIN), SHARE_SLACK), Some(0));
        assert_eq!(s.weight(v(DESK), SHARE_SLACK), Some(0));
    }

    #[test]
    fn a_colour_off_both_segments_is_no_mixture() {
        let s = share();
        // The tape's highlight, and a dark green.
        assert_eq!(s.weight(Vec3::new(235.0, 150.0, 150.0), SHARE_SLACK), None);
        assert_eq!(s.weight(Vec3::new(20.0, 90.0, 30.0), SHARE_SLACK), None);
    }

    #[test]
    fn a_mixture_of_all_three_weighs_by_the_tape_share_at_a_changed_light() {
        let s = share();
        // Behind a moving tip: half tape, a quarter skin, a quarter desk.
        let three = 0.5 * v(TAPE) + 0.25 * v(SKIN) + 0.25 * v(DESK);
        // Either segment alone misjudges its share by far (as tape and skin
        // 15, as tape and desk 108).
        let no_desk = TapeShare {
            desk: None,
            unmix: None,
            ..s
        };
        let no_skin = TapeShare {
            skin: None,
            unmix: None,
            ..s
        };
        for segment in [no_desk, no_skin] {
            let w = segment.weight(three, SHARE_SLACK);
            assert!(w.is_none_or(|w| w.abs_diff(72) > 30), "{w:?}");
        }
        // (0.5 − 0.3) / 0.7 of 255, as a half mixture on one rim.
        assert_eq!(s.weight(three, SHARE_SLACK), Some(72));
        // The same under a light 20 % dimmer, or brighter.
        assert_eq!(s.weight(0.8 * three, SHARE_SLACK), Some(72));
        assert_eq!(s.weight(1.2 * three, SHARE_SLACK), Some(72));
        // Twice as dim is beyond BRIGHTNESS_RANGE: no mixture of the three,
        // and off both segments.
        assert_eq!(s.weight(0.5 * three, SHARE_SLACK), None);
        // The tape itself, dimmed: all tape.
        assert_eq!(s.weight(0.8 * v(TAPE), SHARE_SLACK), Some(255));
    }

    #[test]
    fn a_smear_over_shaded_skin_is_a_mixture_on_the_move() {
        let s = share();
        // Behind a moving tip: 40 % tape over a finger more saturated than
        // the first frame's skin (the desk's share −0.12), 10 % brighter.
        let smear = 1.1 * (0.4 * v(TAPE) + 0.72 * v(SKIN) - 0.12 * v(DESK));
        // At rest it is no mixture (and keeps its bin's weight)…
        assert_eq!(s.weight(smear, SHARE_SLACK), None);
        // … on the move it weighs by its share: (0.4 − 0.3) / 0.7 of 255.
        assert_eq!(s.weight(smear, MOVING_SHARE_SLACK), Some(36));
        // The mixtures within both slacks weigh alike.
        let three = 0.5 * v(TAPE) + 0.25 * v(SKIN) + 0.25 * v(DESK);
        assert_eq!(
            s.weight(three, MOVING_SHARE_SLACK),
            s.weight(three, SHARE_SLACK)
        );
    }

    #[test]
    fn no_marker_colour_in_the_window_measures_nothing() {
        let px = frame();
        let f = Frame::new(&px, 60, 60).unwrap();
        assert_eq!(
            TapeShare::measure(&f, Rect::new(0, 0, 10, 10), |_, _, _| 0),
            None
        );
    }
}
