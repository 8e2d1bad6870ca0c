//! The finger-mouse command line: synthetic clips, offline tracking, and the
//! evaluation tables of the README.
//!
//! ```text
//! finger-mouse synth (NAME | --scene NAME | --hand NAME [--thumb-tape blue|green]) --out clip.y4m [--truth truth.json] [--seed S] [--size WxH] [--stamp]
//! finger-mouse track --input clip.y4m --init X,Y,W,H [--method M] [--particles N] [--seed S]
//! finger-mouse eval [--scene NAME | --all | --split tune|report|seen [--facing]] [--seeds K] [--redetect]
//! finger-mouse eval-pointer [--seeds K]
//! finger-mouse eval-gestures [--split tune|report] [--seeds K]
//! finger-mouse gestures --input clip.y4m [--init X,Y,W,H] [--thumb-init X,Y,W,H] [--thumb-color C]
//! ```
//!
//! One file per subcommand, each reading its own flags ([`flags`]) and
//! running; a usage error exits with status 2 and the usage text, any other
//! failure with status 1.

mod cli_error;
mod eval;
mod eval_gestures;
mod eval_pointer;
mod flags;
mod gestures;
mod synth;
mod track;

use cli_error::CliError;
use std::process::ExitCode;

/// What `finger-mouse --help` prints, and every usage error after its message.
const USAGE: &str = "\
finger-mouse: fingertip tracking after Zhu (2011), on synthetic or recorded clips

USAGE:
  finger-mouse synth (NAME | --scene NAME | --hand NAME [--thumb-tape blue|green]) --out clip.y4m
                     [--truth truth.json] [--seed S] [--size WxH] [--stamp]
      Render a synthetic scene as a YUV4MPEG2 clip (C420, BT.601), and its
      exact truth as JSON; a facing scene (e.g. point/red) with its codec
      (H.264, MJPEG) baked in; --hand (or a NAME whose family is a gesture
      script's): a two-marker scene (family/look, e.g. drag/clean or
      click/red) with its gesture truth (pinches, scroll). --stamp writes
      each frame's index into its top-left corner (white/black blocks), for
      tests of a camera's frames.
  finger-mouse track --input clip.y4m --init X,Y,W,H [--method M] [--particles N] [--seed S]
      Track a clip from the box X,Y,W,H (top-left pixel and size) of frame 0.
      Prints CSV frame,x,y,confidence,lost to stdout, frame 0 first.
  finger-mouse eval [--scene NAME | --all | --split tune|report|seen [--facing]] [--seeds K] [--redetect]
      Error table (px) of every method at 50 and 200 particles, averaged over
      K seeds (default 10). --redetect turns the project's additions
      (re-acquisition, smear centring, refinement) on for every particle
      filter (off reproduces the thesis's filters). --split evaluates one
      side of the held-out split (scenes::Split) at 352×240, 640×480 and
      1280×720: tune (what may be tuned on), report (what the docs show, on
      fresh seeds) or seen (the report side's old seeds, looked at while
      tuning). --facing: the side's facing scenes (a webcam facing a person),
      the default tracker started from the marker finder and from the box.
  finger-mouse eval-pointer [--seeds K]
      Pointer table: the default tracker's tips on the hold, strokes and osu
      scenes through raw / thesis rule / one-euro / both, relative and
      absolute: jitter at rest, lag, path error, dwell clicks; K seeds
      (default 5).
  finger-mouse eval-gestures [--split tune|report] [--seeds K]
      Gesture table on the two-marker scenes of one side of the split
      (default tune): pinches detected / missed, false presses per minute of
      ordinary motion, press and release latency (frames), the cursor's
      drift during a click pinch and drags completed within 10 page px
      (1280×720 page), scroll distance error, false scrolls and drags; K
      seeds (default: all of the side's).
  finger-mouse gestures --input clip.y4m [--init X,Y,W,H] [--thumb-init X,Y,W,H]
                        [--thumb-color auto|blue|green|R,G,B]
      Track both markers (the index's red one found in frame 0 without
      --init, the thumb's by its colour without --thumb-init) and run the
      gestures. Prints CSV frame,x,y,thumb_x,thumb_y,pressed,scroll_dy:
      camera px, empty while a marker is lost, pressed 0/1.

  methods: adaptive (default), velocity, general, mean-shift
  scenes:  518, osu, circle-fast, jump, exit-reenter, distractor,
           blur-noise-jpeg, blur-fast, white-balance, hold; family/look,
           e.g. targets/jpeg; facing: reach, trace, point, wave with light,
           dark, tone1…tone6, red, backlit, cool, awb, mjpeg, dim-h264
";

fn main() -> ExitCode {
    let mut parser = lexopt::Parser::from_env();
    // The subcommand is the first word as typed, whatever it looks like
    // (`-h` and `--help` included).
    let Some(command) = parser.try_raw_args().and_then(|mut raw| raw.next()) else {
        eprint!("{USAGE}");
        return ExitCode::from(2);
    };
    let result = match command.to_str() {
        Some("synth") => synth::run(&mut parser),
        Some("track") => track::run(&mut parser),
        Some("eval") => eval::run(&mut parser),
        Some("eval-pointer") => eval_pointer::run(&mut parser),
        Some("eval-gestures") => eval_gestures::run(&mut parser),
        Some("gestures") => gestures::run(&mut parser),
        Some("-h" | "--help" | "help") => {
            print!("{USAGE}");
            return ExitCode::SUCCESS;
        }
        _ => {
            let message = format!("unknown command '{}'", command.to_string_lossy());
            return usage_error(&message);
        }
    };
    match result {
        Ok(()) => ExitCode::SUCCESS,
        Err(CliError::Usage(message)) => usage_error(&message),
        Err(CliError::Run(e)) => {
            eprintln!("finger-mouse: {e}");
            ExitCode::FAILURE
        }
    }
}

/// Prints `message` and the usage text to stderr; exit status 2.
fn usage_error(message: &str) -> ExitCode {
    eprintln!("finger-mouse: {message}\n\n{USAGE}");
    ExitCode::from(2)
}
