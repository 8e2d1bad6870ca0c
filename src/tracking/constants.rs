//! The tracker's behaviour constants, in one table: every number beyond
//! the thesis and [`crate::TrackerConfig`]'s options that changes what the
//! tracker decides. `docs/method.md` shows the same table (a test checks
//! that the two agree). Each was chosen on the tune side of the split
//! (`finger_mouse_scenes::Split::Tune`) unless it says "a choice"; the
//! measurements are in the git history of this file and of the modules
//! that use them.
//!
//! Not here: the thesis's own constants (λ, [`super::DEFAULT_LAMBDA`]; the
//! prior's order and pre-learned coefficients in [`super::motion`]), the
//! marker finder's ([`super::MIN_MARKER_AREA`], [`super::MARGIN`]), the
//! sampling budgets ([`super::color::MAX_SAMPLES`],
//! [`super::color::PARTICLE_SAMPLES`]), the automatic start's (public in
//! [`super::calibration`]), and numerics that decide nothing (table sizes,
//! iteration limits, convergence tolerances), which stay with their code.

// Re-acquisition: what the search takes for the marker.

/// How many peaks of the back-projection are refined and scored.
pub(crate) const CANDIDATES: usize = 4;

/// The share of the first frame's marker mass in a window that makes a find
/// a motion-blurred marker (a streak) when it matches below `accept_above`:
/// the smeared tape's colours, mixed with the background's, stay marker
/// colours.
pub(crate) const STREAK_FILL: f32 = 0.45;

/// The least ρ a streak needs: a sweep at 165 px/frame matches 0.03–0.05.
pub(crate) const STREAK_RHO: f32 = 0.02;

/// ρ below which a find holding [`STREAK_FILL`] looks smeared and needs no
/// skin around it (the skin test fails on a fast sweep; a red object is
/// not smeared, and where it holds that much colour it matches well).
pub(crate) const SMEARED_BELOW: f32 = 0.5;

/// The side, in windows, of the square over which a streak's centre is
/// looked for: the marker plus its move, up to about four marker sizes.
pub(crate) const STREAK_REACH: f32 = 5.0;

/// The side, in windows, of the box about a find over which a streak longer
/// than its window sums the marker's own colours.
pub(crate) const LONG_STREAK_SPAN: f32 = 3.0;

/// A colour whose `h₀ / (h₀ + h_background)` is at least this is the
/// marker's own: a streak smeared over the background keeps such colours;
/// the finger's shaded skin, some of whose colours the tape's rim shows,
/// lies below.
pub(crate) const OWN_COLOUR: f32 = 0.85;

/// The least share of the first frame's own-colour mass that the box
/// about a find must hold to be a long streak.
pub(crate) const LONG_STREAK_MASS: f32 = 0.4;

/// The least fill of a long streak's own window.
pub(crate) const LONG_STREAK_FILL: f32 = 0.1;

/// A long streak matches below this: its colours are spread over two to
/// five windows of background. Above it, a half-hidden tape or the shaded
/// skin beside it, which a box's colour sum can mistake for a streak.
pub(crate) const LONG_STREAK_RHO: f32 = 0.15;

/// The largest share of skin in a streak's box: a sweep's box holds
/// 0.11–0.25 (the finger smeared with the tape), the finger's own body,
/// with the tape out of view, 0.42–0.93.
pub(crate) const STREAK_SKIN: f32 = 0.35;

// Re-acquisition: whether a find takes the particles over (`TakeOver`).

/// Windows from the particles' mean (or from the last estimate) within
/// which a find is where the track already is: beyond, the particles have
/// left the tip. The search also scores the window of most marker colour
/// within this reach of the last estimate (a tape half out of view at a
/// border, whose half a marker's colour the hand outweighs elsewhere).
pub(crate) const NEAR: f32 = 2.0;

/// How much better than the track a find near it must match to take over:
/// the particles only touch the tip.
pub(crate) const STREAK_BETTER: f32 = 1.3;

/// ρ from which a streak near the particles takes them over while the tip
/// is reported lost, when it merely matches better than their window: out
/// of view, the finger's rim holds a streak's worth of marker colour
/// matching 0.19–0.21.
pub(crate) const LOST_STREAK_RHO: f32 = 0.3;

/// ρ at which a re-acquired track is no longer on trial, and at which a
/// find takes the particles over from a track on trial: between what a red
/// object near the tape's colour matches (0.82–0.92) and what the tip
/// matches at rest (0.935–0.996).
pub(crate) const CONFIRMED_ABOVE: f32 = 0.93;

// Refinement: the colour centroid about the estimate.

/// The least window side, px, at which a window's lines are long enough
/// to be read one by one: below it, the refinement does not reach along
/// the move (the wider window's rim of mixed colours costs more than the
/// smear gains), and the share of a marker in view at a border is that of
/// its mass, not of its fullest line's extent.
pub(crate) const SMALL_WINDOW: u32 = 24;

/// Along this frame's move, the centroid window reaches further by half
/// the move on each side, by at most this share of its half-size: on a
/// smear longer than the window every position along it is a centroid of
/// the window round it; reaching over the smear finds its middle.
pub(crate) const BLUR_REACH: f32 = 0.25;

/// A move longer than this many window sides is a sweep: the window then
/// reaches over the whole move.
pub(crate) const WHOLE_MOVE_FROM: f32 = 2.0;

/// A move longer than this many window sides is a jump (the tip found
/// elsewhere), not a sweep: the window reaches as for a short move. The
/// fastest sweeps move 3.3–3.6 window sides a frame.
pub(crate) const WHOLE_MOVE_TO: f32 = 5.0;

/// A move of at least this many window sides weighs the pixels as a smear
/// ([`MOVING_SHARE_SLACK`]), a shorter one as a tip at rest
/// ([`SHARE_SLACK`]).
pub(crate) const MOVING_FROM: f32 = 0.25;

/// A bin of a sweep's profile along the move belongs to the streak when it
/// weighs at least this share of the heaviest bin.
pub(crate) const EXTENT_LEVEL: f32 = 0.25;

/// A sweep's streak is placed by its extent only when it is at least this
/// many window sides long: a sharp tape moved far is no streak, and the
/// middle of its extent is not its centroid.
pub(crate) const STREAK_LONGER: f32 = 1.5;

/// How far the marker reaches along a line is read on a strip across it
/// this many window sides wide (three rays, averaged), so that a pixel of
/// noise or the tape's specular stripe does not end the marker. A choice.
pub(crate) const STRIP: f32 = 1.0 / 8.0;

/// The least share of the marker's extent taken to be in view at a
/// border: the truth is the centre of a marker at least half in view. A
/// choice (the convention of the ground truth).
pub(crate) const MIN_IN_VIEW: f32 = 0.5;

// Refinement: how much a pixel's colour belongs to the tape (`TapeShare`).

/// A colour further than this from both of the tape's mixture segments
/// (RGB units) is no mixture of the tape with its surroundings: it keeps
/// its bin's weight.
pub(crate) const OFF_SEGMENT: f32 = 15.0;

/// Shares below this weigh nothing, and the rest are stretched to 0–1: the
/// noise of the surroundings' own colours must not weigh.
pub(crate) const NOISE_SHARE: f32 = 0.3;

/// A colour of the marker in the first frame weighs at least this (0–255)
/// by its bin; the tape's mean colour is theirs.
pub(crate) const MARKER_WEIGHT: u8 = 200;

/// A colour is unmixed between tape, skin and background together when it
/// is their mixture at a brightness this close to the first frame's (the
/// three shares sum to 1 ± this): the smear behind a moving tip mixes all
/// three.
pub(crate) const BRIGHTNESS_RANGE: f32 = 0.3;

/// How far below 0 a share of the three may be and still count as their
/// mixture, as a share of the brightness (noise round the rims), for a tip
/// at rest.
pub(crate) const SHARE_SLACK: f32 = 0.05;

/// [`SHARE_SLACK`] for a moving tip: the smear of a fast move mixes the
/// tape with the finger's skin over its shading, not with the first
/// frame's mean skin, and lies a little outside the three's mixtures.
pub(crate) const MOVING_SHARE_SLACK: f32 = 0.2;

/// The fraction of the estimate's ρ that a point along a motion-blur smear
/// keeps while it still counts as on the smear.
pub(crate) const SMEAR_KEEP: f32 = 0.75;

// The scene's own look-alikes of the tape (`LookAlikes`).

/// The memory's running-mean rate per frame: a look-alike that stays in
/// place is half learnt in 7 frames, while the moving tape leaves a point
/// before it counts.
pub(crate) const LEARN_RATE: f32 = 0.1;

/// The share of the tape's colours in a window that, seen there before
/// while the tape was elsewhere, makes it a look-alike.
pub(crate) const LOOK_ALIKE: f32 = 0.5;

/// The weight from which a pixel shows one of the tape's main colours: the
/// run of them about the estimate is the tape's own, never learnt.
pub(crate) const MAIN_COLOUR: f32 = 0.5;

/// The least of the tape's colours, as a share of the tape's own, that a
/// window must show now for its look-alike share to mean anything.
pub(crate) const LOOK_ALIKE_FLOOR: f32 = 0.1;

// Two markers.

/// Share of a particle's window that may overlap the other marker's window
/// before the likelihood is penalised: two taped tips that touch overlap
/// their windows by up to about a fifth.
pub(crate) const FREE_OVERLAP: f32 = 0.35;

/// The markers' sizes along the line between them are taken only while
/// their tapes' edges are at least this many sizes apart: closer, one may
/// cover part of the other. A choice.
pub(crate) const MEASURE_APART: f32 = 0.25;

/// The markers' sizes are taken only while both tips move less than this
/// many sizes a frame: motion blur stretches a tape and thins its colour.
/// A choice.
pub(crate) const MEASURE_STILL: f32 = 0.1;
