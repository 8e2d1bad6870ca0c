//! [`Keyboard`]: what each key press types, with shift, caps and the layers.

use super::{Key, Layer, Layout};

/// What a key press does to the field.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Typed {
    /// Inserts the character at the caret.
    Char(char),
    /// Deletes backwards.
    Backspace,
    /// Enter: a line break in a multi-line field.
    Enter,
    /// Moves the caret (the key is one of the arrows).
    Arrow(Key),
    /// Only the keyboard changed (shift, caps, the layer).
    Nothing,
}

/// The keyboard's state over a [`Layout`]: the layer shown, a one-shot
/// shift and caps lock.
///
/// Rules, exactly:
/// * A letter is typed in upper case when shift or caps is on (not both:
///   shift under caps types lower case, as on a phone); shift then goes off.
/// * Shift on the symbols layer changes nothing but goes off with the next
///   key; the layer key switches layers and keeps caps.
/// * Space, backspace, enter and the arrows type what they are and turn
///   shift off.
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::{Key, Keyboard, Typed};
/// let mut k = Keyboard::new();
/// assert_eq!(k.press(Key::Shift), Typed::Nothing);
/// assert_eq!(k.press(Key::Char('h')), Typed::Char('H'));
/// assert_eq!(k.press(Key::Char('i')), Typed::Char('i'));
/// ```
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default)]
pub struct Keyboard {
    layout: Layout,
    layer: Layer,
    shift: bool,
    caps: bool,
}

impl Keyboard {
    /// The QWERTY keyboard on its letters, shift and caps off.
    pub fn new() -> Keyboard {
        Keyboard::default()
    }

    /// The layout.
    pub fn layout(&self) -> &Layout {
        &self.layout
    }

    /// The layer shown.
    pub fn layer(&self) -> Layer {
        self.layer
    }

    /// Whether shift is on (for the next letter).
    pub fn shift(&self) -> bool {
        self.shift
    }

    /// Whether caps lock is on.
    pub fn caps(&self) -> bool {
        self.caps
    }

    /// The keys shown now, row by row.
    pub fn rows(&self) -> &'static [&'static [Key]] {
        self.layout.rows(self.layer)
    }

    /// Whether letters come out in upper case now.
    fn upper(&self) -> bool {
        self.shift != self.caps
    }

    /// What `key` shows now: its character (a letter in the case it would
    /// type), or its symbol.
    ///
    /// # Examples
    ///
    /// ```
    /// use finger_mouse::keyboard::{Key, Keyboard};
    /// let mut k = Keyboard::new();
    /// k.press(Key::Caps);
    /// assert_eq!(k.label(Key::Char('a')), "A");
    /// assert_eq!(k.label(Key::Backspace), "⌫");
    /// ```
    pub fn label(&self, key: Key) -> String {
        match key {
            Key::Char(c) => self.case(c).to_string(),
            Key::Space => "space".into(),
            Key::Backspace => "⌫".into(),
            Key::Enter => "⏎".into(),
            Key::Shift => "⇧".into(),
            Key::Caps => "⇪".into(),
            Key::Layer => match self.layer {
                Layer::Letters => "123".into(),
                Layer::Symbols => "ABC".into(),
            },
            Key::Left => "←".into(),
            Key::Right => "→".into(),
            Key::Up => "↑".into(),
            Key::Down => "↓".into(),
        }
    }

    /// `c` in the case a press would type now.
    fn case(&self, c: char) -> char {
        if self.upper() {
            c.to_ascii_uppercase()
        } else {
            c
        }
    }

    /// Presses `key` (one of [`Self::rows`]' or any other: a key is typed
    /// for what it is): what it types.
    pub fn press(&mut self, key: Key) -> Typed {
        let typed = match key {
            Key::Char(c) => Typed::Char(self.case(c)),
            Key::Space => Typed::Char(' '),
            Key::Backspace => Typed::Backspace,
            Key::Enter => Typed::Enter,
            Key::Left | Key::Right | Key::Up | Key::Down => Typed::Arrow(key),
            Key::Shift => {
                self.shift = !self.shift;
                return Typed::Nothing;
            }
            Key::Caps => {
                self.caps = !self.caps;
                self.shift = false;
                return Typed::Nothing;
            }
            Key::Layer => {
                self.layer = match self.layer {
                    Layer::Letters => Layer::Symbols,
                    Layer::Symbols => Layer::Letters,
                };
                return Typed::Nothing;
            }
        };
        self.shift = false;
        typed
    }

    /// Back to the letters, shift and caps off (the keyboard opened again).
    pub fn reset(&mut self) {
        self.layer = Layer::Letters;
        self.shift = false;
        self.caps = false;
    }

    /// The DOM `KeyboardEvent.key` of a press of `key` now: the character
    /// typed, `" "`, or the key's name (`Backspace`, `Shift`, `ArrowLeft`,
    /// …; the layer key has none: `""`).
    pub fn dom_key(&self, key: Key) -> String {
        match key {
            Key::Char(c) => self.case(c).to_string(),
            Key::Space => " ".into(),
            Key::Backspace => "Backspace".into(),
            Key::Enter => "Enter".into(),
            Key::Shift => "Shift".into(),
            Key::Caps => "CapsLock".into(),
            Key::Layer => String::new(),
            Key::Left => "ArrowLeft".into(),
            Key::Right => "ArrowRight".into(),
            Key::Up => "ArrowUp".into(),
            Key::Down => "ArrowDown".into(),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn shift_is_one_shot_and_caps_locks() {
        let mut k = Keyboard::new();
        k.press(Key::Shift);
        assert!(k.shift());
        assert_eq!(k.press(Key::Char('a')), Typed::Char('A'));
        assert!(!k.shift());
        k.press(Key::Caps);
        assert_eq!(k.press(Key::Char('b')), Typed::Char('B'));
        assert_eq!(k.press(Key::Char('c')), Typed::Char('C'));
        // Shift under caps: lower case, once.
        k.press(Key::Shift);
        assert_eq!(k.press(Key::Char('d')), Typed::Char('d'));
        assert_eq!(k.press(Key::Char('e')), Typed::Char('E'));
        k.press(Key::Caps);
        assert_eq!(k.press(Key::Char('f')), Typed::Char('f'));
        // Pressing shift twice takes it back.
        k.press(Key::Shift);
        k.press(Key::Shift);
        assert_eq!(k.press(Key::Char('g')), Typed::Char('g'));
    }

    #[test]
    fn the_layer_key_switches_and_other_keys_type_what_they_are() {
        let mut k = Keyboard::new();
        assert_eq!(k.label(Key::Layer), "123");
        assert_eq!(k.press(Key::Layer), Typed::Nothing);
        assert_eq!(k.layer(), Layer::Symbols);
        assert_eq!(k.rows()[0][0], Key::Char('1'));
        assert_eq!(k.label(Key::Layer), "ABC");
        assert_eq!(k.press(Key::Char('1')), Typed::Char('1'));
        assert_eq!(k.press(Key::Space), Typed::Char(' '));
        assert_eq!(k.press(Key::Backspace), Typed::Backspace);
        assert_eq!(k.press(Key::Enter), Typed::Enter);
        assert_eq!(k.press(Key::Left), Typed::Arrow(Key::Left));
        k.press(Key::Layer);
        assert_eq!(k.layer(), Layer::Letters);
        k.press(Key::Caps);
        k.press(Key::Layer);
        k.reset();
        assert_eq!(
            (k.layer(), k.shift(), k.caps()),
            (Layer::Letters, false, false)
        );
    }

    #[test]
    fn dom_keys_are_the_characters_or_the_names() {
        let mut k = Keyboard::new();
        assert_eq!(k.dom_key(Key::Char('a')), "a");
        assert_eq!(k.dom_key(Key::Space), " ");
        assert_eq!(k.dom_key(Key::Backspace), "Backspace");
        k.press(Key::Shift);
        assert_eq!(k.dom_key(Key::Char('a')), "A");
        assert_eq!(k.dom_key(Key::Char('1')), "1");
    }
}
