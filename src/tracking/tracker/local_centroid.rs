//! [`LocalCentroid`]: the refinement of the estimate to the centroid of the
//! marker's colour in a window around it, at full resolution.
//!
//! The particles' weighted mean (eq. 3.14) is a noisy estimator: fifty
//! particles on a grid of likelihoods wobble by about a pixel from frame to
//! frame. The centroid of the marker's pixels is not: every pixel of the
//! tape votes. Refining the filter's estimate with it keeps what the filter
//! is good at (locality, a motion prior that follows fast moves and ignores
//! look-alikes elsewhere) and adds the precision of a colour centroid; this
//! is the mean-shift-embedded particle filter of Shan, Tan and Wei (2007) in
//! its simplest form, a centroid of marker likelihood on the final window
//! rather than mean shift per particle.

use super::tape_share::{EDGE_WEIGHT, TapeShare};
use crate::frame::{Frame, Rect};
use crate::tracking::color::{BinMap, Reference, colour_of_word};
use crate::tracking::constants::{
    BLUR_REACH, EXTENT_LEVEL, MOVING_FROM, MOVING_SHARE_SLACK, SHARE_SLACK, SMALL_WINDOW,
    STREAK_LONGER, STRIP, WHOLE_MOVE_FROM, WHOLE_MOVE_TO,
};
use crate::tracking::tracker::color_model::marker_ratio;
use glam::{Vec2, Vec3};

/// Colours are looked up by their top five bits a channel, as [`BinMap`]
/// does: `2^15` entries.
const COLOURS: usize = 1 << 15;

/// Iterations stop once a step moves the centre by less than this, px.
const SETTLED: f32 = 0.01;

/// The weights of a frame's pixels are looked up once per refinement, for
/// the first window and this many pixels round it (plus one per 16 of the
/// window's side): the iterations' later windows, a pixel or two away,
/// sum them from there. A window that reaches beyond looks its box up
/// again.
const CACHE_MARGIN: u32 = 2;

/// `(Σ w, Σ w · i)` over a row of weights, exactly: in runs of
/// [`RUN`] pixels summed in `u32` and `i32` (which they cannot overflow),
/// which the compiler vectorises. The products are of 16-bit numbers
/// (`w` and `i` both fit), which x86's SSE2 multiplies and adds in pairs
/// (`pmaddwd`), eight to an instruction: a 74-pixel row (the window at
/// 1920×1080) in 18.5 ns instead of 37.5 with products of 32-bit numbers.
#[inline]
fn row_sums(row: &[u8]) -> (u64, u64) {
    let (mut sw, mut sx) = (0u64, 0u64);
    for (k, run) in row.chunks(RUN).enumerate() {
        let (mut rw, mut rx) = (0u32, 0i32);
        for (i, &w) in run.iter().enumerate() {
            rw += w as u32;
            rx += (w as i16 as i32) * (i as i16 as i32);
        }
        sw += rw as u64;
        sx += rx as u32 as u64 + (k * RUN) as u64 * rw as u64;
    }
    (sw, sx)
}

/// Pixels per run of [`row_sums`]: `i` fits 16 bits, and 255 · Σ i < 2³¹
/// for i < 4096.
const RUN: usize = 4096;

/// The marker's colour centroid near a point: each pixel of a window around
/// it weighs by how much more its colour belongs to the marker than to the
/// marker's surroundings in the first frame. All tables are sized at
/// construction: refining allocates nothing.
#[derive(Debug, Clone)]
pub(super) struct LocalCentroid {
    /// Per 15-bit colour, the weight 0–255 of a pixel of that colour for a
    /// tip at rest: a mixture of the tape with its surroundings weighs by
    /// the tape's share in it ([`TapeShare`], [`SHARE_SLACK`]); any other
    /// colour by its bin, `max(0, 2r − 1)` with `r = h₀/(h₀ + h_ring)`, h₀
    /// the reference and `h_ring` the histogram of the ring of the first
    /// frame around the window (one window wide). Colours that the
    /// surroundings show as often as the window (skin, desk) weigh 0, the
    /// marker's 255.
    at_rest: Box<[u8; COLOURS]>,
    /// The same for a moving tip ([`MOVING_FROM`]): the mixtures by
    /// [`MOVING_SHARE_SLACK`].
    moving: Box<[u8; COLOURS]>,
    /// Whether the last refinement weighed by `moving`.
    on_the_move: bool,
    /// Half the centroid window's size, px.
    half: Vec2,
    /// How far the window reaches along a move, as a share of `half`:
    /// [`BLUR_REACH`] from [`SMALL_WINDOW`] on, else 0.
    reach: f32,
    /// The weights of the pixels of one box of the frame being refined.
    cache: WeightCache,
    /// The weight along a sweep's move, in bins of `profile_bin` px
    /// ([`LocalCentroid::extent_middle`]), sized at construction.
    profile: Vec<u64>,
    /// The profile's bin, px: an eighth of the window's side, at least 2.
    profile_bin: f32,
}

/// The weights of the pixels of the box `x0..x1 × y0..y1` of a frame, row
/// by row (empty when `x0 == x1`).
#[derive(Debug, Clone)]
struct WeightCache {
    weights: Vec<u8>,
    margin: u32,
    x0: u32,
    y0: u32,
    x1: u32,
    y1: u32,
}

impl WeightCache {
    /// Whether the box `x0..=x1 × y0..=y1` lies inside the cached one.
    fn holds(&self, x0: u32, y0: u32, x1: u32, y1: u32) -> bool {
        x0 >= self.x0 && y0 >= self.y0 && x1 < self.x1 && y1 < self.y1
    }
}

impl LocalCentroid {
    /// The weights of `first`'s marker inside `window`, whose histogram is
    /// `reference`.
    pub(super) fn new(first: &Frame, window: Rect, reference: &Reference, bins: &BinMap) -> Self {
        // The ring one window wide around the window, every pixel.
        let (w, h) = (window.width, window.height);
        let ring = Rect::new(window.x - w as i32, window.y - h as i32, 3 * w, 3 * h);
        let ratio_of = marker_ratio(first, window, ring, 1, reference, bins);
        let mut at_rest = Box::new([0u8; COLOURS]);
        for (i, w) in at_rest.iter_mut().enumerate() {
            let (r, g, b) = ((i >> 10) as u8, ((i >> 5) & 31) as u8, (i & 31) as u8);
            // The colour at the middle of its cell, as BinMap's table has it.
            let u = bins.bin((r << 3) | 4, (g << 3) | 4, (b << 3) | 4);
            *w = (255.0 * (2.0 * ratio_of[u] - 1.0)).clamp(0.0, 255.0) as u8;
        }
        let mut moving = at_rest.clone();

        let by_bin =
            |r: u8, g: u8, b: u8| at_rest[colour_of_word(u32::from_le_bytes([r, g, b, 0]))];
        if let Some(share) = TapeShare::measure(first, window, by_bin) {
            for (i, (rest, moved)) in at_rest.iter_mut().zip(moving.iter_mut()).enumerate() {
                let middle = |bits: usize| (((bits & 31) << 3) | 4) as f32;
                let c = Vec3::new(middle(i >> 10), middle(i >> 5), middle(i));
                if let Some(mixed) = share.weight(c, SHARE_SLACK) {
                    *rest = mixed;
                }
                if let Some(mixed) = share.weight(c, MOVING_SHARE_SLACK) {
                    *moved = mixed;
                }
            }
        }
        let half = 0.5 * Vec2::new(window.width as f32, window.height as f32);
        let reach = if window.width.min(window.height) >= SMALL_WINDOW {
            BLUR_REACH
        } else {
            0.0
        };
        // The most pixels a window holds on a side (reaching over a
        // sweep's whole move, at most WHOLE_MOVE_TO sides), and the margin
        // round it.
        let sweep = WHOLE_MOVE_TO * (half.x + half.y);
        let (cw, ch) = (2.0 * half.x + sweep + 1.0, 2.0 * half.y + sweep + 1.0);
        let margin = CACHE_MARGIN + window.width.max(window.height) / 16;
        let side = |n: f32| n as usize + 2 * margin as usize;
        let profile_bin = (0.125 * (half.x + half.y)).max(2.0);
        // The profile's span covers twice the reach along the move of the
        // box about a sweep's streak (`extent_middle`: half-sides of a
        // window side plus half the move, a move of at most WHOLE_MOVE_TO
        // sides), at most 2 · (√2 + WHOLE_MOVE_TO / 2) sides.
        let span = 4.0 * (half.x + half.y) + WHOLE_MOVE_TO * (half.x + half.y) * 1.5;
        LocalCentroid {
            profile: vec![0; (span / profile_bin) as usize + 4],
            profile_bin,
            at_rest,
            moving,
            on_the_move: false,
            half,
            reach,
            cache: WeightCache {
                weights: vec![0; side(cw) * side(ch)],
                margin,
                x0: 0,
                y0: 0,
                x1: 0,
                y1: 0,
            },
        }
    }

    /// The weight (0–255) of a pixel of colour `(r, g, b)` for a tip at
    /// rest, as the first frame's marker was weighed: the border's shares
    /// ([`HiddenPart`](super::border::HiddenPart)) are of its mass, and a
    /// moving tip's weights would measure another marker.
    pub(super) fn weight(&self, r: u8, g: u8, b: u8) -> u8 {
        self.at_rest[colour_of_word(u32::from_le_bytes([r, g, b, 0]))]
    }

    /// `start` moved to the marker's colour centroid in the window around
    /// it, then again around the new centre, `iterations` times at most
    /// (fewer once a step moves less than 0.01 px). The window reaches
    /// further along `motion`, this frame's move ([`BLUR_REACH`], from
    /// [`SMALL_WINDOW`] on; over the whole move when it is a sweep, of
    /// [`WHOLE_MOVE_FROM`] to [`WHOLE_MOVE_TO`] window sides). On a sweep
    /// whose streak is [`STREAK_LONGER`] sides long or more, the centre then
    /// moves along the move to the middle of the streak's extent
    /// ([`LocalCentroid::extent_middle`]). `None` when a window holds no
    /// marker colour at all, or lies wholly outside the frame.
    pub(super) fn refine(
        &mut self,
        frame: &Frame,
        start: Vec2,
        iterations: u32,
        motion: Vec2,
    ) -> Option<Vec2> {
        // A new frame: nothing cached.
        self.cache.x1 = self.cache.x0;
        let side = self.half.x + self.half.y;
        self.on_the_move = motion.length() >= MOVING_FROM * side;
        let sweep = (WHOLE_MOVE_FROM * side..=WHOLE_MOVE_TO * side).contains(&motion.length());
        let half = if sweep {
            self.half + 0.5 * motion.abs()
        } else {
            self.half + (0.5 * motion.abs()).min(self.reach * self.half)
        };
        let mut c = start;
        for _ in 0..iterations {
            let next = self.centroid(frame, c, half)?;
            let step = next - c;
            c = next;
            if step.x.abs() < SETTLED && step.y.abs() < SETTLED {
                break;
            }
        }
        if sweep
            && let Some((middle, length)) = self.extent_middle(frame, c, motion)
            && length >= STREAK_LONGER * side
        {
            c = middle;
        }
        Some(c)
    }

    /// The middle of a sweep's streak along its move, and the streak's
    /// length: the box about `c` that holds the window, a half window more
    /// each side and the whole `motion`, its weights (as on the move)
    /// summed along the move in bins of `profile_bin` px, and the middle of
    /// the first and last bins that weigh at least [`EXTENT_LEVEL`] of the
    /// heaviest; `c` moved there along the move. `None` when the frame's
    /// readable bounds cut the box, or nothing weighs.
    ///
    /// The streak's middle is where the tip is at mid-exposure, but its
    /// centroid is not: one end of the streak mixes the tape with the
    /// finger's shaded skin, whose colours lie off the three's mixtures and
    /// keep their bins' weight, the other with the desk, whose mixtures at
    /// a quarter of tape weigh little: on a fast sweep the centroid lies
    /// several px off along the move, towards the finger's end, and the
    /// extent's middle near the tip.
    fn extent_middle(&mut self, frame: &Frame, c: Vec2, motion: Vec2) -> Option<(Vec2, f32)> {
        let u = motion.normalize_or_zero();
        if u == Vec2::ZERO {
            return None;
        }
        let half = 2.0 * self.half + 0.5 * motion.abs();
        let (lo, hi) = (c - half, c + half);
        let (bx0, bx1, by0, by1) = frame.readable_span();
        if lo.x < bx0 as f32
            || lo.y < by0 as f32
            || hi.x > bx1 as f32 - 1.0
            || hi.y > by1 as f32 - 1.0
        {
            return None;
        }
        let (x0, y0) = (lo.x.ceil() as u32, lo.y.ceil() as u32);
        let (x1, y1) = (hi.x.floor() as u32, hi.y.floor() as u32);
        let reach = half.x * u.x.abs() + half.y * u.y.abs();
        let bin = self.profile_bin;
        let n = ((2.0 * reach / bin) as usize + 1).min(self.profile.len());
        let profile = &mut self.profile[..n];
        profile.fill(0);
        let table = &self.moving;
        for y in y0..=y1 {
            let row = &frame.row(y)[x0 as usize * 4..(x1 as usize + 1) * 4];
            let dy = (y as f32 - c.y) * u.y;
            for (x, p) in (x0..).zip(row.chunks_exact(4)) {
                let w = table[colour_of_word(u32::from_le_bytes([p[0], p[1], p[2], p[3]]))];
                if w == 0 {
                    continue;
                }
                let t = (x as f32 - c.x) * u.x + dy + reach;
                let i = ((t / bin) as usize).min(n - 1);
                profile[i] += u64::from(w);
            }
        }
        let heaviest = *profile.iter().max()?;
        if heaviest == 0 {
            return None;
        }
        let level = (EXTENT_LEVEL * heaviest as f32) as u64;
        let first = profile.iter().position(|&w| w >= level)?;
        let last = profile.iter().rposition(|&w| w >= level)?;
        let middle = 0.5 * (first + last + 1) as f32 * bin - reach;
        Some((c + middle * u, (last + 1 - first) as f32 * bin))
    }

    /// How far the marker's colour reaches from `c` along the unit vector
    /// `u` and against it, px (their sum is the marker's size along that
    /// line). Each way, a strip across the line ([`STRIP`]) is stepped
    /// along half a pixel at a time, its three rays' weights (at rest, as
    /// the first frame's marker was weighed, a mixture by the tape's share
    /// in it, bilinear between pixels) averaged; the marker ends where that
    /// falls below [`EDGE_WEIGHT`], a pixel half tape, and stays below for
    /// a strip's width, the crossing interpolated between the two samples:
    /// the tape's edge, to a fraction of a pixel, at every angle. `None`
    /// when the strip at `c` weighs less than half (no marker there), or a
    /// way reaches the readable bounds or a window's side from `c` before
    /// the marker ends.
    pub(super) fn reaches(&self, frame: &Frame, c: Vec2, u: Vec2) -> Option<(f32, f32)> {
        let side = self.half.x + self.half.y;
        let across = Vec2::new(-u.y, u.x) * (0.5 * STRIP * side).max(1.0);
        let strip = |p: Vec2| -> Option<f32> {
            let w = [p - across, p, p + across].map(|q| self.weight_at(frame, q));
            Some((w[0]? + w[1]? + w[2]?) / 3.0)
        };
        // No marker at `c`: its strip weighs less than half of 255.
        if strip(c)? < 127.5 {
            return None;
        }
        let step = 0.5;
        let hold = ((STRIP * side).max(2.0) / step) as u32;
        let reach = |dir: Vec2| -> Option<f32> {
            let (mut t, mut last) = (0.0f32, strip(c)?);
            let mut edge = None;
            let mut below = 0;
            while t < side {
                t += step;
                let m = strip(c + dir * t)?;
                if m >= EDGE_WEIGHT {
                    (edge, below) = (None, 0);
                } else {
                    if edge.is_none() {
                        // Between t − step (at `last`) and t.
                        edge = Some(t - step * (EDGE_WEIGHT - m) / (last - m));
                    }
                    below += 1;
                    if below >= hold {
                        return edge;
                    }
                }
                last = m;
            }
            None
        };
        Some((reach(u)?, reach(-u)?))
    }

    /// The weight (at rest) at the point `p`, bilinear between the four
    /// pixels round it; `None` when one of them lies outside the readable
    /// bounds.
    fn weight_at(&self, frame: &Frame, p: Vec2) -> Option<f32> {
        let (x, y) = (p.x.floor(), p.y.floor());
        let (fx, fy) = (p.x - x, p.y - y);
        let (x, y) = (x as i32, y as i32);
        if !(frame.readable(x, y) && frame.readable(x + 1, y + 1)) {
            return None;
        }
        let w = |dx: i32, dy: i32| {
            let [r, g, b, _] = frame.pixel((x + dx) as u32, (y + dy) as u32);
            self.weight(r, g, b) as f32
        };
        let top = w(0, 0) + (w(1, 0) - w(0, 0)) * fx;
        let bottom = w(0, 1) + (w(1, 1) - w(0, 1)) * fx;
        Some(top + (bottom - top) * fy)
    }

    /// The weighted centroid of the pixels whose centres lie in the window
    /// of half-size `half` around `centre` (clipped to the frame's readable
    /// bounds), in integer sums so that every platform gets the same bits.
    fn centroid(&mut self, frame: &Frame, centre: Vec2, half: Vec2) -> Option<Vec2> {
        let lo = centre - half;
        let hi = centre + half;
        let (bx0, bx1, by0, by1) = frame.readable_span();
        let x0 = lo.x.ceil().max(bx0 as f32) as u32;
        let y0 = lo.y.ceil().max(by0 as f32) as u32;
        let x1 = hi.x.floor().min(bx1 as f32 - 1.0);
        let y1 = hi.y.floor().min(by1 as f32 - 1.0);
        if !(x1 >= x0 as f32 && y1 >= y0 as f32) {
            return None;
        }
        let (x1, y1) = (x1 as u32, y1 as u32);
        if !self.cache.holds(x0, y0, x1, y1) {
            self.look_up(frame, x0, y0, x1, y1);
        }
        let c = &self.cache;
        let stride = (c.x1 - c.x0) as usize;
        let (mut sw, mut sx, mut sy) = (0u64, 0u64, 0u64);
        for y in y0..=y1 {
            let start = (y - c.y0) as usize * stride + (x0 - c.x0) as usize;
            let row = &c.weights[start..start + (x1 - x0 + 1) as usize];
            let (rw, rx) = row_sums(row);
            sw += rw;
            sx += rx;
            sy += rw * (y - y0) as u64;
        }
        if sw == 0 {
            return None;
        }
        let n = sw as f64;
        Some(Vec2::new(
            (x0 as f64 + sx as f64 / n) as f32,
            (y0 as f64 + sy as f64 / n) as f32,
        ))
    }

    /// Looks up the weights of the box `x0..=x1 × y0..=y1` of `frame` and
    /// the cache's margin round it (clipped to the readable bounds).
    fn look_up(&mut self, frame: &Frame, x0: u32, y0: u32, x1: u32, y1: u32) {
        let (bx0, bx1, by0, by1) = frame.readable_span();
        let LocalCentroid {
            at_rest,
            moving,
            on_the_move,
            cache: c,
            ..
        } = self;
        let weight = if *on_the_move { moving } else { at_rest };
        let m = c.margin;
        c.x0 = x0.saturating_sub(m).max(bx0);
        c.y0 = y0.saturating_sub(m).max(by0);
        c.x1 = (x1 + 1 + m).min(bx1);
        c.y1 = (y1 + 1 + m).min(by1);
        let stride = (c.x1 - c.x0) as usize;
        let need = stride * (c.y1 - c.y0) as usize;
        if c.weights.len() < need {
            // Only a window larger than the one the cache was sized for.
            c.weights.resize(need, 0);
        }
        for (y, out) in (c.y0..c.y1).zip(c.weights.chunks_exact_mut(stride)) {
            let row = &frame.row(y)[c.x0 as usize * 4..c.x1 as usize * 4];
            for (w, p) in out.iter_mut().zip(row.chunks_exact(4)) {
                let v = u32::from_le_bytes([p[0], p[1], p[2], p[3]]);
                *w = weight[colour_of_word(v)];
            }
        }
    }
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use crate::tracking::color::{ColorConfig, Histogram, Kernel};

    const DESK: [u8; 3] = [225, 215, 195];
    const SKIN: [u8; 3] = [205, 150, 125];
    const RED: [u8; 3] = [200, 25, 35];

    /// A 96×64 frame: desk, a skin bar (the finger) from below up to the
    /// disc, and a red disc of radius `r` centred at `(cx, cy)`, drawn with
    /// 4×4 supersampling so that its edge is anti-aliased.
    fn frame(cx: f32, cy: f32, r: f32) -> Vec<u8> {
        let (w, h) = (96u32, 64u32);
        let mut px = Vec::with_capacity((w * h * 4) as usize);
        for y in 0..h {
            for x in 0..w {
                let under = if (x as f32 - cx).abs() <= r && y as f32 >= cy {
                    SKIN
                } else {
                    DESK
                };
                push_mixed(&mut px, under, coverage(x, y, cx, cy, r));
            }
        }
        px
    }

    /// The share of pixel `(x, y)` inside the disc of radius `r` centred at
    /// `(cx, cy)`, on a 4×4 grid of sub-pixel samples.
    fn coverage(x: u32, y: u32, cx: f32, cy: f32, r: f32) -> f32 {
        let mut inside = 0u32;
        for sy in 0..4 {
            for sx in 0..4 {
                let (u, v) = (
                    x as f32 - 0.375 + 0.25 * sx as f32,
                    y as f32 - 0.375 + 0.25 * sy as f32,
                );
                inside += ((u - cx).hypot(v - cy) <= r) as u32;
            }
        }
        inside as f32 / 16.0
    }

    /// Pushes the RGBA pixel that is `red` of [`RED`] over `under`.
    fn push_mixed(px: &mut Vec<u8>, under: [u8; 3], red: f32) {
        for c in 0..3 {
            let v = under[c] as f32 + (RED[c] as f32 - under[c] as f32) * red;
            px.push(v.round() as u8);
        }
        px.push(255);
    }

    fn centroid_for(cx: f32, cy: f32) -> (LocalCentroid, BinMap) {
        let px = frame(cx, cy, 8.0);
        centroid_on(
            &Frame::new(&px, 96, 64).unwrap(),
            Rect::centered(cx, cy, 18, 18),
        )
    }

    /// The refinement started on `first` with the marker in `window`, its
    /// reference the window's histogram.
    fn centroid_on(first: &Frame, window: Rect) -> (LocalCentroid, BinMap) {
        let bins = BinMap::new(ColorConfig::default()).unwrap();
        let kernel = Kernel::new(window.width, window.height);
        let h0 = Histogram::of_window(first, window.x, window.y, &kernel, &bins);
        let reference = Reference::new(h0.bins().to_vec()).unwrap();
        (LocalCentroid::new(first, window, &reference, &bins), bins)
    }

    #[test]
    fn the_marker_weighs_and_its_surroundings_do_not() {
        let (c, _) = centroid_for(40.0, 30.0);
        assert_eq!(c.weight(RED[0], RED[1], RED[2]), 255);
        assert_eq!(c.weight(SKIN[0], SKIN[1], SKIN[2]), 0);
        assert_eq!(c.weight(DESK[0], DESK[1], DESK[2]), 0);
    }

    #[test]
    fn a_move_weighs_the_smear_as_a_mixture() {
        let (mut c, _) = centroid_for(40.0, 30.0);
        let px = frame(40.0, 30.0, 8.0);
        let f = Frame::new(&px, 96, 64).unwrap();
        let v = |c: [u8; 3]| Vec3::new(c[0] as f32, c[1] as f32, c[2] as f32);
        // Tape over a finger more saturated than the first frame's skin (the
        // desk's share −0.2), 10 % darker, as behind a moving tip: no
        // mixture at rest, where its bin weighs.
        let s = 0.9 * (0.4 * v(RED) + 0.8 * v(SKIN) - 0.2 * v(DESK));
        let [r, g, b] = [s.x as u8, s.y as u8, s.z as u8];
        let side = c.half.x + c.half.y;
        // The weight the last refinement gave the colour.
        let refined_weight = |c: &LocalCentroid| {
            let table = if c.on_the_move { &c.moving } else { &c.at_rest };
            table[colour_of_word(u32::from_le_bytes([r, g, b, 0]))]
        };
        c.refine(&f, Vec2::new(40.0, 30.0), 3, Vec2::ZERO).unwrap();
        let at_rest = refined_weight(&c);
        assert_eq!(at_rest, c.weight(r, g, b));
        // A move below MOVING_FROM sides is at rest; from it on the smear
        // weighs by the tape's share in it.
        let short = Vec2::new(0.9 * MOVING_FROM * side, 0.0);
        c.refine(&f, Vec2::new(40.0, 30.0), 3, short).unwrap();
        assert_eq!(refined_weight(&c), at_rest);
        let long = Vec2::new(MOVING_FROM * side, 0.0);
        c.refine(&f, Vec2::new(40.0, 30.0), 3, long).unwrap();
        let moving = refined_weight(&c);
        assert!(moving < 100 && at_rest > moving + 100, "{at_rest} {moving}");
        // The border's weights stay those at rest.
        assert_eq!(c.weight(r, g, b), at_rest);
    }

    #[test]
    fn refines_to_the_disc_centre_from_a_few_pixels_off() {
        let (mut c, _) = centroid_for(40.0, 30.0);
        for (tx, ty) in [(40.0f32, 30.0f32), (41.3, 29.6), (52.25, 33.7)] {
            let px = frame(tx, ty, 8.0);
            let f = Frame::new(&px, 96, 64).unwrap();
            for (dx, dy) in [(0.0f32, 0.0f32), (3.0, -2.0), (-4.0, 3.5)] {
                let got = c
                    .refine(&f, Vec2::new(tx + dx, ty + dy), 3, Vec2::ZERO)
                    .unwrap();
                let err = (got - Vec2::new(tx, ty)).length();
                // Within 0.3 px: the anti-aliased rim is half over skin and
                // half over desk, and its mixed colours weigh unevenly.
                assert!(
                    err < 0.3,
                    "disc at ({tx}, {ty}) from +({dx}, {dy}): {got}, {err} px off"
                );
            }
        }
    }

    /// The centroid of the window around `centre`, every pixel looked up
    /// afresh: what [`LocalCentroid::centroid`] computes from its cache.
    fn centroid_looking_up(c: &LocalCentroid, f: &Frame, centre: Vec2) -> Option<Vec2> {
        let (lo, hi) = (centre - c.half, centre + c.half);
        let (x0, y0) = (lo.x.ceil().max(0.0) as u32, lo.y.ceil().max(0.0) as u32);
        let x1 = hi.x.floor().min(f.width() as f32 - 1.0) as u32;
        let y1 = hi.y.floor().min(f.height() as f32 - 1.0) as u32;
        let (mut sw, mut sx, mut sy) = (0u64, 0u64, 0u64);
        for y in y0..=y1 {
            for x in x0..=x1 {
                let p = f.pixel(x, y);
                let w = c.weight(p[0], p[1], p[2]) as u64;
                sw += w;
                sx += w * (x - x0) as u64;
                sy += w * (y - y0) as u64;
            }
        }
        (sw > 0).then(|| {
            let n = sw as f64;
            Vec2::new(
                (x0 as f64 + sx as f64 / n) as f32,
                (y0 as f64 + sy as f64 / n) as f32,
            )
        })
    }

    #[test]
    fn cached_weights_give_the_centroid_of_every_pixel_looked_up() {
        let (mut c, _) = centroid_for(40.0, 30.0);
        let px = frame(47.3, 33.9, 8.0);
        let f = Frame::new(&px, 96, 64).unwrap();
        // From far off (the windows leave the cached box and look up again)
        // and from near, iteration by iteration.
        for start in [
            Vec2::new(30.0, 25.0),
            Vec2::new(47.0, 34.0),
            Vec2::new(3.0, 60.0),
        ] {
            let mut want = start;
            for k in 1..=4 {
                let got = c.refine(&f, start, k, Vec2::ZERO);
                let next = centroid_looking_up(&c, &f, want);
                assert_eq!(got, next, "from {start}, {k} iterations");
                let Some(next) = next else { break };
                let step = next - want;
                want = next;
                if step.x.abs() < SETTLED && step.y.abs() < SETTLED {
                    break;
                }
            }
        }
    }

    /// A `w × h` frame of desk with the disc of radius `r` about
    /// `(cx, cy)` smeared along x over `length` px, as a motion-blurred
    /// exposure: each pixel the mean of the disc at 16 positions along the
    /// move (no finger: the smear alone; `length` 0 is the sharp disc).
    fn smeared(w: u32, h: u32, (cx, cy): (f32, f32), r: f32, length: f32) -> Vec<u8> {
        let mut px = Vec::with_capacity((w * h * 4) as usize);
        for y in 0..h {
            for x in 0..w {
                let red = (0..16)
                    .map(|k| {
                        let at = cx - 0.5 * length + length * (k as f32 + 0.5) / 16.0;
                        coverage(x, y, at, cy, r)
                    })
                    .sum::<f32>()
                    / 16.0;
                push_mixed(&mut px, DESK, red);
            }
        }
        px
    }

    /// A `w`×`h` frame with a tape of radius `r` at `tip`: the refinement
    /// started on it, its window `side` px, and the same tape smeared over
    /// `length` px along x.
    fn started_and_smeared(
        (w, h): (u32, u32),
        tip: (f32, f32),
        r: f32,
        side: u32,
        length: f32,
    ) -> (LocalCentroid, Vec<u8>) {
        let sharp = smeared(w, h, tip, r, 0.0);
        let first = Frame::new(&sharp, w, h).unwrap();
        let (c, _) = centroid_on(&first, Rect::centered(tip.0, tip.1, side, side));
        (c, smeared(w, h, tip, r, length))
    }

    #[test]
    fn on_a_motion_blurred_smear_the_window_reaching_along_the_move_finds_its_middle() {
        // A tape 26 px across (the window 28), and the same tape smeared
        // over 50 px, a smear 76 px long; the estimate starts 5 px along
        // the move from its middle. In three iterations a window of the
        // tape's size comes back 2 px of the 5 (3.1 px off), one reaching
        // along the move 4 (1.1 px off).
        let (w, h, tip) = (160u32, 64u32, (80.0f32, 32.0f32));
        let (mut c, px) = started_and_smeared((w, h), tip, 13.0, 28, 50.0);
        assert_eq!(c.reach, BLUR_REACH);
        let f = Frame::new(&px, w, h).unwrap();
        let start = Vec2::new(tip.0 + 5.0, tip.1);
        let still = c.refine(&f, start, 3, Vec2::ZERO).unwrap();
        let moving = c.refine(&f, start, 3, Vec2::new(50.0, 0.0)).unwrap();
        let (e_still, e_moving) = ((still.x - tip.0).abs(), (moving.x - tip.0).abs());
        assert!(
            e_moving < 0.5 * e_still && e_still > 1.5,
            "{e_moving} px against {e_still}"
        );
        assert!((moving.y - tip.1).abs() < 0.1, "{moving}");
        // A window below SMALL_WINDOW does not reach: a small tape's rim
        // weighs more than its smear.
        assert_eq!(centroid_for(40.0, 30.0).0.reach, 0.0);
    }

    #[test]
    fn on_a_sweep_the_window_reaches_over_the_whole_move() {
        // A tape 20 px across (the window 22, below SMALL_WINDOW), swept
        // over 50 px: a move of more than two window sides, a streak 70 px
        // long. Started 15 px ahead of its middle, a window reaching over
        // the whole move finds the middle; one of the tape's size, on a
        // streak about as dense all along, stays ahead.
        let (w, h, tip) = (200u32, 48u32, (100.0f32, 24.0f32));
        let (mut c, px) = started_and_smeared((w, h), tip, 10.0, 22, 50.0);
        assert_eq!(c.reach, 0.0);
        let f = Frame::new(&px, w, h).unwrap();
        let start = Vec2::new(tip.0 + 15.0, tip.1);
        let sweep = c.refine(&f, start, 3, Vec2::new(-50.0, 0.0)).unwrap();
        assert!((sweep - Vec2::new(tip.0, tip.1)).length() < 0.5, "{sweep}");
        // A move of less than WHOLE_MOVE_FROM sides does not reach.
        let short = c.refine(&f, start, 3, Vec2::new(-40.0, 0.0)).unwrap();
        assert!((short.x - tip.0).abs() > 5.0, "{short}");
    }

    #[test]
    fn on_a_sweep_the_streaks_extent_places_it_where_its_weight_is_uneven() {
        // A streak 60 px long of a tape 20 px across (the window 22): its
        // back half pure tape, its front half the tape mixed with the desk
        // (as a streak's ends mix with the finger and with the desk), so
        // that its centroid lies 6 px behind its middle. On a sweep of 60
        // px the refinement puts it at the middle of its extent.
        let (w, h, tip) = (200u32, 64u32, (100.0f32, 32.0f32));
        let (mut c, _) = started_and_smeared((w, h), tip, 10.0, 22, 0.0);
        let mut px = smeared(w, h, tip, 10.0, 0.0);
        for y in 22..42u32 {
            for x in 70..130u32 {
                let i = ((y * w + x) * 4) as usize;
                let red = if x < 100 { 1.0 } else { 0.6 };
                for (k, v) in px[i..i + 3].iter_mut().enumerate() {
                    *v = (red * RED[k] as f32 + (1.0 - red) * DESK[k] as f32).round() as u8;
                }
            }
        }
        let f = Frame::new(&px, w, h).unwrap();
        let half = Vec2::new(41.0, 11.0);
        let centroid = c.centroid(&f, Vec2::new(tip.0, tip.1), half).unwrap();
        assert!(centroid.x < tip.0 - 4.0, "{centroid}");
        let sweep = c
            .refine(&f, Vec2::new(tip.0 + 8.0, tip.1), 3, Vec2::new(60.0, 0.0))
            .unwrap();
        assert!((sweep.x - tip.0).abs() < 1.5, "{sweep}");
        assert!((sweep.y - tip.1).abs() < 0.5, "{sweep}");
        // Near the frame's border (the box cut by it) the centroid stays.
        let mut px_left = vec![0u8; px.len()];
        for y in 0..h as usize {
            let row = y * w as usize * 4;
            // The same frame moved 60 px to the left.
            px_left[row..row + (w as usize - 60) * 4]
                .copy_from_slice(&px[row + 240..row + w as usize * 4]);
            px_left[row + (w as usize - 60) * 4..row + w as usize * 4]
                .copy_from_slice(&px[row..row + 240]);
        }
        let f = Frame::new(&px_left, w, h).unwrap();
        let at_border = c
            .refine(&f, Vec2::new(tip.0 - 52.0, tip.1), 3, Vec2::new(60.0, 0.0))
            .unwrap();
        assert!(at_border.x < tip.0 - 60.0 - 3.0, "{at_border}");
    }

    #[test]
    fn nothing_of_the_marker_gives_none() {
        let (mut c, _) = centroid_for(40.0, 30.0);
        let px: Vec<u8> = (0..96 * 64)
            .flat_map(|_| [DESK[0], DESK[1], DESK[2], 255])
            .collect();
        let f = Frame::new(&px, 96, 64).unwrap();
        assert_eq!(c.refine(&f, Vec2::new(40.0, 30.0), 3, Vec2::ZERO), None);
        // A window wholly outside the frame.
        assert_eq!(c.refine(&f, Vec2::new(-100.0, 30.0), 3, Vec2::ZERO), None);
    }

    #[test]
    fn at_the_edge_it_takes_the_visible_part() {
        let (mut c, _) = centroid_for(40.0, 30.0);
        // The disc half out of the frame on the left: the centroid of what
        // is visible lies inside the frame, right of the true centre.
        let px = frame(0.0, 30.0, 8.0);
        let f = Frame::new(&px, 96, 64).unwrap();
        let got = c.refine(&f, Vec2::new(2.0, 30.0), 3, Vec2::ZERO).unwrap();
        assert!(
            got.x > 0.0 && got.x < 5.0 && (got.y - 30.0).abs() < 0.2,
            "{got}"
        );
    }
}
