//! Key scripts: the `--keys` words, applied at start as if typed, with
//! `wait:SECS` letting time pass between them and `KEY:SECS` holding a
//! camera key down meanwhile.

use lueur_core::camera_control::{CameraInput, CameraMotion, camera_motion};
use lueur_core::commands::parse_input_word;
use lueur_core::{InputEvent, Requests};

use crate::app::App;

/// One step of a `--keys` script.
#[derive(Clone, Debug, PartialEq)]
pub(crate) enum ScriptStep {
    /// Input, as if typed.
    Input(InputEvent),
    /// Let this many seconds pass.
    Wait(f64),
    /// Hold a camera key down while this many seconds pass.
    Hold(CameraMotion, f64),
}

/// Parses `--keys`: input words, `wait:SECS` and `KEY:SECS` for a camera key.
pub(crate) fn parse_script(text: &str) -> anyhow::Result<Vec<ScriptStep>> {
    let secs = |word: &str, text: &str, what: &str| match text.parse::<f64>() {
        Ok(s) if s.is_finite() && s >= 0.0 => Ok(s),
        _ => anyhow::bail!("--keys: `{word}`: expected `{what}:SECS` with SECS ≥ 0"),
    };
    text.split_whitespace()
        .map(|word| {
            if let Some(s) = word.strip_prefix("wait:") {
                return Ok(ScriptStep::Wait(secs(word, s, "wait")?));
            }
            let lower = word.to_ascii_lowercase();
            if let Some((key, s)) = lower.rsplit_once(':') {
                if let Some(motion) = camera_motion(key) {
                    return Ok(ScriptStep::Hold(motion, secs(word, s, key)?));
                }
            }
            Ok(ScriptStep::Input(parse_input_word(word)?))
        })
        .collect()
}

/// Steps the app through `secs` seconds in steps of `dt` (one step if `dt` is 0).
fn pass_time(app: &mut App, secs: f64, dt: f64) -> Requests {
    let mut requests = Requests::default();
    let dt = if dt > 0.0 { dt } else { secs };
    let mut left = secs;
    while left > 1e-9 {
        let d = dt.min(left);
        requests |= app.step(d);
        left -= d;
    }
    requests
}

/// Applies a script: input is queued, waits and holds step the app by `dt`.
pub(crate) fn play_script(app: &mut App, script: Vec<ScriptStep>, dt: f64) -> Requests {
    let mut requests = Requests::default();
    for step in script {
        match step {
            ScriptStep::Input(e) => app.push_input(e),
            ScriptStep::Wait(secs) => requests |= pass_time(app, secs, dt),
            ScriptStep::Hold(motion, secs) => {
                let key = |down| InputEvent::Camera(CameraInput::Hold { motion, down });
                app.push_input(key(true));
                requests |= pass_time(app, secs, dt);
                app.push_input(key(false));
            }
        }
    }
    requests
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scripts_are_input_words_and_waits() {
        let m = parse_input_word("m").unwrap();
        let p = parse_input_word("p").unwrap();
        assert_eq!(
            parse_script(" m wait:0.5  p ").unwrap(),
            [
                ScriptStep::Input(m),
                ScriptStep::Wait(0.5),
                ScriptStep::Input(p)
            ]
        );
        assert!(parse_script("").unwrap().is_empty());
        assert_eq!(
            parse_script("left:0.25 shift+up:1 plus").unwrap(),
            [
                ScriptStep::Hold(CameraMotion::OrbitLeft, 0.25),
                ScriptStep::Hold(CameraMotion::PanUp, 1.0),
                ScriptStep::Input(parse_input_word("plus").unwrap()),
            ]
        );
        for bad in [
            "wait:-1", "wait:x", "wait:inf", "m zz", "left:-1", "pageup:x",
        ] {
            let e = parse_script(bad).unwrap_err().to_string();
            assert!(e.contains(bad.rsplit(' ').next().unwrap()), "{bad}: {e}");
        }
    }
}
