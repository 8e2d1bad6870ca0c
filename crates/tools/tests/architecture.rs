//! ARCHITECTURE.md agrees with the tree: every path it names exists, and it
//! names every crate and every top-level folder.
//!
//! A path is a word in backticks without spaces that has a `/` or ends in a
//! file extension (`src/frame.rs`, `crates/tools/`, `Cargo.toml`); the
//! folders that the build writes and git ignores (`pkg/`, `dist/`,
//! `target/`, `node_modules/`) may be named without existing.

use std::path::Path;
use std::process::Command;

/// Built, not kept: named in ARCHITECTURE.md, absent from a clean clone.
const BUILT: [&str; 4] = ["pkg/", "dist/", "target/", "node_modules/"];

/// The extensions a path without a `/` may end in.
const EXTENSIONS: [&str; 12] = [
    ".rs", ".js", ".mjs", ".ts", ".toml", ".json", ".md", ".html", ".css", ".lock", ".png", ".txt",
];

fn root() -> &'static Path {
    Path::new(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
}

/// Every word in backticks in `doc`.
fn quoted(doc: &str) -> Vec<&str> {
    doc.split('`').skip(1).step_by(2).collect()
}

/// Whether a quoted word names a path.
fn is_path(word: &str) -> bool {
    let plain = !word.is_empty()
        && !word.contains(char::is_whitespace)
        && ![":", "(", "'", "\"", "=", "<", "*", "{", "@", "#", "…"]
            .iter()
            .any(|c| word.contains(c));
    plain
        && (word.contains('/')
            || (!word.starts_with('.') && EXTENSIONS.iter().any(|e| word.ends_with(e))))
}

/// The paths `doc` names that do not exist under `root`. A file name
/// without a `/` is looked for at the root and in the folders named before
/// it on the same line (`src/pointer/` … `dwell.rs`).
fn missing_paths(doc: &str, root: &Path) -> Vec<String> {
    let mut missing = Vec::new();
    for line in doc.lines() {
        let mut folders: Vec<&str> = vec![""];
        for word in quoted(line).into_iter().filter(|w| is_path(w)) {
            if BUILT.iter().any(|b| word.starts_with(b)) {
                continue;
            }
            let found = if word.contains('/') {
                root.join(word).exists()
            } else {
                folders.iter().any(|f| root.join(f).join(word).exists())
            };
            if !found {
                missing.push(word.to_string());
            }
            if word.ends_with('/') {
                folders.push(word);
            }
        }
    }
    missing
}

/// Whether `doc` names the folder `dir` (`dir/`, or a path inside it).
fn names_folder(doc: &str, dir: &str) -> bool {
    let with_slash = format!("{dir}/");
    quoted(doc)
        .into_iter()
        .filter(|w| is_path(w))
        .any(|w| w == dir || w.starts_with(&with_slash))
}

/// The top-level folders of the repository as git has them (or, without
/// git, as the file system has them, less git's and the build's).
fn top_level_folders(root: &Path) -> Vec<String> {
    let listed = Command::new("git")
        .args(["ls-files"])
        .current_dir(root)
        .output()
        .ok()
        .filter(|o| o.status.success());
    let mut dirs: Vec<String> = match listed {
        Some(out) => String::from_utf8_lossy(&out.stdout)
            .lines()
            .filter_map(|l| l.split_once('/').map(|(d, _)| d.to_string()))
            .collect(),
        None => std::fs::read_dir(root)
            .unwrap()
            .filter_map(|e| e.ok())
            .filter(|e| e.path().is_dir())
            .map(|e| e.file_name().to_string_lossy().into_owned())
            .filter(|d| d != ".git" && !BUILT.contains(&format!("{d}/").as_str()))
            .collect(),
    };
    dirs.sort();
    dirs.dedup();
    dirs
}

/// Each crate as (its folder, its package name): the root's and those in
/// `crates/`.
fn crates(root: &Path) -> Vec<(String, String)> {
    let name_of = |manifest: &Path| -> String {
        let text = std::fs::read_to_string(manifest).unwrap();
        let package = &text[text.find("[package]").expect("a [package]")..];
        let line = package
            .lines()
            .find(|l| l.trim_start().starts_with("name"))
            .expect("a package name");
        line.split('"').nth(1).expect("a quoted name").to_string()
    };
    let mut all = vec![("src".to_string(), name_of(&root.join("Cargo.toml")))];
    let mut dirs: Vec<_> = std::fs::read_dir(root.join("crates"))
        .unwrap()
        .filter_map(|e| e.ok())
        .filter(|e| e.path().join("Cargo.toml").exists())
        .map(|e| e.file_name().to_string_lossy().into_owned())
        .collect();
    dirs.sort();
    for d in dirs {
        let manifest = root.join("crates").join(&d).join("Cargo.toml");
        all.push((format!("crates/{d}"), name_of(&manifest)));
    }
    all
}

fn architecture() -> String {
    std::fs::read_to_string(root().join("ARCHITECTURE.md")).unwrap()
}

#[test]
fn every_path_it_names_exists() {
    let missing = missing_paths(&architecture(), root());
    assert!(
        missing.is_empty(),
        "ARCHITECTURE.md names paths that do not exist: {missing:?}"
    );
}

#[test]
fn it_names_every_crate_and_top_level_folder() {
    let doc = architecture();
    let words = quoted(&doc);
    for (folder, package) in crates(root()) {
        assert!(
            names_folder(&doc, &folder),
            "ARCHITECTURE.md does not name `{folder}/`"
        );
        assert!(
            words.contains(&package.as_str()),
            "ARCHITECTURE.md does not name the crate `{package}`"
        );
    }
    let folders = top_level_folders(root());
    assert!(
        folders.iter().any(|d| d == "src"),
        "no folders found: {folders:?}"
    );
    for dir in folders {
        assert!(
            names_folder(&doc, &dir),
            "ARCHITECTURE.md does not name the folder `{dir}/`"
        );
    }
}

#[test]
fn a_wrong_path_is_found() {
    let doc = "`src/frame.rs` and `src/no_such_file.rs`, `crates/nope/`, `npm test`, \
               `Tracker::track`, `pkg/finger_mouse_bg.wasm`\n`src/pointer/`: `dwell.rs`, `nope.rs`\n\
               `dwell.rs` alone";
    assert_eq!(
        missing_paths(doc, root()),
        ["src/no_such_file.rs", "crates/nope/", "nope.rs", "dwell.rs"]
    );
    assert!(!names_folder(doc, "www"));
    assert!(names_folder(doc, "src"));
}
