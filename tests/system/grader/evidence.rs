//! A pass needs evidence: a switch that changes nothing is "not
//! implemented", a program that draws nothing "drew nothing".

use super::*;

/// The phong program replaced by `main`'s body in its fragment shader.
fn phong_output(body: &'static str) -> Edit {
    Edit {
        files: PHONG_FS,
        from: "    FragColor = afficheNormales ? vec4(0.5 + 0.5 * N, 1.0) : coul * texelCoul;",
        to: body,
    }
}

/// What a phong program that draws one colour whatever it is told gets:
/// nothing of the phong program passes, the gouraud program's parts do.
const FLAT_PHONG: &[Expect] = &[
    (E1, NotImplemented, &["flat-colour"]),
    (E3, Partial, &["flat-colour"]),
    (E7, Partial, &["no-colour-texture"]),
    (E11, NotImplemented, &["no-bump"]),
    (E12, NotImplemented, &["no-bump"]),
    (E13, Partial, &["no-spot"]),
];

#[test]
fn a_phong_program_that_draws_white_passes_nothing_of_its_own() {
    // Its texture still slides and its dark texels are still discarded:
    // the discarded holes move as they should.
    let report = graded(mutate(&[phong_output("    FragColor = vec4(1.0);")]));
    assert_verdicts(&report, FLAT_PHONG);
}

#[test]
fn a_phong_program_that_divides_by_zero_draws_white_too() {
    let report = graded(mutate(&[phong_output("    FragColor = vec4(1.0 / 0.0);")]));
    assert_verdicts(&report, FLAT_PHONG);
}

#[test]
fn a_phong_program_that_draws_the_texel_alone_lights_nothing() {
    let report = graded(mutate(&[phong_output("    FragColor = texelCoul;")]));
    assert_verdicts(
        &report,
        &[
            (E1, NotImplemented, &["flat-colour"]),
            (E3, Partial, &["flat-colour"]),
            (E7, Partial, &["texel-replaces-colour"]),
            (E11, NotImplemented, &["no-bump"]),
            (E12, NotImplemented, &["no-bump"]),
            (E13, Partial, &["no-spot"]),
        ],
    );
}

#[test]
fn a_phong_program_that_discards_everything_drew_nothing() {
    let report = graded(mutate(&[Edit {
        files: PHONG_FS,
        from: "    vec2 st = AttribsIn.texCoord",
        to: "    discard;\n    vec2 st = AttribsIn.texCoord",
    }]));
    assert_verdicts(
        &report,
        &[
            (E1, DrewNothing, &[]),
            (E3, Partial, &[]),
            (E7, Partial, &[]),
            (E8, Partial, &[]),
            (E9, Partial, &[]),
            (E11, DrewNothing, &[]),
            (E12, DrewNothing, &[]),
            (E13, Partial, &[]),
        ],
    );
}

#[test]
fn phong_files_that_are_copies_of_the_gouraud_ones_have_no_bump() {
    let mut set = own_set();
    for (to, from) in [
        ("phong.sommets.glsl", "gouraud.sommets.glsl"),
        ("phong.fragments.glsl", "gouraud.fragments.glsl"),
    ] {
        let text = set.source(from).unwrap().to_string();
        set.set_source(to, &text);
    }
    let report = graded(set);
    assert_verdicts(
        &report,
        &[
            (E1, Fail, &["interpolation"]),
            (E11, NotImplemented, &["no-bump"]),
            (E12, NotImplemented, &["no-bump"]),
        ],
    );
}

/// The states a program draws, by their requirements: what drawing
/// nothing in the phong program gives.
const PHONG_DREW_NOTHING: &[Expect] = &[
    (E1, DrewNothing, &[]),
    (E3, Partial, &[]),
    (E7, Partial, &[]),
    (E8, Partial, &[]),
    (E9, Partial, &[]),
    (E11, DrewNothing, &[]),
    (E12, DrewNothing, &[]),
    (E13, Partial, &[]),
];

fn assert_noted(report: &Report, program: &str, note: &str) {
    let p = report
        .programs
        .iter()
        .find(|p| p.program.label() == program)
        .unwrap();
    let notes = p.outcome.clone().expect("built").interface;
    assert!(notes.iter().any(|n| n.contains(note)), "{notes:?}");
    let e1 = report
        .requirement(if program == "phong" { E1 } else { E2 })
        .unwrap();
    assert!(e1.sentence.contains(note), "{}", e1.sentence);
}

#[test]
fn a_renamed_projection_matrix_draws_nothing_and_is_named() {
    let report = graded(mutate(&[
        Edit {
            files: PHONG_VS,
            from: "uniform mat4 matrProj;",
            to: "uniform mat4 matrProjection;",
        },
        Edit {
            files: PHONG_VS,
            from: "gl_Position = matrProj * posVisu;",
            to: "gl_Position = matrProjection * posVisu;",
        },
    ]));
    assert_verdicts(&report, PHONG_DREW_NOTHING);
    assert_noted(
        &report,
        "phong",
        "uniform matrProjection (mat4) is not one the host sets",
    );
}

#[test]
fn a_position_attribute_at_another_location_draws_nothing_and_is_named() {
    let report = graded(mutate(&[Edit {
        files: PHONG_VS,
        from: "layout(location = 0) in vec4 Vertex;",
        to: "layout(location = 1) in vec4 Vertex;",
    }]));
    assert_verdicts(&report, PHONG_DREW_NOTHING);
    assert_noted(&report, "phong", "attribute Vertex is at location 1");
}

#[test]
fn a_model_matrix_declared_mat3_draws_nothing_and_is_named() {
    let report = graded(mutate(&[
        Edit {
            files: &["gouraud.sommets.glsl"],
            from: "uniform mat4 matrModel;",
            to: "uniform mat3 matrModel;",
        },
        Edit {
            files: &["gouraud.sommets.glsl"],
            from: "vec4 posVisu = matrVisu * matrModel * Vertex;",
            to: "vec4 posVisu = matrVisu * vec4(matrModel * Vertex.xyz, 1.0);",
        },
    ]));
    assert_verdicts(
        &report,
        &[
            (E2, DrewNothing, &[]),
            (E3, Partial, &[]),
            (E7, Partial, &[]),
            (E8, Partial, &[]),
            (E9, Partial, &[]),
            (E13, Partial, &[]),
        ],
    );
    assert_noted(&report, "gouraud", "matrModel is a mat3");
}

#[test]
fn tessellation_levels_of_zero_or_nan_draw_no_terrain() {
    for level in ["0.0", "0.0 / 0.0"] {
        let report = graded(mutate(&[Edit {
            files: &["tess.ctrl.glsl"],
            from: "float interne = max(TessLevelInner, 1.0);\n        float externe = max(TessLevelOuter, 1.0);",
            to: Box::leak(
                format!("float interne = {level};\n        float externe = {level};")
                    .into_boxed_str(),
            ),
        }]));
        assert_verdicts(&report, &[(E10, DrewNothing, &["no-triangle"])]);
    }
}

#[test]
fn an_isolines_terrain_is_not_a_surface() {
    let report = graded(mutate(&[
        Edit {
            files: EVAL,
            from: "layout(quads, equal_spacing, ccw) in;",
            to: "layout(isolines, equal_spacing) in;",
        },
        Edit {
            files: EVAL,
            from: "float h = texture(laTextureHauteur, st).r;",
            to: "float h = 0.0;",
        },
    ]));
    assert_verdicts(&report, &[(E10, Fail, &["isolines"])]);
}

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
    let e = report.programs[1]
        .outcome
        .clone()
        .expect_err("phong does not build");
    let at = format!("phong.fragments.glsl:{line}:");
    assert!(
        e.summary.starts_with(&at) && e.summary.contains("error"),
        "{e:?}"
    );
    assert_verdicts(
        &report,
        &[
            (E1, Fail, &["does-not-build"]),
            (E3, Partial, &["does-not-build"]),
            (E7, Partial, &["does-not-build"]),
            (E8, Partial, &["does-not-build"]),
            (E9, Partial, &["does-not-build"]),
            (E11, Fail, &["does-not-build"]),
            (E12, Fail, &["does-not-build"]),
            (E13, Partial, &["does-not-build"]),
        ],
    );
    assert!(report.requirement(E1).unwrap().sentence.contains(&at));
}

#[test]
fn a_renamed_member_is_reported_and_leaves_blinn_unimplemented() {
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
        let n = p.outcome.clone().expect("built");
        assert_eq!(
            n.missing,
            ["varsUnif.utiliseBlinn"],
            "{}",
            p.program.label()
        );
    }
    assert_verdicts(&report, &[(E3, Partial, &["no-blinn"])]);
    let e3 = report.requirement(E3).unwrap();
    assert!(
        e3.sentence.contains("varsUnif.utiliseBlinn"),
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
    assert_verdicts(&report, &[(E10, NotImplemented, &["empty-file"])]);
    assert!(report.requirement(E10).unwrap().sentence.contains("empty"));
}

#[test]
fn a_spot_that_leaves_the_ambient_term_alone_is_accepted() {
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
    assert_verdicts(&report, &[]);
}

#[test]
fn a_terrain_coloured_per_fragment_is_accepted_and_said() {
    let report = graded(mutate(&[
        Edit {
            files: EVAL,
            from: "    float hauteur; // the heightmap's value, in [0, 1]\n",
            to: "    float hauteur; // the heightmap's value, in [0, 1]\n    vec2 texCoord;\n",
        },
        Edit {
            files: EVAL,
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
    assert_verdicts(&report, &[]);
    let e10 = report.requirement(E10).unwrap();
    assert!(
        e10.sentence.contains("read per fragment (accepted)"),
        "{}",
        e10.sentence
    );
}

#[test]
fn a_fragment_output_at_another_location_draws_nothing_and_is_named() {
    let report = graded(mutate(&[Edit {
        files: PHONG_FS,
        from: "out vec4 FragColor;",
        to: "layout(location = 1) out vec4 FragColor;",
    }]));
    assert_verdicts(&report, PHONG_DREW_NOTHING);
    assert_noted(&report, "phong", "FragColor is at location 1");
}
