//! The camera model, identical to the prelude's `camera_ray`: look-at with world up +Y and a
//! vertical field of view; pixel `frag` has a top-left origin with centres at .5.

use glam::{Vec2, Vec3};

/// GLSL's and WGSL's `sign` (0 at 0), the evaluator's: cameras built here and in the
/// preview pick the same fallback axis as the shaders.
pub use sdfc_ir::eval::sign;

/// The unit ray direction through pixel `frag` of an image of `resolution`.
pub fn ray(frag: Vec2, resolution: Vec2, eye: Vec3, target: Vec3, fov_y: f32) -> Vec3 {
    let forward = (target - eye).normalize();
    let mut right = forward.cross(Vec3::Y);
    if right.length() < 1e-4 {
        // Looking straight up or down: keep +X to the right.
        right = forward.cross(Vec3::new(0.0, 0.0, sign(forward.y)));
    }
    let right = right.normalize();
    let up = right.cross(forward);
    let ndc = Vec2::new(2.0 * frag.x - resolution.x, resolution.y - 2.0 * frag.y) / resolution.y;
    let h = (0.5 * fov_y).tan();
    (forward + h * (ndc.x * right + ndc.y * up)).normalize()
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn centre_pixel_looks_at_the_target_and_up_is_up() {
        let res = Vec2::new(100.0, 100.0);
        let eye = Vec3::new(0.0, 0.0, 5.0);
        let d = ray(Vec2::new(50.0, 50.0), res, eye, Vec3::ZERO, 1.0);
        assert!((d - Vec3::new(0.0, 0.0, -1.0)).length() < 1e-6);
        assert!(ray(Vec2::new(50.0, 0.5), res, eye, Vec3::ZERO, 1.0).y > 0.0);
        assert!(ray(Vec2::new(99.5, 50.0), res, eye, Vec3::ZERO, 1.0).x > 0.0);
        // Straight down: screen right is +X.
        let down = ray(
            Vec2::new(99.5, 50.0),
            res,
            Vec3::new(0.0, 5.0, 0.0),
            Vec3::ZERO,
            1.0,
        );
        assert!(down.x > 0.0);
    }
}
