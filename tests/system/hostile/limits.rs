//! The limits page (`docs/limits.md`) states each limit the code
//! enforces, with the code's own values: a limit changed in one place and
//! not the other fails here.

use lueur_mesh::file::human_size;

fn limits_section() -> String {
    let page = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/docs/limits.md"))
        .expect("docs/limits.md");
    let start = page
        .find("<!-- limits:start -->")
        .expect("limits:start marker");
    let end = page.find("<!-- limits:end -->").expect("limits:end marker");
    page[start..end].to_string()
}

/// `n` with a comma every three digits, as the limits page writes counts.
fn grouped(n: u64) -> String {
    let digits = n.to_string();
    let mut out = String::new();
    for (i, c) in digits.chars().enumerate() {
        if i > 0 && (digits.len() - i) % 3 == 0 {
            out.push(',');
        }
        out.push(c);
    }
    out
}

#[test]
fn the_limits_page_states_each_limit_the_code_enforces() {
    let section = limits_section();
    let (lo, hi) = lueur_core::settings::limits::SHININESS;
    let (_, angle) = lueur_core::settings::limits::SPOT_ANGLE_DEG;
    let (_, exponent) = lueur_core::settings::limits::SPOT_EXPONENT;
    let side = lueur_mesh::MAX_TEXTURE_PIXELS.isqrt();
    let stated = [
        human_size(lueur_core::scene_file::MAX_SCENE_FILE_BYTES),
        human_size(lueur_mesh::MAX_OBJ_FILE_BYTES),
        human_size(lueur_mesh::MAX_MTL_FILE_BYTES),
        human_size(lueur_mesh::MAX_TEXTURE_FILE_BYTES),
        human_size(lueur_gl::MAX_SHADER_FILE_BYTES),
        format!("{} pixels a side", lueur_mesh::MAX_TEXTURE_SIDE),
        format!("{side} × {side} pixels in all"),
        format!("| {} (", lueur_core::MAX_LIGHTS),
        format!(
            "| {} |",
            grouped(lueur_core::scene_file::MAX_ENTITIES as u64)
        ),
        format!("{}; teapot", lueur_core::scene_file::MAX_SEGMENTS),
        format!("±{:e}", lueur_core::scene_file::MAX_COORDINATE),
        format!("| {:e} |", lueur_core::scene_file::MAX_TERRAIN_SIZE),
        format!("0 to {:e} seconds", lueur_core::time::MAX_STEP_SECS),
        format!("| {} |", grouped(lueur::cli::MAX_STEPS)),
        format!("{lo} to {}", grouped(hi as u64)),
        format!("0° to {angle}°, 0 to {exponent}"),
        format!("| {} s by default |", lueur::cli::DEFAULT_TIME_LIMIT_SECS),
        format!("exit status {} |", lueur::cli::TIME_LIMIT_EXIT_CODE),
        format!(
            "| A frame in a window | {} s |",
            lueur::activity::SLOW_FRAME_SECS
        ),
    ];
    for s in &stated {
        assert!(
            section.contains(s.as_str()),
            "the limits of docs/limits.md miss `{s}`:\n{section}"
        );
    }
}
