//! The tuning of the gesture defaults (docs/results.md, "Gestures"), on the
//! tune side only: the gestures with some settings changed, over the tune
//! side's scenes of the given families and its first seeds, pooled. Each
//! scene is tracked once and every setting is run on the same tips.
//!
//! ```text
//! cargo run --release -p finger-mouse-tools --example gesture_sweep -- \
//!     click,drag,scroll,near,occlusion,pointing 2 default drag=0.35,hold=300
//! ```
//!
//! Each argument after the seeds is one setting: `default`, or `key=value`
//! pairs joined by commas. Keys: enter, leave, freeze, speed, drag, hold,
//! min, lost (GestureConfig's pinch_enter, pinch_leave, freeze_ratio,
//! freeze_speed, drag_start, scroll_hold_ms, min_frames, lost_frames).
//! With `DETAIL=1` in the environment, every scripted pinch whose release
//! comes more than 2 frames late, and every drag not completed, is listed
//! for the first setting. With `CACHE=DIR`, each scene's tips are kept in
//! `DIR` and read back on the next run (the tracker is deterministic; delete
//! the folder after changing it). With `TRACE=LABEL:SEED` (a case's label, as
//! `drag/clean 640×480`, and a seed), that case's frames are printed for
//! the first setting: the script's pinch, the phase, press and release, the
//! ratio, both tips and the cursor. With `MARGINS=1`, the ratios the tips
//! read are summed up per family: the least on a frame the script does not
//! pinch (for `near`, the closest near miss) and the greatest on a frame it
//! does (a touch), by the line's angle in the image (in bins of 15° from
//! the horizontal), over the sizes along the line and, as before issue 28,
//! over the windows' widths (the scene's boxes). `SPLIT=report` runs on
//! the report side instead, for reporting a setting chosen on the tune
//! side, never for choosing one.
use finger_mouse::pointer::{GestureConfig, HandTips};
use finger_mouse_scenes::{HandScene, Split};
use finger_mouse_tools::gesture_eval::{MATCH_FRAMES, Tally, detected, run_tips, score, track};

fn config(spec: &str) -> GestureConfig {
    let mut c = GestureConfig::default();
    if spec == "default" {
        return c;
    }
    for kv in spec.split(',') {
        let (k, v) = kv.split_once('=').expect("key=value");
        let v: f64 = v.parse().expect("a number");
        match k {
            "enter" => c.pinch_enter = v as f32,
            "leave" => c.pinch_leave = v as f32,
            "freeze" => c.freeze_ratio = v as f32,
            "speed" => c.freeze_speed = v as f32,
            "drag" => c.drag_start = v as f32,
            "hold" => c.scroll_hold_ms = v,
            "min" => c.min_frames = v as u32,
            "lost" => c.lost_frames = v as u32,
            _ => panic!("unknown key {k}"),
        }
    }
    c
}

/// The tips of `scene`, tracked, or read from `$CACHE/name` if kept there.
fn cached(scene: &HandScene, name: &str) -> Vec<HandTips> {
    let Some(dir) = std::env::var_os("CACHE") else {
        return track(scene).expect("tracked");
    };
    let path = std::path::Path::new(&dir).join(name.replace(['/', ' ', '×'], "_"));
    let point = |x: f32, y: f32| (x.is_finite() && y.is_finite()).then_some((x, y));
    if let Ok(text) = std::fs::read_to_string(&path) {
        return text
            .lines()
            .map(|l| {
                let v: Vec<f32> = l.split(' ').map(|t| t.parse().expect("a number")).collect();
                HandTips {
                    index: point(v[0], v[1]),
                    thumb: point(v[2], v[3]),
                    index_size: v[4],
                    thumb_size: v[5],
                }
            })
            .collect();
    }
    let tips = track(scene).expect("tracked");
    let nan = (f32::NAN, f32::NAN);
    let text: String = tips
        .iter()
        .map(|t| {
            let (i, th) = (t.index.unwrap_or(nan), t.thumb.unwrap_or(nan));
            format!(
                "{} {} {} {} {} {}\n",
                i.0, i.1, th.0, th.1, t.index_size, t.thumb_size
            )
        })
        .collect();
    std::fs::create_dir_all(&dir).expect("cache folder");
    std::fs::write(&path, text).expect("cache written");
    tips
}

fn main() {
    let a: Vec<String> = std::env::args().collect();
    let families: Vec<&str> = a[1].split(',').collect();
    let seeds: usize = a[2].parse().expect("seeds");
    let configs: Vec<GestureConfig> = a[3..].iter().map(|s| config(s)).collect();
    let detail = std::env::var_os("DETAIL").is_some();
    let trace = std::env::var("TRACE").ok();
    let margins = std::env::var_os("MARGINS").is_some();
    let split = match std::env::var("SPLIT").as_deref() {
        Ok("report") => Split::Report,
        _ => Split::Tune,
    };
    // Per family and angle bin, over the sizes and over the windows: the
    // least ratio while open, the greatest while pinched.
    let mut ratios: Vec<(String, usize, [f32; 4])> = Vec::new();
    let mut all = vec![Tally::default(); configs.len()];
    for case in split.hand_cases() {
        if !families.iter().any(|f| case.scene.starts_with(f)) {
            continue;
        }
        for seed in split.seeds().take(seeds) {
            let scene = case.hand_scene(seed).expect("scene");
            let tips = cached(&scene, &format!("{}-{}-{seed}", split.name(), case.label()));
            if margins {
                let family = case.scene.split('/').next().unwrap_or("").to_string();
                let windows = 0.5 * (scene.initial_box().width + scene.thumb_box().width) as f32;
                for (i, t) in tips.iter().enumerate() {
                    let (Some(ratio), Some(a), Some(b)) = (t.ratio(), t.index, t.thumb) else {
                        continue;
                    };
                    let (dx, dy) = (b.0 - a.0, b.1 - a.1);
                    let angle = (dy.abs().atan2(dx.abs())).to_degrees();
                    let bin = ((angle / 15.0) as usize).min(5);
                    let by_window = (dx * dx + dy * dy).sqrt() / windows;
                    if !ratios.iter().any(|r| r.0 == family && r.1 == bin) {
                        ratios.push((
                            family.clone(),
                            bin,
                            [f32::INFINITY, 0.0, f32::INFINITY, 0.0],
                        ));
                    }
                    let r = &mut ratios
                        .iter_mut()
                        .find(|r| r.0 == family && r.1 == bin)
                        .expect("bin")
                        .2;
                    if scene.pressed(i) {
                        (r[1], r[3]) = (r[1].max(ratio), r[3].max(by_window));
                    } else {
                        (r[0], r[2]) = (r[0].min(ratio), r[2].min(by_window));
                    }
                }
            }
            for (k, c) in configs.iter().enumerate() {
                let run = run_tips(&scene, &tips, *c).expect("run");
                let t = score(&scene, &run);
                if k == 0 && trace.as_deref() == Some(&format!("{}:{seed}", case.label())) {
                    for (i, (f, t)) in run.frames.iter().zip(&tips).enumerate() {
                        let st = &f.state;
                        println!(
                            "{i:4} {} {:?} p{} r{} ratio {:.2} idx {:?} th {:?} cur {:.1},{:.1} frozen {}",
                            scene.pressed(i) as u8,
                            st.phase,
                            st.press as u8,
                            st.release as u8,
                            st.ratio,
                            t.index.map(|p| (p.0.round(), p.1.round())),
                            t.thumb.map(|p| (p.0.round(), p.1.round())),
                            st.pointer.x,
                            st.pointer.y,
                            st.frozen as u8
                        );
                    }
                }
                if detail && k == 0 {
                    let found = detected(&run);
                    for (first, end) in scene.presses() {
                        let m = found
                            .iter()
                            .find(|p| p.0 + MATCH_FRAMES >= first && p.0 < end);
                        let late = m.map(|p| p.1 as i64 - end as i64);
                        if late.is_none_or(|l| l > 2) {
                            println!(
                                "  {} seed {seed}: scripted {first}..{end}, detected {m:?}",
                                case.label()
                            );
                        }
                    }
                    for p in &found {
                        if !scene
                            .presses()
                            .any(|(a, b)| p.0 + MATCH_FRAMES >= a && p.0 < b)
                        {
                            println!("  {} seed {seed}: false pinch {p:?}", case.label());
                        }
                    }
                    if t.drift.1 > 3.0 {
                        println!(
                            "  {} seed {seed}: drift {:.1} page px",
                            case.label(),
                            t.drift.1
                        );
                    }
                    if t.drags_completed < t.drags {
                        println!(
                            "  {} seed {seed}: drags {}/{} false scrolls {} err max {:.1}; detected {found:?} scripted {:?}",
                            case.label(),
                            t.drags_completed,
                            t.drags,
                            t.false_scrolls,
                            t.drag_error.1,
                            scene.presses().collect::<Vec<_>>()
                        );
                    }
                }
                all[k].add(&t);
            }
        }
    }
    ratios.sort_by(|a, b| (&a.0, a.1).cmp(&(&b.0, b.1)));
    for (family, bin, r) in &ratios {
        println!(
            "{family} {:>2}–{:>2}°: least while open {:.2} (windows {:.2}), greatest while pinched {:.2} (windows {:.2})",
            bin * 15,
            bin * 15 + 15,
            r[0],
            r[2],
            r[1],
            r[3]
        );
    }
    for (spec, t) in a[3..].iter().zip(&all) {
        println!(
            "{spec}: missed={} false={} fpm={:.2} press={:.2}/{} rel={:.2}/{} drift={:.2}/{:.2} drags={}/{} dragerr={:.1}/{:.1} scroll={:.3} fs={} fd={}",
            t.missed(),
            t.false_presses,
            t.false_per_minute(),
            t.press_latency_mean(),
            t.press_latency.1,
            t.release_latency_mean(),
            t.release_latency.1,
            t.drift_mean(),
            t.drift.1,
            t.drags_completed,
            t.drags,
            t.drag_error.0 / t.drags.max(1) as f64,
            t.drag_error.1,
            t.scroll_error_ratio(),
            t.false_scrolls,
            t.false_drags
        );
    }
}
