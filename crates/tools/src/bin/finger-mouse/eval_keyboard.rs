//! `finger-mouse eval-keyboard [--split tune|report|all] [--words PATH]
//! [--phrases PATH]`: keystrokes per character (KSPC) of the on-screen
//! keyboard on a phrase set, without prediction and with 1 to 8
//! suggestions, as Markdown, from the core's keystroke model
//! ([`finger_mouse::keyboard::kspc`]): an optimal user who takes a
//! suggestion as soon as it offers the intended word.
//!
//! By default the phrases are MacKenzie and Soukoreff's 500
//! (`crates/tools/data/phrases.txt`, in lower case) and the words the
//! package's English list (`words/en.txt`). The split: the odd-numbered
//! phrases (the first, third, …) are the tune side, the others the report
//! side.

use crate::CliError;
use crate::flags;
use finger_mouse::Error;
use finger_mouse::keyboard::{Kspc, Layout, WordList, kspc};
use lexopt::Parser;
use std::io::Write;

/// The phrase set (MacKenzie and Soukoreff 2003).
const PHRASES: &str = include_str!("../../../data/phrases.txt");
/// The package's English word list.
const WORDS: &str = include_str!("../../../../../words/en.txt");
/// The most suggestions measured.
const MAX_SUGGESTIONS: usize = 8;

/// Which phrases are measured.
#[derive(Clone, Copy, PartialEq, Eq)]
enum Side {
    Tune,
    Report,
    All,
}

impl Side {
    fn name(self) -> &'static str {
        match self {
            Side::Tune => "tune",
            Side::Report => "report",
            Side::All => "all",
        }
    }

    /// Whether phrase `i` (from 0) is on this side.
    fn has(self, i: usize) -> bool {
        match self {
            Side::Tune => i.is_multiple_of(2),
            Side::Report => !i.is_multiple_of(2),
            Side::All => true,
        }
    }
}

/// Reads the flags of `eval-keyboard` and prints the table.
///
/// # Errors
///
/// A usage error, a file that cannot be read, a word list refused, or
/// stdout closed.
pub fn run(parser: &mut Parser) -> Result<(), CliError> {
    let (mut side, mut words, mut phrases) = (None, None, None);
    while let Some(flag) = flags::next(parser)? {
        match flag.as_str() {
            "split" => flags::parsed(parser, "split", &mut side, |s| match s {
                "tune" => Ok(Side::Tune),
                "report" => Ok(Side::Report),
                "all" => Ok(Side::All),
                _ => Err(CliError::usage(format!(
                    "--split {s}: expected tune, report or all"
                ))),
            })?,
            "words" => flags::value(parser, "words", &mut words)?,
            "phrases" => flags::value(parser, "phrases", &mut phrases)?,
            _ => return Err(flags::unknown(&flag)),
        }
    }
    let side = side.unwrap_or(Side::Report);
    let words_text = read_or(words.as_deref(), WORDS)?;
    let phrases_text = read_or(phrases.as_deref(), PHRASES)?;
    let list = WordList::parse(&words_text).map_err(|e| CliError::Run(Error::Io(e.to_string())))?;
    let lowered: Vec<String> = phrases_text
        .lines()
        .map(|l| l.trim().to_lowercase())
        .filter(|l| !l.is_empty())
        .collect();
    let chosen: Vec<&str> = lowered
        .iter()
        .enumerate()
        .filter(|(i, _)| side.has(*i))
        .map(|(_, p)| p.as_str())
        .collect();
    let layout = Layout::qwerty();
    let rows: Vec<(usize, Kspc)> = (0..=MAX_SUGGESTIONS)
        .map(|n| (n, kspc(&layout, Some(&list), n, chosen.iter().copied())))
        .collect();
    let out = std::io::stdout();
    let mut out = out.lock();
    writeln!(
        out,
        "## keystrokes per character, {} side ({} phrases, {} words)\n",
        side.name(),
        chosen.len(),
        list.len()
    )?;
    writeln!(out, "| suggestions | keystrokes | characters | KSPC |")?;
    writeln!(out, "|---|---|---|---|")?;
    for (n, k) in &rows {
        let label = if *n == 0 {
            "none".to_string()
        } else {
            n.to_string()
        };
        writeln!(
            out,
            "| {label} | {} | {} | {:.3} |",
            k.keystrokes,
            k.characters,
            k.per_character()
        )?;
    }
    if let Some((_, k)) = rows.first().filter(|(_, k)| k.skipped > 0) {
        writeln!(
            out,
            "\n{} phrases skipped: a character no key types",
            k.skipped
        )?;
    }
    out.flush()?;
    Ok(())
}

/// The file at `path`, or `default` without one.
fn read_or(path: Option<&str>, default: &str) -> Result<String, CliError> {
    match path {
        None => Ok(default.to_string()),
        Some(p) => std::fs::read_to_string(p)
            .map_err(|e| CliError::Run(Error::Io(format!("cannot read {p}: {e}")))),
    }
}
