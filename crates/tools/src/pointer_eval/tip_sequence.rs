//! [`TipSequence`]: the tracker's tips over a scene, and tracking the
//! evaluation's scenes.

use super::{REST_SPEED, scene};
use finger_mouse::error::Error;
use finger_mouse::frame::Frame;
use finger_mouse::tracking::tracker::{Tracker, TrackerConfig};
use finger_mouse_scenes::Scene;

/// The tracker's tips over one synthetic scene, with the truth.
#[derive(Debug, Clone)]
pub struct TipSequence {
    /// Scene name.
    pub scene: String,
    /// Scene and tracker seed.
    pub seed: u64,
    /// Frames per second.
    pub fps: f32,
    /// Camera frame width, px.
    pub width: u32,
    /// Camera frame height, px.
    pub height: u32,
    /// The tracker's estimate per frame (`None`: reported lost); frame 0 is
    /// the centre of the initial window.
    pub tips: Vec<Option<(f32, f32)>>,
    /// The exact tape centre per frame (`None`: out of view).
    pub truth: Vec<Option<(f32, f32)>>,
}

impl TipSequence {
    /// Number of frames.
    pub fn len(&self) -> usize {
        self.tips.len()
    }

    /// Whether there are no frames.
    pub fn is_empty(&self) -> bool {
        self.tips.is_empty()
    }

    /// The frames before the truth first moves (at least one): a hold with
    /// no motion before it, for measuring jitter free of any settling.
    pub fn leading_rest(&self) -> TipSequence {
        let n = (1..self.len())
            .find(|&i| match (self.truth[i - 1], self.truth[i]) {
                (Some(a), Some(b)) => (a.0 - b.0).hypot(a.1 - b.1) >= REST_SPEED,
                _ => true,
            })
            .unwrap_or(self.len());
        TipSequence {
            tips: self.tips[..n].to_vec(),
            truth: self.truth[..n].to_vec(),
            ..self.clone()
        }
    }
}

/// Runs a tracker with `config` (its seed replaced by `seed`) over `scene`.
///
/// # Errors
///
/// A configuration the tracker rejects, or a scene whose initial box does
/// not lie inside its frames.
pub fn track_scene(scene: &Scene, config: TrackerConfig, seed: u64) -> Result<TipSequence, Error> {
    let (w, h) = (scene.width(), scene.height());
    let mut rgba = vec![0u8; (w * h * 4) as usize];
    scene.render_mut(0, &mut rgba)?;
    let window = scene.initial_box();
    let mut tracker = Tracker::new(
        &Frame::new(&rgba, w, h)?,
        window,
        TrackerConfig { seed, ..config },
    )?;
    let mut tips = Vec::with_capacity(scene.len());
    tips.push(Some(window.center()));
    for i in 1..scene.len() {
        scene.render_mut(i, &mut rgba)?;
        let e = tracker.track(&Frame::new(&rgba, w, h)?)?;
        tips.push((!e.lost).then_some((e.x, e.y)));
    }
    Ok(TipSequence {
        scene: scene.name().to_string(),
        seed,
        fps: scene.fps(),
        width: w,
        height: h,
        tips,
        truth: (0..scene.len()).map(|i| scene.truth(i)).collect(),
    })
}

/// The default tracker over every scene of `scenes` (names of
/// [`POINTER_SCENES`](super::POINTER_SCENES)) for every seed:
/// `result[scene][seed]`. Runs on up to as many threads as the machine has
/// cores.
///
/// # Errors
///
/// The first error of [`scene`] or [`track_scene`] in job order, or
/// [`Error::Io`] if a tracking thread panicked.
pub fn track_all(scenes: &[&str], seeds: &[u64]) -> Result<Vec<Vec<TipSequence>>, Error> {
    let n = seeds.len();
    let jobs = scenes.len() * n;
    let threads = std::thread::available_parallelism()
        .map_or(1, |t| t.get())
        .clamp(1, jobs.max(1));
    // Job j is scene j / n, seed j % n.
    let run = |j: usize| -> Result<TipSequence, Error> {
        let (name, seed) = (scenes[j / n], seeds[j % n]);
        let mut seq = track_scene(&scene(name, seed)?, TrackerConfig::default(), seed)?;
        seq.scene = name.to_string();
        Ok(seq)
    };
    let mut done: Vec<(usize, Result<TipSequence, Error>)> = std::thread::scope(|sc| {
        let handles: Vec<_> = (0..threads)
            .map(|t| {
                let run = &run;
                sc.spawn(move || {
                    (t..jobs)
                        .step_by(threads)
                        .map(|j| (j, run(j)))
                        .collect::<Vec<_>>()
                })
            })
            .collect();
        handles
            .into_iter()
            .flat_map(|h| h.join().unwrap_or_default())
            .collect()
    });
    if done.len() != jobs {
        return Err(Error::Io("a tracking thread panicked".into()));
    }
    done.sort_by_key(|d| d.0);
    let mut out: Vec<Vec<TipSequence>> = Vec::with_capacity(scenes.len());
    for (j, r) in done {
        if j % n == 0 {
            out.push(Vec::with_capacity(n));
        }
        if let Some(v) = out.last_mut() {
            v.push(r?);
        }
    }
    Ok(out)
}
