//! The region of the frame that the next [`Tracker::track`] reads
//! ([`Tracker::next_region`]), and how `track` is confined to it.
//!
//! `track` narrows the frame it is given to that region
//! ([`Frame::with_bounds`]) before any stage looks at a pixel, and every
//! reader clips to the frame's readable bounds, treating pixels outside them
//! like pixels outside the frame. So the region is a guarantee, not a
//! promise: what lies outside it is never read, and a caller may copy only
//! the region into its buffer. The region is made large enough that the
//! clipping rarely changes anything: it holds every window the stages look
//! at in the usual case (see [`Tracker::next_region`]).
//!
//! Inside a region that is not the whole frame the particles' centres are
//! kept where their windows stay within it ([`Tracker::keep_in_frame`]), so
//! that no particle is judged on a window cut by the region's border; at a
//! border that is the frame's own, the window may reach outside as before.

use super::Tracker;
use crate::frame::{Frame, Rect};
use crate::tracking::length;
use glam::Vec2;

/// The particles' margin around their predicted positions, in σ of the
/// prior's Gaussian: a particle lands beyond it with odds of about 6·10⁻⁷
/// per axis.
const SIGMAS: f32 = 5.0;

/// The ring of [`crate::tracking::marker_finder::touches_skin`], px
/// outside the window.
const SKIN_RING: f32 = 3.0;

impl Tracker {
    /// The pixels the next [`track`](Self::track) will read, clipped to the
    /// frame: `track` reads nothing outside it (pixels there count as
    /// outside the frame), so a caller may fill only this box of its buffer.
    ///
    /// It is the whole frame on the first `track`, and whenever the next
    /// frame may search the whole frame for the marker: with
    /// re-acquisition on (`redetect`), while the tip is lost and after a
    /// frame whose best particle matched below `search_below`. (So a jump
    /// or a re-entry is searched for on the frame after the one whose
    /// particles failed: that one searches the region only.)
    ///
    /// Otherwise it is the box the next frame's particles can reach, the
    /// prior's prediction for each with a margin of 5 σ (this frame's σ,
    /// `sigma + speed_sigma · |v̂|`), widened by the motion-blur smear walk's
    /// reach along the predicted motion (the predicted move and a quarter
    /// window, when it walks), and by a whole window and 3 px on every
    /// side: the particles' windows, the refinement's window and its moves,
    /// and the loss detector's skin ring. For mean shift, the box is the
    /// last estimate widened by one window for the moves and the same
    /// margin.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::{Frame, Rect, Tracker, TrackerConfig};
    /// let (w, h) = (320u32, 240u32);
    /// let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
    /// for y in 100..112 {
    ///     for x in 150..162 {
    ///         let i = ((y * w + x) * 4) as usize;
    ///         px[i..i + 3].copy_from_slice(&[200, 25, 35]);
    ///     }
    /// }
    /// let frame = Frame::new(&px, w, h).unwrap();
    /// let mut tracker = Tracker::new(&frame, Rect::new(149, 99, 14, 14), TrackerConfig::default()).unwrap();
    /// assert_eq!(tracker.next_region(), Rect::new(0, 0, w, h)); // the first frame
    /// tracker.track(&frame).unwrap();
    /// let region = tracker.next_region();
    /// assert!(region.width < w / 2 && region.height < h / 2);
    /// // Only the region needs to be there: the rest of the buffer is never read.
    /// let mut partial = vec![0x55u8; px.len()];
    /// for y in region.y..region.y + region.height as i32 {
    ///     let row = (y as usize * w as usize + region.x as usize) * 4;
    ///     let len = region.width as usize * 4;
    ///     partial[row..row + len].copy_from_slice(&px[row..row + len]);
    /// }
    /// let mut twin = tracker.clone();
    /// assert_eq!(
    ///     tracker.track(&frame).unwrap(),
    ///     twin.track(&Frame::new(&partial, w, h).unwrap()).unwrap()
    /// );
    /// ```
    pub fn next_region(&self) -> Rect {
        let whole = Rect::new(0, 0, self.width, self.height);
        let redetect = self.config.redetect && self.filter.is_some();
        if self.search_needed || (redetect && self.loss.is_lost()) {
            return whole;
        }
        let (ww, wh) = self.color.window();
        let window = Vec2::new(ww as f32, wh as f32);
        let (lo, hi) = match &self.filter {
            Some(filter) => {
                let trajectory = self.trajectory.as_slice();
                let (lo, hi) = filter.predicted_box(&self.motion, trajectory);
                let spread = Vec2::splat(SIGMAS * self.predicted_sigma());
                let motion = self.motion.predict(trajectory) - self.trajectory.latest();
                let smear = self.smear_reach(motion);
                (lo - spread - smear, hi + spread + smear)
            }
            None => (self.last.position() - window, self.last.position() + window),
        };
        let margin = window + SKIN_RING;
        let (lo, hi) = (lo - margin, hi + margin);
        if !(lo.is_finite() && hi.is_finite()) {
            return whole;
        }
        let limit = |v: f32| v.floor().clamp(-1.0e9, 1.0e9) as i64;
        let (x0, y0) = (limit(lo.x), limit(lo.y));
        let (x1, y1) = (limit(hi.x) + 1, limit(hi.y) + 1);
        let side = |a: i64, b: i64| (b - a).clamp(0, u32::MAX as i64) as u32;
        let region = Rect::new(
            x0.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            y0.clamp(i32::MIN as i64, i32::MAX as i64) as i32,
            side(x0, x1),
            side(y0, y1),
        );
        region.intersection(&whole)
    }

    /// This frame's σ of the prior's Gaussian: `sigma + speed_sigma · |v̂|`
    /// at the last estimated speed.
    pub(super) fn predicted_sigma(&self) -> f32 {
        self.config.sigma() + self.config.speed_sigma * length(self.last.velocity())
    }

    /// How far, per axis, the smear walk ([`super::smear::smear_shift`])
    /// may look from the estimate for a predicted move of `motion`: it
    /// walks only for a move of more than half a window, in quarter-window
    /// steps, at most the predicted move rounded up to a whole step (and
    /// then a window's ρ, which the margin covers).
    fn smear_reach(&self, motion: Vec2) -> Vec2 {
        let side = self.color.window_side();
        let speed = length(motion);
        if self.config.redetect && speed > 0.5 * side {
            (speed + 0.25 * side) * (motion / speed).abs()
        } else {
            Vec2::ZERO
        }
    }

    /// `frame` narrowed to [`next_region`](Self::next_region), which is
    /// remembered as the bounds the particles are kept in this frame.
    pub(super) fn confine<'a>(&mut self, frame: &Frame<'a>) -> Frame<'a> {
        let frame = frame.with_bounds(self.next_region());
        self.bounds = frame.bounds();
        self.search_needed = false;
        frame
    }

    /// The box the particles' centres are kept in: the frame, and inside a
    /// region that is not the whole frame, where their windows stay within
    /// it (at a border of the region that is the frame's own, the centre
    /// may reach the frame's edge, as on a whole frame).
    pub(super) fn centre_limits(&self) -> (Vec2, Vec2) {
        let b = self.bounds;
        let (ww, wh) = self.color.window();
        let half = 0.5 * Vec2::new(ww as f32 - 1.0, wh as f32 - 1.0);
        let (x1, y1) = (b.x as i64 + b.width as i64, b.y as i64 + b.height as i64);
        let lo = Vec2::new(
            if b.x <= 0 { 0.0 } else { b.x as f32 + half.x },
            if b.y <= 0 { 0.0 } else { b.y as f32 + half.y },
        );
        let hi = Vec2::new(
            if x1 >= self.width as i64 {
                (self.width - 1) as f32
            } else {
                (x1 - 1) as f32 - half.x
            },
            if y1 >= self.height as i64 {
                (self.height - 1) as f32
            } else {
                (y1 - 1) as f32 - half.y
            },
        );
        (lo, hi)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::tracker::tests::desk;
    use crate::tracking::tracker::{Method, TrackerConfig};

    const SIZE: (u32, u32) = (200, 150);

    /// A tracker started on a square at (90, 60) of a [`SIZE`] desk.
    fn tracker(config: TrackerConfig) -> (Tracker, Vec<u8>) {
        let px = desk(SIZE, (90, 60), 12, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let t = Tracker::new(&frame, Rect::new(89, 59, 14, 14), config).unwrap();
        (t, px)
    }

    fn contains(outer: &Rect, inner: &Rect) -> bool {
        outer.intersection(inner) == *inner
    }

    #[test]
    fn the_first_frame_and_a_failed_match_read_the_whole_frame() {
        let whole = Rect::new(0, 0, SIZE.0, SIZE.1);
        let (mut t, px) = tracker(TrackerConfig::default());
        assert_eq!(t.next_region(), whole);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        t.track(&frame).unwrap();
        let region = t.next_region();
        assert!(region.width < SIZE.0 && region.height < SIZE.1, "{region}");
        // The square is gone: the particles fail, the next frame searches.
        let empty = desk(SIZE, (0, 0), 0, false);
        t.track(&Frame::new(&empty, SIZE.0, SIZE.1).unwrap())
            .unwrap();
        assert_eq!(t.next_region(), whole);
        // Without re-acquisition nothing searches: the region stays small.
        let (mut t, _) = tracker(TrackerConfig::published(Method::Adaptive, 50));
        t.track(&frame).unwrap();
        t.track(&Frame::new(&empty, SIZE.0, SIZE.1).unwrap())
            .unwrap();
        assert!(t.next_region().width < SIZE.0);
    }

    #[test]
    fn the_region_holds_the_windows_the_stages_read() {
        for method in Method::ALL {
            let (mut t, px) = tracker(TrackerConfig::with_method(method, 50));
            let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
            t.track(&frame).unwrap();
            let region = t.next_region();
            // The window at the estimate, its skin ring, a window's move
            // of the refinement, and every particle's window.
            let e = t.last().position();
            let reach = Rect::centered(e.x, e.y, 3 * 14 + 6, 3 * 14 + 6);
            assert!(contains(&region, &reach), "{method:?}: {region} ⊉ {reach}");
            for p in t.particles() {
                let w = Rect::centered(p.x, p.y, 14 + 2 * 5 * 4, 14 + 2 * 5 * 4);
                assert!(contains(&region, &w), "{method:?}: {region} ⊉ {w}");
            }
        }
    }

    #[test]
    fn inside_a_region_the_particles_windows_stay_in_it() {
        let (mut t, px) = tracker(TrackerConfig::default());
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        t.track(&frame).unwrap();
        // A caller's bounds that cut the particles' reach on the left and
        // top (interior borders) and end at the frame's right edge.
        let bounds = Rect::new(95, 64, SIZE.0 - 95, 40);
        let expected = t.next_region().intersection(&bounds);
        t.track(&frame.with_bounds(bounds)).unwrap();
        assert_eq!(t.bounds, expected);
        for p in t.particles() {
            let w = t.color.window_at(p.position());
            assert!(contains(&bounds, &w), "{w} outside {bounds}");
        }
        let (lo, hi) = t.centre_limits();
        assert_eq!((lo.x, lo.y, hi.y), (95.0 + 6.5, 64.0 + 6.5, 103.0 - 6.5));
        // At the frame's own border the centre may reach the edge.
        let px = desk(SIZE, (2, 3), 12, true);
        let frame = Frame::new(&px, SIZE.0, SIZE.1).unwrap();
        let mut t =
            Tracker::new(&frame, Rect::new(1, 2, 14, 14), TrackerConfig::default()).unwrap();
        t.track(&frame).unwrap();
        t.track(&frame).unwrap();
        assert!(t.bounds.x == 0 && t.bounds.y == 0 && t.bounds.width < SIZE.0);
        let (lo, hi) = t.centre_limits();
        assert_eq!(lo, Vec2::ZERO);
        assert!(hi.x < (t.bounds.width - 1) as f32);
    }
}
