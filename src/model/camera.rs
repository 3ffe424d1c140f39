//! The camera of docs/architecture.md, section 5: right-handed world, +Y up, look-at, vertical
//! field of view, and the exact ray of each pixel (which the projection below reproduces on the
//! GPU).

use crate::model::field_error::FieldError;
use glam::{DMat4, DVec3, DVec4, Mat4, Vec3};

/// A named camera of a scene file (`<view name=... eye=... target=...>`): the benchmark measures
/// a scene at its camera and at each of these.
#[derive(Clone, Debug, PartialEq)]
pub struct NamedView {
    pub name: String,
    pub camera: Camera,
}

/// The name of the view from the scene's own `<camera>`.
pub const SCENE_CAMERA_VIEW: &str = "camera";

/// A look-at camera.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Camera {
    pub eye: Vec3,
    pub target: Vec3,
    pub up: Vec3,
    /// Vertical field of view in degrees.
    pub fov_y_deg: f32,
    pub near: f32,
    pub far: f32,
}

impl Default for Camera {
    fn default() -> Self {
        Camera {
            eye: Vec3::new(0.0, 1.6, 1.6),
            target: Vec3::ZERO,
            up: Vec3::Y,
            fov_y_deg: 60.0,
            near: 0.01,
            far: 100.0,
        }
    }
}

impl Camera {
    /// Rejects values that make no sense, naming the field.
    pub fn check(&self) -> Result<(), FieldError> {
        if !(1.0..=179.0).contains(&self.fov_y_deg) {
            return Err(FieldError::new(
                "fov_y",
                format!("fov_y = {} is outside [1, 179]", self.fov_y_deg),
            ));
        }
        if !(self.near > 0.0 && self.far > self.near) {
            return Err(FieldError::new(
                "near",
                format!(
                    "near = {} and far = {} need 0 < near < far",
                    self.near, self.far
                ),
            ));
        }
        if self.eye == self.target {
            return Err(FieldError::new("eye", "eye equals target"));
        }
        if self.up == Vec3::ZERO {
            return Err(FieldError::new("up", "up is the zero vector"));
        }
        Ok(())
    }

    /// The up vector actually used: a view straight along `up` is degenerate, so it uses -Z then
    /// (the limit of tilting the view toward +Z), never a NaN matrix.
    pub fn effective_up(&self) -> Vec3 {
        let forward = (self.target - self.eye).normalize_or_zero();
        let up = self.up.normalize_or(Vec3::Y);
        if forward.cross(up).length_squared() < 1e-12 {
            -Vec3::Z
        } else {
            up
        }
    }

    /// World to view space: right-handed, looking down -Z.
    pub fn view(&self) -> Mat4 {
        self.view_f64().as_mat4()
    }

    fn view_f64(&self) -> DMat4 {
        let eye = self.eye.as_dvec3();
        let f = (self.target.as_dvec3() - eye).normalize();
        let s = f.cross(self.effective_up().as_dvec3()).normalize();
        let u = s.cross(f);
        DMat4::from_cols(
            DVec4::new(s.x, u.x, -f.x, 0.0),
            DVec4::new(s.y, u.y, -f.y, 0.0),
            DVec4::new(s.z, u.z, -f.z, 0.0),
            DVec4::new(-s.dot(eye), -u.dot(eye), f.dot(eye), 1.0),
        )
    }

    /// Vulkan clip space: depth in [0, 1] and y flipped, so that pixel row 0 (the top of the image)
    /// is +Y in view space, as the pixel-ray formula of docs/architecture.md
    /// (section 5) says.
    pub fn projection(&self, aspect: f32) -> Mat4 {
        let f = 1.0 / (self.fov_y_deg.to_radians() * 0.5).tan();
        let (n, far) = (self.near, self.far);
        Mat4::from_cols(
            glam::Vec4::new(f / aspect, 0.0, 0.0, 0.0),
            glam::Vec4::new(0.0, -f, 0.0, 0.0),
            glam::Vec4::new(0.0, 0.0, far / (n - far), -1.0),
            glam::Vec4::new(0.0, 0.0, n * far / (n - far), 0.0),
        )
    }

    /// The world-space direction (unit, f64) of the ray through the centre of pixel (x, y) of a
    /// `width` x `height` image, y = 0 the top row.
    pub fn pixel_ray(&self, x: u32, y: u32, width: u32, height: u32) -> DVec3 {
        let ndc_x = 2.0 * (x as f64 + 0.5) / width as f64 - 1.0;
        let ndc_y = 1.0 - 2.0 * (y as f64 + 0.5) / height as f64;
        let tan = (self.fov_y_deg as f64).to_radians() * 0.5;
        let tan = tan.tan();
        let aspect = width as f64 / height as f64;
        let view_dir = DVec3::new(ndc_x * tan * aspect, ndc_y * tan, -1.0);
        self.view_f64()
            .inverse()
            .transform_vector3(view_dir)
            .normalize()
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn looking_straight_down_is_finite() {
        let camera = Camera {
            eye: Vec3::new(0.0, 2.0, 0.0),
            target: Vec3::ZERO,
            ..Camera::default()
        };
        assert!(camera.view().is_finite());
        assert_eq!(camera.effective_up(), -Vec3::Z);
        let ray = camera.pixel_ray(50, 50, 101, 101);
        assert!((ray - DVec3::NEG_Y).length() < 1e-9);
    }

    #[test]
    fn projection_puts_top_pixels_up() {
        let camera = Camera::default();
        let clip = camera.projection(1.0) * camera.view() * glam::Vec4::new(0.0, 0.5, 0.0, 1.0);
        // A point above the target lands in the upper half: negative NDC y in Vulkan (row 0 at the top).
        assert!(clip.y / clip.w < 0.0);
        // And the pixel ray of the top row points upward relative to the centre ray.
        let top = camera.pixel_ray(0, 0, 64, 64);
        let centre = camera.pixel_ray(32, 32, 64, 64);
        assert!(top.y > centre.y);
    }

    #[test]
    fn pixel_ray_matches_projection() {
        let camera = Camera::default();
        let (w, h) = (80u32, 60u32);
        let m = camera.projection(w as f32 / h as f32) * camera.view();
        for (x, y) in [(0, 0), (79, 59), (40, 10), (13, 47)] {
            let dir = camera.pixel_ray(x, y, w, h).as_vec3();
            let p = camera.eye + dir * 2.0;
            let clip = m * p.extend(1.0);
            let px = (clip.x / clip.w * 0.5 + 0.5) * w as f32 - 0.5;
            let py = (clip.y / clip.w * 0.5 + 0.5) * h as f32 - 0.5;
            assert!(
                (px - x as f32).abs() < 1e-3 && (py - y as f32).abs() < 1e-3,
                "{px} {py}"
            );
        }
    }
}
