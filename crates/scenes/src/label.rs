//! [`Label`]: what a pixel of a scene shows, from the scene's geometry
//! ([`Scene::label_at`](super::Scene::label_at)).

use std::fmt;

/// What a pixel of a scene shows: the part of the scene whose shape holds
/// the pixel's centre, the front-most where several overlap. It comes from
/// the geometry, not from the colours, so that a test or an evaluation can
/// say what a tracker latched onto ("on the clothes, 108 px away").
///
/// ```
/// use finger_mouse_scenes::{Label, Scene};
/// let s = Scene::named("518", 1).unwrap();
/// let (x, y) = s.truth(0).unwrap();
/// assert_eq!(s.label_at(0, x, y), Label::Tape);
/// assert_eq!(s.label_at(0, 2.0, 2.0), Label::Desk);
/// assert_eq!(Label::Lips.name(), "lips");
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, PartialOrd, Ord)]
pub enum Label {
    /// The index fingertip's tape (red).
    Tape,
    /// The thumb's tape (blue or green) of a two-marker scene.
    ThumbTape,
    /// The finger, thumb, hand or bare forearm.
    Hand,
    /// The skin of the face, the ears, the neck and the chest.
    Face,
    /// The lips, and the mouth between them.
    Lips,
    /// The eyes (white, iris, pupil, lids).
    Eyes,
    /// Hair: the head's and the eyebrows.
    Hair,
    /// Clothes, the sleeve over a forearm included.
    Clothes,
    /// The room: walls, door, shelf, books, picture.
    Room,
    /// The window.
    Window,
    /// A look-alike object of a tape's colour (a red mug, a blue lid; on
    /// the desk, the distractor).
    Lookalike,
    /// The desk, seen from above.
    Desk,
}

impl Label {
    /// Every label, in order.
    pub const ALL: [Label; 12] = [
        Label::Tape,
        Label::ThumbTape,
        Label::Hand,
        Label::Face,
        Label::Lips,
        Label::Eyes,
        Label::Hair,
        Label::Clothes,
        Label::Room,
        Label::Window,
        Label::Lookalike,
        Label::Desk,
    ];

    /// Its name: `"tape"`, `"thumb tape"`, `"hand"`, `"face"`, `"lips"`,
    /// `"eyes"`, `"hair"`, `"clothes"`, `"room"`, `"window"`,
    /// `"look-alike"`, `"desk"`.
    pub fn name(self) -> &'static str {
        match self {
            Label::Tape => "tape",
            Label::ThumbTape => "thumb tape",
            Label::Hand => "hand",
            Label::Face => "face",
            Label::Lips => "lips",
            Label::Eyes => "eyes",
            Label::Hair => "hair",
            Label::Clothes => "clothes",
            Label::Room => "room",
            Label::Window => "window",
            Label::Lookalike => "look-alike",
            Label::Desk => "desk",
        }
    }

    /// Its place in [`Label::ALL`].
    pub fn index(self) -> usize {
        self as usize
    }
}

impl fmt::Display for Label {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str(self.name())
    }
}
