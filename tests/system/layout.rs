//! The four uniform blocks: every member the shaders declare is in the
//! Rust table, every member's Rust offset equals the driver's
//! `UNIFORM_OFFSET`, each block's size equals `UNIFORM_BLOCK_DATA_SIZE`,
//! for the TP's 3 lights and for 1 and 8; and a frame uploads the blocks
//! whole.

use lueur_core::gpu::std140_blocks;

use crate::support::{context, render_rgba8, tp_app};

/// The member names of each `uniform NAME { … }` block of the lighting
/// shader, in order, without array sizes.
fn shader_blocks() -> Vec<(String, Vec<String>)> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/shaders/lighting.glsl");
    let src = std::fs::read_to_string(path).expect("shaders/lighting.glsl");
    let mut blocks = Vec::new();
    let mut lines = src
        .lines()
        .map(|l| l.split("//").next().unwrap_or("").trim());
    while let Some(line) = lines.next() {
        let Some(name) = line.split_once(" uniform ").map(|(_, n)| n.trim()) else {
            continue;
        };
        assert_eq!(lines.next(), Some("{"), "{name}: the block opens");
        let members = lines
            .by_ref()
            .take_while(|l| !l.starts_with('}'))
            .filter(|l| !l.is_empty())
            .map(|l| {
                let decl = l.trim_end_matches(';');
                let var = decl.split_whitespace().last().expect("a member name");
                var.split('[').next().unwrap_or(var).to_string()
            })
            .collect();
        blocks.push((name.to_string(), members));
    }
    blocks
}

#[test]
fn the_rust_table_lists_every_member_the_shader_declares() {
    let shader = shader_blocks();
    let rust = std140_blocks(3);
    let names: Vec<&str> = shader.iter().map(|(n, _)| n.as_str()).collect();
    assert_eq!(
        names,
        rust.iter().map(|b| b.name).collect::<Vec<_>>(),
        "the blocks of shaders/lighting.glsl"
    );
    for ((block, members), layout) in shader.iter().zip(&rust) {
        let listed: Vec<String> = layout
            .members
            .iter()
            .map(|m| {
                let bare = m.glsl.rsplit('.').next().unwrap_or(m.glsl);
                bare.trim_end_matches("[0]").to_string()
            })
            .collect();
        assert_eq!(&listed, members, "members of {block}");
    }
}

#[test]
fn rust_offsets_match_the_driver() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    for lights in [1, 3, 8] {
        let blocks = std140_blocks(lights);
        let sizes = app.renderer.block_sizes(lights).expect("block sizes");
        let driver_sizes = [
            sizes.light_source,
            sizes.material,
            sizes.light_model,
            sizes.vars,
        ];
        for (block, driver_size) in blocks.iter().zip(driver_sizes) {
            let names: Vec<&str> = block.members.iter().map(|m| m.glsl).collect();
            let offsets = app
                .renderer
                .uniform_offsets(lights, &names)
                .expect("the main program builds");
            for (member, driver) in block.members.iter().zip(offsets) {
                let name = member.glsl;
                let driver = driver.unwrap_or_else(|| panic!("{name} is not an active uniform"));
                assert_eq!(
                    driver as usize, member.offset,
                    "{name} with {lights} lights"
                );
            }
            assert_eq!(
                driver_size, block.size,
                "{} size with {lights} lights",
                block.name
            );
        }
    }
}

#[test]
fn tp_block_sizes_are_the_full_std140_sizes() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let s = app.renderer.block_sizes(3).expect("block sizes");
    // The course skeleton uploads 260/68/20 bytes of these 272/80/32-byte blocks.
    assert_eq!(
        (s.light_source, s.material, s.light_model, s.vars),
        (272, 80, 32, 64)
    );
}

#[test]
fn every_frame_uploads_the_full_blocks() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let _ = render_rgba8(&mut app, 32, 32);
    let stats = app.renderer.stats();
    let sizes = app.renderer.block_sizes(3).expect("block sizes");
    // LightSource and LightModel whole, and at least one draw's
    // FrontMaterial and varsUnif.
    let least = sizes.light_source + sizes.light_model + sizes.material + sizes.vars;
    assert!(
        stats.uniform_bytes >= least,
        "{} bytes written, the blocks need {least}",
        stats.uniform_bytes
    );
}
