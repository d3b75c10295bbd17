//! The camera controls any scene needs: orbit about the target, zoom and
//! pan, from held keys and from modifier drags, none of which takes an
//! Appendix A binding (the TP's own mouse stays the spec's: see
//! `systems.rs`). Held keys move per second of `Time::delta_secs`, drags
//! per pixel as the TP's drags do: a drag across the viewport's height is
//! half a turn, whatever the window's size. Zoom stops at the distances
//! [`Camera::min_distance`] and [`Camera::max_distance`] give, the
//! elevation short of the poles; `0` restores the scene's camera.
//!
//! Plain data and functions over a [`Camera`]: no world, no GL.

use glam::{UVec2, Vec3};

use crate::camera::{Camera, MAX_PHI_DEG};
use crate::settings::Projection;

/// Orbit speed of a held arrow key.
pub const ORBIT_DEG_PER_SEC: f32 = 90.0;

/// Orbit of a drag across the whole viewport height (the TP's drags turn
/// the model as much).
pub const ORBIT_DEG_PER_VIEW_HEIGHT: f32 = 180.0;

/// Factor by which a held zoom key divides (in) or multiplies (out) the
/// distance each second.
pub const ZOOM_PER_SEC: f32 = 2.0;

/// Factor by which one wheel notch divides (away from the user) or
/// multiplies (towards) the distance.
pub const ZOOM_PER_NOTCH: f32 = 1.1;

/// Fraction of the visible height a held pan key moves the view each second.
pub const PAN_VIEWS_PER_SEC: f32 = 0.5;

/// What a held camera key does.
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash)]
pub enum CameraMotion {
    /// The eye goes left around the target.
    OrbitLeft,
    /// The eye goes right around the target.
    OrbitRight,
    /// The eye goes up around the target.
    OrbitUp,
    /// The eye goes down around the target.
    OrbitDown,
    /// Eye and target move left.
    PanLeft,
    /// Eye and target move right.
    PanRight,
    /// Eye and target move up the screen.
    PanUp,
    /// Eye and target move down the screen.
    PanDown,
    /// The eye comes closer to the target.
    ZoomIn,
    /// The eye moves away from the target.
    ZoomOut,
}

impl CameraMotion {
    /// Every motion.
    pub const ALL: [CameraMotion; 10] = [
        Self::OrbitLeft,
        Self::OrbitRight,
        Self::OrbitUp,
        Self::OrbitDown,
        Self::PanLeft,
        Self::PanRight,
        Self::PanUp,
        Self::PanDown,
        Self::ZoomIn,
        Self::ZoomOut,
    ];

    fn index(self) -> usize {
        self as usize
    }
}

/// One camera input, from a window or from `--keys`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub enum CameraInput {
    /// A drag that orbits (Shift + left button), in pixels, y down.
    Orbit {
        /// Horizontal motion, right positive.
        dx: f32,
        /// Vertical motion, down positive.
        dy: f32,
    },
    /// A drag that pans (Shift + right button), in pixels, y down: the
    /// scene follows the cursor.
    Pan {
        /// Horizontal motion, right positive.
        dx: f32,
        /// Vertical motion, down positive.
        dy: f32,
    },
    /// Wheel notches that zoom (Ctrl + wheel), away from the user (in) positive.
    Zoom(f32),
    /// A camera key goes down or up; it moves the camera every step it
    /// is down.
    Hold {
        /// What the key does.
        motion: CameraMotion,
        /// Pressed (`true`) or released.
        down: bool,
    },
    /// A camera key pressed and released within one step: one step of
    /// its motion (a key word in `--keys`).
    Tap(CameraMotion),
    /// Every camera key up (the window lost the keyboard).
    ReleaseAll,
}

/// A camera key, the motion it drives while held, and what it does.
#[derive(Clone, Copy, Debug)]
pub struct CameraKey {
    /// The key's name, as typed in `--keys` and shown in the help.
    pub key: &'static str,
    /// What holding it does.
    pub motion: CameraMotion,
    /// English description.
    pub description: &'static str,
}

const fn camera_key(
    key: &'static str,
    motion: CameraMotion,
    description: &'static str,
) -> CameraKey {
    CameraKey {
        key,
        motion,
        description,
    }
}

/// The camera keys: none is an Appendix A key.
pub const CAMERA_KEYS: &[CameraKey] = &[
    camera_key(
        "left",
        CameraMotion::OrbitLeft,
        "Camera: the eye orbits left around the target (held: 90° a second)",
    ),
    camera_key(
        "right",
        CameraMotion::OrbitRight,
        "Camera: the eye orbits right around the target",
    ),
    camera_key(
        "up",
        CameraMotion::OrbitUp,
        "Camera: the eye orbits up (stopping 1° short of the pole)",
    ),
    camera_key(
        "down",
        CameraMotion::OrbitDown,
        "Camera: the eye orbits down (stopping 1° short of the pole)",
    ),
    camera_key(
        "shift+left",
        CameraMotion::PanLeft,
        "Camera: pan left (held: half the view a second)",
    ),
    camera_key("shift+right", CameraMotion::PanRight, "Camera: pan right"),
    camera_key("shift+up", CameraMotion::PanUp, "Camera: pan up"),
    camera_key("shift+down", CameraMotion::PanDown, "Camera: pan down"),
    camera_key(
        "plus",
        CameraMotion::ZoomIn,
        "Camera: zoom in (held: the distance halves each second, down to twice the near distance)",
    ),
    camera_key(
        "minus",
        CameraMotion::ZoomOut,
        "Camera: zoom out (held: the distance doubles each second, up to 0.8 × the far distance)",
    ),
    camera_key("pageup", CameraMotion::ZoomIn, "Camera: zoom in, as `plus`"),
    camera_key(
        "pagedown",
        CameraMotion::ZoomOut,
        "Camera: zoom out, as `minus`",
    ),
];

/// The motion of a camera key's name, if it is one.
pub fn camera_motion(key: &str) -> Option<CameraMotion> {
    CAMERA_KEYS.iter().find(|k| k.key == key).map(|k| k.motion)
}

/// The camera keys down now, and those pressed and released since the
/// last step (each gives one step of motion, so a quick tap moves too).
#[derive(Clone, Debug, Default, PartialEq, Eq)]
pub struct HeldKeys {
    held: [bool; CameraMotion::ALL.len()],
    /// Pressed since the last step (a release before the step is a tap).
    fresh: [bool; CameraMotion::ALL.len()],
    taps: [u32; CameraMotion::ALL.len()],
}

impl HeldKeys {
    /// Whether the key of `motion` is down.
    pub fn is_held(&self, motion: CameraMotion) -> bool {
        self.held[motion.index()]
    }

    fn press(&mut self, motion: CameraMotion) {
        let i = motion.index();
        if !self.held[i] {
            self.held[i] = true;
            self.fresh[i] = true;
        }
    }

    fn release(&mut self, motion: CameraMotion) {
        let i = motion.index();
        if self.held[i] && self.fresh[i] {
            self.taps[i] += 1;
        }
        self.held[i] = false;
        self.fresh[i] = false;
    }

    /// Whether no key is down and none was tapped since the last step, so
    /// a step moves nothing and has nothing to forget.
    fn is_idle(&self) -> bool {
        *self == Self::default()
    }

    /// Steps of `motion` this frame (taps, plus one while held), forgetting the taps.
    fn take_steps(&mut self, motion: CameraMotion) -> u32 {
        let i = motion.index();
        let steps = self.taps[i] + u32::from(self.held[i]);
        self.taps[i] = 0;
        self.fresh[i] = false;
        steps
    }
}

/// Turns the eye about the target: `dtheta_deg` around the vertical
/// axis (positive: the eye goes right), `dphi_deg` up, stopping short of
/// the poles. In f64, so that no drag or hold is long enough to overflow.
fn orbit(camera: &mut Camera, dtheta_deg: f64, dphi_deg: f64) {
    camera.theta_deg = (f64::from(camera.theta_deg) + dtheta_deg).rem_euclid(360.0) as f32;
    let phi = f64::from(MAX_PHI_DEG);
    camera.phi_deg = (f64::from(camera.phi_deg) + dphi_deg).clamp(-phi, phi) as f32;
}

/// Moves eye and target together along the screen's right and up axes,
/// in world units, keeping the target within [`Camera::max_pan`] of
/// `home` (the scene's target): beyond it the scene is past the far
/// plane, and a target far enough from the origin would leave no bits
/// for the eye's distance, so the view matrix would not be finite. The
/// offset is taken in f64, where no pan overflows. A target a scene put
/// beyond the range is not pulled in by a pan that moves it nowhere.
fn pan(camera: &mut Camera, home: Vec3, right: f64, up: f64) {
    let (r, u) = camera.axes();
    let offset =
        camera.target.as_dvec3() - home.as_dvec3() + r.as_dvec3() * right + u.as_dvec3() * up;
    let limit = f64::from(camera.max_pan()).max(camera.target.as_dvec3().distance(home.as_dvec3()));
    if offset.is_finite() {
        camera.target = (home.as_dvec3() + offset.clamp_length_max(limit)).as_vec3();
    }
}

/// Multiplies the distance by `factor` within the controls' range (a
/// camera a scene placed outside it is never pulled in: it can only come
/// back towards the range), and the orthographic box with it, so both
/// projections zoom alike.
fn zoom(camera: &mut Camera, factor: f32) {
    let d = camera.distance;
    let lo = camera.min_distance().min(d);
    let hi = camera.max_distance().max(d);
    let next = (d * factor).clamp(lo, hi);
    if d > 0.0 && next.is_finite() {
        camera.ortho_half_height *= next / d;
        camera.distance = next;
    }
}

/// Applies one camera input in a viewport of `viewport` pixels; `home`
/// is the scene's camera, whose target bounds the pans.
pub fn apply_camera_input(
    camera: &mut Camera,
    home: &Camera,
    held: &mut HeldKeys,
    input: CameraInput,
    projection: Projection,
    viewport: UVec2,
) {
    match input {
        CameraInput::Orbit { dx, dy } => {
            let deg_per_px = f64::from(ORBIT_DEG_PER_VIEW_HEIGHT) / f64::from(viewport.y.max(1));
            // The scene follows the cursor: a drag right takes the eye left.
            orbit(
                camera,
                -f64::from(dx) * deg_per_px,
                f64::from(dy) * deg_per_px,
            );
        }
        CameraInput::Pan { dx, dy } => {
            let u = f64::from(camera.units_per_pixel(projection, camera.distance, viewport.y));
            pan(camera, home.target, -f64::from(dx) * u, f64::from(dy) * u);
        }
        CameraInput::Zoom(notches) => zoom(camera, ZOOM_PER_NOTCH.powf(-notches)),
        CameraInput::Hold { motion, down: true } => held.press(motion),
        CameraInput::Hold {
            motion,
            down: false,
        } => held.release(motion),
        CameraInput::Tap(motion) => held.taps[motion.index()] += 1,
        CameraInput::ReleaseAll => {
            for m in CameraMotion::ALL {
                held.release(m);
            }
        }
    }
}

/// The camera keys' system: moves the camera by what the held keys do
/// in `delta_secs`, so the motion per second is the same at any frame
/// rate; `home` is the scene's camera, whose target bounds the pans.
pub fn drive_camera(
    camera: &mut Camera,
    home: &Camera,
    held: &mut HeldKeys,
    projection: Projection,
    delta_secs: f64,
) {
    if held.is_idle() {
        return;
    }
    for motion in CameraMotion::ALL {
        let steps = held.take_steps(motion);
        if steps == 0 {
            continue;
        }
        let secs = f64::from(steps) * delta_secs;
        let turn = f64::from(ORBIT_DEG_PER_SEC) * secs;
        // The visible height at the target, whatever the pixel count.
        let slide = f64::from(PAN_VIEWS_PER_SEC)
            * secs
            * f64::from(camera.units_per_pixel(projection, camera.distance, 1));
        // A hold too long for an f32 zooms by 0 or infinity: the limit.
        let zoom_secs = secs as f32;
        match motion {
            CameraMotion::OrbitLeft => orbit(camera, -turn, 0.0),
            CameraMotion::OrbitRight => orbit(camera, turn, 0.0),
            CameraMotion::OrbitUp => orbit(camera, 0.0, turn),
            CameraMotion::OrbitDown => orbit(camera, 0.0, -turn),
            CameraMotion::PanLeft => pan(camera, home.target, -slide, 0.0),
            CameraMotion::PanRight => pan(camera, home.target, slide, 0.0),
            CameraMotion::PanUp => pan(camera, home.target, 0.0, slide),
            CameraMotion::PanDown => pan(camera, home.target, 0.0, -slide),
            CameraMotion::ZoomIn => zoom(camera, ZOOM_PER_SEC.powf(-zoom_secs)),
            CameraMotion::ZoomOut => zoom(camera, ZOOM_PER_SEC.powf(zoom_secs)),
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::collections::HashSet;

    #[test]
    fn every_camera_key_is_named_once_and_every_motion_has_a_key() {
        let mut seen = HashSet::new();
        for k in CAMERA_KEYS {
            assert!(seen.insert(k.key), "{} named twice", k.key);
            assert!(
                crate::commands::binding(k.key).is_none(),
                "{} is a command key",
                k.key
            );
            assert_eq!(camera_motion(k.key), Some(k.motion));
        }
        for m in CameraMotion::ALL {
            assert!(CAMERA_KEYS.iter().any(|k| k.motion == m), "{m:?}");
        }
        assert_eq!(
            CameraMotion::ALL[CameraMotion::ZoomOut.index()],
            CameraMotion::ZoomOut
        );
    }

    #[test]
    fn a_tap_moves_one_step_and_a_held_key_every_step_until_released() {
        let mut held = HeldKeys::default();
        let mut c = Camera::default();
        let home = Camera::default();
        let vp = UVec2::new(900, 600);
        let p = Projection::Perspective;
        apply_camera_input(
            &mut c,
            &home,
            &mut held,
            CameraInput::Tap(CameraMotion::OrbitRight),
            p,
            vp,
        );
        drive_camera(&mut c, &home, &mut held, p, 0.1);
        assert!((c.theta_deg - 39.0).abs() < 1e-4, "{}", c.theta_deg);
        drive_camera(&mut c, &home, &mut held, p, 0.1);
        assert!((c.theta_deg - 39.0).abs() < 1e-4, "a tap is one step");
        // Pressed and released before the step: one step too.
        let hold = |down| CameraInput::Hold {
            motion: CameraMotion::OrbitRight,
            down,
        };
        apply_camera_input(&mut c, &home, &mut held, hold(true), p, vp);
        apply_camera_input(&mut c, &home, &mut held, hold(false), p, vp);
        drive_camera(&mut c, &home, &mut held, p, 0.1);
        assert!((c.theta_deg - 48.0).abs() < 1e-4, "{}", c.theta_deg);
        apply_camera_input(&mut c, &home, &mut held, hold(true), p, vp);
        for _ in 0..3 {
            drive_camera(&mut c, &home, &mut held, p, 0.1);
        }
        assert!(held.is_held(CameraMotion::OrbitRight));
        apply_camera_input(&mut c, &home, &mut held, CameraInput::ReleaseAll, p, vp);
        drive_camera(&mut c, &home, &mut held, p, 0.1);
        assert!((c.theta_deg - 75.0).abs() < 1e-3, "{}", c.theta_deg);
        assert!(!held.is_held(CameraMotion::OrbitRight));
    }

    #[test]
    fn zoom_stops_at_the_range_and_never_pulls_a_camera_from_outside() {
        let mut c = Camera::default();
        for _ in 0..1000 {
            zoom(&mut c, 0.5);
        }
        assert_eq!(c.distance, c.min_distance());
        assert!(c.ortho_half_height > 0.0 && c.ortho_half_height.is_finite());
        for _ in 0..1000 {
            zoom(&mut c, 2.0);
        }
        assert_eq!(c.distance, c.max_distance());
        // Zooming back in and out again returns the orthographic box too.
        let mut d = Camera::default();
        zoom(&mut d, 0.5);
        zoom(&mut d, 2.0);
        assert!((d.ortho_half_height - 8.0).abs() < 1e-5);
        // A scene's camera beyond the range only comes back towards it.
        let mut far = Camera {
            distance: 59.0,
            ..Camera::default()
        };
        zoom(&mut far, 1.5);
        assert_eq!(far.distance, 59.0);
        zoom(&mut far, 0.9);
        assert!((far.distance - 53.1).abs() < 1e-4);
    }
}
