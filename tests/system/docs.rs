//! The README's key table is the one the viewer uses.

#[test]
fn readme_key_table_is_the_viewer_table() {
    let readme = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/README.md"))
        .expect("README.md");
    let start = readme
        .find("<!-- keys:start -->\n")
        .expect("keys:start marker")
        + "<!-- keys:start -->\n".len();
    let end = readme.find("<!-- keys:end -->").expect("keys:end marker");
    assert_eq!(
        &readme[start..end],
        lueur::cli::key_table_markdown(),
        "the README's key table is stale: paste the output of `cargo run --example viewer -- --help-keys`"
    );
}
