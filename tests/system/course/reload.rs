//! A reload keeps the last good course program and takes a fixed one, and
//! a folder broken at start runs until its fix is picked up.

use super::*;

#[test]
fn a_reload_keeps_the_last_good_course_program_and_takes_a_fixed_one() {
    let ctx = context();
    let dir = course_copy("reload");
    let options = lueur::AppOptions {
        course_shaders: Some(dir.clone()),
        ..lueur::AppOptions::default()
    };
    let mut app = lueur::App::new(Arc::clone(&ctx.gl), &options).expect("starts");
    assert!(
        !app.res.light_model.two_side,
        "the course's twoSide is false"
    );
    set(&mut app, |s| s.model = ModelKind::Sphere);
    let good = picture(&mut app);
    let program = app.renderer.main_program_id();
    assert!(program.is_some());
    let frag = dir.join("phong.fragments.glsl");
    let source = std::fs::read_to_string(&frag).unwrap();
    let broken = source.replacen(
        "coul = clamp(coul, 0.0, 1.0);",
        "coul = clamp(coul, 0.0, 1.0)\n    oops;",
        1,
    );
    std::fs::write(&frag, &broken).unwrap();
    let line = broken.lines().position(|l| l.contains("oops")).unwrap() + 1;
    assert!(!app.reload_shaders());
    let err = app
        .renderer
        .last_error()
        .expect("kept for the panel")
        .to_string();
    assert!(
        err.contains(&format!("phong.fragments.glsl:{line}:")),
        "{err}"
    );
    assert_eq!(
        app.renderer.main_program_id(),
        program,
        "the last good program stays"
    );
    assert_eq!(picture(&mut app), good);
    // A brighter material proves the fixed file is the one drawing.
    std::fs::write(
        &frag,
        source.replace("coul * texelCoul", "vec4(1.0, 0.0, 1.0, 1.0)"),
    )
    .unwrap();
    assert!(app.reload_shaders());
    assert_eq!(app.renderer.last_error(), None);
    let fixed = picture(&mut app);
    assert!(fixed.rgb().iter().any(|p| p == &[1.0, 0.0, 1.0]));
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn a_folder_broken_at_start_runs_and_its_fix_is_picked_up() {
    let ctx = context();
    let dir = course_copy("broken-start");
    let frag = dir.join("phong.fragments.glsl");
    let source = std::fs::read_to_string(&frag).unwrap();
    std::fs::write(&frag, source.replace("FragColor =", "FragColour =")).unwrap();
    let options = lueur::AppOptions {
        course_shaders: Some(dir.clone()),
        ..lueur::AppOptions::default()
    };
    let mut app = lueur::App::new(Arc::clone(&ctx.gl), &options).expect("runs anyway");
    assert!(
        app.messages
            .iter()
            .any(|m| m.contains("phong.fragments.glsl")),
        "{:?}",
        app.messages
    );
    set(&mut app, |s| s.model = ModelKind::Sphere);
    let empty = picture(&mut app);
    assert!(
        empty.rgb().iter().all(|p| p == &[0.2; 3]),
        "nothing builds, nothing is drawn"
    );
    assert!(!app.reload_shaders(), "still broken: the reload says so");
    std::fs::write(&frag, &source).unwrap();
    assert!(app.reload_shaders());
    assert!(picture(&mut app).rgb().iter().any(|p| p != &[0.2; 3]));
    assert_eq!(app.renderer.last_error(), None);
    let _ = std::fs::remove_dir_all(dir);
}
