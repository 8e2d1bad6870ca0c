//! The default tracker alone on some facing scenes of one side of the
//! split, from both starts (the marker finder and the truth box), with each
//! scene's frames rendered once into a cache on disk: a quicker loop than
//! `finger-mouse eval --split SIDE --facing` while changing the tracker.
//!
//! `cargo run --release -p finger-mouse-tools --example facing_default -- tune [SCENE,...] [SEEDS]`
//!
//! e.g. `... -- tune reach/red,trace/red 5`; without scenes (or `-`), all
//! of the side's; SEEDS the side's first K (default all). The cache is
//! `$CACHE` (default `target/facing-cache`): raw RGBA, one file per scene
//! and seed, written on the first run and read after.

use finger_mouse::error::Error;
use finger_mouse::{Frame, Tracker, TrackerConfig};
use finger_mouse_scenes::{Label, Scene, Split};
use finger_mouse_tools::eval::facing::{StartSummary, run_facing_frames, summarize_facing};
use std::fs;
use std::path::PathBuf;
use std::time::Instant;

/// Every frame of `scene`, from the cache or rendered into it.
fn frames(scene: &Scene, name: &str, seed: u64) -> Result<Vec<u8>, Error> {
    let dir = PathBuf::from(std::env::var("CACHE").unwrap_or("target/facing-cache".into()));
    let file = dir.join(format!(
        "{}-{seed}-{}x{}.rgba",
        name.replace('/', "_"),
        scene.width(),
        scene.height()
    ));
    let size = (scene.width() * scene.height() * 4) as usize;
    if let Ok(all) = fs::read(&file)
        && all.len() == size * scene.len()
    {
        return Ok(all);
    }
    let mut all = vec![0u8; size * scene.len()];
    for (i, rgba) in all.chunks_exact_mut(size).enumerate() {
        scene.render_mut(i, rgba)?;
    }
    let _ = fs::create_dir_all(&dir);
    if let Err(e) = fs::write(&file, &all) {
        eprintln!("not cached ({}): {e}", file.display());
    }
    Ok(all)
}

/// The share of the visible frames whose estimate, off the tape, lay on a
/// look-alike of its colour: the lips, the clothes or a red object, %.
fn on_look_alikes(s: &StartSummary) -> f32 {
    let off: usize = s.off_on.iter().sum();
    let on: usize = [Label::Lips, Label::Clothes, Label::Lookalike]
        .iter()
        .map(|l| s.off_on[l.index()])
        .sum();
    if off == 0 {
        0.0
    } else {
        s.summary.off_percent * on as f32 / off as f32
    }
}

fn cells(s: &StartSummary) -> String {
    format!(
        "{:.2} | {:.1} | {:.1} | {:.1} | {} | {}",
        s.summary.mean,
        s.summary.off_percent,
        s.summary.lost_visible_percent,
        on_look_alikes(s),
        s.recovery_cell(),
        s.off_cell()
    )
}

/// `TRACE=SCENE:SEED`: that case's frames, from the box, one line each.
fn trace(split: Split, spec: &str) -> Result<(), Error> {
    let (name, seed) = spec.split_once(':').unwrap_or((spec, "1"));
    let seed: u64 = seed.parse().unwrap_or(1);
    let case = split
        .facing_cases()
        .into_iter()
        .find(|c| c.scene == name)
        .ok_or(Error::UnknownName {
            kind: "facing scene of the side",
            name: name.to_string(),
            known: &[],
        })?;
    let scene = case.scene(seed)?;
    let all = frames(&scene, case.scene, seed)?;
    let size = (scene.width() * scene.height() * 4) as usize;
    let (w, h) = (scene.width(), scene.height());
    let config = TrackerConfig {
        seed,
        ..TrackerConfig::default()
    };
    if std::env::var("LABELS").is_ok() {
        let mut seen = std::collections::BTreeMap::<String, Vec<(u32, u32)>>::new();
        for y in (0..h).step_by(16) {
            for x in (0..w).step_by(16) {
                let l = format!("{:?}", scene.label_at(0, x as f32, y as f32));
                seen.entry(l).or_default().push((x, y));
            }
        }
        for (l, v) in seen {
            println!("{l}: {:?}", &v[..v.len().min(6)]);
        }
        return Ok(());
    }
    let mut t = Tracker::new(
        &Frame::new(&all[..size], w, h)?,
        scene.initial_box(),
        config,
    )?;
    for i in 1..scene.len() {
        let frame = Frame::new(&all[i * size..(i + 1) * size], w, h)?;
        let e = t.track(&frame)?;
        let (tx, ty) = scene.truth(i).unwrap_or((f32::NAN, f32::NAN));
        let err = (e.x - tx).hypot(e.y - ty);
        println!(
            "{i:4} truth {tx:6.1} {ty:6.1} est {:6.1} {:6.1} err {err:6.1} rho {:.3} share {:.2} (truth {:.2}) v {:5.1} {:5.1}{}{} on {:?}",
            e.x,
            e.y,
            e.confidence,
            t.look_alike_share(&frame, e.x, e.y),
            t.look_alike_share(&frame, tx, ty),
            e.vx,
            e.vy,
            if e.lost { " LOST" } else { "" },
            if e.reacquired { " REACQ" } else { "" },
            scene.label_at(i, e.x, e.y)
        );
    }
    Ok(())
}

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let split = match Split::from_name(args.first().map_or("tune", |s| s.as_str())) {
        Ok(s) => s,
        Err(e) => return eprintln!("{e}"),
    };
    let scenes: Vec<String> = args
        .get(1)
        .filter(|s| s.as_str() != "-")
        .map(|s| s.split(',').map(str::to_string).collect())
        .unwrap_or_default();
    let k: usize = args
        .get(2)
        .and_then(|s| s.parse().ok())
        .unwrap_or(usize::MAX);
    if let Ok(spec) = std::env::var("TRACE") {
        if let Err(e) = trace(split, &spec) {
            eprintln!("{e}");
        }
        return;
    }
    let seeds: Vec<u64> = split.seeds().take(k).collect();
    let start = Instant::now();
    println!(
        "| scene | start | mean px | % > 10 px | % lost | % on lips, clothes, look-alike | recovery | off frames on |"
    );
    println!("|---|---|---:|---:|---:|---:|---|---|");
    let mut sums = [(0.0f32, 0.0f32, 0.0f32); 2];
    let mut rows = 0;
    for case in split.facing_cases() {
        if !scenes.is_empty() && !scenes.iter().any(|s| s == case.scene) {
            continue;
        }
        let mut runs = Vec::new();
        for &seed in &seeds {
            let run = case.scene(seed).and_then(|scene| {
                let all = frames(&scene, case.scene, seed)?;
                let size = (scene.width() * scene.height() * 4) as usize;
                run_facing_frames(&scene, TrackerConfig::default(), seed, |i, rgba| {
                    rgba.copy_from_slice(&all[i * size..(i + 1) * size]);
                    Ok(())
                })
            });
            match run {
                Ok(r) => runs.push(r),
                Err(e) => return eprintln!("{}: {e}", case.scene),
            }
        }
        let s = summarize_facing(&runs);
        for (k, (name, st)) in [("finder", &s.from_finder), ("box", &s.from_box)]
            .into_iter()
            .enumerate()
        {
            println!("| {} | {name} | {} |", case.scene, cells(st));
            sums[k].0 += st.summary.mean;
            sums[k].1 += st.summary.off_percent;
            sums[k].2 += on_look_alikes(st);
        }
        rows += 1;
    }
    for (k, name) in ["finder", "box"].into_iter().enumerate() {
        let n = rows.max(1) as f32;
        println!(
            "| mean of {rows} rows | {name} | {:.2} | {:.1} | | {:.1} | | |",
            sums[k].0 / n,
            sums[k].1 / n,
            sums[k].2 / n
        );
    }
    eprintln!("({:.0} s)", start.elapsed().as_secs_f64());
}
