//! The orbit camera: an eye on a sphere around a target, moved by dragging, zoomed by the
//! wheel and panned in the view plane. Angles follow docs/host-interface.md's Shadertoy orbit:
//! `yaw = atan2(off.x, off.z)`, `pitch = asin(off.y / r)` with `off = eye - target`.

use std::f32::consts::{FRAC_PI_2, PI, TAU};

use glam::Vec3;
use sdfc_ir::Camera;

/// How close to straight up or down a drag may tilt the eye (radians short of ±90°), so the
/// view never flips over the pole.
const POLE_MARGIN: f32 = 1e-3;
/// The nearest and farthest the eye may be from the target, in world units.
const MIN_DISTANCE: f32 = 1e-3;
const MAX_DISTANCE: f32 = 1e6;
/// Each wheel notch moves the eye this fraction of the way to the target.
const ZOOM_PER_NOTCH: f32 = 0.1;

/// An orbiting look-at camera.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Orbit {
    /// The point looked at, which the eye circles.
    pub target: Vec3,
    /// Eye-to-target distance.
    pub distance: f32,
    /// Angle about +Y from +Z towards +X, radians.
    pub yaw: f32,
    /// Elevation above the XZ plane, radians.
    pub pitch: f32,
    /// Vertical field of view, radians.
    pub fov_y: f32,
}

impl Orbit {
    /// The orbit that reproduces `camera` exactly (up to rounding).
    pub fn from_camera(camera: &Camera) -> Orbit {
        let eye = Vec3::from(camera.position);
        let target = Vec3::from(camera.target);
        let off = eye - target;
        let r = off.length();
        // An eye on the target has no direction (the host interface forbids it); look from +Z.
        let (distance, dir) = if r.is_finite() && r > MIN_DISTANCE {
            (r, off / r)
        } else {
            (1.0, Vec3::Z)
        };
        Orbit {
            target: if target.is_finite() {
                target
            } else {
                Vec3::ZERO
            },
            distance: distance.min(MAX_DISTANCE),
            yaw: dir.x.atan2(dir.z),
            pitch: dir.y.clamp(-1.0, 1.0).asin(),
            fov_y: if camera.fov_y.is_finite() && camera.fov_y > 0.0 && camera.fov_y < PI {
                camera.fov_y
            } else {
                FRAC_PI_2
            },
        }
    }

    /// The unit vector from the target to the eye.
    fn direction(&self) -> Vec3 {
        let (sy, cy) = self.yaw.sin_cos();
        let (sp, cp) = self.pitch.sin_cos();
        Vec3::new(cp * sy, sp, cp * cy)
    }

    /// The eye position.
    pub fn eye(&self) -> Vec3 {
        self.target + self.distance * self.direction()
    }

    /// The camera for the shader's uniforms.
    pub fn camera(&self) -> Camera {
        Camera {
            position: self.eye().to_array(),
            target: self.target.to_array(),
            fov_y: self.fov_y,
        }
    }

    /// Turns the view for a drag of `(dx, dy)` pixels in a `width` x `height` window, as if
    /// grabbing the scene: a drag across the whole width turns once around the target, and
    /// one down the whole height tilts the eye by half a turn.
    pub fn rotate(&mut self, dx: f32, dy: f32, width: f32, height: f32) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        self.yaw = wrap(self.yaw - TAU * dx / width.max(1.0));
        let limit = FRAC_PI_2 - POLE_MARGIN;
        self.pitch = (self.pitch + PI * dy / height.max(1.0)).clamp(-limit, limit);
    }

    /// Moves the eye towards the target by `notches` wheel notches (negative moves away).
    pub fn zoom(&mut self, notches: f32) {
        if !notches.is_finite() {
            return;
        }
        let factor = (1.0 - ZOOM_PER_NOTCH).powf(notches);
        self.distance = (self.distance * factor).clamp(MIN_DISTANCE, MAX_DISTANCE);
    }

    /// Slides eye and target together so the point at the target follows a drag of
    /// `(dx, dy)` pixels in a window `height` pixels tall.
    pub fn pan(&mut self, dx: f32, dy: f32, height: f32) {
        if !(dx.is_finite() && dy.is_finite()) {
            return;
        }
        let (right, up) = self.basis();
        // World units per pixel in the plane through the target.
        let scale = 2.0 * self.distance * (0.5 * self.fov_y).tan() / height.max(1.0);
        let moved = self.target + scale * (-dx * right + dy * up);
        if moved.is_finite() {
            self.target = moved;
        }
    }

    /// Screen right and up, as the shader's camera model builds them.
    fn basis(&self) -> (Vec3, Vec3) {
        let forward = -self.direction();
        let mut right = forward.cross(Vec3::Y);
        if right.length() < 1e-4 {
            // Straight down or up: the prelude keeps +X to the right.
            right = forward.cross(Vec3::new(0.0, 0.0, sdfc_render::camera::sign(forward.y)));
        }
        let right = right.normalize_or(Vec3::X);
        (right, right.cross(forward))
    }
}

/// An angle wrapped into (-π, π], so long drags keep full precision.
fn wrap(a: f32) -> f32 {
    let w = (a + PI).rem_euclid(TAU) - PI;
    if w <= -PI { w + TAU } else { w }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cam(position: [f32; 3], target: [f32; 3]) -> Camera {
        Camera {
            position,
            target,
            fov_y: 0.8,
        }
    }

    fn close(a: Vec3, b: Vec3) -> bool {
        (a - b).length() < 1e-4 * (1.0 + b.length())
    }

    #[test]
    fn round_trips_cameras_including_straight_down() {
        for c in [
            cam([0.0, 0.0, 5.0], [0.0, 0.0, 0.0]),
            cam([3.0, 4.0, -2.0], [1.0, 1.0, 1.0]),
            cam([0.0, 10.0, 0.0], [0.0, 0.0, 0.0]),
            cam([0.0, -7.0, 0.0], [0.0, 1.0, 0.0]),
        ] {
            let o = Orbit::from_camera(&c);
            let back = o.camera();
            assert!(
                close(back.position.into(), c.position.into()),
                "{c:?} -> {back:?}"
            );
            assert_eq!(back.target, c.target);
            assert_eq!(back.fov_y, c.fov_y);
        }
    }

    #[test]
    fn a_full_width_drag_turns_once_around() {
        let c = cam([0.0, 1.0, 5.0], [0.0, 0.0, 0.0]);
        let mut o = Orbit::from_camera(&c);
        o.rotate(800.0, 0.0, 800.0, 600.0);
        assert!(close(o.eye(), c.position.into()));
        // A quarter of the width, dragging right, moves the eye from +Z towards -X.
        let mut q = Orbit::from_camera(&c);
        q.rotate(200.0, 0.0, 800.0, 600.0);
        assert!(q.eye().x < -4.0, "{:?}", q.eye());
        assert!((q.eye().length() - o.eye().length()).abs() < 1e-4);
    }

    #[test]
    fn dragging_down_lifts_the_eye_but_never_over_the_pole() {
        let mut o = Orbit::from_camera(&cam([0.0, 0.0, 5.0], [0.0, 0.0, 0.0]));
        o.rotate(0.0, 100.0, 800.0, 600.0);
        assert!(o.eye().y > 0.0);
        o.rotate(0.0, 1e6, 800.0, 600.0);
        assert!(o.pitch < FRAC_PI_2 && o.eye().z > 0.0);
        o.rotate(0.0, -1e6, 800.0, 600.0);
        assert!(o.pitch > -FRAC_PI_2);
        // Nonsense input changes nothing.
        let before = o;
        o.rotate(f32::NAN, f32::INFINITY, 0.0, 0.0);
        o.zoom(f32::NAN);
        o.pan(f32::INFINITY, 0.0, 0.0);
        assert_eq!(o, before);
    }

    #[test]
    fn wheel_zooms_towards_the_target_within_limits() {
        let mut o = Orbit::from_camera(&cam([0.0, 0.0, 10.0], [0.0, 0.0, 0.0]));
        o.zoom(1.0);
        assert!((o.distance - 9.0).abs() < 1e-5);
        o.zoom(-1.0);
        assert!((o.distance - 10.0).abs() < 1e-4);
        o.zoom(1e6);
        assert_eq!(o.distance, MIN_DISTANCE);
        o.zoom(-1e9);
        assert_eq!(o.distance, MAX_DISTANCE);
        assert!(o.camera().position.iter().all(|v| v.is_finite()));
    }

    #[test]
    fn panning_moves_eye_and_target_together_with_the_cursor() {
        let c = cam([0.0, 0.0, 5.0], [0.0, 0.0, 0.0]);
        let mut o = Orbit::from_camera(&c);
        // Drag right by half the height: the scene follows, so the target moves to -X.
        o.pan(300.0, 0.0, 600.0);
        let expect = 5.0 * (0.4f32).tan();
        assert!(
            close(o.target, Vec3::new(-expect, 0.0, 0.0)),
            "{:?}",
            o.target
        );
        assert!(close(o.eye() - o.target, Vec3::new(0.0, 0.0, 5.0)));
        // Drag down: the target moves up.
        o.pan(0.0, 300.0, 600.0);
        assert!(o.target.y > 0.0);
        // Panning a top-down view moves in the XZ plane.
        let mut top = Orbit::from_camera(&cam([0.0, 5.0, 0.0], [0.0, 0.0, 0.0]));
        top.pan(100.0, 100.0, 600.0);
        assert!(top.target.y.abs() < 1e-4 && top.target.x < 0.0);
    }

    #[test]
    fn degenerate_cameras_are_made_usable() {
        let o = Orbit::from_camera(&Camera {
            position: [1.0, 1.0, 1.0],
            target: [1.0, 1.0, 1.0],
            fov_y: 0.0,
        });
        let c = o.camera();
        assert_ne!(c.position, c.target);
        assert!(c.fov_y > 0.0);
    }

    #[test]
    fn wrap_keeps_angles_in_range() {
        for a in [0.0, PI, -PI, 3.0 * PI, -7.5, 100.0] {
            let w = wrap(a);
            assert!(w > -PI - 1e-6 && w <= PI + 1e-6, "{a} -> {w}");
            assert!(((w - a) / TAU - ((w - a) / TAU).round()).abs() < 1e-4);
        }
    }
}
