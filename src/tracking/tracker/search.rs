//! [`Search`]: re-acquisition, the search of the whole frame for the
//! marker when no particle matches it.

use crate::frame::{Frame, Rect};
use crate::tracking::color::{BinMap, Reference};
use crate::tracking::mean_shift::MeanShiftConfig;
use crate::tracking::tracker::Match;
use crate::tracking::tracker::color_model::{ColorModel, marker_ratio};
use glam::Vec2;

/// How many peaks of the back-projection are refined and scored.
const CANDIDATES: usize = 4;

/// Re-acquisition: a back-projection of the reference model over a coarse
/// grid of the whole frame, box-filtered to the window size, whose best few
/// peaks are refined by mean shift and scored by ρ. All buffers are sized
/// at construction.
#[derive(Debug, Clone)]
pub(super) struct Search {
    /// `h₀ / (h₀ + h_background)` per bin: how much more the colour belongs
    /// to the marker than to the first frame's background.
    ratio: Vec<f32>,
    /// The window size.
    window: (u32, u32),
    /// Pixels between grid points.
    step: u32,
    cols: usize,
    rows: usize,
    /// The summed-area table of the back-projection, `(cols + 1) × (rows + 1)`.
    integral: Vec<f32>,
    /// `(mass, grid column, grid row)` of the best windows, best first.
    candidates: Vec<(f32, usize, usize)>,
}

impl Search {
    /// The search for the marker in `window` of the first frame, whose
    /// other pixels (every second one) are the background.
    pub(super) fn new(frame: &Frame, window: Rect, reference: &Reference, bins: &BinMap) -> Search {
        let whole = Rect::new(0, 0, frame.width(), frame.height());
        let ratio = marker_ratio(frame, window, whole, 2, reference, bins);
        let step = (window.width.min(window.height) / 4).max(1);
        let cols = frame.width().div_ceil(step) as usize;
        let rows = frame.height().div_ceil(step) as usize;
        Search {
            ratio,
            window: (window.width, window.height),
            step,
            cols,
            rows,
            integral: vec![0.0; (cols + 1) * (rows + 1)],
            candidates: Vec::with_capacity(CANDIDATES),
        }
    }

    /// `h₀ / (h₀ + h_background)` per bin: above ½ for the marker's
    /// colours.
    pub(super) fn marker_ratio(&self) -> &[f32] {
        &self.ratio
    }

    /// Searches the whole frame (its readable bounds): the best candidate by
    /// ρ after mean shift,
    /// among those that skin touches when `require_skin` (the marker is on
    /// a finger: a red object lying on the desk is not taken).
    pub(super) fn reacquire(
        &mut self,
        frame: &Frame,
        color: &mut ColorModel,
        mean_shift: &MeanShiftConfig,
        require_skin: bool,
    ) -> Option<Match> {
        self.find(frame, color.bins());
        let (kw, kh) = self.window;
        let step = self.step as f32;
        let box_size = Vec2::new(
            (kw / self.step).max(1) as f32,
            (kh / self.step).max(1) as f32,
        );
        let mut best: Option<Match> = None;
        for &(_, gx, gy) in &self.candidates {
            let centre = (Vec2::new(gx as f32, gy as f32) + 0.5 * box_size) * step;
            let r = color.mean_shift(frame, centre, mean_shift);
            if require_skin && !color.touches_skin(frame, r.position()) {
                continue;
            }
            if best.is_none_or(|b| r.rho > b.rho) {
                best = Some(Match {
                    position: r.position(),
                    rho: r.rho,
                });
            }
        }
        best
    }

    /// Fills `candidates` with up to [`CANDIDATES`] window centres (grid
    /// cells) of the largest back-projection mass, far enough apart.
    fn find(&mut self, frame: &Frame, bins: &BinMap) {
        let (cols, rows, step) = (self.cols, self.rows, self.step);
        let stride = cols + 1;
        for gy in 0..rows {
            let mut run = 0.0f32;
            let y = (gy as u32 * step + step / 2).min(frame.height() - 1);
            // Grid points outside the frame's readable bounds count as no
            // marker: a search on a region scans only the region.
            let row = frame
                .readable(frame.bounds().x, y as i32)
                .then(|| frame.row(y));
            for gx in 0..cols {
                let x = (gx as u32 * step + step / 2).min(frame.width() - 1) as usize;
                let r = match row {
                    Some(row) if frame.readable(x as i32, y as i32) => {
                        let p = &row[x * 4..x * 4 + 3];
                        self.ratio[bins.bin(p[0], p[1], p[2])]
                    }
                    _ => 0.0,
                };
                // Colours at least as likely on the marker as elsewhere.
                run += if r > 0.5 { r } else { 0.0 };
                self.integral[(gy + 1) * stride + gx + 1] =
                    self.integral[gy * stride + gx + 1] + run;
            }
        }
        let (kw, kh) = self.window;
        let bw = ((kw / step) as usize).clamp(1, cols);
        let bh = ((kh / step) as usize).clamp(1, rows);
        self.candidates.clear();
        for _ in 0..CANDIDATES {
            let mut best = (0.0f32, 0usize, 0usize);
            for gy in 0..=rows - bh {
                for gx in 0..=cols - bw {
                    let s = self.integral[(gy + bh) * stride + gx + bw]
                        - self.integral[gy * stride + gx + bw]
                        - self.integral[(gy + bh) * stride + gx]
                        + self.integral[gy * stride + gx];
                    if s > best.0 && !self.near_taken(gx, gy, bw, bh) {
                        best = (s, gx, gy);
                    }
                }
            }
            if best.0 <= 0.0 {
                break;
            }
            self.candidates.push(best);
        }
    }

    /// Whether the window at grid cell `(gx, gy)` overlaps a candidate's.
    fn near_taken(&self, gx: usize, gy: usize, bw: usize, bh: usize) -> bool {
        self.candidates
            .iter()
            .any(|&(_, cx, cy)| cx.abs_diff(gx) < bw && cy.abs_diff(gy) < bh)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::color::ColorConfig;
    use crate::tracking::tracker::tests::desk;

    const SIZE: (u32, u32) = (96, 72);

    /// A search made on a first frame with the square at (10, 10), and
    /// the colour model of that frame.
    fn start() -> (Search, ColorModel) {
        let px = desk(SIZE, (10, 10), 12, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let window = Rect::new(9, 9, 14, 14);
        let color = ColorModel::new(&frame, window, ColorConfig::default()).unwrap();
        (
            Search::new(&frame, window, color.reference(), color.bins()),
            color,
        )
    }

    #[test]
    fn the_marker_colours_are_those_the_background_lacks() {
        let (search, color) = start();
        let red = color.bins().bin(200, 25, 35);
        let desk = color.bins().bin(225, 215, 195);
        assert!(search.marker_ratio()[red] > 0.9);
        assert!(search.marker_ratio()[desk] < 0.5);
        assert_eq!(search.step, 3);
    }

    /// Re-acquisition in `px` by the search of [`start`].
    fn reacquire_in(px: &[u8], require_skin: bool) -> (Option<Match>, Search) {
        let (mut search, mut color) = start();
        let frame = Frame::new(px, SIZE.0, SIZE.1).unwrap();
        let config = MeanShiftConfig::default();
        let found = search.reacquire(&frame, &mut color, &config, require_skin);
        (found, search)
    }

    #[test]
    fn finds_the_marker_anywhere_in_the_frame() {
        let (found, search) = reacquire_in(&desk(SIZE, (70, 50), 12, true), true);
        let found = found.unwrap();
        assert!(
            (found.position - Vec2::new(75.5, 55.5)).length() < 2.0,
            "{found:?}"
        );
        assert!(found.rho > 0.9);
        // The candidates do not overlap, the best first.
        let c = &search.candidates;
        assert!(!c.is_empty() && c.len() <= CANDIDATES);
        assert!(c.windows(2).all(|w| w[0].0 >= w[1].0));
    }

    #[test]
    fn a_red_object_without_skin_is_not_taken_when_skin_is_required() {
        let px = desk(SIZE, (70, 50), 12, false);
        assert_eq!(reacquire_in(&px, true).0, None);
        assert!(reacquire_in(&px, false).0.unwrap().rho > 0.9);
    }

    #[test]
    fn nothing_of_the_marker_colours_gives_no_candidate() {
        let px = desk(SIZE, (0, 0), 0, false);
        let (found, search) = reacquire_in(&px, false);
        assert_eq!(found, None);
        assert!(search.candidates.is_empty());
    }
}
