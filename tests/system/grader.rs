//! The grader on lueur's own course-format shaders (`shaders/course/`),
//! which must pass every requirement, and on mutants of them: each one a
//! small textual change that makes a mistake students make, which must
//! fail exactly its requirement, with the sentence that names the
//! mistake, while every other requirement still passes. Also a file that
//! does not compile, a block member renamed, and empty terrain files.
//! A mistake in one of two formulas a requirement names (Blinn's half
//! vector, with Phong's highlight right; Direct3D's edges, with OpenGL's
//! spot right) leaves it partial: it passes in the states that do not use
//! the broken formula. Each test grades on its own context, with
//! pictures of 128 pixels, enough for every mistake to cover more than
//! the match limits allow.

use std::sync::Arc;

use lueur::grade::faults::Knob;
use lueur::grade::plan::Requirement;
use lueur::grade::{GradeOptions, Report, Verdict, grade};
use lueur_gl::CourseShaders;

use crate::support::*;

const SIZE: u32 = 128;

fn own_set() -> CourseShaders {
    let dir = lueur::assets::default_shader_dir().join("course");
    CourseShaders::from_dir(&dir).expect("shaders/course")
}

/// A textual change to some of the files; the test fails if the text to
/// change is not there (so the mutant cannot silently become the set).
struct Edit {
    files: &'static [&'static str],
    from: &'static str,
    to: &'static str,
}

const LIT: &[&str] = &["gouraud.sommets.glsl", "phong.fragments.glsl"];
const FRAGMENTS: &[&str] = &["gouraud.fragments.glsl", "phong.fragments.glsl"];
const PHONG_FS: &[&str] = &["phong.fragments.glsl"];

fn mutate(edits: &[Edit]) -> CourseShaders {
    let mut set = own_set();
    for e in edits {
        for f in e.files {
            let text = set.source(f).expect("a course file").to_string();
            assert!(text.contains(e.from), "{f} has no `{}`", e.from);
            set.set_source(f, &text.replace(e.from, e.to));
        }
    }
    set
}

fn graded(set: CourseShaders) -> Report {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let report = grade(Arc::clone(&ctx.gl), set, &options).expect("the grader runs");
    println!("{}", report.table());
    report
}

/// Asserts that `requirement` alone does not pass, with `verdict`, and
/// that its sentence names the mistake.
fn assert_only(report: &Report, requirement: Requirement, verdict: Verdict, sentence: &str) {
    for r in &report.requirements {
        if r.requirement == requirement {
            assert_eq!(
                r.verdict,
                verdict,
                "{}: {}",
                r.requirement.label(),
                r.sentence
            );
            assert!(
                r.sentence.contains(sentence),
                "{}: `{}` does not say `{sentence}`",
                r.requirement.label(),
                r.sentence
            );
        } else {
            assert_eq!(
                r.verdict,
                Verdict::Pass,
                "{} should pass: {}",
                r.requirement.label(),
                r.sentence
            );
        }
    }
    assert!(!report.passed());
}

#[test]
fn the_course_set_passes_every_requirement() {
    let report = graded(own_set());
    for r in &report.requirements {
        assert_eq!(
            r.verdict,
            Verdict::Pass,
            "{}: {}",
            r.requirement.label(),
            r.sentence
        );
        assert_eq!(
            r.sentence,
            "matches the reference",
            "{}",
            r.requirement.label()
        );
        let f = r.figures.expect("drawn");
        assert!(f.pixels > 1000, "{}: {f}", r.requirement.label());
    }
    assert!(report.programs.iter().all(|p| p.outcome == Ok(Vec::new())));
    assert!(report.passed());
    assert_eq!(report.points(), (37, 37));
}

macro_rules! mutant {
    ($name:ident, $requirement:ident, $verdict:ident, $knob:expr, $sentence:literal, [$($edit:expr),+ $(,)?]) => {
        #[test]
        fn $name() {
            let report = graded(mutate(&[$($edit),+]));
            assert_only(&report, Requirement::$requirement, Verdict::$verdict, $sentence);
            let r = report.requirement(Requirement::$requirement).unwrap();
            let knob: Option<Knob> = $knob;
            if let Some(k) = knob {
                assert!(
                    r.faults.iter().any(|(f, _, _)| *f == k),
                    "{:?} not among {:?}",
                    k,
                    r.faults
                );
            }
        }
    };
}

mutant!(
    blinn_half_vector_not_normalised,
    E3,
    Partial,
    Some(Knob::HalfVector),
    "half vector L + O is not normalised",
    [Edit {
        files: LIT,
        from: "dot(unitaire(L + O, N), N)",
        to: "dot(L + O, N)"
    }]
);

mutant!(
    reflect_with_the_wrong_sign,
    E3,
    Partial,
    Some(Knob::ReflectSign),
    "reflect() is given L instead of −L",
    [Edit {
        files: LIT,
        from: "reflect(-L, N)",
        to: "reflect(L, N)"
    }]
);

mutant!(
    specular_without_the_n_dot_l_test,
    E3,
    Partial,
    Some(Knob::SpecularGate),
    "no N·L test",
    [Edit {
        files: LIT,
        from: "* NdotL;\n",
        to: "* NdotL;\n    }\n    {\n",
    }]
);

mutant!(
    normal_not_renormalised_after_interpolation,
    E1,
    Fail,
    Some(Knob::NormalUnit),
    "not normalised after interpolation",
    [Edit {
        files: PHONG_FS,
        from: "vec3 N = unitaire(AttribsIn.normale, vec3(0.0, 0.0, 1.0));",
        to: "vec3 N = AttribsIn.normale;",
    }]
);

mutant!(
    lights_in_world_space,
    E1,
    Fail,
    Some(Knob::LightSpace),
    "lights are placed in world space",
    [Edit {
        files: &["phong.sommets.glsl"],
        from: "(matrVisu * LightSource.position[j]).xyz - pos",
        to: "LightSource.position[j].xyz - pos",
    }]
);

mutant!(
    gouraud_normal_not_normalised,
    E2,
    Fail,
    Some(Knob::NormalUnit),
    "not normalised after matrNormale",
    [Edit {
        files: &["gouraud.sommets.glsl"],
        from: "vec3 N = unitaire(matrNormale * Normal, vec3(0.0, 0.0, 1.0));",
        to: "vec3 N = matrNormale * Normal;",
    }]
);

mutant!(
    texel_replaces_the_lit_colour,
    E7,
    Fail,
    Some(Knob::TextureLight),
    "the texel replaces the lit colour",
    [
        Edit {
            files: PHONG_FS,
            from: "coul * texelCoul;",
            to: "(iTexCoul != 0 ? texelCoul : coul);",
        },
        Edit {
            files: &["gouraud.fragments.glsl"],
            from: "coul *= texel;",
            to: "coul = texel;"
        },
    ]
);

mutant!(
    texture_slides_westwards,
    E8,
    Fail,
    Some(Knob::Slide),
    "slides westwards",
    [Edit {
        files: FRAGMENTS,
        from: "- vec2(tempsGlissement, 0.0)",
        to: "+ vec2(tempsGlissement, 0.0)"
    }]
);

mutant!(
    dark_texels_not_discarded,
    E9,
    NotImplemented,
    Some(Knob::Discard),
    "dark texels are not discarded",
    [Edit {
        files: FRAGMENTS,
        from: "discard;",
        to: ";"
    }]
);

mutant!(
    heightmap_read_at_the_tessellation_coordinate,
    E10,
    Fail,
    Some(Knob::TerrainLookup),
    "gl_TessCoord instead of the interpolated texture coordinate",
    [Edit {
        files: &["tess.eval.glsl"],
        from: "texture(laTextureHauteur, st)",
        to: "texture(laTextureHauteur, gl_TessCoord.xy)",
    }]
);

mutant!(
    heights_scaled_ten_times,
    E10,
    Fail,
    Some(Knob::TerrainHeight),
    "heights scaled ×10 instead of ×5",
    [Edit {
        files: &["tess.eval.glsl"],
        from: "p.y += 5.0 * h;",
        to: "p.y += 10.0 * h;"
    }]
);

mutant!(
    height_added_in_clip_space,
    E10,
    Fail,
    Some(Knob::TerrainHeight),
    "added in clip space",
    [Edit {
        files: &["tess.eval.glsl"],
        from: "p.y += 5.0 * h;\n    gl_Position = matrProj * matrVisu * matrModel * p;",
        to: "gl_Position = matrProj * matrVisu * matrModel * p;\n    gl_Position.y += 5.0 * h;",
    }]
);

mutant!(
    bumped_normal_not_normalised,
    E11,
    Fail,
    Some(Knob::Bump),
    "N + dN is not normalised",
    [Edit {
        files: PHONG_FS,
        from: "return unitaire(N + dN, N);",
        to: "return N + dN;"
    }]
);

mutant!(
    normal_texel_multiplied_into_the_colour,
    E12,
    Fail,
    Some(Knob::Combine),
    "normal-map texel is multiplied into the colour",
    [Edit {
        files: PHONG_FS,
        from: "texelCoul = texture(laTextureCoul, st);",
        to: "texelCoul = texture(laTextureCoul, st) \
             * (iTexNorm != 0 ? texture(laTextureNorm, st) : vec4(1.0));",
    }]
);

mutant!(
    direct3d_spot_edges_swapped,
    E13,
    Partial,
    Some(Knob::SpotEdges),
    "smoothstep edges are swapped",
    [Edit {
        files: LIT,
        from: "smoothstep(cosOuter, cosInner, cosGamma)",
        to: "smoothstep(cosInner, cosOuter, cosGamma)",
    }]
);

mutant!(
    spot_angle_used_as_radians,
    E13,
    Fail,
    Some(Knob::SpotAngle),
    "used as radians",
    [Edit {
        files: LIT,
        from: "cos(radians(LightSource.spotAngleOuverture))",
        to: "cos(LightSource.spotAngleOuverture)",
    }]
);

#[test]
fn a_file_that_does_not_compile_fails_the_requirements_drawn_with_it() {
    let set = mutate(&[Edit {
        files: PHONG_FS,
        from: "coul = clamp(coul, 0.0, 1.0);",
        to: "coul = clamp(coul, 0.0, 1.0) oops;",
    }]);
    let line = set
        .source("phong.fragments.glsl")
        .unwrap()
        .lines()
        .position(|l| l.contains("oops"))
        .unwrap()
        + 1;
    let report = graded(set);
    let phong = &report.programs[1];
    let e = phong.outcome.clone().expect_err("phong does not build");
    assert!(!e.empty);
    let at = format!("phong.fragments.glsl:{line}:");
    assert!(
        e.summary.starts_with(&at) && e.summary.contains("error"),
        "{e:?}"
    );
    assert!(e.message.contains(&at), "{e:?}");
    for r in &report.requirements {
        let drawn_with_phong = r.states.iter().any(|s| {
            lueur::grade::plan::STATES
                .iter()
                .any(|p| p.name == *s && !p.gouraud() && !p.terrain())
        });
        if drawn_with_phong {
            assert_eq!(r.verdict, Verdict::Fail, "{}", r.requirement.label());
            assert!(
                r.sentence.contains(&at),
                "{}: {}",
                r.requirement.label(),
                r.sentence
            );
        } else {
            assert_eq!(
                r.verdict,
                Verdict::Pass,
                "{}: {}",
                r.requirement.label(),
                r.sentence
            );
        }
    }
    assert_eq!(
        report.requirement(Requirement::E2).unwrap().verdict,
        Verdict::Pass
    );
    assert_eq!(
        report.requirement(Requirement::E10).unwrap().verdict,
        Verdict::Pass
    );
}

#[test]
fn a_renamed_member_is_reported_and_fails_what_it_switches() {
    let set = mutate(&[Edit {
        files: &[
            "gouraud.sommets.glsl",
            "gouraud.fragments.glsl",
            "phong.fragments.glsl",
        ],
        from: "utiliseBlinn",
        to: "utiliserBlinn",
    }]);
    let report = graded(set);
    for p in &report.programs[..2] {
        assert_eq!(
            p.outcome,
            Ok(vec!["varsUnif.utiliseBlinn".to_string()]),
            "{}",
            p.program.label()
        );
    }
    assert_only(
        &report,
        Requirement::E3,
        Verdict::Partial,
        "the highlight is Phong's when Blinn is selected",
    );
    let e3 = report.requirement(Requirement::E3).unwrap();
    assert!(
        e3.sentence.contains("has no varsUnif.utiliseBlinn"),
        "{}",
        e3.sentence
    );
}

#[test]
fn empty_terrain_files_mean_the_terrain_is_not_implemented() {
    let mut set = own_set();
    for f in [
        "tess.sommets.glsl",
        "tess.ctrl.glsl",
        "tess.eval.glsl",
        "tess.fragments.glsl",
    ] {
        set.set_source(f, "");
    }
    let report = graded(set);
    assert_only(
        &report,
        Requirement::E10,
        Verdict::NotImplemented,
        "tess.sommets.glsl",
    );
    assert!(
        report
            .requirement(Requirement::E10)
            .unwrap()
            .sentence
            .contains("empty")
    );
}

#[test]
fn a_spot_that_leaves_the_ambient_term_alone_is_accepted_and_said() {
    let report = graded(mutate(&[
        Edit {
            files: LIT,
            from: "vec4 coul = FrontMaterial.ambient * LightSource.ambient[j];",
            to: "vec4 ambiant = FrontMaterial.ambient * LightSource.ambient[j];\n    vec4 coul = vec4(0.0);",
        },
        Edit {
            files: LIT,
            from: "return coul * attenuation;",
            to: "return (ambiant + coul) * attenuation;",
        },
    ]));
    assert!(report.passed(), "{}", report.table());
    let e13 = report.requirement(Requirement::E13).unwrap();
    assert!(
        e13.sentence
            .contains("leaves the ambient term alone (accepted)"),
        "{}",
        e13.sentence
    );
}

#[test]
fn a_terrain_coloured_per_fragment_is_accepted_and_said() {
    let report = graded(mutate(&[
        Edit {
            files: &["tess.eval.glsl"],
            from: "    float hauteur; // the heightmap's value, in [0, 1]\n",
            to: "    float hauteur; // the heightmap's value, in [0, 1]\n    vec2 texCoord;\n",
        },
        Edit {
            files: &["tess.eval.glsl"],
            from: "AttribsOut.hauteur = h;",
            to: "AttribsOut.hauteur = h;\n    AttribsOut.texCoord = st;",
        },
        Edit {
            files: &["tess.fragments.glsl"],
            from: "    float hauteur;\n} AttribsIn;",
            to: "    float hauteur;\n    vec2 texCoord;\n} AttribsIn;\n\nuniform sampler2D carte;",
        },
        Edit {
            files: &["tess.fragments.glsl"],
            from: "vec4(vec3(AttribsIn.hauteur), 1.0)",
            to: "vec4(vec3(texture(carte, AttribsIn.texCoord).r), 1.0)",
        },
    ]));
    assert!(report.passed(), "{}", report.table());
    let e10 = report.requirement(Requirement::E10).unwrap();
    assert!(
        e10.sentence.contains("read per fragment (accepted)"),
        "{}",
        e10.sentence
    );
}
