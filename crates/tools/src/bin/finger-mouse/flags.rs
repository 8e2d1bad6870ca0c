//! A subcommand's flags, read with lexopt in the command line's conventions:
//! every flag is long; a value follows as the next word (`--seed 3`) or
//! after `=` (`--seed=3`); a word starting with `--` is never a value, so
//! `--out --truth t.json` is a missing value, not a file named `--truth`;
//! no flag may be given twice.
//!
//! `--help` and `-h`, wherever they come, ask for the subcommand's usage
//! ([`CliError::Help`]).
//!
//! A subcommand reads its flags in a loop over [`next`], with [`value`],
//! [`number`] or [`switch`] for each one it knows and [`unknown`] for the
//! rest, then takes defaults and [`required`] ones.

use crate::CliError;
use lexopt::{Arg, Parser};
use std::str::FromStr;

/// The name (without `--`) of the next flag, `None` after the last.
///
/// # Errors
///
/// [`CliError::Help`] for `--help` or `-h`; a word that is not a flag
/// (`unexpected argument '…'`), or a value given to a switch (`--all=1`).
pub fn next(parser: &mut Parser) -> Result<Option<String>, CliError> {
    match parser.next() {
        Ok(None) => Ok(None),
        Ok(Some(Arg::Long("help") | Arg::Short('h'))) => Err(CliError::Help),
        Ok(Some(Arg::Long(name))) => Ok(Some(name.to_string())),
        Ok(Some(Arg::Short(c))) => Err(CliError::usage(format!("unexpected argument '-{c}'"))),
        Ok(Some(Arg::Value(word))) => Err(CliError::usage(format!(
            "unexpected argument '{}'",
            word.to_string_lossy()
        ))),
        Err(lexopt::Error::UnexpectedValue { option, value }) => Err(CliError::usage(format!(
            "{option} takes no value ('{}')",
            value.to_string_lossy()
        ))),
        Err(e) => Err(CliError::usage(e.to_string())),
    }
}

/// A word of the command line: a flag's name (without `--`), or a value
/// standing alone (a positional argument).
pub enum Word {
    /// `--name`.
    Flag(String),
    /// A word that is not a flag.
    Value(String),
}

/// The next word, flag or positional value, `None` after the last.
///
/// # Errors
///
/// As [`next`], but a word that is not a flag is returned, not refused.
pub fn next_word(parser: &mut Parser) -> Result<Option<Word>, CliError> {
    match parser.next() {
        Ok(Some(Arg::Value(word))) => Ok(Some(Word::Value(word.to_string_lossy().into_owned()))),
        Ok(None) => Ok(None),
        Ok(Some(Arg::Long("help") | Arg::Short('h'))) => Err(CliError::Help),
        Ok(Some(Arg::Long(name))) => Ok(Some(Word::Flag(name.to_string()))),
        Ok(Some(Arg::Short(c))) => Err(CliError::usage(format!("unexpected argument '-{c}'"))),
        Err(lexopt::Error::UnexpectedValue { option, value }) => Err(CliError::usage(format!(
            "{option} takes no value ('{}')",
            value.to_string_lossy()
        ))),
        Err(e) => Err(CliError::usage(e.to_string())),
    }
}

/// The usage error for a flag the subcommand does not know.
pub fn unknown(name: &str) -> CliError {
    CliError::usage(format!("unknown option --{name}"))
}

/// Reads the value of the flag `--name` just returned by [`next`] into
/// `slot`, converted by `parse`.
///
/// # Errors
///
/// The flag was given before (`slot` is set), has no value, its value is not
/// UTF-8, or `parse` fails.
pub fn parsed<T>(
    parser: &mut Parser,
    name: &str,
    slot: &mut Option<T>,
    parse: impl FnOnce(&str) -> Result<T, CliError>,
) -> Result<(), CliError> {
    if slot.is_some() {
        return Err(given_twice(name));
    }
    let word = match parser.optional_value() {
        Some(attached) => attached,
        None => parser
            .try_raw_args()
            .and_then(|mut raw| raw.next_if(|w| !w.as_encoded_bytes().starts_with(b"--")))
            .ok_or_else(|| CliError::usage(format!("--{name} needs a value")))?,
    };
    let text = word.into_string().map_err(|w| {
        CliError::usage(format!("--{name} {}: not valid UTF-8", w.to_string_lossy()))
    })?;
    *slot = Some(parse(&text)?);
    Ok(())
}

/// [`parsed`] for a value taken as it is (a name, a file).
///
/// # Errors
///
/// As [`parsed`].
pub fn value(parser: &mut Parser, name: &str, slot: &mut Option<String>) -> Result<(), CliError> {
    parsed(parser, name, slot, |text| Ok(text.to_string()))
}

/// [`parsed`] for a number.
///
/// # Errors
///
/// As [`parsed`]; `--name V: not a valid number` when `V` is not a `T`.
pub fn number<T: FromStr>(
    parser: &mut Parser,
    name: &str,
    slot: &mut Option<T>,
) -> Result<(), CliError> {
    parsed(parser, name, slot, |text| {
        text.parse()
            .map_err(|_| CliError::usage(format!("--{name} {text}: not a valid number")))
    })
}

/// Sets the switch `--name` just returned by [`next`].
///
/// # Errors
///
/// The switch was given before.
pub fn switch(name: &str, on: &mut bool) -> Result<(), CliError> {
    if *on {
        return Err(given_twice(name));
    }
    *on = true;
    Ok(())
}

/// The value of a flag that must be given.
///
/// # Errors
///
/// `--name is required` when it was not.
pub fn required<T>(slot: Option<T>, name: &str) -> Result<T, CliError> {
    slot.ok_or_else(|| CliError::usage(format!("--{name} is required")))
}

/// The number of seeds of an evaluation: `--seeds` or `default`.
///
/// # Errors
///
/// Fewer than 1 or more than 1000.
pub fn seed_count(given: Option<u64>, default: u64) -> Result<u64, CliError> {
    match given.unwrap_or(default) {
        seeds @ 1..=1000 => Ok(seeds),
        _ => Err(CliError::usage("--seeds must be from 1 to 1000")),
    }
}

/// The usage error for a flag given a second time.
fn given_twice(name: &str) -> CliError {
    CliError::usage(format!("--{name} given twice"))
}
