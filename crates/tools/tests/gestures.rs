//! `finger-mouse gestures` and `eval-gestures` as scripts use them: the CSV
//! of a two-marker clip (header, one row per frame, empty fields for a lost
//! marker, the pinches of the script found), usage errors with status 2,
//! and the gesture evaluation's scores on a scene with exact truth.

use finger_mouse::pointer::GestureConfig;
use finger_mouse_scenes::HandScene;
use finger_mouse_tools::gesture_eval::{run, score};
use std::path::PathBuf;
use std::process::{Command, Output};

fn finger_mouse(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_finger-mouse"))
        .args(args)
        .output()
        .expect("finger-mouse runs")
}

fn scratch(name: &str) -> String {
    let dir = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("gestures");
    std::fs::create_dir_all(&dir).expect("scratch folder");
    dir.join(name).to_string_lossy().into_owned()
}

#[test]
fn gestures_prints_one_row_per_frame_and_the_scripted_pinches() {
    let clip = scratch("click.y4m");
    let out = finger_mouse(&[
        "synth",
        "--hand",
        "click/clean",
        "--seed",
        "2",
        "--size",
        "352x240",
        "--out",
        &clip,
    ]);
    assert!(
        out.status.success(),
        "{}",
        String::from_utf8_lossy(&out.stderr)
    );
    let scene = HandScene::named_with_size("click/clean", 2, 352, 240).unwrap();
    // Found by themselves (no boxes), and from the scene's own boxes.
    let b = |r: finger_mouse::Rect| format!("{},{},{},{}", r.x, r.y, r.width, r.height);
    let (init, thumb) = (b(scene.initial_box()), b(scene.thumb_box()));
    for args in [
        vec!["gestures", "--input", &clip],
        vec![
            "gestures",
            "--input",
            &clip,
            "--init",
            &init,
            "--thumb-init",
            &thumb,
            "--thumb-color",
            "blue",
        ],
    ] {
        let out = finger_mouse(&args);
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        let text = String::from_utf8(out.stdout).unwrap();
        let mut lines = text.lines();
        assert_eq!(
            lines.next(),
            Some("frame,x,y,thumb_x,thumb_y,pressed,scroll_dy")
        );
        let rows: Vec<Vec<&str>> = lines.map(|l| l.split(',').collect()).collect();
        assert_eq!(rows.len(), scene.len());
        let pressed: Vec<bool> = rows.iter().map(|r| r[5] == "1").collect();
        for (i, r) in rows.iter().enumerate() {
            assert_eq!((r.len(), r[0]), (7, i.to_string().as_str()));
            assert!(
                r[6].parse::<f32>().unwrap().abs() < 1e-6,
                "no scroll in clicks"
            );
        }
        // Every scripted pinch overlaps a detected one, and every detected
        // one a scripted one (within 3 frames).
        for (first, end) in scene.presses() {
            assert!(
                (first..end).any(|i| pressed[i]),
                "{args:?}: pinch at {first} missed"
            );
        }
        for (i, &p) in pressed.iter().enumerate() {
            let near = (i.saturating_sub(3)..=i + 3).any(|j| scene.pressed(j));
            assert!(
                !p || near,
                "{args:?}: a press at {i} the script does not make"
            );
        }
    }
}

#[test]
fn gestures_usage_errors() {
    for (args, message) in [
        (&["gestures"][..], "--input is required"),
        (
            &["gestures", "--input", "x.y4m", "--thumb-color", "purple"],
            "--thumb-color purple",
        ),
        (
            &["gestures", "--input", "x.y4m", "--thumb-init", "1,2"],
            "--thumb-init 1,2",
        ),
        (&["eval-gestures", "--split", "middle"], "--split middle"),
        (
            &["eval-gestures", "--seeds", "0"],
            "--seeds must be from 1 to 1000",
        ),
    ] {
        let out = finger_mouse(args);
        let stderr = String::from_utf8_lossy(&out.stderr);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {stderr}");
        assert!(stderr.contains(message), "{args:?}: {stderr}");
    }
    let out = finger_mouse(&["gestures", "--input", &scratch("missing.y4m")]);
    assert_eq!(out.status.code(), Some(1));
}

#[test]
fn the_evaluation_scores_a_drag_and_a_scroll_scene() {
    // The default gestures on the tune side's drag and scroll scenes, seed 1:
    // every pinch found, every drag completed, every scroll a scroll (these
    // scenes are what the defaults were tuned on).
    for name in ["drag/clean", "scroll/clean"] {
        let scene = HandScene::named_with_size(name, 1, 352, 240).unwrap();
        let t = score(&scene, &run(&scene, GestureConfig::default()).unwrap());
        assert_eq!(
            (t.pinches, t.missed(), t.false_presses),
            (3, 0, 0),
            "{name}"
        );
        assert_eq!((t.false_scrolls, t.false_drags), (0, 0), "{name}");
        if name == "drag/clean" {
            assert_eq!(t.drags_completed, 3);
        } else {
            assert_eq!(t.scrolls, 3);
            assert!(t.scroll_error_ratio() < 0.05, "{}", t.scroll_error_ratio());
        }
    }
}
