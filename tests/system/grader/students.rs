//! The student-like sets of `tests/students/`, each held to the verdicts
//! of its `expected.txt` and to the mistakes its non-passing verdicts must
//! name.

use super::*;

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
