//! Key scripts: the `--keys` words (in a browser, the page's `?keys=`),
//! applied at start as if typed, with `wait:SECS` letting time pass
//! between them. Every front door plays them with this module.

use lueur_core::commands::parse_input_word;
use lueur_core::{InputEvent, Requests};

use crate::app::App;

/// One step of a `--keys` script.
#[derive(Clone, Debug, PartialEq)]
pub enum ScriptStep {
    /// Input, as if typed.
    Input(InputEvent),
    /// Let this many seconds pass.
    Wait(f64),
}

/// Parses `--keys`: input words and `wait:SECS`.
pub fn parse_script(text: &str) -> anyhow::Result<Vec<ScriptStep>> {
    text.split_whitespace()
        .map(|word| match word.strip_prefix("wait:") {
            Some(secs) => match secs.parse::<f64>() {
                Ok(s) if s.is_finite() && s >= 0.0 => Ok(ScriptStep::Wait(s)),
                _ => anyhow::bail!("--keys: `{word}`: expected `wait:SECS` with SECS ≥ 0"),
            },
            None => Ok(ScriptStep::Input(parse_input_word(word)?)),
        })
        .collect()
}

/// Applies a script: input is queued, waits step the app by `dt`.
pub fn play_script(app: &mut App, script: Vec<ScriptStep>, dt: f64) -> Requests {
    let mut requests = Requests::default();
    for step in script {
        match step {
            ScriptStep::Input(e) => app.push_input(e),
            ScriptStep::Wait(secs) => {
                let dt = if dt > 0.0 { dt } else { secs };
                let mut left = secs;
                while left > 1e-9 {
                    let d = dt.min(left);
                    requests |= app.step(d);
                    left -= d;
                }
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
        for bad in ["wait:-1", "wait:x", "wait:inf", "m zz"] {
            let e = parse_script(bad).unwrap_err().to_string();
            assert!(e.contains(bad.rsplit(' ').next().unwrap()), "{bad}: {e}");
        }
    }
}
