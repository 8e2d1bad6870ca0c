//! The gesture evaluation: whether the pinch gestures press, click, drag and
//! scroll when the script does and only then, on the two-marker tracker's
//! output. What `finger-mouse eval-gestures` prints and
//! `tests/gestures.rs` asserts.
//!
//! # Inputs
//!
//! Each case is a two-marker scene ([`HandScene`]) of one side of the
//! held-out split ([`Split::hand_cases`]: every scene at 352×240, 640×480
//! and 1280×720; tune and report have their own seeds and families), run
//! through the default [`HandTracker`] from the scene's own boxes in frame
//! 0, then through [`Gestures`] driving a default [`Pointer`] for that
//! camera and a 1280×720 page, at `t = frame · 1000 / fps` ms. The truth is
//! the scene's gesture script: [`HandScene::presses`] (pinched from `first`
//! through `last`), [`HandScene::scroll_dy`] and the tips.
//!
//! # Metrics (see [`score`] for the exact rules)
//!
//! * **Pinches detected / missed**: a scripted pinch is detected when a
//!   detected pinch starts within it (or up to [`MATCH_FRAMES`] before it
//!   or after its start); otherwise missed.
//! * **False presses per minute of ordinary motion**: detected pinches that
//!   match no scripted one, over the minutes the script does not pinch.
//! * **Press and release latency**, frames: detected start minus scripted
//!   start, and detected end minus scripted end, over detected pinches.
//! * **Drift during a pinch**, page px: for a scripted pinch that neither
//!   drags nor scrolls (a click), the largest distance of the cursor, from
//!   the frame the markers start closing until the pinch's end, from where
//!   it was at that frame (where the user aimed).
//! * **Drags completed within 10 page px**: a scripted drag (the index moves
//!   at least one tape width while pinched, no scroll) is completed when the
//!   button went down and up once within it and the cursor moved between the
//!   two by the mapped scripted motion within [`DRAG_TOLERANCE`] page px
//!   (the end kept on the page, as the cursor is: a drag towards the edge
//!   stops there).
//! * **Scroll distance error**: over each scripted scroll, the wheel's
//!   total minus the mapped scripted total, page px.
//! * **False scrolls during drags, false drags during clicks and scrolls**
//!   (the button held down where the script clicks or scrolls): what
//!   justifies the scroll gesture (a pinch held still, then moved up or
//!   down), and whether a tight pinch, one marker sliding behind the
//!   other, stays a click.

mod score;

pub use score::{DRAG_TOLERANCE, MATCH_FRAMES, Tally, detected, score};

use finger_mouse::pointer::{
    GestureConfig, GestureState, Gestures, HandTips, Pointer, PointerConfig,
};
use finger_mouse::{Error, Frame, HandConfig, HandEstimate, HandTracker};
use finger_mouse_scenes::{HandScene, Split};

/// Page size of the evaluation, CSS px.
pub const PAGE: (f32, f32) = (1280.0, 720.0);

/// One frame of a run: what the gestures reported.
#[derive(Debug, Clone, Copy)]
pub struct RunFrame {
    /// The gestures' state (the cursor in `pointer`).
    pub state: GestureState,
    /// Whether the thumb was seen.
    pub thumb_seen: bool,
}

/// A scene run through the tracker, the pointer and the gestures.
#[derive(Debug, Clone)]
pub struct Run {
    /// Every frame's state, frame 0 first.
    pub frames: Vec<RunFrame>,
    /// The pointer's page px per camera px.
    pub pixel_gain: f32,
}

/// The tips of a two-marker estimate, as the gestures take them: a lost
/// marker is `None`.
pub fn hand_tips(e: &HandEstimate) -> HandTips {
    HandTips {
        index: (!e.index.lost).then_some((e.index.x, e.index.y)),
        thumb: e.thumb.filter(|t| !t.lost).map(|t| (t.x, t.y)),
        index_size: e.index_size,
        thumb_size: e.thumb_size,
    }
}

/// Runs `scene` through the default tracker, a default pointer on a
/// 1280×720 page and gestures with `config`: [`track`], then
/// [`run_tips`].
///
/// # Errors
///
/// A frame that cannot be rendered or tracked, or a bad `config`.
pub fn run(scene: &HandScene, config: GestureConfig) -> Result<Run, Error> {
    run_tips(scene, &track(scene)?, config)
}

/// The default [`HandTracker`]'s tips on every frame of `scene`, started
/// from the scene's own boxes in frame 0 (what the gestures take; the
/// tracker is deterministic, so a sweep of gesture settings can track
/// once).
///
/// # Errors
///
/// A frame that cannot be rendered or tracked.
pub fn track(scene: &HandScene) -> Result<Vec<HandTips>, Error> {
    let (w, h) = (scene.width(), scene.height());
    let mut rgba = vec![0u8; w as usize * h as usize * 4];
    scene.render_mut(0, &mut rgba)?;
    let mut tracker = HandTracker::new(
        &Frame::new(&rgba, w, h)?,
        scene.initial_box(),
        Some(scene.thumb_box()),
        HandConfig::default(),
    )?;
    let mut tips = Vec::with_capacity(scene.len());
    for i in 0..scene.len() {
        let e = if i == 0 {
            tracker.last()
        } else {
            scene.render_mut(i, &mut rgba)?;
            tracker.track(&Frame::new(&rgba, w, h)?)?
        };
        tips.push(hand_tips(&e));
    }
    Ok(tips)
}

/// The gestures with `config` on `tips` (one per frame of `scene`, as
/// [`track`] gives them), driving a default pointer for `scene`'s camera
/// and a 1280×720 page, at `t = frame · 1000 / fps` ms.
///
/// # Errors
///
/// A bad `config`.
pub fn run_tips(scene: &HandScene, tips: &[HandTips], config: GestureConfig) -> Result<Run, Error> {
    let mut pointer = Pointer::new(PointerConfig::new(
        scene.width(),
        scene.height(),
        PAGE.0,
        PAGE.1,
    ))?;
    let mut gestures = Gestures::new(config)?;
    let dt = 1000.0 / scene.fps() as f64;
    let frames = tips
        .iter()
        .enumerate()
        .map(|(i, &tips)| RunFrame {
            state: gestures.update(&mut pointer, tips, i as f64 * dt),
            thumb_seen: tips.thumb.is_some(),
        })
        .collect();
    Ok(Run {
        frames,
        pixel_gain: pointer.pixel_gain(),
    })
}

/// One case of a side: a scene at one size, scored over seeds.
#[derive(Debug, Clone)]
pub struct CaseReport {
    /// `family/look@WxH`.
    pub label: String,
    /// The scene's family (`click`, `drag`, …).
    pub family: String,
    /// The scores, pooled over the seeds.
    pub tally: Tally,
}

/// Every case of `split` over its first `seeds` seeds, with `config`.
///
/// # Errors
///
/// As [`run`].
pub fn evaluate(split: Split, seeds: u64, config: GestureConfig) -> Result<Vec<CaseReport>, Error> {
    let mut out = Vec::new();
    for case in split.hand_cases() {
        let mut tally = Tally::default();
        for seed in split.seeds().take(seeds as usize) {
            let scene = case.hand_scene(seed)?;
            let run = run(&scene, config)?;
            tally.add(&score(&scene, &run));
        }
        out.push(CaseReport {
            label: case.label(),
            family: case.scene.split('/').next().unwrap_or("").to_string(),
            tally,
        });
    }
    Ok(out)
}
