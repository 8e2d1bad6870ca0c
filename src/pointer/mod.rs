//! The pointer: fingertip positions in, a page cursor and dwell clicks out;
//! with a second marker, pinch, drag and scroll gestures ([`Gestures`]).
//!
//! [`Pointer`] turns the tracker's fingertip position (camera pixels, once per
//! camera frame) into a cursor position on the page (CSS pixels). It is pure:
//! time is passed in as milliseconds, so every behaviour is frame-rate
//! independent where it should be and testable without a clock.
//!
//! # Coordinates
//!
//! * **Camera**: the tracker's coordinates (see [`crate::frame`]): pixel
//!   centres at whole numbers, so the tip of a `cameraWidth`-wide frame lies
//!   in `0..=cameraWidth - 1`. A [`Region`] `{x, y, width, height}` is the
//!   closed rectangle `[x, x + width] × [y, y + height]`; a tip on its border
//!   is inside. No region (`valid_region: None`) means the whole frame,
//!   `Region::new(0, 0, cameraWidth - 1, cameraHeight - 1)`.
//! * **Page**: CSS pixels from the page's top-left. The cursor is always
//!   clamped to `[0, pageWidth - 1] × [0, pageHeight - 1]`, so it is always
//!   over a pixel of the page (a hit test at the cursor never falls outside).
//! * **Mirror**: `mirror: true` means the page's x direction is the opposite of
//!   the camera's: `x_page` grows when `x_camera` shrinks. Use it for a
//!   user-facing camera, which sees the user's right hand side on the left of
//!   its image; with mirroring, moving the finger to the user's right moves the
//!   cursor right. The y axis is never flipped.
//!
//! # What one update does
//!
//! 1. **Time.** The elapsed time `dt` is `t_ms` minus the previous update's
//!    `t_ms`. A non-finite `t_ms` counts as no time passing. Time going
//!    backwards, or a gap longer than [`MAX_FRAME_GAP_MS`], interrupts
//!    tracking (as if the tip had been lost for a moment: history, filters,
//!    stability and dwell restart) and counts as no time passing.
//! 2. **Pause.** While paused nothing moves and nothing clicks
//!    ([`PointerStatus::Paused`]).
//! 3. **Tip.** A tip with a non-finite coordinate is no tip. No tip:
//!    [`PointerStatus::Lost`], the cursor stays put, the history, the filter,
//!    the stability timer and the dwell timer restart. A finite tip far off
//!    the frame is clamped to within one frame size of it (so a wild value
//!    cannot overflow anything; it is outside the region anyway).
//! 4. **Smoothing.** If [`PointerConfig::one_euro`] is set (the default),
//!    the tip goes through a [`OneEuroFilter`] per axis, in camera pixels,
//!    with the real elapsed time. Everything below sees the filtered tip,
//!    except dwell, which judges stillness on the tip as observed.
//! 5. **Valid region.** A tip outside the region gives
//!    [`PointerStatus::OutsideRegion`]: the cursor does not move and the
//!    history restarts, so the jump of coming back in never moves the cursor.
//! 6. **Mapping** (below), then **dwell** (see [`DwellConfig`]).
//!
//! # Relative mapping (`Mapping::Relative`, the default; the thesis rule, Zhu 2011, ch. 4.2.3)
//!
//! The defaults ([`PointerConfig::new`]) are the rule below with `N = 1` and
//! no dead zone on the one-euro-filtered tip: the cursor moves by the tip's
//! smoothed displacement times the gain. The thesis rule as published is
//! [`PointerConfig::thesis`]: `N = 4`, a 1.5 px dead zone, no filter. Which
//! is better, and by how much, is measured by `finger-mouse eval-pointer`
//! (docs/results.md, "Pointer").
//!
//! The pointer keeps the last `N = average_frames` inter-frame displacements
//! `d_i = p_i − p_{i−1}` of the tip, counted only between consecutive updates
//! whose tips were both inside the region (the first tip after a restart
//! contributes `d = 0`). The **averaged displacement** is their sum divided by
//! `N` (always `N`, so right after a restart it ramps up), which is
//! `(p_t − p_{t−N}) / N` during continuous tracking. If its length is below
//! [`PointerConfig::dead_zone`] (camera px), the cursor does not move
//! ([`PointerStatus::Still`]) and that displacement is dropped; otherwise the
//! cursor moves by the averaged displacement times the gain:
//!
//! ```text
//! Δpage = gain · accel(speed) · scale · (±avg_dx, avg_dy),   scale = (pageWidth − 1) / region.width
//! ```
//!
//! (`−` on x when mirrored). `gain` is dimensionless: with `gain = 1` a sweep
//! across the valid region's width moves the cursor exactly across the page,
//! whatever the page size, and the same scale is used on both axes so that a
//! circle stays a circle. A step of `S` camera px is therefore spread over `N`
//! updates, `gain · scale · S / N` each (if `S / N` clears the dead zone): the
//! cursor finishes the step `N − 1` updates after the one that saw it. The
//! dead zone is a per-frame displacement, as in the thesis; it is there to
//! swallow tracker jitter, whose size does not depend on the frame rate, but it
//! also swallows motion slower than `dead_zone` px per frame.
//!
//! `accel` is 1 unless [`PointerConfig::acceleration`] is set; `speed` is the
//! length of the summed displacements over the summed elapsed times of the
//! same `N` updates, in camera px per second.
//!
//! # Absolute mapping (`Mapping::Absolute`)
//!
//! The mean of the last (up to) `N` tip positions inside the region is mapped
//! linearly from the region onto the page: the region's top-left corner goes
//! to `(0, 0)` (to `(pageWidth − 1, 0)` mirrored), its bottom-right corner to
//! `(pageWidth − 1, pageHeight − 1)` (`(0, pageHeight − 1)` mirrored). The dead
//! zone acts as hysteresis: the cursor only moves when that mean is at least
//! `dead_zone` camera px from the mean that last moved it. Acceleration does
//! not apply.
//!
//! # Cost
//!
//! The history holds `N` samples in a buffer allocated by [`Pointer::new`]
//! (and by [`Pointer::set_config`] when `N` changes); [`Pointer::update`]
//! never allocates and does `O(N)` arithmetic.
//!
//! # Where each concern lives
//!
//! | file | holds |
//! |---|---|
//! | `pointer.rs` | [`Pointer`]: one update as the steps above (time, tip, smoothing, valid region, mapping, dwell) |
//! | `pointer_config.rs` | [`PointerConfig`] and its checks |
//! | `pointer_state.rs` | [`PointerState`], [`PointerStatus`]: what an update reports |
//! | `history.rs` | the last `N` tips (smoothed and as observed) and displacements: averaged displacement, mean tip, mean observed tip (dwell), speed |
//! | `one_euro_filter.rs` | [`OneEuroFilter`], [`OneEuroConfig`] |
//! | `acceleration.rs` | [`AccelerationConfig`]: the gain factor at a speed |
//! | `click_window.rs`, `click_action.rs`, `click_gesture.rs` | [`ClickWindow`]: which gesture a dwell makes (click, double click, right click, drag, scroll), as chosen in an on-screen click window |
//! | `autoscroll.rs` | [`Autoscroll`], [`AutoscrollConfig`]: scrolling with one marker (the click window's scroll), and the scroll zones at the viewport's edges |
//! | `dwell.rs` | [`DwellConfig`] and the dwell bookkeeping (anchor, dwell time, arming, cooldown) |
//! | `mapping.rs`, `region.rs` | [`Mapping`], [`Region`] |
//! | `gestures.rs` | [`Gestures`]: pinch, click, drag and scroll from two markers, driving a [`Pointer`] (its rules) |
//! | `gesture_config.rs` | [`GestureConfig`], [`ClickSource`] and their checks |
//! | `gesture_state.rs` | [`HandTips`] (what the gestures take), [`GestureState`], [`GesturePhase`] (what they report) |
//! | `pinch.rs` | the pinch state with hysteresis |
//! | `gestures_tests.rs` | the gestures' tests on constructed sequences |
//! | `switch.rs` | [`Switch`]: which key and gamepad button presses click (the switch, a foot pedal) |
//! | `check.rs` | the checks that name a bad setting as JavaScript spells it |

mod acceleration;
mod autoscroll;
mod check;
mod click_action;
mod click_gesture;
mod click_window;
mod dwell;
mod dwell_site;
mod gesture_config;
mod gesture_state;
mod gestures;
#[cfg(test)]
mod gestures_tests;
mod history;
mod mapping;
mod one_euro_filter;
mod pinch;
// The module holding `Pointer` is named after it, like its siblings.
#[allow(clippy::module_inception)]
mod pointer;
mod pointer_config;
mod pointer_state;
mod region;
mod switch;
#[cfg(test)]
mod test_support;

pub use acceleration::AccelerationConfig;
pub use autoscroll::{Autoscroll, AutoscrollConfig, MAX_SCROLL_STEP_MS};
pub use click_action::ClickAction;
pub use click_gesture::ClickGesture;
pub use click_window::ClickWindow;
pub use dwell::DwellConfig;
pub use dwell_site::DwellSite;
pub use gesture_config::{ClickSource, GestureConfig};
pub use gesture_state::{GesturePhase, GestureState, HandTips};
pub use gestures::Gestures;
pub use mapping::Mapping;
pub use one_euro_filter::{OneEuroConfig, OneEuroFilter};
pub use pointer::{MAX_FRAME_GAP_MS, Pointer};
pub use pointer_config::{MAX_AVERAGE_FRAMES, MAX_PAGE_SIZE, PointerConfig};
pub use pointer_state::{PointerState, PointerStatus};
pub use region::Region;
pub use switch::{
    MAX_DEBOUNCE_MS, MAX_GAMEPADS, MAX_SWITCH_KEYS, Switch, SwitchConfig, SwitchError, SwitchKeys,
    SwitchPress,
};

/// The length of `v`, by libm's `hypot` (the same on every target; glam's
/// `length` squares, which rounds differently and overflows sooner).
fn length(v: glam::DVec2) -> f64 {
    libm::hypot(v.x, v.y)
}
