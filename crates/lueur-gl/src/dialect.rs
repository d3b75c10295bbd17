//! The two dialects lueur's one set of shader files is compiled as: GLSL
//! 4.10 on a desktop OpenGL 4.1 core context or newer, GLSL ES 3.00 on
//! WebGL2 (or an OpenGL ES 3.0 context). The files carry neither a
//! version line nor precision qualifiers: the program builder writes the
//! dialect's preamble before them. What ES 3.00 lacks is kept out of the
//! shared files instead of being patched in: the varyings are plain
//! variables rather than interface blocks (`attribs.glsl`), integer
//! varyings would be `flat`, and the tessellation stages, which ES 3.00
//! does not have, are only built on desktop contexts.

use glow::HasContext;

/// A GLSL dialect.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub enum Dialect {
    /// GLSL 4.10 core: every desktop context lueur accepts (OpenGL 4.1
    /// core or newer), macOS's included.
    #[default]
    Glsl410,
    /// GLSL ES 3.00: WebGL2 and OpenGL ES 3.0.
    Essl300,
}

impl Dialect {
    /// The dialect of the current context: ES on an embedded one.
    pub fn of(gl: &glow::Context) -> Self {
        if gl.version().is_embedded {
            Self::Essl300
        } else {
            Self::Glsl410
        }
    }

    /// What follows `#version`.
    pub fn version(self) -> &'static str {
        match self {
            Self::Glsl410 => "410 core",
            Self::Essl300 => "300 es",
        }
    }

    /// The lines written after the version line, before the defines.
    ///
    /// ES has no default float precision in fragment shaders, and gives
    /// samplers `lowp`: everything is `highp`, so that the heightmap's
    /// floats, the lighting and the uniform blocks (whose precision must
    /// agree between stages) are computed as on the desktop.
    pub fn preamble(self) -> &'static str {
        match self {
            Self::Glsl410 => "",
            Self::Essl300 => {
                "precision highp float;\nprecision highp int;\nprecision highp sampler2D;\n"
            }
        }
    }

    /// Whether programs may have tessellation stages.
    pub fn has_tessellation(self) -> bool {
        self == Self::Glsl410
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn each_dialect_names_its_version_and_es_sets_every_precision() {
        assert_eq!(Dialect::Glsl410.version(), "410 core");
        assert_eq!(Dialect::Essl300.version(), "300 es");
        assert!(Dialect::Glsl410.preamble().is_empty());
        let es = Dialect::Essl300.preamble();
        for kind in ["float", "int", "sampler2D"] {
            assert!(es.contains(&format!("precision highp {kind};")), "{kind}");
        }
        assert!(Dialect::Glsl410.has_tessellation() && !Dialect::Essl300.has_tessellation());
    }
}
