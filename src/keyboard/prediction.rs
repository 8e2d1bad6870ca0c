//! [`Prediction`]: the words that complete the word being typed.

use super::WordList;

/// The word being typed: the letters (and apostrophes) just before the
/// caret, given the text before it.
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::current_word;
/// assert_eq!(current_word("my wat"), "wat");
/// assert_eq!(current_word("my "), "");
/// assert_eq!(current_word("it's"), "it's");
/// ```
pub fn current_word(before: &str) -> &str {
    let start = before
        .char_indices()
        .rev()
        .take_while(|&(_, c)| c.is_alphanumeric() || c == '\'')
        .last()
        .map_or(before.len(), |(i, _)| i);
    &before[start..]
}

/// Up to `count` words that complete the word before the caret, the most
/// frequent first, each with the text a press of it inserts: the rest of
/// the word and a space (the letters typed stay as they are).
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::{Prediction, WordList};
/// let list = WordList::parse("the 100\nthey 30\nwater 9\nwatch 4\n").unwrap();
/// let p = Prediction::new(&list, "my Wa", 3);
/// assert_eq!(p.words(), ["water", "watch"]);
/// assert_eq!(p.insert(1), Some("tch ".to_string()));
/// // At the start of a word: the most frequent words.
/// assert_eq!(Prediction::new(&list, "", 1).words(), ["the"]);
/// ```
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Prediction<'a> {
    typed: usize,
    words: Vec<&'a str>,
}

impl<'a> Prediction<'a> {
    /// The words of `list` completing the word at the end of `before`.
    pub fn new(list: &'a WordList, before: &str, count: usize) -> Prediction<'a> {
        let word = current_word(before);
        Prediction {
            typed: word.chars().count(),
            words: list.starting_with(word, count, true),
        }
    }

    /// The words, the most frequent first.
    pub fn words(&self) -> &[&'a str] {
        &self.words
    }

    /// What choosing word `i` inserts at the caret: its letters after those
    /// typed, and a space; None when there is no word `i`.
    pub fn insert(&self, i: usize) -> Option<String> {
        let w = self.words.get(i)?;
        let mut s: String = w.chars().skip(self.typed).collect();
        s.push(' ');
        Some(s)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_current_word_ends_at_the_caret() {
        assert_eq!(current_word(""), "");
        assert_eq!(current_word("hello, wor"), "wor");
        assert_eq!(current_word("a\nb"), "b");
        assert_eq!(current_word("über"), "über");
        assert_eq!(current_word("end."), "");
    }

    #[test]
    fn a_completion_keeps_the_letters_typed() {
        let list = WordList::parse("über 5\nwatch 2\n").unwrap();
        let p = Prediction::new(&list, "Üb", 2);
        assert_eq!(p.words(), ["über"]);
        assert_eq!(p.insert(0).as_deref(), Some("er "));
        assert_eq!(p.insert(1), None);
        // The word typed whole is not offered again.
        assert!(Prediction::new(&list, "watch", 2).words().is_empty());
    }
}
