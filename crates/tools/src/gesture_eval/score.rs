//! [`score`]: one run against its scene's gesture script, as a [`Tally`].

use super::{PAGE, Run};
use finger_mouse::pointer::GesturePhase;
use finger_mouse_scenes::HandScene;

/// A detected pinch matches a scripted one when it starts at most this many
/// frames before the scripted start, or at any frame before its end.
pub const MATCH_FRAMES: usize = 3;

/// A drag is completed when its end lands within this many page px of
/// where the scripted motion takes it.
pub const DRAG_TOLERANCE: f32 = 10.0;

/// How far back from a pinch's start the closing is looked for, frames.
const MAX_CLOSING: usize = 30;

/// Sums over runs; the ratios are taken by the methods.
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// Scripted pinches.
    pub pinches: u32,
    /// Of them, detected.
    pub detected: u32,
    /// Detected pinches that match no scripted one.
    pub false_presses: u32,
    /// Minutes in which the script does not pinch.
    pub ordinary_minutes: f64,
    /// Sum and largest of the press latencies, frames (detected pinches).
    pub press_latency: (i64, i64),
    /// Sum and largest of the release latencies, frames.
    pub release_latency: (i64, i64),
    /// Scripted click pinches (neither drag nor scroll) scored for drift.
    pub clicks: u32,
    /// Sum and largest drift during a click pinch, page px.
    pub drift: (f64, f64),
    /// Scripted drags.
    pub drags: u32,
    /// Of them, completed within [`DRAG_TOLERANCE`].
    pub drags_completed: u32,
    /// Sum and largest of the drags' end errors, page px (drags with a press
    /// and a release).
    pub drag_error: (f64, f64),
    /// Scripted scrolls.
    pub scrolls: u32,
    /// Sum of the scrolls' absolute distance errors and of their scripted
    /// distances, page px.
    pub scroll_error: (f64, f64),
    /// Scripted drags during which the gestures scrolled.
    pub false_scrolls: u32,
    /// Scripted clicks and scrolls during which the button went down and
    /// stayed down (a drag's press; for a scroll, any press).
    pub false_drags: u32,
}

impl Tally {
    /// Adds `other`'s sums to these.
    pub fn add(&mut self, o: &Tally) {
        let sum_max = |a: &mut (i64, i64), b: (i64, i64)| *a = (a.0 + b.0, a.1.max(b.1));
        let sum_max_f = |a: &mut (f64, f64), b: (f64, f64)| *a = (a.0 + b.0, a.1.max(b.1));
        self.pinches += o.pinches;
        self.detected += o.detected;
        self.false_presses += o.false_presses;
        self.ordinary_minutes += o.ordinary_minutes;
        sum_max(&mut self.press_latency, o.press_latency);
        sum_max(&mut self.release_latency, o.release_latency);
        self.clicks += o.clicks;
        sum_max_f(&mut self.drift, o.drift);
        self.drags += o.drags;
        self.drags_completed += o.drags_completed;
        sum_max_f(&mut self.drag_error, o.drag_error);
        self.scrolls += o.scrolls;
        self.scroll_error = (
            self.scroll_error.0 + o.scroll_error.0,
            self.scroll_error.1 + o.scroll_error.1,
        );
        self.false_scrolls += o.false_scrolls;
        self.false_drags += o.false_drags;
    }

    /// Scripted pinches not detected.
    pub fn missed(&self) -> u32 {
        self.pinches - self.detected
    }

    /// False presses per minute of ordinary motion (NaN without any).
    pub fn false_per_minute(&self) -> f64 {
        self.false_presses as f64 / self.ordinary_minutes
    }

    /// Mean press latency, frames.
    pub fn press_latency_mean(&self) -> f64 {
        self.press_latency.0 as f64 / self.detected as f64
    }

    /// Mean release latency, frames.
    pub fn release_latency_mean(&self) -> f64 {
        self.release_latency.0 as f64 / self.detected as f64
    }

    /// Mean drift during a click pinch, page px.
    pub fn drift_mean(&self) -> f64 {
        self.drift.0 / self.clicks as f64
    }

    /// The scrolls' total absolute error over their total distance.
    pub fn scroll_error_ratio(&self) -> f64 {
        self.scroll_error.0 / self.scroll_error.1
    }
}

/// A scripted pinch, `first..end` frames, and what kind it is.
struct Scripted {
    first: usize,
    end: usize,
    kind: Kind,
}

#[derive(Clone, Copy, PartialEq, Eq)]
enum Kind {
    Click,
    Drag,
    Scroll,
}

/// The pinches of `scene`'s script, each classified: a scroll if the script
/// scrolls during it, else a drag if the index moves at least one tape width
/// between its first and last frame, else a click.
fn scripted(scene: &HandScene) -> Vec<Scripted> {
    scene
        .presses()
        .filter(|&(first, end)| end > first)
        .map(|(first, end)| {
            let scrolls = (first..end + 1).any(|i| scene.scroll_dy(i) != 0.0);
            let moved = match (scene.index_tip(first), scene.index_tip(end - 1)) {
                (Some(a), Some(b)) => distance(a, b) >= scene.tape_size(),
                _ => false,
            };
            let kind = if scrolls {
                Kind::Scroll
            } else if moved {
                Kind::Drag
            } else {
                Kind::Click
            };
            Scripted { first, end, kind }
        })
        .collect()
}

/// The detected pinches of `run`, as `start..end` frames (a pinch still on
/// at the end runs to the run's length).
pub fn detected(run: &Run) -> Vec<(usize, usize)> {
    let mut out = Vec::new();
    let mut start = None;
    for (i, f) in run.frames.iter().enumerate() {
        match (f.state.phase != GesturePhase::Open, start) {
            (true, None) => start = Some(i),
            (false, Some(s)) => {
                out.push((s, i));
                start = None;
            }
            _ => {}
        }
    }
    if let Some(s) = start {
        out.push((s, run.frames.len()));
    }
    out
}

/// Scores `run` against `scene`'s script (see the [module docs](super)).
pub fn score(scene: &HandScene, run: &Run) -> Tally {
    let script = scripted(scene);
    let found = detected(run);
    let mut used = vec![false; found.len()];
    let ordinary = (0..run.frames.len()).filter(|&i| !scene.pressed(i)).count();
    let mut t = Tally {
        pinches: script.len() as u32,
        ordinary_minutes: ordinary as f64 / scene.fps() as f64 / 60.0,
        ..Tally::default()
    };
    for p in &script {
        let lo = p.first.saturating_sub(MATCH_FRAMES);
        let m = (0..found.len()).find(|&k| !used[k] && (lo..p.end).contains(&found[k].0));
        if let Some(k) = m {
            used[k] = true;
            t.detected += 1;
            let (s, e) = found[k];
            let press = s as i64 - p.first as i64;
            let release = e as i64 - p.end as i64;
            t.press_latency = (t.press_latency.0 + press, t.press_latency.1.max(press));
            t.release_latency = (
                t.release_latency.0 + release,
                t.release_latency.1.max(release),
            );
        }
        match p.kind {
            Kind::Click => score_click(scene, run, p, &mut t),
            Kind::Drag => score_drag(scene, run, p, &mut t),
            Kind::Scroll => score_scroll(scene, run, p, &mut t),
        }
    }
    t.false_presses = used.iter().filter(|&&u| !u).count() as u32;
    t
}

/// Drift: from the frame the markers start closing to the pinch's end.
fn score_click(scene: &HandScene, run: &Run, p: &Scripted, t: &mut Tally) {
    let gap = |i: usize| match (scene.index_tip(i), scene.thumb_tip(i)) {
        (Some(a), Some(b)) => distance(a, b),
        _ => f32::NAN,
    };
    let mut c = p.first;
    while c > 0 && p.first - c < MAX_CLOSING && gap(c - 1) > gap(c) + 1e-3 {
        c -= 1;
    }
    let at = |i: usize| {
        let s = run.frames[i].state.pointer;
        (s.x, s.y)
    };
    let aim = at(c);
    let last = (p.end + MATCH_FRAMES).min(run.frames.len() - 1);
    let f = &run.frames;
    // Through `last`, as the drift.
    let (lo, hi) = window(run, p, MATCH_FRAMES + 1);
    if (lo..hi).any(|i| f[i].state.press && !f[i].state.release) {
        t.false_drags += 1;
    }
    let drift = (c..=last)
        .map(|i| distance(at(i), aim) as f64)
        .fold(0.0, f64::max);
    t.clicks += 1;
    t.drift = (t.drift.0 + drift, t.drift.1.max(drift));
}

/// A drag: one press and one release, and the cursor's move between them
/// against the scripted motion mapped (and kept on the page).
fn score_drag(scene: &HandScene, run: &Run, p: &Scripted, t: &mut Tally) {
    t.drags += 1;
    let (lo, hi) = window(run, p, 10);
    let f = &run.frames;
    if (lo..hi).any(|i| f[i].state.phase == GesturePhase::Scroll) {
        t.false_scrolls += 1;
    }
    let press = (lo..hi).find(|&i| f[i].state.press && !f[i].state.release);
    let Some(press) = press else { return };
    let Some(release) = (press + 1..hi).find(|&i| f[i].state.release) else {
        return;
    };
    if (press..=release).any(|i| f[i].state.press && i != press) {
        return;
    }
    let (Some(a), Some(b)) = (scene.index_tip(p.first), scene.index_tip(p.end - 1)) else {
        return;
    };
    let g = run.pixel_gain;
    let (s, e) = (f[press].state.pointer, f[release].state.pointer);
    // Where the scripted motion takes the cursor from the press, kept on the
    // page as the cursor is (a drag cannot go past the page's edge).
    let want = (
        (s.x + (b.0 - a.0) * g).clamp(0.0, PAGE.0 - 1.0),
        (s.y + (b.1 - a.1) * g).clamp(0.0, PAGE.1 - 1.0),
    );
    let err = distance((e.x, e.y), want) as f64;
    t.drag_error = (t.drag_error.0 + err, t.drag_error.1.max(err));
    t.drags_completed += (err <= DRAG_TOLERANCE as f64) as u32;
}

/// A scroll: the wheel's total against the scripted total mapped; any press
/// during it is a false drag.
fn score_scroll(scene: &HandScene, run: &Run, p: &Scripted, t: &mut Tally) {
    t.scrolls += 1;
    let (lo, hi) = window(run, p, MATCH_FRAMES);
    let f = &run.frames;
    if (lo..hi).any(|i| f[i].state.press) {
        t.false_drags += 1;
    }
    // In the scroll's own units (camera px mapped to page px), whatever the
    // wheel's gain.
    let wheel: f64 = (lo..hi)
        .map(|i| f[i].state.scroll_dy as f64 * run.pixel_gain as f64)
        .sum();
    let want: f64 = (p.first..p.end + 1)
        .map(|i| scene.scroll_dy(i) as f64 * run.pixel_gain as f64)
        .sum();
    t.scroll_error = (
        t.scroll_error.0 + (wheel - want).abs(),
        t.scroll_error.1 + want.abs(),
    );
}

/// The frames of a scripted pinch widened by `MATCH_FRAMES` before and
/// `after` after, within the run.
fn window(run: &Run, p: &Scripted, after: usize) -> (usize, usize) {
    (
        p.first.saturating_sub(MATCH_FRAMES),
        (p.end + after).min(run.frames.len()),
    )
}

fn distance(a: (f32, f32), b: (f32, f32)) -> f32 {
    let (dx, dy) = (a.0 - b.0, a.1 - b.1);
    (dx * dx + dy * dy).sqrt()
}
