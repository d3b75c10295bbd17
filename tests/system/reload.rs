//! Live shader editing: a broken shader is reported with its file and
//! line, the last good program keeps drawing, an empty file (an editor
//! mid-save) is not a crash, and a fixed shader is picked up. The file
//! watcher notices a save.

use std::path::PathBuf;
use std::time::{Duration, Instant};

use lueur::picture::Picture;

use crate::support::*;

fn shader_copy(tag: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("lueur-shaders-{tag}-{}", std::process::id()));
    let _ = std::fs::remove_dir_all(&dir);
    std::fs::create_dir_all(&dir).unwrap();
    for f in lueur_gl::shader::SHADER_FILES {
        std::fs::copy(lueur::assets::default_shader_dir().join(f), dir.join(f)).unwrap();
    }
    dir
}

#[test]
fn a_broken_shader_keeps_the_last_good_program_and_a_fixed_one_is_used() {
    let ctx = context();
    let dir = shader_copy("reload");
    let options = lueur::AppOptions {
        shader_dir: Some(dir.clone()),
        ..lueur::AppOptions::default()
    };
    let mut app = lueur::App::new(std::sync::Arc::clone(&ctx.gl), &options).expect("starts");
    app.res.settings.show_axes = false;
    app.step(0.0);
    let good = render_picture(&mut app, 96, 96);
    let program = app.renderer.main_program_id();
    let frag = dir.join("main.frag");
    let source = std::fs::read_to_string(&frag).unwrap();

    // A syntax error on a known line.
    let broken = source.replacen(
        "coul *= texelCoul;",
        "coul *= texelCoul // missing semicolon\n    oops;",
        1,
    );
    std::fs::write(&frag, &broken).unwrap();
    let bad_line = broken.lines().position(|l| l.contains("oops;")).unwrap() + 1;
    assert!(!app.reload_shaders());
    let err = app
        .renderer
        .last_error()
        .expect("the error is kept for the panel")
        .to_string();
    assert!(err.contains("main.frag"), "{err}");
    assert!(
        err.contains(&format!(":{bad_line}:")) || err.contains(&format!(":{}:", bad_line - 1)),
        "line {bad_line}: {err}"
    );
    assert!(app.messages.last().is_some_and(|m| m.contains("main.frag")));
    assert_eq!(
        app.renderer.main_program_id(),
        program,
        "the last good program stays"
    );
    // The next frame still renders, with the last good program.
    let kept = render_picture(&mut app, 96, 96);
    assert_same("reload-broken", &kept, &good);

    // An empty file, as an editor may leave it mid-save.
    std::fs::write(&frag, "").unwrap();
    assert!(!app.reload_shaders());
    assert!(app.renderer.last_error().unwrap().contains("empty"));
    let kept = render_picture(&mut app, 96, 96);
    assert_same("reload-empty", &kept, &good);

    // Fixed, and changed: every fragment at half brightness.
    let halved = source
        .replacen(
            "FragColor = AFFICHE_NORMALES",
            "FragColor = 0.5 * (AFFICHE_NORMALES",
            1,
        )
        .replacen(": coul;", ": coul);", 1);
    assert_ne!(halved, source);
    std::fs::write(&frag, &halved).unwrap();
    assert!(app.reload_shaders(), "{:?}", app.renderer.last_error());
    assert!(app.renderer.last_error().is_none());
    let dimmer = render_picture(&mut app, 96, 96);
    assert_ne!(app.renderer.main_program_id(), program, "a new program");
    let lum = |p: &Picture| p.rgb().iter().map(|c| c[1]).sum::<f32>();
    assert!(lum(&dimmer) < lum(&good), "the new program is used");
    let _ = std::fs::remove_dir_all(dir);
}

#[test]
fn the_watcher_notices_a_save() {
    let dir = shader_copy("watch");
    let mut watcher = lueur::watch::ShaderWatcher::new(&dir).expect("watching");
    assert!(!watcher.poll());
    std::fs::write(
        dir.join("main.vert"),
        std::fs::read_to_string(dir.join("main.vert")).unwrap() + "\n",
    )
    .unwrap();
    let start = Instant::now();
    let mut seen = false;
    while start.elapsed() < Duration::from_secs(5) {
        if watcher.poll() {
            seen = true;
            break;
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    assert!(seen, "no change reported within 5 s");
    assert!(!watcher.poll(), "one reload per burst");
    let _ = std::fs::remove_dir_all(dir);
}
