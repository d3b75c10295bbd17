//! No OpenGL entry point newer than 4.1 in lueur's Rust sources. A Mesa
//! driver forced down to 4.1 may still hand out newer functions, so the
//! run on such a context cannot catch one; this reads the sources
//! instead, and fails with the file and line of each call found.
//!
//! The list is every glow 0.17 method whose GL function came into core
//! after OpenGL 4.1 (the Khronos registry's `gl.xml`), plus the two that
//! call extensions only. No GL context is made.

use std::path::{Path, PathBuf};

/// glow methods that need more than OpenGL 4.1 core, by the version
/// that brought them.
const NEWER_THAN_4_1: &[(&str, &[&str])] = &[
    (
        "4.2",
        &[
            "bind_image_texture",
            "draw_arrays_instanced_base_instance",
            "draw_elements_instanced_base_vertex_base_instance",
            "get_internal_format_i32_slice",
            "memory_barrier",
            "tex_storage_1d",
            "tex_storage_2d",
            "tex_storage_3d",
        ],
    ),
    (
        "4.3",
        &[
            "bind_vertex_buffer",
            "copy_image_sub_data",
            "debug_message_callback",
            "debug_message_control",
            "debug_message_insert",
            "dispatch_compute",
            "dispatch_compute_indirect",
            "get_debug_message_log",
            "get_framebuffer_parameter_i32",
            "get_object_label",
            "get_object_ptr_label",
            "get_program_resource_i32",
            "get_shader_storage_block_index",
            "invalidate_buffer_sub_data",
            "invalidate_framebuffer",
            "invalidate_sub_framebuffer",
            "object_label",
            "object_ptr_label",
            "pop_debug_group",
            "push_debug_group",
            "shader_storage_block_binding",
            "tex_storage_2d_multisample",
            "vertex_attrib_binding",
            "vertex_attrib_format_f32",
            "vertex_attrib_format_f64",
            "vertex_attrib_format_i32",
            "vertex_binding_divisor",
        ],
    ),
    ("4.4", &["buffer_storage"]),
    (
        "4.5",
        &[
            "bind_texture_unit",
            "blit_named_framebuffer",
            "check_named_framebuffer_status",
            "clear_named_framebuffer_depth_stencil",
            "clear_named_framebuffer_f32_slice",
            "clear_named_framebuffer_i32_slice",
            "clear_named_framebuffer_u32_slice",
            "create_named_buffer",
            "create_named_framebuffer",
            "create_named_texture",
            "create_named_vertex_array",
            "enable_vertex_array_attrib",
            "generate_texture_mipmap",
            "get_named_framebuffer_attachment_parameter_i32",
            "get_named_framebuffer_parameter_i32",
            "get_texture_level_parameter_f32",
            "get_texture_level_parameter_i32",
            "memory_barrier_by_region",
            "named_buffer_data_size",
            "named_buffer_data_u8_slice",
            "named_buffer_storage",
            "named_buffer_sub_data_u8_slice",
            "named_framebuffer_draw_buffer",
            "named_framebuffer_draw_buffers",
            "named_framebuffer_read_buffer",
            "named_framebuffer_renderbuffer",
            "named_framebuffer_texture",
            "named_framebuffer_texture_layer",
            "texture_parameter_i32",
            "texture_storage_2d",
            "texture_storage_3d",
            "texture_sub_image_2d",
            "texture_sub_image_3d",
            "vertex_array_attrib_binding_f32",
            "vertex_array_attrib_format_f32",
            "vertex_array_attrib_format_f64",
            "vertex_array_attrib_format_i32",
            "vertex_array_element_buffer",
            "vertex_array_vertex_buffer",
        ],
    ),
    (
        "an extension",
        &[
            "framebuffer_texture_2d_multisample",
            "max_shader_compiler_threads",
        ],
    ),
];

/// The folders, from the workspace root, whose Rust files run on a context.
const SCANNED: &[&str] = &["crates", "src", "tests", "examples", "benches"];

fn workspace_root() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR"))
        .ancestors()
        .nth(2)
        .expect("crates/lueur-gl sits two folders below the workspace")
        .to_path_buf()
}

fn rust_files(dir: &Path, out: &mut Vec<PathBuf>) {
    let Ok(entries) = std::fs::read_dir(dir) else {
        return;
    };
    for path in entries.filter_map(|e| e.ok().map(|e| e.path())) {
        if path.is_dir() && path.file_name().is_some_and(|n| n != "target") {
            rust_files(&path, out);
        } else if path.extension().is_some_and(|e| e == "rs") {
            out.push(path);
        }
    }
}

/// Calls of `method` in `line`: `.method(` or `::method(`, whole name.
fn calls(line: &str, method: &str) -> bool {
    line.match_indices(method).any(|(at, _)| {
        let before = &line[..at];
        let after = &line[at + method.len()..];
        (before.ends_with('.') || before.ends_with("::")) && after.starts_with('(')
    })
}

#[test]
fn no_source_calls_a_gl_function_newer_than_4_1() {
    let root = workspace_root();
    let mut files = Vec::new();
    for dir in SCANNED {
        rust_files(&root.join(dir), &mut files);
    }
    assert!(
        files
            .iter()
            .any(|f| f.ends_with("crates/lueur-gl/src/shader/mod.rs")),
        "the scan did not reach lueur-gl's sources under {}",
        root.display()
    );
    // This file names the methods in its own examples.
    let this = root.join(file!());
    let mut found = Vec::new();
    for file in files.iter().filter(|f| **f != this) {
        let text = std::fs::read_to_string(file).expect("a readable source file");
        for (i, line) in text.lines().enumerate() {
            let code = line.split("//").next().unwrap_or_default();
            for (version, methods) in NEWER_THAN_4_1 {
                for m in methods.iter().filter(|m| calls(code, m)) {
                    found.push(format!(
                        "{}:{}: `{m}` needs OpenGL {version}",
                        file.strip_prefix(&root).unwrap_or(file).display(),
                        i + 1
                    ));
                }
            }
        }
    }
    assert!(found.is_empty(), "{}", found.join("\n"));
}

#[test]
fn the_scan_sees_calls_however_they_are_written() {
    assert!(calls("gl.tex_storage_2d(t, 1, f, w, h);", "tex_storage_2d"));
    assert!(calls("            .buffer_storage(", "buffer_storage"));
    assert!(calls(
        "HasContext::memory_barrier(&gl, b)",
        "memory_barrier"
    ));
    assert!(!calls("gl.tex_storage_2d_multisample(", "tex_storage_2d"));
    assert!(!calls("gl.named_buffer_storage(", "buffer_storage"));
    assert!(!calls("let tex_storage_2d = 1;", "tex_storage_2d"));
}
