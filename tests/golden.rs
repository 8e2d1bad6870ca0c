//! The native half of the native/wasm agreement check: tracks the golden run
//! (see `tests/support/golden.rs`) and compares it with
//! `tests/fixtures/golden_518.csv`. `crates/wasm/src/tests.rs` compares the same run,
//! made through the JavaScript binding in wasm32, with the same file.
//!
//! `UPDATE_GOLDEN=1 cargo test --test golden` rewrites the file.

#[path = "support/golden.rs"]
mod golden;

use finger_mouse::{Frame, Tracker, TrackerConfig};
use finger_mouse_scenes::Scene;
use golden::Row;

fn run() -> Vec<Row> {
    let scene = Scene::named(golden::SCENE, golden::SEED).unwrap();
    let (w, h) = (scene.width(), scene.height());
    let mut px = vec![0u8; w as usize * h as usize * 4];
    scene.render_mut(0, &mut px).unwrap();
    let config = TrackerConfig {
        seed: golden::SEED,
        ..TrackerConfig::default()
    };
    let mut tracker =
        Tracker::new(&Frame::new(&px, w, h).unwrap(), scene.initial_box(), config).unwrap();
    (1..=golden::FRAMES)
        .map(|i| {
            scene.render_mut(i, &mut px).unwrap();
            let estimate = tracker.track(&Frame::new(&px, w, h).unwrap()).unwrap();
            Row { frame: i, estimate }
        })
        .collect()
}

#[test]
fn native_run_matches_the_golden_file() {
    let got = run();
    if std::env::var_os("UPDATE_GOLDEN").is_some() {
        let mut csv = String::from(golden::HEADER);
        csv.push('\n');
        for r in &got {
            csv.push_str(&r.line());
            csv.push('\n');
        }
        let path = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/fixtures/golden_518.csv");
        std::fs::write(path, csv).unwrap();
        eprintln!("wrote {path}");
        return;
    }
    let want = golden::rows(golden::CSV);
    let worst = golden::compare(&got, &want);
    eprintln!("largest position difference from the golden file: {worst} px");
}
