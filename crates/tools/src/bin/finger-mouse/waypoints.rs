//! `synth --path X,Y[,FRAMES[,HOLD]];…`: a tip that goes from waypoint to
//! waypoint (a minimum-jerk stroke of FRAMES frames to each, then a rest of
//! HOLD frames there), in a named scene's look; for the browser tests that
//! aim the tip at what their own page shows.

use crate::CliError;
use finger_mouse_scenes::Path;

/// The most waypoints taken.
const MAX_WAYPOINTS: usize = 200;

/// The path of `spec`: waypoints `X,Y[,FRAMES[,HOLD]]` (the clip's px,
/// frames; FRAMES and HOLD 0 when left out) separated by `;`, starting at
/// the first waypoint (its FRAMES must be 0).
///
/// `"320,240,0,30; 500,100,40,60"`: rest at (320, 240) for 30 frames, go
/// to (500, 100) in 40, rest there 60.
///
/// # Errors
///
/// A usage error naming the waypoint that is not two to four numbers
/// (frames ≥ 0), or the first's FRAMES that is not 0.
pub fn path(spec: &str) -> Result<Path, CliError> {
    let mut path: Option<Path> = None;
    let points: Vec<&str> = spec.split(';').filter(|p| !p.trim().is_empty()).collect();
    if points.is_empty() || points.len() > MAX_WAYPOINTS {
        return Err(CliError::usage(format!(
            "--path: expected 1 to {MAX_WAYPOINTS} waypoints X,Y[,FRAMES[,HOLD]] separated by ';'"
        )));
    }
    for (i, point) in points.iter().enumerate() {
        let n: Vec<f32> = point
            .split(',')
            .map(|v| v.trim().parse::<f32>())
            .collect::<Result<_, _>>()
            .ok()
            .filter(|n: &Vec<f32>| {
                (2..=4).contains(&n.len())
                    && n.iter().all(|v| v.is_finite())
                    && n[2..].iter().all(|&v| v >= 0.0)
            })
            .ok_or_else(|| {
                CliError::usage(format!(
                    "--path: waypoint {} '{point}' is not X,Y[,FRAMES[,HOLD]] (px, px, frames ≥ 0, frames ≥ 0)",
                    i + 1
                ))
            })?;
        let (to, moving) = ((n[0], n[1]), n.get(2).copied().unwrap_or(0.0));
        let rest = n.get(3).copied().unwrap_or(0.0);
        let p = match path {
            None if moving != 0.0 => {
                return Err(CliError::usage(
                    "--path: the first waypoint's FRAMES must be 0 (the tip starts there)",
                ));
            }
            None => Path::new(to),
            Some(p) => p.line_to(to, moving),
        };
        path = Some(if rest > 0.0 { p.pause(rest) } else { p });
    }
    path.ok_or_else(|| CliError::usage("--path: no waypoint"))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn waypoints_make_strokes_and_rests() {
        let p = path("320,240,0,30; 500,100,40,60").unwrap();
        assert_eq!(p.duration(), 130.0);
        assert_eq!(p.position(10.0), (320.0, 240.0));
        assert_eq!(p.position(100.0), (500.0, 100.0));
        assert_eq!(path("10,20").unwrap().duration(), 0.0);
        for bad in [
            "",
            "1",
            "1,2,3,4,5",
            "1,x",
            "1,2,-3",
            "1,2;3,NaN,4",
            "1,2,5",
        ] {
            assert!(path(bad).is_err(), "{bad}");
        }
    }
}
