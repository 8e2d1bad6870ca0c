//! [`measure`]: one sequence through a pointer, tallied.

use super::{HOLD_FRAMES, MAX_LAG, REST_SPEED, SETTLE_FRAMES, Tally, TipSequence};
use finger_mouse::error::Error;
use finger_mouse::pointer::{DwellConfig, Mapping, Pointer, PointerConfig, PointerStatus, Region};

/// The pointer's mapping of a camera point onto the page, without the
/// relative mapping's free offset.
fn mapped(p: &Pointer, (x, y): (f32, f32)) -> (f64, f64) {
    let c = p.config();
    let r: Region = p.valid_region();
    let (x, y) = (x as f64, y as f64);
    match c.mapping {
        Mapping::Relative => {
            let k = p.pixel_gain() as f64;
            (if c.mirror { -k * x } else { k * x }, k * y)
        }
        Mapping::Absolute => {
            let u = (x - r.x as f64) / r.width as f64;
            let v = (y - r.y as f64) / r.height as f64;
            let u = if c.mirror { 1.0 - u } else { u };
            (
                u * (c.page_width as f64 - 1.0),
                v * (c.page_height as f64 - 1.0),
            )
        }
    }
}

/// Runs one sequence through a pointer with `config`, its camera size
/// replaced by the sequence's (so that one configuration serves every
/// resolution) and dwell switched on with [`DwellConfig::default`] unless
/// set, and tallies the metrics.
///
/// # Errors
///
/// A configuration the pointer rejects ([`Pointer::new`]).
pub fn measure(seq: &TipSequence, config: &PointerConfig) -> Result<Tally, Error> {
    let config = PointerConfig {
        camera_width: seq.width,
        camera_height: seq.height,
        dwell: config.dwell.or(Some(DwellConfig::default())),
        ..*config
    };
    let trace = PointerTrace::of(seq, config)?;
    let truth: Vec<Option<(f64, f64)>> = seq
        .truth
        .iter()
        .map(|o| o.map(|q| mapped(&trace.pointer, q)))
        .collect();
    let rest = Rest::of(&seq.truth);
    let mut t = Tally {
        sequences: 1,
        edge_frames: trace.edge_frames,
        ..Tally::default()
    };
    t.add_jitter(&trace.cursor, &rest);
    t.add_lag(&trace.cursor, &truth, &rest);
    t.moving_seconds = t.moving_frames as f64 / seq.fps as f64;
    t.add_path(&trace.cursor, &truth, config.mapping);
    let dwell = config.dwell.unwrap_or_default();
    t.add_clicks(&trace.clicks, &truth, &rest, dwell, seq.fps as f64);
    Ok(t)
}

/// A sequence's way through a pointer: the cursor and the dwell clicks.
struct PointerTrace {
    /// The pointer after the last frame.
    pointer: Pointer,
    /// The cursor per frame, page px.
    cursor: Vec<(f64, f64)>,
    /// The frames with a dwell click.
    clicks: Vec<usize>,
    /// Frames with the cursor tracking and pinned at a page edge.
    edge_frames: usize,
}

impl PointerTrace {
    /// Runs `seq` through a pointer with `config`, at `t = frame · 1000 /
    /// fps` ms. A relative pointer starts with its cursor on the mapped true
    /// start (or first tip).
    fn of(seq: &TipSequence, config: PointerConfig) -> Result<Self, Error> {
        let mut p = Pointer::new(config)?;
        let frame_ms = 1000.0 / seq.fps as f64;
        let start = seq.truth.first().copied().flatten().or(seq.tips[0]);
        if config.mapping == Mapping::Relative
            && let Some(s) = start
        {
            let m = mapped(&p, s);
            p.recenter_to(m.0 as f32, m.1 as f32)?;
        }
        let (pw, ph) = (
            config.page_width as f64 - 1.0,
            config.page_height as f64 - 1.0,
        );
        let mut cursor = Vec::with_capacity(seq.len());
        let (mut clicks, mut edge_frames) = (Vec::new(), 0);
        for i in 0..seq.len() {
            let s = p.update(seq.tips[i], i as f64 * frame_ms);
            let (x, y) = (s.x as f64, s.y as f64);
            if s.status == PointerStatus::Tracking && (x <= 0.0 || y <= 0.0 || x >= pw || y >= ph) {
                edge_frames += 1;
            }
            cursor.push((x, y));
            if s.click {
                clicks.push(i);
            }
        }
        Ok(PointerTrace {
            pointer: p,
            cursor,
            clicks,
            edge_frames,
        })
    }
}

/// Where the truth rests: frame `i` is at rest when the truth moved less than
/// [`REST_SPEED`] since frame `i − 1` (frame 0 is, if in view).
struct Rest {
    /// Whether each frame is at rest.
    at_rest: Vec<bool>,
    /// Consecutive frames at rest ending at each frame (0: moving).
    run: Vec<usize>,
}

impl Rest {
    /// The rest of a truth sequence.
    fn of(truth: &[Option<(f32, f32)>]) -> Self {
        let n = truth.len();
        let mut at_rest = vec![false; n];
        let mut run = vec![0usize; n];
        for i in 0..n {
            at_rest[i] = match (i.checked_sub(1).map(|j| truth[j]), truth[i]) {
                (None, Some(_)) => true,
                (Some(Some(a)), Some(b)) => (a.0 - b.0).hypot(a.1 - b.1) < REST_SPEED,
                _ => false,
            };
            run[i] = if at_rest[i] {
                1 + i.checked_sub(1).map_or(0, |j| run[j])
            } else {
                0
            };
        }
        Rest { at_rest, run }
    }

    /// The holds: stretches at rest of at least [`HOLD_FRAMES`], as their
    /// first and last frame.
    fn holds(&self) -> Vec<(usize, usize)> {
        let n = self.at_rest.len();
        let mut holds = Vec::new();
        let mut i = 0;
        while i < n {
            if self.at_rest[i] {
                let a = i;
                while i < n && self.at_rest[i] {
                    i += 1;
                }
                if i - a >= HOLD_FRAMES {
                    holds.push((a, i - 1));
                }
            } else {
                i += 1;
            }
        }
        holds
    }
}

/// The motion of `v` into frame `i`.
fn step(v: &[(f64, f64)], i: usize) -> (f64, f64) {
    (v[i].0 - v[i - 1].0, v[i].1 - v[i - 1].1)
}

impl Tally {
    /// Jitter at rest: the cursor's motion in the frames at rest for more
    /// than [`SETTLE_FRAMES`].
    fn add_jitter(&mut self, cursor: &[(f64, f64)], rest: &Rest) {
        for i in 1..cursor.len() {
            if rest.run[i] > SETTLE_FRAMES {
                let (dx, dy) = step(cursor, i);
                let m = dx.hypot(dy);
                self.rest_frames += 1;
                self.rest_sum_sq += m * m;
                self.rest_max = self.rest_max.max(m);
            }
        }
    }

    /// Lag: the cross-correlation sums of the cursor's velocity at `i + k`
    /// with the mapped truth's at `i`, over the frames `i` in which the truth
    /// moves, for `k = −1..=MAX_LAG + 1`.
    fn add_lag(&mut self, cursor: &[(f64, f64)], truth: &[Option<(f64, f64)>], rest: &Rest) {
        let n = cursor.len();
        for i in 1..n {
            if !rest.at_rest[i]
                && let (Some(a), Some(b)) = (truth[i - 1], truth[i])
            {
                self.moving_frames += 1;
                let vt = (b.0 - a.0, b.1 - a.1);
                for (slot, k) in (-1..=MAX_LAG as isize + 1).enumerate() {
                    let j = i as isize + k;
                    if j < 1 || j >= n as isize {
                        continue;
                    }
                    let vc = step(cursor, j as usize);
                    self.xcorr[slot] += vc.0 * vt.0 + vc.1 * vt.1;
                    self.cursor_energy[slot] += vc.0 * vc.0 + vc.1 * vc.1;
                    self.truth_energy[slot] += vt.0 * vt.0 + vt.1 * vt.1;
                }
            }
        }
    }

    /// Path error: the cursor against the mapped truth in every frame after
    /// the first with the truth in view, less the mean difference in
    /// relative mapping.
    fn add_path(&mut self, cursor: &[(f64, f64)], truth: &[Option<(f64, f64)>], mapping: Mapping) {
        let pairs: Vec<(f64, f64)> = (1..cursor.len())
            .filter_map(|i| truth[i].map(|q| (cursor[i].0 - q.0, cursor[i].1 - q.1)))
            .collect();
        let mean = if mapping == Mapping::Relative && !pairs.is_empty() {
            let k = pairs.len() as f64;
            (
                pairs.iter().map(|d| d.0).sum::<f64>() / k,
                pairs.iter().map(|d| d.1).sum::<f64>() / k,
            )
        } else {
            (0.0, 0.0)
        };
        for d in &pairs {
            let (ex, ey) = (d.0 - mean.0, d.1 - mean.1);
            self.path_sum_sq += ex * ex + ey * ey;
        }
        self.path_frames = pairs.len();
    }

    /// Dwell clicks, true or false, and the holds clicked exactly once. A
    /// click is true when the mapped truth stayed within the dwell radius of
    /// where it is at the click for the `W = ceil(time_ms · fps / 1000)`
    /// frames before it.
    fn add_clicks(
        &mut self,
        clicks: &[usize],
        truth: &[Option<(f64, f64)>],
        rest: &Rest,
        dwell: DwellConfig,
        fps: f64,
    ) {
        let w = (dwell.time_ms * fps / 1000.0 - 1e-9).ceil().max(1.0) as usize;
        let holds = rest.holds();
        let mut clicks_per_hold = vec![0usize; holds.len()];
        let radius = dwell.radius as f64;
        for &c in clicks {
            let settled = match truth[c] {
                Some(q) if c >= w => (c - w..c)
                    .all(|j| truth[j].is_some_and(|r| (r.0 - q.0).hypot(r.1 - q.1) <= radius)),
                _ => false,
            };
            if rest.run[c] <= w {
                self.clicks_before_rest += 1;
            }
            if settled {
                self.true_clicks += 1;
                if let Some(h) = holds.iter().position(|h| h.0 <= c && c <= h.1) {
                    clicks_per_hold[h] += 1;
                }
            } else {
                self.false_clicks += 1;
            }
        }
        self.holds = holds.len();
        self.holds_clicked_once = clicks_per_hold.iter().filter(|&&k| k == 1).count();
    }
}

/// Pools [`measure`] over sequences.
///
/// # Errors
///
/// As [`measure`].
pub fn measure_all<'a>(
    seqs: impl IntoIterator<Item = &'a TipSequence>,
    config: &PointerConfig,
) -> Result<Tally, Error> {
    let mut t = Tally::default();
    for s in seqs {
        t.merge(&measure(s, config)?);
    }
    Ok(t)
}
