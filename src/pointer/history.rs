//! `History`: the last `N` tips of the thesis's smoothing rule and their
//! displacements, whose sums give the averaged displacement (relative
//! mapping), the mean tip (absolute mapping), the mean observed tip (dwell)
//! and the tip's speed (acceleration).

use super::length;
use glam::DVec2;

/// One remembered update: the tip (inside the valid region) and the
/// displacement and elapsed time since the previous remembered update.
#[derive(Debug, Clone, Copy, Default)]
struct Sample {
    /// The tip, camera px (after the one-euro filter, if any).
    tip: DVec2,
    /// The tip as observed, before the one-euro filter, camera px.
    observed: DVec2,
    /// `tip` minus the previous sample's tip (zero for the first sample
    /// after a restart).
    displacement: DVec2,
    /// Milliseconds since the previous sample (0 for the first).
    dt: f64,
}

/// The last up to `N` samples, in a buffer allocated once.
#[derive(Debug, Clone)]
pub(super) struct History {
    buf: Vec<Sample>,
    /// Next slot to write.
    head: usize,
    len: usize,
}

/// The sums over the history's samples (the averaging window).
#[derive(Debug, Clone, Copy)]
pub(super) struct Window {
    tip: DVec2,
    observed: DVec2,
    displacement: DVec2,
    dt: f64,
    len: usize,
}

impl History {
    /// An empty history of `capacity` samples (at least 1).
    pub(super) fn new(capacity: usize) -> Self {
        History {
            buf: vec![Sample::default(); capacity.max(1)],
            head: 0,
            len: 0,
        }
    }

    /// Empties the history, reallocating it only if `capacity` changed.
    pub(super) fn clear_with_capacity(&mut self, capacity: usize) {
        if self.buf.len() != capacity {
            *self = History::new(capacity);
        }
        self.clear();
    }

    /// Forgets every sample: the next tip starts a new stretch.
    pub(super) fn clear(&mut self) {
        self.head = 0;
        self.len = 0;
    }

    fn last(&self) -> Option<Sample> {
        if self.len == 0 {
            return None;
        }
        let cap = self.buf.len();
        self.buf.get((self.head + cap - 1) % cap).copied()
    }

    /// Remembers `tip` (observed as `observed`, before the one-euro
    /// filter), seen `dt` ms after the previous update, with its
    /// displacement from the previous remembered tip (zero after a restart),
    /// dropping the oldest sample when full.
    pub(super) fn push_tip(&mut self, tip: DVec2, observed: DVec2, dt: f64) {
        let sample = match self.last() {
            Some(prev) => Sample {
                tip,
                observed,
                displacement: tip - prev.tip,
                dt,
            },
            None => Sample {
                tip,
                observed,
                ..Sample::default()
            },
        };
        let cap = self.buf.len();
        if let Some(slot) = self.buf.get_mut(self.head) {
            *slot = sample;
        }
        self.head = (self.head + 1) % cap;
        self.len = (self.len + 1).min(cap);
    }

    /// The sums of tips, displacements and elapsed times over the stored
    /// samples, newest first.
    pub(super) fn window(&self) -> Window {
        let cap = self.buf.len();
        let mut w = Window {
            tip: DVec2::ZERO,
            observed: DVec2::ZERO,
            displacement: DVec2::ZERO,
            dt: 0.0,
            len: self.len,
        };
        for i in 0..self.len {
            if let Some(e) = self.buf.get((self.head + cap - 1 - i) % cap) {
                w.tip += e.tip;
                w.observed += e.observed;
                w.displacement += e.displacement;
                w.dt += e.dt;
            }
        }
        w
    }
}

impl Window {
    /// The thesis's averaged displacement: the summed displacements over
    /// `n` (always `N`, so that right after a restart it ramps up).
    pub(super) fn averaged_displacement(&self, n: usize) -> DVec2 {
        self.displacement / n as f64
    }

    /// The mean of the stored tips (the origin when there are none).
    pub(super) fn mean_tip(&self) -> DVec2 {
        self.tip / self.len.max(1) as f64
    }

    /// The mean of the stored tips as observed, before the one-euro filter
    /// (the origin when there are none).
    pub(super) fn mean_observed_tip(&self) -> DVec2 {
        self.observed / self.len.max(1) as f64
    }

    /// The tip's speed over the window, camera px per second: the length of
    /// the summed displacements over the summed elapsed times; `None` when
    /// no time has passed.
    pub(super) fn speed(&self) -> Option<f64> {
        (self.dt > 0.0).then(|| length(self.displacement) / (self.dt / 1000.0))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn window_holds_the_last_n_samples() {
        let mut h = History::new(3);
        let w = h.window();
        assert_eq!((w.len, w.mean_tip(), w.speed()), (0, DVec2::ZERO, None));
        h.push_tip(DVec2::new(10.0, 20.0), DVec2::new(11.0, 20.0), 40.0);
        // The first tip of a stretch has no displacement and no time.
        let w = h.window();
        assert_eq!(w.averaged_displacement(3), DVec2::ZERO);
        assert_eq!((w.mean_tip(), w.speed()), (DVec2::new(10.0, 20.0), None));
        for (i, x) in [13.0, 16.0, 22.0].into_iter().enumerate() {
            let tip = DVec2::new(x, 20.0 + i as f64);
            h.push_tip(tip, tip + DVec2::new(1.0, -3.0), 50.0);
        }
        // Full: the first tip is gone; displacements (3, 0), (3, 1) and
        // (6, 1) over 150 ms remain.
        let w = h.window();
        assert_eq!(w.len, 3);
        assert_eq!(w.averaged_displacement(3), DVec2::new(4.0, 2.0 / 3.0));
        assert_eq!(w.mean_tip(), DVec2::new(17.0, 21.0));
        assert_eq!(w.mean_observed_tip(), DVec2::new(18.0, 18.0));
        assert_eq!(w.speed(), Some(length(DVec2::new(12.0, 2.0)) / 0.15));
        // After a restart the next tip is a new first tip.
        h.clear();
        h.push_tip(DVec2::new(100.0, 0.0), DVec2::new(100.0, 0.0), 40.0);
        assert_eq!(h.window().averaged_displacement(1), DVec2::ZERO);
        h.clear_with_capacity(5);
        assert_eq!((h.buf.len(), h.window().len), (5, 0));
    }
}
