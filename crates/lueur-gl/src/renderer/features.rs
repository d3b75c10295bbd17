//! The shader switches as `#define`s, and which way of reading them a
//! driver runs best. This is the one table of the switches' GLSL names:
//! each [`Switches`] field, the macro every lit shader tests, and the
//! `varsUnif` member that macro stands for in the spec's uniform-driven
//! program. Plain data and the driver's name: no GL call.

use lueur_core::render_config::ShaderMode;
use lueur_core::switches::Switches;

use crate::context::DriverInfo;

/// The macro of `jeterFonces`, which the shading pass of a two-pass draw
/// defines `false` whatever the draw's switches say.
pub(crate) const DISCARD_DARK: &str = "JETER_FONCES";

/// One switch: its macro, its uniform, and its value as GLSL text.
struct Switch {
    define: &'static str,
    uniform: &'static str,
    value: fn(&Switches) -> String,
}

/// `true`/`false`, as the shaders test a `bool` member.
fn boolean(on: bool) -> String {
    on.to_string()
}

/// `1`/`0`: the shaders test an `iTex*` member against 0.
fn numbered(on: bool) -> String {
    i32::from(on).to_string()
}

/// Every switch of `varsUnif`, in the block's order.
const SWITCHES: [Switch; 10] = [
    Switch {
        define: "TYPE_ILLUMINATION",
        uniform: "typeIllumination",
        value: |s| s.type_illumination().to_string(),
    },
    Switch {
        define: "UTILISE_BLINN",
        uniform: "utiliseBlinn",
        value: |s| boolean(s.blinn),
    },
    Switch {
        define: "UTILISE_SPOT",
        uniform: "utiliseSpot",
        value: |s| boolean(s.spot),
    },
    Switch {
        define: "UTILISE_DIRECT",
        uniform: "utiliseDirect",
        value: |s| boolean(s.direct3d),
    },
    Switch {
        define: "AFFICHE_NORMALES",
        uniform: "afficheNormales",
        value: |s| boolean(s.show_normals),
    },
    Switch {
        define: "ITEXCOUL",
        uniform: "iTexCoul",
        value: |s| numbered(s.color_texture),
    },
    Switch {
        define: "ITEXNORM",
        uniform: "iTexNorm",
        value: |s| numbered(s.normal_texture),
    },
    Switch {
        define: "UTILISE_TANGENTES",
        uniform: "utiliseTangentes",
        value: |s| boolean(s.tangents),
    },
    Switch {
        define: "ITEXNUIT",
        uniform: "iTexNuit",
        value: |s| numbered(s.night_texture),
    },
    Switch {
        define: DISCARD_DARK,
        uniform: "jeterFonces",
        value: |s| boolean(s.discard_dark),
    },
];

/// Every switch's `#define`, which each program that includes
/// `lighting.glsl` needs: the value in `switches` for a specialised
/// program, the name of its `varsUnif` member for the spec's
/// uniform-driven one (`None`).
pub(crate) fn switch_defines(switches: Option<&Switches>) -> Vec<(String, String)> {
    SWITCHES
        .iter()
        .map(|s| {
            let value = switches.map_or_else(|| s.uniform.to_string(), s.value);
            (s.define.to_string(), value)
        })
        .collect()
}

/// The shader mode a driver runs best: specialised on a software
/// rasteriser, which runs both sides of every branch on a uniform (the
/// bench measures the same picture at a third to a sixth of the frame time
/// on llvmpipe), the spec's uniform branching on a GPU.
pub fn shader_mode_for_driver(driver: &DriverInfo) -> ShaderMode {
    if driver.is_software() {
        ShaderMode::Specialized
    } else {
        ShaderMode::Uniform
    }
}

#[cfg(test)]
mod tests {
    use lueur_core::gpu::GpuVarsUnif;
    use lueur_core::settings::Illumination;

    use super::*;

    #[test]
    fn every_switch_stands_for_a_member_of_vars_unif() {
        let members = GpuVarsUnif::layout().members;
        for s in &SWITCHES {
            assert!(
                members.iter().any(|m| m.glsl == s.uniform),
                "{} is no member of varsUnif",
                s.uniform
            );
        }
    }

    #[test]
    fn a_specialised_program_gets_constants_and_the_spec_s_its_uniforms() {
        let switches = Switches {
            illumination: Illumination::Phong,
            blinn: true,
            color_texture: true,
            discard_dark: true,
            ..Switches::default()
        };
        let value = |defines: &[(String, String)], name: &str| {
            defines
                .iter()
                .find(|(n, _)| n == name)
                .map(|(_, v)| v.clone())
                .unwrap_or_else(|| panic!("{name} defined"))
        };
        let special = switch_defines(Some(&switches));
        assert_eq!(special.len(), SWITCHES.len());
        for (name, want) in [
            ("TYPE_ILLUMINATION", "1"),
            ("UTILISE_BLINN", "true"),
            ("UTILISE_SPOT", "false"),
            ("ITEXCOUL", "1"),
            ("ITEXNORM", "0"),
            ("JETER_FONCES", "true"),
        ] {
            assert_eq!(value(&special, name), want, "{name}");
        }
        let uniform = switch_defines(None);
        assert_eq!(uniform.len(), SWITCHES.len());
        for (name, want) in [
            ("TYPE_ILLUMINATION", "typeIllumination"),
            ("UTILISE_BLINN", "utiliseBlinn"),
            ("ITEXNUIT", "iTexNuit"),
            ("JETER_FONCES", "jeterFonces"),
        ] {
            assert_eq!(value(&uniform, name), want, "{name}");
        }
    }
}
