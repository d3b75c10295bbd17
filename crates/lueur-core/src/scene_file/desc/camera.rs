//! The camera's description, [`CameraDesc`], and what it looks at,
//! [`TargetDesc`]: a point or an object's name.

use std::fmt;

use serde::Deserialize;
use serde::de::{self, Deserializer, SeqAccess, Visitor};

/// The camera (defaults: the course's).
#[derive(Clone, Debug, Deserialize, PartialEq)]
#[serde(deny_unknown_fields, default)]
pub struct CameraDesc {
    /// Angle around the vertical axis, degrees.
    pub theta_deg: f32,
    /// Elevation, degrees.
    pub phi_deg: f32,
    /// Distance to the target.
    pub distance: f32,
    /// What is looked at: a point, or a named object.
    pub target: TargetDesc,
    /// Vertical field of view, degrees.
    pub fovy_deg: f32,
    /// Near plane.
    pub near: f32,
    /// Far plane.
    pub far: f32,
}

impl Default for CameraDesc {
    fn default() -> Self {
        let c = crate::camera::Camera::default();
        Self {
            theta_deg: c.theta_deg,
            phi_deg: c.phi_deg,
            distance: c.distance,
            target: TargetDesc::Point(c.target.to_array()),
            fovy_deg: c.fovy_deg,
            near: c.near,
            far: c.far,
        }
    }
}

/// What the camera looks at: a point `(x, y, z)`, or an object's name
/// (`"teapot"`), which stands for that object's position.
#[derive(Clone, Debug, PartialEq)]
pub enum TargetDesc {
    /// A point in world space.
    Point([f32; 3]),
    /// The position of the object of this `name`.
    Object(String),
}

impl Default for TargetDesc {
    /// The origin.
    fn default() -> Self {
        Self::Point([0.0; 3])
    }
}

/// Reads a target from a tuple of three numbers or a string.
struct TargetVisitor;

impl<'de> Visitor<'de> for TargetVisitor {
    type Value = TargetDesc;

    fn expecting(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("a point (x, y, z) or an object's name")
    }

    fn visit_str<E: de::Error>(self, v: &str) -> Result<TargetDesc, E> {
        Ok(TargetDesc::Object(v.to_string()))
    }

    fn visit_seq<A: SeqAccess<'de>>(self, mut seq: A) -> Result<TargetDesc, A::Error> {
        let mut p = [0.0f32; 3];
        for (i, v) in p.iter_mut().enumerate() {
            *v = seq
                .next_element()?
                .ok_or_else(|| de::Error::invalid_length(i, &self))?;
        }
        if seq.next_element::<de::IgnoredAny>()?.is_some() {
            return Err(de::Error::invalid_length(4, &self));
        }
        Ok(TargetDesc::Point(p))
    }
}

impl<'de> Deserialize<'de> for TargetDesc {
    fn deserialize<D: Deserializer<'de>>(deserializer: D) -> Result<Self, D::Error> {
        deserializer.deserialize_any(TargetVisitor)
    }
}
