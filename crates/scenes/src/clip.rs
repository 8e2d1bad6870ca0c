//! A scene as a YUV4MPEG2 clip ([`write_scene`]), through the core's
//! [`finger_mouse::y4m::Writer`]: what Chromium's fake webcam plays in the
//! browser tests, and what `finger-mouse synth` writes.

use crate::Scene;
use finger_mouse::Error;
use finger_mouse::y4m::{Writer, fps_ratio};
use std::io::Write;

/// Writes every frame of `scene` as a y4m stream to `out` (the scene's size
/// must be even). Allocates one frame buffer for the whole clip.
///
/// # Errors
///
/// As [`Writer::new`] and [`Writer::write_rgba`], and any error of
/// [`Scene::render_mut`].
pub fn write_scene<W: Write>(scene: &Scene, out: W) -> Result<(), Error> {
    write_scene_with(scene, out, |_, _| {})
}

/// [`write_scene`], with each frame passed to `each` (its index and its
/// RGBA bytes) after it is rendered and before it is written: to mark the
/// frames of a clip, for instance.
///
/// # Errors
///
/// As [`write_scene`].
pub fn write_scene_with<W: Write>(
    scene: &Scene,
    out: W,
    mut each: impl FnMut(usize, &mut [u8]),
) -> Result<(), Error> {
    let (num, den) = fps_ratio(scene.fps());
    let mut w = Writer::new(out, scene.width(), scene.height(), num, den)?;
    let mut rgba = vec![0u8; scene.width() as usize * scene.height() as usize * 4];
    for i in 0..scene.len() {
        scene.render_mut(i, &mut rgba)?;
        each(i, &mut rgba);
        w.write_rgba(&rgba)?;
    }
    w.flush()
}

#[cfg(test)]
#[allow(clippy::disallowed_methods)] // tests run natively only
mod tests {
    use super::*;
    use finger_mouse::y4m::Reader;

    #[test]
    fn scene_round_trip() {
        let scene = Scene::named("518", 1).unwrap();
        let mut out = Vec::new();
        write_scene(&scene, &mut out).unwrap();
        let mut r = Reader::new(&out[..]).unwrap();
        let mut back = vec![0u8; r.width() as usize * r.height() as usize * 4];
        assert_eq!(r.fps_ratio(), (30, 1));
        let mut orig = back.clone();
        let mut n = 0;
        while r.read_rgba_mut(&mut back).unwrap() {
            if n == 50 {
                scene.render_mut(n, &mut orig).unwrap();
                let (x, y) = scene.truth(n).unwrap();
                let i = (y.round() as usize * 352 + x.round() as usize) * 4;
                assert!(back[i] > 120 && back[i + 1] < 80, "{:?}", &back[i..i + 4]);
                let mean: f64 = orig
                    .iter()
                    .zip(&back)
                    .map(|(a, b)| (*a as f64 - *b as f64).abs())
                    .sum::<f64>()
                    / orig.len() as f64;
                assert!(mean < 3.0, "{mean}");
            }
            n += 1;
        }
        assert_eq!(n, scene.len());
    }
}
