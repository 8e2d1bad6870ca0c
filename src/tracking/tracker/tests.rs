//! The stages of [`Tracker::track`], one by one, on small synthetic frames.

use super::*;

/// A light desk with a red square of `side` px whose top-left pixel is `at`,
/// and a skin-coloured patch around it when `skin`: RGBA.
pub(super) fn desk((w, h): (u32, u32), at: (u32, u32), side: u32, skin: bool) -> Vec<u8> {
    let mut px: Vec<u8> = (0..w * h).flat_map(|_| [225, 215, 195, 255]).collect();
    let mut paint = |x0: u32, y0: u32, n: u32, rgb: [u8; 3]| {
        for y in y0..(y0 + n).min(h) {
            for x in x0..(x0 + n).min(w) {
                let i = ((y * w + x) * 4) as usize;
                px[i..i + 3].copy_from_slice(&rgb);
            }
        }
    };
    if skin {
        paint(
            at.0.saturating_sub(6),
            at.1.saturating_sub(6),
            side + 12,
            SKIN,
        );
    }
    paint(at.0, at.1, side, RED);
    px
}

/// The marker's red.
pub(super) const RED: [u8; 3] = [200, 25, 35];
/// A colour that [`crate::tracking::marker_finder::is_skin`] takes for skin.
pub(super) const SKIN: [u8; 3] = [200, 140, 100];

const SIZE: (u32, u32) = (96, 72);
/// The window drawn around the square of [`desk`] at (10, 10).
const WINDOW: Rect = Rect::new(9, 9, 14, 14);

fn frame(px: &[u8]) -> Frame<'_> {
    Frame::new(px, SIZE.0, SIZE.1).unwrap()
}

/// A tracker started on the square at (10, 10), with skin around it.
fn tracker(config: TrackerConfig) -> Tracker {
    let px = desk(SIZE, (10, 10), 12, true);
    Tracker::new(&frame(&px), WINDOW, config).unwrap()
}

fn centre(r: Rect) -> Vec2 {
    let (x, y) = r.center();
    Vec2::new(x, y)
}

fn mean_position(particles: &[Particle]) -> Vec2 {
    particles.iter().map(|p| p.position()).sum::<Vec2>() / particles.len() as f32
}

#[test]
fn a_frame_of_another_size_is_an_error_and_changes_nothing() {
    let mut t = tracker(TrackerConfig::default());
    let px = vec![0u8; 32 * 32 * 4];
    let before = t.particles().to_vec();
    assert_eq!(
        t.track(&Frame::new(&px, 32, 32).unwrap()),
        Err(Error::FrameSizeChanged {
            expected: SIZE,
            actual: (32, 32)
        })
    );
    assert_eq!(t.particles(), &before[..]);
    assert_eq!(t.window_size(), (14, 14));
    assert_eq!(t.frame_size(), SIZE);
    assert_eq!(t.last().position(), centre(WINDOW));
}

#[test]
fn predict_moves_the_particles_by_the_prior_within_the_frame() {
    let config = TrackerConfig {
        particles: 400,
        sigma: Some(0.5),
        ..TrackerConfig::with_method(Method::Velocity, 400)
    };
    let mut t = tracker(config);
    let start = centre(WINDOW);
    // Moving right by 4 px a frame: the velocity prior predicts 4 more.
    t.trajectory = Trajectory::starting_at(start - Vec2::new(4.0, 0.0));
    t.trajectory.push(start);
    let mut f = t.filter.take().unwrap();
    t.predict(&mut f);
    let moved = mean_position(f.particles()) - start;
    assert!((moved - Vec2::new(4.0, 0.0)).length() < 0.1, "{moved}");
    // Predicted 40 px left of the frame: every particle is held at its edge.
    t.trajectory.push(start - Vec2::new(40.0, 0.0));
    t.predict(&mut f);
    assert!(f.particles().iter().all(|p| p.x == 0.0));
}

#[test]
fn predict_spreads_more_at_speed() {
    let spread = |vx: f32| {
        let mut t = tracker(TrackerConfig::with_method(Method::General, 400));
        t.last.vx = vx;
        let mut f = t.filter.take().unwrap();
        t.predict(&mut f);
        let m = mean_position(f.particles());
        let var = f
            .particles()
            .iter()
            .map(|p| (p.position() - m).length_squared())
            .sum::<f32>()
            / 400.0;
        (0.5 * var).sqrt()
    };
    // σ = 8 at rest; 8 + 0.15 · 20 = 11 at 20 px a frame.
    assert!((spread(0.0) - 8.0).abs() < 1.0, "{}", spread(0.0));
    assert!((spread(20.0) - 11.0).abs() < 1.2, "{}", spread(20.0));
}

#[test]
fn weigh_gives_the_most_weight_to_the_best_match() {
    let mut t = tracker(TrackerConfig::default());
    let px = desk(SIZE, (10, 10), 12, true);
    let mut f = t.filter.take().unwrap();
    f.reset(centre(WINDOW), 4.0);
    let best_rho = t.weigh(&frame(&px), &mut f);
    assert!(best_rho > 0.9, "{best_rho}");
    let best = f.best();
    // The particles' likelihood, on their grid of samples.
    let on_grid = t.color.particle_rho_at(&frame(&px), best.position());
    assert_eq!(on_grid, best_rho);
    let sum: f32 = f.particles().iter().map(|p| p.weight).sum();
    assert!((sum - 1.0).abs() < 1e-5);
    assert!(f.n_eff() < 50.0);
}

#[test]
fn reacquire_searches_only_when_no_particle_matches() {
    let px = desk(SIZE, (70, 50), 12, true);
    let found_at = Vec2::new(75.5, 55.5);
    // The particles stay at the old place: nothing matches there.
    let mut t = tracker(TrackerConfig::default());
    let mut f = t.filter.take().unwrap();
    let best_rho = t.weigh(&frame(&px), &mut f);
    assert!(best_rho < 0.6, "{best_rho}");
    assert_eq!(
        t.reacquire(&frame(&px), &mut f, best_rho),
        Reacquisition::Jump
    );
    assert!((mean_position(f.particles()) - found_at).length() < 2.0);
    // Weighed again where they now are.
    assert!(f.n_eff() < 50.0);
    // A good match among the particles: no search.
    let mut t = tracker(TrackerConfig::default());
    let mut f = t.filter.take().unwrap();
    let before = f.particles().to_vec();
    assert_eq!(t.reacquire(&frame(&px), &mut f, 0.6), Reacquisition::None);
    assert_eq!(f.particles(), &before[..]);
    // Re-acquisition off: none either.
    let mut t = tracker(TrackerConfig {
        redetect: false,
        ..TrackerConfig::default()
    });
    let mut f = t.filter.take().unwrap();
    assert_eq!(t.reacquire(&frame(&px), &mut f, 0.0), Reacquisition::None);
}

#[test]
fn a_find_where_the_prior_expected_it_keeps_the_motion() {
    let px = desk(SIZE, (70, 50), 12, true);
    let mut t = tracker(TrackerConfig::default());
    // The trajectory heads for the find.
    t.trajectory = Trajectory::starting_at(Vec2::new(70.0, 52.0));
    let mut f = t.filter.take().unwrap();
    assert_eq!(
        t.reacquire(&frame(&px), &mut f, 0.0),
        Reacquisition::OnCourse
    );
}

#[test]
fn estimate_is_the_weighted_mean_after_which_the_filter_resamples() {
    let px = desk(SIZE, (10, 10), 12, true);
    let mut t = tracker(TrackerConfig::default());
    let mut f = t.filter.take().unwrap();
    f.reset(centre(WINDOW), 4.0);
    t.weigh(&frame(&px), &mut f);
    let (mean, n_eff) = (f.estimate(), f.n_eff());
    assert!(n_eff < 25.0, "{n_eff}: low enough to resample");
    let seen = t.estimate(&frame(&px), &mut f, Reacquisition::None);
    assert_eq!(seen.at.position, mean);
    assert_eq!(seen.at.rho, t.color.rho_at(&frame(&px), mean));
    assert_eq!(seen.n_eff, n_eff);
    assert!(f.particles().iter().all(|p| p.weight == 1.0 / 50.0));
    assert!((mean - centre(WINDOW)).length() < 1.5);
}

/// A red smear along x (one pixel in eight red, as a fast tip's colours
/// are diluted by the desk) over columns `x0..x1`, rows 18..30.
fn smear_frame(x0: u32, x1: u32) -> Vec<u8> {
    let mut px = desk(SIZE, (0, 0), 0, false);
    for y in 18..30 {
        for x in (x0..x1).filter(|x| (x + y) % 8 == 0) {
            let i = ((y * SIZE.0 + x) * 4) as usize;
            px[i..i + 3].copy_from_slice(&RED);
        }
    }
    px
}

#[test]
fn estimate_centres_on_a_smear_and_takes_the_particles_along() {
    let px = smear_frame(10, 80);
    let mut t = tracker(TrackerConfig::with_method(Method::Velocity, 50));
    // Moving right by 24 px a frame; the estimate is near the smear's
    // start, whose middle is ahead.
    let at = Vec2::new(30.0, 24.0);
    t.trajectory = Trajectory::starting_at(at - Vec2::new(24.0, 0.0));
    t.trajectory.push(at);
    let mut f = t.filter.take().unwrap();
    f.reset(at, 2.0);
    let seen = Match {
        position: at,
        rho: t.color.rho_at(&frame(&px), at),
    };
    assert!(seen.rho > 0.2 && seen.rho < 0.7, "{}", seen.rho);
    let before = f.particles().to_vec();
    let centred = t.centre_on_smear(&frame(&px), &mut f, seen);
    let shift = centred.position - at;
    assert!(
        shift.x > 0.0 && shift.x <= 12.0 && shift.y == 0.0,
        "{shift}"
    );
    assert_eq!(centred.rho, t.color.rho_at(&frame(&px), centred.position));
    for (p, q) in f.particles().iter().zip(&before) {
        assert_eq!(p.position(), q.position() + shift);
    }
    // After a re-acquisition the estimate stays the weighted mean.
    f.weigh(|_| 0.0);
    let mean = f.estimate();
    let seen = t.estimate(&frame(&px), &mut f, Reacquisition::Jump);
    assert_eq!(seen.at.position, mean);
}

#[test]
fn mean_shift_stands_in_for_the_filter() {
    let mut t = tracker(TrackerConfig::with_method(Method::MeanShift, 1));
    assert!(t.particles().is_empty());
    // The square moved by (3, 2); mean shift starts from the last estimate.
    let px = desk(SIZE, (13, 12), 12, true);
    let truth = Vec2::new(18.5, 17.5);
    let start = t.last().position();
    let rho_before = t.color.rho_at(&frame(&px), start);
    let seen = t.mean_shift(&frame(&px));
    let error = (seen.at.position - truth).length();
    assert!(error < 0.5 * (start - truth).length(), "{seen:?}");
    assert!(seen.at.rho > rho_before);
    // Mean shift's ρ is that of the whole histogram, the same to rounding.
    assert!((seen.at.rho - t.color.rho_at(&frame(&px), seen.at.position)).abs() < 1e-5);
    assert_eq!((seen.n_eff, seen.reacquisition), (1.0, Reacquisition::None));
}

#[test]
fn judge_asks_about_skin_after_a_miss() {
    let mut t = tracker(TrackerConfig::default());
    let bare = desk(SIZE, (40, 30), 12, false);
    let on_finger = desk(SIZE, (40, 30), 12, true);
    let at = Match {
        position: Vec2::new(45.5, 35.5),
        rho: 0.95,
    };
    // Not after a hit...
    assert_eq!(
        t.judge(&frame(&bare), at, Reacquisition::None),
        Verdict::Hit
    );
    // ...but after a miss: a match without skin is a miss.
    let nothing = Match { rho: 0.1, ..at };
    assert_eq!(
        t.judge(&frame(&bare), nothing, Reacquisition::None),
        Verdict::Miss
    );
    assert_eq!(
        t.judge(&frame(&bare), at, Reacquisition::None),
        Verdict::Miss
    );
    assert_eq!(
        t.judge(&frame(&on_finger), at, Reacquisition::None),
        Verdict::Hit
    );
    // A re-acquisition is a hit however little it matches: the search has
    // judged it (a streak of the marker's colour).
    for _ in 0..4 {
        t.judge(&frame(&bare), nothing, Reacquisition::None);
    }
    assert!(t.loss.is_lost());
    assert_eq!(
        t.judge(&frame(&bare), nothing, Reacquisition::Jump),
        Verdict::Hit
    );
    assert!(!t.loss.is_lost());
}

#[test]
fn a_look_alike_while_lost_sends_the_particles_back() {
    let bare = desk(SIZE, (60, 40), 12, false);
    let mut t = tracker(TrackerConfig::default());
    let last_good = centre(WINDOW);
    let at = Match {
        position: Vec2::new(65.5, 45.5),
        rho: 0.95,
    };
    for _ in 0..3 {
        assert_eq!(
            t.judge(&frame(&bare), Match { rho: 0.1, ..at }, Reacquisition::None),
            Verdict::Miss
        );
    }
    assert_eq!(
        t.judge(&frame(&bare), at, Reacquisition::None),
        Verdict::LookAlike
    );
    let mut f = t.filter.take().unwrap();
    f.reset(at.position, 2.0);
    let back = t.return_to_last_good(&mut f, at);
    assert_eq!(
        back,
        Match {
            position: last_good,
            rho: 0.95
        }
    );
    assert!((mean_position(f.particles()) - last_good).length() < 2.0);
}

#[test]
fn the_whole_track_follows_a_look_alike_back() {
    // Lost for good once the square is gone, then a skinless red square
    // appears under the particles: the estimate stays at the last good
    // position.
    let mut t = tracker(TrackerConfig::default());
    let empty = desk(SIZE, (0, 0), 0, false);
    for _ in 0..5 {
        assert!(t.track(&frame(&empty)).is_ok());
    }
    assert!(t.last().lost);
    let p = t.last().position();
    let square = (p.x as u32 - 5, p.y as u32 - 5);
    let bare = desk(SIZE, square, 12, false);
    let e = t.track(&frame(&bare)).unwrap();
    assert!(e.lost && !e.reacquired);
    assert_eq!(e.position(), centre(WINDOW));
}

/// Paints the right `pale` columns of [`desk`]'s 12 px square at `at` a
/// paler red.
fn pale_right(px: &mut [u8], (x0, y0): (u32, u32), pale: u32) {
    for y in y0..y0 + 12 {
        for x in x0 + 12 - pale..x0 + 12 {
            let i = ((y * SIZE.0 + x) * 4) as usize;
            px[i..i + 3].copy_from_slice(&[200, 100, 100]);
        }
    }
}

/// A square whose left half is the marker's red and right half a paler red:
/// two marker colours, in two bins.
fn two_reds(pale_share: u32) -> Vec<u8> {
    let mut px = desk(SIZE, (10, 10), 12, true);
    pale_right(&mut px, (10, 10), pale_share);
    px
}

#[test]
fn update_reference_moves_the_marker_colours_only_on_a_confident_hit() {
    let first = two_reds(6);
    let config = TrackerConfig {
        model_update: 0.5,
        update_above: 0.5,
        ..TrackerConfig::default()
    };
    let mut t = Tracker::new(&frame(&first), WINDOW, config).unwrap();
    let bins = t.color.bins().clone();
    let (red, pale, desk_bin) = (
        bins.bin(200, 25, 35),
        bins.bin(200, 100, 100),
        bins.bin(225, 215, 195),
    );
    assert_ne!(red, pale);
    let h0 = t.reference().to_vec();
    let now = two_reds(12);
    let at = Match {
        position: centre(WINDOW),
        rho: 0.9,
    };
    // Below update_above: nothing.
    t.update_reference(&frame(&now), Match { rho: 0.4, ..at });
    assert_eq!(t.reference(), &h0[..]);
    t.update_reference(&frame(&now), at);
    let h1 = t.reference();
    assert!(h1[pale] > h0[pale] && h1[red] < h0[red]);
    assert!((h1[pale] + h1[red] - h0[pale] - h0[red]).abs() < 1e-5);
    assert_eq!(h1[desk_bin], h0[desk_bin]);
    // Off by default.
    let mut t = Tracker::new(&frame(&first), WINDOW, TrackerConfig::default()).unwrap();
    t.update_reference(&frame(&now), at);
    assert_eq!(t.reference(), &h0[..]);
}

#[test]
fn update_motion_extends_the_trajectory_unless_the_tip_jumped() {
    let mut t = tracker(TrackerConfig::default());
    let start = centre(WINDOW);
    let seen = |x: f32, reacquisition| Seen {
        at: Match {
            position: Vec2::new(x, start.y),
            rho: 0.9,
        },
        n_eff: 30.0,
        reacquisition,
    };
    let s = seen(start.x + 3.0, Reacquisition::None);
    let e = t.update_motion(s, s.at);
    assert_eq!((e.vx, e.vy, e.confidence, e.n_eff), (3.0, 0.0, 0.9, 30.0));
    assert!(!e.reacquired && !e.lost);
    assert_eq!(t.trajectory.as_slice().len(), 2);
    assert_eq!(*t.last(), e);
    let s = seen(start.x + 9.0, Reacquisition::OnCourse);
    let e = t.update_motion(s, s.at);
    assert_eq!(e.vx, 6.0);
    assert!(e.reacquired);
    assert_eq!(t.trajectory.as_slice().len(), 3);
    let s = seen(80.0, Reacquisition::Jump);
    let e = t.update_motion(s, s.at);
    assert_eq!((e.vx, e.vy), (0.0, 0.0));
    assert_eq!(t.trajectory.as_slice(), &[Vec2::new(80.0, start.y)]);
    assert_eq!(t.segment(), Segment::Linear);
}

#[test]
fn refine_moves_a_matched_estimate_and_the_particles_to_the_marker_centroid() {
    // The square moved to (30, 20): its centre is (35.5, 25.5).
    let px = desk(SIZE, (30, 20), 12, true);
    let truth = Vec2::new(35.5, 25.5);
    let mut t = tracker(TrackerConfig::default());
    let mut f = t.filter.take().unwrap();
    let off = Match {
        position: truth + Vec2::new(2.5, -1.5),
        rho: 0.9,
    };
    f.reset(off.position, 1.0);
    let before = mean_position(f.particles());
    let refined = t.refine(&frame(&px), Some(&mut f), off);
    assert!(
        (refined.position - truth).length() < 0.05,
        "{}",
        refined.position
    );
    assert!(
        refined.rho > off.rho,
        "ρ at the refined estimate: {}",
        refined.rho
    );
    // The particles moved by the same shift.
    let shift = refined.position - off.position;
    assert!((mean_position(f.particles()) - (before + shift)).length() < 1e-3);
}

#[test]
fn refine_off_or_nothing_of_the_marker_keeps_the_estimate() {
    let px = desk(SIZE, (30, 20), 12, true);
    let at = Match {
        position: Vec2::new(37.0, 24.0),
        rho: 0.9,
    };
    let mut off = tracker(TrackerConfig {
        refine: 0,
        ..TrackerConfig::default()
    });
    assert_eq!(off.refine(&frame(&px), None, at), at);
    // Far from the marker, the window holds none of its colour.
    let mut t = tracker(TrackerConfig::default());
    let far = Match {
        position: Vec2::new(80.0, 60.0),
        rho: 0.9,
    };
    t.trajectory = Trajectory::starting_at(far.position);
    assert_eq!(t.refine(&frame(&px), None, far), far);
}

#[test]
fn track_refines_with_the_defaults_and_not_as_published() {
    // The thesis's filter as published does not refine; the default does,
    // and lands within a few hundredths of a pixel of the square's centre.
    let px = desk(SIZE, (11, 10), 12, true);
    let truth = Vec2::new(16.5, 15.5);
    let mut published = tracker(TrackerConfig::published(Method::Adaptive, 50));
    let mut refined = tracker(TrackerConfig::default());
    let p = published.track(&frame(&px)).unwrap();
    let r = refined.track(&frame(&px)).unwrap();
    assert!(!r.lost && (r.position() - truth).length() < 0.05, "{r:?}");
    assert!((p.position() - truth).length() > (r.position() - truth).length());
}

/// The desk with the marker's look-alike at (70, 50), skin around it, its
/// right `pale` columns a paler red, and the marker itself, with skin, at
/// `marker` if any.
fn look_alike_and(pale: u32, marker: Option<(u32, u32)>) -> Vec<u8> {
    let mut px = desk(SIZE, (70, 50), 12, true);
    pale_right(&mut px, (70, 50), pale);
    if let Some((x0, y0)) = marker {
        let m = desk(SIZE, (x0, y0), 12, true);
        for y in y0 - 6..y0 + 18 {
            for x in x0 - 6..x0 + 18 {
                let i = ((y * SIZE.0 + x) * 4) as usize;
                px[i..i + 3].copy_from_slice(&m[i..i + 3]);
            }
        }
    }
    px
}

#[test]
fn a_look_alike_taken_while_the_tip_was_away_gives_way_to_the_tip() {
    let mut t = tracker(TrackerConfig::default());
    // The tip leaves; its look-alike, matching between `accept_above` and
    // the confirmed level, is taken.
    let alone = look_alike_and(5, None);
    let rho = t.rho_at(&frame(&alone), 76.0, 56.0);
    assert!(
        (TrackerConfig::default().accept_above..crate::tracking::constants::CONFIRMED_ABOVE)
            .contains(&rho),
        "{rho}"
    );
    let e = t.track(&frame(&alone)).unwrap();
    assert!(
        (e.position() - Vec2::new(76.0, 56.0)).length() < 2.0,
        "{e:?}"
    );
    assert!(t.on_trial, "{e:?} {rho}");
    // Held on trial while only the look-alike is in view.
    for _ in 0..3 {
        t.track(&frame(&alone)).unwrap();
        assert!(t.on_trial && t.search_needed);
    }
    // The tip comes back elsewhere: the track goes to it, and is confirmed.
    let both = look_alike_and(5, Some((20, 40)));
    let e = t.track(&frame(&both)).unwrap();
    assert!(
        (e.position() - Vec2::new(26.0, 46.0)).length() < 1.0,
        "{e:?}"
    );
    assert!(e.reacquired);
    t.track(&frame(&both)).unwrap();
    assert!(!t.on_trial);
    // A confirmed track stays on the tip, and searches no more.
    let e = t.track(&frame(&both)).unwrap();
    assert!(
        (e.position() - Vec2::new(26.0, 46.0)).length() < 1.0,
        "{e:?}"
    );
    assert!(!t.search_needed && !e.reacquired);
}

#[test]
fn a_track_found_again_after_a_loss_is_on_trial_until_it_matches_as_at_rest() {
    let mut t = tracker(TrackerConfig::default());
    // The tip leaves, and nothing like it is in view: lost, and on trial.
    let empty = desk(SIZE, (0, 0), 0, false);
    for _ in 0..5 {
        t.track(&frame(&empty)).unwrap();
    }
    assert!(t.last().lost && t.on_trial);
    // Back where it was: found, matched as at rest, and no longer on trial.
    let px = desk(SIZE, (10, 10), 12, true);
    for _ in 0..2 {
        t.track(&frame(&px)).unwrap();
    }
    assert!(!t.last().lost && !t.on_trial, "{:?}", t.last());
}

#[test]
fn a_confirmed_track_is_not_taken_from_the_tip() {
    // A look-alike far away matches less than the tip: the track, started on
    // the tip, stays, and the frame is not searched.
    let mut t = tracker(TrackerConfig::default());
    let mut px = look_alike_and(5, None);
    let tip = desk(SIZE, (10, 10), 12, true);
    px[..(40 * SIZE.0 * 4) as usize].copy_from_slice(&tip[..(40 * SIZE.0 * 4) as usize]);
    for _ in 0..5 {
        let e = t.track(&frame(&px)).unwrap();
        assert!((e.position() - centre(WINDOW)).length() < 1.0, "{e:?}");
        assert!(!t.on_trial && !t.search_needed);
    }
}
