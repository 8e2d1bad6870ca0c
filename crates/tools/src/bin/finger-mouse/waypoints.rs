//! `synth --waypoints X,Y,MOVE,REST;…`: a scene whose tip goes from
//! waypoint to waypoint (a minimum-jerk stroke of MOVE frames to each, then
//! a rest of REST frames there), in the `hold` scene's look; for the
//! browser tests that aim the tip at what their own page shows.

use crate::CliError;
use finger_mouse_scenes::{Path, Scene, SceneConfig};

/// The most waypoints taken.
const MAX_WAYPOINTS: usize = 200;

/// The path of `spec`: `X,Y,MOVE,REST` (camera px, frames) separated by
/// `;`, starting at the first waypoint (its MOVE is 0).
///
/// # Errors
///
/// A usage error naming the waypoint that is not four numbers, or the
/// first's MOVE that is not 0.
pub fn path(spec: &str) -> Result<Path, CliError> {
    let mut path: Option<Path> = None;
    let points: Vec<&str> = spec.split(';').filter(|p| !p.trim().is_empty()).collect();
    if points.is_empty() || points.len() > MAX_WAYPOINTS {
        return Err(CliError::usage(format!(
            "--waypoints: expected 1 to {MAX_WAYPOINTS} waypoints X,Y,MOVE,REST separated by ';'"
        )));
    }
    for (i, point) in points.iter().enumerate() {
        let n: Vec<f32> = point
            .split(',')
            .map(|v| v.trim().parse::<f32>())
            .collect::<Result<_, _>>()
            .ok()
            .filter(|n: &Vec<f32>| n.len() == 4 && n.iter().all(|v| v.is_finite()) && n[2] >= 0.0 && n[3] >= 0.0)
            .ok_or_else(|| {
                CliError::usage(format!(
                    "--waypoints: waypoint {} '{point}' is not X,Y,MOVE,REST (px, px, frames ≥ 0, frames ≥ 0)",
                    i + 1
                ))
            })?;
        let (to, moving, rest) = ((n[0], n[1]), n[2], n[3]);
        path = Some(match path {
            None if moving != 0.0 => {
                return Err(CliError::usage(
                    "--waypoints: the first waypoint's MOVE must be 0 (the tip starts there)",
                ));
            }
            None => Path::new(to).pause(rest),
            Some(p) => p.line_to(to, moving).pause(rest),
        });
    }
    path.ok_or_else(|| CliError::usage("--waypoints: no waypoint"))
}

/// The scene of `spec` at `width`×`height` in the `hold` scene's look (its
/// tape scaled as a named scene's is).
///
/// # Errors
///
/// As [`path`], and the scene's own refusals (a size out of range, a
/// first waypoint that does not show half of the tape).
pub fn scene(spec: &str, seed: u64, (width, height): (u32, u32)) -> Result<Scene, CliError> {
    let mut config = SceneConfig::named("hold")?;
    let k = (width as f32 / config.width as f32).min(height as f32 / config.height as f32);
    config.tape_size = (config.tape_size * k).clamp(4.0, 128.0);
    config.width = width;
    config.height = height;
    Ok(Scene::from_path(path(spec)?, config, seed)?)
}
