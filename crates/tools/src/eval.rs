//! Accuracy and cost of the trackers on the synthetic scenes, whose truth is
//! exact: what `finger-mouse eval` prints, what the accuracy tests assert,
//! and what docs/results.md's tables come from.
//!
//! Error is the pixel distance between the estimated window centre and the
//! true centroid of the tape, over the frames in which the tape is in view
//! ([`Scene::truth`] is `Some`), frame 0 (the hand-drawn first window)
//! excluded. The held-out scenes of [`finger_mouse_scenes::Split`] go
//! through [`evaluate_with`], one [`finger_mouse_scenes::SplitCase`] at a
//! time (`finger-mouse eval --split`). A frame counts as *off* when its error exceeds 10 px, the
//! tape's own half-width plus a margin: the window no longer holds the tip.
//! A *recovery event* is a re-entry after the tape was out of view, or a jump
//! of the truth by more than 20 px between two frames; recovery takes the
//! number of frames from the event until the error is ≤ 5 px.
//!
//! Time is measured around [`Tracker::track`] only, with [`std::time::Instant`]:
//! native only.

use finger_mouse::error::Error;
use finger_mouse::frame::{Frame, Rect};
use finger_mouse::tracking::tracker::{Estimate, Tracker, TrackerConfig};
use finger_mouse_scenes::Scene;
use std::time::Instant;

pub mod facing;
pub mod hand;

/// Error above which a frame is off the tip, px.
pub const OFF_PX: f32 = 10.0;
/// Error within which a tracker counts as back on the tip, px.
pub const RECOVERED_PX: f32 = 5.0;
/// Truth step between two frames that counts as a jump, px.
pub const JUMP_PX: f32 = 20.0;

/// One tracker's run over one scene.
#[derive(Debug, Clone, Default)]
pub struct Run {
    /// Error per frame with the tape in view (frame 0 excluded).
    pub errors: Vec<f32>,
    /// Frames with the tape in view that the tracker reported lost.
    pub lost_while_visible: usize,
    /// Frames with the tape out of view.
    pub hidden: usize,
    /// Of those, frames the tracker reported lost.
    pub lost_while_hidden: usize,
    /// Frames to recover per recovery event (`None`: not within the clip).
    pub recoveries: Vec<Option<u32>>,
    /// Frames whose estimate lay inside the scene's distractor box.
    pub on_distractor: usize,
    /// Total time inside `track`, seconds.
    pub seconds: f64,
    /// Frames tracked.
    pub frames: usize,
}

/// Runs of several configurations over one scene, rendering each frame once
/// and giving it to every tracker. Each configuration's seed is replaced by
/// `seed` (so one scene seed, one filter seed).
///
/// # Errors
///
/// A configuration the tracker rejects, or a scene whose initial box does
/// not lie inside its frames.
pub fn run_scene(scene: &Scene, configs: &[TrackerConfig], seed: u64) -> Result<Vec<Run>, Error> {
    let (w, h) = (scene.width(), scene.height());
    let mut rgba = vec![0u8; (w * h * 4) as usize];
    scene.render_mut(0, &mut rgba)?;
    let first = Frame::new(&rgba, w, h)?;
    let mut trackers = configs
        .iter()
        .map(|c| Tracker::new(&first, scene.initial_box(), TrackerConfig { seed, ..*c }))
        .collect::<Result<Vec<_>, _>>()?;
    let mut runs = vec![Run::default(); configs.len()];
    let mut pending: Vec<Option<u32>> = vec![None; configs.len()];
    let mut events = RecoveryEvents::new(scene.truth(0));
    for i in 1..scene.len() {
        scene.render_mut(i, &mut rgba)?;
        let frame = Frame::new(&rgba, w, h)?;
        let truth = scene.truth(i);
        let event = events.next(truth);
        for ((tracker, run), pend) in trackers.iter_mut().zip(&mut runs).zip(&mut pending) {
            let t0 = Instant::now();
            let e = tracker.track(&frame)?;
            run.seconds += t0.elapsed().as_secs_f64();
            run.record(&e, truth, scene.distractor_box(), event, pend);
        }
    }
    for (run, pend) in runs.iter_mut().zip(pending) {
        if pend.is_some() {
            run.recoveries.push(None);
        }
    }
    Ok(runs)
}

/// Finds the recovery events of a scene from its truth, frame by frame: a
/// re-entry of the tape, or a jump of more than [`JUMP_PX`] after a step of
/// less than a quarter of that (so that one fast stretch is one event).
/// The first step after a re-entry is no jump: the step into the re-entry
/// is unknown, and a tip that comes back moving would otherwise start a
/// second event on the next frame, counting the re-entry as never
/// recovered whenever its first frame was not already within
/// [`RECOVERED_PX`].
struct RecoveryEvents {
    /// The previous frame's truth.
    truth: Option<(f32, f32)>,
    /// The truth's step into the previous frame, px (0 when out of view,
    /// infinite into a re-entry: unknown).
    step: f32,
}

impl RecoveryEvents {
    /// Starts at frame 0's truth.
    fn new(truth: Option<(f32, f32)>) -> Self {
        RecoveryEvents { truth, step: 0.0 }
    }

    /// Whether the next frame, with `truth`, starts a recovery event.
    fn next(&mut self, truth: Option<(f32, f32)>) -> bool {
        let step = match (self.truth, truth) {
            (Some(a), Some(b)) => (a.0 - b.0).hypot(a.1 - b.1),
            _ => 0.0,
        };
        let event = match (self.truth, truth) {
            (None, Some(_)) => true,
            (Some(_), Some(_)) => step > JUMP_PX && self.step < JUMP_PX / 4.0,
            _ => false,
        };
        self.step = if self.truth.is_none() && truth.is_some() {
            f32::INFINITY
        } else {
            step
        };
        self.truth = truth;
        event
    }
}

impl Run {
    /// Scores one frame's estimate `e` against the frame's `truth`: the
    /// error, lost reports, the distractor, and the recovery pending since
    /// the last event (`pending`: frames so far, `None` when recovered),
    /// which an `event` in this frame restarts.
    fn record(
        &mut self,
        e: &Estimate,
        truth: Option<(f32, f32)>,
        distractor: Option<Rect>,
        event: bool,
        pending: &mut Option<u32>,
    ) {
        self.frames += 1;
        if let Some(d) = distractor {
            let (dx, dy) = (e.x - d.x as f32, e.y - d.y as f32);
            if dx >= 0.0 && dy >= 0.0 && dx < d.width as f32 && dy < d.height as f32 {
                self.on_distractor += 1;
            }
        }
        if event {
            if pending.is_some() {
                self.recoveries.push(None);
            }
            *pending = Some(0);
        }
        let Some((tx, ty)) = truth else {
            self.hidden += 1;
            if e.lost {
                self.lost_while_hidden += 1;
            }
            return;
        };
        let err = (e.x - tx).hypot(e.y - ty);
        self.errors.push(err);
        if e.lost {
            self.lost_while_visible += 1;
        }
        if let Some(k) = *pending {
            if err <= RECOVERED_PX && !e.lost {
                self.recoveries.push(Some(k));
                *pending = None;
            } else {
                *pending = Some(k + 1);
            }
        }
    }
}

/// Statistics over several runs of one configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Summary {
    /// Mean error, px.
    pub mean: f32,
    /// Median error, px.
    pub median: f32,
    /// 90th percentile of the error, px.
    pub p90: f32,
    /// Percent of visible frames with error > [`OFF_PX`].
    pub off_percent: f32,
    /// Percent of visible frames reported lost.
    pub lost_visible_percent: f32,
    /// Percent of hidden frames reported lost (NaN when none is hidden).
    pub lost_hidden_percent: f32,
    /// Mean frames to recover over the events that recovered (NaN: none).
    pub recovery_frames: f32,
    /// Most frames any recovered event took (NaN: none).
    pub recovery_worst: f32,
    /// Recovery events that never recovered.
    pub never_recovered: usize,
    /// All recovery events.
    pub events: usize,
    /// Frames with the estimate on the distractor.
    pub on_distractor: usize,
    /// Mean time per frame inside `track`, µs.
    pub us_per_frame: f64,
    /// Runs summarised.
    pub runs: usize,
}

impl Summary {
    /// `"mean / % off"`, the cell of docs/results.md's split tables.
    pub fn mean_and_off(&self) -> String {
        format!("{:.2} / {:.1}", self.mean, self.off_percent)
    }
}

/// One configuration on each of several named scenes: a summary per scene.
///
/// # Errors
///
/// As [`evaluate`].
pub fn across(
    scenes: &[&str],
    config: TrackerConfig,
    seeds: &[u64],
) -> Result<Vec<Summary>, Error> {
    scenes
        .iter()
        .map(|s| Ok(evaluate(s, &[config], seeds)?[0]))
        .collect()
}

/// Pools runs into one summary.
pub fn summarize(runs: &[Run]) -> Summary {
    let mut all: Vec<f32> = runs.iter().flat_map(|r| r.errors.iter().copied()).collect();
    all.sort_by(f32::total_cmp);
    let n = all.len().max(1) as f32;
    let q = |p: f32| -> f32 {
        if all.is_empty() {
            f32::NAN
        } else {
            all[((p * (all.len() - 1) as f32).round() as usize).min(all.len() - 1)]
        }
    };
    let visible: usize = runs.iter().map(|r| r.errors.len()).sum();
    let hidden: usize = runs.iter().map(|r| r.hidden).sum();
    let rec: Vec<u32> = runs
        .iter()
        .flat_map(|r| r.recoveries.iter().flatten().copied())
        .collect();
    let events: usize = runs.iter().map(|r| r.recoveries.len()).sum();
    let frames: usize = runs.iter().map(|r| r.frames).sum();
    let seconds: f64 = runs.iter().map(|r| r.seconds).sum();
    Summary {
        mean: all.iter().sum::<f32>() / n,
        median: q(0.5),
        p90: q(0.9),
        off_percent: 100.0 * all.iter().filter(|&&e| e > OFF_PX).count() as f32 / n,
        lost_visible_percent: 100.0
            * runs.iter().map(|r| r.lost_while_visible).sum::<usize>() as f32
            / visible.max(1) as f32,
        lost_hidden_percent: if hidden == 0 {
            f32::NAN
        } else {
            100.0 * runs.iter().map(|r| r.lost_while_hidden).sum::<usize>() as f32 / hidden as f32
        },
        recovery_frames: if rec.is_empty() {
            f32::NAN
        } else {
            rec.iter().sum::<u32>() as f32 / rec.len() as f32
        },
        recovery_worst: rec.iter().max().map_or(f32::NAN, |&m| m as f32),
        never_recovered: events - rec.len(),
        events,
        on_distractor: runs.iter().map(|r| r.on_distractor).sum(),
        us_per_frame: if frames == 0 {
            0.0
        } else {
            seconds * 1e6 / frames as f64
        },
        runs: runs.len(),
    }
}

/// Runs every configuration on the named scene for each seed and summarises
/// each configuration over the seeds.
///
/// # Errors
///
/// An unknown scene name, or as [`run_scene`].
pub fn evaluate(
    scene: &str,
    configs: &[TrackerConfig],
    seeds: &[u64],
) -> Result<Vec<Summary>, Error> {
    evaluate_with(|seed| Scene::named(scene, seed), configs, seeds)
}

/// [`evaluate`] on scenes made by `scene(seed)`, e.g. a named scene with
/// another [`finger_mouse_scenes::SceneConfig`].
///
/// # Errors
///
/// The first error of `scene`, or as [`run_scene`].
pub fn evaluate_with(
    scene: impl Fn(u64) -> Result<Scene, Error>,
    configs: &[TrackerConfig],
    seeds: &[u64],
) -> Result<Vec<Summary>, Error> {
    let mut per_config: Vec<Vec<Run>> = vec![Vec::new(); configs.len()];
    for &seed in seeds {
        let s = scene(seed)?;
        for (acc, run) in per_config.iter_mut().zip(run_scene(&s, configs, seed)?) {
            acc.push(run);
        }
    }
    Ok(per_config.iter().map(|r| summarize(r)).collect())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_re_entry_is_one_event_and_a_jump_from_rest_another() {
        let mut e = RecoveryEvents::new(Some((10.0, 10.0)));
        // Resting, then out of view, then back moving 25 px a frame.
        assert!(!e.next(Some((10.0, 10.0))));
        assert!(!e.next(None));
        assert!(e.next(Some((50.0, 10.0))));
        assert!(
            !e.next(Some((75.0, 10.0))),
            "the step after a re-entry is no jump"
        );
        assert!(!e.next(Some((100.0, 10.0))));
        // At rest, then a jump of 30 px: an event; moving on fast: none.
        assert!(!e.next(Some((100.0, 10.0))));
        assert!(e.next(Some((130.0, 10.0))));
        assert!(!e.next(Some((160.0, 10.0))));
    }
}
