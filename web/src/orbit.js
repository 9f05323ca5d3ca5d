// The orbit camera of the native preview (crates/sdfc-preview/src/orbit.rs), ported so the
// page moves exactly as the window does: an eye on a sphere around a target, angles as in
// docs/host-interface.md (yaw = atan2(off.x, off.z), pitch = asin(off.y / r)).

const POLE_MARGIN = 1e-3;
const MIN_DISTANCE = 1e-3;
const MAX_DISTANCE = 1e6;
const ZOOM_PER_NOTCH = 0.1;

const sub = (a, b) => [a[0] - b[0], a[1] - b[1], a[2] - b[2]];
const add = (a, b) => [a[0] + b[0], a[1] + b[1], a[2] + b[2]];
const scale = (a, s) => [a[0] * s, a[1] * s, a[2] * s];
const cross = (a, b) => [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]];
const length = (a) => Math.hypot(a[0], a[1], a[2]);
const normalize = (a) => scale(a, 1 / length(a));

/** An orbiting look-at camera, made from a host-interface camera {position, target, fov_y}. */
export class Orbit {
  constructor(camera) {
    const off = sub(camera.position, camera.target);
    const r = length(off);
    const dir = Number.isFinite(r) && r > MIN_DISTANCE ? scale(off, 1 / r) : [0, 0, 1];
    this.target = [...camera.target];
    this.distance = Math.min(Number.isFinite(r) && r > MIN_DISTANCE ? r : 1, MAX_DISTANCE);
    this.yaw = Math.atan2(dir[0], dir[2]);
    this.pitch = Math.asin(Math.max(-1, Math.min(1, dir[1])));
    this.fov_y = camera.fov_y > 0 && camera.fov_y < Math.PI ? camera.fov_y : Math.PI / 2;
    // The camera exactly as given until the first move, so renders match `sdfc render` bit
    // for bit rather than up to the rounding of a round trip through angles.
    this.exact = { position: [...camera.position], target: [...camera.target], fov_y: camera.fov_y };
  }

  direction() {
    const cp = Math.cos(this.pitch);
    return [cp * Math.sin(this.yaw), Math.sin(this.pitch), cp * Math.cos(this.yaw)];
  }

  /** The camera for the shader's uniforms. */
  camera() {
    if (this.exact) return this.exact;
    return { position: add(this.target, scale(this.direction(), this.distance)), target: [...this.target], fov_y: this.fov_y };
  }

  /** Turns the view for a drag of (dx, dy) pixels over a width x height view. */
  rotate(dx, dy, width, height) {
    this.exact = null;
    const tau = 2 * Math.PI;
    this.yaw = this.yaw - (tau * dx) / Math.max(width, 1);
    this.yaw = this.yaw - tau * Math.floor((this.yaw + Math.PI) / tau);
    const limit = Math.PI / 2 - POLE_MARGIN;
    this.pitch = Math.max(-limit, Math.min(limit, this.pitch + (Math.PI * dy) / Math.max(height, 1)));
  }

  /** Moves the eye towards the target by `notches` wheel notches (negative: away). */
  zoom(notches) {
    this.exact = null;
    const factor = Math.pow(1 - ZOOM_PER_NOTCH, notches);
    this.distance = Math.max(MIN_DISTANCE, Math.min(MAX_DISTANCE, this.distance * factor));
  }

  /** Slides eye and target so the point at the target follows a drag of (dx, dy) pixels. */
  pan(dx, dy, height) {
    this.exact = null;
    const forward = scale(this.direction(), -1);
    let right = cross(forward, [0, 1, 0]);
    if (length(right) < 1e-4) right = cross(forward, [0, 0, Math.sign(forward[1]) || 1]);
    right = normalize(right);
    const up = cross(right, forward);
    const perPixel = (2 * this.distance * Math.tan(0.5 * this.fov_y)) / Math.max(height, 1);
    const moved = add(this.target, scale(add(scale(right, -dx), scale(up, dy)), perPixel));
    if (moved.every(Number.isFinite)) this.target = moved;
  }
}
