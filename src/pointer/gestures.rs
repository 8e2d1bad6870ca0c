//! [`Gestures`]: pinch, click, drag and scroll from the index and thumb
//! markers, driving a [`Pointer`].

use super::gesture_state::{GesturePhase, GestureState, HandTips};
use super::pinch::{Pinch, PinchEdge};
use super::{GestureConfig, MAX_FRAME_GAP_MS, Pointer};
use crate::error::Error;
use glam::DVec2;

/// A held pinch's first move is a scroll when it is at least this many
/// times as much up or down as sideways (within 27° of vertical); any other
/// move is a drag. A choice, not tuned (the scenes' scrolls are exactly
/// vertical): a scroll may lean 27° either way, and a drag that starts
/// after a long hold is a drag unless it goes nearly straight up or down.
pub(super) const SCROLL_STEEPNESS: f64 = 2.0;

/// A held pinch whose ratio changes faster than this share of
/// `freeze_speed`, either way, is still settling: its anchors move with it
/// and no drag starts (a drag keeps the ratio steady; a tight pinch, one
/// marker sliding over the other, does not).
pub(super) const SETTLING: f64 = 0.5;

/// The two-marker gestures: pinch (a press and a release), click, drag and
/// scroll, decided per camera frame from both markers' centres and sizes
/// ([`HandTips`]), driving a [`Pointer`] so that a press lands where the
/// pointer's cursor is (filtered and mapped), never at a raw tip.
///
/// Rules, per update (thresholds in [`GestureConfig`]; the *ratio* is the
/// markers' distance over their size, [`HandTips::ratio`]):
///
/// 1. **Pinch** with hysteresis: on after `min_frames` ratios below
///    `pinch_enter`, off after `min_frames` above `pinch_leave`.
/// 2. **Freeze.** The tips move when fingers pinch, so the cursor is held
///    still ([`Pointer::set_frozen`]) from the moment the markers close in
///    (the ratio below `freeze_ratio`, or falling faster than `freeze_speed`
///    sizes/s while below twice `freeze_ratio`), through the pinch until it
///    becomes a drag, and while it opens again after the release: as long as
///    the ratio is below `freeze_ratio` or changes faster than `freeze_speed`
///    either way while below twice `freeze_ratio`. A freeze that no pinch follows
///    ends after `freeze_max_ms`, and the ratio must go back above
///    `freeze_ratio` before another can start (fingers held close without
///    pinching do not hold the cursor).
/// 3. **Click, drag or scroll.** When the pinch starts, and again on every
///    update while it is still settling (the ratio changing faster than
///    half of `freeze_speed` either way: closing, one marker sliding
///    over the other, opening; or a marker missing on the update before),
///    both tips' positions are its anchors and its hold time restarts
///    ([`GesturePhase::Pinched`]; the button is not down yet). Then,
///    whichever comes first:
///    * the pinch ends: a **click** (press and release in one update, at the
///      frozen cursor);
///    * both tips move together `drag_start` sizes from their anchors (the
///      length of their mean move less half the length of their
///      difference counts, so that one marker sliding behind the other, or
///      the two shifting against each other, is no drag; tips moving apart
///      fast are settling, the release coming): a **drag**
///      ([`GesturePhase::Drag`]): the button goes down at the frozen cursor;
///      on the next update the cursor is freed and moved by the tip's motion
///      since the anchor ([`Pointer::nudge`]), and follows from there, so
///      that the drag covers the whole motion; while the ratio rises faster
///      than `freeze_speed` (the fingers opening) the cursor holds still;
///      the release comes when the pinch ends, where the cursor is;
///    * the pinch is held within `drag_start` for `scroll_hold_ms`
///      ([`GesturePhase::Held`]; released now, it is still a click), and
///      then its tips move together `drag_start` sizes nearly straight up
///      or down (at least twice as much as sideways, within 27° of vertical;
///      a move any other way after the hold is a drag, as above): a
///      **scroll** ([`GesturePhase::Scroll`]): no button; the index tip's
///      vertical motion since the anchor, and then every update's, is
///      `scroll_dy` (camera px) and `wheel_dy` = `scroll_dy` × the
///      pointer's page px per camera px × `scroll_gain`; the cursor stays
///      frozen until the pinch ends.
/// 4. **Loss.** While a pinch is on, either marker may be missing for
///    `lost_frames` updates (one hides the other when they touch); the
///    pinch state is kept meanwhile, and a hidden index is taken to be
///    where the thumb is plus their last offset (so that a drag goes on).
///    After that the pinch ends without a
///    click: a drag's button is released where the cursor is (never a stuck
///    button). The pointer goes on with the index alone, and without the
///    thumb no pinch starts. A paused pointer ends a pinch the same way.
/// 5. **Clicks** ([`GestureConfig::clicks`]): with [`ClickSource::Dwell`]
///    nothing above happens (the pointer alone, as with one marker); with
///    [`ClickSource::Pinch`] the pointer's dwell clicks are dropped.
///
/// [`ClickSource::Dwell`]: super::ClickSource::Dwell
/// [`ClickSource::Pinch`]: super::ClickSource::Pinch
///
/// # Examples
///
/// ```
/// use finger_mouse::pointer::{GestureConfig, Gestures, HandTips, Pointer, PointerConfig};
/// let mut pointer = Pointer::new(PointerConfig::default()).unwrap();
/// let mut gestures = Gestures::new(GestureConfig::default()).unwrap();
/// let tips = |gap: f32| HandTips {
///     index: Some((300.0, 200.0)),
///     thumb: Some((300.0 + gap, 200.0)),
///     index_size: 20.0,
///     thumb_size: 20.0,
/// };
/// let mut clicks = 0;
/// for (i, gap) in [60.0, 60.0, 10.0, 10.0, 60.0, 60.0].into_iter().enumerate() {
///     let s = gestures.update(&mut pointer, tips(gap), i as f64 * 33.0);
///     clicks += s.click() as u32;
/// }
/// assert_eq!(clicks, 1); // a quick pinch is a click
/// ```
#[derive(Debug, Clone, Copy)]
pub struct Gestures {
    config: GestureConfig,
    pinch: Pinch,
    phase: GesturePhase,
    /// The index tip where the pinch settled, camera px.
    anchor: DVec2,
    /// The thumb tip where the pinch settled, camera px.
    thumb_anchor: DVec2,
    /// The index tip minus the thumb tip when both were last seen: where the
    /// index is taken to be while it is hidden during a pinch.
    offset: DVec2,
    /// The index tip when both tips were last seen (scrolling).
    last_index: Option<DVec2>,
    /// How long the pinch has been on, ms.
    pinched_ms: f64,
    /// A drag that has pressed but not yet caught up the motion since the
    /// anchor.
    catch_up: bool,
    /// Updates in a row with a marker missing during a pinch.
    missing: u32,
    /// How long the cursor has been frozen, ms; `None`: not frozen.
    frozen_ms: Option<f64>,
    /// A freeze timed out: no new one until the ratio is back above
    /// `freeze_ratio`.
    freeze_spent: bool,
    /// The last update's ratio, to tell how fast it falls.
    last_ratio: Option<f32>,
    last_t: Option<f64>,
}

impl Gestures {
    /// Gestures with the given settings (checked), no pinch on.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] naming the first bad setting, as
    /// [`GestureConfig::validate`].
    pub fn new(config: GestureConfig) -> Result<Self, Error> {
        config.validate()?;
        Ok(Gestures {
            config,
            pinch: Pinch::default(),
            phase: GesturePhase::Open,
            anchor: DVec2::ZERO,
            thumb_anchor: DVec2::ZERO,
            offset: DVec2::ZERO,
            last_index: None,
            pinched_ms: 0.0,
            catch_up: false,
            missing: 0,
            frozen_ms: None,
            freeze_spent: false,
            last_ratio: None,
            last_t: None,
        })
    }

    /// The settings in use.
    pub fn config(&self) -> &GestureConfig {
        &self.config
    }

    /// Changes the settings live; a pinch on keeps going under the new
    /// thresholds. On error nothing changes.
    ///
    /// # Errors
    ///
    /// As [`Self::new`].
    pub fn set_config(&mut self, config: GestureConfig) -> Result<(), Error> {
        config.validate()?;
        self.config = config;
        Ok(())
    }

    /// The pinch's phase.
    pub fn phase(&self) -> GesturePhase {
        self.phase
    }

    /// Whether the button is down (a drag).
    pub fn button(&self) -> bool {
        self.phase == GesturePhase::Drag
    }

    /// One camera frame: both markers (`tips`) seen at `t_ms`. Freezes or
    /// frees the pointer's cursor, updates the pointer with the index tip,
    /// and returns the pointer's state with the gesture's (see the rules
    /// above).
    pub fn update(&mut self, pointer: &mut Pointer, tips: HandTips, t_ms: f64) -> GestureState {
        let dt = self.advance_clock(t_ms);
        let index = finite(tips.index);
        let thumb = finite(tips.thumb);
        let ratio = tips.ratio();
        let mut out = Step::default();
        if !self.config.clicks.pinch() || pointer.is_paused() {
            self.end(&mut out);
        } else {
            self.decide(&mut out, ratio, (index, thumb), tips.size(), dt);
        }
        if let (Some(i), Some(t)) = (index, thumb) {
            self.offset = i - t;
        }
        // During a pinch a hidden index is where the thumb says it is.
        let index = match (index, thumb) {
            (None, Some(t)) if self.phase != GesturePhase::Open => Some(t + self.offset),
            _ => index,
        };
        let catch_up = self.catch_up && !out.press;
        self.catch_up &= out.press;
        pointer.set_frozen(self.frozen_ms.is_some() || out.press);
        // A pinch under way (closing, held, dragging, scrolling) or just
        // ended is not a rest: the dwell starts over, so that with both
        // ways of clicking on a pinch does not click twice.
        let pinching = self.phase != GesturePhase::Open || pointer.is_frozen() || out.release;
        if pinching {
            pointer.restart_dwell();
        }
        let mut state = pointer.update(index.map(|i| (i.x as f32, i.y as f32)), t_ms);
        if catch_up && let Some(index) = index {
            let d = index - self.anchor;
            pointer.nudge(d.x as f32, d.y as f32);
            (state.x, state.y) = pointer.position();
            state.moved = true;
        }
        if !self.config.clicks.dwell() {
            state.click = false;
            state.dwell_progress = 0.0;
        }
        self.last_ratio = ratio;
        let wheel = out.scroll_dy as f64 * pointer.pixel_gain() as f64;
        GestureState {
            pointer: state,
            phase: self.phase,
            frozen: pointer.is_frozen(),
            press: out.press,
            release: out.release,
            button: self.button(),
            scroll_dy: out.scroll_dy,
            wheel_dy: (wheel * self.config.scroll_gain as f64) as f32,
            ratio: ratio.unwrap_or(f32::NAN),
        }
    }

    /// The elapsed time since the last update, ms (0 on the first, on time
    /// going backwards or on a gap longer than [`MAX_FRAME_GAP_MS`]).
    fn advance_clock(&mut self, t_ms: f64) -> f64 {
        if !t_ms.is_finite() {
            return 0.0;
        }
        let dt = self.last_t.map_or(0.0, |prev| t_ms - prev);
        self.last_t = Some(t_ms);
        if (0.0..=MAX_FRAME_GAP_MS).contains(&dt) {
            dt
        } else {
            0.0
        }
    }

    /// The pinch, the freeze and the phase for one update with the pinch
    /// on (rules 1 to 4).
    fn decide(
        &mut self,
        out: &mut Step,
        ratio: Option<f32>,
        (index, thumb): (Option<DVec2>, Option<DVec2>),
        size: f32,
        dt: f64,
    ) {
        let (Some(ratio), Some(index), Some(thumb)) = (ratio, index, thumb) else {
            self.missing += 1;
            if self.phase == GesturePhase::Open || self.missing > self.config.lost_frames {
                self.end(out);
            }
            return;
        };
        self.missing = 0;
        let edge = self.pinch.step(&self.config, ratio);
        match self.phase {
            GesturePhase::Open => {
                if edge == PinchEdge::Enter {
                    self.start_pinch(index, thumb);
                } else {
                    self.follow_freeze(ratio, dt);
                }
            }
            GesturePhase::Pinched | GesturePhase::Held => {
                self.pinched_ms += dt;
                let moved = common_move(index - self.anchor, thumb - self.thumb_anchor);
                let speed = self.ratio_speed(ratio, dt);
                let fast = self.config.freeze_speed as f64;
                if edge == PinchEdge::Leave {
                    out.press = true;
                    out.release = true;
                    self.open();
                } else if self.last_ratio.is_none() || speed.abs() >= SETTLING * fast {
                    // Still changing shape (closing, one marker sliding over
                    // the other, or a marker just seen again): the pinch
                    // settles where that ends.
                    self.start_pinch(index, thumb);
                } else if moved > (self.config.drag_start * size) as f64 {
                    let d = index - self.anchor;
                    let held = self.phase == GesturePhase::Held;
                    if held && d.y.abs() >= SCROLL_STEEPNESS * d.x.abs() {
                        // Held still, then moved up or down: a scroll, from
                        // the anchor on (the move so far is not lost).
                        self.phase = GesturePhase::Scroll;
                        out.scroll_dy = d.y as f32;
                    } else {
                        out.press = true;
                        self.phase = GesturePhase::Drag;
                        self.frozen_ms = None;
                        self.catch_up = true;
                    }
                } else if self.pinched_ms >= self.config.scroll_hold_ms {
                    self.phase = GesturePhase::Held;
                }
            }
            GesturePhase::Drag | GesturePhase::Scroll => {
                let opening = -self.ratio_speed(ratio, dt) >= self.config.freeze_speed as f64;
                if edge == PinchEdge::Leave {
                    out.release = self.phase == GesturePhase::Drag;
                    self.open();
                } else if self.phase == GesturePhase::Drag {
                    // The fingers opening move the tips: the drag holds
                    // still until the release (or until they stop).
                    self.frozen_ms = opening.then_some(0.0);
                } else if self.phase == GesturePhase::Scroll
                    && let Some(last) = self.last_index
                {
                    out.scroll_dy = (index.y - last.y) as f32;
                }
            }
        }
        self.last_index = Some(index);
    }

    /// How fast the ratio falls, sizes per second (0 on the first update or
    /// without time passing).
    fn ratio_speed(&self, ratio: f32, dt: f64) -> f64 {
        match self.last_ratio {
            Some(last) if dt > 0.0 => (last - ratio) as f64 * 1000.0 / dt,
            _ => 0.0,
        }
    }

    /// The pinch starts (or settles) at `index` and `thumb`: the cursor
    /// freezes (if it is not yet).
    fn start_pinch(&mut self, index: DVec2, thumb: DVec2) {
        self.phase = GesturePhase::Pinched;
        self.anchor = index;
        self.thumb_anchor = thumb;
        self.pinched_ms = 0.0;
        self.frozen_ms = Some(0.0);
    }

    /// The pinch ended: the cursor stays frozen while the fingers open.
    fn open(&mut self) {
        self.phase = GesturePhase::Open;
        self.catch_up = false;
        self.frozen_ms = Some(0.0);
        self.freeze_spent = false;
    }

    /// Rule 2 with no pinch on: start, keep or end the freeze. A freeze
    /// starts when the markers close in (the ratio below `freeze_ratio`, or
    /// falling fast below twice that); one on (closing, or opening after a
    /// release) is kept while the ratio is below `freeze_ratio` or changes
    /// fast either way below twice that.
    fn follow_freeze(&mut self, ratio: f32, dt: f64) {
        let c = &self.config;
        let speed = self.ratio_speed(ratio, dt);
        let fast = if self.frozen_ms.is_some() {
            speed.abs()
        } else {
            speed
        } >= c.freeze_speed as f64;
        let closing = ratio < c.freeze_ratio || (fast && ratio < 2.0 * c.freeze_ratio);
        if !closing {
            self.freeze_spent = false;
            self.frozen_ms = None;
            return;
        }
        match &mut self.frozen_ms {
            Some(ms) => {
                *ms += dt;
                if *ms > c.freeze_max_ms {
                    self.frozen_ms = None;
                    self.freeze_spent = true;
                }
            }
            None if !self.freeze_spent => self.frozen_ms = Some(0.0),
            None => {}
        }
    }

    /// Ends any pinch without a click (a drag's button is released). The
    /// freeze ends.
    fn end(&mut self, out: &mut Step) {
        out.release = self.phase == GesturePhase::Drag;
        self.phase = GesturePhase::Open;
        self.pinch.reset();
        self.catch_up = false;
        self.missing = 0;
        self.frozen_ms = None;
        self.freeze_spent = false;
        self.last_index = None;
    }
}

/// How far two tips moved together, given their moves: the length of their
/// mean move less half the length of their difference. Both moving alike
/// (a drag) count in full; one marker sliding behind the other, or the two
/// shifting against each other as a tight pinch settles, count little or
/// nothing.
fn common_move(a: DVec2, b: DVec2) -> f64 {
    ((a + b) * 0.5).length() - ((a - b) * 0.5).length()
}

/// A point with finite coordinates, as a vector.
fn finite(p: Option<(f32, f32)>) -> Option<DVec2> {
    p.filter(|t| t.0.is_finite() && t.1.is_finite())
        .map(|t| DVec2::new(t.0 as f64, t.1 as f64))
}

/// What one update decides besides the phase.
#[derive(Debug, Default)]
struct Step {
    press: bool,
    release: bool,
    scroll_dy: f32,
}
