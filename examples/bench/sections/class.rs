//! Grading a class: a generated class of [`CLASS_SIZE`] submissions —
//! `shaders/course`, the first [`STUDENT_SETS`] student sets of
//! `tests/students/`, mutants of
//! `shaders/course` with one mistake each, two whose fragment shader runs
//! for minutes and two that llvmpipe takes gigabytes to compile, an empty
//! entry and one without shaders — graded by the `check` binary beside
//! the bench at 1 and at 2 processes, each run into a fresh report (so
//! nothing is taken from a last run), with Mesa's shader cache off in the
//! children (each student's shaders are new to the driver, as in a real
//! class). Rows: each submission's wall time and peak memory, and the
//! whole class's wall time, per number of processes.

use std::path::{Path, PathBuf};
use std::time::Duration;

use anyhow::Context as _;
use lueur::class::{ClassOptions, Event, Grader, RunLimits, grade_class};
use lueur_gl::renderer::course::COURSE_FILES;

use crate::context::Bench;
use crate::row::{Row, Section};

/// Submissions in the generated class.
pub const CLASS_SIZE: usize = 30;

/// Student sets of `tests/students/` taken into the class.
pub const STUDENT_SETS: usize = 8;

/// Processes the class is graded with.
pub const PROCESSES: [usize; 2] = [1, 2];

/// The bench's limits: a grade at the default size takes 13 to 30 s
/// here in a debug build with the cache off (less in release), so the
/// hanging ones are stopped at 60 s rather than the default 120 s, and
/// the memory limit of 1 GiB (against the default 2 GiB; a grade peaks
/// at 300 to 650 MiB) stops the large arrays' compile before the clock.
pub const LIMITS: RunLimits = RunLimits {
    time: Duration::from_secs(60),
    memory_bytes: 1 << 30,
};

/// The scene of the whole class's row.
pub const WHOLE: &str = "whole class";

/// One mistake each: the file, the text and its replacement (from the
/// grader's tests).
const MUTANTS: &[(&str, &str, &str)] = &[
    (
        "phong.fragments.glsl",
        "dot(unitaire(L + O, N), N)",
        "dot(L + O, N)",
    ),
    ("phong.fragments.glsl", "reflect(-L, N)", "reflect(L, N)"),
    (
        "phong.fragments.glsl",
        "vec3 N = unitaire(AttribsIn.normale, vec3(0.0, 0.0, 1.0));",
        "vec3 N = AttribsIn.normale;",
    ),
    (
        "phong.sommets.glsl",
        "(matrVisu * LightSource.position[j]).xyz - pos",
        "LightSource.position[j].xyz - pos",
    ),
    (
        "gouraud.sommets.glsl",
        "vec3 N = unitaire(matrNormale * Normal, vec3(0.0, 0.0, 1.0));",
        "vec3 N = matrNormale * Normal;",
    ),
    (
        "phong.fragments.glsl",
        "coul * texelCoul;",
        "(iTexCoul != 0 ? texelCoul : coul);",
    ),
    ("gouraud.fragments.glsl", "coul *= texel;", "coul = texel;"),
    (
        "phong.fragments.glsl",
        "- vec2(tempsGlissement, 0.0)",
        "+ vec2(tempsGlissement, 0.0)",
    ),
    ("phong.fragments.glsl", "discard;", ";"),
    ("gouraud.fragments.glsl", "discard;", ";"),
    (
        "tess.eval.glsl",
        "texture(laTextureHauteur, st)",
        "texture(laTextureHauteur, gl_TessCoord.xy)",
    ),
    ("tess.eval.glsl", "p.y += 5.0 * h;", "p.y += 10.0 * h;"),
    ("gouraud.sommets.glsl", "reflect(-L, N)", "reflect(L, N)"),
    ("phong.fragments.glsl", "if (utiliseSpot)", "if (false)"),
    (
        "gouraud.sommets.glsl",
        "dot(unitaire(L + O, N), N)",
        "dot(L + O, N)",
    ),
];

const OUTPUT: &str = "    FragColor = afficheNormales";

/// Writes the course set with `edit` applied to `file` into `dir`.
fn write_set(
    dir: &Path,
    file: &str,
    edit: impl Fn(&str) -> anyhow::Result<String>,
) -> anyhow::Result<()> {
    std::fs::create_dir_all(dir).with_context(|| format!("{}", dir.display()))?;
    let course = lueur::assets::default_shader_dir().join("course");
    for f in COURSE_FILES {
        let text = std::fs::read_to_string(course.join(f))
            .with_context(|| format!("{}", course.join(f).display()))?;
        let text = if f == file { edit(&text)? } else { text };
        std::fs::write(dir.join(f), text).with_context(|| format!("{}", dir.display()))?;
    }
    Ok(())
}

fn replaced(text: &str, from: &str, to: &str) -> anyhow::Result<String> {
    anyhow::ensure!(text.contains(from), "the course's shaders have no `{from}`");
    Ok(text.replacen(from, to, 1))
}

/// Generates the class in `dir`: its number of submissions.
pub fn make_class(dir: &Path) -> anyhow::Result<usize> {
    let _ = std::fs::remove_dir_all(dir);
    std::fs::create_dir_all(dir).with_context(|| format!("{}", dir.display()))?;
    write_set(&dir.join("course"), "", |t| Ok(t.to_string()))?;
    let students = PathBuf::from(env!("CARGO_MANIFEST_DIR"))
        .join("tests")
        .join("students");
    let mut sets: Vec<PathBuf> = std::fs::read_dir(&students)
        .with_context(|| format!("{}", students.display()))?
        .filter_map(Result::ok)
        .map(|e| e.path())
        .filter(|p| p.is_dir())
        .collect();
    sets.sort();
    // The class's size stays fixed as student sets are added: the first
    // ones, in name order.
    sets.truncate(STUDENT_SETS);
    for set in sets {
        let name = set
            .file_name()
            .map_or_else(String::new, |n| n.to_string_lossy().into_owned());
        let to = dir.join(format!("set-{name}"));
        std::fs::create_dir_all(&to)?;
        for f in COURSE_FILES {
            if set.join(f).is_file() {
                std::fs::copy(set.join(f), to.join(f))?;
            }
        }
    }
    for (i, (file, from, to)) in MUTANTS.iter().enumerate() {
        write_set(&dir.join(format!("mutant-{:02}", i + 1)), file, |t| {
            replaced(t, from, to)
        })?;
    }
    for i in 1..=2 {
        write_set(
            &dir.join(format!("hang-{i}")),
            "phong.fragments.glsl",
            |t| {
                replaced(
                    t,
                    OUTPUT,
                    "    float spin = 0.0;\n    for (int i = 0; i < 2000000000; i++)\n        \
                 spin += sin(float(i) + gl_FragCoord.x) * 1e-12;\n    coul.r += spin;\n    \
                 FragColor = afficheNormales",
                )
            },
        )?;
        write_set(&dir.join(format!("hog-{i}")), "phong.fragments.glsl", |t| {
            let t = replaced(
                t,
                "void main()\n{\n",
                "void main()\n{\n    float big[65536];\n    for (int i = 0; i < 65536; i++)\n        \
                 big[i] = float(i) * tempsGlissement;\n",
            )?;
            replaced(
                &t,
                OUTPUT,
                "    coul.r += big[int(gl_FragCoord.x) % 65536] * 1e-9;\n    FragColor = afficheNormales",
            )
        })?;
    }
    std::fs::create_dir_all(dir.join("empty"))?;
    std::fs::create_dir_all(dir.join("no-shaders"))?;
    std::fs::write(dir.join("no-shaders").join("rapport.txt"), "TP3\n")?;
    let n = std::fs::read_dir(dir)?.count();
    Ok(n)
}

/// The `check` binary next to the bench's, if it is there.
fn check_binary() -> Option<PathBuf> {
    std::env::current_exe()
        .ok()
        .and_then(|p| {
            p.parent()
                .map(|d| d.join(format!("check{}", std::env::consts::EXE_SUFFIX)))
        })
        .filter(|p| p.is_file())
}

/// Grades the generated class at each number of processes.
pub fn class(b: &mut Bench) -> anyhow::Result<()> {
    let steps = (CLASS_SIZE * PROCESSES.len()) as u64;
    let Some(check) = check_binary() else {
        b.notes.push(
            "Class numbers skipped: no check binary next to the bench \
             (build it with `cargo build --release --examples`)."
                .into(),
        );
        b.progress.inc(steps);
        return Ok(());
    };
    let root = std::env::temp_dir().join(format!("lueur-bench-class-{}", std::process::id()));
    let submissions = root.join("submissions");
    let size = make_class(&submissions)?;
    let mut args = vec![
        "--size".to_string(),
        lueur::grade::GradeOptions::default().size.to_string(),
    ];
    if b.plan.software {
        args.push("--software".into());
    }
    for jobs in PROCESSES {
        let options = ClassOptions {
            submissions: submissions.clone(),
            out: root.join(format!("report-{jobs}")),
            jobs,
            limits: LIMITS,
            grader: Grader {
                program: check.clone(),
                args: args.clone(),
                env: vec![("MESA_SHADER_CACHE_DISABLE".into(), "true".into())],
            },
        };
        let _ = std::fs::remove_dir_all(&options.out);
        let variant = format!("{jobs} process{}", if jobs == 1 { "" } else { "es" });
        let progress = &b.progress;
        let mut done = 0;
        let run = grade_class(&options, |e| {
            if let Event::Done { id, label, .. } = e {
                progress.set_message(format!("class, {variant}: {id} {label}"));
                progress.inc(1);
                done += 1;
            }
        })
        .map_err(anyhow::Error::msg)?;
        // The entries without shaders are no step of their own.
        b.progress.inc((CLASS_SIZE as u64).saturating_sub(done));
        for s in &run.students {
            let Some(r) = s.run else { continue };
            b.rows.push(Row {
                param: jobs as f64,
                value: Some(r.wall.as_secs_f64()),
                peak_mib: r.peak_bytes.map(|p| p as f64 / f64::from(1 << 20)),
                note: s.outcome.label().into(),
                ..Row::new(Section::Class, s.id.clone(), variant.clone())
            });
        }
        b.rows.push(Row {
            param: jobs as f64,
            value: Some(run.wall.as_secs_f64()),
            note: format!("{size} submissions"),
            ..Row::new(Section::Class, WHOLE, variant.clone())
        });
        b.say(format!(
            "class of {size} at {variant}: {:.0} s",
            run.wall.as_secs_f64()
        ));
    }
    let _ = std::fs::remove_dir_all(&root);
    Ok(())
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn the_generated_class_has_its_size_and_every_mutant_applies() {
        let dir =
            std::env::temp_dir().join(format!("lueur-bench-class-test-{}", std::process::id()));
        assert_eq!(make_class(&dir).unwrap(), CLASS_SIZE);
        let course = lueur::assets::default_shader_dir().join("course");
        for i in 1..=MUTANTS.len() {
            let m = dir.join(format!("mutant-{i:02}"));
            let differ = COURSE_FILES.iter().filter(|f| {
                std::fs::read(m.join(f)).unwrap() != std::fs::read(course.join(f)).unwrap()
            });
            assert_eq!(differ.count(), 1, "{}", m.display());
        }
        let _ = std::fs::remove_dir_all(&dir);
    }
}
