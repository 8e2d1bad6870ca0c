//! [`LookAlikes`]: where the view shows the tape's colours while the tape
//! is elsewhere — lips, a red shirt, a mug.
//!
//! The reference histogram h₀ says what colours the tape's window holds; it
//! cannot say where the tape is not. A camera facing a person sees lips and
//! clothes of the tape's red that match h₀ as well as the tape does. What
//! tells them apart is where they are: a look-alike stays where it is while
//! the tape, tracked, is somewhere else. So the tracker keeps a memory of
//! the scene: on a grid a quarter of the window's shorter side apart, each
//! point holds how often the tape's own colours were seen
//! there on frames on which the track was a hit and the point was not part
//! of the tape (outside the connected run of tape colour at the estimate),
//! a running mean with the rate [`LEARN_RATE`]. The first frame, whose
//! window says where the tape is, fills it at once.
//!
//! How much a pixel looks like the tape is its bin's count in the centre of
//! the first window (the middle half on each axis: the tape) over the
//! largest bin's there: the lips' and the shirt's reds near 1, the face's
//! skin near 0.
//!
//! A window's *look-alike share* ([`LookAlikes::share`]) is, of the tape's
//! colours it shows now (weighted by its kernel, as its histogram is), the
//! share the memory held there: near 1
//! on the lips, near 0 for the tape in front of the face. The tracker uses
//! it three ways: in the likelihood, a penalty of up to λ above a share of
//! [`LOOK_ALIKE`] (as [`KeepOut`] keeps one marker off the other); in the
//! judgement, a match whose share is at least [`LOOK_ALIKE`] is a
//! look-alike, not a hit; and in the search, such a find is passed over.
//!
//! [`KeepOut`]: super::KeepOut

use crate::frame::{Frame, Rect};
use crate::tracking::color::BinMap;
use crate::tracking::constants::{LEARN_RATE, LOOK_ALIKE, LOOK_ALIKE_FLOOR, MAIN_COLOUR};
use glam::Vec2;

/// A grid point never read.
const UNREAD: f32 = -1.0;
/// A grid point of the tape's own run of colour (not learnt).
const OWN: f32 = -2.0;
/// A grid point beside the tape's own run (not learnt either).
const RIM: f32 = -3.0;

/// The scene's memory of the tape's colours away from the tape.
#[derive(Debug, Clone)]
pub(super) struct LookAlikes {
    /// Per bin, how much a pixel of it looks like the tape (0–1).
    tape: Vec<f32>,
    step: u32,
    cols: usize,
    rows: usize,
    /// The window's size, px.
    window: (u32, u32),
    /// Per grid point, the share of frames on which it showed the tape's
    /// colours while the tape was elsewhere.
    memory: Vec<f32>,
    /// The grid points this frame read: columns `.0...1`, rows `.2...3`.
    span: (usize, usize, usize, usize),
    /// Per grid point, what this frame showed: its pixel's tape weight,
    /// [`OWN`] or [`RIM`]; [`UNREAD`] until first read (only the span is
    /// ever read back).
    seen: Vec<f32>,
    /// The tape's share of its window's centre in the first frame.
    fill: f32,
    /// The least sum of the kernel's weights over a window's grid points.
    least_weight: f32,
    /// The flood fill's stack (each grid point is pushed at most once: no allocation after `new`).
    stack: Vec<usize>,
}

impl LookAlikes {
    /// The memory of `first`, whose `window` holds the tape: every grid
    /// point outside the tape's run that shows its colours is a look-alike.
    pub(super) fn new(first: &Frame, window: Rect, bins: &BinMap) -> Self {
        let step = (window.width.min(window.height) / 4).max(1);
        let cols = first.width().div_ceil(step) as usize;
        let rows = first.height().div_ceil(step) as usize;
        let mut looks = LookAlikes {
            tape: tape_weights(first, window, bins),
            step,
            cols,
            rows,
            window: (window.width, window.height),
            memory: vec![0.0; cols * rows],
            span: (0, 0, 0, 0),
            seen: vec![UNREAD; cols * rows],
            fill: 0.0,
            least_weight: 0.0,
            stack: Vec::with_capacity(cols * rows),
        };
        let (cx, cy) = window.center();
        let centre = Vec2::new(cx, cy);
        looks.sample(first, bins);
        // The tape's weight over its centre, before its run is marked its
        // own. A window whose centre shows little tape (a loose box) still
        // needs a share of a quarter to count a look-alike.
        let (x0, x1, y0, y1) = looks.centre_cells(centre);
        let tape: f32 = (y0..y1)
            .map(|gy| {
                looks.seen[gy * cols + x0..gy * cols + x1]
                    .iter()
                    .map(|w| w.max(0.0))
                    .sum::<f32>()
            })
            .sum();
        let all = ((x1 - x0) * (y1 - y0)).max(1) as f32;
        looks.fill = (tape / all).max(0.25);
        looks.mark_own(centre, centre);
        looks.least_weight = looks.least_kernel_weight();
        looks.learn(1.0);
        looks
    }

    /// The least sum of the kernel's weights over the grid points of a
    /// window, wherever its centre falls between them (sixteen offsets).
    fn least_kernel_weight(&self) -> f32 {
        let step = self.step as f32;
        let inv = 2.0 / Vec2::new(self.window.0 as f32, self.window.1 as f32);
        let base =
            Vec2::splat(4.0 * step * (self.window.0.max(self.window.1) as f32 / step).ceil());
        let mut least = f32::INFINITY;
        for k in 0..16 {
            let centre = base + Vec2::new((k % 4) as f32, (k / 4) as f32) * 0.25 * step;
            let (x0, x1, y0, y1) = self.cells_unclamped(centre, 0.5);
            let mut n = 0.0f32;
            for gy in y0..y1 {
                let dy = ((gy as f32 + 0.5) * step - centre.y) * inv.y;
                for gx in x0..x1 {
                    let dx = ((gx as f32 + 0.5) * step - centre.x) * inv.x;
                    n += (1.0 - dx * dx - dy * dy).max(0.0);
                }
            }
            least = least.min(n);
        }
        least
    }

    /// Whether the window centred at `centre` may be a look-alike at all:
    /// its memory, summed unweighted, reaches what a share of
    /// [`LOOK_ALIKE`] needs at the least (the floor of [`share`]'s `now`
    /// and the kernel's least weight over a whole window: one cut by the
    /// frame's border or the read region may pass for none). Reads no
    /// pixel: on the desk, where
    /// nothing is remembered, that is all a particle costs.
    ///
    /// [`share`]: Self::share
    #[inline]
    fn may_hold(&self, centre: Vec2) -> bool {
        let (x0, x1, y0, y1) = self.cells(centre, 0.5);
        let before: f32 = (y0..y1)
            .map(|gy| {
                self.memory[gy * self.cols + x0..gy * self.cols + x1]
                    .iter()
                    .sum::<f32>()
            })
            .sum();
        before >= LOOK_ALIKE * LOOK_ALIKE_FLOOR * self.fill * self.least_weight
    }

    /// The look-alike share of the window centred at `centre` of `frame`
    /// (0–1): of the tape's colours it shows now, weighted by its kernel,
    /// the share that was there before while the tape was elsewhere. 0
    /// where it shows next to none of them (less than a tenth of the tape's
    /// own) or lies off the readable pixels.
    pub(super) fn share(&self, frame: &Frame, bins: &BinMap, centre: Vec2) -> f32 {
        let (x0, x1, y0, y1) = self.cells(centre, 0.5);
        let (rx0, rx1, ry0, ry1) = frame.readable_span();
        let step = self.step;
        // The window's Epanechnikov kernel, as its histogram is weighted:
        // the tape at its centre counts, lips at its rim little.
        let inv = 2.0 / Vec2::new(self.window.0 as f32, self.window.1 as f32);
        let (mut now, mut before, mut n) = (0.0f32, 0.0f32, 0.0f32);
        for gy in y0..y1 {
            let y = gy as u32 * step + step / 2;
            if y < ry0 || y >= ry1 {
                continue;
            }
            let dy = (y as f32 - centre.y) * inv.y;
            let row = frame.row(y);
            for gx in x0..x1 {
                let x = gx as u32 * step + step / 2;
                if x < rx0 || x >= rx1 {
                    continue;
                }
                let dx = (x as f32 - centre.x) * inv.x;
                let k = 1.0 - dx * dx - dy * dy;
                if k <= 0.0 {
                    continue;
                }
                let p = &row[x as usize * 4..x as usize * 4 + 3];
                now += k * self.tape[bins.bin(p[0], p[1], p[2])];
                before += k * self.memory[gy * self.cols + gx];
                n += k;
            }
        }
        if n <= 0.0 || now < LOOK_ALIKE_FLOOR * self.fill * n {
            return 0.0;
        }
        (before / now).min(1.0)
    }

    /// Whether the window centred at `centre` of `frame` is a look-alike:
    /// its share is at least [`LOOK_ALIKE`].
    pub(super) fn holds(&self, frame: &Frame, bins: &BinMap, centre: Vec2) -> bool {
        self.may_hold(centre) && self.share(frame, bins, centre) >= LOOK_ALIKE
    }

    /// The likelihood's penalty for a window centred at `centre` (0–1, in
    /// units of λ): 0 up to a share of [`LOOK_ALIKE`] (the tape in front of
    /// the face or beside the lips), rising to 1 at a share of 1 (as the
    /// other marker's window does, [`KeepOut`]).
    ///
    /// [`KeepOut`]: super::KeepOut
    #[inline]
    pub(super) fn penalty(&self, frame: &Frame, bins: &BinMap, centre: Vec2) -> f32 {
        if !self.may_hold(centre) {
            return 0.0;
        }
        let share = self.share(frame, bins, centre);
        ((share - LOOK_ALIKE) / (1.0 - LOOK_ALIKE)).max(0.0)
    }

    /// Learns from `frame`, on which the tape moved from `from` to the hit
    /// `at`: the readable grid points outside the tape's run move towards
    /// what they show.
    pub(super) fn observe(&mut self, frame: &Frame, bins: &BinMap, from: Vec2, at: Vec2) {
        self.sample(frame, bins);
        self.mark_own(from, at);
        self.learn(LEARN_RATE);
    }

    /// Fills `seen` with the tape weights of `frame`'s readable grid points
    /// (the span).
    fn sample(&mut self, frame: &Frame, bins: &BinMap) {
        let step = self.step;
        let (x0, x1, y0, y1) = frame.readable_span();
        // Grid point g samples the pixel g·step + step/2: those in [a, b).
        let half = step / 2;
        let span = |a: u32, b: u32, n: usize| {
            let lo = a.saturating_sub(half).div_ceil(step) as usize;
            let hi = if b <= half {
                0
            } else {
                ((b - 1 - half) / step + 1) as usize
            };
            (lo.min(n), hi.min(n).max(lo.min(n)))
        };
        let (gx0, gx1) = span(x0, x1, self.cols);
        let (gy0, gy1) = span(y0, y1, self.rows);
        self.span = (gx0, gx1, gy0, gy1);
        for gy in gy0..gy1 {
            let row = frame.row(gy as u32 * step + step / 2);
            for gx in gx0..gx1 {
                let x = (gx as u32 * step + step / 2) as usize;
                let p = &row[x * 4..x * 4 + 3];
                self.seen[gy * self.cols + gx] = self.tape[bins.bin(p[0], p[1], p[2])];
            }
        }
    }

    /// Marks the tape's own in `seen`: the centres of the windows from
    /// `from` to `at`, the run of its colour connected to them, and that
    /// run's rim.
    fn mark_own(&mut self, from: Vec2, at: Vec2) {
        let step = self.step;
        let (gx0, gx1, gy0, gy1) = self.span;
        // The tape swept from `from` to `at` this frame (a smear along the
        // way): the centres of the windows on that stretch are its own,
        // and so is the run of its colour from them, up to a window beyond
        // (past that, a shirt or a sleeve of its colour that it touches is
        // not the tape).
        let (a, b) = (
            self.centre_cells(from.min(at)),
            self.centre_cells(from.max(at)),
        );
        let (cx0, cx1, cy0, cy1) = (a.0, b.1, a.2, b.3);
        let reach = Vec2::new(self.window.0 as f32, self.window.1 as f32) / step as f32;
        let lo = (from.min(at) / step as f32).floor() - reach;
        let hi = (from.max(at) / step as f32).floor() + reach;
        let lo = lo.max(Vec2::new(gx0 as f32, gy0 as f32));
        let hi = hi.min(Vec2::new(gx1 as f32 - 1.0, gy1 as f32 - 1.0));
        self.stack.clear();
        for gy in cy0.max(gy0)..cy1.min(gy1) {
            for gx in cx0.max(gx0)..cx1.min(gx1) {
                let g = gy * self.cols + gx;
                if self.seen[g] >= MAIN_COLOUR {
                    self.stack.push(g);
                }
                self.seen[g] = OWN;
            }
        }
        while let Some(g) = self.stack.pop() {
            let (gx, gy) = (g % self.cols, g / self.cols);
            for (dx, dy) in [
                (-1i64, -1i64),
                (0, -1),
                (1, -1),
                (-1, 0),
                (1, 0),
                (-1, 1),
                (0, 1),
                (1, 1),
            ] {
                let (nx, ny) = (gx as i64 + dx, gy as i64 + dy);
                if (nx as f32) < lo.x
                    || (nx as f32) > hi.x
                    || (ny as f32) < lo.y
                    || (ny as f32) > hi.y
                {
                    continue;
                }
                let n = ny as usize * self.cols + nx as usize;
                if self.seen[n] >= MAIN_COLOUR {
                    self.seen[n] = OWN;
                    self.stack.push(n);
                }
            }
        }
        // And the run's rim: the points beside it, whose pixels mix the
        // tape with what is behind.
        let (x0, x1) = (lo.x.max(0.0) as usize, hi.x.max(0.0) as usize);
        let (y0, y1) = (lo.y.max(0.0) as usize, hi.y.max(0.0) as usize);
        for gy in y0..=y1.min(self.rows - 1) {
            for gx in x0..=x1.min(self.cols - 1) {
                let g = gy * self.cols + gx;
                if self.seen[g] != OWN {
                    continue;
                }
                for (nx, ny) in [
                    (gx.wrapping_sub(1), gy),
                    (gx + 1, gy),
                    (gx, gy.wrapping_sub(1)),
                    (gx, gy + 1),
                ] {
                    if (gx0..gx1).contains(&nx) && (gy0..gy1).contains(&ny) {
                        let n = ny * self.cols + nx;
                        if self.seen[n] >= 0.0 {
                            self.seen[n] = RIM;
                        }
                    }
                }
            }
        }
    }

    /// The memory moves by `rate` towards what `seen` shows, where this
    /// frame read it and it is not the tape's own.
    fn learn(&mut self, rate: f32) {
        let (gx0, gx1, gy0, gy1) = self.span;
        for gy in gy0..gy1 {
            let (a, b) = (gy * self.cols + gx0, gy * self.cols + gx1);
            for (m, &s) in self.memory[a..b].iter_mut().zip(&self.seen[a..b]) {
                if s >= 0.0 {
                    *m += rate * (s - *m);
                }
            }
        }
    }

    /// The grid points of the centre (the middle half on each axis) of the
    /// window centred at `centre`: columns `x0..x1`, rows `y0..y1`.
    #[inline]
    fn centre_cells(&self, centre: Vec2) -> (usize, usize, usize, usize) {
        self.cells(centre, 0.25)
    }

    /// [`cells`](Self::cells) without the grid's bounds (a centre that is
    /// not finite gives an empty range).
    fn cells_unclamped(&self, centre: Vec2, reach: f32) -> (usize, usize, usize, usize) {
        let half = reach * Vec2::new(self.window.0 as f32, self.window.1 as f32);
        let step = self.step as f32;
        let cell = |v: f32| ((v - 0.5 * step) / step).ceil().max(0.0) as usize;
        let (x0, x1) = (cell(centre.x - half.x), cell(centre.x + half.x));
        let (y0, y1) = (cell(centre.y - half.y), cell(centre.y + half.y));
        (x0, x1.max(x0), y0, y1.max(y0))
    }

    /// The grid points within `reach` windows of `centre` on each axis:
    /// columns `x0..x1`, rows `y0..y1`.
    #[inline]
    fn cells(&self, centre: Vec2, reach: f32) -> (usize, usize, usize, usize) {
        let (x0, x1, y0, y1) = self.cells_unclamped(centre, reach);
        let (x1, y1) = (x1.min(self.cols), y1.min(self.rows));
        (x0.min(x1), x1, y0.min(y1), y1)
    }
}

/// Per bin, how much a pixel of it looks like the tape: its count in the
/// centre of `window` (the middle half on each axis: the tape, without the
/// finger and what is behind that the window's rim holds) over the largest
/// bin's there.
fn tape_weights(frame: &Frame, window: Rect, bins: &BinMap) -> Vec<f32> {
    let mut count = vec![0.0f32; bins.bin_count()];
    let (qx, qy) = (window.width / 4, window.height / 4);
    let centre = Rect::new(
        window.x + qx as i32,
        window.y + qy as i32,
        (window.width - 2 * qx).max(1),
        (window.height - 2 * qy).max(1),
    )
    .intersection(&frame.bounds());
    for y in centre.y..centre.y + centre.height as i32 {
        for x in centre.x..centre.x + centre.width as i32 {
            let p = frame.pixel(x as u32, y as u32);
            count[bins.bin(p[0], p[1], p[2])] += 1.0;
        }
    }
    let top = count.iter().copied().fold(0.0f32, f32::max);
    count
        .iter()
        .map(|&c| if top > 0.0 { c / top } else { 0.0 })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::tracking::color::ColorConfig;
    use crate::tracking::tracker::tests::{RED, SKIN};

    const SIZE: (u32, u32) = (96, 72);

    /// A grey frame with the tape (a red 8 × 8 square on a skin finger) at
    /// `tape` and red lips (12 × 6 on skin) at `lips`.
    fn scene(tape: (u32, u32), lips: Option<(u32, u32)>) -> Vec<u8> {
        let (w, h) = SIZE;
        let mut px: Vec<u8> = (0..w * h).flat_map(|_| [128, 128, 128, 255]).collect();
        let mut fill = |x0: u32, y0: u32, fw: u32, fh: u32, c: [u8; 3]| {
            for y in y0..(y0 + fh).min(h) {
                for x in x0..(x0 + fw).min(w) {
                    let i = ((y * w + x) * 4) as usize;
                    px[i..i + 3].copy_from_slice(&c);
                }
            }
        };
        fill(tape.0 - 4, tape.1 - 4, 16, 30, SKIN);
        fill(tape.0, tape.1, 8, 8, RED);
        if let Some((lx, ly)) = lips {
            fill(lx - 6, ly - 6, 24, 18, SKIN);
            fill(lx, ly, 12, 6, RED);
        }
        px
    }

    fn frame(px: &[u8]) -> Frame<'_> {
        Frame::new(px, SIZE.0, SIZE.1).unwrap()
    }

    /// The memory of the first frame `px` with the tape in `window`, as the tracker starts it.
    fn start(px: &[u8], window: Rect, bins: &BinMap) -> LookAlikes {
        LookAlikes::new(&frame(px), window, bins)
    }

    #[test]
    fn the_first_frame_knows_the_lips_and_not_the_tape() {
        let px = scene((20, 20), Some((60, 40)));
        let bins = BinMap::new(ColorConfig::default()).unwrap();
        let looks = start(&px, Rect::new(16, 16, 16, 16), &bins);
        let f = frame(&px);
        assert_eq!(
            looks.share(&f, &bins, Vec2::new(24.0, 24.0)),
            0.0,
            "the tape"
        );
        assert_eq!(
            looks.share(&f, &bins, Vec2::new(66.0, 43.0)),
            1.0,
            "the lips"
        );
        assert_eq!(looks.penalty(&f, &bins, Vec2::new(66.0, 43.0)), 1.0);
        assert_eq!(looks.share(&f, &bins, Vec2::new(40.0, 60.0)), 0.0, "grey");
    }

    #[test]
    fn the_tape_moving_is_never_learnt_and_a_still_red_thing_is() {
        let bins = BinMap::new(ColorConfig::default()).unwrap();
        let first = scene((20, 20), None);
        let mut looks = start(&first, Rect::new(16, 16, 16, 16), &bins);
        // Lips appear (the head turns into view) while the tape moves right.
        for k in 1..=20u32 {
            let tape = (20 + 2 * k, 20);
            let px = scene(tape, Some((60, 50)));
            let at = Vec2::new(tape.0 as f32 + 4.0, 24.0);
            assert_eq!(looks.share(&frame(&px), &bins, at), 0.0, "frame {k}");
            looks.observe(&frame(&px), &bins, at, at);
        }
        let lips = scene((60, 20), Some((60, 50)));
        let mouth = Vec2::new(66.0, 53.0);
        assert!(looks.share(&frame(&lips), &bins, mouth) > 0.8);
        // The lips leave: the memory fades.
        for _ in 0..20 {
            let px = scene((60, 20), None);
            looks.observe(
                &frame(&px),
                &bins,
                Vec2::new(64.0, 24.0),
                Vec2::new(64.0, 24.0),
            );
        }
        // Lips back where the memory faded: not (yet) a look-alike.
        assert!(looks.share(&frame(&lips), &bins, mouth) < 0.2);
        assert!(!looks.holds(&frame(&lips), &bins, mouth));
    }

    #[test]
    fn only_what_was_read_is_learnt() {
        let bins = BinMap::new(ColorConfig::default()).unwrap();
        let first = scene((20, 20), Some((60, 40)));
        let mut looks = start(&first, Rect::new(16, 16, 16, 16), &bins);
        let mouth = Vec2::new(66.0, 43.0);
        let before = looks.share(&frame(&first), &bins, mouth);
        // The lips leave, but the tracker reads only a region about the tape.
        let px = scene((20, 20), None);
        for _ in 0..10 {
            let f = frame(&px).with_bounds(Rect::new(0, 0, 48, 48));
            looks.observe(&f, &bins, Vec2::new(24.0, 24.0), Vec2::new(24.0, 24.0));
        }
        assert_eq!(looks.share(&frame(&first), &bins, mouth), before);
    }
}
