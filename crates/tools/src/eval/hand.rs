//! Accuracy and cost of the [`HandTracker`] on the two-marker scenes
//! ([`HandScene`]): both tips scored as [`super`] scores one, and the
//! frames on which a tip took the other's place (a swap).
//!
//! Each tip's error is taken over the frames in which its tape is seen
//! (its truth is `Some`: in view and not covered by the other digit),
//! frame 0 excluded; a tip's estimate counts from the frame the thumb is
//! found (before that it has none, and its visible frames count as lost).
//! A tip's *recovery events* are its tape's reappearances (after a
//! marker hid the other, or a re-entry) and jumps, as for one marker. A
//! *swap* is a frame on which a tip reported seen (not lost) lies within
//! half a tape width of the other tip and more than a tape width from its
//! own.

use super::{RecoveryEvents, Run, Summary, summarize};
use finger_mouse::error::Error;
use finger_mouse::frame::Frame;
use finger_mouse::tracking::tracker::Estimate;
use finger_mouse::{HandConfig, HandTracker};
use finger_mouse_scenes::HandScene;
use std::time::Instant;

/// One run of the hand tracker over one two-marker scene.
#[derive(Debug, Clone, Default)]
pub struct HandRun {
    /// The index tip's run (the time inside `HandTracker::track` is here).
    pub index: Run,
    /// The thumb tip's run; its distractor is the scene's look-alike.
    pub thumb: Run,
    /// Frames on which either tip sat on the other's.
    pub swaps: usize,
}

/// Where the thumb starts from.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ThumbStart {
    /// From the scene's thumb box in frame 0.
    Box,
    /// Found by its colour ([`HandConfig::thumb_color`]).
    Found,
}

/// Runs the hand tracker over `scene` with both filters' seeds derived
/// from `seed`.
///
/// # Errors
///
/// A configuration the tracker rejects, or a scene whose boxes do not lie
/// inside its frames.
pub fn run_hand_scene(
    scene: &HandScene,
    config: HandConfig,
    seed: u64,
    start: ThumbStart,
) -> Result<HandRun, Error> {
    let (w, h) = (scene.width(), scene.height());
    let mut rgba = vec![0u8; (w * h * 4) as usize];
    scene.render_mut(0, &mut rgba)?;
    let first = Frame::new(&rgba, w, h)?;
    let config = HandConfig {
        index: finger_mouse::TrackerConfig {
            seed,
            ..config.index
        },
        thumb: finger_mouse::TrackerConfig {
            seed: seed ^ config.thumb.seed,
            ..config.thumb
        },
        ..config
    };
    let thumb_box = (start == ThumbStart::Box).then(|| scene.thumb_box());
    let mut hand = HandTracker::new(&first, scene.initial_box(), thumb_box, config)?;
    let mut run = HandRun::default();
    let mut pending = [None, None];
    let mut events = [
        RecoveryEvents::new(scene.index_truth(0)),
        RecoveryEvents::new(scene.thumb_truth(0)),
    ];
    let tape = scene.tape_size();
    for i in 1..scene.len() {
        scene.render_mut(i, &mut rgba)?;
        let frame = Frame::new(&rgba, w, h)?;
        let t0 = Instant::now();
        let e = hand.track(&frame)?;
        run.index.seconds += t0.elapsed().as_secs_f64();
        let truths = [scene.index_truth(i), scene.thumb_truth(i)];
        let tips = [scene.index_tip(i), scene.thumb_tip(i)].map(|t| t.unwrap_or_default());
        let estimates = [Some(e.index), e.thumb];
        for k in 0..2 {
            let event = events[k].next(truths[k]);
            let tip_run = if k == 0 {
                &mut run.index
            } else {
                &mut run.thumb
            };
            let distractor = if k == 1 { scene.lookalike_box() } else { None };
            let est = estimates[k].unwrap_or(unseen(tips[1 - k]));
            tip_run.record(&est, truths[k], distractor, event, &mut pending[k]);
            if !est.lost && swapped(&est, tips[k], tips[1 - k], tape) {
                run.swaps += 1;
            }
        }
    }
    for (r, p) in [&mut run.index, &mut run.thumb].into_iter().zip(pending) {
        if p.is_some() {
            r.recoveries.push(None);
        }
    }
    Ok(run)
}

/// The "estimate" of a tip not found yet: lost, at `at`.
pub(super) fn unseen(at: (f32, f32)) -> Estimate {
    Estimate {
        x: at.0,
        y: at.1,
        vx: 0.0,
        vy: 0.0,
        confidence: 0.0,
        n_eff: 0.0,
        lost: true,
        reacquired: false,
    }
}

/// Whether `e` sits on `other` (within half a tape) and off `own` (by
/// more than a tape).
fn swapped(e: &Estimate, own: (f32, f32), other: (f32, f32), tape: f32) -> bool {
    let d = |p: (f32, f32)| (e.x - p.0).hypot(e.y - p.1);
    d(other) < 0.5 * tape && d(own) > tape
}

/// Statistics over several runs of the hand tracker on one scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HandSummary {
    /// The index tip's.
    pub index: Summary,
    /// The thumb tip's.
    pub thumb: Summary,
    /// Swaps over all runs.
    pub swaps: usize,
    /// Frames over all runs.
    pub frames: usize,
}

/// Runs the hand tracker on the scenes made by `scene(seed)` for each seed
/// and summarises over the seeds.
///
/// # Errors
///
/// The first error of `scene`, or as [`run_hand_scene`].
pub fn evaluate_hand(
    scene: impl Fn(u64) -> Result<HandScene, Error>,
    config: HandConfig,
    seeds: &[u64],
    start: ThumbStart,
) -> Result<HandSummary, Error> {
    let mut runs = Vec::new();
    for &seed in seeds {
        runs.push(run_hand_scene(&scene(seed)?, config, seed, start)?);
    }
    let index: Vec<Run> = runs.iter().map(|r| r.index.clone()).collect();
    let thumb: Vec<Run> = runs.iter().map(|r| r.thumb.clone()).collect();
    Ok(HandSummary {
        index: summarize(&index),
        thumb: summarize(&thumb),
        swaps: runs.iter().map(|r| r.swaps).sum(),
        frames: runs.iter().map(|r| r.index.frames).sum(),
    })
}
