//! winit events → [`InputEvent`]s, through the one key table of
//! lueur-core. Drags are reported in pixels with their start point, so
//! the systems can scale them by the viewport and pick the light nearest
//! the cursor.

use lueur_core::commands::{InputEvent, MouseButton, binding};
use winit::event::{ElementState, MouseScrollDelta, WindowEvent};
use winit::keyboard::{Key, NamedKey};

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
        Key::Named(NamedKey::F8) => Some("f8".into()),
        Key::Named(NamedKey::F12) => Some("f12".into()),
        Key::Character(c) if c.as_str() == "/" => Some("slash".into()),
        Key::Character(c) => Some(c.to_lowercase()),
        _ => None,
    }
}

/// Pixels of a wheel "notch" when the device reports pixels.
const PIXELS_PER_NOTCH: f64 = 40.0;

/// Tracks buttons and the cursor between events.
#[derive(Debug, Default)]
pub struct InputTranslator {
    cursor: Option<(f64, f64)>,
    held: Option<MouseButton>,
}

impl InputTranslator {
    /// Translates one window event; most give nothing.
    pub fn translate(&mut self, event: &WindowEvent) -> Option<InputEvent> {
        match event {
            WindowEvent::KeyboardInput { event, .. } if event.state == ElementState::Pressed => {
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
                Some(InputEvent::Drag {
                    button,
                    dx: (now.0 - from.0) as f32,
                    dy: (now.1 - from.1) as f32,
                    from: Some((from.0 as f32, from.1 as f32)),
                })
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
                (notches != 0.0).then_some(InputEvent::Wheel(notches as f32))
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
}
