//! The viewer guide's key table (`docs/viewer.md`) is the one the viewer uses.

#[test]
fn guide_key_table_is_the_viewer_table() {
    let guide = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/viewer.md"))
        .expect("docs/viewer.md");
    let start = guide
        .find("<!-- keys:start -->\n")
        .expect("keys:start marker")
        + "<!-- keys:start -->\n".len();
    let end = guide.find("<!-- keys:end -->").expect("keys:end marker");
    assert_eq!(
        &guide[start..end],
        lueur::cli::key_table_markdown(),
        "the key table of docs/viewer.md is stale: paste the output of `cargo run --example viewer -- --help-keys`"
    );
}
