//! The pointer evaluation: how steady, how late and how accurate the cursor
//! is, and whether dwell clicks only when meant, on the real tracker's
//! output. What `finger-mouse eval-pointer` prints and what
//! `tests/pointer_eval.rs` asserts.
//!
//! # Inputs
//!
//! Each [`TipSequence`] is the default [`Tracker`] (with its real noise) run
//! over a synthetic scene (352×240, 30 fps) whose truth is exact. Three
//! scenes ([`POINTER_SCENES`]):
//!
//! * `hold`: the finger rests for 3 s at each of four spots, with 20-frame
//!   minimum-jerk moves between them ([`hold_path`]);
//! * `strokes`: twelve minimum-jerk strokes of 30–120 px at peak speeds from
//!   2 to 15 px per frame, with pauses of 2–10 frames ([`strokes_path`]);
//! * `osu`: the named scene, the letters O, S, U.
//!
//! Each sequence goes through every pointer [`Variant`] with a 1280×720 page,
//! time `t = frame · 1000 / fps` ms and dwell on ([`DwellConfig::default`];
//! dwell never moves the cursor, so it does not change the other metrics).
//! A relative pointer starts with its cursor on the mapped true start, so
//! that it does not hit the page edge.
//!
//! # Metrics
//!
//! The truth is *at rest* in frame `i` when it moved less than
//! [`REST_SPEED`] camera px since frame `i − 1` (frame 0 is at rest).
//! "Mapped" means through the pointer's own mapping: for relative mapping
//! `pixel_gain · p` (plus an offset), for absolute mapping the linear map of
//! the region onto the page.
//!
//! * **Jitter at rest**: RMS and max of the cursor's motion `|c_i − c_{i−1}|`
//!   (page px per frame) over frames where the truth has been at rest for
//!   more than [`SETTLE_FRAMES`] frames (the first frames after a stop are
//!   the pointer catching up and the hand still turning the finger, not
//!   jitter).
//! * **Lag in motion**: the shift `k` in `0..=`[`MAX_LAG`] frames that
//!   maximises the normalised cross-correlation `Σ v_c(i + k) · v_t(i)` between
//!   the cursor's velocity and the mapped true velocity, summed over the
//!   frames `i` in which the truth moves, refined below a frame by a parabola
//!   through the peak and its two neighbours. It includes the tracker's own
//!   lag (the `raw` rows).
//! * **Path error**: the RMS distance, page px, between the cursor and the
//!   mapped truth over all frames. For relative mapping the mean difference
//!   is subtracted first (the best constant offset): a relative pointer is
//!   not meant to sit at any particular place, and it drifts by design when
//!   the dead zone swallows slow motion; that drift is counted only in so far
//!   as it varies within a clip.
//! * **False dwell clicks per minute of motion**: a click is false if the
//!   mapped truth did not stay within the dwell radius (of where it is at the
//!   click) for the dwell time before it (`W = ceil(time_ms · fps / 1000)`
//!   frames): a pointer sitting exactly on the finger could not have clicked
//!   there. The count is divided by the minutes in which the truth moves.
//!   The stricter reading, "the truth strictly at rest for the whole dwell
//!   time", is kept as [`Tally::clicks_before_rest`] but is not the metric:
//!   it calls most correct clicks at holds false, since the dwell radius
//!   lets the dwell start during the last, slow few pixels of the move in
//!   (on the `hold` scene, 11–15 of the 20 hold clicks of seeds 1..=5,
//!   depending on the variant).
//! * **Holds**: stretches of truth at rest of at least [`HOLD_FRAMES`]
//!   frames. Dwell should click each exactly once.
//!
//! Sums are pooled over sequences (seeds and scenes) before the ratios are
//! taken.

use finger_mouse::error::Error;
use finger_mouse::frame::Frame;
use finger_mouse::pointer::{
    DwellConfig, Mapping, OneEuroConfig, Pointer, PointerConfig, PointerStatus, Region,
};
use finger_mouse::scenes::{Path, Scene, SceneConfig};
use finger_mouse::tracking::tracker::{Tracker, TrackerConfig};

/// The scenes of the pointer evaluation, in table order.
pub const POINTER_SCENES: &[&str] = &["hold", "strokes", "osu"];

/// Page width of the evaluation, CSS px.
pub const PAGE_WIDTH: f32 = 1280.0;
/// Page height of the evaluation, CSS px.
pub const PAGE_HEIGHT: f32 = 720.0;

/// Truth motion below this, camera px per frame, is rest (0.05).
pub const REST_SPEED: f32 = 0.05;

/// Frames after a stop left out of the jitter at rest (15, half a second at
/// 30 fps): the thesis rule needs `N − 1 = 3` frames to finish a move, the
/// tuned one-euro filter at its 0.6 Hz rest cut-off closes about 83 % of any
/// remaining gap in 15 frames, and the synthetic hand keeps turning the
/// finger (hence the tape's look) for about as long after the tip stops.
/// Whatever still moves after that counts as jitter, creep included.
pub const SETTLE_FRAMES: usize = 15;

/// Largest lag searched, frames (10).
pub const MAX_LAG: usize = 10;

/// Least rest, frames, that counts as a hold (60, 2 s at 30 fps: twice the
/// default dwell time).
pub const HOLD_FRAMES: usize = 60;

/// Jitter at rest taken as acceptable by the one-euro tuning: RMS 0.5 page px
/// per frame (sub-pixel shimmer).
pub const JITTER_OK: f64 = 0.5;

/// Lag taken as acceptable by the one-euro tuning: 1 frame.
pub const LAG_OK: f64 = 1.0;

/// The one-euro parameters of the evaluation's `one-euro` and `both` rows
/// (camera px, Hz), from the procedure of Casiez et al. (2012) as
/// [`tune_one_euro`] runs it: `beta = 0`, lower `min_cutoff` over
/// [`MIN_CUTOFF_GRID`] until the jitter at rest is at most [`JITTER_OK`],
/// then raise `beta` over [`BETA_GRID`] until the lag in motion is at most
/// [`LAG_OK`] (and when that β makes it unsteady again, one cutoff lower
/// and β again); `d_cutoff` stays at the paper's 1 Hz.
///
/// On seeds 1..=5 the procedure picks exactly these values (a test checks
/// it; with the tracker's noise as it is now: it picked 0.6 Hz when the
/// tracker jittered more).
pub const TUNED_ONE_EURO: OneEuroConfig = OneEuroConfig {
    min_cutoff: 0.8,
    beta: 0.02,
    d_cutoff: 1.0,
};

/// `min_cutoff` values tried by [`tune_one_euro`], Hz, from high to low.
pub const MIN_CUTOFF_GRID: &[f64] = &[
    4.0, 3.0, 2.0, 1.5, 1.0, 0.8, 0.6, 0.5, 0.4, 0.3, 0.2, 0.15, 0.1,
];

/// `beta` values tried by [`tune_one_euro`] after `beta = 0`, from low to
/// high.
pub const BETA_GRID: &[f64] = &[
    0.001, 0.002, 0.003, 0.005, 0.007, 0.01, 0.015, 0.02, 0.03, 0.05, 0.07, 0.1, 0.15, 0.2, 0.3,
    0.5, 0.7, 1.0,
];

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

/// A small seeded generator (splitmix64), for the paths' perturbations.
struct Mix(u64);

impl Mix {
    fn unit(&mut self) -> f32 {
        self.0 = self.0.wrapping_add(0x9E37_79B9_7F4A_7C15);
        let mut z = self.0;
        z = (z ^ (z >> 30)).wrapping_mul(0xBF58_476D_1CE4_E5B9);
        z = (z ^ (z >> 27)).wrapping_mul(0x94D0_49BB_1331_11EB);
        z ^= z >> 31;
        (z >> 40) as f32 / (1u64 << 24) as f32
    }

    fn range(&mut self, lo: f32, hi: f32) -> f32 {
        lo + (hi - lo) * self.unit()
    }
}

/// The `hold` path (352×240 px, frames at 30 fps): four holds of 90 frames
/// (3 s) at spots perturbed by up to ±10 px with the seed, joined by
/// 20-frame minimum-jerk moves of 90–180 px.
pub fn hold_path(seed: u64) -> Path {
    let mut r = Mix(seed ^ 0x484F_4C44);
    let spots = [(80.0, 80.0), (260.0, 90.0), (220.0, 165.0), (100.0, 150.0)];
    let mut jit = |(x, y): (f32, f32)| (x + r.range(-10.0, 10.0), y + r.range(-10.0, 10.0));
    let mut p = Path::new(jit(spots[0])).pause(90.0);
    for &s in &spots[1..] {
        p = p.line_to(jit(s), 20.0).pause(90.0);
    }
    p
}

/// Peak speeds of the `strokes` strokes, camera px per frame, in turn.
const STROKE_PEAKS: [f32; 6] = [2.0, 4.0, 6.0, 9.0, 12.0, 15.0];

/// The `strokes` path (352×240 px, frames at 30 fps): after 10 frames of
/// rest, twelve minimum-jerk strokes in seeded directions, 30–120 px long,
/// at peak speeds of 2, 4, 6, 9, 12 and 15 px per frame in turn (a
/// minimum-jerk stroke of length `L` over `T` frames peaks at `1.875 L / T`),
/// each followed by a pause of 2–10 frames (at most a third of the dwell
/// time); kept within `[40, 312] × [50, 180]`.
pub fn strokes_path(seed: u64) -> Path {
    let mut r = Mix(seed ^ 0x5354_524B);
    let mut at = (176.0f32, 115.0f32);
    let mut p = Path::new(at).pause(10.0);
    for k in 0..12 {
        let len = r.range(30.0, 120.0);
        let a = r.range(0.0, std::f32::consts::TAU);
        let mut to = (at.0 + len * a.cos(), at.1 + len * a.sin());
        // Reflect into the box.
        let refl = |v: f32, lo: f32, hi: f32| {
            if v < lo {
                2.0 * lo - v
            } else if v > hi {
                2.0 * hi - v
            } else {
                v
            }
        };
        to = (refl(to.0, 40.0, 312.0), refl(to.1, 50.0, 180.0));
        let l = (to.0 - at.0).hypot(to.1 - at.1);
        let frames = (1.875 * l / STROKE_PEAKS[k % STROKE_PEAKS.len()]).max(6.0);
        p = p.line_to(to, frames.round());
        p = p.pause(r.range(2.0, 10.0).round());
        at = to;
    }
    p.pause(10.0)
}

/// The scene `name` of [`POINTER_SCENES`] with `seed`, at 352×240, 30 fps.
pub fn scene(name: &str, seed: u64) -> Result<Scene, Error> {
    match name {
        "hold" => Scene::from_path(hold_path(seed), SceneConfig::default(), seed),
        "strokes" => Scene::from_path(strokes_path(seed), SceneConfig::default(), seed),
        "osu" => Scene::named("osu", seed),
        _ => Err(Error::UnknownName {
            kind: "pointer scene",
            name: name.to_string(),
            known: POINTER_SCENES,
        }),
    }
}

/// Runs a tracker with `config` (its seed replaced by `seed`) over `scene`.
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

/// The default tracker over every scene of [`POINTER_SCENES`] for every
/// seed: `result[scene][seed]`. Runs on up to as many threads as the machine
/// has cores.
pub fn track_all(seeds: &[u64]) -> Result<Vec<Vec<TipSequence>>, Error> {
    let n = seeds.len();
    let jobs = POINTER_SCENES.len() * n;
    let threads = std::thread::available_parallelism()
        .map_or(1, |t| t.get())
        .clamp(1, jobs.max(1));
    // Job j is scene j / n, seed j % n.
    let run = |j: usize| -> Result<TipSequence, Error> {
        let (name, seed) = (POINTER_SCENES[j / n], seeds[j % n]);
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
    let mut out: Vec<Vec<TipSequence>> = Vec::with_capacity(POINTER_SCENES.len());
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

/// A named pointer configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Variant {
    /// Smoothing: `raw`, `thesis`, `one-euro` or `both`.
    pub name: &'static str,
    /// The configuration (dwell is switched on by [`measure`]).
    pub config: PointerConfig,
}

/// The pointer variants, relative mapping first, then absolute, each as
/// `raw` (`average_frames = 1`, `dead_zone = 0`, no filter: the tip itself,
/// unsmoothed, as the cursor's displacement or position), `thesis` (the
/// defaults of [`PointerConfig::new`]: 4 frames averaged, 1.5 px dead zone;
/// in absolute mapping the mean of 4 tips with 1.5 px hysteresis),
/// `one-euro` (raw plus [`TUNED_ONE_EURO`]) and `both` (thesis plus
/// [`TUNED_ONE_EURO`]).
pub fn variants(camera_width: u32, camera_height: u32) -> Vec<Variant> {
    variants_with(camera_width, camera_height, TUNED_ONE_EURO)
}

fn variants_with(camera_width: u32, camera_height: u32, euro: OneEuroConfig) -> Vec<Variant> {
    let mut out = Vec::new();
    for mapping in [Mapping::Relative, Mapping::Absolute] {
        let thesis = PointerConfig {
            mapping,
            ..PointerConfig::new(camera_width, camera_height, PAGE_WIDTH, PAGE_HEIGHT)
        };
        let raw = PointerConfig {
            average_frames: 1,
            dead_zone: 0.0,
            ..thesis
        };
        let with = |c: PointerConfig| PointerConfig {
            one_euro: Some(euro),
            ..c
        };
        out.push(Variant {
            name: "raw",
            config: raw,
        });
        out.push(Variant {
            name: "thesis",
            config: thesis,
        });
        out.push(Variant {
            name: "one-euro",
            config: with(raw),
        });
        out.push(Variant {
            name: "both",
            config: with(thesis),
        });
    }
    out
}

/// Number of lags kept by [`Tally`]: `−1..=MAX_LAG + 1`.
const LAGS: usize = MAX_LAG + 3;

/// Sums from which the metrics are taken; pooled by [`Tally::merge`].
#[derive(Debug, Clone, Default, PartialEq)]
pub struct Tally {
    /// Sequences measured.
    pub sequences: usize,
    /// Settled rest frames.
    pub rest_frames: usize,
    /// Σ cursor motion² over them, page px².
    pub rest_sum_sq: f64,
    /// Largest cursor motion over them, page px.
    pub rest_max: f64,
    /// Σ `v_c(i + k) · v_t(i)` for `k = −1..=MAX_LAG + 1` (index `k + 1`).
    pub xcorr: [f64; LAGS],
    /// Σ `|v_c(i + k)|²`, same indexing.
    pub cursor_energy: [f64; LAGS],
    /// Σ `|v_t(i)|²` over the same pairs.
    pub truth_energy: [f64; LAGS],
    /// Frames in the path error.
    pub path_frames: usize,
    /// Σ squared path error, page px².
    pub path_sum_sq: f64,
    /// Frames in which the truth moves.
    pub moving_frames: usize,
    /// Seconds those frames last.
    pub moving_seconds: f64,
    /// False clicks: the mapped truth left the dwell radius (about its
    /// position at the click) during the dwell time before the click.
    pub false_clicks: usize,
    /// Clicks without the truth strictly at rest (< [`REST_SPEED`]) for the
    /// whole dwell time before them (a stricter, diagnostic count that
    /// includes the correct clicks which the dwell radius lets start while
    /// the finger is still settling).
    pub clicks_before_rest: usize,
    /// The other clicks.
    pub true_clicks: usize,
    /// Holds (rest of at least [`HOLD_FRAMES`]).
    pub holds: usize,
    /// Holds with exactly one click.
    pub holds_clicked_once: usize,
    /// Frames with the cursor pinned at a page edge.
    pub edge_frames: usize,
}

impl Tally {
    /// Adds another tally's sums to this one.
    pub fn merge(&mut self, o: &Tally) {
        self.sequences += o.sequences;
        self.rest_frames += o.rest_frames;
        self.rest_sum_sq += o.rest_sum_sq;
        self.rest_max = self.rest_max.max(o.rest_max);
        for k in 0..LAGS {
            self.xcorr[k] += o.xcorr[k];
            self.cursor_energy[k] += o.cursor_energy[k];
            self.truth_energy[k] += o.truth_energy[k];
        }
        self.path_frames += o.path_frames;
        self.path_sum_sq += o.path_sum_sq;
        self.moving_frames += o.moving_frames;
        self.moving_seconds += o.moving_seconds;
        self.false_clicks += o.false_clicks;
        self.clicks_before_rest += o.clicks_before_rest;
        self.true_clicks += o.true_clicks;
        self.holds += o.holds;
        self.holds_clicked_once += o.holds_clicked_once;
        self.edge_frames += o.edge_frames;
    }

    /// RMS cursor motion at rest, page px per frame (NaN: no rest frame).
    pub fn jitter_rms(&self) -> f64 {
        if self.rest_frames == 0 {
            f64::NAN
        } else {
            (self.rest_sum_sq / self.rest_frames as f64).sqrt()
        }
    }

    /// Largest cursor motion at rest, page px per frame.
    pub fn jitter_max(&self) -> f64 {
        self.rest_max
    }

    /// The normalised cross-correlation at lag `k` (−1..=MAX_LAG + 1).
    pub fn correlation(&self, k: isize) -> f64 {
        let Some(i) = usize::try_from(k + 1).ok().filter(|&i| i < LAGS) else {
            return f64::NAN;
        };
        let d = (self.cursor_energy[i] * self.truth_energy[i]).sqrt();
        if d > 0.0 { self.xcorr[i] / d } else { 0.0 }
    }

    /// Lag in motion, frames: the peak of [`Self::correlation`] over
    /// `0..=MAX_LAG`, refined by a parabola through it and its neighbours
    /// (by at most half a frame either way). NaN if the cursor never moved.
    pub fn lag_frames(&self) -> f64 {
        let r: Vec<f64> = (-1..=MAX_LAG as isize + 1)
            .map(|k| self.correlation(k))
            .collect();
        let (mut best, mut k0) = (f64::NEG_INFINITY, 0usize);
        for k in 0..=MAX_LAG {
            if r[k + 1] > best {
                best = r[k + 1];
                k0 = k;
            }
        }
        if best <= 0.0 {
            return f64::NAN;
        }
        let (a, b, c) = (r[k0], r[k0 + 1], r[k0 + 2]);
        let den = a - 2.0 * b + c;
        let off = if den < 0.0 {
            (0.5 * (a - c) / den).clamp(-0.5, 0.5)
        } else {
            0.0
        };
        k0 as f64 + off
    }

    /// RMS path error, page px.
    pub fn path_rms(&self) -> f64 {
        if self.path_frames == 0 {
            f64::NAN
        } else {
            (self.path_sum_sq / self.path_frames as f64).sqrt()
        }
    }

    /// Minutes in which the truth moves.
    pub fn motion_minutes(&self) -> f64 {
        self.moving_seconds / 60.0
    }

    /// False dwell clicks per minute of motion (NaN: no motion).
    pub fn false_clicks_per_minute(&self) -> f64 {
        if self.moving_seconds > 0.0 {
            self.false_clicks as f64 / self.motion_minutes()
        } else {
            f64::NAN
        }
    }
}

/// The pointer's mapping of a camera point onto the page, without the
/// relative mapping's free offset.
fn mapped(p: &Pointer, (x, y): (f32, f32)) -> (f64, f64) {
    let c = p.config();
    let r: Region = p.valid_region();
    let (x, y) = (x as f64, y as f64);
    match c.mapping {
        Mapping::Relative => {
            let k = p.pixel_gain() as f64;
            (if c.mirror { -k * x } else { k * x }, k * y)
        }
        Mapping::Absolute => {
            let u = (x - r.x as f64) / r.width as f64;
            let v = (y - r.y as f64) / r.height as f64;
            let u = if c.mirror { 1.0 - u } else { u };
            (
                u * (c.page_width as f64 - 1.0),
                v * (c.page_height as f64 - 1.0),
            )
        }
    }
}

/// Runs one sequence through a pointer with `config` (dwell switched on with
/// [`DwellConfig::default`] unless set) and tallies the metrics.
pub fn measure(seq: &TipSequence, config: &PointerConfig) -> Result<Tally, Error> {
    let config = PointerConfig {
        dwell: config.dwell.or(Some(DwellConfig::default())),
        ..*config
    };
    let dwell = config.dwell.unwrap_or_default();
    let mut p = Pointer::new(config)?;
    let n = seq.len();
    let fps = seq.fps as f64;
    let frame_ms = 1000.0 / fps;
    let start = seq.truth.first().copied().flatten().or(seq.tips[0]);
    if config.mapping == Mapping::Relative
        && let Some(s) = start
    {
        let m = mapped(&p, s);
        p.recenter_to(m.0 as f32, m.1 as f32)?;
    }

    let mut cursor = Vec::with_capacity(n);
    let mut clicks = Vec::new();
    let mut t = Tally {
        sequences: 1,
        ..Tally::default()
    };
    let (pw, ph) = (
        config.page_width as f64 - 1.0,
        config.page_height as f64 - 1.0,
    );
    for i in 0..n {
        let s = p.update(seq.tips[i], i as f64 * frame_ms);
        let (x, y) = (s.x as f64, s.y as f64);
        if s.status == PointerStatus::Tracking && (x <= 0.0 || y <= 0.0 || x >= pw || y >= ph) {
            t.edge_frames += 1;
        }
        cursor.push((x, y));
        if s.click {
            clicks.push(i);
        }
    }

    let truth: Vec<Option<(f64, f64)>> =
        seq.truth.iter().map(|o| o.map(|q| mapped(&p, q))).collect();
    // Rest: frame i at rest when the truth moved < REST_SPEED since i − 1;
    // run[i] = consecutive rest frames ending at i.
    let mut rest = vec![false; n];
    let mut run = vec![0usize; n];
    for i in 0..n {
        rest[i] = match (i.checked_sub(1).map(|j| seq.truth[j]), seq.truth[i]) {
            (None, Some(_)) => true,
            (Some(Some(a)), Some(b)) => (a.0 - b.0).hypot(a.1 - b.1) < REST_SPEED,
            _ => false,
        };
        run[i] = if rest[i] {
            1 + i.checked_sub(1).map_or(0, |j| run[j])
        } else {
            0
        };
    }
    let vel = |v: &[(f64, f64)], i: usize| (v[i].0 - v[i - 1].0, v[i].1 - v[i - 1].1);

    for i in 1..n {
        // Jitter at rest.
        if run[i] > SETTLE_FRAMES {
            let (dx, dy) = vel(&cursor, i);
            let m = dx.hypot(dy);
            t.rest_frames += 1;
            t.rest_sum_sq += m * m;
            t.rest_max = t.rest_max.max(m);
        }
        // Lag.
        if !rest[i]
            && let (Some(a), Some(b)) = (truth[i - 1], truth[i])
        {
            t.moving_frames += 1;
            let vt = (b.0 - a.0, b.1 - a.1);
            for (slot, k) in (-1..=MAX_LAG as isize + 1).enumerate() {
                let j = i as isize + k;
                if j < 1 || j >= n as isize {
                    continue;
                }
                let vc = vel(&cursor, j as usize);
                t.xcorr[slot] += vc.0 * vt.0 + vc.1 * vt.1;
                t.cursor_energy[slot] += vc.0 * vc.0 + vc.1 * vc.1;
                t.truth_energy[slot] += vt.0 * vt.0 + vt.1 * vt.1;
            }
        }
    }
    t.moving_seconds = t.moving_frames as f64 / fps;

    // Path error, offset-aligned in relative mapping.
    let pairs: Vec<(f64, f64)> = (1..n)
        .filter_map(|i| truth[i].map(|q| (cursor[i].0 - q.0, cursor[i].1 - q.1)))
        .collect();
    let mean = if config.mapping == Mapping::Relative && !pairs.is_empty() {
        let k = pairs.len() as f64;
        (
            pairs.iter().map(|d| d.0).sum::<f64>() / k,
            pairs.iter().map(|d| d.1).sum::<f64>() / k,
        )
    } else {
        (0.0, 0.0)
    };
    for d in &pairs {
        let (ex, ey) = (d.0 - mean.0, d.1 - mean.1);
        t.path_sum_sq += ex * ex + ey * ey;
    }
    t.path_frames = pairs.len();

    // Clicks and holds.
    let w = (dwell.time_ms * fps / 1000.0 - 1e-9).ceil().max(1.0) as usize;
    let mut holds: Vec<(usize, usize, usize)> = Vec::new(); // (start, end, clicks)
    let mut i = 0;
    while i < n {
        if rest[i] {
            let a = i;
            while i < n && rest[i] {
                i += 1;
            }
            if i - a >= HOLD_FRAMES {
                holds.push((a, i - 1, 0));
            }
        } else {
            i += 1;
        }
    }
    let radius = dwell.radius as f64;
    for &c in &clicks {
        let settled = match truth[c] {
            Some(q) if c >= w => {
                (c - w..c).all(|j| truth[j].is_some_and(|r| (r.0 - q.0).hypot(r.1 - q.1) <= radius))
            }
            _ => false,
        };
        if run[c] <= w {
            t.clicks_before_rest += 1;
        }
        if settled {
            t.true_clicks += 1;
            if let Some(h) = holds.iter_mut().find(|h| h.0 <= c && c <= h.1) {
                h.2 += 1;
            }
        } else {
            t.false_clicks += 1;
        }
    }
    t.holds = holds.len();
    t.holds_clicked_once = holds.iter().filter(|h| h.2 == 1).count();
    Ok(t)
}

/// Pools [`measure`] over sequences.
pub fn measure_all<'a>(
    seqs: impl IntoIterator<Item = &'a TipSequence>,
    config: &PointerConfig,
) -> Result<Tally, Error> {
    let mut t = Tally::default();
    for s in seqs {
        t.merge(&measure(s, config)?);
    }
    Ok(t)
}

/// One step of the one-euro tuning.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct TuningStep {
    /// The parameters tried.
    pub config: OneEuroConfig,
    /// Jitter at rest (RMS, page px per frame) on the hold sequences.
    pub jitter_rms: f64,
    /// Lag in motion, frames, on all sequences.
    pub lag: f64,
}

/// The one-euro tuning's trace and choice.
#[derive(Debug, Clone, PartialEq)]
pub struct Tuning {
    /// Every configuration tried, in order: first `min_cutoff` going down
    /// with `beta = 0`, then `beta` going up.
    pub steps: Vec<TuningStep>,
    /// The choice.
    pub chosen: OneEuroConfig,
}

/// Tunes the one-euro filter of the relative `one-euro` variant as Casiez et
/// al. (2012) describe: `beta = 0`, `d_cutoff = 1` Hz; lower `min_cutoff`
/// (over [`MIN_CUTOFF_GRID`]) until the jitter at rest on `rest` (the finger
/// held steady: [`evaluate_sequences`] passes the hold scene's first hold,
/// [`TipSequence::leading_rest`], so no settling of the filter after a move
/// counts as jitter) is at most
/// [`JITTER_OK`]; then raise `beta` (over [`BETA_GRID`]) until the lag in
/// motion on `moving` is at most [`LAG_OK`]. If no value meets a criterion
/// the last one of its grid is kept.
pub fn tune_one_euro(
    rest: &[&TipSequence],
    moving: &[&TipSequence],
    camera_width: u32,
    camera_height: u32,
) -> Result<Tuning, Error> {
    let base = PointerConfig {
        average_frames: 1,
        dead_zone: 0.0,
        ..PointerConfig::new(camera_width, camera_height, PAGE_WIDTH, PAGE_HEIGHT)
    };
    let mut steps = Vec::new();
    let mut try_config = |e: OneEuroConfig| -> Result<TuningStep, Error> {
        let c = PointerConfig {
            one_euro: Some(e),
            ..base
        };
        let step = TuningStep {
            config: e,
            jitter_rms: measure_all(rest.iter().copied(), &c)?.jitter_rms(),
            lag: measure_all(moving.iter().copied(), &c)?.lag_frames(),
        };
        steps.push(step);
        Ok(step)
    };
    let mut chosen = OneEuroConfig {
        min_cutoff: MIN_CUTOFF_GRID[0],
        beta: 0.0,
        d_cutoff: 1.0,
    };
    // Lower the cutoff (β = 0) until the pointer is steady at rest, then
    // raise β until it keeps up in motion; when that β makes it unsteady
    // again, go one cutoff lower and raise β again.
    for &fc in MIN_CUTOFF_GRID {
        chosen = OneEuroConfig {
            min_cutoff: fc,
            beta: 0.0,
            d_cutoff: 1.0,
        };
        let step = try_config(chosen)?;
        if step.jitter_rms > JITTER_OK {
            continue;
        }
        if step.lag <= LAG_OK {
            break;
        }
        let mut steady = false;
        for &b in BETA_GRID {
            chosen.beta = b;
            let s = try_config(chosen)?;
            if s.lag <= LAG_OK {
                steady = s.jitter_rms <= JITTER_OK;
                break;
            }
        }
        if steady {
            break;
        }
    }
    Ok(Tuning { steps, chosen })
}

/// The whole evaluation: per scene and pooled, a [`Tally`] per variant.
#[derive(Debug, Clone)]
pub struct Report {
    /// The variants, in row order.
    pub variants: Vec<Variant>,
    /// Per scene of [`POINTER_SCENES`] (same order), one tally per variant.
    pub scenes: Vec<Vec<Tally>>,
    /// All scenes pooled, one tally per variant.
    pub pooled: Vec<Tally>,
    /// The one-euro tuning procedure run on these sequences (the rows use
    /// [`TUNED_ONE_EURO`] whatever it picks).
    pub tuning: Tuning,
    /// Seeds used.
    pub seeds: Vec<u64>,
}

/// Evaluates every variant on already tracked sequences
/// (`sequences[scene][seed]`, as from [`track_all`]).
pub fn evaluate_sequences(sequences: &[Vec<TipSequence>], seeds: &[u64]) -> Result<Report, Error> {
    let (w, h) = sequences
        .iter()
        .flatten()
        .next()
        .map_or((352, 240), |s| (s.width, s.height));
    let variants = variants(w, h);
    let mut scenes = Vec::new();
    let mut pooled = vec![Tally::default(); variants.len()];
    for seqs in sequences {
        let mut row = Vec::new();
        for (v, pool) in variants.iter().zip(&mut pooled) {
            let t = measure_all(seqs, &v.config)?;
            pool.merge(&t);
            row.push(t);
        }
        scenes.push(row);
    }
    let rest: Vec<TipSequence> = sequences
        .iter()
        .flatten()
        .filter(|s| s.scene == "hold")
        .map(TipSequence::leading_rest)
        .collect();
    let rest: Vec<&TipSequence> = rest.iter().collect();
    let all: Vec<&TipSequence> = sequences.iter().flatten().collect();
    let tuning = tune_one_euro(&rest, &all, w, h)?;
    Ok(Report {
        variants,
        scenes,
        pooled,
        tuning,
        seeds: seeds.to_vec(),
    })
}

/// Tracks every scene for every seed ([`track_all`]) and evaluates
/// ([`evaluate_sequences`]).
pub fn evaluate(seeds: &[u64]) -> Result<Report, Error> {
    evaluate_sequences(&track_all(seeds)?, seeds)
}
