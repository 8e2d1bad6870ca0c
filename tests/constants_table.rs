//! The behaviour constants' table in `docs/method.md` is the one in
//! `src/tracking/constants.rs`: the same names, with the same values.

use std::collections::BTreeMap;

/// `NAME → value` of every `pub(crate) const NAME: T = value;` in `source`.
fn constants_in(source: &str) -> BTreeMap<String, String> {
    source
        .lines()
        .filter_map(|line| line.strip_prefix("pub(crate) const "))
        .map(|rest| {
            let (name, rest) = rest.split_once(':').expect("a typed constant");
            let (_, value) = rest.split_once('=').expect("a value");
            let value = value.trim().trim_end_matches(';').trim();
            (name.trim().to_string(), value.to_string())
        })
        .collect()
}

/// `NAME → value` of the rows `` | `NAME` | value | … `` of the section
/// `## Behaviour constants` of `doc`.
fn table_in(doc: &str) -> BTreeMap<String, String> {
    let section = doc
        .split("\n## ")
        .find(|s| s.starts_with("Behaviour constants"))
        .expect("docs/method.md has a section \"## Behaviour constants\"");
    section
        .lines()
        .filter_map(|line| {
            let cells: Vec<&str> = line.split('|').map(str::trim).collect();
            let name = cells.get(1)?.strip_prefix('`')?.strip_suffix('`')?;
            let value = cells.get(2)?;
            name.chars()
                .all(|c| c.is_ascii_uppercase() || c == '_')
                .then(|| (name.to_string(), value.to_string()))
        })
        .collect()
}

#[test]
fn the_documented_table_is_the_code_s() {
    let root = env!("CARGO_MANIFEST_DIR");
    let code = std::fs::read_to_string(format!("{root}/src/tracking/constants.rs")).unwrap();
    let doc = std::fs::read_to_string(format!("{root}/docs/method.md")).unwrap();
    let (code, doc) = (constants_in(&code), table_in(&doc));
    assert!(code.len() > 10, "{code:?}");
    for (name, value) in &code {
        assert_eq!(
            doc.get(name),
            Some(value),
            "docs/method.md's table gives {name} as {:?}, the code {value}",
            doc.get(name)
        );
    }
    for name in doc.keys() {
        assert!(
            code.contains_key(name),
            "docs/method.md's table names {name}, which src/tracking/constants.rs has not"
        );
    }
}

#[test]
fn the_parsers_read_what_they_should() {
    let code = constants_in("/// x\npub(crate) const A_B: f32 = 1.0 / 8.0;\nconst C: u8 = 1;\n");
    assert_eq!(
        code.into_iter().collect::<Vec<_>>(),
        [("A_B".into(), "1.0 / 8.0".into())]
    );
    let doc = table_in(
        "# t\n## Behaviour constants\n| name | value |\n|---|---|\n| `A_B` | 1.0 / 8.0 | why |\n## Next\n| `C` | 1 |\n",
    );
    assert_eq!(
        doc.into_iter().collect::<Vec<_>>(),
        [("A_B".into(), "1.0 / 8.0".into())]
    );
}
