//! The orbiting camera and its projections. The eye circles `target` at
//! `distance`, placed by two angles; the matrices are computed on demand so
//! the camera holds no derived state that could drift.

use glam::camera::rh::{proj::opengl, view::look_at_mat4};
use glam::{Mat4, Vec3};
use serde::Serialize;

use crate::settings::Projection;

/// An orbit camera looking at `target`.
#[derive(Clone, Copy, Debug, PartialEq, Serialize)]
pub struct Camera {
    /// Angle around the vertical axis, from +Z towards +X, in degrees.
    pub theta_deg: f32,
    /// Elevation above the horizontal plane, in degrees.
    pub phi_deg: f32,
    /// Distance from the eye to `target`.
    pub distance: f32,
    /// The point looked at.
    pub target: Vec3,
    /// Vertical field of view of the perspective projection, in degrees.
    pub fovy_deg: f32,
    /// Near clipping distance.
    pub near: f32,
    /// Far clipping distance.
    pub far: f32,
    /// Half-height of the orthographic box.
    pub ortho_half_height: f32,
}

impl Default for Camera {
    /// The course's view: distance 30, 35° field of view, near 0.1,
    /// far 60, orthographic half-size 8, seen from a little above.
    fn default() -> Self {
        Self {
            theta_deg: 30.0,
            phi_deg: 20.0,
            distance: 30.0,
            target: Vec3::ZERO,
            fovy_deg: 35.0,
            near: 0.1,
            far: 60.0,
            ortho_half_height: 8.0,
        }
    }
}

/// Elevation limit that keeps the view's up vector well defined: the
/// camera stops short of the poles instead of flipping over them.
pub const MAX_PHI_DEG: f32 = 89.0;

/// The closest the camera controls bring the eye to the target, in near
/// distances: the target stays in front of the near plane, so zooming in
/// never passes through it.
const MIN_DISTANCE_IN_NEARS: f32 = 2.0;

/// The farthest the camera controls take the eye, as a fraction of the
/// far distance: the target stays inside the frustum with a fifth of the
/// depth range behind it for what surrounds it.
const MAX_DISTANCE_OF_FAR: f32 = 0.8;

impl Camera {
    /// The eye position in world space.
    pub fn eye(&self) -> Vec3 {
        let (st, ct) = self.theta_deg.to_radians().sin_cos();
        let (sp, cp) = self.phi_deg.to_radians().sin_cos();
        self.target + self.distance * Vec3::new(cp * st, sp, cp * ct)
    }

    /// World → camera matrix (`matrVisu`).
    pub fn view(&self) -> Mat4 {
        self.view_from(self.eye())
    }

    /// [`Self::view`] for the `eye` that [`Self::eye`] gave, for a caller
    /// that needs both.
    pub fn view_from(&self, eye: Vec3) -> Mat4 {
        look_at_mat4(eye, self.target, Vec3::Y)
    }

    /// Camera → clip matrix (`matrProj`) for a viewport of `width`×`height`
    /// pixels. A zero-sized viewport (a minimised window) uses aspect 1
    /// rather than dividing by zero.
    pub fn projection(&self, projection: Projection, width: u32, height: u32) -> Mat4 {
        let aspect = if width == 0 || height == 0 {
            1.0
        } else {
            width as f32 / height as f32
        };
        match projection {
            Projection::Perspective => {
                opengl::perspective(self.fovy_deg.to_radians(), aspect, self.near, self.far)
            }
            Projection::Orthographic => {
                let h = self.ortho_half_height;
                opengl::orthographic(-h * aspect, h * aspect, -h, h, self.near, self.far)
            }
        }
    }

    /// Camera right and up axes in world space.
    pub fn axes(&self) -> (Vec3, Vec3) {
        let inv = self.view().inverse();
        (inv.x_axis.truncate(), inv.y_axis.truncate())
    }

    /// The nearest distance to the target the camera controls allow.
    pub fn min_distance(&self) -> f32 {
        MIN_DISTANCE_IN_NEARS * self.near
    }

    /// The farthest distance from the target the camera controls allow
    /// (never below [`Self::min_distance`]).
    pub fn max_distance(&self) -> f32 {
        (MAX_DISTANCE_OF_FAR * self.far).max(self.min_distance())
    }

    /// The farthest the camera controls pan the target from the scene's
    /// own: the far distance, as deep as the camera sees.
    pub fn max_pan(&self) -> f32 {
        self.far
    }

    /// World units a pixel spans at `depth` in front of the eye, in a
    /// viewport `height_px` pixels high: what a drag along the screen
    /// moves a point at that depth by, so the point follows the cursor.
    pub fn units_per_pixel(&self, projection: Projection, depth: f32, height_px: u32) -> f32 {
        let h = height_px.max(1) as f32;
        match projection {
            Projection::Perspective => {
                2.0 * depth.max(self.near) * (self.fovy_deg.to_radians() * 0.5).tan() / h
            }
            Projection::Orthographic => 2.0 * self.ortho_half_height / h,
        }
    }

    /// Keeps the camera usable after any edit: elevation away from the
    /// poles, distance inside the clipping range, angles wrapped.
    pub fn sanitize(&mut self) {
        // Already in range it stays as it is: no division every frame.
        if !(0.0..360.0).contains(&self.theta_deg) {
            self.theta_deg = self.theta_deg.rem_euclid(360.0);
        }
        self.phi_deg = self.phi_deg.clamp(-MAX_PHI_DEG, MAX_PHI_DEG);
        self.near = self.near.max(1e-4);
        self.far = self.far.max(self.near * 2.0);
        self.distance = self.distance.clamp(self.near, self.far);
        self.fovy_deg = self.fovy_deg.clamp(1.0, 170.0);
        self.ortho_half_height = self.ortho_half_height.max(1e-3);
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn eye_is_at_distance_and_looks_at_target() {
        let c = Camera::default();
        assert!((c.eye().length() - 30.0).abs() < 1e-4);
        let target_in_view = c.view().transform_point3(c.target);
        assert!(target_in_view.x.abs() < 1e-4 && target_in_view.y.abs() < 1e-4);
        assert!((target_in_view.z + 30.0).abs() < 1e-3);
    }

    #[test]
    fn zero_viewport_gives_finite_projection() {
        let c = Camera::default();
        for p in Projection::ALL {
            let m = c.projection(*p, 0, 0);
            assert!(m.to_cols_array().iter().all(|v| v.is_finite()));
        }
    }

    #[test]
    fn sanitize_clamps() {
        let mut c = Camera {
            phi_deg: 120.0,
            distance: 1e6,
            theta_deg: -30.0,
            ..Camera::default()
        };
        c.sanitize();
        assert_eq!(c.phi_deg, MAX_PHI_DEG);
        assert_eq!(c.distance, c.far);
        assert_eq!(c.theta_deg, 330.0);
    }

    #[test]
    fn the_controls_range_keeps_the_target_between_the_planes() {
        let c = Camera::default();
        assert!(c.min_distance() > c.near && c.max_distance() < c.far);
        assert!(c.min_distance() < c.distance && c.distance < c.max_distance());
        let (right, up) = c.axes();
        assert!(right.dot(up).abs() < 1e-5 && right.y.abs() < 1e-5);
        // A pixel at the target spans the visible height over the pixel count.
        let visible = 2.0 * 30.0 * (17.5f32).to_radians().tan();
        let u = c.units_per_pixel(Projection::Perspective, 30.0, 600);
        assert!((u - visible / 600.0).abs() < 1e-6);
        let o = c.units_per_pixel(Projection::Orthographic, 30.0, 600);
        assert!((o - 16.0 / 600.0).abs() < 1e-6);
    }
}
