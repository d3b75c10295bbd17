//! Shader sources and programs. Sources come from `shaders/` on disk (so
//! `v` and the file watcher can reload them), from the copies embedded
//! in the binary, or from wherever a front door read them (a browser
//! fetches them from its server). The files carry no `#version` line: the
//! builder writes the context's [`Dialect`] first (`#version 410 core`,
//! or `#version 300 es` and precision qualifiers), then the defines, then
//! the stage's file with each `#include "file"` expanded, with `#line`
//! directives whose source-string numbers map back to file names, so a
//! driver message names the file and the line that caused it.
//!
//! GLSL 4.10 has no `layout(binding = …)`: a program's uniform blocks and
//! samplers are bound by name after linking, from its [`Bindings`], and a
//! block or sampler the table leaves out is a link error.
//!
//! A failed compile or link returns an error and leaves every existing
//! program untouched: the caller keeps drawing with the last good one.
//!
//! [`Dialect`]: crate::Dialect

mod assembled;
mod error;
mod library;
mod program;

pub use assembled::Assembled;
pub use error::ShaderError;
pub use library::ShaderLibrary;
pub(crate) use program::compile_assembled;
pub use program::{Bindings, EXTRA_UNIFORMS, Program, ProgramSpec, Stage, build_program};

/// Declares the shader files once: their names, and their text embedded
/// in the binary.
macro_rules! shader_files {
    ($($name:literal),* $(,)?) => {
        /// Every shader file lueur uses.
        pub const SHADER_FILES: &[&str] = &[$($name),*];

        const EMBEDDED: &[(&str, &str)] =
            &[$(($name, include_str!(concat!("../../../../shaders/", $name)))),*];
    };
}

shader_files!(
    "lighting.glsl",
    "attribs.glsl",
    "texels.glsl",
    "terrain.glsl",
    "terrain_attribs.glsl",
    "main.vert",
    "main.frag",
    "depth.frag",
    "floor.frag",
    "unlit.vert",
    "unlit.frag",
    "terrain.vert",
    "terrain_grid.vert",
    "terrain.tesc",
    "terrain.tese",
    "terrain.frag",
);

/// The `#version` every stage is compiled with on a desktop context: GLSL
/// 4.10, which every desktop context lueur accepts (OpenGL 4.1 core or
/// newer) compiles, macOS's included. Nothing lueur's shaders do needs a
/// newer one. WebGL2 gets `300 es` ([`Dialect`](crate::Dialect)).
pub const GLSL_VERSION: &str = "410 core";

/// Largest shader file read, in bytes; lueur's are a few kilobytes.
pub const MAX_SHADER_FILE_BYTES: u64 = 1 << 20;
