//! `docs/results.md`'s generated tables: each is there, and none is older
//! than the code that makes its figures (`finger-mouse report` writes them
//! with the fingerprint of that code, [`finger_mouse_tools::report`]).

use finger_mouse_tools::report::{
    NOT_SOURCES, SECTIONS, begin_marker, blocks, end_marker, fingerprint, repository_root,
    source_files, unfingerprinted_reach,
};
use std::process::Command;

fn results() -> String {
    let path = repository_root().join("docs/results.md");
    std::fs::read_to_string(&path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

#[test]
fn every_table_the_command_writes_has_its_block_in_order() {
    let doc = results();
    let found: Vec<String> = blocks(&doc).unwrap().into_iter().map(|b| b.name).collect();
    let expected: Vec<&str> = SECTIONS.iter().map(|s| s.name).collect();
    assert_eq!(found, expected, "docs/results.md's generated blocks");
    for b in blocks(&doc).unwrap() {
        assert!(b.body.contains("| "), "block {} holds no table", b.name);
    }
}

#[test]
fn the_tables_are_as_new_as_the_code_that_makes_them() {
    let doc = results();
    let root = repository_root();
    let mut stale = Vec::new();
    for b in blocks(&doc).unwrap() {
        let section = SECTIONS.iter().find(|s| s.name == b.name).unwrap();
        let now = fingerprint(&root, section).unwrap();
        if b.sources != now {
            stale.push((b.name, b.sources, now));
        }
    }
    let names: Vec<&str> = stale.iter().map(|s| s.0.as_str()).collect();
    let detail: Vec<String> = stale
        .iter()
        .map(|(name, then, now)| format!("{name} (written from sources {then}, now {now})"))
        .collect();
    assert!(
        stale.is_empty(),
        "docs/results.md: the tables {} are older than the code that makes their figures. \
         Run `cargo run --release -- report --only {}` to regenerate them \
         (`finger-mouse report --help`).",
        detail.join(", "),
        names.join(",")
    );
}

/// A fingerprint that misses code its figures depend on would let that
/// code change them unseen: no fingerprinted file names a module left out
/// of it, or a name only a left-out module gives.
#[test]
fn every_fingerprint_covers_what_its_figures_use() {
    let root = repository_root();
    for section in &SECTIONS {
        let reach = unfingerprinted_reach(&root, section).unwrap();
        assert!(
            reach.is_empty(),
            "table {}: its fingerprinted code reaches code it does not fingerprint:\n{}",
            section.name,
            reach.join("\n")
        );
    }
}

/// `finger-mouse report --only pointer --seeds 1 --file F` on a document
/// of prose and two blocks: the pointer's block gets a table and the
/// sources' fingerprint, the other block and the prose stay byte for byte,
/// a second run writes the same bytes (no clock figure), and a file without
/// the block is refused, naming it, with nothing written.
#[test]
fn the_command_writes_its_block_and_leaves_the_rest() {
    let dir = std::path::PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("report");
    std::fs::create_dir_all(&dir).unwrap();
    let file = dir.join("results.md");
    let doc = format!(
        "# Prose\n\nkept as it is\n\n{}\nold table\n{}\n\nbetween\n{}\nnot asked for\n{}\nend\n",
        begin_marker("pointer", "0000000000000000"),
        end_marker("pointer"),
        begin_marker("named", "0000000000000000"),
        end_marker("named"),
    );
    std::fs::write(&file, &doc).unwrap();
    let run = || {
        let out = Command::new(env!("CARGO_BIN_EXE_finger-mouse"))
            .args(["report", "--only", "pointer", "--seeds", "1", "--file"])
            .arg(&file)
            .output()
            .unwrap();
        assert!(
            out.status.success(),
            "{}",
            String::from_utf8_lossy(&out.stderr)
        );
        std::fs::read_to_string(&file).unwrap()
    };
    let first = run();
    let b = blocks(&first).unwrap();
    let pointer = SECTIONS.iter().find(|s| s.name == "pointer").unwrap();
    let now = fingerprint(&repository_root(), pointer).unwrap();
    assert_eq!(
        (b[0].name.as_str(), b[0].sources.as_str()),
        ("pointer", now.as_str())
    );
    assert!(
        b[0].body
            .contains("### report side, held out: targets, osu, seeds 101–101"),
        "{}",
        b[0].body
    );
    assert!(!b[0].body.contains("old table"));
    assert_eq!(b[1].body, "not asked for\n");
    assert_eq!(b[1].sources, "0000000000000000");
    let outside = |d: &str| {
        let start = d.find("<!-- report:pointer begin").unwrap();
        let end = d.find("<!-- report:pointer end -->").unwrap();
        format!("{}{}", &d[..start], &d[end..])
    };
    assert_eq!(outside(&first), outside(&doc));
    assert_eq!(run(), first, "a second run wrote other bytes");

    let other = dir.join("no-block.md");
    std::fs::write(&other, "prose only\n").unwrap();
    let out = Command::new(env!("CARGO_BIN_EXE_finger-mouse"))
        .args(["report", "--only", "pointer", "--file"])
        .arg(&other)
        .output()
        .unwrap();
    assert_eq!(out.status.code(), Some(1));
    assert!(String::from_utf8_lossy(&out.stderr).contains("no block 'pointer'"));
    assert_eq!(std::fs::read_to_string(&other).unwrap(), "prose only\n");
}

/// What is left out of the sources exists, lies under some table's
/// sources, and is left out; a tracking table does not read the pointer.
#[test]
fn what_makes_no_figure_is_left_out_of_the_sources() {
    let root = repository_root();
    for f in NOT_SOURCES {
        assert!(root.join(f).is_file(), "{f}: no such file");
        assert!(
            SECTIONS.iter().any(|s| s
                .sources
                .iter()
                .any(|g| g.iter().any(|src| f.starts_with(src)))),
            "{f} is not under any table's sources"
        );
    }
    for section in &SECTIONS {
        let files = source_files(&root, section.sources).unwrap();
        for f in NOT_SOURCES {
            assert!(
                files.iter().all(|(name, _)| name != f),
                "{f} is fingerprinted for {}",
                section.name
            );
        }
        assert!(
            files
                .iter()
                .any(|(name, _)| name == "src/tracking/marker_finder.rs")
        );
        let reads_pointer = files
            .iter()
            .any(|(name, _)| name == "src/pointer/pointer.rs");
        assert_eq!(
            reads_pointer,
            ["pointer", "gestures-tune", "gestures-seen"].contains(&section.name),
            "{}",
            section.name
        );
    }
}
