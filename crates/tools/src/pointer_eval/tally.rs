//! [`Tally`]: the sums of the pointer metrics, and the metrics taken from
//! them.

use super::MAX_LAG;

/// Number of lags kept by [`Tally`]: `−1..=MAX_LAG + 1`.
const LAGS: usize = MAX_LAG + 3;

/// Sums from which the metrics are taken; pooled by [`Tally::merge`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// Sequences measured.
    pub sequences: usize,
    /// Settled rest frames.
    pub rest_frames: usize,
    /// Σ cursor motion² over them, page px².
    pub rest_sum_sq: f64,
    /// Largest cursor motion over them, page px.
    pub rest_max: f64,
    /// Σ `v_c(i + k) · v_t(i)` for `k = −1..=MAX_LAG + 1` (index `k + 1`).
    pub xcorr: [f64; LAGS],
    /// Σ `|v_c(i + k)|²`, same indexing.
    pub cursor_energy: [f64; LAGS],
    /// Σ `|v_t(i)|²` over the same pairs.
    pub truth_energy: [f64; LAGS],
    /// Frames in the path error.
    pub path_frames: usize,
    /// Σ squared path error, page px².
    pub path_sum_sq: f64,
    /// Frames in which the truth moves.
    pub moving_frames: usize,
    /// Seconds those frames last.
    pub moving_seconds: f64,
    /// False clicks: the mapped truth left the dwell radius (about its
    /// position at the click) during the dwell time before the click.
    pub false_clicks: usize,
    /// Clicks without the truth strictly at rest (< [`REST_SPEED`](super::REST_SPEED)) for the
    /// whole dwell time before them (a stricter, diagnostic count that
    /// includes the correct clicks which the dwell radius lets start while
    /// the finger is still settling).
    pub clicks_before_rest: usize,
    /// The other clicks.
    pub true_clicks: usize,
    /// Holds (rest of at least [`HOLD_FRAMES`](super::HOLD_FRAMES)).
    pub holds: usize,
    /// Holds with exactly one click.
    pub holds_clicked_once: usize,
    /// Frames with the cursor pinned at a page edge.
    pub edge_frames: usize,
}

impl Tally {
    /// Adds another tally's sums to this one.
    pub fn merge(&mut self, o: &Tally) {
        self.sequences += o.sequences;
        self.rest_frames += o.rest_frames;
        self.rest_sum_sq += o.rest_sum_sq;
        self.rest_max = self.rest_max.max(o.rest_max);
        for k in 0..LAGS {
            self.xcorr[k] += o.xcorr[k];
            self.cursor_energy[k] += o.cursor_energy[k];
            self.truth_energy[k] += o.truth_energy[k];
        }
        self.path_frames += o.path_frames;
        self.path_sum_sq += o.path_sum_sq;
        self.moving_frames += o.moving_frames;
        self.moving_seconds += o.moving_seconds;
        self.false_clicks += o.false_clicks;
        self.clicks_before_rest += o.clicks_before_rest;
        self.true_clicks += o.true_clicks;
        self.holds += o.holds;
        self.holds_clicked_once += o.holds_clicked_once;
        self.edge_frames += o.edge_frames;
    }

    /// RMS cursor motion at rest, page px per frame (NaN: no rest frame).
    pub fn jitter_rms(&self) -> f64 {
        rms(self.rest_sum_sq, self.rest_frames)
    }

    /// Largest cursor motion at rest, page px per frame.
    pub fn jitter_max(&self) -> f64 {
        self.rest_max
    }

    /// The normalised cross-correlation at lag `k` (−1..=MAX_LAG + 1).
    pub fn correlation(&self, k: isize) -> f64 {
        let Some(i) = usize::try_from(k + 1).ok().filter(|&i| i < LAGS) else {
            return f64::NAN;
        };
        let d = (self.cursor_energy[i] * self.truth_energy[i]).sqrt();
        if d > 0.0 { self.xcorr[i] / d } else { 0.0 }
    }

    /// Lag in motion, frames: the peak of [`Self::correlation`] over
    /// `0..=MAX_LAG`, refined by a parabola through it and its neighbours
    /// (by at most half a frame either way). NaN if the cursor never moved.
    pub fn lag_frames(&self) -> f64 {
        let r: Vec<f64> = (-1..=MAX_LAG as isize + 1)
            .map(|k| self.correlation(k))
            .collect();
        let (mut best, mut k0) = (f64::NEG_INFINITY, 0usize);
        for k in 0..=MAX_LAG {
            if r[k + 1] > best {
                best = r[k + 1];
                k0 = k;
            }
        }
        if best <= 0.0 {
            return f64::NAN;
        }
        let (a, b, c) = (r[k0], r[k0 + 1], r[k0 + 2]);
        let den = a - 2.0 * b + c;
        let off = if den < 0.0 {
            (0.5 * (a - c) / den).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        k0 as f64 + off
    }

    /// RMS path error, page px (NaN: no frame with the truth in view).
    pub fn path_rms(&self) -> f64 {
        rms(self.path_sum_sq, self.path_frames)
    }

    /// Minutes in which the truth moves.
    pub fn motion_minutes(&self) -> f64 {
        self.moving_seconds / 60.0
    }

    /// False dwell clicks per minute of motion (NaN: no motion).
    pub fn false_clicks_per_minute(&self) -> f64 {
        if self.moving_seconds > 0.0 {
            self.false_clicks as f64 / self.motion_minutes()
        } else {
            f64::NAN
        }
    }
}

/// The root mean square of `frames` values whose squares sum to `sum_sq`
/// (NaN for none).
fn rms(sum_sq: f64, frames: usize) -> f64 {
    if frames == 0 {
        f64::NAN
    } else {
        (sum_sq / frames as f64).sqrt()
    }
}
