//! Camera paths: key frames of eye and target, passed through smoothly (a uniform Catmull-Rom
//! spline through the keys, the end keys repeated), drawn as a fixed number of frames at equal
//! steps of the spline's parameter. The benchmark measures shimmer along them (`bench --path`,
//! docs/bench-format.md); scene files name them with `<path>` (docs/scene-format.md).

use crate::model::camera::Camera;
use crate::model::field_error::FieldError;
use glam::Vec3;

/// One key frame: where the eye is and what it looks at.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct PathKey {
    pub eye: Vec3,
    pub target: Vec3,
}

impl PathKey {
    /// Rejects an eye at its target or a coordinate that is not finite, naming the field.
    pub fn check(&self) -> Result<(), FieldError> {
        if !self.eye.is_finite() || self.eye == self.target {
            return Err(FieldError::new(
                "eye",
                "eye must be finite and differ from target",
            ));
        }
        if !self.target.is_finite() {
            return Err(FieldError::new("target", "target must be finite"));
        }
        Ok(())
    }
}

/// A named camera path.
#[derive(Clone, Debug, PartialEq)]
pub struct CameraPath {
    pub name: String,
    pub keys: Vec<PathKey>,
    /// Frames drawn along the path, the first at the first key and the last at the last.
    pub frames: u32,
}

/// The most frames a path may have: each frame is drawn and read back for every technique.
pub const MAX_FRAMES: u32 = 10_000;

/// The frames of a built-in path unless `--path-frames` says otherwise.
pub const DEFAULT_FRAMES: u32 = 60;

/// The built-in paths of the plane run, by name.
pub const BUILT_IN: [&str; 4] = ["orbit", "dolly", "strafe", "static"];

impl CameraPath {
    /// Rejects a path without keys, with no frames or too many, or with a key whose eye is its
    /// target, naming the field.
    pub fn check(&self) -> Result<(), FieldError> {
        if self.keys.is_empty() {
            return Err(FieldError::new("key", "a path needs at least one <key>"));
        }
        if !(1..=MAX_FRAMES).contains(&self.frames) {
            let message = format!("frames = {} is outside [1, {MAX_FRAMES}]", self.frames);
            return Err(FieldError::new("frames", message));
        }
        self.keys.iter().try_for_each(PathKey::check)
    }

    /// The camera of frame `frame` (0-based): `base` (its field of view, planes and up) at the
    /// spline's eye and target.
    pub fn camera(&self, base: &Camera, frame: u32) -> Camera {
        let segments = self.keys.len().saturating_sub(1);
        let t = match self.frames {
            0 | 1 => 0.0,
            n => frame.min(n - 1) as f32 / (n - 1) as f32 * segments as f32,
        };
        let segment = (t.floor() as usize).min(segments.saturating_sub(1));
        let local = t - segment as f32;
        let key = |i: isize| self.keys[i.clamp(0, self.keys.len() as isize - 1) as usize];
        let i = segment as isize;
        let (k0, k1, k2, k3) = (key(i - 1), key(i), key(i + 1), key(i + 2));
        let spline = |p0: Vec3, p1: Vec3, p2: Vec3, p3: Vec3| catmull_rom(p0, p1, p2, p3, local);
        Camera {
            eye: spline(k0.eye, k1.eye, k2.eye, k3.eye),
            target: spline(k0.target, k1.target, k2.target, k3.target),
            ..*base
        }
    }

    /// Every frame's camera, in order.
    pub fn cameras(&self, base: &Camera) -> Vec<Camera> {
        (0..self.frames).map(|f| self.camera(base, f)).collect()
    }
}

/// The uniform Catmull-Rom spline through `p1` (t = 0) and `p2` (t = 1).
fn catmull_rom(p0: Vec3, p1: Vec3, p2: Vec3, p3: Vec3, t: f32) -> Vec3 {
    let (t2, t3) = (t * t, t * t * t);
    0.5 * ((2.0 * p1)
        + (p2 - p0) * t
        + (2.0 * p0 - 5.0 * p1 + 4.0 * p2 - p3) * t2
        + (3.0 * p1 - p0 - 3.0 * p2 + p3) * t3)
}

/// The eye at `polar_deg` from the plane's normal (+Y) and `azimuth_deg` around it (0: on +Z),
/// `distance` from the origin: the plane run's views (`bench::run::view_camera`) at azimuth 0.
fn eye_at(polar_deg: f32, azimuth_deg: f32, distance: f32) -> Vec3 {
    let (p, a) = (polar_deg.to_radians(), azimuth_deg.to_radians());
    distance * Vec3::new(p.sin() * a.sin(), p.cos(), p.sin() * a.cos())
}

/// A built-in path of the plane run (`BUILT_IN`) with `frames` frames, looking at the plane
/// (2 x 2 units at the origin, as the plane run draws it):
/// - `orbit`: a slow orbit at a grazing angle, 30 degrees of azimuth while the view goes from 80
///   to 85 degrees from the normal, 2 units away;
/// - `dolly`: toward the surface at 70 degrees, from 3 units away to 1;
/// - `strafe`: sideways at 85 degrees, 2 units away, eye and target moving 0.5 units along x;
/// - `static`: the 85-degree view, every frame the same.
pub fn built_in(name: &str, frames: u32) -> Option<CameraPath> {
    let key = |eye: Vec3, target: Vec3| PathKey { eye, target };
    let keys: Vec<PathKey> = match name {
        "orbit" => (0..=6)
            .map(|i| {
                let s = i as f32 / 6.0;
                key(eye_at(80.0 + 5.0 * s, -15.0 + 30.0 * s, 2.0), Vec3::ZERO)
            })
            .collect(),
        "dolly" => vec![
            key(eye_at(70.0, 0.0, 3.0), Vec3::ZERO),
            key(eye_at(70.0, 0.0, 1.0), Vec3::ZERO),
        ],
        "strafe" => {
            let side = Vec3::new(0.25, 0.0, 0.0);
            let eye = eye_at(85.0, 0.0, 2.0);
            vec![key(eye - side, -side), key(eye + side, side)]
        }
        "static" => vec![key(eye_at(85.0, 0.0, 2.0), Vec3::ZERO)],
        _ => return None,
    };
    Some(CameraPath {
        name: name.to_string(),
        keys,
        frames,
    })
}

#[cfg(test)]
mod tests {
    use super::*;

    fn path(keys: &[(Vec3, Vec3)], frames: u32) -> CameraPath {
        CameraPath {
            name: "p".into(),
            keys: keys
                .iter()
                .map(|(eye, target)| PathKey {
                    eye: *eye,
                    target: *target,
                })
                .collect(),
            frames,
        }
    }

    #[test]
    fn the_path_passes_through_its_keys_at_the_ends_and_between() {
        let keys = [
            (Vec3::new(0.0, 1.0, 2.0), Vec3::ZERO),
            (Vec3::new(1.0, 1.0, 2.0), Vec3::X),
            (Vec3::new(3.0, 2.0, 2.0), Vec3::Y),
        ];
        // 5 frames over 2 segments: frames 0, 2 and 4 sit on the keys.
        let p = path(&keys, 5);
        let base = Camera::default();
        for (frame, (eye, target)) in [0, 2, 4].into_iter().zip(keys) {
            let c = p.camera(&base, frame);
            assert!((c.eye - eye).length() < 1e-6, "{frame}: {:?}", c.eye);
            assert!((c.target - target).length() < 1e-6);
            assert_eq!(c.fov_y_deg, base.fov_y_deg);
        }
        // Between keys, strictly between their x.
        let c = p.camera(&base, 1);
        assert!(c.eye.x > 0.0 && c.eye.x < 1.0, "{:?}", c.eye);
    }

    #[test]
    fn two_keys_give_equal_steps_and_one_key_a_still_camera() {
        let a = Vec3::new(0.0, 1.0, 2.0);
        let p = path(&[(a, Vec3::ZERO), (a + Vec3::X, Vec3::X)], 5);
        let eyes: Vec<Vec3> = p
            .cameras(&Camera::default())
            .iter()
            .map(|c| c.eye)
            .collect();
        // The end keys repeated make the spline's ends ease; the middle frame is the midpoint.
        assert!((eyes[2] - (a + 0.5 * Vec3::X)).length() < 1e-6);
        assert!(eyes.windows(2).all(|w| w[1].x > w[0].x));
        let still = built_in("static", 7).unwrap().cameras(&Camera::default());
        assert_eq!(still.len(), 7);
        assert!(still.iter().all(|c| *c == still[0]));
    }

    #[test]
    fn the_built_in_paths_see_the_plane_at_their_stated_angles() {
        let polar = |c: &Camera| {
            let d = (c.eye - c.target).normalize();
            d.y.acos().to_degrees()
        };
        let base = Camera::default();
        let orbit = built_in("orbit", 60).unwrap().cameras(&base);
        assert!((polar(&orbit[0]) - 80.0).abs() < 0.01);
        assert!((polar(&orbit[59]) - 85.0).abs() < 0.01);
        assert!(orbit.iter().all(|c| (79.9..85.1).contains(&polar(c))));
        let strafe = built_in("strafe", 60).unwrap().cameras(&base);
        assert!(strafe.iter().all(|c| (polar(c) - 85.0).abs() < 0.01));
        let dolly = built_in("dolly", 60).unwrap().cameras(&base);
        let distance = |c: &Camera| c.eye.length();
        assert!((distance(&dolly[0]) - 3.0).abs() < 1e-5);
        assert!((distance(&dolly[59]) - 1.0).abs() < 1e-5);
        for name in BUILT_IN {
            built_in(name, 60).unwrap().check().unwrap();
        }
        assert!(built_in("spiral", 60).is_none());
    }

    #[test]
    fn a_bad_path_names_its_field() {
        let a = Vec3::new(0.0, 1.0, 2.0);
        assert_eq!(path(&[], 5).check().unwrap_err().field, "key");
        assert_eq!(path(&[(a, a)], 5).check().unwrap_err().field, "eye");
        assert_eq!(
            path(&[(a, Vec3::ZERO)], 0).check().unwrap_err().field,
            "frames"
        );
    }
}
