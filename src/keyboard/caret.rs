//! Where an arrow key moves the caret in a plain-text field.

use super::Key;

/// The caret's place after `arrow` in `text` (a textarea's value) from
/// `caret`; places are in UTF-16 code units, as the DOM counts them (a
/// place inside a surrogate pair counts as the pair's start). Left and
/// right move one character; up and down keep the column (in code units)
/// on the line above or below, or go to the start or end of the text from
/// the first or last line. Any other key leaves the caret where it is.
///
/// # Examples
///
/// ```
/// use finger_mouse::keyboard::{Key, caret_after};
/// assert_eq!(caret_after("ab\ncd", 4, Key::Up), 1);
/// assert_eq!(caret_after("ab\ncd", 1, Key::Down), 4);
/// assert_eq!(caret_after("ab", 0, Key::Left), 0);
/// assert_eq!(caret_after("a😀", 1, Key::Right), 3);
/// ```
pub fn caret_after(text: &str, caret: usize, arrow: Key) -> usize {
    let units: Vec<u16> = text.encode_utf16().collect();
    let n = units.len();
    let is_low = |i: usize| i < n && (0xDC00..0xE000).contains(&units[i]);
    let mut at = caret.min(n);
    if is_low(at) {
        at -= 1;
    }
    let line_start = |i: usize| {
        units[..i]
            .iter()
            .rposition(|&u| u == 0x0A)
            .map_or(0, |p| p + 1)
    };
    let line_end = |i: usize| {
        units[i..]
            .iter()
            .position(|&u| u == 0x0A)
            .map_or(n, |p| i + p)
    };
    match arrow {
        Key::Left if at > 0 => {
            let back = at - 1;
            if is_low(back) { back - 1 } else { back }
        }
        Key::Right if at < n => {
            let next = at + 1;
            if is_low(next) { next + 1 } else { next }
        }
        Key::Up => {
            let start = line_start(at);
            if start == 0 {
                return 0;
            }
            let above = line_start(start - 1);
            let column = at - start;
            let p = (above + column).min(start - 1);
            if is_low(p) { p - 1 } else { p }
        }
        Key::Down => {
            let end = line_end(at);
            if end == n {
                return n;
            }
            let column = at - line_start(at);
            let below_end = line_end(end + 1);
            let p = (end + 1 + column).min(below_end);
            if is_low(p) { p - 1 } else { p }
        }
        _ => at,
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn arrows_keep_to_the_text() {
        let t = "one\ntwo three\nx";
        assert_eq!(caret_after(t, 2, Key::Down), 6);
        assert_eq!(caret_after(t, 12, Key::Down), 15);
        assert_eq!(caret_after(t, 15, Key::Down), 15);
        assert_eq!(caret_after(t, 12, Key::Up), 3);
        assert_eq!(caret_after(t, 1, Key::Up), 0);
        assert_eq!(caret_after(t, 99, Key::Right), 15);
        assert_eq!(caret_after(t, 99, Key::Left), 14);
        assert_eq!(caret_after(t, 3, Key::Space), 3);
        assert_eq!(caret_after("😀", 1, Key::Space), 0);
        assert_eq!(caret_after("😀x", 2, Key::Left), 0);
        assert_eq!(caret_after("😀x", 3, Key::Left), 2);
        assert_eq!(caret_after("", 0, Key::Up), 0);
    }
}
