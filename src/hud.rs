//! The window's panel (egui over the GL scene): what state the viewer is
//! in, editable through the same commands as the keys, whether the keys
//! are the view's shortcuts or typing in one of its fields, the frame
//! time, shader errors, and the key help (F1) drawn from the one key
//! table. What a key does differently where the viewer runs (the app's
//! [`KeyNotes`](crate::key_notes::KeyNotes): a browser has no tessellation
//! shaders, no polygon mode, no tab to close) is said beside it in both,
//! and a control whose command is unavailable is greyed out.

use std::sync::Arc;

use egui::{Color32, ComboBox, RichText, Slider};
use lueur_core::camera_control::CAMERA_KEYS;
use lueur_core::commands::{KEY_TABLE, MOUSE_TABLE, key_of};
use lueur_core::{Command, InputEvent, SetValue};
use winit::event::{ElementState, WindowEvent};
use winit::window::Window;

use crate::app::App;
use crate::key_notes::KeyNotes;

mod panel;
use panel::panel;

/// Weight of the newest frame in the smoothed frame time.
const SMOOTHING: f64 = 0.05;

/// Scale of the panel relative to egui's default size.
const PANEL_ZOOM: f32 = 0.8;

/// Messages shown at most.
const SHOWN_MESSAGES: usize = 4;

/// The panel and its painter.
pub struct Hud {
    ctx: egui::Context,
    state: egui_winit::State,
    painter: egui_glow::Painter,
    frame_ms: f64,
    output: Option<egui::FullOutput>,
    check: Option<LiveView>,
}

/// What the panel shows of the grader's check of a course folder (see
/// `lueur::live`, the native viewer's).
#[derive(Clone, Debug, PartialEq)]
pub struct LiveView {
    /// One line per requirement shown whose verdict is known, with it.
    pub lines: Vec<(crate::grade::Verdict, String)>,
    /// Some verdicts are being computed.
    pub checking: bool,
    /// Said instead, or after: the view shows no requirement, the check
    /// could not run.
    pub note: Option<String>,
}

impl LiveView {
    /// The lines and the note, one a line, as the terminal shows them
    /// (`None` while checking: the answer is not complete).
    pub fn said(&self) -> Option<String> {
        if self.checking {
            return None;
        }
        let lines: Vec<&str> = self
            .lines
            .iter()
            .map(|(_, l)| l.as_str())
            .chain(self.note.as_deref())
            .collect();
        Some(lines.join("\n"))
    }
}

/// A label with the key that does the same, e.g. "Blinn (r)".
fn keyed(text: &str, command: Command) -> String {
    match key_of(command) {
        Some("slash") => format!("{text} (/)"),
        Some(k) => format!("{text} ({k})"),
        None => text.to_string(),
    }
}

impl Hud {
    /// Makes the panel for a window whose GL context is current.
    pub fn new(window: &Window, gl: Arc<glow::Context>) -> Result<Self, String> {
        let ctx = egui::Context::default();
        // A little smaller than egui's default, so the panel leaves the
        // model in view in the course's 900×600 window.
        ctx.set_zoom_factor(PANEL_ZOOM);
        let state = egui_winit::State::new(
            ctx.clone(),
            egui::ViewportId::ROOT,
            window,
            Some(window.scale_factor() as f32),
            None,
            None,
        );
        let painter =
            egui_glow::Painter::new(gl, "", None, false).map_err(|e| format!("panel: {e}"))?;
        Ok(Self {
            ctx,
            state,
            painter,
            frame_ms: 0.0,
            output: None,
            check: None,
        })
    }

    /// Offers a window event to the panel; `true` when the panel used it
    /// (the pointer is over it, or one of its text fields is being
    /// edited). Keys are the view's shortcuts otherwise: egui would take
    /// every key as soon as any widget had the focus (one Tab gives it),
    /// so they reach the panel only while a field is being edited, and
    /// Escape there leaves the field.
    pub fn on_event(&mut self, window: &Window, event: &WindowEvent) -> bool {
        if let WindowEvent::KeyboardInput { event: key, .. } = event {
            if !self.ctx.text_edit_focused() {
                // Releases still reach egui, so it never thinks a key is held.
                if key.state == ElementState::Released {
                    let _ = self.state.on_window_event(window, event);
                }
                return false;
            }
        }
        self.state.on_window_event(window, event).consumed
    }

    /// What the next panels show of the grader's check (`None`: no
    /// check runs).
    pub fn set_check(&mut self, view: Option<LiveView>) {
        self.check = view;
    }

    /// Builds this frame's panel from the app's state; changes made in it
    /// come back as input events for the next step.
    pub fn run(&mut self, window: &Window, app: &App, delta_secs: f64) -> Vec<InputEvent> {
        let ms = delta_secs * 1e3;
        self.frame_ms = if self.frame_ms == 0.0 {
            ms
        } else {
            self.frame_ms + SMOOTHING * (ms - self.frame_ms)
        };
        let input = self.state.take_egui_input(window);
        let mut events = Vec::new();
        let frame_ms = self.frame_ms;
        let check = self.check.as_ref();
        let output = self.ctx.run_pass(input, |ctx| {
            panel(ctx, app, frame_ms, &mut events);
            if app.renderer.course_shaders().is_some() {
                against_reference(ctx, app, check, &mut events);
            }
            if app.res.settings.show_help {
                help(ctx, &app.key_notes, &mut events);
            }
        });
        self.state
            .handle_platform_output(window, output.platform_output.clone());
        self.output = Some(output);
        events
    }

    /// Draws the panel built by [`Self::run`] over the frame.
    pub fn paint(&mut self, width: u32, height: u32) {
        let Some(mut output) = self.output.take() else {
            return;
        };
        let ppp = output.pixels_per_point;
        let shapes = std::mem::take(&mut output.shapes);
        let primitives = self.ctx.tessellate(shapes, ppp);
        self.painter.paint_and_update_textures(
            [width, height],
            ppp,
            &primitives,
            &mut output.textures_delta,
        );
    }

    /// Frees the painter's GL objects.
    pub fn destroy(&mut self) {
        self.painter.destroy();
    }
}

/// Adds the controls of `command` greyed out when it is unavailable here,
/// and with its note on hover when it has one.
fn noted(ui: &mut egui::Ui, notes: &KeyNotes, command: Command, add: impl FnOnce(&mut egui::Ui)) {
    match notes.get(command) {
        None => add(ui),
        Some(note) => {
            ui.add_enabled_ui(!note.unavailable, add)
                .response
                .on_hover_text(&note.text)
                .on_disabled_hover_text(&note.text);
        }
    }
}

fn toggle(ui: &mut egui::Ui, on: bool, text: &str, command: Command, events: &mut Vec<InputEvent>) {
    let mut v = on;
    if ui.checkbox(&mut v, keyed(text, command)).changed() {
        events.push(InputEvent::Command(command));
    }
}

fn choice<T: PartialEq + Copy>(
    ui: &mut egui::Ui,
    current: T,
    options: &[(T, &str)],
    command: Command,
    events: &mut Vec<InputEvent>,
) {
    ui.horizontal(|ui| {
        for (value, label) in options {
            if ui.radio(current == *value, *label).clicked() && current != *value {
                events.push(InputEvent::Command(command));
            }
        }
        if let Some(k) = key_of(command) {
            ui.weak(format!("({})", if k == "slash" { "/" } else { k }));
        }
    });
}

fn list<T: PartialEq + Copy, S: Into<egui::WidgetText>>(
    ui: &mut egui::Ui,
    label: &str,
    current: T,
    all: &[T],
    name: impl Fn(T) -> S,
    set: impl Fn(T) -> SetValue,
    events: &mut Vec<InputEvent>,
) {
    let mut chosen = current;
    ComboBox::from_label(label)
        .selected_text(name(current))
        .show_ui(ui, |ui| {
            for v in all {
                ui.selectable_value(&mut chosen, *v, name(*v));
            }
        });
    if chosen != current {
        events.push(InputEvent::Set(set(chosen)));
    }
}

/// A key as the help shows it.
fn shown_key(key: &str) -> &str {
    match key {
        "slash" => "/",
        k => k,
    }
}

/// The colour of a verdict's line.
fn verdict_colour(v: crate::grade::Verdict) -> Color32 {
    use crate::grade::Verdict;
    match v {
        Verdict::Pass => Color32::from_rgb(120, 220, 120),
        Verdict::Partial => Color32::from_rgb(255, 190, 80),
        Verdict::NotJudged => Color32::from_rgb(200, 200, 200),
        _ => Color32::from_rgb(255, 110, 100),
    }
}

/// The section of a course folder: the view against lueur's reference
/// (F9) and the grader's verdict for what is on screen.
fn against_reference(
    ctx: &egui::Context,
    app: &App,
    check: Option<&LiveView>,
    events: &mut Vec<InputEvent>,
) {
    use lueur_core::settings::CompareView;
    let s = &app.res.settings;
    egui::Window::new("your shaders against the reference")
        .anchor(egui::Align2::RIGHT_BOTTOM, [-8.0, -8.0])
        .default_open(true)
        .resizable(false)
        .default_width(420.0)
        .show(ctx, |ui| {
            ui.set_max_width(420.0);
            ui.horizontal(|ui| {
                for (v, label) in [
                    (CompareView::Yours, "your picture"),
                    (CompareView::Split, "beside lueur's"),
                    (CompareView::Difference, "difference"),
                ] {
                    if ui.radio(s.compare == v, label).clicked() && s.compare != v {
                        events.push(InputEvent::Set(SetValue::Compare(v)));
                    }
                }
                ui.weak("(F9)");
            });
            match s.compare {
                CompareView::Yours => {}
                CompareView::Split => {
                    let mut f = s.compare_split;
                    if ui
                        .add(Slider::new(&mut f, 0.0..=1.0).text("line (or drag it)"))
                        .changed()
                    {
                        events.push(InputEvent::Set(SetValue::CompareSplit(f)));
                    }
                    ui.weak("left of the line: yours; right: lueur's reference");
                }
                CompareView::Difference => difference_scale(ui),
            }
            ui.separator();
            let Some(check) = check else {
                ui.weak("the grader's check is off");
                return;
            };
            for (verdict, line) in &check.lines {
                ui.label(RichText::new(line).color(verdict_colour(*verdict)));
            }
            if check.checking {
                ui.weak("checking…");
            }
            if let Some(n) = &check.note {
                ui.weak(n);
            }
        });
}

/// The difference view's colour scale, with its steps.
fn difference_scale(ui: &mut egui::Ui) {
    use lueur_gl::compare::{DIFFERENCE_RANGE_STEPS, difference_colour};
    let (rect, _) = ui.allocate_exact_size(egui::vec2(300.0, 12.0), egui::Sense::hover());
    let n = 60;
    for i in 0..n {
        let t = i as f32 / (n - 1) as f32;
        let [r, g, b] = difference_colour(t * DIFFERENCE_RANGE_STEPS).map(|c| (c * 255.0) as u8);
        let x0 = rect.left() + rect.width() * i as f32 / n as f32;
        let x1 = rect.left() + rect.width() * (i + 1) as f32 / n as f32;
        ui.painter().rect_filled(
            egui::Rect::from_x_y_ranges(x0..=x1, rect.y_range()),
            0.0,
            Color32::from_rgb(r, g, b),
        );
    }
    ui.weak(format!(
        "largest difference of R, G, B in 8-bit steps: 0 (black, equal) · {} blue · {} green · {} yellow · {}+ red",
        DIFFERENCE_RANGE_STEPS / 4.0,
        DIFFERENCE_RANGE_STEPS / 2.0,
        DIFFERENCE_RANGE_STEPS * 0.75,
        DIFFERENCE_RANGE_STEPS
    ));
}

fn help(ctx: &egui::Context, notes: &KeyNotes, events: &mut Vec<InputEvent>) {
    let mut open = true;
    egui::Window::new("keys")
        .open(&mut open)
        .default_pos([360.0, 8.0])
        .show(ctx, |ui| {
            egui::ScrollArea::vertical()
                .max_height(520.0)
                .show(ui, |ui| {
                    egui::Grid::new("keys").striped(true).show(ui, |ui| {
                        for b in KEY_TABLE {
                            ui.monospace(shown_key(b.key));
                            match notes.get(b.command) {
                                Some(n) if n.unavailable => {
                                    ui.label(RichText::new(b.description).strikethrough());
                                    ui.label(
                                        RichText::new(format!("unavailable: {}", n.text)).weak(),
                                    );
                                }
                                Some(n) => {
                                    ui.label(b.description);
                                    ui.label(RichText::new(&n.text).weak());
                                }
                                None => {
                                    ui.label(b.description);
                                    ui.label("");
                                }
                            }
                            ui.end_row();
                        }
                        for k in CAMERA_KEYS {
                            ui.monospace(k.key);
                            ui.label(k.description);
                            ui.end_row();
                        }
                        for m in MOUSE_TABLE {
                            ui.monospace(m.syntax);
                            ui.label(m.description);
                            ui.label("");
                            ui.end_row();
                        }
                    });
                });
        });
    if !open {
        events.push(InputEvent::Command(Command::ToggleHelp));
    }
}
