//! [`WordList`]: words and how often each is used, read from `word count`
//! lines, and the most frequent words that start with a prefix.

use std::cmp::Ordering;
use std::fmt;

/// The most words a list may hold.
pub const MAX_WORDS: usize = 1_000_000;
/// The longest word a list may hold, in characters.
pub const MAX_WORD_CHARS: usize = 64;

/// Why a word list's text was refused.
#[derive(Debug, Clone, PartialEq, Eq)]
pub enum WordListError {
    /// A line is not `word count` (a word, white space, a whole number).
    Line {
        /// The line's number, from 1.
        line: usize,
        /// What is wrong with it.
        reason: &'static str,
    },
    /// A word comes twice (in any case: the list is case-blind).
    Duplicate {
        /// The line's number, from 1.
        line: usize,
        /// The word.
        word: String,
    },
    /// The list holds no word, or more than [`MAX_WORDS`].
    Size {
        /// The number of words read.
        words: usize,
    },
}

impl fmt::Display for WordListError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            WordListError::Line { line, reason } => write!(
                f,
                "word list line {line} is not allowed: {reason} (each line is `word count`, e.g. `the 22761659`; lines starting with # are comments)"
            ),
            WordListError::Duplicate { line, word } => {
                write!(f, "word list line {line}: '{word}' is listed twice")
            }
            WordListError::Size { words } => write!(
                f,
                "a word list of {words} words is not allowed: it must hold from 1 to {MAX_WORDS}"
            ),
        }
    }
}

impl std::error::Error for WordListError {}

/// Words with their counts: the most frequent word is rank 0. Words are
/// kept in lower case; a prefix is looked up case-blind.
///
/// The text is one `word count` per line (the word without white space,
/// at most [`MAX_WORD_CHARS`] characters, then a whole number); empty lines
/// and lines starting with `#` are skipped. Counts need not be sorted.
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::WordList;
/// let list = WordList::parse("# a comment\nthe 100\nthere 20\nthey 30\nhello 5\n").unwrap();
/// assert_eq!(list.len(), 4);
/// assert_eq!(list.starting_with("the", 3, false), ["the", "they", "there"]);
/// assert_eq!(list.starting_with("The", 2, true), ["they", "there"]);
/// ```
///
/// # Errors
///
/// [`WordList::parse`] refuses a line that is not `word count`, a word
/// listed twice, and an empty or too large list ([`WordListError`]).
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct WordList {
    /// The words by rank (most frequent first).
    words: Vec<String>,
    /// The ranks in the words' alphabetical (byte) order.
    alphabetical: Vec<u32>,
}

impl WordList {
    /// Reads `word count` lines.
    ///
    /// # Errors
    ///
    /// See [`WordList`].
    pub fn parse(text: &str) -> Result<WordList, WordListError> {
        let mut entries: Vec<(String, u64, usize)> = Vec::new();
        for (i, raw) in text.lines().enumerate() {
            let line = i + 1;
            let l = raw.trim();
            if l.is_empty() || l.starts_with('#') {
                continue;
            }
            let mut parts = l.split_whitespace();
            let bad = |reason| WordListError::Line { line, reason };
            let (Some(word), Some(count)) = (parts.next(), parts.next()) else {
                return Err(bad("it has no count"));
            };
            if parts.next().is_some() {
                return Err(bad("it has more than a word and a count"));
            }
            if word.chars().count() > MAX_WORD_CHARS {
                return Err(bad("its word is longer than 64 characters"));
            }
            if !count.bytes().all(|b| b.is_ascii_digit()) {
                return Err(bad("its count is not a whole number"));
            }
            let count: u64 = count.parse().map_err(|_| bad("its count is too large"))?;
            if entries.len() == MAX_WORDS {
                return Err(WordListError::Size {
                    words: MAX_WORDS + 1,
                });
            }
            entries.push((word.to_lowercase(), count, line));
        }
        if entries.is_empty() {
            return Err(WordListError::Size { words: 0 });
        }
        // By count, most first; equal counts in the order listed. (Both
        // sorts share one comparator type: one sort in the wasm module.)
        let mut by_rank: Vec<u32> = (0..entries.len() as u32).collect();
        let by_count: &mut dyn FnMut(&u32, &u32) -> Ordering = &mut |&a, &b| {
            let (a, b) = (&entries[a as usize], &entries[b as usize]);
            b.1.cmp(&a.1).then(a.2.cmp(&b.2))
        };
        by_rank.sort_unstable_by(by_count);
        let mut words: Vec<String> = Vec::with_capacity(entries.len());
        let mut lines: Vec<usize> = Vec::with_capacity(entries.len());
        for &i in &by_rank {
            let (word, _, line) = &mut entries[i as usize];
            words.push(std::mem::take(word));
            lines.push(*line);
        }
        let mut alphabetical: Vec<u32> = (0..words.len() as u32).collect();
        let by_word: &mut dyn FnMut(&u32, &u32) -> Ordering =
            &mut |&a, &b| words[a as usize].cmp(&words[b as usize]);
        alphabetical.sort_unstable_by(by_word);
        if let Some(w) = alphabetical
            .windows(2)
            .find(|w| words[w[0] as usize] == words[w[1] as usize])
        {
            let (a, b) = (w[0] as usize, w[1] as usize);
            return Err(WordListError::Duplicate {
                line: lines[a].max(lines[b]),
                word: words[a].clone(),
            });
        }
        Ok(WordList {
            words,
            alphabetical,
        })
    }

    /// The number of words.
    pub fn len(&self) -> usize {
        self.words.len()
    }

    /// Whether the list is empty (never, once parsed).
    pub fn is_empty(&self) -> bool {
        self.words.is_empty()
    }

    /// The word of rank `rank` (0: the most frequent).
    pub fn word(&self, rank: usize) -> Option<&str> {
        self.words.get(rank).map(String::as_str)
    }

    /// Up to `n` words that start with `prefix` (case-blind), the most
    /// frequent first; `longer` leaves out the word equal to the prefix
    /// (the space bar already finishes it).
    pub fn starting_with(&self, prefix: &str, n: usize, longer: bool) -> Vec<&str> {
        let prefix = prefix.to_lowercase();
        let mut best: Vec<u32> = Vec::with_capacity(n + 1);
        if n == 0 {
            return Vec::new();
        }
        if prefix.is_empty() {
            return self.words.iter().take(n).map(String::as_str).collect();
        }
        let word = |r: u32| self.words[r as usize].as_str();
        let start = self
            .alphabetical
            .partition_point(|&r| word(r) < prefix.as_str());
        for &r in self.alphabetical[start..]
            .iter()
            .take_while(|&&r| word(r).starts_with(prefix.as_str()))
        {
            if longer && word(r) == prefix {
                continue;
            }
            let at = best.partition_point(|&b| b < r);
            if at < n {
                best.insert(at, r);
                best.truncate(n);
            }
        }
        best.into_iter().map(word).collect()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn words_come_by_count_and_ties_in_the_order_listed() {
        let list = WordList::parse("b 5\na 5\nc 9\r\n\n  # note\nab 1\n").unwrap();
        assert_eq!(list.word(0), Some("c"));
        assert_eq!(list.word(1), Some("b"));
        assert_eq!(list.word(2), Some("a"));
        assert_eq!(list.word(4), None);
        assert_eq!(list.starting_with("", 2, true), ["c", "b"]);
        assert_eq!(list.starting_with("a", 5, false), ["a", "ab"]);
        assert_eq!(list.starting_with("a", 5, true), ["ab"]);
        assert_eq!(list.starting_with("A", 0, true), Vec::<&str>::new());
        assert_eq!(list.starting_with("z", 3, true), Vec::<&str>::new());
    }

    #[test]
    fn the_top_n_of_a_long_range_are_the_most_frequent() {
        let text: String = (0..500)
            .map(|i| format!("w{i:03} {}\n", (i * 7919) % 1000))
            .collect();
        let list = WordList::parse(&text).unwrap();
        let got = list.starting_with("w", 4, true);
        let mut all: Vec<(u64, String)> = (0..500)
            .map(|i| (((i * 7919) % 1000) as u64, format!("w{i:03}")))
            .collect();
        all.sort_by_key(|e| std::cmp::Reverse(e.0));
        let want: Vec<&str> = all.iter().take(4).map(|e| e.1.as_str()).collect();
        assert_eq!(got, want);
    }

    #[test]
    fn bad_lines_are_refused_with_their_number() {
        let e = |t: &str| WordList::parse(t).unwrap_err();
        assert_eq!(
            e("the 1\nof\n"),
            WordListError::Line {
                line: 2,
                reason: "it has no count"
            }
        );
        assert!(matches!(e("the one"), WordListError::Line { line: 1, .. }));
        assert!(matches!(e("the -1"), WordListError::Line { line: 1, .. }));
        assert!(matches!(e("the 1 2"), WordListError::Line { line: 1, .. }));
        assert!(matches!(
            e("the 99999999999999999999999"),
            WordListError::Line { line: 1, .. }
        ));
        assert!(matches!(
            e(&format!("{} 1", "x".repeat(65))),
            WordListError::Line { line: 1, .. }
        ));
        assert_eq!(
            e("the 1\nof 2\nThe 3"),
            WordListError::Duplicate {
                line: 3,
                word: "the".into()
            }
        );
        assert_eq!(e("# only a comment\n"), WordListError::Size { words: 0 });
        assert!(
            e("the one")
                .to_string()
                .starts_with("word list line 1 is not allowed")
        );
    }
}
