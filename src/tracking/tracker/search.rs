//! [`Search`]: re-acquisition, the search of the whole frame for the
//! marker when no particle matches it.

use crate::frame::{Frame, Rect};
use crate::tracking::color::{BinMap, Reference};
use crate::tracking::constants::{
    CANDIDATES, LONG_STREAK_FILL, LONG_STREAK_MASS, LONG_STREAK_RHO, LONG_STREAK_SPAN, OWN_COLOUR,
    SMEARED_BELOW, STREAK_FILL, STREAK_REACH, STREAK_RHO, STREAK_SKIN,
};
use crate::tracking::marker_finder::is_skin;
use crate::tracking::mean_shift::MeanShiftConfig;
use crate::tracking::tracker::Match;
use crate::tracking::tracker::color_model::{ColorModel, marker_ratio};
use crate::tracking::tracker::look_alikes::LookAlikes;
use glam::Vec2;
use std::ops::RangeInclusive;

/// Iterations of the streak's centroid.
const STREAK_ITERATIONS: usize = 3;

/// A find of the search: where, how well it matches, and how much of the
/// marker's colour is there.
#[derive(Debug, Clone, Copy, PartialEq)]
pub(super) struct Find {
    /// The window centre after mean shift, and ρ there.
    pub(super) at: Match,
    /// The back-projection mass of the candidate's window, as a share of
    /// the marker's in the first frame: about 1 for the marker, and still
    /// for the marker smeared by motion blur (its colours, mixed with the
    /// background's, stay marker colours), well below 1 for a window that
    /// merely touches some. Of the grid's window where the candidate
    /// started and of the one nearest to where mean shift took it, the
    /// larger: the best window by ρ is often not the best by mass (the end
    /// of a streak, a tape entering at speed), and the window it started
    /// from may hold little of the marker.
    pub(super) fill: f32,
    /// Whether the find is a streak longer than its window
    /// ([`Search::is_long_streak`]): its window holds too little of the
    /// marker's colour for [`STREAK_FILL`], the box about it enough.
    pub(super) long_streak: bool,
    /// The share of skin-coloured pixels in the box of
    /// [`LONG_STREAK_SPAN`] windows about the find
    /// ([`Search::skin_share_about`]): a streak's box holds little skin
    /// ([`STREAK_SKIN`]), the finger's own body much.
    pub(super) skin: f32,
}

impl Find {
    /// Whether the find is the marker: it matches the reference at least
    /// `accept_above`; or it holds a whole marker's worth of marker colour
    /// ([`STREAK_FILL`]) and matches at least [`STREAK_RHO`]: a marker
    /// smeared by motion blur, whose colours are diluted by the background
    /// over its path so that ρ falls to 0.1–0.6 at 20 to 50 px/frame
    /// (the tune side's `margins/jpeg`), while nothing else that skin
    /// touches holds that much marker colour. A streak longer than its
    /// window holds a marker's worth of colour in a box about it instead
    /// ([`Find::long_streak`]).
    pub(super) fn is_marker(&self, accept_above: f32) -> bool {
        self.at.rho >= accept_above || self.is_streak(accept_above)
    }

    /// Whether the find looks like a marker smeared by motion blur: a whole
    /// marker's worth of its colour ([`STREAK_FILL`]) that matches below
    /// [`SMEARED_BELOW`]. Such a find needs no skin around it: the finger
    /// is smeared with the marker, and the skin test (a tenth of a ring
    /// around the window skin-coloured) fails on a fast sweep; a red
    /// object on the desk is not smeared, and where it holds that much
    /// marker colour it matches well ("distractor" keeps 0.19 px).
    pub(super) fn looks_smeared(&self) -> bool {
        self.holds_marker_colour() && self.at.rho < SMEARED_BELOW
    }

    /// Whether the find is a motion-blurred marker (a streak of its
    /// colour) rather than a match: see [`Find::is_marker`].
    pub(super) fn is_streak(&self, accept_above: f32) -> bool {
        self.at.rho < accept_above && self.holds_marker_colour() && self.at.rho >= STREAK_RHO
    }

    /// Whether the search prefers this find to `other`: the marker
    /// ([`Find::is_marker`]) before what is not, then the better ρ.
    pub(super) fn ranks_above(&self, other: &Find, accept_above: f32) -> bool {
        let rank = |f: &Find| (f.is_marker(accept_above), f.at.rho);
        rank(self) > rank(other)
    }

    /// Whether the find holds a whole marker's worth of its colour: in its
    /// window ([`STREAK_FILL`]), or, a streak longer than the window, about
    /// it ([`Find::long_streak`], matching below [`LONG_STREAK_RHO`]); and
    /// its box is not mostly skin
    /// ([`STREAK_SKIN`]: the finger, with the tape out of view).
    fn holds_marker_colour(&self) -> bool {
        (self.fill >= STREAK_FILL || (self.long_streak && self.at.rho < LONG_STREAK_RHO))
            && self.skin < STREAK_SKIN
    }
}

/// Re-acquisition: a back-projection of the reference model over a coarse
/// grid of the whole frame, box-filtered to the window size, whose best few
/// peaks are refined by mean shift and scored by ρ. All buffers are sized
/// at construction.
/// What a find must be to be taken ([`Search::reacquire`]).
#[derive(Debug, Clone, Copy)]
pub(super) struct FindRules<'a> {
    /// Skin must touch it (or it be a smear of the marker's colour).
    pub(super) require_skin: bool,
    /// The ρ a match needs (a streak needs less).
    pub(super) accept_above: f32,
    /// Where the tape's colours stayed while the tape was elsewhere: never
    /// taken.
    pub(super) look_alikes: Option<&'a LookAlikes>,
}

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
    /// The same of the marker's own colours ([`OWN_COLOUR`]), a count.
    own: Vec<f32>,
    /// The back-projection mass of the first frame's best window, the
    /// marker's: what [`Find::fill`] is a share of.
    marker_mass: f32,
    /// The own colours' count in the box of [`LONG_STREAK_SPAN`] windows
    /// about the marker in the first frame.
    marker_own: f32,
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
        let mut search = Search {
            ratio,
            window: (window.width, window.height),
            step,
            cols,
            rows,
            integral: vec![0.0; (cols + 1) * (rows + 1)],
            own: vec![0.0; (cols + 1) * (rows + 1)],
            marker_mass: 0.0,
            marker_own: 0.0,
            candidates: Vec::with_capacity(CANDIDATES + 1),
        };
        search.find(frame, bins);
        search.marker_mass = search.candidates.first().map_or(0.0, |c| c.0);
        let (cx, cy) = window.center();
        search.marker_own = search.own_about(Vec2::new(cx, cy));
        search
    }

    /// `h₀ / (h₀ + h_background)` per bin: above ½ for the marker's
    /// colours.
    pub(super) fn marker_ratio(&self) -> &[f32] {
        &self.ratio
    }

    /// Searches the whole frame (its readable bounds): the best candidate by
    /// ρ after mean shift,
    /// among those that skin touches when `require_skin` (the marker is on
    /// a finger: a red object lying on the desk is not taken), that the
    /// frame's border cuts ([`ColorModel::skin_or_border`]: the finger of a
    /// tape coming into view is still out of it), or that look smeared
    /// ([`Find::looks_smeared`]). A candidate that is the marker
    /// ([`Find::is_marker`] with `accept_above`) goes before one that is
    /// not, whatever their ρ: on a sweep the streak matches at ρ 0.04–0.1,
    /// and a window that holds a little of its colour elsewhere can match
    /// better, but is no find.
    ///
    /// With `near`, `(centre, radius)`, the window of most marker colour
    /// whose centre lies within `radius` px of `centre` on each axis (and
    /// that overlaps no other candidate) is a candidate too, taken only
    /// when it matches at least `accept_above`: the finger's rim, with the
    /// tape out of view, holds a streak's worth of marker colour near where
    /// the tip left.
    pub(super) fn reacquire(
        &mut self,
        frame: &Frame,
        color: &mut ColorModel,
        mean_shift: &MeanShiftConfig,
        rules: FindRules,
        near: Option<(Vec2, f32)>,
    ) -> Option<Find> {
        let FindRules {
            require_skin,
            accept_above,
            look_alikes,
        } = rules;
        self.find(frame, color.bins());
        let found = self.candidates.len();
        if let Some((centre, radius)) = near {
            self.add_nearest(centre, radius);
        }
        let (kw, kh) = self.window;
        let step = self.step as f32;
        let box_size = Vec2::new(
            (kw / self.step).max(1) as f32,
            (kh / self.step).max(1) as f32,
        );
        let mut best: Option<Find> = None;
        for (k, &(mass, gx, gy)) in self.candidates.iter().enumerate() {
            let centre = (Vec2::new(gx as f32, gy as f32) + 0.5 * box_size) * step;
            let r = color.mean_shift(frame, centre, mean_shift);
            let mass = mass.max(self.mass_at(r.position()));
            let fill = if self.marker_mass > 0.0 {
                mass / self.marker_mass
            } else {
                0.0
            };
            let find = Find {
                at: Match {
                    position: r.position(),
                    rho: r.rho,
                },
                fill,
                long_streak: self.is_long_streak(r.position(), fill),
                skin: self.skin_share_about(frame, r.position()),
            };
            // The window near the last estimate must match: the finger's
            // rim, with the tape out of view, holds a streak's worth of the
            // marker's colour there.
            if k >= found && find.at.rho < accept_above {
                continue;
            }
            // A look-alike is passed over, however well it matches.
            if look_alikes.is_some_and(|l| l.holds(frame, color.bins(), find.at.position)) {
                continue;
            }
            if require_skin
                && !find.looks_smeared()
                && !color.skin_or_border(frame, r.position(), &self.ratio)
            {
                continue;
            }
            if best.is_none_or(|b| find.ranks_above(&b, accept_above)) {
                best = Some(find);
            }
        }
        best
    }

    /// The centre of the streak of marker colour about `start`: the
    /// centroid of the back-projection (the search's grid, the colours at
    /// least as likely on the marker as elsewhere) over a square
    /// [`STREAK_REACH`] windows on a side, [`STREAK_ITERATIONS`] times. A
    /// streak is longer than a window, and the best window on it (where
    /// the search and mean shift stop) lies anywhere along it; its middle
    /// is the middle of the exposure, where the tip is.
    pub(super) fn streak_centre(&self, frame: &Frame, bins: &BinMap, start: Vec2) -> Vec2 {
        let (kw, kh) = self.window;
        let half = 0.5 * STREAK_REACH * Vec2::new(kw as f32, kh as f32);
        // Only the frame's readable pixels (the tracker's region; the whole
        // frame while lost).
        let (x0, x1, y0, y1) = frame.readable_span();
        let min = Vec2::new(x0 as f32, y0 as f32);
        let max = Vec2::new(x1 as f32 - 1.0, y1 as f32 - 1.0);
        let step = self.step as usize;
        let mut c = start;
        for _ in 0..STREAK_ITERATIONS {
            let lo = (c - half).clamp(min, max);
            let hi = (c + half).clamp(min, max);
            let (mut sum, mut moment) = (0.0f32, Vec2::ZERO);
            for y in (lo.y as u32..=hi.y as u32).step_by(step) {
                let row = frame.row(y);
                for x in (lo.x as u32..=hi.x as u32).step_by(step) {
                    let p = &row[x as usize * 4..x as usize * 4 + 3];
                    let r = self.ratio[bins.bin(p[0], p[1], p[2])];
                    if r > 0.5 {
                        sum += r;
                        moment += r * Vec2::new(x as f32, y as f32);
                    }
                }
            }
            if sum <= 0.0 {
                break;
            }
            c = moment / sum;
        }
        c
    }

    /// Fills `candidates` with up to [`CANDIDATES`] window centres (grid
    /// cells) of the largest back-projection mass, far enough apart.
    fn find(&mut self, frame: &Frame, bins: &BinMap) {
        let (cols, rows, step) = (self.cols, self.rows, self.step);
        let stride = cols + 1;
        for gy in 0..rows {
            let (mut run, mut run_own) = (0.0f32, 0.0f32);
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
                run_own += if r >= OWN_COLOUR { 1.0 } else { 0.0 };
                self.own[(gy + 1) * stride + gx + 1] = self.own[gy * stride + gx + 1] + run_own;
            }
        }
        let (bw, bh) = self.grid_window();
        self.candidates.clear();
        for _ in 0..CANDIDATES {
            let best = self.best_free_window(0..=cols - bw, 0..=rows - bh);
            if best.0 <= 0.0 {
                break;
            }
            self.candidates.push(best);
        }
    }

    /// The back-projection mass (as the last [`Search::find`] filled the
    /// grid) of the grid's window nearest to the window centred at
    /// `centre`, kept inside the grid.
    fn mass_at(&self, centre: Vec2) -> f32 {
        let step = self.step as f32;
        let (bw, bh) = self.grid_window();
        // A window at cell g has its centre at (g + b/2)·step.
        let origin = |c: f32, b: usize, n: usize| -> usize {
            let g = (c / step - 0.5 * b as f32).round();
            (g.max(0.0) as usize).min(n - b)
        };
        self.window_mass(
            origin(centre.x, bw, self.cols),
            origin(centre.y, bh, self.rows),
            bw,
            bh,
        )
    }

    /// The window's size in grid cells (columns, rows), at least one and at
    /// most the grid's.
    fn grid_window(&self) -> (usize, usize) {
        let (kw, kh) = self.window;
        (
            ((kw / self.step) as usize).clamp(1, self.cols),
            ((kh / self.step) as usize).clamp(1, self.rows),
        )
    }

    /// The back-projection mass (as the last [`Search::find`] filled the
    /// grid) of the `bw`×`bh` cells from grid cell `(gx, gy)`: four reads of
    /// the summed-area table.
    fn window_mass(&self, gx: usize, gy: usize, bw: usize, bh: usize) -> f32 {
        let stride = self.cols + 1;
        self.integral[(gy + bh) * stride + gx + bw]
            - self.integral[gy * stride + gx + bw]
            - self.integral[(gy + bh) * stride + gx]
            + self.integral[gy * stride + gx]
    }

    /// Whether a find centred at `centre` whose window holds `fill` of the
    /// marker's colour ([`Find::fill`]) is a streak longer than its window:
    /// the window holds at least [`LONG_STREAK_FILL`] but less than
    /// [`STREAK_FILL`], and the box of [`LONG_STREAK_SPAN`] windows about
    /// it holds at least [`LONG_STREAK_MASS`] of the marker's own colours
    /// ([`OWN_COLOUR`], as the first frame's box about the marker). A sweep at 165
    /// px/frame (1280×720) is a streak five tapes long whose best window
    /// holds 0.2–0.4 of the marker's colour; the finger, with the tape out
    /// of view, also holds some of the tape's rim colours, but few of its
    /// own and much skin.
    fn is_long_streak(&self, centre: Vec2, fill: f32) -> bool {
        if !(LONG_STREAK_FILL..STREAK_FILL).contains(&fill) || self.marker_own <= 0.0 {
            return false;
        }
        self.own_about(centre) >= LONG_STREAK_MASS * self.marker_own
    }

    /// The count of the marker's own colours ([`OWN_COLOUR`], as the last
    /// [`Search::find`] filled the grid) in the box of [`LONG_STREAK_SPAN`]
    /// windows centred at `centre`, clipped to the grid.
    fn own_about(&self, centre: Vec2) -> f32 {
        let (kw, kh) = self.window;
        let step = self.step as f32;
        let half = 0.5 * LONG_STREAK_SPAN * Vec2::new(kw as f32, kh as f32) / step;
        let c = centre / step;
        let cell = |v: f32, n: usize| (v.round().max(0.0) as usize).min(n);
        let (x0, x1) = (cell(c.x - half.x, self.cols), cell(c.x + half.x, self.cols));
        let (y0, y1) = (cell(c.y - half.y, self.rows), cell(c.y + half.y, self.rows));
        let stride = self.cols + 1;
        self.own[y1 * stride + x1] - self.own[y0 * stride + x1] - self.own[y1 * stride + x0]
            + self.own[y0 * stride + x0]
    }

    /// The share of skin-coloured pixels ([`is_skin`]) on the search's grid
    /// in the box of [`LONG_STREAK_SPAN`] windows centred at `centre`
    /// (its readable part; 0 when none is).
    fn skin_share_about(&self, frame: &Frame, centre: Vec2) -> f32 {
        let (kw, kh) = self.window;
        let half = 0.5 * LONG_STREAK_SPAN * Vec2::new(kw as f32, kh as f32);
        let (x0, x1, y0, y1) = frame.readable_span();
        if x0 >= x1 || y0 >= y1 {
            return 0.0;
        }
        let lo = (centre - half).max(Vec2::new(x0 as f32, y0 as f32));
        let hi = (centre + half).min(Vec2::new(x1 as f32 - 1.0, y1 as f32 - 1.0));
        if !(lo.x <= hi.x && lo.y <= hi.y) {
            return 0.0;
        }
        let step = self.step as usize;
        let (mut skin, mut all) = (0u32, 0u32);
        for y in (lo.y as u32..=hi.y as u32).step_by(step) {
            let row = frame.row(y);
            for x in (lo.x as u32..=hi.x as u32).step_by(step) {
                let p = &row[x as usize * 4..x as usize * 4 + 3];
                all += 1;
                skin += is_skin(p[0], p[1], p[2]) as u32;
            }
        }
        if all == 0 {
            0.0
        } else {
            skin as f32 / all as f32
        }
    }

    /// Adds the grid window of the largest mass whose centre lies within
    /// `radius` px of `centre` (on each axis) and that overlaps no
    /// candidate, if any holds marker colour.
    fn add_nearest(&mut self, centre: Vec2, radius: f32) {
        let (bw, bh) = self.grid_window();
        let step = self.step as f32;
        let cell = |c: f32, b: usize, n: usize| -> usize {
            let g = (c / step - 0.5 * b as f32).max(0.0) as usize;
            g.min(n - b)
        };
        let (gx0, gx1) = (
            cell(centre.x - radius, bw, self.cols),
            cell(centre.x + radius, bw, self.cols),
        );
        let (gy0, gy1) = (
            cell(centre.y - radius, bh, self.rows),
            cell(centre.y + radius, bh, self.rows),
        );
        let best = self.best_free_window(gx0..=gx1, gy0..=gy1);
        if best.0 > 0.0 {
            self.candidates.push(best);
        }
    }

    /// `(mass, column, row)` of the grid window of the largest mass
    /// (`0.0` when none holds any) among those from the cells `columns` ×
    /// `rows` that overlap no candidate.
    fn best_free_window(
        &self,
        columns: RangeInclusive<usize>,
        rows: RangeInclusive<usize>,
    ) -> (f32, usize, usize) {
        let (bw, bh) = self.grid_window();
        let mut best = (0.0f32, 0usize, 0usize);
        for gy in rows {
            for gx in columns.clone() {
                let s = self.window_mass(gx, gy, bw, bh);
                if s > best.0 && !self.near_taken(gx, gy, bw, bh) {
                    best = (s, gx, gy);
                }
            }
        }
        best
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
    use crate::tracking::tracker::tests::{RED, SKIN, desk};

    const SIZE: (u32, u32) = (96, 72);

    fn rules(require_skin: bool, accept_above: f32) -> FindRules<'static> {
        FindRules {
            require_skin,
            accept_above,
            look_alikes: None,
        }
    }

    /// A search made on a first frame with the square at (10, 10), and
    /// the colour model of that frame.
    fn start() -> (Search, ColorModel) {
        start_on(&desk(SIZE, (10, 10), 12, true))
    }

    /// A search made on the first frame `px`, the window about (10, 10).
    fn start_on(px: &[u8]) -> (Search, ColorModel) {
        let frame = Frame::new(px, SIZE.0, SIZE.1).unwrap();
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
    fn reacquire_in(px: &[u8], require_skin: bool) -> (Option<Find>, Search) {
        let (mut search, mut color) = start();
        let frame = Frame::new(px, SIZE.0, SIZE.1).unwrap();
        let config = MeanShiftConfig::default();
        let found = search.reacquire(&frame, &mut color, &config, rules(require_skin, 0.7), None);
        (found, search)
    }

    #[test]
    fn finds_the_marker_anywhere_in_the_frame() {
        let (found, search) = reacquire_in(&desk(SIZE, (70, 50), 12, true), true);
        let found = found.unwrap();
        assert!((found.fill - 1.0).abs() < 0.2, "{found:?}");
        assert!(found.is_marker(0.7) && !found.is_streak(0.7) && !found.looks_smeared());
        let found = found.at;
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
        assert!(reacquire_in(&px, false).0.unwrap().at.rho > 0.9);
    }

    #[test]
    fn a_marker_cut_by_the_frame_border_is_taken_without_skin() {
        // Its finger would lie beyond the border, where the skin test's
        // ring cannot see it; the tape itself shows on the frame's edge.
        // Inside the frame (above) it is refused.
        let px = desk(SIZE, (84, 30), 12, false);
        let found = reacquire_in(&px, true).0.expect("the marker");
        assert!(found.at.rho > 0.9 && found.is_marker(0.7), "{found:?}");
        assert!((found.at.position - Vec2::new(89.5, 35.5)).length() < 2.0);
        // Near the border but not cut by it, a red object still needs skin.
        let px = desk(SIZE, (83, 30), 12, false);
        assert!(reacquire_in(&px, true).0.is_none());
    }

    #[test]
    fn nothing_of_the_marker_colours_gives_no_candidate() {
        let px = desk(SIZE, (0, 0), 0, false);
        let (found, search) = reacquire_in(&px, false);
        assert_eq!(found, None);
        assert!(search.candidates.is_empty());
    }

    /// The marker's red mixed with the desk's colour, `alpha` of red.
    fn mixed(alpha: f32) -> [u8; 3] {
        let desk = [225u8, 215, 195];
        let mut c = [0u8; 3];
        for ((c, &red), &bg) in c.iter_mut().zip(&RED).zip(&desk) {
            *c = (alpha * red as f32 + (1.0 - alpha) * bg as f32) as u8;
        }
        c
    }

    /// `px` with the rectangle `(x0, y0)`–`(x1, y1)` (exclusive) painted
    /// `rgb`.
    fn paint(mut px: Vec<u8>, (x0, y0): (u32, u32), (x1, y1): (u32, u32), rgb: [u8; 3]) -> Vec<u8> {
        for y in y0..y1 {
            for x in x0..x1 {
                let i = ((y * SIZE.0 + x) * 4) as usize;
                px[i..i + 3].copy_from_slice(&rgb);
            }
        }
        px
    }

    #[test]
    fn a_streak_of_marker_colour_is_found_without_skin_and_centred() {
        // The first frame's square has a rim of its red mixed with the
        // desk, as a real edge does; a fast sweep smears the marker into a
        // streak of such mixed colours, 60 px long, with no skin around.
        let rim = mixed(0.6);
        let first = paint(desk(SIZE, (0, 0), 0, false), (8, 8), (24, 24), rim);
        let first = paint(first, (10, 10), (22, 22), RED);
        let (mut search, mut color) = start_on(&first);
        let px = paint(desk(SIZE, (0, 0), 0, false), (20, 40), (80, 52), rim);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let config = MeanShiftConfig::default();
        let found = search.reacquire(&frame, &mut color, &config, rules(true, 0.7), None);
        let found = found.expect("a streak");
        assert!(found.fill >= STREAK_FILL, "{found:?}");
        assert!(found.looks_smeared() && found.is_streak(0.7) && found.is_marker(0.7));
        // The best window lies somewhere along the streak; its centre is
        // the streak's middle.
        let c = search.streak_centre(&frame, color.bins(), found.at.position);
        assert!((c - Vec2::new(49.5, 45.5)).length() < 3.0, "{c}");
    }

    #[test]
    fn a_streak_is_centred_on_the_readable_part_of_the_frame_only() {
        // The same streak, 60 px long, in a frame whose readable bounds (the
        // tracker's region) stop at x = 50: what lies beyond is never read
        // (in test builds `Frame::row` would panic), and the centre is that
        // of the part in the bounds.
        let rim = mixed(0.6);
        let first = paint(desk(SIZE, (0, 0), 0, false), (8, 8), (24, 24), rim);
        let first = paint(first, (10, 10), (22, 22), RED);
        let (search, color) = start_on(&first);
        let px = paint(desk(SIZE, (0, 0), 0, false), (20, 40), (80, 52), rim);
        let whole = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let region = whole.with_bounds(Rect::new(0, 0, 50, SIZE.1));
        let c = search.streak_centre(&region, color.bins(), Vec2::new(45.0, 45.5));
        assert!((c - Vec2::new(34.5, 45.5)).length() < 3.0, "{c}");
    }

    #[test]
    fn the_mass_at_a_window_is_that_of_the_nearest_grid_window() {
        let (mut search, color) = start();
        let px = desk(SIZE, (70, 50), 12, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        search.find(&frame, color.bins());
        let marker = search.mass_at(Vec2::new(75.5, 55.5));
        assert!((marker / search.marker_mass - 1.0).abs() < 0.2, "{marker}");
        // Half a window off, about half of it; far off, none.
        let half = search.mass_at(Vec2::new(75.5 - 7.0, 55.5));
        assert!(
            half > 0.3 * marker && half < 0.7 * marker,
            "{half} of {marker}"
        );
        assert_eq!(search.mass_at(Vec2::new(20.0, 20.0)), 0.0);
        // Centres outside the frame are kept to the grid's windows.
        assert_eq!(search.mass_at(Vec2::new(-50.0, -50.0)), 0.0);
        // The marker in the corner: the last window of the grid (columns
        // 28–31 of 32, rows 20–23 of 24, centre (90, 66)) holds it.
        let px = desk(SIZE, (84, 60), 12, true);
        search.find(&Frame::new(&px, SIZE.0, SIZE.1).unwrap(), color.bins());
        let last = search.mass_at(Vec2::new(90.0, 66.0));
        assert!(last > 0.5 * search.marker_mass, "{last}");
        assert_eq!(search.mass_at(Vec2::new(500.0, 500.0)), last);
    }

    /// The desk of [`desk`] with each of `rects` painted its colour, in
    /// order.
    fn painted(rects: &[(Rect, [u8; 3])]) -> Vec<u8> {
        let mut px = desk(SIZE, (0, 0), 0, false);
        for &(r, rgb) in rects {
            for y in r.y as u32..r.y as u32 + r.height {
                for x in r.x as u32..r.x as u32 + r.width {
                    let i = ((y * SIZE.0 + x) * 4) as usize;
                    px[i..i + 3].copy_from_slice(&rgb);
                }
            }
        }
        px
    }

    #[test]
    fn the_window_near_the_last_estimate_is_a_candidate_when_it_matches() {
        // Four red objects larger than the marker, without skin, take the
        // frame's four best windows; the marker, on its finger, is none of
        // them.
        let objects =
            [(6, 6), (30, 6), (54, 6), (6, 40)].map(|(x, y)| (Rect::new(x, y, 14, 14), RED));
        let on_finger = |marker: Rect| {
            let mut rects = vec![(Rect::new(62, 44, 28, 24), SKIN), (marker, RED)];
            rects.extend(objects);
            painted(&rects)
        };
        let (mut search, mut color) = start();
        let config = MeanShiftConfig::default();
        let px = on_finger(Rect::new(70, 50, 12, 12));
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let mut reacquire =
            |near| search.reacquire(&frame, &mut color, &config, rules(true, 0.7), near);
        assert_eq!(reacquire(None), None);
        // Within two windows of the last estimate, the marker is found.
        let found = reacquire(Some((Vec2::new(60.0, 62.0), 28.0))).expect("the marker");
        assert!(found.at.rho > 0.9, "{found:?}");
        assert!((found.at.position - Vec2::new(75.5, 55.5)).length() < 2.0);
        // Out of reach, it is not.
        assert_eq!(reacquire(Some((Vec2::new(20.0, 62.0), 10.0))), None);
        // A thin band of marker colour on the finger (its rim, with the
        // tape out of view) is taken near it only when it matches at least
        // `accept_above`.
        let px = on_finger(Rect::new(64, 54, 24, 3));
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let near = Some((Vec2::new(75.0, 55.0), 28.0));
        let band = search.reacquire(&frame, &mut color, &config, rules(true, 0.7), near);
        let rho = band.expect("the band, matching above 0.7").at.rho;
        assert!((0.7..0.8).contains(&rho), "{rho}");
        assert_eq!(
            search.reacquire(&frame, &mut color, &config, rules(true, 0.8), near),
            None
        );
    }

    #[test]
    fn a_streak_longer_than_its_window_is_told_from_the_finger() {
        let (mut search, color) = start();
        // A band of the marker's red, 4 px tall and 60 long: a window (14
        // px) on it holds about a third of the marker's colour, the box of
        // three windows about it more than the marker's whole.
        let band = (Rect::new(20, 40, 60, 4), RED);
        let px = painted(&[band]);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        search.find(&frame, color.bins());
        let on = Vec2::new(50.0, 42.0);
        assert!(search.is_long_streak(on, 0.3));
        assert!(search.skin_share_about(&frame, on) < STREAK_SKIN);
        // Its window's fill decides the rest: a whole marker's worth is a
        // streak of its own, almost nothing no streak.
        assert!(!search.is_long_streak(on, 0.5));
        assert!(!search.is_long_streak(on, 0.05));
        // Beside the band, the box holds none of it.
        assert!(!search.is_long_streak(Vec2::new(50.0, 12.0), 0.3));
        // The same band along a finger (skin over most of the box): the
        // finger, not a streak, whatever colour it holds.
        let px = painted(&[(Rect::new(30, 22, 40, 40), SKIN), band]);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        search.find(&frame, color.bins());
        assert!(search.is_long_streak(on, 0.3));
        let skin = search.skin_share_about(&frame, on);
        assert!(skin >= STREAK_SKIN, "{skin}");
        // Outside the readable bounds there is nothing to count.
        let region = frame.with_bounds(Rect::new(0, 0, 10, 10));
        assert_eq!(search.skin_share_about(&region, on), 0.0);
    }

    #[test]
    fn what_a_find_is() {
        let find = |rho: f32, fill: f32| Find {
            at: Match {
                position: Vec2::ZERO,
                rho,
            },
            fill,
            long_streak: false,
            skin: 0.0,
        };
        // A match is the marker whatever its fill.
        assert!(find(0.8, 0.1).is_marker(0.7) && !find(0.8, 0.1).is_streak(0.7));
        // A poor match with a whole marker's worth of its colour: a streak.
        assert!(find(0.3, 0.9).is_streak(0.7) && find(0.3, 0.9).looks_smeared());
        assert!(find(STREAK_RHO, STREAK_FILL).is_marker(0.7));
        // Too little colour, or no match at all: nothing.
        assert!(!find(0.3, 0.3).is_marker(0.7) && !find(0.3, 0.3).looks_smeared());
        assert!(!find(0.01, 0.9).is_marker(0.7));
        // A look-alike that matches well is not smeared: it needs skin.
        assert!(!find(0.6, 0.9).looks_smeared() && find(0.6, 0.9).is_streak(0.7));
        // A streak longer than its window holds too little in it, but is a
        // streak all the same.
        let long = Find {
            long_streak: true,
            ..find(0.1, 0.3)
        };
        assert!(long.is_streak(0.7) && long.looks_smeared() && long.is_marker(0.7));
        assert!(!find(0.1, 0.3).is_marker(0.7));
        // But only as a poor match: one that matches better is a window on
        // a tape half hidden, or on the finger beside it, not a streak.
        for rho in [LONG_STREAK_RHO, 0.2, 0.55] {
            let half_hidden = Find {
                long_streak: true,
                ..find(rho, 0.3)
            };
            assert!(
                !half_hidden.is_streak(0.7) && !half_hidden.is_marker(0.7),
                "{rho}"
            );
        }
        // Nor is a box mostly of skin a streak, however much colour it
        // holds: the finger.
        let finger = Find {
            skin: STREAK_SKIN,
            ..find(0.1, 0.9)
        };
        assert!(!finger.is_streak(0.7) && !finger.looks_smeared() && !finger.is_marker(0.7));
        assert!(find(0.1, 0.9).is_streak(0.7));
        // The search takes a streak before a better match that is no
        // marker, and among markers (or among the rest) the better ρ.
        assert!(find(0.05, 0.9).ranks_above(&find(0.5, 0.2), 0.7));
        assert!(!find(0.5, 0.2).ranks_above(&find(0.05, 0.9), 0.7));
        assert!(find(0.8, 0.9).ranks_above(&find(0.3, 0.9), 0.7));
        assert!(find(0.5, 0.2).ranks_above(&find(0.4, 0.2), 0.7));
    }
}
