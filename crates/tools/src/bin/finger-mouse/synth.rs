//! `finger-mouse synth (NAME | --scene NAME | --hand NAME [--thumb-tape
//! blue|green]) --out clip.y4m [--truth truth.json] [--seed S] [--size WxH]
//! [--stamp] [--path X,Y[,FRAMES[,HOLD]];…]` (the tip's path, see
//! [`crate::waypoints`]): a synthetic scene as a YUV4MPEG2 clip (a facing scene's
//! codec, H.264 or MJPEG, baked into its frames), and its exact truth
//! as JSON ([`TruthFile`], or for a two-marker scene of `--hand`,
//! [`HandTruthFile`]); `--stamp` writes each frame's index into its
//! top-left corner ([`finger_mouse_scenes::frame_stamp`]); `--path` gives
//! the fingertip its own way, through waypoints in the clip's pixels, on the
//! named scene's look ([`crate::waypoints`]): what a browser test needs to rest the
//! cursor on its page's targets.

use crate::CliError;
use crate::flags;
use finger_mouse::{Error, Rect, y4m};
use finger_mouse_scenes::{
    BLUE_TAPE, DEFAULT_HEIGHT, DEFAULT_WIDTH, GREEN_TAPE, HAND_FAMILY_NAMES, HandScene, Path,
    Scene, SceneConfig, frame_stamp,
};
use lexopt::Parser;
use serde::Serialize;
use serde_json::value::RawValue;
use std::io::BufWriter;

/// The flags of `synth`.
struct Options {
    /// `--scene` (or the name alone): a name of
    /// [`finger_mouse_scenes::SCENE_NAMES`], of
    /// [`finger_mouse_scenes::FAMILY_SCENE_NAMES`] (the held-out scenes) or
    /// of [`finger_mouse_scenes::FACING_SCENE_NAMES`]; or `--hand` (or the
    /// name alone, its family a gesture script's): a name of
    /// [`finger_mouse_scenes::HAND_SCENE_NAMES`], or a gesture family with a
    /// facing look.
    scene: String,
    /// Whether `--hand` named it.
    hand: bool,
    /// `--thumb-tape`: the thumb tape's colour (default blue).
    thumb_tape: [u8; 3],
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
    /// `--path`: the tip's own way through waypoints (see [`crate::waypoints`]).
    path: Option<Path>,
}

/// Reads the flags of `synth` and writes the clip and the truth file.
///
/// # Errors
///
/// A usage error, or an unknown scene or a file that cannot be written.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let options = parse(parser)?;
    if options.hand {
        return run_hand(&options);
    }
    let scene = match (&options.path, options.size) {
        (Some(path), size) => on_path(&options.scene, path.clone(), options.seed, size)?,
        (None, None) => Scene::named(&options.scene, options.seed)?,
        (None, Some((w, h))) => Scene::named_with_size(&options.scene, options.seed, w, h)?,
    };
    let out = &options.out;
    let (w, h) = (scene.width(), scene.height());
    finger_mouse_scenes::write_scene_with(&scene, create(out)?, |i, rgba| {
        if options.stamp {
            frame_stamp::stamp_mut(rgba, w, h, i as u32);
        }
    })?;
    if let Some(path) = &options.truth {
        let json = TruthFile::new(&scene, &options.scene, options.seed).to_json()?;
        write(path, json)?;
    }
    wrote(scene.len(), &options, (w, h));
    Ok(())
}

/// `synth --hand`: the two-marker scene's clip and truth.
fn run_hand(options: &Options) -> Result<(), CliError> {
    let (w, h) = options.size.unwrap_or((352, 240));
    let scene = HandScene::named_with_size(&options.scene, options.seed, w, h)?
        .with_thumb_tape(options.thumb_tape);
    let mut out = y4m::Writer::new(create(&options.out)?, w, h, scene.fps() as u32, 1)?;
    let mut rgba = vec![0u8; w as usize * h as usize * 4];
    for i in 0..scene.len() {
        scene.render_mut(i, &mut rgba)?;
        if options.stamp {
            frame_stamp::stamp_mut(&mut rgba, w, h, i as u32);
        }
        out.write_rgba(&rgba)?;
    }
    out.flush()?;
    if let Some(path) = &options.truth {
        let json = HandTruthFile::new(&scene, &options.scene, options.seed).to_json()?;
        write(path, json)?;
    }
    wrote(scene.len(), options, (w, h));
    Ok(())
}

/// The named scene's look (its stage, tape, lighting; the tape scaled as
/// [`Scene::named_with_size`] scales it) at `size`, its tip on `path`.
fn on_path(name: &str, path: Path, seed: u64, size: Option<(u32, u32)>) -> Result<Scene, Error> {
    let mut c = SceneConfig::named(name)?;
    if let Some((w, h)) = size {
        let k = (w as f32 / DEFAULT_WIDTH as f32).min(h as f32 / DEFAULT_HEIGHT as f32);
        c.width = w;
        c.height = h;
        c.tape_size = (c.tape_size * k).clamp(4.0, 128.0);
    }
    Scene::from_path(path, c, seed)
}

/// The clip's file, buffered.
fn create(out: &str) -> Result<BufWriter<std::fs::File>, Error> {
    let file =
        std::fs::File::create(out).map_err(|e| Error::Io(format!("cannot create {out}: {e}")))?;
    Ok(BufWriter::new(file))
}

/// Writes the truth file.
fn write(path: &str, json: String) -> Result<(), Error> {
    std::fs::write(path, json).map_err(|e| Error::Io(format!("cannot write {path}: {e}")))
}

/// Says what was written.
fn wrote(frames: usize, options: &Options, (w, h): (u32, u32)) {
    eprintln!(
        "finger-mouse: wrote {frames} frames of '{}' ({w}×{h}) to {}",
        options.scene, options.out
    );
}

/// Reads the flags of `synth`.
fn parse(parser: &mut Parser) -> Result<Options, CliError> {
    let (mut scene, mut out, mut truth, mut seed, mut size) = (None, None, None, None, None);
    let (mut hand, mut thumb_tape) = (None, None);
    let mut stamp = false;
    let mut path = None;
    let mut positional: Option<String> = None;
    while let Some(word) = flags::next_word(parser)? {
        let flag = match word {
            flags::Word::Flag(flag) => flag,
            flags::Word::Value(name) if positional.is_none() => {
                positional = Some(name);
                continue;
            }
            flags::Word::Value(name) => {
                return Err(CliError::usage(format!("unexpected argument '{name}'")));
            }
        };
        match flag.as_str() {
            "scene" => flags::value(parser, "scene", &mut scene)?,
            "hand" => flags::value(parser, "hand", &mut hand)?,
            "thumb-tape" => flags::parsed(parser, "thumb-tape", &mut thumb_tape, parse_tape)?,
            "out" => flags::value(parser, "out", &mut out)?,
            "truth" => flags::value(parser, "truth", &mut truth)?,
            "seed" => flags::number(parser, "seed", &mut seed)?,
            "size" => flags::parsed(parser, "size", &mut size, parse_size)?,
            "stamp" => flags::switch("stamp", &mut stamp)?,
            "path" => flags::parsed(parser, "path", &mut path, crate::waypoints::path)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    if let Some(name) = positional {
        if scene.is_some() || hand.is_some() {
            return Err(CliError::usage(
                "give the scene once: NAME, --scene or --hand",
            ));
        }
        // A two-marker scene's family is a gesture script's.
        let family = name.split_once('/').map_or("", |(f, _)| f);
        if HAND_FAMILY_NAMES.contains(&family) {
            hand = Some(name);
        } else {
            scene = Some(name);
        }
    }
    let is_hand = hand.is_some();
    let scene = match (scene, hand) {
        (Some(_), Some(_)) => return Err(CliError::usage("give --scene or --hand, not both")),
        (scene, None) => flags::required(scene, "scene")?,
        (None, Some(hand)) => hand,
    };
    if thumb_tape.is_some() && !is_hand {
        return Err(CliError::usage("--thumb-tape is for a --hand scene"));
    }
    if path.is_some() && is_hand {
        return Err(CliError::usage(
            "--path is for a one-marker scene, not --hand",
        ));
    }
    Ok(Options {
        scene,
        hand: is_hand,
        thumb_tape: thumb_tape.unwrap_or(BLUE_TAPE),
        out: flags::required(out, "out")?,
        truth,
        seed: seed.unwrap_or(1),
        size,
        stamp,
        path,
    })
}

/// `blue` or `green`.
fn parse_tape(s: &str) -> Result<[u8; 3], CliError> {
    match s {
        "blue" => Ok(BLUE_TAPE),
        "green" => Ok(GREEN_TAPE),
        _ => Err(CliError::usage(format!(
            "--thumb-tape {s}: expected blue or green"
        ))),
    }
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

/// A point to 3 decimals.
fn centre((x, y): (f32, f32)) -> [Box<RawValue>; 2] {
    [number(format!("{x:.3}")), number(format!("{y:.3}"))]
}

/// The truth file of `synth --hand --truth`, one JSON object on one line:
///
/// ```text
/// {"scene":"click/clean","seed":1,"width":352,"height":240,"fps":30,"tapeSize":16,
///  "initialBox":{…},"truth":[[107.720,64.070],…],"thumbBox":{…},
///  "thumb":[[…],…,null,…],"pressed":[0,0,1,…],"scrollDy":[0,…,-2.125,…]}
/// ```
///
/// The fields of [`TruthFile`] (its `truth` the index's), and more:
/// `truth[i]` and `thumb[i]` are the tapes' centres (null while less than
/// half of a tape is in view or uncovered), `pressed[i]` the script's pinch
/// (0/1), `scrollDy[i]` its intended scroll this frame (camera px, down
/// positive), as [`HandScene`] gives them.
#[derive(Serialize)]
#[serde(rename_all = "camelCase")]
struct HandTruthFile<'a> {
    /// The scene's name, the index's initial box and the common fields.
    #[serde(flatten)]
    common: TruthFile<'a>,
    /// The thumb's starting window.
    thumb_box: InitialBox,
    /// The thumb tape's centre per frame.
    thumb: Vec<Option<[Box<RawValue>; 2]>>,
    /// The script's pinch per frame, 0 or 1.
    pressed: Vec<u8>,
    /// The intended scroll per frame, 3 decimals.
    scroll_dy: Vec<Box<RawValue>>,
}

impl<'a> HandTruthFile<'a> {
    /// The truth of `scene`, made by `HandScene::named_with_size(name, seed, …)`.
    fn new(scene: &HandScene, name: &'a str, seed: u64) -> Self {
        let n = scene.len();
        let clip = Clip {
            size: (scene.width(), scene.height()),
            fps: scene.fps(),
            tape_size: scene.tape_size(),
            initial_box: scene.initial_box(),
        };
        let truth = (0..n).map(|i| scene.index_truth(i).map(centre)).collect();
        HandTruthFile {
            common: TruthFile::of(name, seed, clip, truth),
            thumb_box: scene.thumb_box().into(),
            thumb: (0..n).map(|i| scene.thumb_truth(i).map(centre)).collect(),
            pressed: (0..n).map(|i| scene.pressed(i) as u8).collect(),
            scroll_dy: (0..n)
                .map(|i| number(format!("{:.3}", scene.scroll_dy(i))))
                .collect(),
        }
    }

    /// The file's text: the object and a newline.
    fn to_json(&self) -> Result<String, Error> {
        json_line(self, self.common.scene)
    }
}

/// What a truth file says of a clip besides its truth.
struct Clip {
    size: (u32, u32),
    fps: f32,
    tape_size: f32,
    initial_box: Rect,
}

impl<'a> TruthFile<'a> {
    /// The truth of `scene`, made by `Scene::named(name, seed)`.
    fn new(scene: &Scene, name: &'a str, seed: u64) -> Self {
        let clip = Clip {
            size: (scene.width(), scene.height()),
            fps: scene.fps(),
            tape_size: scene.tape_size(),
            initial_box: scene.initial_box(),
        };
        let truth = (0..scene.len())
            .map(|i| scene.truth(i).map(centre))
            .collect();
        TruthFile::of(name, seed, clip, truth)
    }

    /// The file of the clip `name` with `seed`.
    fn of(name: &'a str, seed: u64, clip: Clip, truth: Vec<Option<[Box<RawValue>; 2]>>) -> Self {
        TruthFile {
            scene: name,
            seed,
            width: clip.size.0,
            height: clip.size.1,
            fps: number(clip.fps.to_string()),
            tape_size: number(clip.tape_size.to_string()),
            initial_box: clip.initial_box.into(),
            truth,
        }
    }

    /// The file's text: the object and a newline.
    fn to_json(&self) -> Result<String, Error> {
        json_line(self, self.scene)
    }
}

/// `truth` of `scene` as a line of JSON.
fn json_line(truth: &impl Serialize, scene: &str) -> Result<String, Error> {
    let mut json = serde_json::to_string(truth)
        .map_err(|e| Error::Io(format!("cannot write the truth of {scene}: {e}")))?;
    json.push('\n');
    Ok(json)
}

/// A JSON number written as `text`, which is a finite number formatted by
/// Rust (so valid JSON; anything else is written as `null`).
fn number(text: String) -> Box<RawValue> {
    RawValue::from_string(text).unwrap_or_else(|_| RawValue::NULL.to_owned())
}
