//! The [`Scene`]: a path, a look, the per-frame poses and truth, and
//! rendering a frame.

use super::degrade::{Exposure, SensorNoise, gains};
use super::desk::{DISTRACTOR, desk, place_distractor};
use super::facing::{FacingWorld, Stage, facing_body};
#[cfg(feature = "real-h264")]
use super::h264_round_trip::H264Clip;
use super::jpeg::Jpeg;
#[cfg(feature = "real-jpeg")]
use super::jpeg_round_trip::JpegRoundTrip;
use super::label::Label;
use super::path::Path;
use super::render::{Body, HandPaint, HandPart, MAX_SUBSTEPS, Pose, PoseGeom, draw_poses};
use super::scene_config::{JpegCodec, SceneConfig};
use finger_mouse::Error;
use finger_mouse::frame::Rect;
use finger_mouse::num::clamp;
use glam::Vec2;
use std::fmt;
use std::sync::Arc;

/// A deterministic synthetic clip with exact ground truth. See the
/// [module documentation](super) for what it shows.
///
/// # Examples
///
/// Render the first frame of the slow handwriting scene and look at the
/// tape where the truth says it is:
///
/// ```
/// use finger_mouse_scenes::Scene;
/// let scene = Scene::named("518", 7).unwrap();
/// let mut rgba = vec![0u8; scene.width() as usize * scene.height() as usize * 4];
/// scene.render_mut(0, &mut rgba).unwrap();
/// let (x, y) = scene.truth(0).unwrap();
/// let i = (y.round() as usize * scene.width() as usize + x.round() as usize) * 4;
/// assert!(rgba[i] > 120 && rgba[i + 1] < 80);   // the tape is red
/// ```
///
/// A scene along a path of one's own:
///
/// ```
/// use finger_mouse_scenes::{Path, Scene, SceneConfig};
/// let path = Path::new((100.0, 120.0)).line_to((250.0, 120.0), 30.0);
/// let scene = Scene::from_path(path, SceneConfig::default(), 1).unwrap();
/// assert_eq!(scene.len(), 31);
/// assert_eq!(scene.path().end(), (250.0, 120.0));
/// // The truth is the tape's centroid, 0.093 finger radii (0.75 px) behind
/// // the path's point, along the finger towards the hand.
/// let (x, y) = scene.truth(30).unwrap();
/// let behind = ((x - 250.0).powi(2) + (y - 120.0).powi(2)).sqrt();
/// assert!((behind - 0.0933 * 8.0).abs() < 1e-3);
/// ```
#[derive(Clone)]
pub struct Scene {
    name: String,
    seed: u64,
    config: SceneConfig,
    path: Path,
    body: Body,
    /// Centre of the finger's rounded cap per frame (the path's point), in
    /// or out of view.
    caps: Vec<Vec2>,
    /// Centroid of the tape per frame, in or out of view.
    tips: Vec<Vec2>,
    /// Lagging hand anchor per frame (the finger points at it).
    anchors: Vec<Vec2>,
    truth: Vec<Option<Vec2>>,
    distractor: Option<Rect>,
    /// RGBA desk (with the distractor), alpha 255; empty on the facing
    /// stage.
    background: Vec<u8>,
    /// The facing stage's world, if the scene is on it.
    facing: Option<Arc<FacingWorld>>,
    noise: SensorNoise,
    compression: Compression,
}

/// The most sub-frame poses a facing scene's exposure averages: its 15 fps
/// sweeps move up to 100 px and more in a frame.
const FACING_SUBSTEPS: usize = 24;

/// The hand's lag behind the tip per 30 fps frame: each frame it closes
/// this share of the way.
const HAND_LAG: f32 = 0.15;

/// How each frame is compressed ([`SceneConfig::jpeg_quality`],
/// [`SceneConfig::h264_kbps`]).
#[derive(Debug, Clone)]
enum Compression {
    None,
    Simulated(Box<Jpeg>),
    #[cfg(feature = "real-jpeg")]
    Real(JpegRoundTrip),
    #[cfg(feature = "real-h264")]
    H264(Box<H264Clip>),
}

impl Compression {
    /// The compression `config` asks for.
    ///
    /// # Errors
    ///
    /// [`Error::InvalidParameter`] for [`JpegCodec::Real`] without the
    /// `real-jpeg` feature.
    fn new(config: &SceneConfig) -> Result<Compression, Error> {
        if let Some(kbps) = config.h264_kbps {
            #[cfg(feature = "real-h264")]
            return Ok(Compression::H264(Box::new(H264Clip::new(kbps, config.fps))));
            #[cfg(not(feature = "real-h264"))]
            return Err(Error::InvalidParameter {
                name: "h264_kbps",
                expected: "none: H.264 needs finger-mouse-scenes' `real-h264` feature \
                           (native tools and tests only)",
                value: kbps.to_string(),
            });
        }
        let Some(q) = config.jpeg_quality else {
            return Ok(Compression::None);
        };
        match config.jpeg_codec {
            JpegCodec::Simulated => Ok(Compression::Simulated(Box::new(Jpeg::new(q)))),
            #[cfg(feature = "real-jpeg")]
            JpegCodec::Real => Ok(Compression::Real(JpegRoundTrip::with_chroma(
                q,
                config.jpeg_chroma == super::scene_config::Chroma::S422,
            ))),
            #[cfg(not(feature = "real-jpeg"))]
            JpegCodec::Real => Err(Error::InvalidParameter {
                name: "jpeg_codec",
                expected: "the simulated codec: the real JPEG codec needs finger-mouse's \
                           `real-jpeg` feature (native tools and tests only)",
                value: "Real".to_string(),
            }),
        }
    }

    /// Compresses the `w`×`h` RGBA frame in place.
    ///
    /// # Errors
    ///
    /// As [`JpegRoundTrip::apply`]; the simulated codec never fails.
    fn apply(&self, rgba: &mut [u8], w: usize, h: usize) -> Result<(), Error> {
        match self {
            Compression::None => {}
            Compression::Simulated(j) => j.apply(rgba, w, h),
            #[cfg(feature = "real-jpeg")]
            Compression::Real(j) => j.apply(rgba, w, h)?,
            // The clip's frames are encoded in order by `Scene::render_with`.
            #[cfg(feature = "real-h264")]
            Compression::H264(_) => {}
        }
        Ok(())
    }
}

impl fmt::Debug for Scene {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_struct("Scene")
            .field("name", &self.name)
            .field("seed", &self.seed)
            .field("config", &self.config)
            .field("len", &self.len())
            .field("distractor", &self.distractor)
            .finish_non_exhaustive()
    }
}

/// Least distance of the distractor from the path, px (60 px and a margin).
const DISTRACTOR_GAP: f32 = 62.0;

/// Rejects paths that are not finite or last more than 100 000 frames.
fn check_path(path: &Path) -> Result<(), Error> {
    if !path.is_finite() {
        return Err(Error::InvalidParameter {
            name: "path",
            expected: "finite waypoints",
            value: "a non-finite coordinate".to_string(),
        });
    }
    let dur = path.duration();
    if dur > 100_000.0 {
        return Err(Error::InvalidParameter {
            name: "path",
            expected: "at most 100000 frames long",
            value: finger_mouse::error::f32_text(dur),
        });
    }
    Ok(())
}

/// The cap centre on `path` at each of its `n` frames, and the hand anchor
/// that follows it with a lag, closing `share` of the way each frame (and
/// taking its jumps at once).
fn caps_and_anchors(path: &Path, body: &Body, n: usize, share: f32) -> (Vec<Vec2>, Vec<Vec2>) {
    let mut caps = Vec::with_capacity(n);
    let mut anchors = Vec::with_capacity(n);
    let mut lag = path.at(0.0);
    for i in 0..n {
        let a = path.at(i as f32);
        if i > 0 {
            let jmp = path.jumps_between(i as f32 - 1.0, i as f32);
            lag += jmp + share * (a - lag - jmp);
        }
        caps.push(a);
        anchors.push(lag + body.hand_lag_offset);
    }
    (caps, anchors)
}

impl Scene {
    /// A scene following any path (in pixels of the configured frame).
    ///
    /// # Errors
    ///
    /// [`Error::Dimensions`] or [`Error::InvalidParameter`] if `config` is
    /// out of its documented ranges, and [`Error::InvalidParameter`] if the
    /// path has non-finite points, lasts more than 100 000 frames, or does
    /// not show at least half of the tape in frame 0, or if a distractor is
    /// asked for and there is no place for it ≥ 60 px from the path.
    pub fn from_path(path: Path, config: SceneConfig, seed: u64) -> Result<Scene, Error> {
        config.check()?;
        Scene::build("custom".to_string(), path, config, seed, 1.0)
    }

    /// The scene of `path` with a checked `config`; a distractor, if any,
    /// lies at least `62 · distractor_scale` px from the path.
    pub(super) fn build(
        name: String,
        path: Path,
        config: SceneConfig,
        seed: u64,
        distractor_scale: f32,
    ) -> Result<Scene, Error> {
        check_path(&path)?;
        let mut body = Body::new(config.tape_size, config.width, config.height);
        let mut share = HAND_LAG;
        if config.stage != Stage::Desk {
            body = facing_body(seed, body, config.tape_size / 16.0);
            // The same lag in time at any frame rate.
            share = 1.0 - libm::powf(1.0 - HAND_LAG, 30.0 / config.fps);
        }
        let n = path.duration().floor() as usize + 1;
        let (caps, anchors) = caps_and_anchors(&path, &body, n, share);
        let mut scene = Scene {
            name,
            seed,
            config,
            path,
            body,
            caps,
            tips: Vec::new(),
            anchors,
            truth: Vec::new(),
            distractor: None,
            background: Vec::new(),
            facing: None,
            noise: SensorNoise::new(seed),
            compression: Compression::new(&config)?,
        };
        let poses: Vec<Pose> = (0..n).map(|i| scene.pose_at(i as f32)).collect();
        scene.tips = poses.iter().map(|p| p.tape_centroid(body.r)).collect();
        scene.truth = poses
            .iter()
            .zip(&scene.tips)
            .map(|(&p, &tip)| (scene.visible_fraction(p) >= 0.5).then_some(tip))
            .collect();
        if scene.truth[0].is_none() {
            return Err(Error::InvalidParameter {
                name: "path",
                expected: "a path whose start shows the tape (at least half of it in the frame)",
                value: finger_mouse::error::point_text(scene.caps[0].x, scene.caps[0].y),
            });
        }
        if config.stage != Stage::Desk {
            scene.set_facing_world(None);
            return Ok(scene);
        }
        if config.distractor {
            let (w, h, tape) = (config.width, config.height, config.tape_size);
            let gap = DISTRACTOR_GAP * distractor_scale;
            scene.distractor = Some(place_distractor(&scene.caps, w, h, tape, gap)?);
        }
        let (w, h) = (config.width as usize, config.height as usize);
        let distractor = scene.distractor.map(|d| (d, DISTRACTOR));
        scene.background = desk(w, h, config.tape_size, seed, distractor);
        Ok(scene)
    }

    /// Builds the facing stage's world (the scene must be on it), with the
    /// look-alike mug of colour `mug` (8-bit sRGB) if given, else the
    /// config's red one if it asks for a distractor.
    pub(super) fn set_facing_world(&mut self, mug: Option<[f32; 3]>) {
        let Stage::Facing(setup) = self.config.stage else {
            return;
        };
        let n = self.len();
        let world = FacingWorld::new(
            &setup,
            &self.config,
            self.seed,
            &self.body,
            n,
            |i| PoseGeom::new(self.pose_at(i as f32), &self.body),
            (mug, &self.caps),
        );
        self.distractor = world.mug_box();
        self.facing = Some(Arc::new(world));
    }

    /// The scene's name ("custom" for [`Scene::from_path`]).
    pub fn name(&self) -> &str {
        &self.name
    }

    /// The seed it was made with.
    pub fn seed(&self) -> u64 {
        self.seed
    }

    /// Its look.
    pub fn config(&self) -> &SceneConfig {
        &self.config
    }

    /// The fingertip's path, in pixels: the centre of the finger's rounded
    /// cap (the truth is the tape's centroid, just behind it).
    pub fn path(&self) -> &Path {
        &self.path
    }

    /// Number of frames.
    pub fn len(&self) -> usize {
        self.tips.len()
    }

    /// Always false: a scene has at least one frame.
    pub fn is_empty(&self) -> bool {
        self.tips.is_empty()
    }

    /// Frame width in pixels.
    pub fn width(&self) -> u32 {
        self.config.width
    }

    /// Frame height in pixels.
    pub fn height(&self) -> u32 {
        self.config.height
    }

    /// Frames per second.
    pub fn fps(&self) -> f32 {
        self.config.fps
    }

    /// Side of the tape band in pixels.
    pub fn tape_size(&self) -> f32 {
        self.config.tape_size
    }

    /// The centroid of the tape in frame `i`, or `None` when less than half
    /// of the tape is in view or `i` is past the end (see the module docs).
    pub fn truth(&self, i: usize) -> Option<(f32, f32)> {
        self.truth.get(i).copied().flatten().map(Into::into)
    }

    /// The centroid of the tape in frame `i` whether in view or not (`None`
    /// only past the end).
    pub fn tip(&self, i: usize) -> Option<(f32, f32)> {
        self.tips.get(i).copied().map(Into::into)
    }

    /// The starting window: a square `ceil(tape_size) + 2` pixels wide,
    /// centred on `truth(0)` (moved inside the frame if needed).
    pub fn initial_box(&self) -> Rect {
        self.box_around(self.truth[0].unwrap_or(self.tips[0]))
    }

    /// A square `ceil(tape_size) + 2` pixels wide centred on `c`, moved
    /// inside the frame if needed.
    pub(super) fn box_around(&self, c: Vec2) -> Rect {
        let side = (self.config.tape_size.ceil() as u32 + 2).min(self.width().min(self.height()));
        let r = Rect::centered(c.x, c.y, side, side);
        Rect::new(
            r.x.clamp(0, (self.width() - side) as i32),
            r.y.clamp(0, (self.height() - side) as i32),
            side,
            side,
        )
    }

    /// The bounding box of the red distractor, if the scene has one.
    pub fn distractor_box(&self) -> Option<Rect> {
        self.distractor
    }

    /// The pose at time `t` (frames): tip from the path, direction towards
    /// the lagging hand anchor (interpolated between frames).
    pub(super) fn pose_at(&self, t: f32) -> Pose {
        let last = self.anchors.len() - 1;
        let tc = clamp(t, 0.0, last as f32);
        let i0 = (tc.floor() as usize).min(last);
        let i1 = (i0 + 1).min(last);
        let f = tc - i0 as f32;
        let (p0, p1) = (self.anchors[i0], self.anchors[i1]);
        Pose::towards(&self.path, t, p0 + (p1 - p0) * f)
    }

    /// Fraction of the tape's area inside the frame.
    #[inline(never)]
    fn visible_fraction(&self, p: Pose) -> f32 {
        self.visible_fraction_where(p, |_| false)
    }

    /// Fraction of the area of the tape of pose `p` (the index's or the
    /// thumb's) inside the frame and not `hidden`.
    pub(super) fn visible_fraction_where(&self, p: Pose, hidden: impl Fn(Vec2) -> bool) -> f32 {
        const K: usize = 12;
        let r = self.body.r;
        let n = p.normal();
        let (w, h) = (self.width() as f32 - 0.5, self.height() as f32 - 0.5);
        let (mut inside, mut total) = (0u32, 0u32);
        for a in 0..K {
            let s = -r + (a as f32 + 0.5) * 2.0 * r / K as f32;
            for b in 0..K {
                let t = -r + (b as f32 + 0.5) * 2.0 * r / K as f32;
                if s < 0.0 && s * s + t * t > r * r {
                    continue;
                }
                total += 1;
                let q = p.a + p.d * s + n * t;
                if q.x >= -0.5 && q.x < w && q.y >= -0.5 && q.y < h && !hidden(q) {
                    inside += 1;
                }
            }
        }
        inside as f32 / total.max(1) as f32
    }

    /// The body's sizes.
    pub(super) fn body(&self) -> &Body {
        &self.body
    }

    /// Replaces the desk by one with a distractor of `colour` in `box_`.
    pub(super) fn redraw_desk(&mut self, distractor: Option<(Rect, [f32; 3])>) {
        let (w, h) = (self.width() as usize, self.height() as usize);
        self.distractor = distractor.map(|d| d.0);
        self.background = desk(w, h, self.config.tape_size, self.seed, distractor);
    }

    /// Renders frame `i` into `rgba` (tightly packed, `width × height × 4`
    /// bytes, alpha 255). On the desk it allocates nothing, unless the scene
    /// uses the real JPEG codec ([`JpegCodec::Real`]), whose encoder and
    /// decoder allocate their working memory on every frame. An H.264 scene
    /// ([`SceneConfig::h264_kbps`]) encodes its frames in order, once, as
    /// they are first asked for (the frames up to `i`), and decodes them
    /// forward from the last one decoded (from the start when `i` lies
    /// before it): frames asked for in order cost one encode and one decode
    /// each.
    ///
    /// # Errors
    ///
    /// [`Error::BufferLength`] if `rgba` is not `width × height × 4` bytes
    /// long, [`Error::InvalidParameter`] if `i` is not below [`Scene::len`],
    /// [`Error::Io`] if a real codec fails (it does not on frames of a
    /// valid scene).
    pub fn render_mut(&self, i: usize, rgba: &mut [u8]) -> Result<(), Error> {
        self.render_with(i, rgba, &|t| PoseGeom::new(self.pose_at(t), &self.body))
    }

    /// Renders frame `i` into `rgba` with the poses `pose(t)` gives for the
    /// instants `t` of each frame's exposure: the raw frame, then the codec.
    ///
    /// # Errors
    ///
    /// As [`Scene::render_mut`].
    pub(super) fn render_with(
        &self,
        i: usize,
        rgba: &mut [u8],
        pose: &dyn Fn(f32) -> PoseGeom,
    ) -> Result<(), Error> {
        self.check_frame(i, rgba)?;
        let (w, h) = (self.width() as usize, self.height() as usize);
        match &self.compression {
            #[cfg(feature = "real-h264")]
            Compression::H264(clip) => clip.frame(i, rgba, (w, h), |j, buf| {
                self.raw_frame(j, buf, pose);
                Ok(())
            }),
            c => {
                self.raw_frame(i, rgba, pose);
                c.apply(rgba, w, h)
            }
        }
    }

    /// Renders frame `i` before any codec: the background, the poses of
    /// one exposure, the light, the noise.
    fn raw_frame(&self, i: usize, rgba: &mut [u8], pose: &dyn Fn(f32) -> PoseGeom) {
        let blur = self.config.motion_blur;
        match &self.facing {
            None => {
                let exposure = Exposure::new(&self.path, i as f32, blur);
                let mut poses = [PoseGeom::default(); MAX_SUBSTEPS];
                for (j, pg) in poses.iter_mut().enumerate().take(exposure.len()) {
                    *pg = pose(exposure.time(j));
                }
                rgba.copy_from_slice(&self.background);
                let (w, h) = (self.width() as usize, self.height() as usize);
                draw_poses(
                    &poses[..exposure.len()],
                    &self.body,
                    &HandPaint::DESK,
                    rgba,
                    w,
                    h,
                );
                let g = gains(&self.config, i, self.len());
                let c = &self.config;
                self.noise.apply(i, g, c.noise_sigma, c.shot_noise, rgba);
            }
            Some(world) => {
                let exposure = Exposure::with_cap(&self.path, i as f32, blur, FACING_SUBSTEPS);
                let mut poses = [PoseGeom::default(); FACING_SUBSTEPS];
                for (j, pg) in poses.iter_mut().enumerate().take(exposure.len()) {
                    *pg = pose(exposure.time(j));
                }
                world.render(i, &poses[..exposure.len()], &self.body, &self.noise, rgba);
            }
        }
    }

    /// Checks that `rgba` is a frame of this scene and `i` one of its
    /// frames.
    ///
    /// # Errors
    ///
    /// As [`Scene::render_mut`].
    fn check_frame(&self, i: usize, rgba: &[u8]) -> Result<(), Error> {
        let (w, h) = (self.width() as usize, self.height() as usize);
        if rgba.len() != w * h * 4 {
            return Err(Error::BufferLength {
                expected: w * h * 4,
                actual: rgba.len(),
            });
        }
        if i >= self.len() {
            return Err(Error::InvalidParameter {
                name: "frame",
                expected: "an index below the scene's length",
                value: format!("{i} (length {})", self.len()),
            });
        }
        Ok(())
    }

    /// What the pixel at `(x, y)` of frame `i` shows ([`Label`]): from the
    /// scene's geometry at the frame's time (the middle of its exposure),
    /// not from its colours. Frames past the end are the last frame.
    ///
    /// ```
    /// use finger_mouse_scenes::{Label, Scene};
    /// let s = Scene::named_with_size("point/red", 201, 640, 480).unwrap();
    /// let (x, y) = s.truth(0).unwrap();
    /// assert_eq!(s.label_at(0, x, y), Label::Tape);
    /// let (lx, ly) = s.lips(0).unwrap();
    /// assert_eq!(s.label_at(0, lx, ly + 2.0), Label::Lips);
    /// ```
    pub fn label_at(&self, i: usize, x: f32, y: f32) -> Label {
        self.label_with(i, Vec2::new(x, y), &|t| {
            PoseGeom::new(self.pose_at(t), &self.body)
        })
    }

    /// [`Scene::label_at`] with the poses `pose` gives.
    pub(super) fn label_with(&self, i: usize, p: Vec2, pose: &dyn Fn(f32) -> PoseGeom) -> Label {
        let i = i.min(self.len() - 1);
        let paint = self.facing.as_ref().map_or(&HandPaint::DESK, |w| w.paint());
        match pose(i as f32).part_at(p, &self.body, paint) {
            Some(HandPart::Tape) => return Label::Tape,
            Some(HandPart::ThumbTape) => return Label::ThumbTape,
            Some(HandPart::Skin) => return Label::Hand,
            Some(HandPart::Sleeve) => return Label::Clothes,
            None => {}
        }
        if let Some(world) = &self.facing {
            return world.label_behind(i, p);
        }
        match self.distractor {
            Some(d)
                if super::desk::distractor_distance(&d, self.config.tape_size / 16.0, p) < 0.0 =>
            {
                Label::Lookalike
            }
            _ => Label::Desk,
        }
    }

    /// Where the lips' centre is in frame `i` (px), on the facing stage;
    /// `None` on the desk.
    pub fn lips(&self, i: usize) -> Option<(f32, f32)> {
        let world = self.facing.as_ref()?;
        Some(world.lips_at(i).into())
    }

    /// The facing stage's world, if the scene is on it.
    pub(super) fn facing_world(&self) -> Option<&FacingWorld> {
        self.facing.as_deref()
    }

    /// The H.264 bitstream's bytes over the first `frames` frames (encoding
    /// them if need be), or `None` for a scene without H.264.
    ///
    /// # Errors
    ///
    /// As [`Scene::render_mut`].
    #[cfg(all(test, feature = "real-h264"))]
    pub(super) fn h264_bytes(&self, frames: usize) -> Result<Option<usize>, Error> {
        let Compression::H264(clip) = &self.compression else {
            return Ok(None);
        };
        let size = (self.width() as usize, self.height() as usize);
        let pose = |t: f32| PoseGeom::new(self.pose_at(t), &self.body);
        let bytes = clip.encoded_bytes(frames.min(self.len()), size, |j, buf| {
            self.raw_frame(j, buf, &pose);
            Ok(())
        })?;
        Ok(Some(bytes))
    }

    /// A zeroed frame buffer of this scene's size.
    #[cfg(test)]
    pub(super) fn blank_frame(&self) -> Vec<u8> {
        vec![0u8; self.width() as usize * self.height() as usize * 4]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn truth_lies_on_red_tape() {
        for &name in super::super::SCENE_NAMES {
            if name.starts_with("blur") {
                continue;
            }
            let s = Scene::named(name, 3).unwrap();
            let mut rgba = s.blank_frame();
            let (w, h) = (s.width() as f32, s.height() as f32);
            let mut checked = 0;
            for i in (0..s.len()).step_by(3) {
                let Some((x, y)) = s.truth(i) else { continue };
                if x < 1.0 || y < 1.0 || x > w - 2.0 || y > h - 2.0 {
                    continue;
                }
                s.render_mut(i, &mut rgba).unwrap();
                let k = (y.round() as usize * s.width() as usize + x.round() as usize) * 4;
                let (r, g, b) = (rgba[k] as f32, rgba[k + 1] as f32, rgba[k + 2] as f32);
                assert!(
                    r > 100.0 && r > 2.5 * g && r > 2.5 * b,
                    "{name} frame {i} at ({x}, {y}): {r} {g} {b}"
                );
                checked += 1;
            }
            assert!(checked > s.len() / 4, "{name}: {checked}");
        }
    }

    /// The centroid of the clearly red pixels around the truth, minus the
    /// truth, along and across the finger, in tape widths, averaged over the
    /// frames with the whole tape in view.
    fn red_centroid_offset(s: &Scene) -> (f32, f32) {
        let mut rgba = s.blank_frame();
        let (w, h) = (s.width() as usize, s.height() as usize);
        let (mut along, mut across, mut frames) = (0.0, 0.0, 0.0);
        for i in (0..s.len()).step_by(5) {
            let p = s.pose_at(i as f32);
            let Some(truth) = s.truth(i) else { continue };
            if s.visible_fraction(p) < 1.0 {
                continue;
            }
            s.render_mut(i, &mut rgba).unwrap();
            let truth = Vec2::from(truth);
            let reach = 2.0 * s.tape_size();
            let (lo, hi) = (truth - reach, truth + reach);
            let (mut n, mut sum) = (0.0, Vec2::ZERO);
            for y in lo.y.max(0.0) as usize..(hi.y as usize).min(h) {
                for x in lo.x.max(0.0) as usize..(hi.x as usize).min(w) {
                    let k = (y * w + x) * 4;
                    let (r, g, b) = (rgba[k] as f32, rgba[k + 1] as f32, rgba[k + 2] as f32);
                    if r > 100.0 && r > 2.5 * g && r > 2.5 * b {
                        n += 1.0;
                        sum += Vec2::new(x as f32, y as f32);
                    }
                }
            }
            let off = sum / n - truth;
            along += off.dot(p.d);
            across += off.dot(p.normal());
            frames += 1.0;
        }
        assert!(frames > 20.0, "{frames}");
        let t = s.tape_size() * frames;
        (along / t, across / t)
    }

    #[test]
    fn truth_is_the_centroid_of_the_red_tape() {
        for (name, w, h) in [("518", 352, 240), ("osu", 640, 480), ("518", 1280, 720)] {
            let k = (w as f32 / 352.0).min(h as f32 / 240.0);
            let c = SceneConfig {
                width: w,
                height: h,
                tape_size: 16.0 * k,
                noise_sigma: 0.0,
                ..SceneConfig::default()
            };
            let s = Scene::with_config(name, 1, c).unwrap();
            let (along, across) = red_centroid_offset(&s);
            // The cap's centre would be 0.047 tape widths off along.
            assert!(along.abs() < 0.01, "{name} {w}×{h}: {along} along");
            assert!(across.abs() < 0.03, "{name} {w}×{h}: {across} across");
        }
    }

    #[test]
    fn blurred_truth_is_reddish() {
        let s = Scene::named("blur-noise-jpeg", 3).unwrap();
        let mut rgba = s.blank_frame();
        let mut red = 0;
        let mut total = 0;
        for i in 0..s.len() {
            let Some((x, y)) = s.truth(i) else { continue };
            s.render_mut(i, &mut rgba).unwrap();
            let k = (y.round() as usize * s.width() as usize + x.round() as usize) * 4;
            total += 1;
            if rgba[k] as i32 > rgba[k + 1] as i32 + 40 {
                red += 1;
            }
        }
        assert!(red * 10 > total * 8, "{red} of {total}");
    }

    #[test]
    fn real_jpeg_round_trip_changes_pixels_but_not_the_scene() {
        let plain = SceneConfig {
            noise_sigma: 0.0,
            ..SceneConfig::default()
        };
        let real = SceneConfig {
            jpeg_quality: Some(45),
            jpeg_codec: JpegCodec::Real,
            ..plain
        };
        let simulated = SceneConfig {
            jpeg_codec: JpegCodec::Simulated,
            ..real
        };
        let [a, b, c] = [plain, real, simulated].map(|c| Scene::with_config("518", 2, c).unwrap());
        let mut frames = [a.blank_frame(), a.blank_frame(), a.blank_frame()];
        for (s, f) in [&a, &b, &c].into_iter().zip(&mut frames) {
            s.render_mut(40, f).unwrap();
        }
        let [x, y, z] = &frames;
        assert_eq!(b.truth(40), a.truth(40));
        assert_eq!(x.len(), y.len());
        let changed = x.iter().zip(y).filter(|(p, q)| p != q).count();
        assert!(changed > x.len() / 4, "{changed}");
        assert_ne!(y, z, "the real codec is not the simulated one");
        assert!(y.chunks_exact(4).all(|p| p[3] == 255));
        // Rendering a frame again gives the same bytes.
        let mut again = a.blank_frame();
        b.clone().render_mut(40, &mut again).unwrap();
        assert_eq!(&again, y);
    }

    #[test]
    fn deterministic_rendering() {
        let a = Scene::named("distractor", 5).unwrap();
        let b = Scene::named("distractor", 5).unwrap();
        let c = Scene::named("distractor", 6).unwrap();
        let (mut x, mut y, mut z) = (a.blank_frame(), a.blank_frame(), a.blank_frame());
        // Render order does not matter.
        a.render_mut(30, &mut x).unwrap();
        b.render_mut(10, &mut y).unwrap();
        b.render_mut(30, &mut y).unwrap();
        c.render_mut(30, &mut z).unwrap();
        assert_eq!(x, y);
        assert_ne!(x, z);
        assert!(x.chunks_exact(4).all(|p| p[3] == 255));
        // Different frames of one scene differ in noise even at rest.
        a.render_mut(0, &mut x).unwrap();
        a.render_mut(1, &mut y).unwrap();
        assert_ne!(x, y);
    }

    #[test]
    fn rejects_bad_input() {
        let s = Scene::named("518", 0).unwrap();
        let mut small = vec![0u8; 10];
        assert!(matches!(
            s.render_mut(0, &mut small),
            Err(Error::BufferLength { actual: 10, .. })
        ));
        let mut rgba = s.blank_frame();
        assert!(s.render_mut(s.len(), &mut rgba).is_err());
        assert!(matches!(
            Scene::named("nope", 0),
            Err(Error::UnknownName { kind: "scene", .. })
        ));
        assert!(matches!(
            Scene::named_with_size("518", 0, 0, 10),
            Err(Error::Dimensions { .. })
        ));
        let c = SceneConfig {
            noise_sigma: f32::NAN,
            ..SceneConfig::default()
        };
        assert!(Scene::with_config("518", 0, c).is_err());
        let c = SceneConfig {
            jpeg_quality: Some(0),
            ..SceneConfig::default()
        };
        assert!(Scene::with_config("518", 0, c).is_err());
        let p = Path::new((f32::NAN, 0.0)).line_to((1.0, 1.0), 3.0);
        assert!(Scene::from_path(p, SceneConfig::default(), 0).is_err());
        let p = Path::new((-100.0, 0.0));
        assert!(Scene::from_path(p, SceneConfig::default(), 0).is_err());
        let p = Path::new((100.0, 100.0)).pause(1e9);
        assert!(Scene::from_path(p, SceneConfig::default(), 0).is_err());
    }
}
