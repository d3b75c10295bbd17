//! The page's options, from its address: `?keys=m+m+p&size=256x256`, the
//! viewer's command line in URL form. Pure: the page hands over the
//! decoded pairs of its query string, so this is tested natively.
//!
//! | parameter | as on the command line | value |
//! |---|---|---|
//! | `keys` | `--keys` | key names and mouse words, `+` or spaces between them |
//! | `size` | `--size` | `WIDTHxHEIGHT` of the canvas, in pixels (default: the window) |
//! | `scene` | `--scene` | a scene file's URL, relative to the page |
//! | `obj` | `--obj` | an OBJ model's URL, relative to the page |
//! | `hud` | `--no-hud` with `0` | `0` hides the panel, `1` shows it (the default) |
//! | `dt` | `--dt` | seconds per frame (at most 1e9), instead of the clock |
//! | `frames` | `--frames` | frames drawn after the key script (at least the 3 the page takes to say it is ready), after which the page stops drawing |
//! | `shader-mode` | `--shader-mode` | `uniform` or `specialized` |
//!
//! Anything else is an error the page shows: a misspelt option is not
//! silently ignored.

use lueur_core::ShaderMode;
use lueur_core::time::MAX_STEP_SECS;

/// Where the page's scene comes from.
#[derive(Clone, Debug, PartialEq, Eq)]
pub enum SceneUrl {
    /// A scene file (RON).
    Scene(String),
    /// An OBJ model, under the TP's lights.
    Obj(String),
}

/// Everything the page's address asks for.
#[derive(Clone, Debug, PartialEq)]
pub struct PageOptions {
    /// The key script, as `--keys` takes it.
    pub keys: String,
    /// The canvas size in pixels; `None` fills the window.
    pub size: Option<(u32, u32)>,
    /// The scene instead of the TP's.
    pub scene: Option<SceneUrl>,
    /// The panel is shown.
    pub hud: bool,
    /// A fixed step per frame instead of the clock.
    pub dt: Option<f64>,
    /// Frames drawn after the key script before the page stops drawing;
    /// `None` draws for as long as the page is open.
    pub frames: Option<u32>,
    /// How the shaders read their switches.
    pub shader_mode: Option<ShaderMode>,
}

impl Default for PageOptions {
    fn default() -> Self {
        Self {
            keys: String::new(),
            size: None,
            scene: None,
            hud: true,
            dt: None,
            frames: None,
            shader_mode: None,
        }
    }
}

/// The parameters the page understands.
pub const PARAMETERS: &[&str] = &[
    "keys",
    "size",
    "scene",
    "obj",
    "hud",
    "dt",
    "frames",
    "shader-mode",
];

/// The largest canvas side accepted, as `--size` accepts.
const MAX_SIDE: u32 = 16384;

fn parse_size(text: &str) -> Result<(u32, u32), String> {
    let bad =
        || format!("size=`{text}`: expected WIDTHxHEIGHT, e.g. 900x600, each from 1 to {MAX_SIDE}");
    let (w, h) = text.split_once(['x', 'X']).ok_or_else(bad)?;
    let w: u32 = w.trim().parse().map_err(|_| bad())?;
    let h: u32 = h.trim().parse().map_err(|_| bad())?;
    if !(1..=MAX_SIDE).contains(&w) || !(1..=MAX_SIDE).contains(&h) {
        return Err(bad());
    }
    Ok((w, h))
}

/// Reads the decoded `(name, value)` pairs of the page's query string.
pub fn parse_query<I, K, V>(pairs: I) -> Result<PageOptions, String>
where
    I: IntoIterator<Item = (K, V)>,
    K: AsRef<str>,
    V: AsRef<str>,
{
    let mut o = PageOptions::default();
    for (name, value) in pairs {
        let (name, value) = (name.as_ref(), value.as_ref().trim());
        match name {
            "keys" => o.keys = value.to_string(),
            "size" => o.size = Some(parse_size(value)?),
            "scene" | "obj" => {
                if value.is_empty() {
                    return Err(format!("{name}=: expected the file's URL"));
                }
                if o.scene.is_some() {
                    return Err("scene= and obj=: one scene at a time".into());
                }
                o.scene = Some(if name == "scene" {
                    SceneUrl::Scene(value.to_string())
                } else {
                    SceneUrl::Obj(value.to_string())
                });
            }
            "hud" => {
                o.hud = match value {
                    "0" | "false" | "no" => false,
                    "1" | "true" | "yes" | "" => true,
                    _ => return Err(format!("hud=`{value}`: expected 0 or 1")),
                }
            }
            "dt" => match value.parse::<f64>() {
                Ok(dt) if (0.0..=MAX_STEP_SECS).contains(&dt) => o.dt = Some(dt),
                _ => {
                    return Err(format!(
                        "dt=`{value}`: expected a number of seconds from 0 to {MAX_STEP_SECS:e}"
                    ));
                }
            },
            "frames" => match value.parse::<u32>() {
                Ok(n) if n >= 1 => o.frames = Some(n),
                _ => return Err(format!("frames=`{value}`: expected a count of frames ≥ 1")),
            },
            "shader-mode" => {
                o.shader_mode = Some(match value {
                    "uniform" => ShaderMode::Uniform,
                    "specialized" | "specialised" => ShaderMode::Specialized,
                    _ => {
                        return Err(format!(
                            "shader-mode=`{value}`: expected uniform or specialized"
                        ));
                    }
                })
            }
            _ => {
                let known: Vec<String> = PARAMETERS.iter().map(|p| format!("{p}=")).collect();
                return Err(format!(
                    "{name}=: unknown parameter (the page takes {})",
                    known.join(", ")
                ));
            }
        }
    }
    Ok(o)
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_test_address_gives_keys_size_and_no_panel() {
        let o = parse_query([("keys", "m m p"), ("size", "256x256"), ("hud", "0")]).unwrap();
        assert_eq!(o.keys, "m m p");
        assert_eq!(o.size, Some((256, 256)));
        assert!(!o.hud);
        assert_eq!(o.scene, None);
        assert_eq!(
            parse_query(Vec::<(&str, &str)>::new()).unwrap(),
            PageOptions::default()
        );
    }

    #[test]
    fn scenes_models_steps_and_modes_are_read() {
        let o = parse_query([
            ("scene", "assets/scenes/gallery.ron"),
            ("dt", "0.016"),
            ("frames", "3"),
            ("shader-mode", "uniform"),
        ])
        .unwrap();
        assert_eq!(o.frames, Some(3));
        assert_eq!(
            o.scene,
            Some(SceneUrl::Scene("assets/scenes/gallery.ron".into()))
        );
        assert_eq!(o.dt, Some(0.016));
        assert_eq!(o.shader_mode, Some(ShaderMode::Uniform));
        let o = parse_query([("obj", "models/bunny.obj")]).unwrap();
        assert_eq!(o.scene, Some(SceneUrl::Obj("models/bunny.obj".into())));
    }

    /// Hostile values of the options, as the page decodes them (bytes
    /// that are not UTF-8 are U+FFFD): each error names the parameter,
    /// the value and a word of the reason, and no command-line option.
    /// The browser test shows one of each in the page.
    #[test]
    fn hostile_option_values_are_named_in_the_page_s_terms() {
        for (name, value, reason) in [
            ("size", "1e9x1e9", "WIDTHxHEIGHT"),
            ("size", "", "WIDTHxHEIGHT"),
            ("size", "\u{fffd}x\u{fffd}", "WIDTHxHEIGHT"),
            ("size", "-1x-1", "WIDTHxHEIGHT"),
            ("hud", "\u{fffd}", "expected 0 or 1"),
            ("dt", "inf", "seconds"),
            ("dt", "NaN", "seconds"),
            ("dt", "-0.5", "seconds"),
            ("dt", "", "seconds"),
            ("frames", "99999999999999", "count of frames"),
            ("frames", "", "count of frames"),
            ("frames", "-3", "count of frames"),
            ("shader-mode", "%\u{fffd}+", "uniform or specialized"),
            ("scene", "", "expected the file's URL"),
            ("obj", "", "expected the file's URL"),
        ] {
            let e = parse_query([(name, value)]).unwrap_err();
            assert!(
                e.contains(&format!("{name}=")) && e.contains(value) && e.contains(reason),
                "{name}={value}: {e}"
            );
            assert!(!e.replace(value, "").contains("--"), "{name}={value}: {e}");
        }
    }

    #[test]
    fn mistakes_name_the_parameter_and_what_it_takes() {
        for (pairs, expected) in [
            (vec![("size", "0x5")], "size=`0x5`"),
            (vec![("size", "big")], "WIDTHxHEIGHT"),
            (vec![("dt", "-1")], "dt=`-1`"),
            (
                vec![("dt", "1e300")],
                "dt=`1e300`: expected a number of seconds from 0 to 1e9",
            ),
            (vec![("dt", "NaN")], "dt=`NaN`"),
            (vec![("frames", "0")], "frames=`0`"),
            (vec![("hud", "maybe")], "hud=`maybe`"),
            (vec![("shader-mode", "fast")], "uniform or specialized"),
            (
                vec![("scene", "a.ron"), ("obj", "b.obj")],
                "one scene at a time",
            ),
            (vec![("scene", "")], "scene="),
            (vec![("key", "m")], "key=: unknown parameter"),
        ] {
            let e = parse_query(pairs.clone()).unwrap_err();
            assert!(e.contains(expected), "{pairs:?}: {e}");
        }
    }
}
