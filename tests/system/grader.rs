//! The grader (`lueur::grade`) on course-format shader folders, each with
//! the verdicts a teacher reading its code gives, written before the
//! grader ran on it:
//!
//! - the student-like sets of `tests/students/`, in styles unlike
//!   lueur's own (`expected.txt` in each holds the verdicts, written from
//!   their code; the mistake codes below say which mistake each
//!   non-passing verdict must name);
//! - `shaders/course/`, which passes everything, and mutants of it: one
//!   mistake, which fails its requirement alone, with its sentence; two
//!   mistakes in two requirements, each found in its own; and the cases
//!   where a pass needs evidence (a switch that changes nothing, a
//!   program that draws nothing or one flat colour);
//! - files as students save them (Windows-1252, a byte-order mark, CRLF,
//!   a name in another case, a file missing);
//! - the states themselves: every mistake of the reference's knobs shows
//!   in a state of its requirement, and every state's switch changes its
//!   picture.
//!
//! A verdict the grader gives that is not the teacher's fails the test,
//! and so does a mistake named that is not in the code. Each test grades
//! on its own context, with pictures of 128 pixels.

use std::path::{Path, PathBuf};
use std::sync::Arc;

use lueur::grade::faults::Kind;
use lueur::grade::plan::Requirement;
use lueur::grade::{GradeOptions, Report, Verdict, discernment, grade, switches};
use lueur_gl::CourseShaders;

use crate::support::*;

const SIZE: u32 = 128;

use Requirement::*;
use Verdict::{DrewNothing, Fail, NotImplemented, NotJudged, Partial, Pass};

fn course_dir() -> PathBuf {
    lueur::assets::default_shader_dir().join("course")
}

fn own_set() -> CourseShaders {
    CourseShaders::from_dir(&course_dir()).expect("shaders/course")
}

fn students() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/students")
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

/// What a teacher gives one requirement: the verdict and the mistakes
/// (by the grader's codes) the sentence must name.
type Expect = (Requirement, Verdict, &'static [&'static str]);

/// Asserts `report` gives exactly `expected`, and a pass with nothing
/// named to every other requirement.
fn assert_verdicts(report: &Report, expected: &[Expect]) {
    let mut wrong = Vec::new();
    for r in &report.requirements {
        let (verdict, codes) = expected
            .iter()
            .find(|(x, _, _)| *x == r.requirement)
            .map_or((Pass, &[][..]), |(_, v, c)| (*v, *c));
        if r.verdict != verdict {
            wrong.push(format!(
                "{}: {} where a teacher gives {} ({})",
                r.requirement.label(),
                r.verdict.label(),
                verdict.label(),
                r.sentence
            ));
            continue;
        }
        let mut named = r.mistakes.clone();
        named.sort_unstable();
        let mut want: Vec<&str> = codes.to_vec();
        want.sort_unstable();
        if named != want {
            wrong.push(format!(
                "{}: names {named:?} where the code has {want:?} ({})",
                r.requirement.label(),
                r.sentence
            ));
        }
        if verdict == Pass && !r.sentence.starts_with("matches the reference") {
            wrong.push(format!(
                "{}: a pass that says `{}`",
                r.requirement.label(),
                r.sentence
            ));
        }
        if verdict == Pass && !r.figure.as_ref().is_some_and(|f| f.within) {
            wrong.push(format!(
                "{}: a pass beside an error beyond its bound",
                r.requirement.label()
            ));
        }
    }
    assert!(wrong.is_empty(), "{}\n{}", wrong.join("\n"), report.table());
}

/// The verdicts of a set's `expected.txt`.
fn read_expected(dir: &Path) -> Vec<(Requirement, Verdict)> {
    let text = std::fs::read_to_string(dir.join("expected.txt")).expect("expected.txt");
    text.lines()
        .filter(|l| !l.starts_with('#') && !l.trim().is_empty())
        .map(|l| {
            let mut words = l.split_whitespace();
            let r = words.next().and_then(Requirement::from_label).expect(l);
            let v = match words.next() {
                Some("pass") => Pass,
                Some("partial") => Partial,
                Some("fail") => Fail,
                Some("not-implemented") => NotImplemented,
                other => panic!("{}: unknown verdict {other:?}", dir.display()),
            };
            (r, v)
        })
        .collect()
}

/// Grades a student set and holds it to its `expected.txt`, with the
/// mistakes `codes` names for its non-passing requirements.
fn student_set(name: &str, codes: &[(Requirement, &'static [&'static str])]) {
    let dir = students().join(name);
    let expected = read_expected(&dir);
    assert_eq!(expected.len(), 10, "{name}: a verdict for each requirement");
    let report = graded(CourseShaders::from_dir(&dir).expect("the set reads"));
    let table: Vec<Expect> = expected
        .iter()
        .map(|&(r, v)| {
            let c = codes
                .iter()
                .find(|(x, _)| *x == r)
                .map_or(&[][..], |(_, c)| *c);
            (r, v, c)
        })
        .collect();
    assert_verdicts(&report, &table);
}

#[test]
fn a_student_who_completed_the_skeleton_passes() {
    student_set("skeleton-complete", &[]);
}

#[test]
fn a_student_who_lit_in_world_space_passes() {
    student_set("world-space", &[]);
}

#[test]
fn a_student_who_unrolled_the_lights_is_graded_on_its_two_mistakes() {
    student_set(
        "unrolled-lights",
        &[(E3, &["half-vector-not-normalised"]), (E8, &["slide-west"])],
    );
}

#[test]
fn a_student_who_kept_the_course_spot_example_passes_e13() {
    student_set("spot-example", &[(E1, &["no-light-ambient"])]);
}

#[test]
fn a_student_who_normalised_in_the_vertex_shader_fails_e1_alone() {
    student_set(
        "vertex-normalised",
        &[
            (
                E1,
                &["eye-normalised-per-vertex", "light-normalised-per-vertex"],
            ),
            (E10, &["heights-times-ten"]),
        ],
    );
}

#[test]
fn a_terse_student_is_graded_on_its_two_mistakes() {
    student_set(
        "compact-ternary",
        &[
            (E10, &["tess-levels-swapped"]),
            (E13, &["direct3d-edges-swapped"]),
        ],
    );
}

#[test]
fn a_set_saved_in_windows_1252_with_crlf_is_read_and_graded() {
    let dir = students().join("latin1-crlf");
    let bytes = std::fs::read(dir.join("phong.fragments.glsl")).unwrap();
    assert!(std::str::from_utf8(&bytes).is_err(), "the set is not UTF-8");
    assert!(
        bytes.windows(2).any(|w| w == b"\r\n"),
        "the set has CRLF line endings"
    );
    student_set(
        "latin1-crlf",
        &[(E9, &["discard-by-mean"]), (E11, &["dn-not-normalised"])],
    );
}

#[test]
fn a_barely_started_skeleton_is_not_implemented_where_it_is_not() {
    student_set(
        "barely-started",
        &[
            (E1, &["flat-colour"]),
            (E3, &["flat-colour", "no-blinn"]),
            (E7, &["no-colour-texture"]),
            (E8, &["no-slide"]),
            (E9, &["no-discard"]),
            (E10, &["empty-file"]),
            (E11, &["no-bump"]),
            (E12, &["no-bump"]),
            (E13, &["no-spot", "spot-stub"]),
        ],
    );
}

#[test]
fn a_student_who_normalised_per_vertex_only_is_partly_right() {
    student_set(
        "equipe04",
        &[
            (
                E1,
                &[
                    "light-normalised-per-vertex-only",
                    "normal-normalised-per-vertex",
                ],
            ),
            (E13, &["spot-exponent-in-direct3d"]),
        ],
    );
}

#[test]
fn a_compact_student_is_graded_on_its_three_mistakes() {
    student_set(
        "equipe11",
        &[
            (E3, &["half-vector-l-minus-o"]),
            (E8, &["slide-west"]),
            (E11, &["bump-before-normalising"]),
        ],
    );
}

#[test]
fn a_student_who_wrote_everything_in_defines_passes() {
    student_set("equipe17", &[]);
}

#[test]
fn a_terse_student_with_a_reversed_spot_axis_fails_e13() {
    student_set(
        "equipe29",
        &[
            (E9, &["no-discard"]),
            (E10, &["tess-inner-only"]),
            (E13, &["spot-axis-not-negated"]),
        ],
    );
}

#[test]
fn a_student_with_fixed_levels_and_no_direct3d_spot_is_partly_right() {
    student_set(
        "a-temps",
        &[(E10, &["tess-levels-fixed"]), (E13, &["no-direct3d-spot"])],
    );
}

#[test]
fn a_careful_student_is_graded_on_its_two_slips() {
    student_set(
        "soigne",
        &[
            (E3, &["half-vector-not-normalised"]),
            (E13, &["direct3d-outer-exponent"]),
        ],
    );
}

#[test]
fn a_student_who_copied_between_programs_is_partly_right_in_each() {
    student_set(
        "copie-colle",
        &[
            (E8, &["slide-along-t"]),
            (E9, &["no-discard"]),
            (E13, &["no-spot"]),
        ],
    );
}

#[test]
fn a_student_in_tutorial_style_passes() {
    student_set("tutorial", &[]);
}

#[test]
fn a_student_who_called_one_function_per_light_is_graded_on_its_three_mistakes() {
    student_set(
        "bouchard",
        &[
            (E2, &["normal-not-normalised"]),
            (E3, &["reflect-sign"]),
            (E9, &["no-discard"]),
        ],
    );
}

#[test]
fn a_student_of_macros_loses_the_bump_under_a_colour_texture() {
    student_set(
        "gagnon",
        &[
            (E10, &["tess-inner-only"]),
            (E12, &["bump-ignored-with-colour"]),
        ],
    );
}

#[test]
fn a_student_of_structs_is_graded_on_its_two_mistakes() {
    student_set(
        "nguyen",
        &[(E8, &["slide-west"]), (E13, &["direct3d-edges-swapped"])],
    );
}

#[test]
fn a_student_close_to_the_skeleton_with_long_comments_passes() {
    student_set("tremblay", &[]);
}

#[test]
fn a_student_who_stopped_halfway_is_not_implemented_where_it_stopped() {
    student_set(
        "equipe07",
        &[
            (E2, &["normal-not-normalised"]),
            (E10, &["heightmap-read-elsewhere"]),
            (E11, &["no-bump"]),
            (E12, &["no-bump"]),
            (E13, &["no-spot"]),
        ],
    );
}

#[test]
fn a_student_with_one_lighting_function_of_eleven_parameters_passes() {
    student_set("equipe12", &[]);
}

#[test]
fn a_student_whose_discard_tests_the_alpha_too_fails_e9() {
    student_set(
        "equipe23",
        &[
            (E7, &["texel-replaces-colour"]),
            (E9, &["discard-with-alpha"]),
            (E13, &["direct3d-edges-swapped"]),
        ],
    );
}

#[test]
fn a_phong_lighting_in_two_spaces_fails_e1_alone() {
    student_set("equipe31", &[(E1, &["lights-in-world-space"])]);
}

#[test]
fn the_course_set_passes_every_requirement() {
    let report = graded(own_set());
    assert_verdicts(&report, &[]);
    for r in &report.requirements {
        assert_eq!(
            r.sentence,
            "matches the reference",
            "{}",
            r.requirement.label()
        );
    }
    assert!(
        report
            .programs
            .iter()
            .all(|p| p.outcome == Ok(Default::default()))
    );
    assert!(report.passed());
    assert_eq!(report.points(), (37.0, 37));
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
const PHONG_VS: &[&str] = &["phong.sommets.glsl"];
const EVAL: &[&str] = &["tess.eval.glsl"];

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

macro_rules! mutant {
    ($name:ident, [$($edit:expr),+ $(,)?], [$($expect:expr),* $(,)?]) => {
        #[test]
        fn $name() {
            let report = graded(mutate(&[$($edit),+]));
            assert_verdicts(&report, &[$($expect),*]);
        }
    };
}

// One mistake: its requirement alone fails, with its sentence.

mutant!(
    blinn_half_vector_not_normalised,
    [Edit {
        files: LIT,
        from: "dot(unitaire(L + O, N), N)",
        to: "dot(L + O, N)"
    }],
    [(E3, Partial, &["half-vector-not-normalised"])]
);

mutant!(
    reflect_with_the_wrong_sign,
    [Edit {
        files: LIT,
        from: "reflect(-L, N)",
        to: "reflect(L, N)"
    }],
    [(E3, Partial, &["reflect-sign"])]
);

mutant!(
    specular_without_the_n_dot_l_test,
    [Edit {
        files: LIT,
        from: "* NdotL;\n",
        to: "* NdotL;\n    }\n    {\n",
    }],
    [(E3, Partial, &["no-specular-gate"])]
);

mutant!(
    normal_not_renormalised_after_interpolation,
    [Edit {
        files: PHONG_FS,
        from: "vec3 N = unitaire(AttribsIn.normale, vec3(0.0, 0.0, 1.0));",
        to: "vec3 N = AttribsIn.normale;",
    }],
    [(E1, Partial, &["normal-not-normalised"])]
);

mutant!(
    lights_in_world_space,
    [Edit {
        files: PHONG_VS,
        from: "(matrVisu * LightSource.position[j]).xyz - pos",
        to: "LightSource.position[j].xyz - pos",
    }],
    [(E1, Fail, &["lights-in-world-space"])]
);

mutant!(
    gouraud_normal_not_normalised,
    [Edit {
        files: &["gouraud.sommets.glsl"],
        from: "vec3 N = unitaire(matrNormale * Normal, vec3(0.0, 0.0, 1.0));",
        to: "vec3 N = matrNormale * Normal;",
    }],
    [(E2, Partial, &["normal-not-normalised"])]
);

mutant!(
    texel_replaces_the_lit_colour,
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
    ],
    [
        (E7, Fail, &["texel-replaces-colour"]),
        // The bump cannot show through a texel that replaces the light.
        (E12, NotJudged, &[]),
    ]
);

mutant!(
    texture_slides_westwards,
    [Edit {
        files: FRAGMENTS,
        from: "- vec2(tempsGlissement, 0.0)",
        to: "+ vec2(tempsGlissement, 0.0)"
    }],
    [(E8, Fail, &["slide-west"])]
);

mutant!(
    dark_texels_not_discarded,
    [Edit {
        files: FRAGMENTS,
        from: "discard;",
        to: ";"
    }],
    [(E9, NotImplemented, &["no-discard"])]
);

mutant!(
    heightmap_read_at_the_tessellation_coordinate,
    [Edit {
        files: EVAL,
        from: "texture(laTextureHauteur, st)",
        to: "texture(laTextureHauteur, gl_TessCoord.xy)",
    }],
    [(E10, Partial, &["heightmap-read-elsewhere"])]
);

mutant!(
    heights_scaled_ten_times,
    [Edit {
        files: EVAL,
        from: "p.y += 5.0 * h;",
        to: "p.y += 10.0 * h;"
    }],
    [(E10, Partial, &["heights-times-ten"])]
);

mutant!(
    height_added_in_clip_space,
    [Edit {
        files: EVAL,
        from: "p.y += 5.0 * h;\n    gl_Position = matrProj * matrVisu * matrModel * p;",
        to: "gl_Position = matrProj * matrVisu * matrModel * p;\n    gl_Position.y += 5.0 * h;",
    }],
    [(E10, Partial, &["height-in-clip-space"])]
);

mutant!(
    tessellation_levels_swapped,
    [
        Edit {
            files: &["tess.ctrl.glsl"],
            from: "gl_TessLevelInner[0] = interne;\n        gl_TessLevelInner[1] = interne;",
            to: "gl_TessLevelInner[0] = externe;\n        gl_TessLevelInner[1] = externe;",
        },
        Edit {
            files: &["tess.ctrl.glsl"],
            from: "gl_TessLevelOuter[0] = externe;\n        gl_TessLevelOuter[1] = externe;\n        gl_TessLevelOuter[2] = externe;\n        gl_TessLevelOuter[3] = externe;",
            to: "gl_TessLevelOuter[0] = interne;\n        gl_TessLevelOuter[1] = interne;\n        gl_TessLevelOuter[2] = interne;\n        gl_TessLevelOuter[3] = interne;",
        },
    ],
    [(E10, Partial, &["tess-levels-swapped"])]
);

mutant!(
    bumped_normal_not_normalised,
    [Edit {
        files: PHONG_FS,
        from: "return unitaire(N + dN, N);",
        to: "return N + dN;"
    }],
    [(E11, Partial, &["bumped-normal-not-normalised"])]
);

mutant!(
    bump_added_to_the_normal_before_it_is_normalised,
    [Edit {
        files: PHONG_FS,
        from: "N = modifierNormale(N, st);",
        to: "N = modifierNormale(AttribsIn.normale, st);",
    }],
    [(E11, Partial, &["bump-before-normalising"])]
);

mutant!(
    normal_texel_multiplied_into_the_colour,
    [Edit {
        files: PHONG_FS,
        from: "texelCoul = texture(laTextureCoul, st);",
        to: "texelCoul = texture(laTextureCoul, st) \
             * (iTexNorm != 0 ? texture(laTextureNorm, st) : vec4(1.0));",
    }],
    [(E12, Partial, &["normal-texel-in-colour"])]
);

mutant!(
    direct3d_spot_edges_swapped,
    [Edit {
        files: LIT,
        from: "smoothstep(cosOuter, cosInner, cosGamma)",
        to: "smoothstep(cosInner, cosOuter, cosGamma)",
    }],
    [(E13, Partial, &["direct3d-edges-swapped"])]
);

mutant!(
    spot_angle_used_as_radians,
    [Edit {
        files: LIT,
        from: "cos(radians(LightSource.spotAngleOuverture))",
        to: "cos(LightSource.spotAngleOuverture)",
    }],
    [(E13, Fail, &["angle-as-radians"])]
);

mutant!(
    per_light_ambient_left_out_of_the_fragment_shader,
    [Edit {
        files: PHONG_FS,
        from: "vec4 coul = FrontMaterial.ambient * LightSource.ambient[j];",
        to: "vec4 coul = vec4(0.0);",
    }],
    [(E1, Partial, &["no-light-ambient"])]
);

mutant!(
    discard_by_the_mean_of_the_channels,
    [Edit {
        files: FRAGMENTS,
        from: "if (length(texel",
        to: "if (dot(vec3(1.0 / 3.0), texel",
    }],
    [(E9, Partial, &["discard-by-mean"])]
);

// Two mistakes in two requirements: each found in its own, nothing else
// fails.

mutant!(
    half_vector_and_westward_slide,
    [
        Edit {
            files: LIT,
            from: "dot(unitaire(L + O, N), N)",
            to: "dot(L + O, N)"
        },
        Edit {
            files: FRAGMENTS,
            from: "- vec2(tempsGlissement, 0.0)",
            to: "+ vec2(tempsGlissement, 0.0)"
        },
    ],
    [
        (E3, Partial, &["half-vector-not-normalised"]),
        (E8, Fail, &["slide-west"]),
    ]
);

mutant!(
    no_per_light_ambient_and_direct3d_edges_swapped,
    [
        Edit {
            files: PHONG_FS,
            from: "vec4 coul = FrontMaterial.ambient * LightSource.ambient[j];",
            to: "vec4 coul = vec4(0.0);",
        },
        Edit {
            files: LIT,
            from: "smoothstep(cosOuter, cosInner, cosGamma)",
            to: "smoothstep(cosInner, cosOuter, cosGamma)",
        },
    ],
    [
        (E1, Partial, &["no-light-ambient"]),
        (E13, Partial, &["direct3d-edges-swapped"]),
    ]
);

mutant!(
    lights_in_world_space_and_heights_ten_times,
    [
        Edit {
            files: PHONG_VS,
            from: "(matrVisu * LightSource.position[j]).xyz - pos",
            to: "LightSource.position[j].xyz - pos",
        },
        Edit {
            files: EVAL,
            from: "p.y += 5.0 * h;",
            to: "p.y += 10.0 * h;"
        },
    ],
    [
        (E1, Fail, &["lights-in-world-space"]),
        (E10, Partial, &["heights-times-ten"]),
    ]
);

mutant!(
    discard_by_the_mean_and_bumped_normal_not_normalised,
    [
        Edit {
            files: FRAGMENTS,
            from: "if (length(texel",
            to: "if (dot(vec3(1.0 / 3.0), texel",
        },
        Edit {
            files: PHONG_FS,
            from: "return unitaire(N + dN, N);",
            to: "return N + dN;"
        },
    ],
    [
        (E9, Partial, &["discard-by-mean"]),
        (E11, Partial, &["bumped-normal-not-normalised"]),
    ]
);

mutant!(
    light_normalised_per_vertex_and_angle_as_radians,
    [
        Edit {
            files: PHONG_VS,
            from: "AttribsOut.lumiDir[j] = (matrVisu * LightSource.position[j]).xyz - pos;",
            to: "AttribsOut.lumiDir[j] = normalize((matrVisu * LightSource.position[j]).xyz - pos);",
        },
        Edit {
            files: LIT,
            from: "cos(radians(LightSource.spotAngleOuverture))",
            to: "cos(LightSource.spotAngleOuverture)",
        },
    ],
    [
        (E1, Partial, &["light-normalised-per-vertex"]),
        (E13, Fail, &["angle-as-radians"]),
    ]
);

// A pass needs evidence: a switch that changes nothing is "not
// implemented", a program that draws nothing "drew nothing".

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

// Files as students save them, in a folder of their own.

/// A copy of the course set in a fresh folder, each file passed through
/// `bytes`.
fn copied(tag: &str, bytes: impl Fn(&str, &str) -> Option<Vec<u8>>) -> PathBuf {
    let dir = output_dir().join("grader-files").join(tag);
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    let set = own_set();
    for f in lueur_gl::renderer::course::COURSE_FILES {
        if let Some(b) = bytes(f, set.source(f).unwrap()) {
            std::fs::write(dir.join(f), b).unwrap();
        }
    }
    dir
}

#[test]
fn files_with_a_byte_order_mark_and_crlf_are_graded_and_noted() {
    let dir = copied("bom", |_, text| {
        let mut b = vec![0xEF, 0xBB, 0xBF];
        b.extend(text.replace('\n', "\r\n").into_bytes());
        Some(b)
    });
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[]);
    assert!(
        report.notes.iter().any(|n| n.contains("byte-order mark")),
        "{:?}",
        report.notes
    );
}

#[test]
fn a_file_named_in_another_case_is_used_and_noted() {
    let dir = copied("case", |_, text| Some(text.as_bytes().to_vec()));
    std::fs::rename(
        dir.join("phong.sommets.glsl"),
        dir.join("Phong.sommets.glsl"),
    )
    .unwrap();
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[]);
    assert!(
        report
            .notes
            .iter()
            .any(|n| n.contains("Phong.sommets.glsl")),
        "{:?}",
        report.notes
    );
}

#[test]
fn a_missing_file_is_not_an_empty_one() {
    let dir = copied("missing", |f, text| {
        (f != "tess.eval.glsl").then(|| text.as_bytes().to_vec())
    });
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[(E10, NotImplemented, &["no-such-file"])]);
    let e10 = report.requirement(E10).unwrap();
    assert!(
        e10.sentence.contains("no such file") && !e10.sentence.contains("empty"),
        "{}",
        e10.sentence
    );
    // With a file of a close name, a teacher should look.
    std::fs::write(dir.join("tess.evaluation.glsl"), "#version 410\n").unwrap();
    let report = graded(CourseShaders::from_dir(&dir).unwrap());
    assert_verdicts(&report, &[(E10, NotJudged, &["no-such-file"])]);
    let e10 = report.requirement(E10).unwrap();
    assert!(
        e10.sentence.contains("tess.evaluation.glsl"),
        "{}",
        e10.sentence
    );
}

// The states themselves.

#[test]
fn every_mistake_of_the_reference_shows_in_a_state_of_its_requirement() {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let table = discernment(Arc::clone(&ctx.gl), &options).expect("the states draw");
    let mut unseen = Vec::new();
    for d in &table {
        println!(
            "{:?} {} {:?}: {:?} beyond {:.1} % mean {:.2}",
            d.knob,
            d.value,
            d.kind,
            d.state,
            100.0 * d.beyond,
            d.mean_steps
        );
        if matches!(d.kind, Kind::Mistake | Kind::Missing) && !d.told() && !d.knob.faint() {
            unseen.push(format!("{:?} {}", d.knob, d.value));
        }
    }
    assert!(unseen.is_empty(), "no state shows {unseen:?}");
}

#[test]
fn every_state_shows_its_requirement_s_switch() {
    let ctx = context();
    let options = GradeOptions {
        size: SIZE,
        ..GradeOptions::default()
    };
    let all = switches(Arc::clone(&ctx.gl), &options).expect("the states draw");
    for s in &all {
        println!(
            "{} {}: {:.1} %",
            s.state,
            s.requirement.label(),
            100.0 * s.changed
        );
    }
    for s in &all {
        // A spot or a bump the student's switch must visibly change in
        // each state, or a right shader would read as "not implemented";
        // the highlight's model is judged over all the program's states,
        // and the cube's small highlights move a few per cent.
        let least = if s.requirement == E3 { 0.03 } else { 0.05 };
        assert!(
            s.changed > least,
            "{}: {} barely changes the picture ({:.1} % of the pixels)",
            s.state,
            s.requirement.label(),
            100.0 * s.changed
        );
    }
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
