//! The `finger-mouse` command line as scripts use it: usage errors exit with
//! status 2 and the usage text, failures with status 1; the truth file of
//! `synth --truth` is JSON that reads back with its keys and one centre (or
//! `null`) per frame; `track` prints the CSV header and one row per frame.

use serde_json::Value;
use std::path::PathBuf;
use std::process::{Command, Output};

/// Runs the command line with `args`.
fn finger_mouse(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_finger-mouse"))
        .args(args)
        .output()
        .expect("finger-mouse runs")
}

/// A file path in this test's scratch folder.
fn scratch(name: &str) -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("cli");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir.join(name).to_string_lossy().into_owned()
}

/// Asserts that `args` is a usage error: status 2, nothing on stdout, and
/// on stderr `finger-mouse: {message}` then the usage text: the
/// subcommand's (its synopsis alone) when `args` names one, else the whole.
#[track_caller]
fn assert_usage_error(args: &[&str], message: &str) {
    let out = finger_mouse(args);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
    assert!(out.stdout.is_empty(), "{args:?} printed to stdout");
    let command = args.first().copied().filter(|c| COMMANDS.contains(c));
    let title = command.map_or("finger-mouse: fingertip".to_string(), |c| {
        format!("finger-mouse {c}: ")
    });
    assert!(
        stderr.starts_with(&format!("finger-mouse: {message}\n\n{title}")),
        "{args:?}: {stderr}"
    );
    assert!(stderr.contains("\nUSAGE:\n"), "{args:?}: {stderr}");
    if let Some(c) = command {
        assert_eq!(synopses(&stderr), [c], "{args:?}: {stderr}");
    }
}

/// The subcommands.
const COMMANDS: [&str; 9] = [
    "synth",
    "track",
    "eval",
    "eval-pointer",
    "eval-gestures",
    "eval-pointing",
    "eval-keyboard",
    "gestures",
    "report",
];

/// The subcommands whose synopsis (`  finger-mouse NAME …`) a usage text holds, in order.
fn synopses(text: &str) -> Vec<&str> {
    text.lines()
        .filter_map(|l| l.strip_prefix("  finger-mouse "))
        .filter_map(|rest| rest.split(' ').next())
        .filter(|name| COMMANDS.contains(name))
        .collect()
}

/// A scene rendered by `synth` at 176×120 with its truth file.
struct Clip {
    /// The clip's file.
    file: String,
    /// Frames written, as `synth` reports them.
    frames: usize,
    /// The truth file's text.
    text: String,
    /// The truth file read back.
    truth: Value,
}

/// Renders scene `name` at 176×120 with its truth file.
fn synth_small(name: &str) -> Clip {
    let (file, truth) = (
        scratch(&format!("{name}.y4m")),
        scratch(&format!("{name}.json")),
    );
    let out = finger_mouse(&[
        "synth", "--scene", name, "--size", "176x120", "--out", &file, "--truth", &truth,
    ]);
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(out.status.success(), "{stderr}");
    let frames = stderr
        .strip_prefix("finger-mouse: wrote ")
        .and_then(|s| s.split_once(' '))
        .and_then(|(n, _)| n.parse().ok())
        .expect("synth reports the frames written");
    let text = std::fs::read_to_string(&truth).expect("truth file written");
    let truth = serde_json::from_str(&text).expect("truth file is JSON");
    Clip {
        file,
        frames,
        text,
        truth,
    }
}

#[test]
fn no_command_prints_the_usage_and_exits_2() {
    let out = finger_mouse(&[]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).starts_with("finger-mouse: fingertip tracking"));
}

#[test]
fn help_prints_the_usage_to_stdout() {
    for flag in ["help", "-h", "--help"] {
        let out = finger_mouse(&[flag]);
        assert!(out.status.success(), "{flag}");
        let stdout = String::from_utf8_lossy(&out.stdout);
        assert!(stdout.contains("\nUSAGE:\n"), "{flag}: {stdout}");
        for command in ["synth", "track", "eval", "eval-pointer"] {
            assert!(
                stdout.contains(&format!("  finger-mouse {command} ")),
                "{command}"
            );
        }
    }
}

#[test]
fn help_per_subcommand() {
    for command in COMMANDS {
        // `--help` or `-h` among the subcommand's flags, or `help COMMAND`:
        // that subcommand's usage alone, on stdout.
        for args in [
            vec![command, "--help"],
            vec![command, "-h"],
            vec!["help", command],
        ] {
            let out = finger_mouse(&args);
            let stdout = String::from_utf8_lossy(&out.stdout);
            let stderr = String::from_utf8_lossy(&out.stderr);
            assert_eq!(out.status.code(), Some(0), "{args:?}: {stderr}");
            assert!(out.stderr.is_empty(), "{args:?}: {stderr}");
            assert!(
                stdout.starts_with(&format!("finger-mouse {command}: ")),
                "{args:?}: {stdout}"
            );
            assert_eq!(synopses(&stdout), [command], "{args:?}: {stdout}");
        }
    }
    // After other flags too, and before a missing required one is noticed.
    let out = finger_mouse(&["track", "--input", "clip.y4m", "--help"]);
    assert_eq!(out.status.code(), Some(0));
    assert_eq!(synopses(&String::from_utf8_lossy(&out.stdout)), ["track"]);
    // The whole usage names every subcommand, and how to get one's.
    let whole = String::from_utf8_lossy(&finger_mouse(&["--help"]).stdout).into_owned();
    assert_eq!(synopses(&whole), COMMANDS);
    assert!(whole.contains("finger-mouse COMMAND --help"), "{whole}");
    assert_usage_error(
        &["help", "frobnicate"],
        "help: unknown command 'frobnicate'",
    );
}

#[test]
fn an_unknown_command_is_a_usage_error() {
    assert_usage_error(&["frobnicate"], "unknown command 'frobnicate'");
}

#[test]
fn unknown_flags_are_usage_errors() {
    assert_usage_error(
        &["report", "--only", "desk-tune,nope"],
        "--only nope: no such table; the tables are named, desk-tune, desk-report, \
         desk-seen, facing-report, pointer, hand-tune, hand-seen, gestures-tune, gestures-seen",
    );
    assert_usage_error(&["synth", "--bogus", "1"], "unknown option --bogus");
    assert_usage_error(&["track", "--frames", "3"], "unknown option --frames");
    assert_usage_error(&["eval", "--scenes", "518"], "unknown option --scenes");
    assert_usage_error(&["eval-pointer", "--all"], "unknown option --all");
    assert_usage_error(&["eval", "-s", "518"], "unexpected argument '-s'");
    assert_usage_error(&["synth", "518", "stray"], "unexpected argument 'stray'");
    assert_usage_error(
        &["synth", "518", "--scene", "osu", "--out", "x.y4m"],
        "give the scene once: NAME, --scene or --hand",
    );
}

#[test]
fn missing_and_malformed_values_are_usage_errors() {
    assert_usage_error(&["synth", "--scene", "518"], "--out is required");
    assert_usage_error(&["track", "--input"], "--input needs a value");
    // A word starting with `--` is the next flag, never a value.
    assert_usage_error(
        &["synth", "--scene", "518", "--out", "--truth", "t.json"],
        "--out needs a value",
    );
    assert_usage_error(
        &["synth", "--scene", "518", "--scene", "osu"],
        "--scene given twice",
    );
    assert_usage_error(&["eval", "--all", "--all"], "--all given twice");
    assert_usage_error(&["eval", "--seeds", "x"], "--seeds x: not a valid number");
    assert_usage_error(&["eval", "--seeds", "-1"], "--seeds -1: not a valid number");
    assert_usage_error(&["eval", "--seeds", "0"], "--seeds must be from 1 to 1000");
    assert_usage_error(
        &["eval-pointer", "--seeds=1001"],
        "--seeds must be from 1 to 1000",
    );
    assert_usage_error(
        &["eval", "--scene", "518", "--all"],
        "give --scene NAME or --all, not both",
    );
    assert_usage_error(&["eval", "--all=1"], "--all takes no value ('1')");
    assert_usage_error(
        &["synth", "--scene", "518", "--out", "x.y4m", "--size", "640"],
        "--size 640: expected WxH, e.g. 640x480",
    );
    assert_usage_error(
        &["track", "--input", "clip.y4m", "--init", "1,2,3"],
        "--init 1,2,3: expected four numbers X,Y,W,H",
    );
    assert_usage_error(
        &["track", "--input", "clip.y4m", "--init", "a,b,c,d"],
        "--init a,b,c,d: expected X,Y,W,H in whole pixels",
    );
}

#[test]
fn failures_that_are_not_usage_errors_exit_1() {
    let out = finger_mouse(&["synth", "--scene", "nope", "--out", &scratch("nope.y4m")]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.starts_with("finger-mouse: unknown scene 'nope'"),
        "{stderr}"
    );
    assert!(!stderr.contains("USAGE:"), "{stderr}");

    let missing = scratch("missing.y4m");
    let out = finger_mouse(&["track", "--input", &missing, "--init", "1,2,3,4"]);
    assert_eq!(out.status.code(), Some(1));
    let stderr = String::from_utf8_lossy(&out.stderr);
    assert!(
        stderr.contains(&format!("cannot open {missing}")),
        "{stderr}"
    );
}

#[test]
fn the_truth_file_keeps_its_text() {
    // As it has always been written: one line, keys in this order, integers
    // without `.0`, centres to 3 decimals.
    let Clip { text, .. } = synth_small("osu");
    assert!(
        text.starts_with(
            "{\"scene\":\"osu\",\"seed\":1,\"width\":176,\"height\":120,\"fps\":30,\"tapeSize\":8,\"initialBox\":{\"x\":"
        ),
        "{text}"
    );
    assert!(
        text.ends_with("]}\n") && text.lines().count() == 1,
        "{text}"
    );
    let (_, centres) = text.split_once(r#""truth":["#).expect("truth last");
    for number in centres
        .trim_end_matches("]}\n")
        .split(',')
        .map(|t| t.trim_matches(['[', ']']))
        .filter(|t| *t != "null")
    {
        let decimals = number.split_once('.').map(|(_, d)| d.len());
        assert_eq!(decimals, Some(3), "{number}");
    }
}

#[test]
fn the_truth_file_reads_back_with_serde_json() {
    let Clip { frames, truth, .. } = synth_small("exit-reenter");
    let mut keys: Vec<&str> = truth
        .as_object()
        .expect("an object")
        .keys()
        .map(String::as_str)
        .collect();
    keys.sort_unstable();
    let mut expected = [
        "scene",
        "seed",
        "width",
        "height",
        "fps",
        "tapeSize",
        "initialBox",
        "truth",
    ];
    expected.sort_unstable();
    assert_eq!(keys, expected);
    assert_eq!(truth["scene"], "exit-reenter");
    assert_eq!(truth["seed"], 1);
    assert_eq!(
        (truth["width"].as_u64(), truth["height"].as_u64()),
        (Some(176), Some(120))
    );
    assert_eq!(truth["fps"].as_f64(), Some(30.0));
    assert!(truth["tapeSize"].as_f64().is_some_and(|s| s > 0.0));
    let b = &truth["initialBox"];
    let (x, y) = (b["x"].as_i64().unwrap(), b["y"].as_i64().unwrap());
    let (w, h) = (b["width"].as_i64().unwrap(), b["height"].as_i64().unwrap());
    assert!(x >= 0 && y >= 0 && x + w <= 176 && y + h <= 120, "{b}");

    let centres = truth["truth"].as_array().expect("truth is an array");
    assert_eq!(centres.len(), frames, "one entry per frame of the clip");
    let hidden = centres.iter().filter(|c| c.is_null()).count();
    assert!(hidden > 0, "the tape leaves the view");
    for c in centres.iter().filter(|c| !c.is_null()) {
        let [x, y] = &c.as_array().expect("[x, y]")[..] else {
            panic!("{c}")
        };
        let (x, y) = (x.as_f64().unwrap(), y.as_f64().unwrap());
        assert!(
            (0.0..176.0).contains(&x) && (0.0..120.0).contains(&y),
            "{c}"
        );
    }
}

#[test]
fn synth_writes_a_facing_clip_named_alone_with_its_codec() {
    for (name, fps) in [("point/red", "F30:1"), ("point/dim-h264", "F15:1")] {
        let (file, truth) = (scratch("facing.y4m"), scratch("facing.json"));
        let out = finger_mouse(&[
            "synth", name, "--seed", "201", "--size", "320x240", "--out", &file, "--truth", &truth,
        ]);
        let err = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(0), "{err}");
        let clip = std::fs::read(&file).expect("clip written");
        let header =
            String::from_utf8_lossy(&clip[..clip.iter().position(|&b| b == b'\n').unwrap()])
                .into_owned();
        assert!(
            header.contains("W320 H240") && header.contains(fps),
            "{header}"
        );
        let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth).unwrap()).unwrap();
        let frames = truth["truth"].as_array().unwrap().len();
        let frame_bytes = 6 + 320 * 240 * 3 / 2;
        assert_eq!(
            clip.len(),
            header.len() + 1 + frames * frame_bytes,
            "{name}"
        );
        assert_eq!(truth["scene"], name);
    }
    // A gesture family's name alone is a two-marker scene.
    let (file, truth) = (scratch("hand.y4m"), scratch("hand.json"));
    let out = finger_mouse(&[
        "synth",
        "click/red",
        "--seed",
        "201",
        "--size",
        "320x240",
        "--out",
        &file,
        "--truth",
        &truth,
    ]);
    let err = String::from_utf8_lossy(&out.stderr);
    assert_eq!(out.status.code(), Some(0), "{err}");
    let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth).unwrap()).unwrap();
    assert!(truth["thumb"].is_array() && truth["pressed"].is_array());
}

#[test]
fn track_without_init_starts_as_the_page_init_auto_does() {
    // At the scene's own 352×240 (at 176×120 the tape is too small for the
    // finder, as it would be for the page).
    let (clip, truth) = (scratch("518-full.y4m"), scratch("518-full.json"));
    let out = finger_mouse(&["synth", "--scene", "518", "--out", &clip, "--truth", &truth]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth).unwrap()).unwrap();
    let frames = truth["truth"].as_array().unwrap().len();
    let out = finger_mouse(&["track", "--input", &clip]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).expect("UTF-8");
    let rows: Vec<Vec<&str>> = stdout
        .lines()
        .skip(1)
        .map(|l| l.split(',').collect())
        .collect();
    assert_eq!(rows.len(), frames);
    // The rows before the start have no position; the start is the first
    // frame the calibration finds the tape alone and moving, on the tape.
    let start = rows.iter().position(|r| !r[1].is_empty()).expect("a start");
    assert!(start > 0 && start < frames / 2, "started at frame {start}");
    for (i, r) in rows.iter().enumerate() {
        assert_eq!(r[0], i.to_string());
        if i < start {
            assert_eq!(&r[1..], ["", "", "0.0000", "true"], "frame {i}");
        }
    }
    let tip = &truth["truth"][start];
    let (dx, dy) = (
        rows[start][1].parse::<f64>().unwrap() - tip[0].as_f64().unwrap(),
        rows[start][2].parse::<f64>().unwrap() - tip[1].as_f64().unwrap(),
    );
    assert!(
        dx.abs() < 3.0 && dy.abs() < 3.0,
        "frame {start} at {:?}",
        rows[start]
    );
    let last = rows.last().unwrap();
    let tip = &truth["truth"][frames - 1];
    let off = (last[1].parse::<f64>().unwrap() - tip[0].as_f64().unwrap())
        .hypot(last[2].parse::<f64>().unwrap() - tip[1].as_f64().unwrap());
    assert!(off < 3.0, "the last frame {off:.1} px off");

    // A clip with no red marker: the error says to give the box.
    let grey = scratch("grey.y4m");
    let mut y4m = b"YUV4MPEG2 W16 H16 F30:1 Ip A1:1 C420\n".to_vec();
    y4m.extend_from_slice(b"FRAME\n");
    y4m.extend(std::iter::repeat_n(128u8, 16 * 16 + 2 * 8 * 8));
    std::fs::write(&grey, &y4m).unwrap();
    let out = finger_mouse(&["track", "--input", &grey]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("frame 0: no frame showed one region of the tape's colour that moved")
            && err.contains("give its box with --init X,Y,W,H"),
        "{err}"
    );
    // A red shirt in view: the page would ask for the circle; the command
    // says so and names what to give.
    let (red, red_truth) = (scratch("point-red.y4m"), scratch("point-red.json"));
    let out = finger_mouse(&[
        "synth",
        "--scene",
        "point/red",
        "--out",
        &red,
        "--truth",
        &red_truth,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let out = finger_mouse(&["track", "--input", &red]);
    assert_eq!(out.status.code(), Some(1));
    let err = String::from_utf8_lossy(&out.stderr);
    assert!(
        err.contains("frame 0: something of the tape's colour larger than a tape lies")
            && err.contains("tape would stand out better")
            && err.contains("give its box with --init"),
        "{err}"
    );
    assert_eq!(
        String::from_utf8_lossy(&out.stdout).lines().count(),
        1,
        "only the header"
    );
    let out = finger_mouse(&["track", "--input", &grey, "--marker", "purple"]);
    assert_eq!(out.status.code(), Some(2));
    assert!(String::from_utf8_lossy(&out.stderr).contains("--marker purple"));
}

#[test]
fn track_prints_the_csv_header_and_a_row_per_frame() {
    let Clip {
        file: clip,
        frames,
        truth,
        ..
    } = synth_small("518");
    let b = &truth["initialBox"];
    let init = format!("{},{},{},{}", b["x"], b["y"], b["width"], b["height"]);
    let out = finger_mouse(&["track", "--input", &clip, "--init", &init]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let stdout = String::from_utf8(out.stdout).expect("UTF-8");
    let mut lines = stdout.lines();
    assert_eq!(lines.next(), Some("frame,x,y,confidence,lost"));
    let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
    assert_eq!(rows.len(), frames);
    // Frame 0 is the centre of the initial box.
    let centre =
        |p: &str, side: &str| b[p].as_f64().unwrap() + (b[side].as_f64().unwrap() - 1.0) / 2.0;
    let first = format!(
        "0,{:.3},{:.3},1.0000,false",
        centre("x", "width"),
        centre("y", "height")
    );
    assert_eq!(rows[0].join(","), first);
    for (i, row) in rows.iter().enumerate() {
        let [frame, x, y, confidence, lost] = row[..] else {
            panic!("row {i}: {row:?}")
        };
        assert_eq!(frame, i.to_string());
        for v in [x, y, confidence] {
            assert!(v.parse::<f32>().is_ok(), "row {i}: {row:?}");
        }
        assert!(lost == "true" || lost == "false", "row {i}: {row:?}");
    }
}

#[test]
fn eval_keyboard_measures_keystrokes_per_character_with_and_without_prediction() {
    let out = finger_mouse(&["eval-keyboard", "--split", "report"]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let text = String::from_utf8_lossy(&out.stdout);
    assert!(text.contains("report side (250 phrases"), "{text}");
    let kspc = |label: &str| -> f64 {
        text.lines()
            .find(|l| l.starts_with(&format!("| {label} |")))
            .and_then(|l| l.trim_end_matches('|').rsplit('|').next())
            .and_then(|v| v.trim().parse().ok())
            .unwrap_or_else(|| panic!("no row {label}: {text}"))
    };
    // Lower-case letters and spaces: one key each without prediction.
    assert_eq!(kspc("none"), 1.0);
    assert!(kspc("3") <= 0.75, "{text}");
    assert!(kspc("1") > kspc("3") && kspc("3") > kspc("8"), "{text}");
    // Another word list, from a file; a bad one is refused with its line.
    let words = scratch("words.txt");
    std::fs::write(&words, "the 10\nwatch 3\n").unwrap();
    let out = finger_mouse(&["eval-keyboard", "--words", &words, "--split", "tune"]);
    assert!(out.status.success());
    assert!(String::from_utf8_lossy(&out.stdout).contains("(250 phrases, 2 words)"));
    std::fs::write(&words, "the\n").unwrap();
    let out = finger_mouse(&["eval-keyboard", "--words", &words]);
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("word list line 1"));
    assert_usage_error(
        &["eval-keyboard", "--split", "seen"],
        "--split seen: expected tune, report or all",
    );
}

#[test]
fn synth_path_rests_the_tip_at_each_waypoint() {
    let (file, truth) = (scratch("waypoints.y4m"), scratch("waypoints.json"));
    let out = finger_mouse(&[
        "synth",
        "--scene",
        "hold",
        "--path",
        "60,60,0,5;120,80,10,6",
        "--size",
        "176x120",
        "--out",
        &file,
        "--truth",
        &truth,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let truth: Value = serde_json::from_str(&std::fs::read_to_string(&truth).unwrap()).unwrap();
    let points = truth["truth"].as_array().unwrap();
    assert_eq!(points.len(), 5 + 10 + 6 + 1);
    let at = |i: usize| {
        (
            points[i][0].as_f64().unwrap(),
            points[i][1].as_f64().unwrap(),
        )
    };
    // The tape's centre rests where the tip does, a tape's width at most from it.
    let near = |(x, y): (f64, f64), (wx, wy): (f64, f64)| (x - wx).hypot(y - wy) < 8.0;
    assert!(near(at(2), (60.0, 60.0)), "{:?}", at(2));
    assert!(
        near(at(points.len() - 1), (120.0, 80.0)),
        "{:?}",
        at(points.len() - 1)
    );
    assert_usage_error(
        &["synth", "hold", "--path", "1,2,-3", "--out", &file],
        "--path: waypoint 1 '1,2,-3' is not X,Y[,FRAMES[,HOLD]] (px, px, frames ≥ 0, frames ≥ 0)",
    );
    assert_usage_error(
        &["synth", "hold", "--path", "60,60,4,1", "--out", &file],
        "--path: the first waypoint's FRAMES must be 0 (the tip starts there)",
    );
    assert_usage_error(
        &[
            "synth",
            "--hand",
            "click/clean",
            "--path",
            "60,60",
            "--out",
            &file,
        ],
        "--path is for a one-marker scene, not --hand",
    );
}
