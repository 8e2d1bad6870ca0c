//! `finger-mouse synth --scene NAME --out clip.y4m [--truth truth.json]
//! [--seed S] [--size WxH] [--stamp]`: a synthetic scene as a YUV4MPEG2
//! clip, and its exact truth as JSON ([`TruthFile`]); `--stamp` writes each
//! frame's index into its top-left corner
//! ([`finger_mouse_tools::frame_stamp`]).

use crate::CliError;
use crate::flags;
use finger_mouse::scenes::Scene;
use finger_mouse::{Error, Rect, y4m};
use finger_mouse_tools::frame_stamp;
use lexopt::Parser;
use serde::Serialize;
use serde_json::value::RawValue;
use std::io::BufWriter;

/// The flags of `synth`.
struct Options {
    /// `--scene`: a name of [`finger_mouse::scenes::SCENE_NAMES`] or of
    /// [`finger_mouse::scenes::FAMILY_SCENE_NAMES`] (the held-out scenes).
    scene: String,
    /// `--out`: the clip's file.
    out: String,
    /// `--truth`: the truth file, if wanted.
    truth: Option<String>,
    /// `--seed` (default 1).
    seed: u64,
    /// `--size WxH` (default: the scene's own size).
    size: Option<(u32, u32)>,
    /// `--stamp`: each frame's index in its top-left corner.
    stamp: bool,
}

/// Reads the flags of `synth` and writes the clip and the truth file.
///
/// # Errors
///
/// A usage error, or an unknown scene or a file that cannot be written.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let options = parse(parser)?;
    let scene = match options.size {
        None => Scene::named(&options.scene, options.seed)?,
        Some((w, h)) => Scene::named_with_size(&options.scene, options.seed, w, h)?,
    };
    let out = &options.out;
    let file =
        std::fs::File::create(out).map_err(|e| Error::Io(format!("cannot create {out}: {e}")))?;
    let (w, h) = (scene.width(), scene.height());
    y4m::write_scene_with(&scene, BufWriter::new(file), |i, rgba| {
        if options.stamp {
            frame_stamp::stamp_mut(rgba, w, h, i as u32);
        }
    })?;
    if let Some(path) = &options.truth {
        let json = TruthFile::new(&scene, &options.scene, options.seed).to_json()?;
        std::fs::write(path, json).map_err(|e| Error::Io(format!("cannot write {path}: {e}")))?;
    }
    eprintln!(
        "finger-mouse: wrote {} frames of '{}' ({}×{}) to {out}",
        scene.len(),
        options.scene,
        scene.width(),
        scene.height()
    );
    Ok(())
}

/// Reads the flags of `synth`.
fn parse(parser: &mut Parser) -> Result<Options, CliError> {
    let (mut scene, mut out, mut truth, mut seed, mut size) = (None, None, None, None, None);
    let mut stamp = false;
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "scene" => flags::value(parser, "scene", &mut scene)?,
            "out" => flags::value(parser, "out", &mut out)?,
            "truth" => flags::value(parser, "truth", &mut truth)?,
            "seed" => flags::number(parser, "seed", &mut seed)?,
            "size" => flags::parsed(parser, "size", &mut size, parse_size)?,
            "stamp" => flags::switch("stamp", &mut stamp)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    Ok(Options {
        scene: flags::required(scene, "scene")?,
        out: flags::required(out, "out")?,
        truth,
        seed: seed.unwrap_or(1),
        size,
        stamp,
    })
}

/// `WxH` in pixels, e.g. `640x480`.
fn parse_size(s: &str) -> Result<(u32, u32), CliError> {
    s.split_once('x')
        .and_then(|(w, h)| Some((w.parse().ok()?, h.parse().ok()?)))
        .ok_or_else(|| CliError::usage(format!("--size {s}: expected WxH, e.g. 640x480")))
}

/// The truth file of `synth --truth`, one JSON object on one line:
///
/// ```text
/// {"scene":"518","seed":1,"width":352,"height":240,"fps":30,"tapeSize":16,
///  "initialBox":{"x":99,"y":56,"width":18,"height":18},
///  "truth":[[107.720,64.070],…,null,…]}
/// ```
///
/// `truth[i]` is the exact tape centre (the centroid of its area) of frame
/// `i` in pixels, `null` while the tape is out of view. The numbers are written as the file has always
/// had them (and scripts may compare as text): `fps` and `tapeSize` as Rust
/// displays an `f32` (`30`, `29.09091`), the centres to 3 decimals; serde's
/// own float output would write `30.0` and `107.72`, hence [`RawValue`].
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct TruthFile<'a> {
    /// The scene's name.
    scene: &'a str,
    /// The scene's seed.
    seed: u64,
    /// Frame width, px.
    width: u32,
    /// Frame height, px.
    height: u32,
    /// Frames per second.
    fps: Box<RawValue>,
    /// The tape's side, px.
    tape_size: Box<RawValue>,
    /// The window to start tracking from in frame 0.
    initial_box: InitialBox,
    /// The tape centre per frame.
    truth: Vec<Option<[Box<RawValue>; 2]>>,
}

/// [`Rect`] as the truth file writes it.
#[derive(Serialize)]
struct InitialBox {
    /// Column of the left-most pixel.
    x: i32,
    /// Row of the top-most pixel.
    y: i32,
    /// Columns.
    width: u32,
    /// Rows.
    height: u32,
}

impl From<Rect> for InitialBox {
    fn from(b: Rect) -> Self {
        InitialBox {
            x: b.x,
            y: b.y,
            width: b.width,
            height: b.height,
        }
    }
}

impl<'a> TruthFile<'a> {
    /// The truth of `scene`, made by `Scene::named(name, seed)`.
    fn new(scene: &Scene, name: &'a str, seed: u64) -> Self {
        let centre = |(x, y): (f32, f32)| [number(format!("{x:.3}")), number(format!("{y:.3}"))];
        TruthFile {
            scene: name,
            seed,
            width: scene.width(),
            height: scene.height(),
            fps: number(scene.fps().to_string()),
            tape_size: number(scene.tape_size().to_string()),
            initial_box: scene.initial_box().into(),
            truth: (0..scene.len())
                .map(|i| scene.truth(i).map(centre))
                .collect(),
        }
    }

    /// The file's text: the object and a newline.
    fn to_json(&self) -> Result<String, Error> {
        let mut json = serde_json::to_string(self)
            .map_err(|e| Error::Io(format!("cannot write the truth of {}: {e}", self.scene)))?;
        json.push('\n');
        Ok(json)
    }
}

/// A JSON number written as `text`, which is a finite number formatted by
/// Rust (so valid JSON; anything else is written as `null`).
fn number(text: String) -> Box<RawValue> {
    RawValue::from_string(text).unwrap_or_else(|_| RawValue::NULL.to_owned())
}
