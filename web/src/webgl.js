// The WebGL2 view: the scene's `glsl300es` vertex and fragment shaders over one full-screen
// triangle, with the host interface's plain uniforms (docs/host-interface.md).

const UNIFORMS = ["u_resolution", "u_time", "u_camera_position", "u_camera_target", "u_fov_y", "u_view_mode"];

/** Draws compiled scenes into a canvas with WebGL2. */
export class WebGL2View {
  /** Throws when the browser has no WebGL2. */
  constructor(canvas) {
    // preserveDrawingBuffer: the PNG download and the tests read the canvas after the frame.
    const gl = canvas.getContext("webgl2", { preserveDrawingBuffer: true, antialias: false, alpha: false, depth: false });
    if (!gl) throw new Error("this browser has no WebGL2");
    this.kind = "WebGL2";
    this.wants = "glsl300es";
    this.gl = gl;
    this.canvas = canvas;
    this.program = null;
    this.locations = {};
    this.vao = gl.createVertexArray();
  }

  /** Compiles and links a new program; on failure throws the driver's log and keeps the old one. */
  setShaders(vertex, fragment) {
    const gl = this.gl;
    const compile = (type, source, what) => {
      const shader = gl.createShader(type);
      gl.shaderSource(shader, source);
      gl.compileShader(shader);
      return [shader, what];
    };
    const parts = [compile(gl.VERTEX_SHADER, vertex, "vertex"), compile(gl.FRAGMENT_SHADER, fragment, "fragment")];
    const program = gl.createProgram();
    for (const [shader] of parts) gl.attachShader(program, shader);
    gl.linkProgram(program);
    if (!gl.getProgramParameter(program, gl.LINK_STATUS)) {
      const logs = parts
        .filter(([shader]) => !gl.getShaderParameter(shader, gl.COMPILE_STATUS))
        .map(([shader, what]) => `${what} shader: ${gl.getShaderInfoLog(shader)}`);
      const message = logs.join("\n") || gl.getProgramInfoLog(program);
      for (const [shader] of parts) gl.deleteShader(shader);
      gl.deleteProgram(program);
      throw new Error(`WebGL2 rejected the generated GLSL ES (a compiler bug, please report it): ${message}`);
    }
    for (const [shader] of parts) gl.deleteShader(shader);
    if (this.program) gl.deleteProgram(this.program);
    this.program = program;
    this.locations = Object.fromEntries(UNIFORMS.map((n) => [n, gl.getUniformLocation(program, n)]));
  }

  /** One frame at the canvas's size; `sync` waits until the GPU has finished it. */
  draw({ time, viewMode, camera }, sync = false) {
    const gl = this.gl;
    if (!this.program) return;
    const { width, height } = this.canvas;
    const l = this.locations;
    gl.viewport(0, 0, width, height);
    gl.disable(gl.CULL_FACE);
    gl.useProgram(this.program);
    gl.uniform2f(l.u_resolution, width, height);
    gl.uniform1f(l.u_time, time);
    gl.uniform3f(l.u_camera_position, ...camera.position);
    gl.uniform3f(l.u_camera_target, ...camera.target);
    gl.uniform1f(l.u_fov_y, camera.fov_y);
    gl.uniform1i(l.u_view_mode, viewMode);
    gl.bindVertexArray(this.vao);
    gl.drawArrays(gl.TRIANGLES, 0, 3);
    if (sync) gl.readPixels(0, 0, 1, 1, gl.RGBA, gl.UNSIGNED_BYTE, new Uint8Array(4));
  }
}
