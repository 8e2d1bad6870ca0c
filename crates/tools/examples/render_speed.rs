//! How fast the synthetic scenes render, natively: milliseconds per frame
//! (mean, 95th percentile, most) and frames per second, per frame size, for
//! desk scenes and facing looks, every frame of a clip in order.
//!
//! ```text
//! cargo run --release -p finger-mouse-tools --example render_speed [seeds]
//! ```
//!
//! The facing looks without a codec measure the renderer (room, sprites,
//! lips, hand, camera); `mjpeg` adds the real JPEG round trip, `dim-h264`
//! OpenH264's encode and decode of each frame. Building a scene (the room,
//! the sprites, the camera over the clip) is timed apart.

use finger_mouse_scenes::{Scene, SceneConfig};
use std::time::Instant;

fn main() -> Result<(), finger_mouse::Error> {
    let seeds: u64 = std::env::args()
        .nth(1)
        .and_then(|s| s.parse().ok())
        .unwrap_or(2);
    let rows: &[(&str, bool)] = &[
        ("targets/clean", false),
        ("targets/jpeg", false),
        ("point/light", false),
        ("point/red", false),
        ("point/backlit", false),
        ("point/dim-h264", true),
        ("point/dim-h264", false),
        ("point/mjpeg", false),
        ("wave/light", false),
    ];
    println!("| scene | codec | size | build ms | ms/frame mean | p95 | max | frames/s |");
    println!("|---|---|---|---:|---:|---:|---:|---:|");
    for &(name, raw) in rows {
        for (w, h) in [(352u32, 240u32), (640, 480), (1280, 720)] {
            let mut times = Vec::new();
            let mut build = 0.0;
            for seed in 201..201 + seeds {
                let t0 = Instant::now();
                let scene = if raw {
                    // The look without its codec.
                    let mut c = SceneConfig::named(name)?;
                    c.width = w;
                    c.height = h;
                    c.tape_size = 16.0 * h as f32 / 240.0;
                    c.h264_kbps = None;
                    Scene::with_config(name, seed, c)?
                } else {
                    Scene::named_with_size(name, seed, w, h)?
                };
                build += t0.elapsed().as_secs_f64() * 1e3;
                let mut rgba = vec![0u8; (w * h * 4) as usize];
                for i in 0..scene.len() {
                    let t0 = Instant::now();
                    scene.render_mut(i, &mut rgba)?;
                    times.push(t0.elapsed().as_secs_f64() * 1e3);
                }
            }
            times.sort_by(f64::total_cmp);
            let mean = times.iter().sum::<f64>() / times.len() as f64;
            let p95 = times[(0.95 * (times.len() - 1) as f64) as usize];
            let codec = match (name.split_once('/').map(|p| p.1), raw) {
                (Some("dim-h264"), false) => "H.264",
                (Some("mjpeg" | "jpeg"), _) => "JPEG",
                _ => "none",
            };
            println!(
                "| {name} | {codec} | {w}×{h} | {:.0} | {mean:.2} | {p95:.2} | {:.2} | {:.0} |",
                build / seeds as f64,
                times[times.len() - 1],
                1e3 / mean
            );
        }
    }
    Ok(())
}
