//! The usage texts: the whole command line's (`finger-mouse --help`) and
//! each subcommand's (`finger-mouse track --help`), one section per
//! subcommand, written once.

/// The first line of the whole command line's usage.
const TITLE: &str =
    "finger-mouse: fingertip tracking after Zhu (2011), on synthetic or recorded clips";

/// The methods and the scenes, after the sections.
const NAMES: &str = "  methods: adaptive (default), velocity, general, mean-shift
  scenes:  518, osu, circle-fast, jump, exit-reenter, distractor,
           blur-noise-jpeg, blur-fast, white-balance, hold; family/look,
           e.g. targets/jpeg; facing: reach, trace, point, wave with light,
           dark, tone1…tone6, red, backlit, cool, awb, mjpeg, dim-h264
";

/// Each subcommand: its name, what it does in a line, and its section (the
/// synopsis and what it prints).
pub const COMMANDS: [(&str, &str, &str); 9] = [
    (
        "synth",
        "render a synthetic clip and its truth",
        "  finger-mouse synth (NAME | --scene NAME | --hand NAME [--thumb-tape blue|green]) --out clip.y4m
                     [--truth truth.json] [--seed S] [--size WxH] [--stamp] [--path X,Y[,FRAMES[,HOLD]];...]
      Render a synthetic scene as a YUV4MPEG2 clip (C420, BT.601), and its
      exact truth as JSON; a facing scene (e.g. point/red) with its codec
      (H.264, MJPEG) baked in; --hand (or a NAME whose family is a gesture
      script's): a two-marker scene (family/look, e.g. drag/clean or
      click/red) with its gesture truth (pinches, scroll). --stamp writes
      each frame's index into its top-left corner (white/black blocks), for
      tests of a camera's frames. --path moves the tip of NAME's look
      through waypoints in the clip's pixels (up to 200): to each in FRAMES
      frames (a minimum-jerk stroke), resting HOLD frames there; the first
      is the start (its FRAMES 0).
",
    ),
    (
        "track",
        "track a clip into CSV",
        "  finger-mouse track --input clip.y4m [--init X,Y,W,H] [--marker C] [--method M] [--particles N] [--seed S]
      Track a clip from the box X,Y,W,H (top-left pixel and size) of frame 0,
      or without --init as the page's init=auto starts: on the first frame
      showing one tape-shaped region of the marker's colour (--marker red,
      blue, green or R,G,B; red by default) that has moved. Prints CSV
      frame,x,y,confidence,lost to stdout, a row per frame; the rows before
      the start have no position. Look-alikes of the tape in view (lips, a
      shirt) are an error: give the box.
",
    ),
    (
        "eval",
        "the trackers' error table",
        "  finger-mouse eval [--scene NAME | --all | --split tune|report|seen [--facing]] [--seeds K] [--redetect]
      Error table (px) of every method at 50 and 200 particles, averaged over
      K seeds (default 10). --redetect turns the project's additions
      (re-acquisition, smear centring, refinement) on for every particle
      filter (off reproduces the thesis's filters). --split evaluates one
      side of the held-out split (scenes::Split) at 352×240, 640×480 and
      1280×720: tune (what may be tuned on), report (what the docs show, on
      fresh seeds) or seen (the report side's old seeds, looked at while
      tuning). --facing: the side's facing scenes (a webcam facing a person),
      the default tracker started from the marker finder and from the box.
",
    ),
    (
        "eval-pointer",
        "the pointer's table",
        "  finger-mouse eval-pointer [--seeds K]
      Pointer table: the default tracker's tips on the hold, strokes and osu
      scenes through raw / thesis rule / one-euro / both, relative and
      absolute: jitter at rest, lag, path error, dwell clicks; K seeds
      (default 5).
",
    ),
    (
        "eval-gestures",
        "the gestures' table",
        "  finger-mouse eval-gestures [--split tune|report] [--seeds K]
      Gesture table on the two-marker scenes of one side of the split
      (default tune): pinches detected / missed, false presses per minute of
      ordinary motion, press and release latency (frames), the cursor's
      drift during a click pinch and drags completed within 10 page px
      (1280×720 page), scroll distance error, false scrolls and drags; K
      seeds (default: all of the side's).
",
    ),
    (
        "eval-pointing",
        "pointing end to end with a model user",
        "  finger-mouse eval-pointing [--split tune|report] [--seeds K] [--widths W,...] [--amplitude D]
      A simulated person (submovements after Meyer et al. 1988, tremor,
      reaction time) selects the ISO 9241-411 ring of 9 targets (default
      widths 24,48,72 page px on a 512 px ring, 1280x720 page) through a
      mouse-like cursor with no camera (the ceiling) and through the camera
      (the side's desk JPEG, facing light and facing red looks at 640x480,
      the default tracker and pointer), by switch and by dwell. Prints
      throughput (bits/s), its share of the mouse's, effective width,
      movement time, errors, target re-entries, failed selections and the
      tracker's lost frames; K seeds (default 3) of the side (default
      report).
",
    ),
    (
        "eval-keyboard",
        "the on-screen keyboard's keystrokes per character",
        "  finger-mouse eval-keyboard [--split tune|report|all] [--words PATH] [--phrases PATH]
      Keystrokes per character of the on-screen keyboard on a phrase set
      (default MacKenzie and Soukoreff's 500, in lower case; tune: the
      odd-numbered phrases, report (default): the even-numbered), without
      prediction and with 1 to 8 suggestions from a word list of `word
      count` lines (default the package's words/en.txt): an optimal user
      who takes a suggestion as soon as it offers the intended word.
",
    ),
    (
        "gestures",
        "track both markers of a clip and run the gestures",
        "  finger-mouse gestures --input clip.y4m [--init X,Y,W,H] [--thumb-init X,Y,W,H]
                        [--thumb-color auto|blue|green|R,G,B]
      Track both markers (the index's red one found in frame 0 without
      --init, the thumb's by its colour without --thumb-init) and run the
      gestures. Prints CSV frame,x,y,thumb_x,thumb_y,pressed,scroll_dy:
      camera px, empty while a marker is lost, pressed 0/1.
",
    ),
    (
        "report",
        "regenerate the tables of docs/results.md",
        "  finger-mouse report [--only NAME,...] [--seeds K] [--file PATH]
      Re-run the evaluations whose tables docs/results.md shows (or PATH)
      and write each between its markers, <!-- report:NAME begin sources
      HEX --> and <!-- report:NAME end -->, leaving the prose alone; HEX is
      the fingerprint of the code that makes the figures, which a test
      compares with the code's. No clock figure is written, so unchanged
      code writes the same bytes. The tables, in the order run (default
      seeds): named (10), desk-tune (5), desk-report (5), desk-seen (10),
      facing-report (5), pointer (5), hand-tune (3), hand-seen (10),
      gestures-tune (5), gestures-seen (10). --only runs those named;
      --seeds K runs each on its side's first K seeds (a quick look: the
      tables say their seeds). All of them take about two hours on two
      cores; the file is written after each table.
",
    ),
];

/// What `finger-mouse --help` prints: every subcommand's section.
pub fn all() -> String {
    let sections: String = COMMANDS.iter().map(|(_, _, section)| *section).collect();
    format!(
        "{TITLE}\n\nUSAGE:\n{sections}\n  finger-mouse COMMAND --help   one command's usage\n\n{NAMES}"
    )
}

/// What `finger-mouse COMMAND --help` prints, or `None` for an unknown command.
pub fn of(command: &str) -> Option<String> {
    let (name, what, section) = COMMANDS.iter().find(|(name, _, _)| *name == command)?;
    Some(format!(
        "finger-mouse {name}: {what}\n\nUSAGE:\n{section}\n{NAMES}"
    ))
}
