//! The keystroke model: how many key presses an optimal user makes to
//! type a phrase on the keyboard, with or without word prediction, and the
//! keystrokes per character (KSPC) of a phrase set.

use super::{Layer, Layout, Prediction, WordList};

/// Keystrokes and characters of a phrase set; [`Kspc::per_character`] is
/// their ratio.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Kspc {
    /// The key presses (a suggestion chosen counts as one).
    pub keystrokes: usize,
    /// The characters of the phrases.
    pub characters: usize,
    /// The phrases with a character no key types (counted in neither).
    pub skipped: usize,
}

impl Kspc {
    /// Keystrokes per character (0 for no characters).
    pub fn per_character(&self) -> f64 {
        if self.characters == 0 {
            0.0
        } else {
            self.keystrokes as f64 / self.characters as f64
        }
    }
}

/// The key presses of typing `c` on `layer` (then on the returned layer):
/// one, a shift before an upper-case letter, a layer switch before a
/// character of the other layer; None when no key types it.
fn char_keystrokes(layout: &Layout, layer: Layer, c: char) -> Option<(usize, Layer)> {
    if c == ' ' {
        return Some((1, layer));
    }
    let on = layout.layer_of(c)?;
    let switch = usize::from(on != layer);
    let shift = usize::from(c.is_uppercase());
    Some((switch + shift + 1, on))
}

/// The key presses an optimal user makes to type `phrase` (words apart by
/// single spaces): each word letter by letter, except that as soon as one
/// of the `suggestions` words offered completes the intended word it is
/// chosen (one press: the rest of the word and the space after it). With
/// `list` None, or `suggestions` 0, there is no prediction. None when a
/// character of the phrase has no key.
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::{Layout, WordList, phrase_keystrokes};
/// let list = WordList::parse("the 9\nto 8\nwater 3\nwatch 2\n").unwrap();
/// let l = Layout::qwerty();
/// assert_eq!(phrase_keystrokes(&l, None, 0, "the watch"), Some(9));
/// // "the" offered at once; "watch" after "watc" with one suggestion
/// // (water is offered before it), after "w" with two.
/// assert_eq!(phrase_keystrokes(&l, Some(&list), 1, "the watch"), Some(1 + 5));
/// assert_eq!(phrase_keystrokes(&l, Some(&list), 2, "the watch"), Some(1 + 2));
/// ```
pub fn phrase_keystrokes(
    layout: &Layout,
    list: Option<&WordList>,
    suggestions: usize,
    phrase: &str,
) -> Option<usize> {
    let mut typed = String::with_capacity(phrase.len() + 8);
    let mut layer = Layer::Letters;
    let mut presses = 0;
    let words: Vec<&str> = phrase.split(' ').collect();
    for (i, word) in words.iter().enumerate() {
        let last = i + 1 == words.len();
        let start = typed.len();
        let mut chars = word.chars();
        loop {
            let done = &typed[start..];
            if let Some(list) = list.filter(|_| suggestions > 0 && !word.is_empty()) {
                let p = Prediction::new(list, &typed, suggestions);
                let offered = p.words().iter().position(|w| {
                    *w == word.to_lowercase() && word.starts_with(done) && w.len() == word.len()
                });
                if let Some(k) = offered {
                    // The completion keeps the letters typed: the word's case
                    // is right when they were its only capitals.
                    let insert = p.insert(k).unwrap_or_default();
                    if format!("{done}{}", insert.trim_end()) == *word {
                        presses += 1;
                        typed.push_str(&insert);
                        break;
                    }
                }
            }
            match chars.next() {
                Some(c) => {
                    let (n, on) = char_keystrokes(layout, layer, c)?;
                    presses += n;
                    layer = on;
                    typed.push(c);
                }
                None => {
                    if !last {
                        presses += 1;
                        typed.push(' ');
                    }
                    break;
                }
            }
        }
    }
    Some(presses)
}

/// The keystrokes per character of typing every phrase of `phrases` (see
/// [`phrase_keystrokes`]); the characters are the phrases' own, spaces
/// between words included. A phrase with a character no key types is
/// skipped (and counted in [`Kspc::skipped`]).
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::{Layout, WordList, kspc};
/// let list = WordList::parse("the 9\nwater 3\n").unwrap();
/// let none = kspc(&Layout::qwerty(), None, 0, ["the water"]);
/// assert_eq!(none.per_character(), 1.0);
/// let with = kspc(&Layout::qwerty(), Some(&list), 3, ["the water"]);
/// assert_eq!((with.keystrokes, with.characters), (2, 9));
/// ```
pub fn kspc<'p>(
    layout: &Layout,
    list: Option<&WordList>,
    suggestions: usize,
    phrases: impl IntoIterator<Item = &'p str>,
) -> Kspc {
    let mut k = Kspc::default();
    for phrase in phrases {
        match phrase_keystrokes(layout, list, suggestions, phrase) {
            Some(n) => {
                k.keystrokes += n;
                k.characters += phrase.chars().count();
            }
            None => k.skipped += 1,
        }
    }
    k
}

#[cfg(test)]
mod tests {
    use super::*;

    fn list() -> WordList {
        WordList::parse("the 90\nto 80\nthey 10\nwatch 5\nwater 6\nwe 7\n").unwrap()
    }

    #[test]
    fn without_prediction_every_character_is_a_press_but_shift_and_layers() {
        let l = Layout::qwerty();
        assert_eq!(phrase_keystrokes(&l, None, 3, "we watch"), Some(8));
        // Shift before a capital; a layer switch to the digits and back.
        assert_eq!(phrase_keystrokes(&l, None, 0, "I am"), Some(5));
        assert_eq!(
            phrase_keystrokes(&l, None, 0, "at 10 am"),
            Some(2 + 1 + 3 + 1 + 3)
        );
        assert_eq!(phrase_keystrokes(&l, None, 0, "é"), None);
    }

    #[test]
    fn a_word_is_taken_as_soon_as_it_is_offered() {
        let l = Layout::qwerty();
        let list = list();
        // "the" is offered before a letter; "they" too with 3 suggestions
        // (the, to, they), after "th" with 2, after "the" with 1.
        assert_eq!(
            phrase_keystrokes(&l, Some(&list), 3, "the they"),
            Some(1 + 1)
        );
        assert_eq!(
            phrase_keystrokes(&l, Some(&list), 2, "the they"),
            Some(1 + 3)
        );
        assert_eq!(
            phrase_keystrokes(&l, Some(&list), 1, "the they"),
            Some(1 + 4)
        );
        // A word not in the list is typed whole, with its space.
        assert_eq!(
            phrase_keystrokes(&l, Some(&list), 3, "zzz the"),
            Some(4 + 1)
        );
        // A capital: the completion keeps the "T" typed.
        assert_eq!(phrase_keystrokes(&l, Some(&list), 3, "They"), Some(2 + 1));
    }

    #[test]
    fn kspc_counts_the_phrases_characters() {
        let l = Layout::qwerty();
        let list = list();
        let k = kspc(&l, Some(&list), 3, ["the they", "é"]);
        assert_eq!((k.keystrokes, k.characters, k.skipped), (2, 8, 1));
        assert!((k.per_character() - 2.0 / 8.0).abs() < 1e-12);
        assert_eq!(Kspc::default().per_character(), 0.0);
    }
}
