//! Lights of the Phong model: directional, point (constant/linear/quadratic attenuation) and spot
//! (inner/outer cut-off), each with colour and ambient/diffuse/specular factors.

use crate::model::field_error::FieldError;
use glam::Vec3;

/// The most lights a scene may have (the size of the frame uniform's light array).
pub const MAX_LIGHTS: usize = 8;

#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum LightKind {
    Directional,
    Point,
    Spot,
}

impl LightKind {
    pub fn name(self) -> &'static str {
        match self {
            LightKind::Directional => "directional",
            LightKind::Point => "point",
            LightKind::Spot => "spot",
        }
    }

    pub fn from_name(name: &str) -> Option<LightKind> {
        [LightKind::Directional, LightKind::Point, LightKind::Spot]
            .into_iter()
            .find(|k| k.name() == name)
    }
}

#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Light {
    pub kind: LightKind,
    pub enabled: bool,
    /// World position (point and spot).
    pub position: Vec3,
    /// The direction the light travels (directional and spot).
    pub direction: Vec3,
    /// Linear RGB.
    pub colour: Vec3,
    pub ambient: f32,
    pub diffuse: f32,
    pub specular: f32,
    /// Attenuation `1 / (constant + linear d + quadratic d^2)`, capped at 1.
    pub constant: f32,
    pub linear: f32,
    pub quadratic: f32,
    /// Spot cone: full intensity inside `inner_deg`, none outside `outer_deg` (half-angles).
    pub inner_deg: f32,
    pub outer_deg: f32,
}

impl Light {
    /// Rejects values that make no sense, naming the field.
    pub fn check(&self) -> Result<(), FieldError> {
        for (name, v) in [
            ("constant", self.constant),
            ("linear", self.linear),
            ("quadratic", self.quadratic),
            ("ambient", self.ambient),
            ("diffuse", self.diffuse),
            ("specular", self.specular),
        ] {
            if !v.is_finite() || v < 0.0 {
                return Err(FieldError::new(name, format!("{name} = {v} must be >= 0")));
            }
        }
        if self.colour.min_element() < 0.0 {
            return Err(FieldError::new(
                "colour",
                format!("colour = {} has a negative component", self.colour),
            ));
        }
        for (name, v) in [("inner", self.inner_deg), ("outer", self.outer_deg)] {
            if !(0.0..=90.0).contains(&v) {
                return Err(FieldError::new(
                    name,
                    format!("{name} = {v} is outside [0, 90] degrees"),
                ));
            }
        }
        if self.kind != LightKind::Point && self.direction == Vec3::ZERO {
            return Err(FieldError::new(
                "direction",
                format!("a {} light needs a non-zero direction", self.kind.name()),
            ));
        }
        Ok(())
    }

    /// A white directional light shining along `direction`.
    pub fn directional(direction: Vec3) -> Light {
        Light {
            kind: LightKind::Directional,
            enabled: true,
            position: Vec3::ZERO,
            direction,
            colour: Vec3::ONE,
            ambient: 0.1,
            diffuse: 0.9,
            specular: 0.5,
            constant: 1.0,
            linear: 0.0,
            quadratic: 0.0,
            inner_deg: 12.5,
            outer_deg: 17.5,
        }
    }

    /// A white point light at `position`, with the thesis' usual attenuation.
    pub fn point(position: Vec3) -> Light {
        Light {
            kind: LightKind::Point,
            position,
            linear: 0.09,
            quadratic: 0.032,
            ..Light::directional(Vec3::NEG_Y)
        }
    }

    /// A white spot light at `position` shining along `direction`.
    pub fn spot(position: Vec3, direction: Vec3) -> Light {
        Light {
            kind: LightKind::Spot,
            direction,
            ..Light::point(position)
        }
    }
}
