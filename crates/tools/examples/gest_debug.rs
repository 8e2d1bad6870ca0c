//! Debug.
use finger_mouse::pointer::GestureConfig;
use finger_mouse::scenes::HandScene;
use finger_mouse_tools::gesture_eval::run;
fn main() {
    let a: Vec<String> = std::env::args().collect();
    let (w, h): (u32, u32) = (a[3].parse().unwrap(), a[4].parse().unwrap());
    let scene = HandScene::named_with_size(&a[1], a[2].parse().unwrap(), w, h).unwrap();
    let r = run(&scene, GestureConfig::default()).unwrap();
    for (i, f) in r.frames.iter().enumerate() {
        let s = f.state;
        let p = scene.pressed(i);
        if p || s.phase != finger_mouse::pointer::GesturePhase::Open || s.frozen {
            println!(
                "{i} truth={} {:?} frozen={} ratio={:.2} thumb={} press={} rel={} x={:.1} y={:.1} it={:?} tt={:?}",
                p as u8,
                s.phase,
                s.frozen,
                s.ratio,
                f.thumb_seen,
                s.press,
                s.release,
                s.pointer.x,
                s.pointer.y,
                scene.index_truth(i),
                scene.thumb_truth(i)
            );
        }
    }
}
