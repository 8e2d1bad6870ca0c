//! `finger-mouse gestures --input clip.y4m [--init X,Y,W,H] [--thumb-init
//! X,Y,W,H] [--thumb-color auto|blue|green|R,G,B]`: runs the two-marker
//! tracker and the gestures (default pointer, 1280×720 page) over a clip and
//! prints CSV `frame,x,y,thumb_x,thumb_y,pressed,scroll_dy`: one row per
//! frame, `x,y` the index tip in camera px, empty fields while a marker is
//! lost, `pressed` the pinch (0/1), `scroll_dy` the scroll (camera px).
//!
//! Without `--init` the index (red) marker is found in frame 0 as the page
//! finds it; without `--thumb-init` the thumb is found by its colour, by the
//! tracker. `--thumb-color auto` (the default) takes the preset (blue, then
//! green) that the marker finder finds in frame 0, blue if neither.

use crate::CliError;
use crate::flags;
use crate::track::{find_marker, open_clip, parse_box};
use finger_mouse::pointer::{GestureConfig, Gestures, Pointer, PointerConfig};
use finger_mouse::tracking::MarkerColor;
use finger_mouse::{Error, Frame, HandConfig, HandTracker, Rect};
use finger_mouse_tools::gesture_eval::{PAGE, hand_tips};
use lexopt::Parser;
use std::io::{BufWriter, Write};

/// The flags of `gestures`.
struct Options {
    input: String,
    index: Option<Rect>,
    thumb: Option<Rect>,
    /// `None`: auto.
    thumb_color: Option<MarkerColor>,
}

/// Reads the flags, runs the clip and prints the CSV.
///
/// # Errors
///
/// A usage error, a clip that cannot be read, no index marker in frame 0
/// without `--init`, or a box outside the frame.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let o = parse(parser)?;
    let input = &o.input;
    let (mut reader, mut rgba) = open_clip(input)?;
    let (w, h) = (reader.width(), reader.height());
    let first = Frame::new(&rgba, w, h)?;
    let index = match o.index {
        Some(r) => r,
        None => find_marker(&first, MarkerColor::RED)?.ok_or_else(|| {
            CliError::Input(format!(
                "{input}: no red marker in frame 0; give its box with --init X,Y,W,H"
            ))
        })?,
    };
    let thumb_color = match o.thumb_color {
        Some(c) => c,
        None => auto_color(&first)?,
    };
    let config = HandConfig {
        thumb_color,
        ..HandConfig::default()
    };
    let mut tracker = HandTracker::new(&first, index, o.thumb, config)?;
    let mut pointer = Pointer::new(PointerConfig::new(w, h, PAGE.0, PAGE.1))?;
    let mut gestures = Gestures::new(GestureConfig::default())?;
    let out = std::io::stdout();
    let mut out = BufWriter::new(out.lock());
    writeln!(out, "frame,x,y,thumb_x,thumb_y,pressed,scroll_dy")?;
    let dt = 1000.0 / reader.fps().max(1e-3) as f64;
    let mut i = 0usize;
    loop {
        let e = if i == 0 {
            tracker.last()
        } else {
            if !reader.read_rgba_mut(&mut rgba)? {
                break;
            }
            tracker.track(&Frame::new(&rgba, w, h)?)?
        };
        let tips = hand_tips(&e);
        let s = gestures.update(&mut pointer, tips, i as f64 * dt);
        let xy =
            |p: Option<(f32, f32)>| p.map_or(",".to_string(), |(x, y)| format!("{x:.3},{y:.3}"));
        writeln!(
            out,
            "{i},{},{},{},{:.3}",
            xy(tips.index),
            xy(tips.thumb),
            s.pinched() as u8,
            s.scroll_dy
        )?;
        i += 1;
    }
    out.flush()?;
    Ok(())
}

/// Blue if the finder sees a blue marker in `frame`, else green if it sees a
/// green one, else blue.
fn auto_color(frame: &Frame) -> Result<MarkerColor, Error> {
    for c in [MarkerColor::BLUE, MarkerColor::GREEN] {
        if find_marker(frame, c)?.is_some() {
            return Ok(c);
        }
    }
    Ok(MarkerColor::BLUE)
}

/// Reads the flags of `gestures`.
fn parse(parser: &mut Parser) -> Result<Options, CliError> {
    let (mut input, mut index, mut thumb, mut color) = (None, None, None, None);
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "input" => flags::value(parser, "input", &mut input)?,
            "init" => flags::parsed(parser, "init", &mut index, parse_box)?,
            "thumb-init" => flags::parsed(parser, "thumb-init", &mut thumb, |s| {
                // parse_box names --init in its messages.
                parse_box(s).map_err(|_| {
                    CliError::usage(format!(
                        "--thumb-init {s}: expected X,Y,W,H in whole pixels"
                    ))
                })
            })?,
            "thumb-color" => flags::parsed(parser, "thumb-color", &mut color, |s| match s {
                "auto" => Ok(None),
                _ => MarkerColor::parse(s)
                    .map(Some)
                    .map_err(|e| CliError::usage(format!("--thumb-color {s}: {e}"))),
            })?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    Ok(Options {
        input: flags::required(input, "input")?,
        index,
        thumb,
        thumb_color: color.flatten(),
    })
}
