//! The commands of Appendix A and the single table that binds them to
//! keys. The window's key map, the headless `--keys` parser, the in-app
//! help and the viewer guide's key table all read [`KEY_TABLE`] (and the
//! camera keys of [`crate::camera_control::CAMERA_KEYS`]), so they cannot
//! drift apart; [`drag_input`] and [`wheel_input`] say once what a
//! modifier does to the mouse, for the window and for `--keys` alike.

mod parse;

use crate::camera_control::CameraInput;
use crate::settings::{ColorTexture, ModelKind, NormalTexture, TextureFilter};

pub use parse::{KeyParseError, parse_input_sequence, parse_input_word};

/// Something the user asks for. Mouse input is an [`InputEvent`].
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum Command {
    /// Leave the viewer.
    Quit,
    /// Show or hide the axes and the light markers.
    ToggleAxes,
    /// Terrain (tessellation shaders) or the model.
    ToggleTessellation,
    /// Reload the shader files and rebuild the programs.
    ReloadShaders,
    /// Gouraud ↔ Phong illumination.
    CycleIllumination,
    /// Point lights ↔ spots.
    ToggleSpots,
    /// Phong ↔ Blinn specular.
    ToggleBlinn,
    /// OpenGL ↔ Direct3D spot.
    ToggleSpotStyle,
    /// Shininess × 1.1.
    ShininessUp,
    /// Shininess ÷ 1.1.
    ShininessDown,
    /// Spot opening angle + 1°.
    SpotAngleUp,
    /// Spot opening angle − 1°.
    SpotAngleDown,
    /// Spot exponent + 1.
    SpotExponentUp,
    /// Spot exponent − 1.
    SpotExponentDown,
    /// Next model.
    CycleModel,
    /// Next colour texture.
    CycleColorTexture,
    /// Next normal texture.
    CycleNormalTexture,
    /// Inner tessellation level + 1.
    InnerUp,
    /// Inner tessellation level − 1.
    InnerDown,
    /// Outer tessellation level + 1.
    OuterUp,
    /// Outer tessellation level − 1.
    OuterDown,
    /// Both tessellation levels + 1.
    BothUp,
    /// Both tessellation levels − 1.
    BothDown,
    /// Perspective ↔ orthographic.
    ToggleProjection,
    /// Wireframe ↔ filled.
    ToggleWireframe,
    /// Normals as colours.
    ToggleShowNormals,
    /// Restore the camera, the lights and the model's orientation.
    ResetView,
    /// Sliding time back to 0.
    ResetTime,
    /// Sliding time runs or stops.
    ToggleTime,
    /// Automatic rotation of the model and orbit of the lights.
    ToggleAutoRotate,
    /// Simplified ↔ tangent-space bump mapping (beyond the spec).
    ToggleBumpMode,
    /// Texture filtering: nearest, linear, trilinear (beyond the spec).
    CycleTextureFilter,
    /// The course's look ↔ sRGB-correct lighting (beyond the spec).
    ToggleColorSpace,
    /// Key help overlay (beyond the spec).
    ToggleHelp,
    /// Terrain lit and textured, or coloured by height (beyond the spec).
    ToggleTerrainLighting,
    /// Terrain as one patch with the uniform levels, or a grid of patches
    /// with distance-driven levels (beyond the spec).
    ToggleTerrainLod,
    /// Terrain from the tessellation shaders, or from a grid subdivided
    /// on the CPU (beyond the spec; a browser has only the grid).
    ToggleTerrainMesh,
    /// Save a screenshot (beyond the spec).
    Screenshot,
    /// Multisampling: none, 2×, 4× … up to the driver's maximum (beyond
    /// the spec).
    CycleMsaa,
    /// With a course shader folder: the student's picture, beside lueur's
    /// reference, their difference (beyond the spec).
    CycleCompare,
}

/// A mouse button that drags.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum MouseButton {
    /// Turns the object.
    Left,
    /// Turns the nearest light's spot.
    Middle,
    /// Moves the nearest light.
    Right,
}

/// One user input, from a window or from `--keys`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum InputEvent {
    /// A key's command.
    Command(Command),
    /// A drag of `dx`, `dy` pixels (y down) starting at `from` (pixels
    /// from the top-left corner; `None` means the viewport's centre).
    Drag {
        /// The held button.
        button: MouseButton,
        /// Horizontal motion in pixels, right positive.
        dx: f32,
        /// Vertical motion in pixels, down positive.
        dy: f32,
        /// Where the drag began.
        from: Option<(f32, f32)>,
    },
    /// Wheel notches, away from the user positive.
    Wheel(f32),
    /// A value set directly (the panel's sliders and lists), within the
    /// same bounds as the keys.
    Set(SetValue),
    /// The camera controls (held keys, modifier drags, Ctrl + wheel).
    Camera(CameraInput),
}

/// Modifier keys held during a mouse action.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Hash)]
pub struct Modifiers {
    /// Shift: drags move the camera.
    pub shift: bool,
    /// Control: the wheel zooms.
    pub ctrl: bool,
}

/// What a drag with `button` held does under `modifiers`: Shift + left
/// orbits the camera and Shift + right pans it; every other drag is the
/// TP's (Appendix A).
pub fn drag_input(
    button: MouseButton,
    modifiers: Modifiers,
    dx: f32,
    dy: f32,
    from: Option<(f32, f32)>,
) -> InputEvent {
    match (modifiers.shift, button) {
        (true, MouseButton::Left) => InputEvent::Camera(CameraInput::Orbit { dx, dy }),
        (true, MouseButton::Right) => InputEvent::Camera(CameraInput::Pan { dx, dy }),
        _ => InputEvent::Drag {
            button,
            dx,
            dy,
            from,
        },
    }
}

/// What `notches` of the wheel do under `modifiers`: Ctrl + wheel zooms
/// the camera; the plain wheel sizes the spots (Appendix A).
pub fn wheel_input(modifiers: Modifiers, notches: f32) -> InputEvent {
    if modifiers.ctrl {
        InputEvent::Camera(CameraInput::Zoom(notches))
    } else {
        InputEvent::Wheel(notches)
    }
}

/// A value the panel sets.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum SetValue {
    /// The model's shininess.
    Shininess(f32),
    /// Every spot's opening angle, degrees.
    SpotAngleDeg(f32),
    /// Every spot's exponent.
    SpotExponent(f32),
    /// Inner tessellation level.
    TessInner(u32),
    /// Outer tessellation level.
    TessOuter(u32),
    /// The displayed model.
    Model(ModelKind),
    /// The colour texture.
    ColorTexture(ColorTexture),
    /// The normal texture.
    NormalTexture(NormalTexture),
    /// Texture filtering.
    TextureFilter(TextureFilter),
    /// Multisampling samples per pixel (ignored unless the driver takes
    /// them).
    MsaaSamples(u32),
    /// What the view shows of a course folder against the reference.
    Compare(crate::settings::CompareView),
    /// The split view's line, as a fraction of the width (clamped to
    /// `[0, 1]`; a non-finite value is ignored).
    CompareSplit(f32),
}

/// A key, the command it sends and what it does.
#[derive(Clone, Copy, Debug)]
pub struct KeyBinding {
    /// The key's name, as typed in `--keys` and shown in the help.
    pub key: &'static str,
    /// What it does.
    pub command: Command,
    /// English description.
    pub description: &'static str,
    /// The spec's own words (Appendix A), or `None` for keys beyond it.
    pub spec: Option<&'static str>,
}

const fn bind(
    key: &'static str,
    command: Command,
    description: &'static str,
    spec: &'static str,
) -> KeyBinding {
    KeyBinding {
        key,
        command,
        description,
        spec: Some(spec),
    }
}

const fn extra(key: &'static str, command: Command, description: &'static str) -> KeyBinding {
    KeyBinding {
        key,
        command,
        description,
        spec: None,
    }
}

/// Every key binding: Appendix A's in its order, then lueur's additions.
pub const KEY_TABLE: &[KeyBinding] = &[
    bind("q", Command::Quit, "Quit", "Quitter l'application"),
    bind(
        "x",
        Command::ToggleAxes,
        "Show/hide the axes and the light markers (with spot directions)",
        "Activer/désactiver l'affichage des axes",
    ),
    bind(
        "9",
        Command::ToggleTessellation,
        "Terrain from the tessellation shaders / the model",
        "Permuter l'utilisation des nuanceurs de tessellation",
    ),
    bind(
        "v",
        Command::ReloadShaders,
        "Reload the shader files (the last good program stays on error)",
        "Recharger les fichiers des nuanceurs et recréer le programme",
    ),
    bind(
        "p",
        Command::CycleIllumination,
        "Illumination model: Gouraud, Phong",
        "Alterner entre le modèle d'illumination : Gouraud, Phong",
    ),
    bind(
        "y",
        Command::ToggleSpots,
        "Point lights / spots",
        "Alterner entre l'utilisation des sources ponctuelles ou spots",
    ),
    bind(
        "r",
        Command::ToggleBlinn,
        "Specular model: Phong, Blinn",
        "Alterner entre le modèle de réflexion spéculaire : Phong, Blinn",
    ),
    bind(
        "d",
        Command::ToggleSpotStyle,
        "Spot model: OpenGL, Direct3D",
        "Alterner entre le modèle de spot : OpenGL, Direct3D",
    ),
    bind(
        "h",
        Command::ShininessUp,
        "Shininess × 1.1",
        "Incrémenter le coefficient de brillance",
    ),
    bind(
        "b",
        Command::ShininessDown,
        "Shininess ÷ 1.1",
        "Décrémenter le coefficient de brillance",
    ),
    bind(
        "c",
        Command::SpotAngleUp,
        "Spot opening angle + 1° (up to 90°)",
        "Incrémenter l'angle d'ouverture du cône du spot",
    ),
    bind(
        "f",
        Command::SpotAngleDown,
        "Spot opening angle − 1° (down to 0°)",
        "Décrémenter l'angle d'ouverture du cône du spot",
    ),
    bind(
        "w",
        Command::SpotExponentUp,
        "Spot exponent + 1 (up to 100)",
        "Incrémenter l'exposant du spot",
    ),
    bind(
        "s",
        Command::SpotExponentDown,
        "Spot exponent − 1 (down to 0)",
        "Décrémenter l'exposant du spot",
    ),
    bind(
        "m",
        Command::CycleModel,
        "Model: cube, torus, sphere, teapot, cylinder, cone",
        "Choisir le modèle affiché : cube, tore, sphère, théière, cylindre, cône",
    ),
    bind(
        "t",
        Command::CycleColorTexture,
        "Colour texture: none, Earth, checkerboard, wall, metal, mosaic",
        "Choisir la texture de couleurs utilisée : aucune, Terre, échiquier, mur, métal, mosaique",
    ),
    bind(
        "e",
        Command::CycleNormalTexture,
        "Normal texture: none, stone, bubbles, wall, brick, circuit",
        "Choisir la texture de normales utilisée : aucune, pierre, bulles, mur, brique, circuit",
    ),
    bind(
        "i",
        Command::InnerUp,
        "Inner tessellation level + 1",
        "Augmenter le niveau de tessellation interne",
    ),
    bind(
        "k",
        Command::InnerDown,
        "Inner tessellation level − 1",
        "Diminuer le niveau de tessellation interne",
    ),
    bind(
        "o",
        Command::OuterUp,
        "Outer tessellation level + 1",
        "Augmenter le niveau de tessellation externe",
    ),
    bind(
        "l",
        Command::OuterDown,
        "Outer tessellation level − 1",
        "Diminuer le niveau de tessellation externe",
    ),
    bind(
        "u",
        Command::BothUp,
        "Both tessellation levels + 1",
        "Augmenter les deux niveaux de tessellation",
    ),
    bind(
        "j",
        Command::BothDown,
        "Both tessellation levels − 1",
        "Diminuer les deux niveaux de tessellation",
    ),
    bind(
        "slash",
        Command::ToggleProjection,
        "Projection: perspective, orthographic",
        "Permuter la projection : perspective ou orthogonale",
    ),
    bind(
        "g",
        Command::ToggleWireframe,
        "Wireframe / filled",
        "Permuter l'affichage en fil de fer ou plein",
    ),
    bind(
        "n",
        Command::ToggleShowNormals,
        "Normals as colours (debugging)",
        "Utiliser ou non les normales calculées comme couleur (pour le débogage)",
    ),
    bind(
        "0",
        Command::ResetView,
        "Restore the camera, the lights and the model's orientation",
        "Remplacer Caméra et Lumière afin d'avoir une belle vue",
    ),
    bind(
        "z",
        Command::ResetTime,
        "Sliding time back to 0",
        "Remettre le temps à 0",
    ),
    bind(
        "a",
        Command::ToggleTime,
        "Sliding time runs / stops",
        "Le temps avance ou est à l'arrêt",
    ),
    bind(
        "space",
        Command::ToggleAutoRotate,
        "Automatic rotation of the model (and orbit of the lights)",
        "Permuter la rotation automatique du modèle",
    ),
    extra("escape", Command::Quit, "Quit"),
    extra("f1", Command::ToggleHelp, "Show/hide the key help"),
    extra(
        "f2",
        Command::ToggleBumpMode,
        "Bump mapping: the spec's simplification / tangent space",
    ),
    extra(
        "f3",
        Command::ToggleTerrainLighting,
        "Terrain: coloured by height (the spec) / lit and textured",
    ),
    extra(
        "f4",
        Command::ToggleTerrainLod,
        "Terrain: one patch (the course) / 8×8 patches with distance-driven levels",
    ),
    extra(
        "f5",
        Command::CycleTextureFilter,
        "Texture filtering: nearest, linear (the default), trilinear",
    ),
    extra(
        "f6",
        Command::ToggleColorSpace,
        "Colour: the course's look (8-bit values lit as stored) / sRGB-correct (textures decoded, lit in linear space, encoded)",
    ),
    extra(
        "f7",
        Command::ToggleTerrainMesh,
        "Terrain: from the tessellation shaders / from a grid subdivided on the CPU (as in a browser)",
    ),
    extra(
        "f8",
        Command::CycleMsaa,
        "Multisampling (MSAA): off, 2×, 4× … up to the driver's maximum",
    ),
    extra(
        "f9",
        Command::CycleCompare,
        "With --course-shaders: your picture / beside lueur's reference (a line you drag) / their difference, amplified",
    ),
    extra(
        "f12",
        Command::Screenshot,
        "Save the 3-D view as a PNG (timestamped, in the working directory)",
    ),
];

/// A mouse action, for the help table.
#[derive(Clone, Copy, Debug)]
pub struct MouseBinding {
    /// How it is written in `--keys`.
    pub syntax: &'static str,
    /// What it does.
    pub description: &'static str,
    /// The spec's own words, or `None` for actions beyond it.
    pub spec: Option<&'static str>,
}

/// The mouse actions of Appendix A, then the camera's (with a modifier).
pub const MOUSE_TABLE: &[MouseBinding] = &[
    MouseBinding {
        syntax: "lmb:DX,DY",
        description: "Left drag: turn the object",
        spec: Some("Tourner l'objet"),
    },
    MouseBinding {
        syntax: "mmb:DX,DY",
        description: "Middle drag: turn the spot of the light nearest the cursor",
        spec: Some("Modifier l'orientation du spot"),
    },
    MouseBinding {
        syntax: "rmb:DX,DY",
        description: "Right drag: move the light nearest the cursor",
        spec: Some("Déplacer la lumière"),
    },
    MouseBinding {
        syntax: "wheel:N",
        description: "Wheel: spot size (opening angle ±1° per notch)",
        spec: Some("Changer la taille du spot"),
    },
    MouseBinding {
        syntax: "shift+lmb:DX,DY",
        description: "Shift + left drag: orbit the camera around its target (the window's height is half a turn)",
        spec: None,
    },
    MouseBinding {
        syntax: "shift+rmb:DX,DY",
        description: "Shift + right drag: pan the camera (the scene follows the cursor)",
        spec: None,
    },
    MouseBinding {
        syntax: "ctrl+wheel:N",
        description: "Ctrl + wheel: zoom the camera (distance ÷ 1.1 per notch away)",
        spec: None,
    },
];

/// The binding of a key name, if any.
pub fn binding(key: &str) -> Option<&'static KeyBinding> {
    KEY_TABLE.iter().find(|b| b.key == key)
}

/// The first key bound to `command` (for the HUD).
pub fn key_of(command: Command) -> Option<&'static str> {
    KEY_TABLE
        .iter()
        .find(|b| b.command == command)
        .map(|b| b.key)
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn every_appendix_a_key_is_bound_once() {
        let spec_keys = [
            "q", "x", "9", "v", "p", "y", "r", "d", "h", "b", "c", "f", "w", "s", "m", "t", "e",
            "i", "k", "o", "l", "u", "j", "slash", "g", "n", "0", "z", "a", "space",
        ];
        for k in spec_keys {
            let b = binding(k).unwrap_or_else(|| panic!("{k} is not bound"));
            assert!(b.spec.is_some(), "{k} should quote Appendix A");
        }
        let mut seen = HashSet::new();
        for b in KEY_TABLE {
            assert!(seen.insert(b.key), "{} bound twice", b.key);
        }
        assert_eq!(KEY_TABLE.iter().filter(|b| b.spec.is_some()).count(), 30);
    }
}
