//! Per-frame trace of one tracker on one synthetic scene: truth, speed,
//! estimate, error, ρ at the estimate, N_eff, the adaptive prior's segment,
//! and whether the frame was re-acquired. For looking at how a method loses
//! the tip, frame by frame.
//!
//! `cargo run --release --example trace -- SCENE [METHOD] [SIGMA|-] [SEED] [--redetect]`
//!
//! e.g. `cargo run --release --example trace -- circle-fast velocity - 1`

use finger_mouse::{Frame, Method, Tracker, TrackerConfig};
use finger_mouse_scenes::Scene;

fn main() {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let redetect = args.iter().any(|a| a == "--redetect");
    let pos: Vec<&str> = args
        .iter()
        .filter(|a| !a.starts_with("--"))
        .map(|s| s.as_str())
        .collect();
    let scene_name = pos.first().copied().unwrap_or("circle-fast");
    let method = match Method::parse(pos.get(1).copied().unwrap_or("adaptive")) {
        Ok(m) => m,
        Err(e) => return eprintln!("{e}"),
    };
    let sigma: Option<f32> = pos.get(2).and_then(|s| s.parse().ok());
    let seed: u64 = pos.get(3).and_then(|s| s.parse().ok()).unwrap_or(1);
    let sized = scene_name.split_once('@').and_then(|(name, size)| {
        let (w, h) = size.split_once('x')?;
        Some((name, w.parse().ok()?, h.parse().ok()?))
    });
    let scene = match sized.map_or_else(
        || Scene::named(scene_name, seed),
        |(name, w, h)| Scene::named_with_size(name, seed, w, h),
    ) {
        Ok(s) => s,
        Err(e) => return eprintln!("{e}"),
    };
    let (w, h) = (scene.width(), scene.height());
    let mut px = vec![0u8; (w * h * 4) as usize];
    scene.render_mut(0, &mut px).expect("render");
    let config = if args.iter().any(|a| a == "--default") {
        TrackerConfig {
            seed,
            ..TrackerConfig::default()
        }
    } else {
        TrackerConfig {
            sigma,
            redetect,
            seed,
            ..TrackerConfig::with_method(method, 50)
        }
    };
    let first = Frame::new(&px, w, h).expect("frame");
    let mut tracker = Tracker::new(&first, scene.initial_box(), config).expect("tracker");
    println!("frame,truth_x,truth_y,speed,x,y,error,rho,n_eff,segment,reacquired,lost");
    let mut prev = scene.truth(0);
    for i in 1..scene.len() {
        scene.render_mut(i, &mut px).expect("render");
        let e = tracker
            .track(&Frame::new(&px, w, h).expect("frame"))
            .expect("track");
        let truth = scene.truth(i);
        let (tx, ty) = truth.unwrap_or((f32::NAN, f32::NAN));
        let speed = match (prev, truth) {
            (Some(a), Some(b)) => (a.0 - b.0).hypot(a.1 - b.1),
            _ => f32::NAN,
        };
        prev = truth;
        println!(
            "{i},{tx:.1},{ty:.1},{speed:.1},{:.1},{:.1},{:.2},{:.3},{:.1},{:?},{},{}",
            e.x,
            e.y,
            (e.x - tx).hypot(e.y - ty),
            e.confidence,
            e.n_eff,
            tracker.segment(),
            e.reacquired,
            e.lost
        );
    }
}
