//! The calibration of `init=auto` ([`Calibration`]) on one side's facing
//! scenes (the tune side's unless the first argument names another), frame by frame from frame 0, as the page runs it: for
//! each case, the frame it starts on by itself ([`Verdict::Clear`]) and
//! what the scene shows under the window, or the verdict it asks for the
//! circle with.
//!
//! `cargo run --release -p finger-mouse-tools --example calibration_views -- [SIDE] [SEEDS] [FRAMES]`
//!
//! SIDE: `tune` (default), `report` or `seen`; SEEDS: the side's first K
//! (default 5); FRAMES: how many frames of
//! each clip at most (default 90). Last, the calibration's cost per frame
//! (`see` and the mask written), by frame size.

use finger_mouse::Frame;
use finger_mouse::error::Error;
use finger_mouse::tracking::{Calibration, MarkerColor, Verdict};
use finger_mouse_scenes::Split;
use std::collections::BTreeMap;
use std::time::Instant;

fn main() -> Result<(), Error> {
    let mut args: Vec<String> = std::env::args().skip(1).collect();
    let split = match args.first().map(|a| Split::from_name(a)) {
        Some(Ok(split)) => {
            args.remove(0);
            split
        }
        _ => Split::Tune,
    };
    let seeds: u64 = args.first().and_then(|a| a.parse().ok()).unwrap_or(5);
    let frames: usize = args.get(1).and_then(|a| a.parse().ok()).unwrap_or(90);
    let (mut starts, mut on_tape, mut asked) = (0, 0, 0);
    let mut cost: BTreeMap<(u32, u32), (f64, u32)> = BTreeMap::new();
    for case in split.facing_cases() {
        for seed in split.seeds().take(seeds as usize) {
            let scene = case.scene(seed)?;
            let (w, h) = (scene.width(), scene.height());
            let mut rgba = vec![0u8; (w * h * 4) as usize];
            let mut cal = Calibration::new(w, h, MarkerColor::RED)?;
            let (mw, mh) = cal.mask_size();
            let mut mask = vec![0u8; (mw * mh * 4) as usize];
            let mut line = format!("{} seed {seed}:", case.scene);
            let mut last = None;
            for i in 0..frames.min(scene.len()) {
                scene.render_mut(i, &mut rgba)?;
                let t = Instant::now();
                let v = cal.see(&Frame::new(&rgba, w, h)?)?;
                cal.write_mask(&mut mask, [0, 229, 255, 176])?;
                let e = cost.entry((w, h)).or_default();
                e.0 += t.elapsed().as_secs_f64();
                e.1 += 1;
                if let Verdict::Clear { window } = v {
                    let (x, y) = window.center();
                    let label = scene.label_at(i, x, y);
                    let off = scene
                        .truth(i)
                        .map_or(f32::NAN, |(tx, ty)| (x - tx).hypot(y - ty));
                    line += &format!(" starts in frame {i} on {label:?} ({off:.1} px)");
                    starts += 1;
                    on_tape += (label == finger_mouse_scenes::Label::Tape) as u32;
                    last = None;
                    break;
                }
                last = Some((i, v));
            }
            if let Some((i, v)) = last {
                asked += cal.circle().is_some() as u32;
                line += &format!(" no start by frame {i}: {v:?}, circle {:?}", cal.circle());
            }
            println!("{line}");
        }
    }
    println!("started by itself: {starts}, on the tape: {on_tape}; the circle asked for: {asked}");
    for ((w, h), (secs, n)) in cost {
        println!(
            "{w}×{h}: {:.0} µs a frame (see and the mask), {n} frames",
            1e6 * secs / n as f64
        );
    }
    Ok(())
}
