//! [`HandTracker`]: two markers, index and thumb, each tracked by the
//! colour particle filter with its own reference model, prior, loss
//! detection and re-acquisition, and kept off each other's window.

use super::{HandConfig, HandEstimate};
use crate::error::Error;
use crate::frame::{Frame, Rect};
use crate::tracking::tracker::KeepOut;
use crate::tracking::{Estimate, MarkerFinder, Tracker};
use glam::Vec2;

/// The markers' sizes along the line between them are taken only while
/// their tapes' edges along it are at least this many sizes apart: closer,
/// one may cover part of the other, and what shows of a covered tape is no
/// measure of it (on the tune side's `occlusion/jpeg`, measured at every
/// distance, a covered index measured 4 px of its 32 and a tight pinch read
/// as open: 18 false presses in 90 pinches). The sizes last taken hold
/// meanwhile, along nearly the same line as the tips close in. A choice,
/// not tuned.
const MEASURE_APART: f32 = 0.25;

/// The markers' sizes are taken only while both tips move less than this
/// many sizes a frame: motion blur stretches a tape along its motion and
/// thins its colour (on the tune side's `drag/blur`, measured on the move,
/// a drag read its tapes a quarter small and the pinch as opening, which
/// held the cursor still: 10 of 90 drags came short; a thumb closing fast
/// read 30 % long). A choice, not tuned.
const MEASURE_STILL: f32 = 0.1;

/// Two fingertip trackers over one sequence of frames: the index (the
/// pointer) and the thumb.
///
/// Each marker has a [`Tracker`] of its own: its reference model (the
/// histogram of its first window), its motion prior and particles, its
/// loss detection and its re-acquisition (the search of the whole frame
/// for its colour). Each frame the index is tracked first, its particles
/// kept off the thumb's last window, then the thumb, kept off the index's
/// new one ([`HandConfig::keep_apart`]); a marker that is lost keeps
/// nothing off, so that a hidden marker's last position does not push the
/// one that hides it away. A hidden marker is reported lost at its last
/// good position and found again by its own colour, never by the other's,
/// so the two never swap.
///
/// Without a thumb box the thumb is looked for in the first frame, and
/// then on every [`HandConfig::find_thumb_every`]-th, with a
/// [`MarkerFinder`] for [`HandConfig::thumb_color`] (a region that skin
/// touches, not on the index's window) until it is found; until then
/// [`HandEstimate::thumb`] is `None` and the index tracks exactly as a
/// [`Tracker`] alone does, bit for bit.
///
/// # Examples
///
/// ```
/// use finger_mouse_scenes::HandScene;
/// use finger_mouse::{Frame, HandConfig, HandTracker};
/// let scene = HandScene::named("click/clean", 1).unwrap();
/// let (w, h) = (scene.width(), scene.height());
/// let mut rgba = vec![0u8; (w * h * 4) as usize];
/// scene.render_mut(0, &mut rgba).unwrap();
/// let first = Frame::new(&rgba, w, h).unwrap();
/// // The index from its box; the thumb found by its blue tape.
/// let mut hand = HandTracker::new(&first, scene.initial_box(), None, HandConfig::default()).unwrap();
/// for i in 1..40 {
///     scene.render_mut(i, &mut rgba).unwrap();
///     let e = hand.track(&Frame::new(&rgba, w, h).unwrap()).unwrap();
///     let (tx, ty) = scene.thumb_truth(i).unwrap();
///     let thumb = e.thumb.unwrap();
///     assert!((thumb.x - tx).hypot(thumb.y - ty) < 5.0);
/// }
/// ```
#[derive(Debug, Clone)]
pub struct HandTracker {
    config: HandConfig,
    index: Tracker,
    thumb: Option<Tracker>,
    /// Looks for the thumb while it has never been found.
    finder: MarkerFinder,
    /// Frames tracked since the thumb was last looked for.
    since_search: u32,
    /// The markers' sizes along the line between them when last measured
    /// ([`HandEstimate::index_size`], [`HandEstimate::thumb_size`]); their
    /// windows' widths before.
    sizes: (f32, f32),
}

impl HandTracker {
    /// Starts tracking the index marker inside `index_window` of `first`,
    /// and the thumb marker inside `thumb_window`, or, with `None`, wherever
    /// its colour is found (in `first` or a later frame).
    ///
    /// # Errors
    ///
    /// [`HandConfig::validate`]'s; [`Tracker::new`]'s for either window;
    /// [`Error::Dimensions`] for a frame too small for the marker finder.
    pub fn new(
        first: &Frame,
        index_window: Rect,
        thumb_window: Option<Rect>,
        config: HandConfig,
    ) -> Result<HandTracker, Error> {
        config.validate()?;
        let index = Tracker::new(first, index_window, config.index)?;
        let thumb = thumb_window
            .map(|w| Tracker::new(first, w, config.thumb))
            .transpose()?;
        let finder = MarkerFinder::new(first.width(), first.height(), config.thumb_color)?;
        let mut hand = HandTracker {
            config,
            sizes: (index.window_size().0 as f32, 0.0),
            index,
            thumb,
            finder,
            since_search: 0,
        };
        if hand.thumb.is_none() {
            hand.find_thumb(first);
        }
        hand.measure_sizes(first);
        Ok(hand)
    }

    /// The configuration.
    pub fn config(&self) -> &HandConfig {
        &self.config
    }

    /// The index fingertip's tracker.
    pub fn index_tracker(&self) -> &Tracker {
        &self.index
    }

    /// The thumb's tracker, once the thumb has been found.
    pub fn thumb_tracker(&self) -> Option<&Tracker> {
        self.thumb.as_ref()
    }

    /// The last estimates (the first window's centres before any frame).
    pub fn last(&self) -> HandEstimate {
        self.estimate(*self.index.last())
    }

    /// Tracks both markers into `frame`, which must have the first frame's
    /// size. It reads only the pixels of
    /// [`next_region`](Self::next_region) (as it was before the call) that
    /// lie in the frame's readable bounds.
    ///
    /// # Errors
    ///
    /// [`Error::FrameSizeChanged`] when `frame` is not of the first frame's
    /// size; the tracker is then unchanged.
    pub fn track(&mut self, frame: &Frame) -> Result<HandEstimate, Error> {
        let region = self.next_region();
        let thumb_out = self.thumb.as_ref().and_then(|t| self.keep_out(t));
        let index = self.index.track_keeping_out(frame, thumb_out)?;
        match self.thumb.as_mut() {
            Some(thumb) => {
                let index_out = (!index.lost).then(|| keep_out_of(&self.index, self.config));
                thumb.track_keeping_out(frame, index_out)?;
            }
            None => {
                self.since_search += 1;
                if self.since_search >= self.config.find_thumb_every {
                    self.since_search = 0;
                    self.find_thumb(frame);
                }
            }
        }
        self.measure_sizes(&frame.with_bounds(region));
        Ok(self.estimate(index))
    }

    /// Measures both markers' sizes along the line between them
    /// ([`Tracker::reach_along`]) while both are seen, still
    /// ([`MEASURE_STILL`]) and their tapes' edges along it at least
    /// [`MEASURE_APART`] sizes apart; otherwise (or when a size cannot be
    /// measured) the last sizes hold, and a thumb found anew starts from
    /// its window's width.
    fn measure_sizes(&mut self, frame: &Frame) {
        let Some(thumb) = &self.thumb else {
            return;
        };
        if self.sizes.1 == 0.0 {
            self.sizes.1 = thumb.window_size().0 as f32;
        }
        let (i, t) = (self.index.last(), thumb.last());
        let still = |e: &crate::tracking::Estimate, size: f32| {
            Vec2::new(e.vx, e.vy).length() < MEASURE_STILL * size
        };
        if i.lost || t.lost || !still(i, self.sizes.0) || !still(t, self.sizes.1) {
            return;
        }
        let line = t.position() - i.position();
        let (Some((to_thumb, away)), Some((thumb_away, to_index))) = (
            self.index.reach_along(frame, line),
            thumb.reach_along(frame, line),
        ) else {
            return;
        };
        let sizes = (to_thumb + away, thumb_away + to_index);
        let gap = line.length() - to_thumb - to_index;
        if gap >= MEASURE_APART * 0.5 * (sizes.0 + sizes.1) {
            self.sizes = sizes;
        }
    }

    /// The pixels the next [`track`](Self::track) will read: the box around
    /// both trackers' [`Tracker::next_region`]s; while the thumb has never
    /// been found, the whole frame before a frame on which it is looked
    /// for, and the index's region before the others.
    pub fn next_region(&self) -> Rect {
        let (w, h) = self.index.frame_size();
        match &self.thumb {
            None if self.since_search + 1 >= self.config.find_thumb_every => Rect::new(0, 0, w, h),
            None => self.index.next_region(),
            Some(thumb) => bounding_box(self.index.next_region(), thumb.next_region()),
        }
    }

    /// The estimate from the index's and the thumb's last.
    fn estimate(&self, index: Estimate) -> HandEstimate {
        HandEstimate {
            index,
            thumb: self.thumb.as_ref().map(|t| *t.last()),
            index_size: self.sizes.0,
            thumb_size: self.sizes.1,
        }
    }

    /// What `tracker`'s marker keeps off the other: its last window, while
    /// it is seen.
    fn keep_out(&self, tracker: &Tracker) -> Option<KeepOut> {
        (!tracker.last().lost).then(|| keep_out_of(tracker, self.config))
    }

    /// Looks for the thumb's colour in `frame`: a region that skin touches
    /// (when the thumb's tracker requires skin), not on the index's window;
    /// the thumb's tracker starts there.
    fn find_thumb(&mut self, frame: &Frame) {
        let Ok(Some(found)) = self.finder.find(frame) else {
            return;
        };
        if self.config.thumb.require_skin && !found.on_skin {
            return;
        }
        let (cx, cy) = found.window.center();
        let half = Vec2::new(found.window.width as f32, found.window.height as f32) * 0.5;
        if keep_out_of(&self.index, self.config).claims(Vec2::new(cx, cy), half) {
            return;
        }
        if let Ok(thumb) = Tracker::new(frame, found.window, self.config.thumb) {
            self.thumb = Some(thumb);
        }
    }
}

/// What `tracker`'s last window keeps off the other marker.
fn keep_out_of(tracker: &Tracker, config: HandConfig) -> KeepOut {
    let (w, h) = tracker.window_size();
    KeepOut {
        centre: tracker.last().position(),
        half: Vec2::new(w as f32, h as f32) * 0.5,
        weight: config.keep_apart,
    }
}

/// The smallest box holding both (an empty one counts as none).
fn bounding_box(a: Rect, b: Rect) -> Rect {
    if a.width == 0 || a.height == 0 {
        return b;
    }
    if b.width == 0 || b.height == 0 {
        return a;
    }
    let x0 = a.x.min(b.x);
    let y0 = a.y.min(b.y);
    let x1 = (a.x as i64 + a.width as i64).max(b.x as i64 + b.width as i64);
    let y1 = (a.y as i64 + a.height as i64).max(b.y as i64 + b.height as i64);
    Rect::new(x0, y0, (x1 - x0 as i64) as u32, (y1 - y0 as i64) as u32)
}
