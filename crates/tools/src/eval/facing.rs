//! The tracker on the facing scenes ([`Split::facing_cases`]): started as
//! the page's `init=auto` starts it (from [`MarkerFinder::find`]) and from
//! the truth box as the desk evaluation does, both on the same frames, and
//! scored as [`super`] scores a run, with what the tables need
//! besides: the frames to recover after a loss, what the estimate sat on
//! while it was off the tape ([`Label`]), and where the finder started in
//! frame 0 (its distance from the truth and the label under it).
//!
//! A *loss* is a frame on which the tape is in view and the estimate is
//! more than [`OFF_PX`] off or reported lost, after a frame that was
//! neither; it is *recovered* on the first frame within [`RECOVERED_PX`]
//! and not reported lost, and takes the frames from the loss to that one.
//! Before the finder-started tracker starts (the finder found no marker
//! yet), its frames count as lost.
//!
//! [`Split::facing_cases`]: finger_mouse_scenes::Split::facing_cases

use super::hand::unseen;
use super::{OFF_PX, RECOVERED_PX, RecoveryEvents, Run, Summary, summarize};
use finger_mouse::error::Error;
use finger_mouse::frame::Frame;
use finger_mouse::tracking::marker_finder::{MarkerColor, MarkerFinder};
use finger_mouse::tracking::tracker::{Estimate, Tracker, TrackerConfig};
use finger_mouse_scenes::{Label, Scene};
use std::time::Instant;

/// Where the marker finder started a tracker.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FinderStart {
    /// The first frame it found a marker in (`None`: in no frame).
    pub frame: Option<usize>,
    /// What the scene shows under the found window's centre.
    pub label: Option<Label>,
    /// The window's centre's distance from the truth then, px (NaN when
    /// the tape was out of view or nothing was found).
    pub distance: f32,
}

/// One start's run with the facing evaluation's extras.
#[derive(Debug, Clone, Default)]
pub struct StartRun {
    /// The desk evaluation's tally.
    pub run: Run,
    /// Frames to recover per loss (`None`: not within the clip).
    pub losses: Vec<Option<u32>>,
    /// Per label ([`Label::index`]), the frames off the tape whose
    /// estimate lay on it.
    pub off_on: [usize; Label::ALL.len()],
}

/// Both starts' runs over one scene.
#[derive(Debug, Clone)]
pub struct FacingRun {
    /// Started from the scene's initial box (the truth).
    pub from_box: StartRun,
    /// Started from the marker finder, as the page's `init=auto`.
    pub from_finder: StartRun,
    /// Where the finder started.
    pub start: FinderStart,
}

/// The loss state of a run, frame by frame.
#[derive(Debug, Clone, Copy, Default)]
struct Losses {
    /// Frames since the loss under way, if one is.
    pending: Option<u32>,
}

impl Losses {
    /// Scores a visible frame: `bad` (off or lost), `back` (within
    /// [`RECOVERED_PX`] and not lost).
    fn step(&mut self, bad: bool, back: bool, out: &mut Vec<Option<u32>>) {
        match self.pending {
            None if bad => self.pending = Some(1),
            None => {}
            Some(k) if back => {
                out.push(Some(k));
                self.pending = None;
            }
            Some(k) => self.pending = Some(k + 1),
        }
    }

    fn finish(self, out: &mut Vec<Option<u32>>) {
        if self.pending.is_some() {
            out.push(None);
        }
    }
}

impl StartRun {
    /// Scores frame `i`'s estimate `e` (or none yet: lost) against `truth`.
    #[allow(clippy::too_many_arguments)]
    fn record(
        &mut self,
        scene: &Scene,
        i: usize,
        e: Option<&Estimate>,
        truth: Option<(f32, f32)>,
        event: bool,
        pending: &mut Option<u32>,
        losses: &mut Losses,
    ) {
        let est = e.copied().unwrap_or(unseen((f32::NAN, f32::NAN)));
        let Some((tx, ty)) = truth else {
            self.run
                .record(&est, truth, scene.distractor_box(), event, pending);
            return;
        };
        if e.is_none() {
            // Not started: lost, and no error to score.
            self.run.frames += 1;
            self.run.lost_while_visible += 1;
            if event {
                if pending.is_some() {
                    self.run.recoveries.push(None);
                }
                *pending = Some(0);
            }
            if let Some(k) = *pending {
                *pending = Some(k + 1);
            }
            losses.step(true, false, &mut self.losses);
            return;
        }
        self.run
            .record(&est, truth, scene.distractor_box(), event, pending);
        let err = (est.x - tx).hypot(est.y - ty);
        if err > OFF_PX {
            self.off_on[scene.label_at(i, est.x, est.y).index()] += 1;
        }
        losses.step(
            err > OFF_PX || est.lost,
            err <= RECOVERED_PX && !est.lost,
            &mut self.losses,
        );
    }
}

/// Runs the tracker of `config` (its seed replaced by `seed`) over `scene`
/// from both starts, each frame rendered once.
///
/// # Errors
///
/// A configuration the tracker rejects, a window off the frame, or a
/// scene's rendering error.
pub fn run_facing_scene(
    scene: &Scene,
    config: TrackerConfig,
    seed: u64,
) -> Result<FacingRun, Error> {
    run_facing_frames(scene, config, seed, |i, rgba| scene.render_mut(i, rgba))
}

/// [`run_facing_scene`] on frames from `render(i, rgba)` (the scene's own
/// frames, or a cache of them: `crates/tools/examples/facing_default.rs`).
///
/// # Errors
///
/// As [`run_facing_scene`], and `render`'s.
pub fn run_facing_frames(
    scene: &Scene,
    config: TrackerConfig,
    seed: u64,
    mut render: impl FnMut(usize, &mut [u8]) -> Result<(), Error>,
) -> Result<FacingRun, Error> {
    let (w, h) = (scene.width(), scene.height());
    let config = TrackerConfig { seed, ..config };
    let mut rgba = vec![0u8; (w * h * 4) as usize];
    render(0, &mut rgba)?;
    let first = Frame::new(&rgba, w, h)?;
    let mut boxed = Tracker::new(&first, scene.initial_box(), config)?;
    let mut finder = MarkerFinder::new(w, h, MarkerColor::RED)?;
    let mut start = FinderStart {
        frame: None,
        label: None,
        distance: f32::NAN,
    };
    let mut found: Option<Tracker> = None;
    let mut try_find =
        |i: usize, frame: &Frame, start: &mut FinderStart| -> Result<Option<Tracker>, Error> {
            let Some(region) = finder.find(frame)? else {
                return Ok(None);
            };
            let (cx, cy) = region.window.center();
            let distance = scene
                .truth(i)
                .map_or(f32::NAN, |(x, y)| (cx - x).hypot(cy - y));
            *start = FinderStart {
                frame: Some(i),
                label: Some(scene.label_at(i, cx, cy)),
                distance,
            };
            Ok(Some(Tracker::new(frame, region.window, config)?))
        };
    found = found.or(try_find(0, &first, &mut start)?);
    let mut runs = [StartRun::default(), StartRun::default()];
    let mut pending = [None, None];
    let mut losses = [Losses::default(); 2];
    let mut events = RecoveryEvents::new(scene.truth(0));
    for i in 1..scene.len() {
        let (truth, event) = (scene.truth(i), events.next(scene.truth(i)));
        render(i, &mut rgba)?;
        let frame = Frame::new(&rgba, w, h)?;
        let t0 = Instant::now();
        let e = boxed.track(&frame)?;
        runs[0].run.seconds += t0.elapsed().as_secs_f64();
        runs[0].record(
            scene,
            i,
            Some(&e),
            truth,
            event,
            &mut pending[0],
            &mut losses[0],
        );
        let e = match found.as_mut() {
            Some(t) => {
                let t0 = Instant::now();
                let e = t.track(&frame)?;
                runs[1].run.seconds += t0.elapsed().as_secs_f64();
                Some(e)
            }
            None => {
                found = try_find(i, &frame, &mut start)?;
                None
            }
        };
        runs[1].record(
            scene,
            i,
            e.as_ref(),
            truth,
            event,
            &mut pending[1],
            &mut losses[1],
        );
    }
    for ((run, pend), loss) in runs.iter_mut().zip(pending).zip(losses) {
        if pend.is_some() {
            run.run.recoveries.push(None);
        }
        loss.finish(&mut run.losses);
    }
    let [from_box, from_finder] = runs;
    Ok(FacingRun {
        from_box,
        from_finder,
        start,
    })
}

/// A start's statistics over several runs.
#[derive(Debug, Clone, PartialEq)]
pub struct StartSummary {
    /// As the desk evaluation's.
    pub summary: Summary,
    /// Losses.
    pub losses: usize,
    /// Of them, the ones recovered within the clip.
    pub recovered: usize,
    /// Mean frames to recover, over the recovered (NaN: none).
    pub recovery_mean: f32,
    /// Most frames to recover (NaN: none).
    pub recovery_worst: f32,
    /// Per label, the frames off the tape whose estimate lay on it.
    pub off_on: [usize; Label::ALL.len()],
}

/// Statistics over several runs of one facing scene.
#[derive(Debug, Clone, PartialEq)]
pub struct FacingSummary {
    /// Started from the truth box.
    pub from_box: StartSummary,
    /// Started from the marker finder.
    pub from_finder: StartSummary,
    /// Where the finder started, per run.
    pub starts: Vec<FinderStart>,
}

fn summarize_starts(runs: &[&StartRun]) -> StartSummary {
    let plain: Vec<Run> = runs.iter().map(|r| r.run.clone()).collect();
    let all: Vec<Option<u32>> = runs.iter().flat_map(|r| r.losses.iter().copied()).collect();
    let done: Vec<u32> = all.iter().flatten().copied().collect();
    let mut off_on = [0usize; Label::ALL.len()];
    for r in runs {
        for (o, v) in off_on.iter_mut().zip(r.off_on) {
            *o += v;
        }
    }
    StartSummary {
        summary: summarize(&plain),
        losses: all.len(),
        recovered: done.len(),
        recovery_mean: if done.is_empty() {
            f32::NAN
        } else {
            done.iter().sum::<u32>() as f32 / done.len() as f32
        },
        recovery_worst: done.iter().max().map_or(f32::NAN, |&m| m as f32),
        off_on,
    }
}

/// Runs the tracker of `config` on the scenes made by `scene(seed)` for
/// each seed, and summarises over the seeds.
///
/// # Errors
///
/// The first error of `scene`, or as [`run_facing_scene`].
pub fn evaluate_facing(
    scene: impl Fn(u64) -> Result<Scene, Error>,
    config: TrackerConfig,
    seeds: &[u64],
) -> Result<FacingSummary, Error> {
    let mut runs = Vec::new();
    for &seed in seeds {
        runs.push(run_facing_scene(&scene(seed)?, config, seed)?);
    }
    Ok(summarize_facing(&runs))
}

/// The summary of one scene's runs, one per seed.
pub fn summarize_facing(runs: &[FacingRun]) -> FacingSummary {
    let boxed: Vec<&StartRun> = runs.iter().map(|r| &r.from_box).collect();
    let found: Vec<&StartRun> = runs.iter().map(|r| &r.from_finder).collect();
    FacingSummary {
        from_box: summarize_starts(&boxed),
        from_finder: summarize_starts(&found),
        starts: runs.iter().map(|r| r.start).collect(),
    }
}

impl StartSummary {
    /// `"mean / worst, never of all"` frames to recover after a loss, or
    /// `"–"` when there was none.
    pub fn recovery_cell(&self) -> String {
        if self.losses == 0 {
            return "–".to_string();
        }
        let never = self.losses - self.recovered;
        if self.recovered == 0 {
            return format!("never ({never} of {})", self.losses);
        }
        format!(
            "{:.1} / {:.0}, {never} of {} never",
            self.recovery_mean, self.recovery_worst, self.losses
        )
    }

    /// The labels the estimate sat on while off the tape, most first, as
    /// shares of the off frames (`"lips 62 %, clothes 30 %"`), the two
    /// largest; `"–"` when it never was off.
    pub fn off_cell(&self) -> String {
        let total: usize = self.off_on.iter().sum();
        if total == 0 {
            return "–".to_string();
        }
        let mut by: Vec<(Label, usize)> = Label::ALL
            .iter()
            .copied()
            .zip(self.off_on)
            .filter(|e| e.1 > 0)
            .collect();
        by.sort_by(|a, b| b.1.cmp(&a.1).then(a.0.cmp(&b.0)));
        by.iter()
            .take(2)
            .map(|(l, n)| format!("{l} {:.0} %", 100.0 * *n as f32 / total as f32))
            .collect::<Vec<_>>()
            .join(", ")
    }
}

/// Where the finder started, over the runs: each label with its count,
/// most first, and for the finds off the tape the farthest distance from
/// the truth (`"tape 9, lips 1 (31 px)"`); `none` for the runs in whose
/// frame 0 it found nothing, with the latest frame it first found one in.
pub fn starts_cell(starts: &[FinderStart]) -> String {
    let mut by: Vec<(Option<Label>, usize, f32)> = Vec::new();
    let mut latest = 0;
    for s in starts {
        let label = if s.frame == Some(0) { s.label } else { None };
        if s.frame != Some(0) {
            latest = latest.max(s.frame.unwrap_or(usize::MAX));
        }
        match by.iter_mut().find(|e| e.0 == label) {
            Some(e) => {
                e.1 += 1;
                e.2 = e.2.max(s.distance);
            }
            None => by.push((label, 1, s.distance)),
        }
    }
    by.sort_by(|a, b| {
        (b.1.cmp(&a.1))
            .then(a.0.is_none().cmp(&b.0.is_none()))
            .then(a.0.cmp(&b.0))
    });
    by.iter()
        .map(|&(label, n, d)| match label {
            Some(Label::Tape) => format!("tape {n}"),
            Some(l) if d.is_finite() => format!("{l} {n} ({d:.0} px)"),
            Some(l) => format!("{l} {n}"),
            None if latest == usize::MAX => format!("none {n} (never found)"),
            None => format!("none {n} (found by frame {latest})"),
        })
        .collect::<Vec<_>>()
        .join(", ")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_loss_lasts_until_the_estimate_is_back() {
        let (mut l, mut out) = (Losses::default(), Vec::new());
        for (bad, back) in [
            (false, true),
            (true, false),
            (true, false),
            (false, false),
            (false, true),
            (true, false),
        ] {
            l.step(bad, back, &mut out);
        }
        l.finish(&mut out);
        assert_eq!(out, vec![Some(3), None]);
    }

    #[test]
    fn cells_say_where_and_how_often() {
        let starts = [
            FinderStart {
                frame: Some(0),
                label: Some(Label::Tape),
                distance: 0.4,
            },
            FinderStart {
                frame: Some(0),
                label: Some(Label::Lips),
                distance: 31.2,
            },
            FinderStart {
                frame: Some(0),
                label: Some(Label::Tape),
                distance: 0.2,
            },
            FinderStart {
                frame: Some(7),
                label: Some(Label::Tape),
                distance: 0.3,
            },
        ];
        assert_eq!(
            starts_cell(&starts),
            "tape 2, lips 1 (31 px), none 1 (found by frame 7)"
        );
        let mut s = summarize_starts(&[]);
        assert_eq!(s.off_cell(), "–");
        s.off_on[Label::Lips.index()] = 6;
        s.off_on[Label::Clothes.index()] = 3;
        s.off_on[Label::Room.index()] = 1;
        assert_eq!(s.off_cell(), "lips 60 %, clothes 30 %");
    }
}
