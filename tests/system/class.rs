//! The class grader, run as a teacher runs it: `check --class
//! SUBMISSIONS --out REPORT` on a small class built in a temporary
//! folder — a correct set (a copy of `shaders/course`), a mutant, a zip
//! holding its shaders one level down and an entry that climbs out with
//! `../`, an empty entry, one without shaders, one whose fragment shader
//! runs for minutes (timed out) and one whose fragment shader the driver
//! takes gigabytes to compile (out of memory) — first as a folder, then
//! as a zip into the same report, then with one student fixed. The
//! slow shaders stay slow on every run whatever Mesa's shader cache
//! holds: the endless loop runs, and the huge array carries a number of
//! this run's own, so its compile is never one the cache holds (any
//! program that once compiled it in full, whatever its limits, would
//! have left it there). One test,
//! run as one process tree; the children make their own contexts.

use std::io::Write as _;
use std::path::{Path, PathBuf};
use std::process::Command;

use lueur_gl::renderer::course::COURSE_FILES;
use zip::write::SimpleFileOptions;

/// A folder of its own under the system's temporary folder, removed on
/// drop.
struct Scratch(PathBuf);

impl Scratch {
    fn new(tag: &str) -> Self {
        let p = std::env::temp_dir().join(format!("lueur-class-{tag}-{}", std::process::id()));
        let _ = std::fs::remove_dir_all(&p);
        std::fs::create_dir_all(&p).unwrap();
        Self(p)
    }
}

impl Drop for Scratch {
    fn drop(&mut self) {
        let _ = std::fs::remove_dir_all(&self.0);
    }
}

fn course_dir() -> PathBuf {
    lueur::assets::default_shader_dir().join("course")
}

/// A copy of `shaders/course` in `dir`, with `edit` applied to the phong
/// fragment shader.
fn course_copy(dir: &Path, edit: impl Fn(String) -> String) {
    std::fs::create_dir_all(dir).unwrap();
    for f in COURSE_FILES {
        let text = std::fs::read_to_string(course_dir().join(f)).unwrap();
        let text = if f == "phong.fragments.glsl" {
            edit(text)
        } else {
            text
        };
        std::fs::write(dir.join(f), text).unwrap();
    }
}

/// Replaces `from` by `to` in `text`, which must hold it.
fn replace(text: String, from: &str, to: &str) -> String {
    assert!(
        text.contains(from),
        "the course's phong shader has `{from}`"
    );
    text.replacen(from, to, 1)
}

const OUTPUT: &str = "    FragColor = afficheNormales";

/// Every fragment loops two billion times: the first picture takes
/// minutes.
fn endless(text: String) -> String {
    replace(
        text,
        OUTPUT,
        "    float spin = 0.0;\n    for (int i = 0; i < 2000000000; i++)\n        \
         spin += sin(float(i) + gl_FragCoord.x) * 1e-12;\n    coul.r += spin;\n    \
         FragColor = afficheNormales",
    )
}

/// A local array of 65536 floats: llvmpipe takes minutes and gigabytes
/// to compile it (204 s and 2.8 GB measured). Its constant is this
/// run's own (the process and the clock), so Mesa's shader cache, which
/// keys on the shader's code, never holds it.
fn huge_array(text: String) -> String {
    let nanos = std::time::SystemTime::now()
        .duration_since(std::time::UNIX_EPOCH)
        .map_or(0, |d| d.subsec_nanos());
    let own = (std::process::id() ^ nanos) % 1_000_000 + 1;
    let text = replace(
        text,
        "void main()\n{\n",
        &format!(
            "void main()\n{{\n    float big[65536];\n    for (int i = 0; i < 65536; i++)\n        \
             big[i] = float(i) * tempsGlissement + {own}.0;\n"
        ),
    );
    replace(
        text,
        OUTPUT,
        "    coul.r += big[int(gl_FragCoord.x) % 65536] * 1e-9;\n    FragColor = afficheNormales",
    )
}

/// Blinn's half vector not normalised: E3 partial.
fn mutant(text: String) -> String {
    replace(text, "unitaire(L + O, N)", "(L + O)")
}

/// Writes `files` (name in the zip, bytes) as a zip at `path`.
fn write_zip(path: &Path, files: &[(String, Vec<u8>)]) {
    let mut w = zip::ZipWriter::new(std::fs::File::create(path).unwrap());
    let options = SimpleFileOptions::default().compression_method(zip::CompressionMethod::Deflated);
    for (name, bytes) in files {
        if name.ends_with('/') {
            w.add_directory(name.as_str(), options).unwrap();
        } else {
            w.start_file(name.as_str(), options).unwrap();
            w.write_all(bytes).unwrap();
        }
    }
    w.finish().unwrap();
}

/// Every file and folder under `dir`, as zip names relative to it.
fn zip_names(dir: &Path, prefix: &str, out: &mut Vec<(String, Vec<u8>)>) {
    let mut entries: Vec<PathBuf> = std::fs::read_dir(dir)
        .unwrap()
        .map(|e| e.unwrap().path())
        .collect();
    entries.sort();
    for p in entries {
        let name = format!("{prefix}{}", p.file_name().unwrap().to_str().unwrap());
        if p.is_dir() {
            out.push((format!("{name}/"), Vec::new()));
            zip_names(&p, &format!("{name}/"), out);
        } else {
            out.push((name, std::fs::read(&p).unwrap()));
        }
    }
}

/// The class: its folder, and the same as a zip.
fn make_class(root: &Path) -> (PathBuf, PathBuf) {
    let class = root.join("class");
    course_copy(&class.join("ada"), |t| t);
    course_copy(&class.join("bob"), mutant);
    course_copy(&class.join("hang"), endless);
    course_copy(&class.join("hog"), huge_array);
    std::fs::create_dir_all(class.join("empty")).unwrap();
    std::fs::create_dir_all(class.join("nothing").join("src")).unwrap();
    std::fs::write(class.join("nothing").join("rapport.txt"), "TP3").unwrap();
    std::fs::write(
        class.join("nothing").join("src").join("main.cpp"),
        "int main() {}\n",
    )
    .unwrap();
    // Carol zipped her TP: the shaders one level down, and a name that
    // climbs out of the zip.
    let mut carol = Vec::new();
    for f in COURSE_FILES {
        carol.push((
            format!("TP3/nuanceurs/{f}"),
            std::fs::read(course_dir().join(f)).unwrap(),
        ));
    }
    carol.push(("../../evil.glsl".to_string(), b"#version 410\n".to_vec()));
    write_zip(&class.join("carol.zip"), &carol);

    let mut all = Vec::new();
    zip_names(&class, "", &mut all);
    let zipped = root.join("class.zip");
    write_zip(&zipped, &all);
    (class, zipped)
}

/// Runs the class grader on `submissions` into `out`: its stdout.
fn grade(submissions: &Path, out: &Path) -> String {
    let output = Command::new(crate::check_cli::check_binary())
        .arg("--class")
        .arg(submissions)
        .arg("--out")
        .arg(out)
        .args(["--size", "64", "--software", "--jobs", "2"])
        .args(["--time-limit", "30", "--memory-limit", "400"])
        .output()
        .expect("the grader starts");
    let stdout = String::from_utf8_lossy(&output.stdout).into_owned();
    let stderr = String::from_utf8_lossy(&output.stderr);
    assert_eq!(output.status.code(), Some(0), "{stdout}\n{stderr}");
    stdout
}

fn read(path: &Path) -> String {
    std::fs::read_to_string(path).unwrap_or_else(|e| panic!("{}: {e}", path.display()))
}

/// The CSV's row of `id`.
fn row<'a>(csv: &'a str, id: &str) -> &'a str {
    csv.lines()
        .find(|l| l.starts_with(&format!("{id},")) || l.starts_with(&format!("\"{id}")))
        .unwrap_or_else(|| panic!("no row for {id}:\n{csv}"))
}

/// The index's run line.
fn run_line(index: &str) -> &str {
    index
        .lines()
        .find(|l| l.starts_with("<p class=\"run\">"))
        .expect("the index tells its run")
}

/// The lines of two indexes that differ.
fn differing<'a>(a: &'a str, b: &'a str) -> Vec<(&'a str, &'a str)> {
    assert_eq!(a.lines().count(), b.lines().count(), "{a}\n----\n{b}");
    a.lines().zip(b.lines()).filter(|(x, y)| x != y).collect()
}

/// Every path under `dir` whose name is `name`.
fn find(dir: &Path, name: &str, out: &mut Vec<PathBuf>) {
    for e in std::fs::read_dir(dir).unwrap().flatten() {
        let p = e.path();
        if p.file_name().is_some_and(|n| n == name) {
            out.push(p.clone());
        }
        if p.is_dir() && !p.is_symlink() {
            find(&p, name, out);
        }
    }
}

const PASS: &str = "5,5,2,3,2,2,7,3,3,5,37,pass,pass,pass,pass,pass,pass,pass,pass,pass,pass";

#[test]
fn a_class_is_graded_each_submission_isolated_the_same_every_time() {
    let s = Scratch::new("run");
    // Everything under two folders, so that a `../../` written anywhere
    // would still land under the scratch folder, where it is looked for.
    let root = s.0.join("a").join("b");
    std::fs::create_dir_all(&root).unwrap();
    let (class, zipped) = make_class(&root);
    let out = root.join("report");

    // 1. The folder.
    let told = grade(&class, &out);
    assert!(
        told.contains("class: 7 submissions: 5 graded this run, 0 unchanged"),
        "{told}"
    );
    let csv = read(&out.join("grades.csv"));
    let index = read(&out.join("index.html"));
    assert!(
        csv.starts_with("student,E1,E2,E3,E7,E8,E9,E10,E11,E12,E13,total,E1 verdict,"),
        "{csv}"
    );
    let ids: Vec<&str> = csv
        .lines()
        .skip(1)
        .map(|l| l.split(',').next().unwrap())
        .collect();
    assert_eq!(
        ids,
        ["ada", "bob", "carol", "empty", "hang", "hog", "nothing"],
        "one row per student, sorted"
    );
    assert_eq!(row(&csv, "ada"), format!("ada,{PASS},"));
    assert_eq!(
        row(&csv, "bob"),
        "bob,5,5,1,3,2,2,7,3,3,5,36,pass,pass,partial,pass,pass,pass,pass,pass,pass,pass,"
    );
    assert_eq!(
        row(&csv, "carol"),
        format!(
            "carol,{PASS},\"in carol.zip: ../../evil.glsl: the name climbs out with `..`, \
             refused\""
        )
    );
    let empty = ",".repeat(22);
    assert_eq!(
        row(&csv, "empty"),
        format!("empty{empty}no shaders found: the entry is empty")
    );
    assert_eq!(
        row(&csv, "nothing"),
        format!("nothing{empty}\"no shaders found: it holds 2 files: rapport.txt, src/main.cpp\"")
    );
    assert_eq!(
        row(&csv, "hang"),
        format!(
            "hang{empty}\"timed out: stopped at the 30 s limit while drawing and judging the \
             requirements (built: gouraud, phong, terrain)\""
        )
    );
    let hog = row(&csv, "hog");
    assert!(
        hog.starts_with(&format!(
            "hog{empty}\"out of memory: stopped past the 400 MiB limit while"
        )),
        "{hog}"
    );
    for part in [
        "7 students: 3 graded, 2 no shaders found, 1 timed out, 1 out of memory",
        "<td>E3</td><td>Phong and Blinn specular</td><td>2</td><td>2</td><td>1</td>",
        "67 %",
        "half-vector-not-normalised</span></td><td>1</td><td>bob</td>",
        "<a href=\"students/ada/report/index.html\">ada</a>",
        "<a href=\"students/hang/grade.log\">hang</a>",
        "shaders in TP3/nuanceurs",
        "<li>ada and carol: 100 %</li>",
    ] {
        assert!(index.contains(part), "{part}\n{index}");
    }
    for student in ["ada", "bob", "carol"] {
        let report = out
            .join("students")
            .join(student)
            .join("report")
            .join("index.html");
        assert!(report.is_file(), "{}", report.display());
    }
    let mut evil = Vec::new();
    find(&s.0, "evil.glsl", &mut evil);
    assert!(
        evil.is_empty(),
        "nothing written outside the report: {evil:?}"
    );
    assert!(!out.join(".work").exists(), "the scratch folder is removed");

    // 2. The same class as a zip, into the same report: nothing changed,
    // nothing graded again, the same CSV and the same index but for the
    // run's line.
    let told = grade(&zipped, &out);
    assert!(
        told.contains("class: 7 submissions: 0 graded this run, 5 unchanged"),
        "{told}"
    );
    assert_eq!(
        read(&out.join("grades.csv")),
        csv,
        "the same CSV, byte for byte"
    );
    let again = read(&out.join("index.html"));
    let changed = differing(&index, &again);
    assert_eq!(changed.len(), 1, "{changed:?}");
    assert_eq!(changed[0].0, run_line(&index));
    assert!(
        run_line(&again).contains(
            "class.zip: 7 submissions; graded this run: none; unchanged since the last run in \
             this folder, not graded again: 5."
        ),
        "{}",
        run_line(&again)
    );

    // 3. Bob fixes his shader, Ada's last result is lost, and Ada's
    // folder gets a link out of it: those two are graded again, Ada to
    // the same row, and the link is not followed.
    course_copy(&class.join("bob"), |t| t);
    std::fs::remove_file(out.join("students").join("ada").join("result.json")).unwrap();
    #[cfg(unix)]
    std::os::unix::fs::symlink(
        course_dir().join("phong.sommets.glsl"),
        class.join("ada").join("Phong.sommets.glsl.bak"),
    )
    .unwrap();
    let told = grade(&class, &out);
    assert!(
        told.contains("class: 7 submissions: 2 graded this run, 3 unchanged"),
        "{told}"
    );
    let csv3 = read(&out.join("grades.csv"));
    assert_eq!(row(&csv3, "bob"), format!("bob,{PASS},"));
    #[cfg(unix)]
    assert_eq!(
        row(&csv3, "ada"),
        format!(
            "ada,{PASS},\"Phong.sommets.glsl.bak: a link out of the submission (to {}), not \
             followed\"",
            std::fs::canonicalize(course_dir().join("phong.sommets.glsl"))
                .unwrap()
                .display()
        )
    );
    for id in ["carol", "empty", "hang", "hog", "nothing"] {
        assert_eq!(row(&csv3, id), row(&csv, id), "{id}");
    }
    let index3 = read(&out.join("index.html"));
    assert!(
        run_line(&index3).contains(
            "graded this run: ada, bob; unchanged since the last run in this folder, not graded \
             again: 3."
        ),
        "{}",
        run_line(&index3)
    );
}
