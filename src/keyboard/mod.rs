//! The on-screen keyboard's decisions: its [`Layout`] of [`Key`]s, what a
//! key press types ([`Keyboard`], shift, caps and the symbols layer), word
//! prediction from a [`WordList`] ([`Prediction`]), where the keyboard goes
//! so that it never covers its field ([`Placement`]), and the keystroke
//! model that measures keystrokes per character ([`kspc`]). The page only
//! builds the buttons, places them and sends the events.

mod caret;
mod keyboard_state;
mod keystrokes;
mod layout;
mod placement;
mod prediction;
mod word_list;

pub use caret::caret_after;
pub use keyboard_state::{Keyboard, Typed};
pub use keystrokes::{Kspc, kspc, phrase_keystrokes};
pub use layout::{Key, Layer, Layout};
pub use placement::Placement;
pub use prediction::{Prediction, current_word};
pub use word_list::{MAX_WORD_CHARS, MAX_WORDS, WordList, WordListError};
