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
//! The `sources` field is the [`fingerprint`] of the code that makes the
//! figures ([`SOURCES`]) when the block was written. A test
//! (`crates/tools/tests/report.rs`) compares every block's fingerprint with
//! the sources' as they are, and fails, naming `finger-mouse report`, when
//! they differ. Comment-only lines and whitespace do not count, so editing a
//! doc comment leaves the tables current.

use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// One generated table: its block's name (`<!-- report:NAME begin … -->`)
/// and its seeds when `finger-mouse report --seeds` is not given.
pub struct Section {
    /// The block's name.
    pub name: &'static str,
    /// Its seeds by default: a side's first so many, or the named scenes'
    /// `1..=seeds`.
    pub seeds: u64,
}

/// Every generated table, in the order `finger-mouse report` runs them and
/// `docs/results.md` shows them.
pub const SECTIONS: [Section; 10] = [
    Section {
        name: "named",
        seeds: 10,
    },
    Section {
        name: "desk-tune",
        seeds: 5,
    },
    Section {
        name: "desk-report",
        seeds: 5,
    },
    Section {
        name: "desk-seen",
        seeds: 10,
    },
    Section {
        name: "facing-report",
        seeds: 5,
    },
    Section {
        name: "pointer",
        seeds: 5,
    },
    Section {
        name: "hand-tune",
        seeds: 3,
    },
    Section {
        name: "hand-seen",
        seeds: 10,
    },
    Section {
        name: "gestures-tune",
        seeds: 5,
    },
    Section {
        name: "gestures-seen",
        seeds: 10,
    },
];

/// The files and folders (relative to the repository root) whose code makes
/// the figures: the core, the synthetic world, and the tools' evaluations
/// and table writers. Folders are read recursively, `.rs` files only.
pub const SOURCES: [&str; 10] = [
    "src",
    "crates/scenes/src",
    "crates/tools/src/eval.rs",
    "crates/tools/src/eval",
    "crates/tools/src/pointer_eval",
    "crates/tools/src/gesture_eval",
    "crates/tools/src/bin/finger-mouse/eval.rs",
    "crates/tools/src/bin/finger-mouse/eval_pointer.rs",
    "crates/tools/src/bin/finger-mouse/eval_gestures.rs",
    "crates/tools/src/bin/finger-mouse/report.rs",
];

/// The repository root, as this crate was built from it.
pub fn repository_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// A Rust file's text as the fingerprint reads it: comment-only lines
/// (`//`, `///`, `//!`) and blank lines left out, and every whitespace
/// character removed from the rest, one line of what is left per line.
pub fn normalize(text: &str) -> String {
    let mut out = String::new();
    for line in text.lines() {
        let trimmed = line.trim_start();
        if trimmed.is_empty() || trimmed.starts_with("//") {
            continue;
        }
        out.extend(line.chars().filter(|c| !c.is_whitespace()));
        out.push('\n');
    }
    out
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
    let mut sorted: Vec<&(String, String)> = files.iter().collect();
    sorted.sort_by(|a, b| a.0.cmp(&b.0));
    let mut hash = Fnv::new();
    for (path, text) in sorted {
        hash.feed(path.as_bytes());
        hash.feed(&[0]);
        hash.feed(normalize(text).as_bytes());
        hash.feed(&[0]);
    }
    format!("{:016x}", hash.0)
}

/// Files under [`SOURCES`] that make no figure of the tables: the page's
/// calibration before `init=auto` starts, which no evaluation runs.
pub const NOT_SOURCES: [&str; 1] = ["src/tracking/calibration.rs"];

/// Every `.rs` file under `SOURCES` in `root` but [`NOT_SOURCES`], as
/// `(path relative to root, with /, text)`.
///
/// # Errors
///
/// A source named in [`SOURCES`] is missing, or a file cannot be read.
pub fn source_files(root: &Path) -> std::io::Result<Vec<(String, String)>> {
    let mut files = Vec::new();
    for source in SOURCES {
        collect(root, &root.join(source), &mut files)?;
    }
    files.retain(|(name, _)| !NOT_SOURCES.contains(&name.as_str()));
    Ok(files)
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

/// The fingerprint of the sources in `root` ([`SOURCES`]).
///
/// # Errors
///
/// As [`source_files`].
pub fn fingerprint(root: &Path) -> std::io::Result<String> {
    Ok(fingerprint_of(&source_files(root)?))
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
