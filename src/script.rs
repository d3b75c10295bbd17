//! Key scripts: the `--keys` words (in a browser, the page's `?keys=`),
//! applied at start as if typed, with `wait:SECS` letting time pass
//! between them in steps of `--dt`, and `KEY:SECS` holding a camera key
//! down meanwhile. A run takes at most [`MAX_STEPS`] steps, waits, holds
//! and frames together, and stops reading the script at `q` (or Escape),
//! as the viewer stops there. Every front door plays them with this
//! module.

use anyhow::bail;
use lueur_core::camera_control::{CameraInput, CameraMotion, camera_motion};
use lueur_core::commands::parse_input_word;
use lueur_core::time::MAX_STEP_SECS;
use lueur_core::{Command, InputEvent, Requests};

use crate::app::App;

/// Most simulation steps one run takes, every wait and frame together:
/// a million steps of the systems take seconds, more would be a silent
/// run of hours.
pub const MAX_STEPS: u64 = 1_000_000;

/// The step of `--keys` waits and headless frames without `--dt`: a
/// 60 Hz frame.
pub const DEFAULT_DT_SECS: f64 = 0.016;

/// How a front door names the script's options in its messages: a
/// mistake says `--keys` and `--dt` on the command line, `keys=` and `dt=`
/// in the page's address.
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub struct Terms {
    /// The option that holds the script.
    pub keys: &'static str,
    /// The option of the step, written before its value.
    pub dt: &'static str,
    /// Said after an unknown word: where the words are listed.
    pub key_list: &'static str,
}

impl Terms {
    /// The command line's options.
    pub const CLI: Self = Self {
        keys: "--keys",
        dt: "--dt ",
        key_list: " (the keys: --help-keys)",
    };
    /// The page's query parameters.
    pub const PAGE: Self = Self {
        keys: "keys=",
        dt: "dt=",
        key_list: "",
    };
}

/// One step of a `--keys` script.
#[derive(Clone, Debug, PartialEq)]
pub enum ScriptStep {
    /// Input, as if typed.
    Input(InputEvent),
    /// Let this many seconds pass.
    Wait(f64),
    /// Hold a camera key down while this many seconds pass.
    Hold(CameraMotion, f64),
}

/// Seconds as a person writes them: `0.016`, `1e12`.
pub fn secs(v: f64) -> String {
    if v != 0.0 && !(1e-3..1e6).contains(&v.abs()) {
        format!("{v:e}")
    } else {
        format!("{v}")
    }
}

/// The steps `play_script` takes for a wait of `secs` at `dt`.
fn wait_steps(secs: f64, dt: f64) -> f64 {
    if dt > 0.0 {
        (secs / dt - 1e-9).ceil().max(1.0)
    } else {
        1.0
    }
}

/// The seconds of `wait:SECS` or `KEY:SECS` in `word`, refused when they
/// would take more than [`MAX_STEPS`] steps of `dt`.
fn duration(word: &str, text: &str, what: &str, dt: f64, terms: &Terms) -> anyhow::Result<f64> {
    let Terms { keys, dt: step, .. } = terms;
    let secs = match text.parse::<f64>() {
        Ok(s) if s.is_finite() && s >= 0.0 => s,
        _ => bail!("{keys}: `{word}`: expected `{what}:SECS` with SECS ≥ 0"),
    };
    let steps = wait_steps(secs, dt);
    if steps > MAX_STEPS as f64 {
        let fit = secs / MAX_STEPS as f64;
        let advice = if fit <= MAX_STEP_SECS {
            format!("pass {step}{} or more", self::secs(fit))
        } else {
            format!(
                "the longest wait is {MAX_STEPS} steps of {step}{}",
                self::secs(MAX_STEP_SECS)
            )
        };
        bail!(
            "{keys}: `{word}` at {step}{} is {steps:.2e} steps; at most {MAX_STEPS} are run: {advice}",
            self::secs(dt),
        );
    }
    Ok(secs)
}

/// Parses `--keys`: input words, `wait:SECS` and `KEY:SECS` for a camera
/// key, each at most [`MAX_STEPS`] steps of `dt`. Words after the first `q`
/// or Escape are checked but dropped: the user has left by then. A
/// mistake is said in the front door's `terms`.
pub fn parse_script(text: &str, dt: f64, terms: &Terms) -> anyhow::Result<Vec<ScriptStep>> {
    let mut script = Vec::new();
    let mut quit = false;
    for word in text.split_whitespace() {
        let lower = word.to_ascii_lowercase();
        let hold = lower
            .rsplit_once(':')
            .and_then(|(key, s)| camera_motion(key).map(|m| (key, m, s)));
        let step = if let Some(s) = word.strip_prefix("wait:") {
            ScriptStep::Wait(duration(word, s, "wait", dt, terms)?)
        } else if let Some((key, motion, s)) = hold {
            ScriptStep::Hold(motion, duration(word, s, key, dt, terms)?)
        } else {
            ScriptStep::Input(
                parse_input_word(word)
                    .map_err(|e| anyhow::anyhow!("{}: {e}{}", terms.keys, terms.key_list))?,
            )
        };
        if !quit {
            quit = step == ScriptStep::Input(InputEvent::Command(Command::Quit));
            script.push(step);
        }
    }
    Ok(script)
}

/// The steps a script's waits and holds take at `dt`.
pub fn script_steps(script: &[ScriptStep], dt: f64) -> u64 {
    script
        .iter()
        .map(|s| match s {
            ScriptStep::Wait(secs) | ScriptStep::Hold(_, secs) => wait_steps(*secs, dt) as u64,
            ScriptStep::Input(_) => 0,
        })
        .sum()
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

/// Applies a script: input is queued, waits and holds step the app by
/// `dt`. What the steps asked (a reload, a screenshot, quitting) waits in
/// the app for its next frame ([`App::frame`]), as a key pressed then
/// would.
pub fn play_script(app: &mut App, script: Vec<ScriptStep>, dt: f64) {
    for step in script {
        let requests = match step {
            ScriptStep::Input(e) => {
                app.push_input(e);
                continue;
            }
            ScriptStep::Wait(secs) => pass_time(app, secs, dt),
            ScriptStep::Hold(motion, secs) => {
                let key = |down| InputEvent::Camera(CameraInput::Hold { motion, down });
                app.push_input(key(true));
                let requests = pass_time(app, secs, dt);
                app.push_input(key(false));
                requests
            }
        };
        app.keep_requests(requests);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn scripts_are_input_words_and_waits() {
        let m = parse_input_word("m").unwrap();
        let p = parse_input_word("p").unwrap();
        assert_eq!(
            parse_script(" m wait:0.5  p ", 0.016, &Terms::CLI).unwrap(),
            [
                ScriptStep::Input(m),
                ScriptStep::Wait(0.5),
                ScriptStep::Input(p)
            ]
        );
        assert!(parse_script("", 0.016, &Terms::CLI).unwrap().is_empty());
        assert_eq!(
            parse_script("left:0.25 shift+up:1 plus", 0.016, &Terms::CLI).unwrap(),
            [
                ScriptStep::Hold(CameraMotion::OrbitLeft, 0.25),
                ScriptStep::Hold(CameraMotion::PanUp, 1.0),
                ScriptStep::Input(parse_input_word("plus").unwrap()),
            ]
        );
        for bad in [
            "wait:-1", "wait:x", "wait:inf", "m zz", "left:-1", "pageup:x",
        ] {
            let e = parse_script(bad, 0.016, &Terms::CLI)
                .unwrap_err()
                .to_string();
            assert!(e.contains(bad.rsplit(' ').next().unwrap()), "{bad}: {e}");
        }
        let e = parse_script("m zz", 0.016, &Terms::PAGE)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("keys=: `zz`: unknown key") && !e.contains("--"),
            "{e}"
        );
        let e = parse_script("m zz", 0.016, &Terms::CLI)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("--keys: `zz`") && e.contains("--help-keys"),
            "{e}"
        );
    }

    #[test]
    fn a_script_ends_at_quit() {
        let r = parse_input_word("r").unwrap();
        let q = ScriptStep::Input(InputEvent::Command(Command::Quit));
        assert_eq!(
            parse_script("r q r wait:9 r", 0.016, &Terms::CLI).unwrap(),
            [ScriptStep::Input(r), q.clone()]
        );
        assert_eq!(parse_script("escape m", 0.016, &Terms::CLI).unwrap(), [q]);
        // What follows is still checked.
        assert!(parse_script("q zz", 0.016, &Terms::CLI).is_err());
    }

    #[test]
    fn a_wait_of_more_than_a_million_steps_is_refused_with_a_step_that_fits() {
        let e = parse_script("wait:1e12", 0.016, &Terms::CLI)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("`wait:1e12`") && e.contains("6.25e13 steps"),
            "{e}"
        );
        assert!(
            e.contains("at most 1000000") && e.contains("--dt 1e6"),
            "{e}"
        );
        let e = parse_script("wait:1e300", 1e9, &Terms::CLI)
            .unwrap_err()
            .to_string();
        assert!(
            e.contains("the longest wait is 1000000 steps of --dt 1e9"),
            "{e}"
        );
        let e = parse_script("wait:1e12", 0.016, &Terms::PAGE)
            .unwrap_err()
            .to_string();
        assert!(
            e.starts_with("keys=: `wait:1e12` at dt=0.016") && e.contains("pass dt=1e6 or more"),
            "{e}"
        );
        let ok = parse_script("wait:1e12", 1e6, &Terms::CLI).unwrap();
        assert_eq!(script_steps(&ok, 1e6), 1_000_000);
        assert_eq!(script_steps(&ok, 0.0), 1);
        assert_eq!(
            script_steps(
                &parse_script("wait:1 wait:0.5", 0.25, &Terms::CLI).unwrap(),
                0.25
            ),
            6
        );
    }

    /// The page's hostile key scripts (the browser test shows one): each
    /// error names `keys=` and the word, never a command-line option.
    #[test]
    fn page_scripts_are_refused_in_the_page_s_terms() {
        for (script, reason) in [
            ("zz", "unknown"),
            ("\u{fffd}", "unknown"),
            ("wait:inf", "SECS"),
            ("wait:NaN", "SECS"),
            ("wait:-1", "SECS"),
            ("wait:1e12", "at most 1000000"),
        ] {
            let e = parse_script(script, 0.016, &Terms::PAGE)
                .unwrap_err()
                .to_string();
            assert!(
                e.contains("keys=") && e.contains(script) && e.contains(reason),
                "{script}: {e}"
            );
            assert!(!e.replace(script, "").contains("--"), "{script}: {e}");
        }
    }

    #[test]
    fn seconds_read_as_written() {
        assert_eq!(secs(0.016), "0.016");
        assert_eq!(secs(1e12), "1e12");
        assert_eq!(secs(1e308), "1e308");
        assert_eq!(secs(0.0), "0");
    }
}
