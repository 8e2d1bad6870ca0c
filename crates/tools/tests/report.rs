//! `docs/results.md`'s generated tables: each is there, and none is older
//! than the code that makes its figures (`finger-mouse report` writes them
//! with the fingerprint of that code, [`finger_mouse_tools::report`]).

use finger_mouse_tools::report::{SECTIONS, blocks, fingerprint, repository_root};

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
    let now = fingerprint(&repository_root()).unwrap();
    let stale: Vec<String> = blocks(&doc)
        .unwrap()
        .iter()
        .filter(|b| b.sources != now)
        .map(|b| format!("{} (written from sources {})", b.name, b.sources))
        .collect();
    assert!(
        stale.is_empty(),
        "docs/results.md: the tables {} are older than the code that makes their figures \
         (sources now {now}). \
         Run `cargo run --release -- report` to regenerate them (`--only NAME,…` for some; \
         `finger-mouse report --help`).",
        stale.join(", ")
    );
}
