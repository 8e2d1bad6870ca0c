//! [`HiddenPart`]: where the centre of a marker that the frame's border
//! cuts lies, from the part of it in view.

use crate::frame::{Frame, Rect};
use crate::tracking::constants::{MIN_IN_VIEW, SMALL_WINDOW};
use crate::tracking::tracker::local_centroid::LocalCentroid;
use glam::Vec2;

/// The marker's extent in the first frame along each axis, against which
/// the extent in view at a border is measured.
///
/// The refinement's colour centroid is that of the part of the marker in
/// view; where the frame's border cuts the marker, that part's centre lies
/// inside the marker's, towards the frame: by a quarter of the marker when
/// half of it is out of view. A marker of size `s` across the border with
/// a share `f` of its extent in view has its centre `(1 − f) · s / 2`
/// beyond the centroid of what is seen.
///
/// The extent across the border is the window's colour mass over its
/// fullest line along the border ([`Lines::extent`]): a motion blur along
/// the border dilutes every line alike and leaves it as it is, where the
/// mass alone falls with the blur and puts the centre too far out, the
/// more so the faster the tip moves. The share in view is the larger of the shares
/// of the extent and of the mass ([`Lines::share_of`]).
#[derive(Debug, Clone, PartialEq)]
pub(super) struct HiddenPart {
    /// The first frame's window: its mass and fullest lines.
    full: Lines,
    /// Whether the share in view is of the extent (from
    /// [`SMALL_WINDOW`] on) or of the mass.
    by_extent: bool,
    /// Half the window's size, px.
    half: Vec2,
    /// Per-column masses of one window: `extent`'s scratch.
    columns: Vec<u64>,
}

/// A window's colour mass, and the masses of its fullest column and of
/// its fullest row.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
struct Lines {
    mass: u64,
    fullest: (u64, u64),
}

impl Lines {
    /// The extent across the columns (x) and across the rows (y), in lines
    /// of the fullest one's mass; zero without marker colour.
    fn extent(&self) -> Vec2 {
        let (column, row) = self.fullest;
        if column == 0 || row == 0 {
            return Vec2::ZERO;
        }
        Vec2::new(
            self.mass as f32 / column as f32,
            self.mass as f32 / row as f32,
        )
    }

    /// The share of `full`'s mass that these lines hold (the same on both
    /// axes), or, `by_extent`, the larger of that and the share of its
    /// extent: the share of the mass is right for a sharp tape and too
    /// low under motion blur, the share of the extent right under a blur
    /// along the border and noisier (the fullest line is one line).
    fn share_of(&self, full: &Lines, by_extent: bool) -> Vec2 {
        let of_mass = Vec2::splat(self.mass as f32 / full.mass as f32);
        if by_extent {
            (self.extent() / full.extent()).max(of_mass)
        } else {
            of_mass
        }
    }
}

impl HiddenPart {
    /// The extents of the marker inside `window` of `first`, with
    /// `centroid`'s weights.
    pub(super) fn new(first: &Frame, window: Rect, centroid: &LocalCentroid) -> Self {
        let half = 0.5 * Vec2::new(window.width as f32, window.height as f32);
        let (cx, cy) = window.center();
        let mut hidden = HiddenPart {
            full: Lines::default(),
            by_extent: window.width.min(window.height) >= SMALL_WINDOW,
            half,
            columns: vec![0; window.width as usize + 2],
        };
        hidden.full = hidden.lines(first, Vec2::new(cx, cy), centroid);
        hidden
    }

    /// The centre of the marker whose part in view has its centroid at
    /// `seen`: `seen` itself unless the window around it crosses exactly
    /// one of the frame's borders on an axis; then moved out across that
    /// border by `(1 − f) · s / 2`, `s` the window's side on that axis and
    /// `f` the share of the first frame's extent on that axis in the
    /// window, at least ½; and kept in the frame.
    pub(super) fn centre(&mut self, frame: &Frame, seen: Vec2, centroid: &LocalCentroid) -> Vec2 {
        let size = Vec2::new(frame.width() as f32 - 1.0, frame.height() as f32 - 1.0);
        let lo = (seen - self.half).cmplt(Vec2::ZERO);
        let hi = (seen + self.half).cmpgt(size);
        // Outward, per axis: −1 past the left or top, +1 past the right or
        // bottom, 0 for none (or both: a window larger than the frame).
        let out = Vec2::select(lo & !hi, Vec2::NEG_ONE, Vec2::ZERO)
            + Vec2::select(hi & !lo, Vec2::ONE, Vec2::ZERO);
        if out == Vec2::ZERO || self.full.mass == 0 {
            return seen;
        }
        let f = self
            .lines(frame, seen, centroid)
            .share_of(&self.full, self.by_extent)
            .clamp(Vec2::splat(MIN_IN_VIEW), Vec2::ONE);
        // The estimate stays a window centre in the frame (as the
        // particles do): a marker half out of view has its centre at the
        // border.
        (seen + out * (Vec2::ONE - f) * self.half).clamp(Vec2::ZERO, size)
    }

    /// The marker's colour mass in the window of half size `half` about
    /// `centre`, clipped to the frame, with `centroid`'s weights, and its
    /// fullest column's and row's.
    fn lines(&mut self, frame: &Frame, centre: Vec2, centroid: &LocalCentroid) -> Lines {
        // Only the frame's readable pixels (the tracker's region; the whole
        // frame when nothing narrowed it).
        let (rx0, rx1, ry0, ry1) = frame.readable_span();
        let lo = (centre - self.half)
            .ceil()
            .max(Vec2::new(rx0 as f32, ry0 as f32));
        let hi = (centre + self.half)
            .floor()
            .min(Vec2::new(rx1 as f32 - 1.0, ry1 as f32 - 1.0));
        if !(hi.x >= lo.x && hi.y >= lo.y) {
            return Lines::default();
        }
        let (x0, x1) = (lo.x as usize, hi.x as usize);
        let n = (x1 - x0 + 1).min(self.columns.len());
        let columns = &mut self.columns[..n];
        columns.fill(0);
        let (mut sum, mut fullest_row) = (0u64, 0u64);
        for y in lo.y as u32..=hi.y as u32 {
            let row = &frame.row(y)[x0 * 4..(x1 + 1) * 4];
            let mut line = 0u64;
            for (column, p) in columns.iter_mut().zip(row.chunks_exact(4)) {
                let w = centroid.weight(p[0], p[1], p[2]) as u64;
                *column += w;
                line += w;
            }
            sum += line;
            fullest_row = fullest_row.max(line);
        }
        let fullest_column = columns.iter().copied().max().unwrap_or(0);
        Lines {
            mass: sum,
            fullest: (fullest_column, fullest_row),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::color::{BinMap, ColorConfig, Kernel, Reference, window_histogram_mut};
    use crate::tracking::tracker::tests::{RED, desk};

    /// [`desk`]'s desk colour.
    const DESK: [u8; 3] = [225, 215, 195];

    const SIZE: (u32, u32) = (96, 72);

    /// The refinement's weights and the hidden part of the square of
    /// [`desk`] at (40, 30) in the first frame, its window 14 px.
    fn start() -> (LocalCentroid, HiddenPart) {
        start_on((40, 30), 12)
    }

    /// The same for a square of `side` px at `at`, in a window 1 px wider
    /// on each side.
    fn start_on(at: (u32, u32), side: u32) -> (LocalCentroid, HiddenPart) {
        let window = Rect::new(at.0 as i32 - 1, at.1 as i32 - 1, side + 2, side + 2);
        let px = desk(SIZE, at, side, true);
        let first = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let bins = BinMap::new(ColorConfig::default()).unwrap();
        let kernel = Kernel::new(window.width, window.height);
        let mut h = vec![0.0; bins.bin_count()];
        window_histogram_mut(&first, window.x, window.y, &kernel, &bins, &mut h);
        let reference = Reference::new(h).unwrap();
        let centroid = LocalCentroid::new(&first, window, &reference, &bins);
        let hidden = HiddenPart::new(&first, window, &centroid);
        (centroid, hidden)
    }

    #[test]
    fn a_marker_cut_by_the_border_has_its_centre_beyond_what_is_seen() {
        let (mut centroid, mut hidden) = start();
        assert!(hidden.full.mass > 0);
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

    /// The desk with the rows `y0..y1` (those in the frame) of the
    /// columns `x0..x1` painted `rgb`.
    fn band(x0: u32, x1: u32, y0: i32, y1: i32, rgb: [u8; 3]) -> Vec<u8> {
        let mut px = desk(SIZE, (0, 0), 0, false);
        for y in y0.max(0) as u32..y1 as u32 {
            for x in x0..x1 {
                let i = ((y * SIZE.0 + x) * 4) as usize;
                px[i..i + 3].copy_from_slice(&rgb);
            }
        }
        px
    }

    #[test]
    fn a_marker_blurred_along_the_border_is_not_taken_further_out() {
        // A square of 26 px (its window 28, measured by the extent), rows
        // −9..17 (a third of it past the top border, its centre at y =
        // 3.5), sharp, and smeared along the border over 26 px: half the
        // square's red over 52 columns. The smear dilutes every row alike:
        // the part in view is as far across the border either way, and so
        // is the centre. Measured by the mass, the smear's would be taken
        // 7 px out (the most, to y = 1), half its mass seeming hidden.
        let (mut centroid, mut hidden) = start_on((30, 20), 26);
        assert!(hidden.by_extent);
        let mixed = [0, 1, 2].map(|i| ((RED[i] as u16 + DESK[i] as u16) / 2) as u8);
        for px in [band(40, 66, -9, 17, RED), band(27, 79, -9, 17, mixed)] {
            let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
            let seen = centroid
                .refine(&frame, Vec2::new(53.0, 8.0), 3, Vec2::ZERO)
                .unwrap();
            assert!((seen.y - 8.0).abs() < 0.3, "{seen}");
            let c = hidden.centre(&frame, seen, &centroid);
            assert!((c.y - 3.5).abs() < 0.8, "{c} from {seen}");
        }
        // A window below SMALL_WINDOW measures by the mass.
        assert!(!start().1.by_extent);
    }

    #[test]
    fn a_marker_in_full_view_keeps_its_centroid() {
        let (centroid, mut hidden) = start();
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
        let (centroid, mut hidden) = start();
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
