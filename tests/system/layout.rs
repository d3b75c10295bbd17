//! The four uniform blocks: every member's Rust offset equals the
//! driver's `UNIFORM_OFFSET`, each block's size equals
//! `UNIFORM_BLOCK_DATA_SIZE`, for the TP's 3 lights and for 1 and 8.

use lueur_core::gpu::{expected_block_sizes, expected_offsets};

use crate::support::{context, tp_app};

#[test]
fn rust_offsets_match_the_driver() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    for lights in [1, 3, 8] {
        let expected = expected_offsets(lights);
        let names: Vec<&str> = expected.iter().map(|(_, n, _)| *n).collect();
        let offsets = app
            .renderer
            .uniform_offsets(lights, &names)
            .expect("the main program builds");
        for ((_, name, rust), driver) in expected.iter().zip(offsets) {
            let driver = driver.unwrap_or_else(|| panic!("{name} is not an active uniform"));
            assert_eq!(driver as usize, *rust, "{name} with {lights} lights");
        }
        let sizes = app.renderer.block_sizes(lights).expect("block sizes");
        let got = [
            ("LightSourceParameters", sizes.light_source),
            ("MaterialParameters", sizes.material),
            ("LightModelParameters", sizes.light_model),
            ("varsUnif", sizes.vars),
        ];
        for ((name, want), (_, have)) in expected_block_sizes(lights).iter().zip(got) {
            assert_eq!(have, *want, "{name} size with {lights} lights");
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
fn every_frame_uploads_the_full_blocks_in_one_write_per_buffer() {
    let ctx = context();
    let mut app = tp_app(&ctx);
    let _ = crate::support::render_rgba8(&mut app, 32, 32);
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
    assert_eq!(stats.uniform_writes, 3);
}
