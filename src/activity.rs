//! What the viewer is doing, in words, for whoever watches it from
//! outside the frame: the headless run's time limit (`--time-limit`),
//! whose watchdog thread says where the run was when it stopped it, and
//! the window, which reports a frame slower than [`SLOW_FRAME_SECS`]. The
//! driver cannot be interrupted inside a call (a student's shader can
//! take minutes to compile), so naming the program it was given is all a
//! watcher can do. Plain text behind a lock: no GL here.

use std::fmt;
use std::path::Path;
use std::sync::{Arc, Mutex};

use lueur_core::extract::FrameData;
use lueur_core::settings::{Illumination, TerrainMesh};
use lueur_gl::CourseProgram;

use crate::app::App;

/// A frame longer than this is reported in the panel and the log.
pub const SLOW_FRAME_SECS: f64 = 1.0;

/// What the app is doing now, shared with a watcher on another thread.
#[derive(Clone, Default)]
pub struct Activity(Arc<Mutex<String>>);

impl Activity {
    /// Says what the app is doing from now on.
    pub fn set(&self, text: String) {
        if let Ok(mut now) = self.0.lock() {
            *now = text;
        }
    }

    /// What the app said it is doing (empty before it said anything).
    pub fn get(&self) -> String {
        self.0.lock().map(|s| s.clone()).unwrap_or_default()
    }
}

impl fmt::Debug for Activity {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.debug_tuple("Activity").field(&self.get()).finish()
    }
}

/// Two handles are equal when they share one activity.
impl PartialEq for Activity {
    fn eq(&self, other: &Self) -> bool {
        Arc::ptr_eq(&self.0, &other.0)
    }
}

impl Eq for Activity {}

/// `name` in `dir`, or as built into the binary.
fn file_in(dir: Option<&Path>, name: &str) -> String {
    match dir {
        Some(d) => d.join(name).display().to_string(),
        None => format!("{name} (built in)"),
    }
}

impl App {
    /// The programs `frame` is drawn with, with their files: the course's
    /// (`the course's phong program (nuanceurs/phong.sommets.glsl, …)`)
    /// or lueur's.
    pub fn programs_of(&self, frame: &FrameData) -> String {
        let mut programs: Vec<String> = Vec::new();
        let mut add = |p: String| {
            if !programs.contains(&p) {
                programs.push(p);
            }
        };
        if let Some(course) = self.renderer.course_shaders() {
            let dir = Some(course.dir());
            let mut add_course = |p: CourseProgram| {
                let files: Vec<String> = p.files().iter().map(|f| file_in(dir, f)).collect();
                add(format!(
                    "the course's {} program ({})",
                    p.label(),
                    files.join(", ")
                ));
            };
            if frame.terrain.is_some() {
                add_course(CourseProgram::Terrain);
            }
            for d in &frame.draws {
                let illumination = frame.vars[d.slot as usize].switches.illumination;
                add_course(CourseProgram::for_illumination(illumination));
            }
        } else {
            let dir = self.renderer.shaders().dir();
            let files = |names: &[&str]| -> String {
                let files: Vec<String> = names.iter().map(|n| file_in(dir, n)).collect();
                files.join(", ")
            };
            if let Some(t) = &frame.terrain {
                let grid = t.mesh == TerrainMesh::Grid || !self.renderer.limits().tessellation;
                add(if grid {
                    format!(
                        "lueur's terrain program ({})",
                        files(&["terrain_grid.vert", "terrain.frag"])
                    )
                } else {
                    format!(
                        "lueur's terrain program ({})",
                        files(&[
                            "terrain.vert",
                            "terrain.tesc",
                            "terrain.tese",
                            "terrain.frag"
                        ])
                    )
                });
            }
            for d in &frame.draws {
                let illumination = frame.vars[d.slot as usize].switches.illumination;
                add(if frame.config.floor {
                    format!(
                        "lueur's floor program ({})",
                        files(&["main.vert", "floor.frag"])
                    )
                } else {
                    let name = match illumination {
                        Illumination::Gouraud => "Gouraud",
                        Illumination::Phong => "Phong",
                    };
                    format!(
                        "lueur's {name} program ({})",
                        files(&["main.vert", "main.frag"])
                    )
                });
            }
        }
        if programs.is_empty() {
            return "only the axes and the light markers".to_string();
        }
        programs.join(" and ")
    }

    /// Tells the panel and the log that the last frame took `secs`, when
    /// that is over [`SLOW_FRAME_SECS`], naming the programs it drew with.
    pub fn note_frame_time(&mut self, secs: f64) {
        if secs <= SLOW_FRAME_SECS {
            return;
        }
        let m = format!(
            "a frame took {secs:.1} s, drawing with {}",
            self.programs_of(&self.frame)
        );
        log::warn!("{m}");
        self.messages.push(m);
    }
}
