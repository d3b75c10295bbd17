//! The words of a `--keys` sequence: the key names of
//! [`KEY_TABLE`](super::KEY_TABLE), camera keys, and mouse drags and wheel
//! notches; a refused word comes back with the reason.

use std::fmt;

use super::{Command, InputEvent, Modifiers, MouseButton, binding, drag_input, wheel_input};
use crate::camera_control::{CameraInput, camera_motion};

/// Why a `--keys` sequence was refused. It names the word, not the
/// option: each front door says where the words came from (`--keys`, the
/// page's `?keys=`).
#[derive(Clone, Debug, PartialEq, Eq)]
pub struct KeyParseError {
    /// The offending word.
    pub word: String,
    /// What was wrong with it.
    pub reason: String,
}

impl fmt::Display for KeyParseError {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        write!(f, "`{}`: {}", self.word, self.reason)
    }
}

impl std::error::Error for KeyParseError {}

fn parse_pair(text: &str) -> Option<(f32, f32)> {
    let (a, b) = text.split_once(',')?;
    let a: f32 = a.trim().parse().ok()?;
    let b: f32 = b.trim().parse().ok()?;
    (a.is_finite() && b.is_finite()).then_some((a, b))
}

/// Splits `shift+` and `ctrl+` off the front of a word.
fn strip_modifiers(mut word: &str) -> (Modifiers, &str) {
    let mut m = Modifiers::default();
    loop {
        if let Some(rest) = word.strip_prefix("shift+") {
            m.shift = true;
            word = rest;
        } else if let Some(rest) = word.strip_prefix("ctrl+") {
            m.ctrl = true;
            word = rest;
        } else {
            return (m, word);
        }
    }
}

/// Parses one word of a `--keys` sequence: a key name from [`KEY_TABLE`](super::KEY_TABLE),
/// a camera key (held for one step), `lmb:DX,DY`, `mmb:DX,DY`,
/// `rmb:DX,DY` (each optionally followed by `@X,Y`, the start in pixels)
/// or `wheel:N`, the mouse words optionally after `shift+` or `ctrl+`
/// (see [`drag_input`], [`wheel_input`]).
pub fn parse_input_word(word: &str) -> Result<InputEvent, KeyParseError> {
    let err = |reason: &str| KeyParseError {
        word: word.to_string(),
        reason: reason.to_string(),
    };
    let lower = word.to_ascii_lowercase();
    if let Some(b) = binding(&lower) {
        return Ok(InputEvent::Command(b.command));
    }
    if let Some(motion) = camera_motion(&lower) {
        return Ok(InputEvent::Camera(CameraInput::Tap(motion)));
    }
    if lower == "/" {
        return Ok(InputEvent::Command(Command::ToggleProjection));
    }
    if lower == "esc" {
        return Ok(InputEvent::Command(Command::Quit));
    }
    let (modifiers, lower) = strip_modifiers(&lower);
    let Some((head, rest)) = lower.split_once(':') else {
        return Err(err("unknown key (write `space` and `slash` in full)"));
    };
    let button = match head {
        "lmb" => MouseButton::Left,
        "mmb" => MouseButton::Middle,
        "rmb" => MouseButton::Right,
        "wheel" => {
            return match rest.trim().parse::<f32>() {
                Ok(n) if n.is_finite() => Ok(wheel_input(modifiers, n)),
                _ => Err(err("expected `wheel:N` with a number N")),
            };
        }
        _ => return Err(err("unknown mouse input (lmb, mmb, rmb or wheel)")),
    };
    let (delta, from) = match rest.split_once('@') {
        Some((d, f)) => (d, Some(f)),
        None => (rest, None),
    };
    let (dx, dy) = parse_pair(delta).ok_or_else(|| err("expected `DX,DY` in pixels"))?;
    let from = match from {
        Some(f) => Some(parse_pair(f).ok_or_else(|| err("expected `@X,Y` in pixels"))?),
        None => None,
    };
    Ok(drag_input(button, modifiers, dx, dy, from))
}

/// Parses a whole space-separated `--keys` sequence.
pub fn parse_input_sequence(text: &str) -> Result<Vec<InputEvent>, KeyParseError> {
    text.split_whitespace().map(parse_input_word).collect()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_keys_and_mouse() {
        let seq =
            parse_input_sequence("m  M space slash / lmb:10,-5 rmb:1,2@30,40 wheel:-2").unwrap();
        assert_eq!(seq[0], InputEvent::Command(Command::CycleModel));
        assert_eq!(seq[1], InputEvent::Command(Command::CycleModel));
        assert_eq!(seq[2], InputEvent::Command(Command::ToggleAutoRotate));
        assert_eq!(seq[3], InputEvent::Command(Command::ToggleProjection));
        assert_eq!(seq[4], InputEvent::Command(Command::ToggleProjection));
        assert_eq!(
            seq[5],
            InputEvent::Drag {
                button: MouseButton::Left,
                dx: 10.0,
                dy: -5.0,
                from: None
            }
        );
        assert_eq!(
            seq[6],
            InputEvent::Drag {
                button: MouseButton::Right,
                dx: 1.0,
                dy: 2.0,
                from: Some((30.0, 40.0))
            }
        );
        assert_eq!(seq[7], InputEvent::Wheel(-2.0));
    }

    #[test]
    fn modifiers_turn_the_mouse_words_into_camera_input_and_camera_keys_tap() {
        use crate::camera_control::CameraMotion;
        let seq = parse_input_sequence(
            "shift+lmb:10,-5 SHIFT+rmb:1,2@3,4 ctrl+wheel:2 shift+mmb:1,1 ctrl+lmb:1,0 left shift+up pageup",
        )
        .unwrap();
        let camera = |c| InputEvent::Camera(c);
        assert_eq!(seq[0], camera(CameraInput::Orbit { dx: 10.0, dy: -5.0 }));
        assert_eq!(seq[1], camera(CameraInput::Pan { dx: 1.0, dy: 2.0 }));
        assert_eq!(seq[2], camera(CameraInput::Zoom(2.0)));
        // Middle drags and Ctrl drags stay the TP's.
        assert!(matches!(
            seq[3],
            InputEvent::Drag {
                button: MouseButton::Middle,
                ..
            }
        ));
        assert!(matches!(
            seq[4],
            InputEvent::Drag {
                button: MouseButton::Left,
                ..
            }
        ));
        assert_eq!(seq[5], camera(CameraInput::Tap(CameraMotion::OrbitLeft)));
        assert_eq!(seq[6], camera(CameraInput::Tap(CameraMotion::PanUp)));
        assert_eq!(seq[7], camera(CameraInput::Tap(CameraMotion::ZoomIn)));
        for bad in ["shift+m", "ctrl+left", "shift+wheel:x"] {
            assert_eq!(parse_input_word(bad).unwrap_err().word, bad);
        }
    }

    #[test]
    fn rejects_unknown_words_with_the_word() {
        for bad in [
            "kk",
            "lmb:1",
            "lmb:a,b",
            "wheel:x",
            "foo:1,2",
            "lmb:1,2@3",
            "wheel:inf",
        ] {
            let e = parse_input_sequence(&format!("m {bad}")).unwrap_err();
            assert_eq!(e.word, bad);
            assert!(e.to_string().contains(bad));
        }
    }
}
