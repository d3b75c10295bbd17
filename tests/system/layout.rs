//! The four uniform blocks: every member the shaders declare is in the
//! Rust table, every member's Rust offset equals the driver's
//! `UNIFORM_OFFSET`, each block's size equals `UNIFORM_BLOCK_DATA_SIZE`,
//! for the TP's 3 lights and for 1 and 8; and a frame uploads the blocks
//! whole.

use lueur_core::gpu::std140_blocks;

use crate::support::{context, press, render_rgba8, tp_app};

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
fn each_frame_uploads_every_block_whose_data_changed_and_no_other() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let sizes = app.renderer.block_sizes(3).expect("block sizes");
    let frame = |app: &mut lueur::App, what: &str| {
        let _ = render_rgba8(app, 32, 32);
        let stats = app.renderer.stats();
        println!(
            "{what}: {} bytes in {} writes",
            stats.uniform_bytes, stats.uniform_writes
        );
        (stats.uniform_bytes, stats.uniform_writes)
    };
    // The first frame: LightSource and LightModel whole, and the buffer of
    // the draws' FrontMaterial and varsUnif, at least one draw's.
    let (bytes, writes) = frame(&mut app, "first");
    let least = sizes.light_source + sizes.light_model + sizes.material + sizes.vars;
    assert!(
        bytes >= least,
        "{bytes} bytes written, the blocks need {least}"
    );
    assert_eq!(writes, 3, "the first frame's writes");
    // The same frame again: nothing changed, nothing is written.
    assert_eq!(frame(&mut app, "unchanged"), (0, 0), "an unchanged frame");
    // Time turns the lights and the model: LightSource alone (the model's
    // matrix is a uniform of its own, in no block).
    press(&mut app, "space");
    app.step(0.5);
    press(&mut app, "space");
    assert_eq!(
        frame(&mut app, "turned"),
        (sizes.light_source, 1),
        "the lights turned"
    );
    // A shininess key changes one material: the draws' buffer alone.
    press(&mut app, "h");
    let (bytes, writes) = frame(&mut app, "shininess");
    assert_eq!(writes, 1, "a material changed");
    assert!(bytes >= sizes.material, "{bytes} bytes for a material");
    // `r` flips a varsUnif switch (utiliseBlinn): the draws' buffer alone.
    press(&mut app, "r");
    let (bytes, writes) = frame(&mut app, "blinn");
    assert_eq!(writes, 1, "a switch changed");
    assert!(bytes >= sizes.vars, "{bytes} bytes for a switch");
    // And nothing again.
    assert_eq!(frame(&mut app, "unchanged"), (0, 0), "an unchanged frame");
}
