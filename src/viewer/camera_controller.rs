//! The thesis' first-person camera: W/S/A/D and the arrow keys move, dragging with the left mouse
//! button looks, Shift moves faster, the wheel changes the speed. Pure state and arithmetic, so it
//! is tested without a window.

use crate::model::camera::Camera;
use glam::Vec3;

/// Which movement keys are held this frame.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub struct MoveKeys {
    pub forward: bool,
    pub back: bool,
    pub left: bool,
    pub right: bool,
    pub up: bool,
    pub down: bool,
    pub fast: bool,
}

/// Position, yaw and pitch; turns into a `Camera` each frame.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct CameraController {
    pub position: Vec3,
    /// Radians around +Y; 0 looks along -Z.
    pub yaw: f32,
    /// Radians above the horizon, within +-89 degrees.
    pub pitch: f32,
    /// World units per second.
    pub speed: f32,
    /// Radians per pixel dragged.
    pub sensitivity: f32,
    /// The camera it started from, for `reset`.
    home: Camera,
}

/// Shift multiplies the speed by this.
pub const FAST_FACTOR: f32 = 4.0;
const MAX_PITCH: f32 = 89.0 * std::f32::consts::PI / 180.0;

impl CameraController {
    /// Starts looking from `camera.eye` toward `camera.target`.
    pub fn new(camera: &Camera) -> Self {
        let mut c = CameraController {
            position: camera.eye,
            yaw: 0.0,
            pitch: 0.0,
            speed: 1.0,
            sensitivity: 0.005,
            home: *camera,
        };
        c.look_at(camera.target);
        c
    }

    fn look_at(&mut self, target: Vec3) {
        let d = (target - self.position).normalize_or(Vec3::NEG_Z);
        self.pitch = d.y.clamp(-1.0, 1.0).asin().clamp(-MAX_PITCH, MAX_PITCH);
        self.yaw = (-d.x).atan2(-d.z);
    }

    /// Back to the starting camera.
    pub fn reset(&mut self) {
        let home = self.home;
        *self = CameraController::new(&home);
    }

    /// The unit view direction.
    pub fn forward(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        Vec3::new(-sy * cp, sp, -cy * cp)
    }

    /// Moves for `dt` seconds with `keys` held.
    pub fn update(&mut self, keys: MoveKeys, dt: f32) {
        let forward = self.forward();
        let right = forward.cross(Vec3::Y).normalize_or(Vec3::X);
        let mut d = Vec3::ZERO;
        for (held, dir) in [
            (keys.forward, forward),
            (keys.back, -forward),
            (keys.right, right),
            (keys.left, -right),
            (keys.up, Vec3::Y),
            (keys.down, -Vec3::Y),
        ] {
            if held {
                d += dir;
            }
        }
        let speed = self.speed * if keys.fast { FAST_FACTOR } else { 1.0 };
        self.position += d.normalize_or_zero() * speed * dt;
    }

    /// A drag of (dx, dy) pixels with the left button: right turns right, down looks down.
    pub fn drag(&mut self, dx: f32, dy: f32) {
        self.yaw -= dx * self.sensitivity;
        self.pitch = (self.pitch - dy * self.sensitivity).clamp(-MAX_PITCH, MAX_PITCH);
    }

    /// The wheel: each notch scales the speed by 1.25, within [0.01, 100].
    pub fn wheel(&mut self, notches: f32) {
        self.speed = (self.speed * 1.25f32.powf(notches)).clamp(0.01, 100.0);
    }

    /// The camera to render with; field of view and clip planes from `base`.
    pub fn camera(&self, base: &Camera) -> Camera {
        Camera {
            eye: self.position,
            target: self.position + self.forward(),
            up: Vec3::Y,
            ..*base
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn start() -> CameraController {
        CameraController::new(&Camera {
            eye: Vec3::new(0.0, 1.0, 2.0),
            target: Vec3::new(0.0, 1.0, 0.0),
            ..Camera::default()
        })
    }

    #[test]
    fn starts_looking_at_the_target() {
        let c = start();
        assert!((c.forward() - Vec3::NEG_Z).length() < 1e-5);
        let cam = c.camera(&Camera::default());
        assert!((cam.target - Vec3::new(0.0, 1.0, 1.0)).length() < 1e-5);
    }

    #[test]
    fn keys_move_in_view_space() {
        let mut c = start();
        c.update(
            MoveKeys {
                forward: true,
                ..Default::default()
            },
            0.5,
        );
        assert!((c.position - Vec3::new(0.0, 1.0, 1.5)).length() < 1e-5);
        c.update(
            MoveKeys {
                right: true,
                fast: true,
                ..Default::default()
            },
            0.25,
        );
        // Looking along -Z, right is +X; Shift is four times faster.
        assert!((c.position - Vec3::new(1.0, 1.0, 1.5)).length() < 1e-5);
        // Opposite keys cancel; diagonal moves are not faster than straight ones.
        let before = c.position;
        c.update(
            MoveKeys {
                left: true,
                right: true,
                ..Default::default()
            },
            1.0,
        );
        assert_eq!(c.position, before);
        c.update(
            MoveKeys {
                forward: true,
                left: true,
                ..Default::default()
            },
            1.0,
        );
        assert!(((c.position - before).length() - 1.0).abs() < 1e-5);
    }

    #[test]
    fn dragging_looks_around_and_pitch_is_clamped() {
        let mut c = start();
        c.drag(100.0, 0.0);
        let f = c.forward();
        assert!(f.x > 0.0, "dragging right turns right: {f}");
        c.drag(0.0, -1e6);
        assert!((c.pitch - MAX_PITCH).abs() < 1e-6);
        assert!(c.camera(&Camera::default()).view().is_finite());
    }

    #[test]
    fn wheel_scales_speed_and_reset_returns_home() {
        let mut c = start();
        c.wheel(2.0);
        assert!((c.speed - 1.5625).abs() < 1e-5);
        c.wheel(-1000.0);
        assert_eq!(c.speed, 0.01);
        c.update(
            MoveKeys {
                up: true,
                ..Default::default()
            },
            1.0,
        );
        c.reset();
        assert_eq!(c, start());
    }
}
