//! [`Stage`]: what the camera looks at.

use super::facing_setup::FacingSetup;

/// What a scene's camera looks at.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub enum Stage {
    /// The thesis's lab: a light desk seen from above, the hand coming in
    /// from an edge (every scene before the facing stage, unchanged).
    #[default]
    Desk,
    /// A webcam facing a person: a room behind, head and shoulders, the
    /// taped finger raised in front of the body ([`FacingSetup`] says who
    /// and in what light).
    Facing(FacingSetup),
}

impl Stage {
    /// The facing stage's setup, if it is one.
    pub fn facing(&self) -> Option<&FacingSetup> {
        match self {
            Stage::Desk => None,
            Stage::Facing(s) => Some(s),
        }
    }
}
