//! The golden run shared by `tests/golden.rs` (native) and `crates/wasm/src/tests.rs`
//! (wasm32): the "518" scene, noise seed 1, the default tracker with seed 1,
//! `FRAMES` frames tracked after the first.

use finger_mouse::Estimate;

/// The scene.
pub const SCENE: &str = "518";
/// The scene's noise seed and the tracker's seed.
pub const SEED: u64 = 1;
/// Frames tracked after the first.
pub const FRAMES: usize = 60;
/// Largest difference allowed in positions and velocities (px) and in ρ.
pub const TOLERANCE: f32 = 1e-3;
/// The checked-in file (`UPDATE_GOLDEN=1 cargo test --test golden` rewrites it).
pub const CSV: &str = include_str!("../fixtures/golden_518.csv");
/// Its header line.
pub const HEADER: &str = "frame,x,y,vx,vy,confidence,n_eff,lost,reacquired";

/// One frame's estimate as the file holds it.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Row {
    pub frame: usize,
    pub estimate: Estimate,
}

impl Row {
    /// The row as a CSV line.
    #[allow(dead_code)]
    pub fn line(&self) -> String {
        let e = &self.estimate;
        format!(
            "{},{:.5},{:.5},{:.5},{:.5},{:.6},{:.4},{},{}",
            self.frame,
            e.x,
            e.y,
            e.vx,
            e.vy,
            e.confidence,
            e.n_eff,
            e.lost as u8,
            e.reacquired as u8
        )
    }
}

/// Parses the file's rows.
pub fn rows(csv: &str) -> Vec<Row> {
    let mut lines = csv.lines();
    assert_eq!(lines.next(), Some(HEADER), "golden file header");
    lines
        .filter(|l| !l.trim().is_empty())
        .map(|l| {
            let f: Vec<&str> = l.split(',').collect();
            assert_eq!(f.len(), 9, "golden line {l:?}");
            let n = |i: usize| f[i].parse::<f32>().expect("number");
            Row {
                frame: f[0].parse().expect("frame"),
                estimate: Estimate {
                    x: n(1),
                    y: n(2),
                    vx: n(3),
                    vy: n(4),
                    confidence: n(5),
                    n_eff: n(6),
                    lost: f[7] == "1",
                    reacquired: f[8] == "1",
                },
            }
        })
        .collect()
}

/// Compares a run with the file; returns the largest position difference.
pub fn compare(got: &[Row], want: &[Row]) -> f32 {
    assert_eq!(got.len(), want.len(), "number of frames");
    let mut worst = 0.0f32;
    for (gr, wr) in got.iter().zip(want) {
        assert_eq!(gr.frame, wr.frame);
        let (g, w, frame) = (&gr.estimate, &wr.estimate, gr.frame);
        for (name, a, b) in [
            ("x", g.x, w.x),
            ("y", g.y, w.y),
            ("vx", g.vx, w.vx),
            ("vy", g.vy, w.vy),
            ("confidence", g.confidence, w.confidence),
        ] {
            // The file rounds to 5 decimals; allow for that on top.
            assert!(
                (a - b).abs() <= TOLERANCE + 1e-5,
                "frame {frame}: {name} = {a} but the golden file has {b}"
            );
        }
        assert_eq!(
            (g.lost, g.reacquired),
            (w.lost, w.reacquired),
            "frame {frame}"
        );
        worst = worst.max((g.x - w.x).abs()).max((g.y - w.y).abs());
    }
    worst
}
