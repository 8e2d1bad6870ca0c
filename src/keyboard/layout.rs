//! [`Layout`]: the keys of each layer, row by row.

/// One key of the on-screen keyboard.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Key {
    /// A character (a letter is typed in upper case under shift or caps).
    Char(char),
    /// The space bar.
    Space,
    /// Deletes the character before the caret (or the selection).
    Backspace,
    /// A line break in a multi-line field, else what Enter does there.
    Enter,
    /// Upper case for the next letter.
    Shift,
    /// Upper case until pressed again.
    Caps,
    /// Switches between the letters and the digits and symbols.
    Layer,
    /// The caret one character left.
    Left,
    /// The caret one character right.
    Right,
    /// The caret one line up.
    Up,
    /// The caret one line down.
    Down,
}

impl Key {
    /// The DOM `KeyboardEvent.code` of the key (the US layout's physical
    /// key; `""` for the layer key, which no keyboard has).
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::keyboard::Key;
    /// assert_eq!(Key::Char('q').code(), "KeyQ");
    /// assert_eq!(Key::Char('7').code(), "Digit7");
    /// assert_eq!(Key::Space.code(), "Space");
    /// ```
    pub fn code(self) -> &'static str {
        const LETTERS: [&str; 26] = [
            "KeyA", "KeyB", "KeyC", "KeyD", "KeyE", "KeyF", "KeyG", "KeyH", "KeyI", "KeyJ", "KeyK",
            "KeyL", "KeyM", "KeyN", "KeyO", "KeyP", "KeyQ", "KeyR", "KeyS", "KeyT", "KeyU", "KeyV",
            "KeyW", "KeyX", "KeyY", "KeyZ",
        ];
        const DIGITS: [&str; 10] = [
            "Digit0", "Digit1", "Digit2", "Digit3", "Digit4", "Digit5", "Digit6", "Digit7",
            "Digit8", "Digit9",
        ];
        match self {
            Key::Char(c) if c.is_ascii_lowercase() => LETTERS[(c as u8 - b'a') as usize],
            Key::Char(c) if c.is_ascii_digit() => DIGITS[(c as u8 - b'0') as usize],
            Key::Char(c) => match c {
                ',' | '<' => "Comma",
                '.' | '>' => "Period",
                '/' | '?' => "Slash",
                ';' | ':' => "Semicolon",
                '\'' | '"' => "Quote",
                '-' | '_' => "Minus",
                '=' | '+' => "Equal",
                '(' => "Digit9",
                ')' => "Digit0",
                '!' => "Digit1",
                '@' => "Digit2",
                '#' => "Digit3",
                '$' => "Digit4",
                '%' => "Digit5",
                '&' => "Digit7",
                '*' => "Digit8",
                _ => "",
            },
            Key::Space => "Space",
            Key::Backspace => "Backspace",
            Key::Enter => "Enter",
            Key::Shift => "ShiftLeft",
            Key::Caps => "CapsLock",
            Key::Layer => "",
            Key::Left => "ArrowLeft",
            Key::Right => "ArrowRight",
            Key::Up => "ArrowUp",
            Key::Down => "ArrowDown",
        }
    }

    /// A name for the key's button: its character, or what it does.
    pub fn name(self) -> &'static str {
        match self {
            Key::Char(_) => "char",
            Key::Space => "space",
            Key::Backspace => "backspace",
            Key::Enter => "enter",
            Key::Shift => "shift",
            Key::Caps => "caps",
            Key::Layer => "layer",
            Key::Left => "left",
            Key::Right => "right",
            Key::Up => "up",
            Key::Down => "down",
        }
    }
}

/// A layer of the keyboard: the letters, or the digits and symbols.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub enum Layer {
    /// The letters (QWERTY) and a little punctuation.
    #[default]
    Letters,
    /// The digits and the symbols.
    Symbols,
}

/// The keys of both layers, row by row: QWERTY letters with shift and caps,
/// a second layer of digits and symbols, and on both the space bar,
/// backspace, enter and the arrows.
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::{Key, Layer, Layout};
/// let l = Layout::qwerty();
/// assert_eq!(l.rows(Layer::Letters)[0][0], Key::Char('q'));
/// assert_eq!(l.find(Layer::Symbols, Key::Char('7')), Some((0, 6)));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub struct Layout {
    letters: &'static [&'static [Key]],
    symbols: &'static [&'static [Key]],
}

use Key::Char as C;

/// The bottom row of both layers.
const BOTTOM: &[Key] = &[
    Key::Layer,
    Key::Space,
    Key::Left,
    Key::Right,
    Key::Up,
    Key::Down,
];

/// The letters' rows.
const LETTERS: &[&[Key]] = &[
    &[
        C('q'),
        C('w'),
        C('e'),
        C('r'),
        C('t'),
        C('y'),
        C('u'),
        C('i'),
        C('o'),
        C('p'),
        Key::Backspace,
    ],
    &[
        Key::Caps,
        C('a'),
        C('s'),
        C('d'),
        C('f'),
        C('g'),
        C('h'),
        C('j'),
        C('k'),
        C('l'),
        Key::Enter,
    ],
    &[
        Key::Shift,
        C('z'),
        C('x'),
        C('c'),
        C('v'),
        C('b'),
        C('n'),
        C('m'),
        C(','),
        C('.'),
        C('\''),
    ],
    BOTTOM,
];

/// The digits' and symbols' rows.
const SYMBOLS: &[&[Key]] = &[
    &[
        C('1'),
        C('2'),
        C('3'),
        C('4'),
        C('5'),
        C('6'),
        C('7'),
        C('8'),
        C('9'),
        C('0'),
        Key::Backspace,
    ],
    &[
        C('-'),
        C('/'),
        C(':'),
        C(';'),
        C('('),
        C(')'),
        C('$'),
        C('&'),
        C('@'),
        C('"'),
        Key::Enter,
    ],
    &[
        C('.'),
        C(','),
        C('?'),
        C('!'),
        C('\''),
        C('#'),
        C('%'),
        C('*'),
        C('+'),
        C('='),
    ],
    BOTTOM,
];

impl Layout {
    /// The US QWERTY layout.
    pub fn qwerty() -> Layout {
        Layout {
            letters: LETTERS,
            symbols: SYMBOLS,
        }
    }

    /// The rows of `layer`.
    pub fn rows(&self, layer: Layer) -> &'static [&'static [Key]] {
        match layer {
            Layer::Letters => self.letters,
            Layer::Symbols => self.symbols,
        }
    }

    /// Where `key` is on `layer`: (row, column), or None.
    pub fn find(&self, layer: Layer, key: Key) -> Option<(usize, usize)> {
        self.rows(layer)
            .iter()
            .enumerate()
            .find_map(|(r, row)| row.iter().position(|&k| k == key).map(|c| (r, c)))
    }

    /// The layer that has the character `c` (a letter in either case counts
    /// as the letters'), the letters first; None when neither has it.
    pub fn layer_of(&self, c: char) -> Option<Layer> {
        let lower = c.to_ascii_lowercase();
        [Layer::Letters, Layer::Symbols].into_iter().find(|&l| {
            self.find(l, Key::Char(lower)).is_some() || self.find(l, Key::Char(c)).is_some()
        })
    }
}

impl Default for Layout {
    fn default() -> Self {
        Layout::qwerty()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn both_layers_have_space_backspace_enter_and_the_arrows() {
        let l = Layout::qwerty();
        for layer in [Layer::Letters, Layer::Symbols] {
            for k in [
                Key::Space,
                Key::Backspace,
                Key::Enter,
                Key::Layer,
                Key::Left,
                Key::Right,
                Key::Up,
                Key::Down,
            ] {
                assert!(l.find(layer, k).is_some(), "{layer:?} {k:?}");
            }
        }
        assert!(l.find(Layer::Letters, Key::Shift).is_some());
        assert!(l.find(Layer::Letters, Key::Caps).is_some());
        for c in 'a'..='z' {
            assert_eq!(l.layer_of(c), Some(Layer::Letters), "{c}");
            assert_eq!(l.layer_of(c.to_ascii_uppercase()), Some(Layer::Letters));
        }
        for c in '0'..='9' {
            assert_eq!(l.layer_of(c), Some(Layer::Symbols), "{c}");
        }
        assert_eq!(l.layer_of('é'), None);
    }

    #[test]
    fn every_character_key_has_a_code() {
        let l = Layout::qwerty();
        for layer in [Layer::Letters, Layer::Symbols] {
            for k in l.rows(layer).iter().flat_map(|r| r.iter()) {
                if *k != Key::Layer {
                    assert!(!k.code().is_empty(), "{k:?}");
                }
            }
        }
    }
}
