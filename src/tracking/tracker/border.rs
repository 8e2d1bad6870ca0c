//! [`HiddenPart`]: where the centre of a marker that the frame's border
//! cuts lies, from the part of it in view.

use crate::frame::{Frame, Rect};
use crate::tracking::tracker::local_centroid::LocalCentroid;
use glam::Vec2;

/// The marker's colour mass in the first frame, against which the mass in
/// view at a border is measured.
///
/// The refinement's colour centroid is that of the part of the marker in
/// view; where the frame's border cuts the marker, that part's centre lies
/// inside the marker's, towards the frame: by a quarter of the marker when
/// half of it is out of view. A marker of size `s` across the border with
/// a share `f` of its mass in view has its centre `(1 − f) · s / 2` beyond
/// the centroid of what is seen.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct HiddenPart {
    /// The colour mass (the refinement's weights, summed) of the first
    /// frame's window.
    full: u64,
    /// Half the window's size, px.
    half: Vec2,
}

/// The least share of the marker's mass taken to be in view: the truth is
/// the centre of a marker at least half in view.
const MIN_IN_VIEW: f32 = 0.5;

impl HiddenPart {
    /// The mass of the marker inside `window` of `first`, with `centroid`'s
    /// weights.
    pub(super) fn new(first: &Frame, window: Rect, centroid: &LocalCentroid) -> Self {
        let half = 0.5 * Vec2::new(window.width as f32, window.height as f32);
        let (cx, cy) = window.center();
        HiddenPart {
            full: mass(first, Vec2::new(cx, cy), half, centroid),
            half,
        }
    }

    /// The centre of the marker whose part in view has its centroid at
    /// `seen`: `seen` itself unless the window around it crosses exactly
    /// one of the frame's borders on an axis; then moved out across that
    /// border by `(1 − f) · s / 2`, `s` the window's side on that axis and
    /// `f` the share of the first frame's mass in the window, at least ½;
    /// and kept in the frame.
    pub(super) fn centre(&self, frame: &Frame, seen: Vec2, centroid: &LocalCentroid) -> Vec2 {
        let size = Vec2::new(frame.width() as f32 - 1.0, frame.height() as f32 - 1.0);
        let lo = (seen - self.half).cmplt(Vec2::ZERO);
        let hi = (seen + self.half).cmpgt(size);
        // Outward, per axis: −1 past the left or top, +1 past the right or
        // bottom, 0 for none (or both: a window larger than the frame).
        let out = Vec2::select(lo & !hi, Vec2::NEG_ONE, Vec2::ZERO)
            + Vec2::select(hi & !lo, Vec2::ONE, Vec2::ZERO);
        if out == Vec2::ZERO || self.full == 0 {
            return seen;
        }
        let seen_mass = mass(frame, seen, self.half, centroid);
        let f = (seen_mass as f32 / self.full as f32).clamp(MIN_IN_VIEW, 1.0);
        // The estimate stays a window centre in the frame (as the
        // particles do): a marker half out of view has its centre at the
        // border.
        (seen + out * (1.0 - f) * self.half).clamp(Vec2::ZERO, size)
    }
}

/// The refinement's weights summed over the pixels of the window of half
/// size `half` about `centre`, clipped to the frame.
fn mass(frame: &Frame, centre: Vec2, half: Vec2, centroid: &LocalCentroid) -> u64 {
    // Only the frame's readable pixels (the tracker's region; the whole
    // frame when nothing narrowed it).
    let (rx0, rx1, ry0, ry1) = frame.readable_span();
    let lo = (centre - half)
        .ceil()
        .max(Vec2::new(rx0 as f32, ry0 as f32));
    let hi = (centre + half)
        .floor()
        .min(Vec2::new(rx1 as f32 - 1.0, ry1 as f32 - 1.0));
    if !(hi.x >= lo.x && hi.y >= lo.y) {
        return 0;
    }
    let (x0, x1) = (lo.x as usize, hi.x as usize);
    let mut sum = 0u64;
    for y in lo.y as u32..=hi.y as u32 {
        let row = &frame.row(y)[x0 * 4..(x1 + 1) * 4];
        sum += row
            .chunks_exact(4)
            .map(|p| centroid.weight(p[0], p[1], p[2]) as u64)
            .sum::<u64>();
    }
    sum
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::color::{BinMap, ColorConfig, Kernel, Reference, window_histogram_mut};
    use crate::tracking::tracker::tests::desk;

    const SIZE: (u32, u32) = (96, 72);
    const WINDOW: Rect = Rect::new(39, 29, 14, 14);

    /// The refinement's weights and the hidden part of the square of
    /// [`desk`] at (40, 30) in the first frame.
    fn start() -> (LocalCentroid, HiddenPart) {
        let px = desk(SIZE, (40, 30), 12, true);
        let first = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let bins = BinMap::new(ColorConfig::default()).unwrap();
        let kernel = Kernel::new(WINDOW.width, WINDOW.height);
        let mut h = vec![0.0; bins.bin_count()];
        window_histogram_mut(&first, WINDOW.x, WINDOW.y, &kernel, &bins, &mut h);
        let reference = Reference::new(h).unwrap();
        let centroid = LocalCentroid::new(&first, WINDOW, &reference, &bins);
        let hidden = HiddenPart::new(&first, WINDOW, &centroid);
        (centroid, hidden)
    }

    #[test]
    fn a_marker_cut_by_the_border_has_its_centre_beyond_what_is_seen() {
        let (mut centroid, hidden) = start();
        assert!(hidden.full > 0);
        // The square from x = 90 to 101: half of it past the right border
        // (96), its centre at 95.5; what is seen, 90–95, centres at 92.5.
        let px = desk(SIZE, (90, 30), 12, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let seen = centroid
            .refine(&frame, Vec2::new(91.0, 36.0), 3, Vec2::ZERO)
            .unwrap();
        assert!((seen - Vec2::new(92.5, 35.5)).length() < 0.3, "{seen}");
        let c = hidden.centre(&frame, seen, &centroid);
        assert!((c - Vec2::new(95.5, 35.5)).length() < 1.0, "{c}");
        // Only the axis across the border moves.
        assert_eq!(c.y, seen.y);
    }

    #[test]
    fn a_marker_in_full_view_keeps_its_centroid() {
        let (centroid, hidden) = start();
        let px = desk(SIZE, (60, 20), 12, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let seen = Vec2::new(65.5, 25.5);
        assert_eq!(hidden.centre(&frame, seen, &centroid), seen);
        // Near the border but with the window inside: no move either.
        let px = desk(SIZE, (82, 20), 12, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let seen = Vec2::new(87.5, 25.5);
        assert_eq!(hidden.centre(&frame, seen, &centroid), seen);
    }

    #[test]
    fn at_most_half_of_the_marker_is_taken_to_be_hidden_and_the_centre_stays_in_the_frame() {
        let (centroid, hidden) = start();
        // A sliver of the square in view at the top border, seen 5 px
        // inside: the centre moves out by at most a quarter of the window
        // (3.5 px)...
        let px = desk(SIZE, (40, 0), 2, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let seen = Vec2::new(41.0, 5.0);
        let c = hidden.centre(&frame, seen, &centroid);
        assert_eq!(c, Vec2::new(41.0, 5.0 - 0.25 * 14.0));
        // ...and no further than the border.
        let c = hidden.centre(&frame, Vec2::new(41.0, 1.0), &centroid);
        assert_eq!(c, Vec2::new(41.0, 0.0));
    }
}
