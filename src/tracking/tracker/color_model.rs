//! [`ColorModel`]: the reference colour model as the tracker compares
//! windows with it.

use crate::error::Error;
use crate::frame::{Frame, Rect};
use crate::tracking::color::{
    BinMap, ColorConfig, Kernel, LatticeBins, PARTICLE_SAMPLES, RHO_SCRATCH, Reference,
    window_histogram_mut,
};
use crate::tracking::marker_finder::{is_skin, skin_ring};
use crate::tracking::mean_shift::{MeanShiftConfig, MeanShiftResult, mean_shift};
use glam::Vec2;

/// The reference histogram h₀ of the first frame's window, with what
/// comparing a window of that fixed size with it takes: the bin map, the
/// window's kernel, and scratch space (sized once: comparing allocates
/// nothing).
#[derive(Debug, Clone)]
pub(super) struct ColorModel {
    window: (u32, u32),
    bins: BinMap,
    kernel: Kernel,
    /// The particles' windows' samples: the frame's lattice of the step of
    /// a kernel of at most [`PARTICLE_SAMPLES`] samples, binned once a
    /// frame ([`prepare_particles`](Self::prepare_particles)).
    lattice: LatticeBins,
    reference: Reference,
    /// One window's histogram (mean shift, the model update).
    hist: Vec<f32>,
    /// The four partial histograms of [`Reference::rho_of_window`].
    scratch: Vec<f32>,
}

impl ColorModel {
    /// The model of the marker inside `window` of `first` (thesis ch. 4.1):
    /// the window's kernel-weighted histogram.
    ///
    /// # Errors
    ///
    /// [`BinMap::new`]'s for a bad `color`, and [`Error::EmptyReference`]
    /// when the window shows no colour to track.
    pub(super) fn new(first: &Frame, window: Rect, color: ColorConfig) -> Result<Self, Error> {
        let bins = BinMap::new(color)?;
        let kernel = Kernel::new(window.width, window.height);
        let mut hist = vec![0.0; bins.bin_count()];
        window_histogram_mut(first, window.x, window.y, &kernel, &bins, &mut hist);
        let reference = Reference::new(hist.clone())?;
        Ok(ColorModel {
            window: (window.width, window.height),
            bins,
            lattice: LatticeBins::new(
                first.width(),
                first.height(),
                (window.width, window.height),
                Kernel::with_max_samples(window.width, window.height, PARTICLE_SAMPLES).step(),
            ),
            kernel,
            reference,
            scratch: vec![0.0; RHO_SCRATCH],
            hist,
        })
    }

    /// The fixed window size (width, height).
    pub(super) fn window(&self) -> (u32, u32) {
        self.window
    }

    /// The window's mean side, px: the scale of the blur allowances.
    pub(super) fn window_side(&self) -> f32 {
        0.5 * (self.window.0 + self.window.1) as f32
    }

    /// The window's longer side, px: how far from the prediction a
    /// re-acquisition counts as a jump.
    pub(super) fn window_reach(&self) -> f32 {
        self.window.0.max(self.window.1) as f32
    }

    /// The window centred at `centre`.
    #[inline]
    pub(super) fn window_at(&self, centre: Vec2) -> Rect {
        Rect::centered(centre.x, centre.y, self.window.0, self.window.1)
    }

    /// h₀.
    pub(super) fn reference(&self) -> &Reference {
        &self.reference
    }

    /// The pixel → bin table.
    pub(super) fn bins(&self) -> &BinMap {
        &self.bins
    }

    /// ρ between h₀ and the window centred at `centre` of `frame`; 0 when
    /// less than half of the window is inside the frame.
    #[inline]
    pub(super) fn rho_at(&mut self, frame: &Frame, centre: Vec2) -> f32 {
        let r = self.window_at(centre);
        rho_inside(
            &self.reference,
            frame,
            r,
            &self.kernel,
            &self.bins,
            &mut self.scratch,
        )
    }

    /// Bins the particles' lattice over `area` of `frame` for this frame's
    /// [`particle_rho_at`](Self::particle_rho_at), unless it holds more
    /// than `limit` lattice pixels.
    pub(super) fn prepare_particles(&mut self, frame: &Frame, area: Rect, limit: usize) {
        self.lattice.fill(frame, area, &self.bins, limit);
    }

    /// [`rho_at`](Self::rho_at) on the particles' coarser lattice of
    /// samples ([`LatticeBins::rho`]): the likelihood of a particle. Its
    /// bins come from the last [`prepare_particles`](Self::prepare_particles)
    /// (on this frame) where that covered the window, else from the frame.
    #[inline]
    pub(super) fn particle_rho_at(&mut self, frame: &Frame, centre: Vec2) -> f32 {
        let r = self.window_at(centre);
        let (rho, inside) = self.lattice.rho(
            &self.reference,
            frame,
            r.x,
            r.y,
            &self.bins,
            &mut self.scratch,
        );
        // A window mostly off the frame tells too little to be trusted.
        if inside < 0.5 { 0.0 } else { rho }
    }

    /// Mean shift from `start` towards the best match nearby.
    pub(super) fn mean_shift(
        &mut self,
        frame: &Frame,
        start: Vec2,
        config: &MeanShiftConfig,
    ) -> MeanShiftResult {
        mean_shift(
            frame,
            start,
            &self.kernel,
            &self.bins,
            &self.reference,
            &mut self.hist,
            config,
        )
    }

    /// Whether skin touches the window centred at `centre` ([`touches_skin`](crate::tracking::marker_finder::touches_skin):
    /// a tenth of a ring 3 px outside the window), where the ring's sides
    /// that leave the frame look along the frame's edge instead, and count
    /// there the marker's own colours as well as skin (`marker_ratio` above
    /// ½, [`marker_ratio`]). A tape coming into view comes tip first, its
    /// finger still beyond the border, where the ring cannot see it; what
    /// shows at the edge is the tape itself, cut by the border, or the
    /// finger crossing it. A red object lying on the desk near the border,
    /// not cut by it, still needs skin around it.
    /// (Skipping the skin test wherever the ring leaves the frame instead
    /// lets a red object lying at the border take the tracker.)
    pub(super) fn skin_or_border(&self, frame: &Frame, centre: Vec2, marker_ratio: &[f32]) -> bool {
        let (right, bottom) = (frame.width() as i32 - 1, frame.height() as i32 - 1);
        let (mut hits, mut all) = (0u32, 0u32);
        skin_ring(&self.window_at(centre), |x, y| {
            let (ex, ey) = (x.clamp(0, right), y.clamp(0, bottom));
            if !frame.readable(ex, ey) {
                return;
            }
            let p = frame.pixel(ex as u32, ey as u32);
            all += 1;
            let at_edge = (ex, ey) != (x, y);
            let hit = is_skin(p[0], p[1], p[2])
                || (at_edge && marker_ratio[self.bins.bin(p[0], p[1], p[2])] > 0.5);
            hits += hit as u32;
        });
        all > 0 && hits * 10 >= all
    }

    /// Moves h₀'s marker colours (the bins whose `marker_ratio` is above ½)
    /// towards the window centred at `centre` by `rate`, keeping their
    /// total mass ([`Reference::blend_where`]); nothing changes when less
    /// than half of the window is inside the frame.
    pub(super) fn blend_towards(
        &mut self,
        frame: &Frame,
        centre: Vec2,
        rate: f32,
        marker_ratio: &[f32],
    ) {
        let r = self.window_at(centre);
        let inside =
            window_histogram_mut(frame, r.x, r.y, &self.kernel, &self.bins, &mut self.hist);
        if inside >= 0.5 {
            self.reference
                .blend_where(&self.hist, rate, |u| marker_ratio[u] > 0.5);
        }
    }
}

/// ρ between `reference` and the window `r` of `frame` under `kernel`; 0
/// when less than half of the window is inside the frame.
#[inline]
fn rho_inside(
    reference: &Reference,
    frame: &Frame,
    r: Rect,
    kernel: &Kernel,
    bins: &BinMap,
    scratch: &mut [f32],
) -> f32 {
    let (rho, inside) = reference.rho_of_window(frame, r.x, r.y, kernel, bins, scratch);
    // A window mostly off the frame tells too little to be trusted.
    if inside < 0.5 { 0.0 } else { rho }
}

/// `h₀ / (h₀ + h_background)` per bin: how much more each colour belongs to
/// the marker than to its background in `frame`, the background being the
/// pixels of `area` (every `step`-th one a row and a column, from its
/// top-left corner; clipped to the frame's readable bounds) outside `window`, normalised to a
/// histogram. 0 for the colours the reference lacks. The whole-frame search
/// (the frame, every second pixel) and the refinement (the ring one window
/// wide around the window, every pixel) both weigh colours by it.
pub(super) fn marker_ratio(
    frame: &Frame,
    window: Rect,
    area: Rect,
    step: u32,
    reference: &Reference,
    bins: &BinMap,
) -> Vec<f32> {
    let area = area.intersection(&frame.bounds());
    let (x0, y0) = (area.x as u32, area.y as u32);
    let (x1, y1) = (x0 + area.width, y0 + area.height);
    let mut background = vec![0.0f32; bins.bin_count()];
    let mut count = 0.0f32;
    for y in (y0..y1).step_by(step.max(1) as usize) {
        for x in (x0..x1).step_by(step.max(1) as usize) {
            let inside = x as i32 >= window.x
                && (x as i32) < window.x + window.width as i32
                && y as i32 >= window.y
                && (y as i32) < window.y + window.height as i32;
            if !inside {
                let p = frame.pixel(x, y);
                background[bins.bin(p[0], p[1], p[2])] += 1.0;
                count += 1.0;
            }
        }
    }
    let mut ratio = vec![0.0f32; bins.bin_count()];
    for ((r, &h0), &hb) in ratio.iter_mut().zip(reference.histogram()).zip(&background) {
        let hb = if count > 0.0 { hb / count } else { 0.0 };
        *r = if h0 > 0.0 { h0 / (h0 + hb) } else { 0.0 };
    }
    ratio
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::tracker::tests::desk;

    fn model_of(px: &[u8], size: (u32, u32), window: Rect) -> ColorModel {
        let frame = Frame::new(px, size.0, size.1).unwrap();
        ColorModel::new(&frame, window, ColorConfig::default()).unwrap()
    }

    #[test]
    fn rho_is_one_on_the_reference_window_and_zero_off_the_frame() {
        let size = (64, 48);
        let px = desk(size, (20, 16), 12, false);
        let frame = Frame::new(&px, size.0, size.1).unwrap();
        let window = Rect::new(19, 15, 14, 14);
        let mut m = model_of(&px, size, window);
        assert_eq!(m.window(), (14, 14));
        assert_eq!((m.window_side(), m.window_reach()), (14.0, 14.0));
        let (cx, cy) = window.center();
        let centre = Vec2::new(cx, cy);
        assert_eq!(m.window_at(centre), window);
        assert!((m.rho_at(&frame, centre) - 1.0).abs() < 1e-5);
        // The particles' coarser grid sees the same window nearly as well.
        assert!((m.particle_rho_at(&frame, centre) - 1.0).abs() < 0.02);
        assert_eq!(m.particle_rho_at(&frame, Vec2::ZERO), 0.0);
        assert!(m.rho_at(&frame, Vec2::new(50.0, 8.0)) < 0.5);
        // Centred on the corner: three quarters of the window are outside.
        assert_eq!(m.rho_at(&frame, Vec2::ZERO), 0.0);
        // Mean shift from a few px off comes back onto the square.
        let r = m.mean_shift(
            &frame,
            centre + Vec2::new(4.0, -3.0),
            &MeanShiftConfig::default(),
        );
        assert!((r.position() - centre).length() < 2.0, "{r:?}");
    }

    /// A model of [`desk`]'s square at (20, 16) in a 64×48 frame, and the
    /// square's `marker_ratio` there.
    fn square_model() -> (ColorModel, Vec<f32>) {
        let size = (64, 48);
        let px = desk(size, (20, 16), 12, false);
        let frame = Frame::new(&px, size.0, size.1).unwrap();
        let window = Rect::new(19, 15, 14, 14);
        let m = model_of(&px, size, window);
        let ratio = marker_ratio(&frame, window, frame.bounds(), 1, m.reference(), m.bins());
        (m, ratio)
    }

    /// Whether [`ColorModel::skin_or_border`] takes [`desk`]'s 12 px square
    /// at `at` (with skin around it or not), seen through `bounds` of the
    /// 64×48 frame, the window centred on the square.
    fn taken(at: (u32, u32), skin: bool, bounds: Option<Rect>) -> bool {
        let (m, ratio) = square_model();
        let px = desk((64, 48), at, 12, skin);
        let frame = Frame::new(&px, 64, 48).unwrap();
        let frame = bounds.map_or(frame, |b| frame.with_bounds(b));
        let centre = Vec2::new(at.0 as f32 + 6.0, at.1 as f32 + 6.0);
        m.skin_or_border(&frame, centre, &ratio)
    }

    #[test]
    fn skin_is_looked_for_around_the_window() {
        assert!(taken((20, 16), true, None));
        assert!(!taken((20, 16), false, None));
    }

    #[test]
    fn at_the_frame_border_a_tape_cut_by_it_stands_for_its_finger() {
        // 1 px from each border: the ring leaves the frame, and looks along
        // its edge instead, where there is only desk.
        for at in [(1, 20), (20, 1), (51, 20), (20, 35)] {
            assert!(!taken(at, false, None), "{at:?}");
        }
        // On the border: the tape is cut by it, its finger beyond.
        for at in [(0, 20), (20, 0), (52, 20), (20, 36)] {
            assert!(taken(at, false, None), "{at:?}");
        }
        // Skin still counts there.
        assert!(taken((1, 20), true, None));
        // A region's border is not the frame's: a square on its edge needs
        // skin.
        assert!(!taken((20, 16), false, Some(Rect::new(20, 10, 30, 30))));
        assert!(taken((0, 20), false, Some(Rect::new(0, 0, 40, 48))));
    }

    #[test]
    fn blending_moves_only_the_selected_bins() {
        let size = (64, 48);
        let px = desk(size, (20, 16), 12, false);
        let window = Rect::new(19, 15, 14, 14);
        let mut m = model_of(&px, size, window);
        let before = m.reference().histogram().to_vec();
        // The same square in orange: its bin is not selected, so nothing moves.
        let mut orange = px.clone();
        for p in orange
            .chunks_exact_mut(4)
            .filter(|p| p[..3] == [200, 25, 35])
        {
            p[..3].copy_from_slice(&[220, 120, 20]);
        }
        let frame = Frame::new(&orange, size.0, size.1).unwrap();
        let (cx, cy) = window.center();
        let none = vec![0.0; before.len()];
        m.blend_towards(&frame, Vec2::new(cx, cy), 0.5, &none);
        assert_eq!(m.reference().histogram(), &before[..]);
        // Every bin selected: half-way to the orange window.
        let all = vec![1.0; before.len()];
        m.blend_towards(&frame, Vec2::new(cx, cy), 0.5, &all);
        assert_ne!(m.reference().histogram(), &before[..]);
        // Off the frame: nothing moves.
        let after = m.reference().histogram().to_vec();
        m.blend_towards(&frame, Vec2::new(-20.0, -20.0), 0.5, &all);
        assert_eq!(m.reference().histogram(), &after[..]);
    }
}
