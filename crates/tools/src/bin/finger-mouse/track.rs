//! `finger-mouse track --input clip.y4m [--init X,Y,W,H] [--marker C]
//! [--method M] [--particles N] [--seed S]`: tracks a clip and prints CSV
//! `frame,x,y,confidence,lost` to stdout, a row per frame. With `--init`
//! the tracker starts in frame 0 (its row is the box's centre). Without it
//! the clip is looked at as the page's `init=auto` looks at the camera (the
//! [`Calibration`]): the tracker starts on the first frame that shows one
//! tape-shaped region of the marker's colour which has moved, and the
//! frames before print no position (`N,,,0.0000,true`). A view that holds
//! look-alikes of the tape, which the page would settle by asking for the
//! tape in a circle, is an error that says so.

use crate::CliError;
use crate::flags;
use finger_mouse::tracking::{Calibration, MarkerColor, MarkerFinder, Place, Verdict};
use finger_mouse::{Error, Frame, Method, Rect, Tracker, TrackerConfig, y4m};
use lexopt::Parser;
use std::io::{BufWriter, Write};

/// The flags of `track`.
struct Options {
    /// `--input`: the clip.
    input: String,
    /// `--init`: the window in frame 0 (`None`: found as `init=auto` does).
    window: Option<Rect>,
    /// `--marker` (default red): the tape's colour, as the page's `marker`.
    marker: MarkerColor,
    /// `--method` (default `adaptive`).
    method: Option<String>,
    /// `--particles` (default 50).
    particles: usize,
    /// `--seed` (default 1).
    seed: u64,
}

/// Reads the flags of `track`, tracks the clip and prints the CSV.
///
/// # Errors
///
/// A usage error, an unknown method, or a clip that cannot be read, whose
/// first frame does not hold the window, or (without `--init`) in which
/// the tape is never seen alone and moving, or look-alikes of it are.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let options = parse(parser)?;
    let config = TrackerConfig {
        method: Method::parse(options.method.as_deref().unwrap_or("adaptive"))?,
        particles: options.particles,
        seed: options.seed,
        ..TrackerConfig::default()
    };
    let (mut reader, mut rgba) = open_clip(&options.input)?;
    let (w, h) = (reader.width(), reader.height());
    let out = std::io::stdout();
    let mut out = BufWriter::new(out.lock());
    writeln!(out, "frame,x,y,confidence,lost")?;
    let mut i = 0;
    let (mut tracker, window) = match options.window {
        Some(window) => (
            Tracker::new(&Frame::new(&rgba, w, h)?, window, config)?,
            window,
        ),
        None => {
            let mut calibration = Calibration::new(w, h, options.marker)?;
            loop {
                let frame = Frame::new(&rgba, w, h)?;
                match calibration.see(&frame)? {
                    Verdict::Clear { window } | Verdict::Held { window } => {
                        break (Tracker::new(&frame, window, config)?, window);
                    }
                    Verdict::NoMarker | Verdict::Waiting { .. } => {}
                    Verdict::LookAlikes { count, place } => {
                        return Err(no_start(
                            &options.input,
                            i,
                            &format!(
                                "{count} regions of the tape's colour could be the tape (the largest \
                                 not taken for it lies {})",
                                where_(place)
                            ),
                        ));
                    }
                    Verdict::TooClose { place, suggest, .. } => {
                        return Err(no_start(
                            &options.input,
                            i,
                            &format!(
                                "something of the tape's colour larger than a tape lies {}; \
                                 {} tape would stand out better",
                                where_(place),
                                suggest.name()
                            ),
                        ));
                    }
                }
                writeln!(out, "{i},,,0.0000,true")?;
                if !reader.read_rgba_mut(&mut rgba)? {
                    return Err(no_start(
                        &options.input,
                        i,
                        "no frame showed one region of the tape's colour that moved",
                    ));
                }
                i += 1;
            }
        }
    };
    let (cx, cy) = window.center();
    writeln!(out, "{i},{cx:.3},{cy:.3},1.0000,false")?;
    i += 1;
    while reader.read_rgba_mut(&mut rgba)? {
        let e = tracker.track(&Frame::new(&rgba, w, h)?)?;
        writeln!(
            out,
            "{i},{:.3},{:.3},{:.4},{}",
            e.x, e.y, e.confidence, e.lost
        )?;
        i += 1;
    }
    out.flush()?;
    Ok(())
}

/// The error of a clip the tracker could not start in by itself, up to
/// frame `frame`.
fn no_start(input: &str, frame: u64, why: &str) -> CliError {
    CliError::Input(format!(
        "{input}: frame {frame}: {why}, so the tracker cannot start by itself (the page would \
         ask for the tape in a circle); give its box with --init X,Y,W,H"
    ))
}

/// Where a [`Place`] lies, in words (in the picture as stored, not
/// mirrored).
fn where_(place: Place) -> String {
    let row = ["at the top", "in the middle", "at the bottom"][usize::from(place.row.min(2))];
    let column = ["left", "centre", "right"][usize::from(place.column.min(2))];
    format!("{row}, {column} of the picture")
}

/// Reads the flags of `track`.
fn parse(parser: &mut Parser) -> Result<Options, CliError> {
    let (mut input, mut window, mut marker, mut method, mut particles, mut seed) =
        (None, None, None, None, None, None);
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "input" => flags::value(parser, "input", &mut input)?,
            "init" => flags::parsed(parser, "init", &mut window, parse_box)?,
            "marker" => flags::parsed(parser, "marker", &mut marker, |s| {
                MarkerColor::parse(s).map_err(|e| CliError::usage(format!("--marker {s}: {e}")))
            })?,
            "method" => flags::value(parser, "method", &mut method)?,
            "particles" => flags::number(parser, "particles", &mut particles)?,
            "seed" => flags::number(parser, "seed", &mut seed)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    Ok(Options {
        input: flags::required(input, "input")?,
        window,
        marker: marker.unwrap_or(MarkerColor::RED),
        method,
        particles: particles.unwrap_or(50),
        seed: seed.unwrap_or(1),
    })
}

/// The clip at `input`, opened, and its first frame read into an RGBA
/// buffer of the clip's size (the buffer every later frame is read into).
pub(crate) fn open_clip(
    input: &str,
) -> Result<(y4m::Reader<std::io::BufReader<std::fs::File>>, Vec<u8>), CliError> {
    let file =
        std::fs::File::open(input).map_err(|e| Error::Io(format!("cannot open {input}: {e}")))?;
    let mut reader = y4m::Reader::new(std::io::BufReader::new(file))?;
    let mut rgba = vec![0u8; (reader.width() * reader.height() * 4) as usize];
    if !reader.read_rgba_mut(&mut rgba)? {
        return Err(Error::Y4m(format!("{input} holds no frame")).into());
    }
    Ok((reader, rgba))
}

/// The window of the marker of `color` in `frame`, if the marker finder
/// sees one (the largest compact region of its colour that skin touches).
pub(crate) fn find_marker(frame: &Frame, color: MarkerColor) -> Result<Option<Rect>, Error> {
    let mut finder = MarkerFinder::new(frame.width(), frame.height(), color)?;
    Ok(finder.find(frame)?.map(|m| m.window))
}

/// `X,Y,W,H` in whole pixels: the top-left pixel and the size.
pub(crate) fn parse_box(s: &str) -> Result<Rect, CliError> {
    let v: Vec<i64> = s
        .split(',')
        .map(|p| p.trim().parse::<i64>())
        .collect::<Result<_, _>>()
        .map_err(|_| CliError::usage(format!("--init {s}: expected X,Y,W,H in whole pixels")))?;
    match v[..] {
        [x, y, w, h]
            if (i32::MIN as i64..=i32::MAX as i64).contains(&x)
                && (i32::MIN as i64..=i32::MAX as i64).contains(&y)
                && (0..=u32::MAX as i64).contains(&w)
                && (0..=u32::MAX as i64).contains(&h) =>
        {
            Ok(Rect::new(x as i32, y as i32, w as u32, h as u32))
        }
        _ => Err(CliError::usage(format!(
            "--init {s}: expected four numbers X,Y,W,H"
        ))),
    }
}
