//! The generated tables of `docs/results.md` and the fingerprint that says
//! whether they are older than the code that makes them.
//!
//! `finger-mouse report` re-runs the evaluations and writes each table
//! between two markers, leaving the prose around them alone:
//!
//! ```text
//! <!-- report:desk-tune begin sources 0123456789abcdef -->
//! …the table, as the command writes it…
//! <!-- report:desk-tune end -->
//! ```
//!
//! The `sources` field is the [`fingerprint`] of the code that makes that
//! table's figures ([`Section::sources`]) when the block was written: a
//! tracking table's does not change with the pointer, nor any table's with
//! what makes no figure ([`NOT_SOURCES`]). A test
//! (`crates/tools/tests/report.rs`) compares every block's fingerprint with
//! the sources' as they are, and fails, naming `finger-mouse report --only`
//! and the stale tables, when they differ; another checks that no
//! fingerprinted file reaches code left out of its fingerprint
//! ([`unfingerprinted_reach`]). Comment-only lines and whitespace do not
//! count, so editing a doc comment leaves the tables current.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One generated table: its block's name (`<!-- report:NAME begin … -->`),
/// its seeds when `finger-mouse report --seeds` is not given, and the code
/// that makes its figures.
pub struct Section {
    /// The block's name.
    pub name: &'static str,
    /// Its seeds by default: a side's first so many, or the named scenes'
    /// `1..=seeds`.
    pub seeds: u64,
    /// The files and folders (relative to the repository root) whose code
    /// makes its figures, in groups; folders are read recursively, `.rs`
    /// files only, less [`NOT_SOURCES`].
    pub sources: &'static [&'static [&'static str]],
}

/// What every table's figures come from: the core's frame and tracking
/// code, the synthetic world, the tracking evaluations and the table
/// writer.
pub const TRACKING_SOURCES: &[&str] = &[
    "src/lib.rs",
    "src/error.rs",
    "src/frame.rs",
    "src/limits.rs",
    "src/num.rs",
    "src/rect.rs",
    "src/y4m.rs",
    "src/tracking",
    "crates/scenes/src",
    "crates/tools/src/eval.rs",
    "crates/tools/src/eval",
    "crates/tools/src/bin/finger-mouse/eval.rs",
    "crates/tools/src/bin/finger-mouse/report.rs",
];

/// What the pointer table's figures come from besides
/// [`TRACKING_SOURCES`]: the pointer and its evaluation.
pub const POINTER_SOURCES: &[&str] = &[
    "src/pointer",
    "crates/tools/src/pointer_eval",
    "crates/tools/src/bin/finger-mouse/eval_pointer.rs",
];

/// What the gesture tables' figures come from besides
/// [`TRACKING_SOURCES`]: the pointer and gestures and their evaluation.
pub const GESTURE_SOURCES: &[&str] = &[
    "src/pointer",
    "crates/tools/src/gesture_eval",
    "crates/tools/src/bin/finger-mouse/eval_gestures.rs",
];

const TRACKING: &[&[&str]] = &[TRACKING_SOURCES];
const POINTER: &[&[&str]] = &[TRACKING_SOURCES, POINTER_SOURCES];
const GESTURES: &[&[&str]] = &[TRACKING_SOURCES, GESTURE_SOURCES];

const fn section(
    name: &'static str,
    seeds: u64,
    sources: &'static [&'static [&'static str]],
) -> Section {
    Section {
        name,
        seeds,
        sources,
    }
}

/// Every generated table, in the order `finger-mouse report` runs them and
/// `docs/results.md` shows them.
pub const SECTIONS: [Section; 10] = [
    section("named", 10, TRACKING),
    section("desk-tune", 5, TRACKING),
    section("desk-report", 5, TRACKING),
    section("desk-seen", 10, TRACKING),
    section("facing-report", 5, TRACKING),
    section("pointer", 5, POINTER),
    section("hand-tune", 3, TRACKING),
    section("hand-seen", 10, TRACKING),
    section("gestures-tune", 5, GESTURES),
    section("gestures-seen", 10, GESTURES),
];

/// Files under the sources that make no figure of any table: the page's
/// calibration before `init=auto` starts, what a dwell does once it fires
/// (the click window, its actions and gestures, where it fell, the Scroll
/// action's autoscroll), and the switch that clicks instead of a dwell,
/// which no evaluation runs.
/// `crates/tools/tests/report.rs` checks that no fingerprinted file
/// reaches them.
pub const NOT_SOURCES: [&str; 7] = [
    "src/tracking/calibration.rs",
    "src/pointer/autoscroll.rs",
    "src/pointer/click_action.rs",
    "src/pointer/click_gesture.rs",
    "src/pointer/click_window.rs",
    "src/pointer/dwell_site.rs",
    "src/pointer/switch.rs",
];

/// The repository root, as this crate was built from it.
pub fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A Rust file's text as the fingerprint reads it: comment-only lines
/// (`//`, `///`, `//!`) and blank lines left out, and every whitespace
/// character removed from the rest, one line of what is left per line.
pub fn normalize(text: &str) -> String {
    normalize_lines(&code_lines(text, &[]).0)
}

fn normalize_lines(lines: &[&str]) -> String {
    let mut out = String::new();
    for line in lines {
        out.extend(line.chars().filter(|c| !c.is_whitespace()));
        out.push('\n');
    }
    out
}

/// `text`'s lines that are code, and the statements left out of them:
/// not blank, not comment-only, and not in a `mod` or `use` statement
/// whose path begins with one of `unhashed` (a module that makes no figure:
/// declaring or re-exporting it computes nothing).
fn code_lines<'a>(text: &'a str, unhashed: &[String]) -> (Vec<&'a str>, Vec<String>) {
    let (mut kept, mut left_out) = (Vec::new(), Vec::new());
    let mut statement: Option<String> = None;
    for line in text.lines() {
        let trimmed = line.trim_start();
        if trimmed.is_empty() || trimmed.starts_with("//") {
            continue;
        }
        if statement.is_none()
            && glue_module(trimmed).is_some_and(|m| unhashed.iter().any(|u| u == m))
        {
            statement = Some(String::new());
        }
        match statement.as_mut() {
            Some(s) => {
                s.push_str(trimmed);
                s.push(' ');
                if trimmed.trim_end().ends_with(';') {
                    left_out.extend(statement.take());
                }
            }
            None => kept.push(line),
        }
    }
    left_out.extend(statement);
    (kept, left_out)
}

/// The module a `mod NAME;` or `use PATH…` statement's line begins with
/// (after `crate::`, `self::`, `super::`), if the line starts one.
fn glue_module(line: &str) -> Option<&str> {
    let mut rest = line;
    for visibility in ["pub(crate) ", "pub(super) ", "pub "] {
        if let Some(r) = rest.strip_prefix(visibility) {
            rest = r;
            break;
        }
    }
    if let Some(name) = rest.strip_prefix("mod ") {
        return name.strip_suffix(';');
    }
    let mut path = rest.strip_prefix("use ")?;
    while let Some(r) = ["crate::", "self::", "super::"]
        .iter()
        .find_map(|p| path.strip_prefix(p))
    {
        path = r;
    }
    let end = path
        .find(|c: char| !(c.is_alphanumeric() || c == '_'))
        .unwrap_or(path.len());
    (end > 0 && path[end..].starts_with("::")).then(|| &path[..end])
}

/// 64-bit FNV-1a, fed byte by byte.
struct Fnv(u64);

impl Fnv {
    fn new() -> Self {
        Fnv(0xcbf2_9ce4_8422_2325)
    }

    fn feed(&mut self, bytes: &[u8]) {
        for &b in bytes {
            self.0 ^= u64::from(b);
            self.0 = self.0.wrapping_mul(0x0000_0100_0000_01b3);
        }
    }
}

/// The fingerprint of `files`, each a `(path, text)` pair: 16 hex digits,
/// from each file's path and [`normalize`]d text, in the order of the
/// paths.
pub fn fingerprint_of(files: &[(String, String)]) -> String {
    digest(files, &[])
}

/// As [`fingerprint_of`], with the statements that only declare or
/// re-export one of `unhashed` left out.
fn digest(files: &[(String, String)], unhashed: &[String]) -> String {
    let mut sorted: Vec<&(String, String)> = files.iter().collect();
    sorted.sort_by(|a, b| a.0.cmp(&b.0));
    let mut hash = Fnv::new();
    for (path, text) in sorted {
        hash.feed(path.as_bytes());
        hash.feed(&[0]);
        hash.feed(normalize_lines(&code_lines(text, unhashed).0).as_bytes());
        hash.feed(&[0]);
    }
    format!("{:016x}", hash.0)
}

/// Every `.rs` file under `sources` in `root` but [`NOT_SOURCES`], as
/// `(path relative to root, with /, text)`.
///
/// # Errors
///
/// A source named in `sources` is missing, or a file cannot be read.
pub fn source_files(root: &Path, sources: &[&[&str]]) -> std::io::Result<Vec<(String, String)>> {
    let mut files = Vec::new();
    for source in sources.iter().flat_map(|group| group.iter()) {
        collect(root, &root.join(source), &mut files)?;
    }
    files.retain(|(name, _)| !NOT_SOURCES.contains(&name.as_str()));
    files.sort_by(|a, b| a.0.cmp(&b.0));
    files.dedup_by(|a, b| a.0 == b.0);
    Ok(files)
}

/// The core's modules (`src/`) that none of `files` is: a file's stem, or
/// its folder's name for a `mod.rs`.
fn unhashed_modules(root: &Path, files: &[(String, String)]) -> std::io::Result<Vec<String>> {
    let mut core = Vec::new();
    collect(root, &root.join("src"), &mut core)?;
    let mut modules: Vec<String> = core
        .iter()
        .filter(|(name, _)| files.iter().all(|(f, _)| f != name))
        .filter_map(|(name, _)| {
            let mut parts = name.rsplit('/');
            let file = parts.next()?.strip_suffix(".rs")?;
            if file == "mod" {
                parts.next().map(str::to_string)
            } else {
                Some(file.to_string())
            }
        })
        .collect();
    modules.sort();
    modules.dedup();
    Ok(modules)
}

/// One section's fingerprinted files, each with the code lines the
/// fingerprint reads, and the modules it leaves out.
struct Hashed {
    files: Vec<(String, String)>,
    unhashed: Vec<String>,
}

impl Hashed {
    fn of(root: &Path, section: &Section) -> std::io::Result<Self> {
        let files = source_files(root, section.sources)?;
        let unhashed = unhashed_modules(root, &files)?;
        Ok(Hashed { files, unhashed })
    }
}

/// The fingerprint of `section`'s sources in `root`: as
/// [`fingerprint_of`], less the statements that only declare or re-export
/// a core module that makes none of its figures.
///
/// # Errors
///
/// As [`source_files`].
pub fn fingerprint(root: &Path, section: &Section) -> std::io::Result<String> {
    let hashed = Hashed::of(root, section)?;
    Ok(digest(&hashed.files, &hashed.unhashed))
}

/// Where `section`'s fingerprinted code reaches code it does not
/// fingerprint, which would let a change there alter its figures unseen:
/// a path through a module it leaves out (`click_window::`), or a name
/// that only a left-out `pub use` gives, used in its own module or reached
/// through that module's path (`pointer::ClickWindow`, `super::{…}`).
/// Empty when the fingerprint covers everything the figures depend on.
///
/// # Errors
///
/// As [`source_files`].
pub fn unfingerprinted_reach(root: &Path, section: &Section) -> std::io::Result<Vec<String>> {
    let hashed = Hashed::of(root, section)?;
    let kept: Vec<(&str, String)> = hashed
        .files
        .iter()
        .map(|(path, text)| {
            (
                path.as_str(),
                code_lines(text, &hashed.unhashed).0.join("\n"),
            )
        })
        .collect();
    let mut found = Vec::new();
    for (path, text) in &kept {
        for module in &hashed.unhashed {
            if let Some(line) = text.lines().find(|l| module_paths(l).any(|m| m == module)) {
                found.push(format!("{path}: `{}` names module {module}", line.trim()));
            }
        }
    }
    for (from, text) in &hashed.files {
        let left_out = code_lines(text, &hashed.unhashed).1;
        let names: Vec<&str> = left_out
            .iter()
            .filter_map(|statement| statement.split_once("::").map(|(_, names)| names))
            .flat_map(words)
            .filter(|w| !["self", "as", "crate", "super"].contains(w))
            .collect();
        for (path, text) in &kept {
            let prefixes = module_prefixes(from, path);
            for name in &names {
                let used = if path == from {
                    words(text).any(|w| w == *name)
                } else {
                    prefixes.iter().any(|p| reaches(text, p, name))
                };
                if used {
                    found.push(format!(
                        "{path}: uses {name}, which only a left-out statement of {from} gives"
                    ));
                }
            }
        }
    }
    Ok(found)
}

/// The paths by which code in `user` reaches the items of the core file
/// `module` (`src/lib.rs`, `src/a/mod.rs`, `src/a/b.rs`): its module's
/// name, `crate` / `finger_mouse` for the root, and `super` where `user`
/// is its child.
fn module_prefixes(module: &str, user: &str) -> Vec<String> {
    let Some(inner) = module.strip_prefix("src/") else {
        return Vec::new();
    };
    let (dir, mut prefixes) = if inner == "lib.rs" {
        (
            String::from("src/"),
            vec!["crate".into(), "finger_mouse".into()],
        )
    } else if let Some(folder) = inner.strip_suffix("/mod.rs") {
        let name = folder.rsplit('/').next().unwrap_or(folder);
        (format!("src/{folder}/"), vec![name.to_string()])
    } else {
        let stem = inner.strip_suffix(".rs").unwrap_or(inner);
        let name = stem.rsplit('/').next().unwrap_or(stem);
        (format!("src/{stem}/"), vec![name.to_string()])
    };
    if let Some(rest) = user.strip_prefix(&dir)
        && (!rest.contains('/') || rest.ends_with("/mod.rs") && rest.matches('/').count() == 1)
    {
        prefixes.push("super".into());
    }
    prefixes
}

/// Whether `text` names `name` through `prefix`: `prefix::name`, or
/// `prefix::{…, name, …}`.
fn reaches(text: &str, prefix: &str, name: &str) -> bool {
    let needle = format!("{prefix}::");
    text.match_indices(&needle).any(|(i, _)| {
        let starts_word = text[..i]
            .chars()
            .next_back()
            .is_none_or(|c| !(c.is_alphanumeric() || c == '_'));
        let after = &text[i + needle.len()..];
        if !starts_word {
            return false;
        }
        if let Some(group) = after.strip_prefix('{') {
            let mut depth = 1;
            let end = group
                .char_indices()
                .find(|&(_, c)| {
                    depth += match c {
                        '{' => 1,
                        '}' => -1,
                        _ => 0,
                    };
                    depth == 0
                })
                .map_or(group.len(), |(j, _)| j);
            words(&group[..end]).any(|w| w == name)
        } else {
            words(after).next() == Some(name)
        }
    })
}

fn words(text: &str) -> impl Iterator<Item = &str> {
    text.split(|c: char| !(c.is_alphanumeric() || c == '_'))
        .filter(|w| w.starts_with(|c: char| c.is_alphabetic() || c == '_'))
}

/// The identifiers of `text` that a `::` follows: the modules (and types)
/// a path goes through.
fn module_paths(text: &str) -> impl Iterator<Item = &str> {
    text.match_indices("::").filter_map(|(i, _)| {
        let before = &text[..i];
        let start = before
            .rfind(|c: char| !(c.is_alphanumeric() || c == '_'))
            .map_or(0, |j| j + 1);
        (start < i).then(|| &before[start..])
    })
}

fn collect(root: &Path, path: &Path, files: &mut Vec<(String, String)>) -> std::io::Result<()> {
    if path.is_dir() {
        let mut entries: Vec<PathBuf> = std::fs::read_dir(path)?
            .map(|e| e.map(|e| e.path()))
            .collect::<Result<_, _>>()?;
        entries.sort();
        for entry in entries {
            collect(root, &entry, files)?;
        }
    } else if path.extension().is_some_and(|e| e == "rs") {
        let relative = path.strip_prefix(root).unwrap_or(path);
        let name = relative
            .components()
            .map(|c| c.as_os_str().to_string_lossy())
            .collect::<Vec<_>>()
            .join("/");
        files.push((name, std::fs::read_to_string(path)?));
    } else if !path.exists() {
        return Err(std::io::Error::new(
            std::io::ErrorKind::NotFound,
            format!("{}: no such source", path.display()),
        ));
    }
    Ok(())
}

/// One generated block of a document.
#[derive(Debug, Clone, PartialEq, Eq)]
pub struct Block {
    /// Its name, `desk-tune` in `<!-- report:desk-tune begin … -->`.
    pub name: String,
    /// The fingerprint of the sources it was written from.
    pub sources: String,
    /// Its text between the two markers, without them.
    pub body: String,
}

/// The begin marker of block `name` written from sources `fingerprint`.
pub fn begin_marker(name: &str, fingerprint: &str) -> String {
    format!("<!-- report:{name} begin sources {fingerprint} -->")
}

/// The end marker of block `name`.
pub fn end_marker(name: &str) -> String {
    format!("<!-- report:{name} end -->")
}

/// Where a block lies in a document: the start of its begin marker and of
/// its end marker.
struct Span {
    block: Block,
    begin: usize,
    body_end: usize,
}

fn spans(doc: &str) -> Result<Vec<Span>, String> {
    const OPEN: &str = "<!-- report:";
    let mut spans = Vec::new();
    let mut at = 0;
    while let Some(found) = doc[at..].find(OPEN) {
        let begin = at + found;
        let close = doc[begin..]
            .find("-->")
            .map(|i| begin + i + 3)
            .ok_or_else(|| format!("an unclosed marker at byte {begin}"))?;
        let marker = &doc[begin + OPEN.len()..close - 3];
        let words: Vec<&str> = marker.split_whitespace().collect();
        let (name, sources) = match words.as_slice() {
            [name, "begin", "sources", hex] => (name.to_string(), hex.to_string()),
            _ => {
                return Err(format!(
                    "'{}' is not a block's begin marker",
                    &doc[begin..close]
                ));
            }
        };
        let body_start = doc[close..].find('\n').map_or(close, |i| close + i + 1);
        let end_text = end_marker(&name);
        let body_end = doc[body_start..]
            .find(&end_text)
            .map(|i| body_start + i)
            .ok_or_else(|| format!("block '{name}' has no end marker"))?;
        if doc[body_start..body_end].contains(OPEN) {
            return Err(format!("block '{name}' holds another marker"));
        }
        let end = body_end + end_text.len();
        spans.push(Span {
            block: Block {
                name,
                sources,
                body: doc[body_start..body_end].to_string(),
            },
            begin,
            body_end,
        });
        at = end;
    }
    Ok(spans)
}

/// Every generated block of `doc`, in order.
///
/// # Errors
///
/// A marker that is not closed, a begin marker without its end, or a
/// marker inside a block.
pub fn blocks(doc: &str) -> Result<Vec<Block>, String> {
    Ok(spans(doc)?.into_iter().map(|s| s.block).collect())
}

/// `doc` with block `name`'s body replaced by `body` (which should end with
/// a newline) and its fingerprint by `fingerprint`; the text outside the
/// block is left as it is.
///
/// # Errors
///
/// As [`blocks`], or `doc` has no block `name`.
pub fn replace_block(
    doc: &str,
    name: &str,
    body: &str,
    fingerprint: &str,
) -> Result<String, String> {
    let spans = spans(doc)?;
    let span = spans.iter().find(|s| s.block.name == name).ok_or_else(|| {
        format!(
            "no block '{name}' (its markers: {})",
            begin_marker(name, "…")
        )
    })?;
    let mut out = String::with_capacity(doc.len() + body.len());
    out.push_str(&doc[..span.begin]);
    let _ = writeln!(out, "{}", begin_marker(name, fingerprint));
    out.push_str(body);
    out.push_str(&doc[span.body_end..]);
    Ok(out)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn files(text: &str) -> Vec<(String, String)> {
        vec![("src/a.rs".into(), text.into())]
    }

    #[test]
    fn comments_and_whitespace_do_not_count_and_code_does() {
        let base = fingerprint_of(&files("fn f() -> u32 {\n    1\n}\n"));
        let commented = "//! A module.\n/// What f is.\nfn f()   -> u32 {\n\n        1 // one\n}\n";
        assert_ne!(
            base,
            fingerprint_of(&files(commented)),
            "a trailing comment is code's line"
        );
        let doc_only = "//! A module.\n/// What f is, and why.\nfn f()   -> u32 {\n\n\t1\n}\n";
        assert_eq!(base, fingerprint_of(&files(doc_only)));
        assert_ne!(base, fingerprint_of(&files("fn f() -> u32 {\n    2\n}\n")));
        let renamed = vec![(
            "src/b.rs".to_string(),
            "fn f() -> u32 {\n    1\n}\n".to_string(),
        )];
        assert_ne!(base, fingerprint_of(&renamed), "the path counts");
    }

    #[test]
    fn a_block_is_replaced_and_the_prose_kept() {
        let doc = format!(
            "# T\n\nprose\n{}\nold\n{}\nmore prose\n",
            begin_marker("x", "0000000000000000"),
            end_marker("x")
        );
        let b = blocks(&doc).unwrap();
        assert_eq!(b.len(), 1);
        assert_eq!((b[0].name.as_str(), b[0].body.as_str()), ("x", "old\n"));
        let new = replace_block(&doc, "x", "new\n", "00000000000000ff").unwrap();
        assert_eq!(
            new,
            format!(
                "# T\n\nprose\n{}\nnew\n{}\nmore prose\n",
                begin_marker("x", "00000000000000ff"),
                end_marker("x")
            )
        );
        assert!(
            replace_block(&doc, "y", "", "")
                .unwrap_err()
                .contains("no block 'y'")
        );
        let unended = format!("{}\nold\n", begin_marker("x", "0"));
        assert!(blocks(&unended).unwrap_err().contains("no end marker"));
    }
}
