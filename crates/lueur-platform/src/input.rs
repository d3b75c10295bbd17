//! winit events → [`InputEvent`]s, through the one key table of
//! lueur-core and its camera keys. Drags are reported in pixels with their
//! start point, so the systems can scale them by the viewport and pick the
//! light nearest the cursor; the modifiers held (Shift, Ctrl) go with
//! every mouse action and decide, through lueur-core's [`drag_input`] and
//! [`wheel_input`], whether it is the TP's or the camera's.

use lueur_core::camera_control::{CameraInput, CameraMotion, camera_motion};
use lueur_core::commands::{InputEvent, Modifiers, MouseButton, binding, drag_input, wheel_input};
use winit::event::{ElementState, MouseScrollDelta, WindowEvent};
use winit::keyboard::{Key, NamedKey, PhysicalKey};

/// The table name of a winit key, if lueur has one.
pub fn key_name(key: &Key) -> Option<String> {
    match key {
        Key::Named(NamedKey::Space) => Some("space".into()),
        Key::Named(NamedKey::Escape) => Some("escape".into()),
        Key::Named(NamedKey::F1) => Some("f1".into()),
        Key::Named(NamedKey::F2) => Some("f2".into()),
        Key::Named(NamedKey::F3) => Some("f3".into()),
        Key::Named(NamedKey::F4) => Some("f4".into()),
        Key::Named(NamedKey::F5) => Some("f5".into()),
        Key::Named(NamedKey::F6) => Some("f6".into()),
        Key::Named(NamedKey::F7) => Some("f7".into()),
        Key::Named(NamedKey::F8) => Some("f8".into()),
        Key::Named(NamedKey::F9) => Some("f9".into()),
        Key::Named(NamedKey::F12) => Some("f12".into()),
        Key::Character(c) if c.as_str() == "/" => Some("slash".into()),
        Key::Character(c) => Some(c.to_lowercase()),
        _ => None,
    }
}

/// The name of a winit key among the camera keys, with Shift held or
/// not, if it is one: the arrows (`shift+` pans), `+` (or `=`, its
/// unshifted key on many layouts), `-`, PageUp and PageDown.
pub fn camera_key_name(key: &Key, modifiers: Modifiers) -> Option<String> {
    let arrow = |name: &str| {
        if modifiers.shift {
            format!("shift+{name}")
        } else {
            name.to_string()
        }
    };
    let name = match key {
        Key::Named(NamedKey::ArrowLeft) => arrow("left"),
        Key::Named(NamedKey::ArrowRight) => arrow("right"),
        Key::Named(NamedKey::ArrowUp) => arrow("up"),
        Key::Named(NamedKey::ArrowDown) => arrow("down"),
        Key::Named(NamedKey::PageUp) => "pageup".into(),
        Key::Named(NamedKey::PageDown) => "pagedown".into(),
        Key::Character(c) if c.as_str() == "+" || c.as_str() == "=" => "plus".into(),
        Key::Character(c) if c.as_str() == "-" => "minus".into(),
        _ => return None,
    };
    camera_motion(&name).is_some().then_some(name)
}

/// Pixels of a wheel "notch" when the device reports pixels.
const PIXELS_PER_NOTCH: f64 = 40.0;

/// Tracks buttons, modifiers, the camera keys down and the cursor between
/// events.
#[derive(Debug, Default)]
pub struct InputTranslator {
    cursor: Option<(f64, f64)>,
    held: Option<MouseButton>,
    modifiers: Modifiers,
    /// Camera keys down, by physical key: a key is released as the motion
    /// it was pressed as, even if Shift changed in between.
    camera_keys: Vec<(PhysicalKey, CameraMotion)>,
}

impl InputTranslator {
    /// Translates one window event; most give nothing.
    pub fn translate(&mut self, event: &WindowEvent) -> Option<InputEvent> {
        match event {
            WindowEvent::ModifiersChanged(m) => {
                let state = m.state();
                self.modifiers = Modifiers {
                    shift: state.shift_key(),
                    ctrl: state.control_key(),
                };
                None
            }
            WindowEvent::Focused(false) => {
                // A key released while another window has the keyboard
                // never reports it: let go of them all.
                self.camera_keys.clear();
                Some(InputEvent::Camera(CameraInput::ReleaseAll))
            }
            WindowEvent::KeyboardInput { event, .. } => {
                let physical = event.physical_key;
                if event.state == ElementState::Released {
                    let i = self.camera_keys.iter().position(|(k, _)| *k == physical)?;
                    let (_, motion) = self.camera_keys.swap_remove(i);
                    return Some(InputEvent::Camera(CameraInput::Hold {
                        motion,
                        down: false,
                    }));
                }
                if let Some(name) = camera_key_name(&event.logical_key, self.modifiers) {
                    let motion = camera_motion(&name)?;
                    if event.repeat || self.camera_keys.iter().any(|(k, _)| *k == physical) {
                        return None;
                    }
                    self.camera_keys.push((physical, motion));
                    return Some(InputEvent::Camera(CameraInput::Hold { motion, down: true }));
                }
                let name = key_name(&event.logical_key)?;
                binding(&name).map(|b| InputEvent::Command(b.command))
            }
            WindowEvent::MouseInput { state, button, .. } => {
                let b = match button {
                    winit::event::MouseButton::Left => MouseButton::Left,
                    winit::event::MouseButton::Middle => MouseButton::Middle,
                    winit::event::MouseButton::Right => MouseButton::Right,
                    _ => return None,
                };
                match state {
                    ElementState::Pressed => self.held = Some(b),
                    ElementState::Released if self.held == Some(b) => self.held = None,
                    ElementState::Released => {}
                }
                None
            }
            WindowEvent::CursorMoved { position, .. } => {
                let now = (position.x, position.y);
                let before = self.cursor.replace(now);
                let (button, from) = (self.held?, before?);
                Some(drag_input(
                    button,
                    self.modifiers,
                    (now.0 - from.0) as f32,
                    (now.1 - from.1) as f32,
                    Some((from.0 as f32, from.1 as f32)),
                ))
            }
            WindowEvent::CursorLeft { .. } => {
                self.cursor = None;
                None
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let notches = match delta {
                    MouseScrollDelta::LineDelta(_, y) => *y as f64,
                    MouseScrollDelta::PixelDelta(p) => p.y / PIXELS_PER_NOTCH,
                };
                (notches != 0.0).then(|| wheel_input(self.modifiers, notches as f32))
            }
            _ => None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use lueur_core::Command;
    use winit::keyboard::SmolStr;

    #[test]
    fn names_follow_the_key_table() {
        assert_eq!(
            key_name(&Key::Named(NamedKey::Space)).as_deref(),
            Some("space")
        );
        assert_eq!(
            key_name(&Key::Character(SmolStr::new("/"))).as_deref(),
            Some("slash")
        );
        assert_eq!(
            key_name(&Key::Character(SmolStr::new("M"))).as_deref(),
            Some("m")
        );
        for f in [
            NamedKey::F1,
            NamedKey::F2,
            NamedKey::F3,
            NamedKey::F4,
            NamedKey::F5,
            NamedKey::F6,
            NamedKey::F7,
            NamedKey::F8,
            NamedKey::F12,
        ] {
            let name = key_name(&Key::Named(f)).unwrap();
            assert!(binding(&name).is_some(), "{name} is not bound");
        }
        let name = key_name(&Key::Character(SmolStr::new("9"))).unwrap();
        assert_eq!(
            binding(&name).map(|b| b.command),
            Some(Command::ToggleTessellation)
        );
    }

    #[test]
    fn camera_keys_follow_the_camera_table_and_shift_turns_arrows_into_pans() {
        let plain = Modifiers::default();
        let shift = Modifiers {
            shift: true,
            ctrl: false,
        };
        let name = |k: Key, m| camera_key_name(&k, m);
        assert_eq!(
            name(Key::Named(NamedKey::ArrowLeft), plain).as_deref(),
            Some("left")
        );
        assert_eq!(
            name(Key::Named(NamedKey::ArrowUp), shift).as_deref(),
            Some("shift+up")
        );
        // `+` needs Shift on most layouts: it is still the zoom.
        assert_eq!(
            name(Key::Character(SmolStr::new("+")), shift).as_deref(),
            Some("plus")
        );
        assert_eq!(
            name(Key::Character(SmolStr::new("=")), plain).as_deref(),
            Some("plus")
        );
        assert_eq!(
            name(Key::Named(NamedKey::PageDown), plain).as_deref(),
            Some("pagedown")
        );
        // Appendix A's keys are not camera keys.
        for c in ["m", "0", "/", "9"] {
            assert_eq!(name(Key::Character(SmolStr::new(c)), shift), None, "{c}");
        }
        assert_eq!(name(Key::Named(NamedKey::Space), plain), None);
        for (k, m) in [
            (NamedKey::ArrowLeft, plain),
            (NamedKey::ArrowDown, shift),
            (NamedKey::PageUp, plain),
        ] {
            assert!(camera_motion(&name(Key::Named(k), m).unwrap()).is_some());
        }
    }

    #[test]
    fn shift_drags_and_ctrl_wheel_reach_the_camera() {
        use winit::event::{DeviceId, ElementState, MouseButton as WinitButton};
        use winit::keyboard::ModifiersState;
        let mut t = InputTranslator::default();
        let device = DeviceId::dummy();
        let moved = |x: f64, y: f64| WindowEvent::CursorMoved {
            device_id: device,
            position: winit::dpi::PhysicalPosition::new(x, y),
        };
        let button = |state| WindowEvent::MouseInput {
            device_id: device,
            state,
            button: WinitButton::Left,
        };
        assert_eq!(t.translate(&moved(10.0, 10.0)), None);
        t.translate(&button(ElementState::Pressed));
        assert!(matches!(
            t.translate(&moved(15.0, 10.0)),
            Some(InputEvent::Drag {
                button: MouseButton::Left,
                ..
            })
        ));
        t.translate(&WindowEvent::ModifiersChanged(ModifiersState::SHIFT.into()));
        assert_eq!(
            t.translate(&moved(25.0, 13.0)),
            Some(InputEvent::Camera(CameraInput::Orbit { dx: 10.0, dy: 3.0 }))
        );
        t.translate(&button(ElementState::Released));
        t.translate(&WindowEvent::ModifiersChanged(
            ModifiersState::CONTROL.into(),
        ));
        let wheel = WindowEvent::MouseWheel {
            device_id: device,
            delta: MouseScrollDelta::LineDelta(0.0, 1.0),
            phase: winit::event::TouchPhase::Moved,
        };
        assert_eq!(
            t.translate(&wheel),
            Some(InputEvent::Camera(CameraInput::Zoom(1.0)))
        );
        assert_eq!(
            t.translate(&WindowEvent::Focused(false)),
            Some(InputEvent::Camera(CameraInput::ReleaseAll))
        );
    }
}
