//! The held-out evaluation: which scenes a tracker may be tuned on, and
//! which its reported numbers come from ([`Split`]).

use super::{HandScene, Scene};
use finger_mouse::Error;
use std::ops::RangeInclusive;

/// The frame sizes of the held-out evaluation (the tape 16, 32 and 48 px
/// wide).
pub const SPLIT_SIZES: &[(u32, u32)] = &[(352, 240), (640, 480), (1280, 720)];

/// The names of the sides, as [`Split::from_name`] takes them.
pub const SPLIT_NAMES: &[&str] = &["tune", "report", "seen"];

/// The tune side's scenes.
const TUNE_SCENES: &[&str] = &[
    "scribble/clean",
    "scribble/jpeg",
    "scribble/drift",
    "margins/clean",
    "margins/jpeg",
    "margins/distractor",
];

/// The report side's scenes.
const REPORT_SCENES: &[&str] = &[
    "targets/clean",
    "targets/jpeg",
    "targets/distractor",
    "orbits/clean",
    "orbits/jpeg",
    "orbits/distractor",
    "edge/clean",
    "edge/jpeg",
    "edge/distractor",
];

/// The tune side's two-marker scenes ([`HandScene`]): `pointing` is its
/// own family.
const TUNE_HAND_SCENES: &[&str] = &[
    "click/clean",
    "click/jpeg",
    "drag/clean",
    "drag/blur",
    "scroll/clean",
    "scroll/jpeg",
    "near/clean",
    "near/blur",
    "occlusion/clean",
    "occlusion/jpeg",
    "pointing/clean",
    "pointing/drift",
];

/// The report side's two-marker scenes: `lookalike` (an object of the
/// thumb's colour on the desk) is its own family.
const REPORT_HAND_SCENES: &[&str] = &[
    "click/clean",
    "click/jpeg",
    "drag/clean",
    "drag/jpeg",
    "scroll/clean",
    "scroll/blur",
    "near/clean",
    "near/jpeg",
    "occlusion/clean",
    "occlusion/blur",
    "lookalike/clean",
    "lookalike/jpeg",
];

/// The tune side's facing scenes: the families `reach` and `trace`, the
/// looks, the six skin tones on `trace`; each at 640×480 but `mjpeg` at
/// 1280×720, the size it is meant for ([`facing_size`]).
const TUNE_FACING: &str = "reach/light reach/dark reach/red reach/backlit reach/cool reach/awb \
    reach/mjpeg reach/dim-h264 trace/light trace/dark trace/red trace/backlit trace/cool \
    trace/awb trace/mjpeg trace/dim-h264 trace/tone1 trace/tone2 trace/tone3 trace/tone4 \
    trace/tone5 trace/tone6";

/// The report side's facing scenes: the families `point` and `wave`, the
/// same looks and sizes, the six skin tones on `point`.
const REPORT_FACING: &str = "point/light point/dark point/red point/backlit point/cool point/awb \
    point/mjpeg point/dim-h264 wave/light wave/dark wave/red wave/backlit wave/cool wave/awb \
    wave/mjpeg wave/dim-h264 point/tone1 point/tone2 point/tone3 point/tone4 point/tone5 \
    point/tone6";

/// The tune side's two-marker facing scenes, 640×480: the gesture
/// families with facing looks, `pointing` its own.
const TUNE_FACING_HAND: &str = "click/light click/red drag/dark scroll/backlit near/red \
    occlusion/light pointing/awb pointing/dim-h264";

/// The report side's two-marker facing scenes, 640×480: `lookalike` (a
/// blue mug on a shelf) its own.
const REPORT_FACING_HAND: &str = "click/light click/red drag/red scroll/dark near/light \
    occlusion/red click/dim-h264 lookalike/cool";

/// The frame size of a facing case: 1280×720 for `mjpeg`, else 640×480.
fn facing_size(scene: &str) -> (u32, u32) {
    if scene.ends_with("/mjpeg") {
        (1280, 720)
    } else {
        (640, 480)
    }
}

/// A side of the held-out evaluation: which scenes a tracker may be tuned
/// on, and which its reported numbers come from.
///
/// | side | stage | families | looks | seeds | sizes |
/// |---|---|---|---|---|---|
/// | [`Split::Tune`] | desk | `scribble`; `margins` | `clean`, `jpeg`, `drift`; `clean`, `jpeg`, `distractor` | 1–5 | 352×240, 640×480, 1280×720 |
/// | | facing | `reach`, `trace` | `light`, `dark`, `red`, `backlit`, `cool`, `awb`, `mjpeg`, `dim-h264`; `tone1`–`tone6` on `trace` | 1–5 | 640×480 (`mjpeg` 1280×720) |
/// | [`Split::Report`] | desk | `targets`, `orbits`, `edge` | `clean`, `jpeg`, `distractor` | 201–210 | 352×240, 640×480, 1280×720 |
/// | | facing | `point`, `wave` | the same; `tone1`–`tone6` on `point` | 201–210 | 640×480 (`mjpeg` 1280×720) |
/// | [`Split::Seen`] | desk | the report side's | the report side's | 101–110 | 352×240, 640×480, 1280×720 |
///
/// **The report side's seeds are fresh** (201–210, for the desk and the
/// facing scenes alike): its first seeds, 101–110, were looked at while
/// the tracker was tuned (several of its rules were diagnosed on them), so
/// they are no longer held out. They stay reachable as [`Split::Seen`], so
/// that numbers measured on them before can be compared with the same
/// scenes after a change; nothing should be chosen on them, and no table
/// should call them held out.
///
/// Whatever is fitted or tuned (the motion model's coefficient sets, the
/// noise σ per method, the thresholds, a refinement's window and
/// iterations) is chosen on the tune side only; every held-out accuracy
/// table in the docs is of the report side (or says it is the seen side's). The two sides share no scene: the
/// report's path shapes (point-to-point moves, orbits with reversals, the
/// `edge` family's slides along a border and sweeps from a side to the
/// opposite one) are never seen while tuning, nor its seeds. The tune side
/// meets the frame's borders in the `margins` family instead (loops
/// bulging past a border, diagonal sweeps past a corner): the same
/// situations, other shapes. Its `margins/distractor` puts the red object
/// near a border (the search at the border was worked on: a rule that took
/// the tip at the border without skin around it also took a red object
/// lying there); the report side's distractor rows keep their own paths
/// and seeds. The lighting drift of the tune side's `drift` comes back on
/// the report side only together with the distractor. `clean` and `jpeg` are
/// on both sides because the goals are stated for them (clean footage, and
/// blur + noise + real JPEG); their desks, noise and paths come from
/// different seeds. The named scenes ([`SCENE_NAMES`](super::SCENE_NAMES))
/// are neither: they are the regression cases, and the tests guard them.
///
/// The two-marker scenes ([`HandScene`], [`Split::hand_cases`]) split the
/// same way: their scripts are drawn from the side's seeds, so the two
/// sides share no script, and each side has a family the other never sees
/// (`pointing`, plain pointing with the thumb wandering open, to tune
/// against false presses; `lookalike`, an object of the thumb's colour on
/// the desk, reported only). The gesture families (`click`, `drag`,
/// `scroll`, `near`, `occlusion`) are on both sides, with their looks
/// (`clean`, `blur`, `jpeg`, `drift`) mixed differently.
///
/// The facing scenes ([`Split::facing_cases`], [`Split::facing_hand_cases`])
/// split by family as the desk's do: the tune side's paths (`reach`,
/// `trace`) are not the report side's (`point`, `wave`), and where a look
/// chooses colours (the clothes, the lipstick, the mug) the tune side's
/// seeds choose from other colours than the report side's
/// ([`Palette::of_seed`](super::Palette::of_seed)), so that tuning on one
/// side's reds cannot learn the other's. The looks are on both sides
/// (the goals are stated for them). The two-marker facing scenes hold out
/// a family each, as the desk's: `pointing` (tune), `lookalike` (report).
///
/// ```
/// use finger_mouse_scenes::Split;
/// let tune = Split::Tune.cases();
/// let report = Split::Report.cases();
/// assert_eq!((tune.len(), report.len()), (18, 27));
/// assert!(tune.iter().all(|c| !report.contains(c)));
/// assert_eq!(Split::Report.seeds(), 201..=210);
/// assert_eq!(Split::Seen.seeds(), 101..=110);
/// let scene = report[0].scene(201).unwrap();
/// assert_eq!(scene.name(), "targets/clean");
/// let facing = Split::Report.facing_cases();
/// assert_eq!((facing[2].scene, facing[2].width), ("point/red", 640));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Split {
    /// What may be fitted and tuned on.
    Tune,
    /// What the docs' tables report, never tuned on: fresh seeds.
    Report,
    /// The report side's first seeds, looked at while tuning: for
    /// comparisons with numbers measured on them before, not held out.
    Seen,
}

/// One scene of a side at one frame size.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct SplitCase {
    /// The held-out scene's name, `family/degradation`.
    pub scene: &'static str,
    /// Frame width, px.
    pub width: u32,
    /// Frame height, px.
    pub height: u32,
}

impl SplitCase {
    /// The case's scene with `seed`.
    ///
    /// # Errors
    ///
    /// As [`Scene::named_with_size`] (a `…/jpeg` scene needs the
    /// `real-jpeg` feature).
    pub fn scene(&self, seed: u64) -> Result<Scene, Error> {
        Scene::named_with_size(self.scene, seed, self.width, self.height)
    }

    /// The case's two-marker scene with `seed` (for a case of
    /// [`Split::hand_cases`]).
    ///
    /// # Errors
    ///
    /// As [`HandScene::named_with_size`].
    pub fn hand_scene(&self, seed: u64) -> Result<HandScene, Error> {
        HandScene::named_with_size(self.scene, seed, self.width, self.height)
    }

    /// `"name width×height"`, e.g. `"edge/jpeg 640×480"`.
    pub fn label(&self) -> String {
        format!("{} {}×{}", self.scene, self.width, self.height)
    }
}

impl Split {
    /// The side called `name`, `"tune"`, `"report"` or `"seen"`.
    ///
    /// # Errors
    ///
    /// [`Error::UnknownName`] for any other name.
    pub fn from_name(name: &str) -> Result<Split, Error> {
        match name {
            "tune" => Ok(Split::Tune),
            "report" => Ok(Split::Report),
            "seen" => Ok(Split::Seen),
            _ => Err(Error::UnknownName {
                kind: "split",
                name: name.to_string(),
                known: SPLIT_NAMES,
            }),
        }
    }

    /// Its name.
    pub fn name(self) -> &'static str {
        match self {
            Split::Tune => "tune",
            Split::Report => "report",
            Split::Seen => "seen",
        }
    }

    /// Its desk scenes' names.
    pub fn scene_names(self) -> &'static [&'static str] {
        match self {
            Split::Tune => TUNE_SCENES,
            Split::Report | Split::Seen => REPORT_SCENES,
        }
    }

    /// Its seeds: 1–5 to tune on, 201–210 to report, 101–110 seen.
    pub fn seeds(self) -> RangeInclusive<u64> {
        match self {
            Split::Tune => 1..=5,
            Split::Report => 201..=210,
            Split::Seen => 101..=110,
        }
    }

    /// Its two-marker desk scenes' names ([`HandScene`]).
    pub fn hand_scene_names(self) -> &'static [&'static str] {
        match self {
            Split::Tune => TUNE_HAND_SCENES,
            Split::Report | Split::Seen => REPORT_HAND_SCENES,
        }
    }

    /// Its facing scenes, each at its size (none on the seen side).
    pub fn facing_cases(self) -> Vec<SplitCase> {
        listed_cases(match self {
            Split::Tune => TUNE_FACING,
            Split::Report => REPORT_FACING,
            Split::Seen => "",
        })
    }

    /// Its two-marker facing scenes at 640×480 (none on the seen side).
    pub fn facing_hand_cases(self) -> Vec<SplitCase> {
        listed_cases(match self {
            Split::Tune => TUNE_FACING_HAND,
            Split::Report => REPORT_FACING_HAND,
            Split::Seen => "",
        })
    }

    /// Every two-marker scene at every size of [`SPLIT_SIZES`], scene by
    /// scene ([`SplitCase::hand_scene`] makes them).
    ///
    /// ```
    /// use finger_mouse_scenes::Split;
    /// let cases = Split::Tune.hand_cases();
    /// assert_eq!(cases.len(), 36);
    /// let scene = cases[3].hand_scene(1).unwrap();
    /// assert_eq!((scene.name(), scene.width()), ("click/jpeg", 352));
    /// ```
    pub fn hand_cases(self) -> Vec<SplitCase> {
        cases_of(self.hand_scene_names())
    }

    /// Every scene at every size of [`SPLIT_SIZES`], scene by scene.
    pub fn cases(self) -> Vec<SplitCase> {
        cases_of(self.scene_names())
    }
}

/// The cases of a list of scenes, each at its [`facing_size`].
fn listed_cases(list: &'static str) -> Vec<SplitCase> {
    list.split_whitespace()
        .map(|scene| {
            let (width, height) = facing_size(scene);
            SplitCase {
                scene,
                width,
                height,
            }
        })
        .collect()
}

/// Each of `names` at each size of [`SPLIT_SIZES`].
fn cases_of(names: &'static [&'static str]) -> Vec<SplitCase> {
    names
        .iter()
        .flat_map(|&scene| {
            SPLIT_SIZES.iter().map(move |&(width, height)| SplitCase {
                scene,
                width,
                height,
            })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::super::FAMILY_SCENE_NAMES;
    use super::*;

    fn family(name: &str) -> &str {
        name.split_once('/').unwrap().0
    }

    #[test]
    fn sides_are_disjoint_in_scenes_families_and_seeds() {
        let (tune, report) = (Split::Tune, Split::Report);
        for t in tune.scene_names() {
            assert!(FAMILY_SCENE_NAMES.contains(t), "{t}");
            for r in report.scene_names() {
                assert!(FAMILY_SCENE_NAMES.contains(r), "{r}");
                assert_ne!(family(t), family(r), "{t} / {r}");
            }
        }
        let (a, b) = (tune.seeds(), report.seeds());
        assert!(a.end() < b.start());
        let seen = Split::Seen.seeds();
        assert!(a.end() < seen.start() && seen.end() < b.start());
        assert_eq!(Split::Seen.cases(), report.cases());
        let cases = report.cases();
        assert_eq!(cases.len(), report.scene_names().len() * SPLIT_SIZES.len());
        assert!(tune.cases().iter().all(|c| !cases.contains(c)));
        for name in SPLIT_NAMES {
            assert_eq!(Split::from_name(name).unwrap().name(), *name);
        }
        assert!(matches!(
            Split::from_name("test"),
            Err(Error::UnknownName { kind: "split", .. })
        ));
    }

    #[test]
    fn hand_sides_hold_out_a_family_each_and_every_case_builds() {
        let families =
            |s: Split| -> Vec<&str> { s.hand_scene_names().iter().map(|n| family(n)).collect() };
        let (tune, report) = (families(Split::Tune), families(Split::Report));
        assert!(tune.iter().any(|f| !report.contains(f)));
        assert!(report.iter().any(|f| !tune.contains(f)));
        for split in [Split::Tune, Split::Report, Split::Seen] {
            for name in split.hand_scene_names() {
                assert!(super::super::HAND_SCENE_NAMES.contains(name), "{name}");
            }
            for case in split.hand_cases() {
                let seed = *split.seeds().start();
                let s = case.hand_scene(seed);
                let s = s.unwrap_or_else(|e| panic!("{}: {e}", case.label()));
                assert!(s.index_truth(0).is_some() && s.thumb_truth(0).is_some());
            }
        }
    }

    #[test]
    fn facing_sides_split_by_family_and_every_case_builds() {
        let families = |cases: Vec<SplitCase>| -> Vec<String> {
            cases.iter().map(|c| family(c.scene).to_string()).collect()
        };
        let (tune, report) = (Split::Tune.facing_cases(), Split::Report.facing_cases());
        for f in families(tune.clone()) {
            assert!(!families(report.clone()).contains(&f), "{f}");
        }
        assert!(
            Split::Seen.facing_cases().is_empty() && Split::Seen.facing_hand_cases().is_empty()
        );
        for (split, cases) in [(Split::Tune, tune), (Split::Report, report)] {
            let looks: Vec<&str> = cases
                .iter()
                .map(|c| c.scene.split_once('/').unwrap().1)
                .collect();
            for look in [
                "light", "dark", "red", "backlit", "cool", "awb", "mjpeg", "dim-h264",
            ] {
                assert!(looks.contains(&look), "{look}");
            }
            for t in 1..=6 {
                assert!(looks.contains(&format!("tone{t}").as_str()));
            }
            for case in &cases {
                assert!(
                    super::super::FACING_SCENE_NAMES.contains(&case.scene),
                    "{}",
                    case.scene
                );
                let seed = *split.seeds().start();
                let s = case
                    .scene(seed)
                    .unwrap_or_else(|e| panic!("{}: {e}", case.label()));
                assert!(s.truth(0).is_some(), "{}", case.label());
            }
            for case in split.facing_hand_cases() {
                let seed = *split.seeds().start();
                let s = case
                    .hand_scene(seed)
                    .unwrap_or_else(|e| panic!("{}: {e}", case.label()));
                assert!(
                    s.index_truth(0).is_some() && s.thumb_truth(0).is_some(),
                    "{}",
                    case.label()
                );
            }
        }
        let hand = |s: Split| -> Vec<String> {
            s.facing_hand_cases()
                .iter()
                .map(|c| family(c.scene).to_string())
                .collect()
        };
        assert!(
            hand(Split::Tune)
                .iter()
                .any(|f| !hand(Split::Report).contains(f))
        );
        assert!(
            hand(Split::Report)
                .iter()
                .any(|f| !hand(Split::Tune).contains(f))
        );
    }

    #[test]
    fn every_case_builds_for_every_seed_with_its_tape_size() {
        for split in [Split::Tune, Split::Report] {
            for case in split.cases() {
                for seed in split.seeds() {
                    let s = case
                        .scene(seed)
                        .unwrap_or_else(|e| panic!("{}: {e}", case.label()));
                    assert_eq!((s.width(), s.height()), (case.width, case.height));
                    assert_eq!(s.tape_size(), 16.0 * case.height as f32 / 240.0);
                    assert!(s.truth(0).is_some(), "{}/{seed}", case.label());
                    assert_eq!(
                        s.distractor_box().is_some(),
                        case.scene.ends_with("distractor")
                    );
                }
            }
        }
    }
}
