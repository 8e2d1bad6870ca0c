use finger_mouse::synth::Scene;
use finger_mouse::{Frame, Method, Tracker, TrackerConfig};
fn main() {
    let args: Vec<String> = std::env::args().collect();
    let scene_name = args.get(1).map(|s| s.as_str()).unwrap_or("circle-fast");
    let method = Method::parse(args.get(2).map(|s| s.as_str()).unwrap_or("adaptive")).unwrap();
    let sigma: Option<f32> = args.get(3).and_then(|s| s.parse().ok());
    let seed: u64 = args.get(4).and_then(|s| s.parse().ok()).unwrap_or(1);
    let scene = Scene::named(scene_name, seed).unwrap();
    let (w, h) = (scene.width(), scene.height());
    let mut px = vec![0u8; (w * h * 4) as usize];
    scene.render_mut(0, &mut px).unwrap();
    let redetect = args.get(5).is_some();
    let cfg = TrackerConfig {
        sigma,
        redetect,
        seed,
        ..TrackerConfig::with_method(method, 50)
    };
    let mut t = Tracker::new(&Frame::new(&px, w, h).unwrap(), scene.initial_box(), cfg).unwrap();
    let mut prev = scene.truth(0).unwrap();
    for i in 1..scene.len() {
        scene.render_mut(i, &mut px).unwrap();
        let e = t.track(&Frame::new(&px, w, h).unwrap()).unwrap();
        let tr = scene.truth(i).unwrap_or((f32::NAN, f32::NAN));
        let err = (e.x - tr.0).hypot(e.y - tr.1);
        let sp = (tr.0 - prev.0).hypot(tr.1 - prev.1);
        prev = tr;
        println!(
            "{i:4} truth ({:6.1},{:6.1}) speed {:5.1} est ({:7.1},{:7.1}) err {:6.1} rho {:.2} neff {:5.1} seg {:?} re {}",
            tr.0,
            tr.1,
            sp,
            e.x,
            e.y,
            err,
            e.confidence,
            e.n_eff,
            t.segment(),
            e.reacquired
        );
        if err > 200.0 {
            break;
        }
    }
}
