// The WebGPU view, used where the browser offers an adapter: the scene's `wgsl` module
// (vs_main and fs_main) with the host interface's 48-byte uniform block and, for a scene
// with baked grids, their words in a storage buffer at binding 2.

/** A WebGPU view of `canvas`, or null where the browser has no WebGPU adapter. */
export async function createWebGPUView(canvas) {
  const adapter = await navigator.gpu?.requestAdapter();
  if (!adapter) return null;
  const device = await adapter.requestDevice();
  return new WebGPUView(canvas, adapter, device);
}

class WebGPUView {
  constructor(canvas, adapter, device) {
    this.kind = "WebGPU";
    // Held: Chromium loses the device's instance once the adapter is collected.
    this.adapter = adapter;
    this.wants = "wgsl";
    this.canvas = canvas;
    this.device = device;
    this.format = navigator.gpu.getPreferredCanvasFormat();
    this.context = canvas.getContext("webgpu");
    this.context.configure({ device, format: this.format, alphaMode: "opaque" });
    this.uniforms = device.createBuffer({ size: 48, usage: GPUBufferUsage.UNIFORM | GPUBufferUsage.COPY_DST });
    this.pipeline = null;
    this.bindGroup = null;
    this.grid = null;
    // A validation error is a compiler bug; it is reported, and the old pipeline is dropped
    // only once the new one is known to be good.
    device.addEventListener("uncapturederror", (e) => console.error(`WebGPU: ${e.error.message}`));
  }

  /** Builds the pipeline of a WGSL module and binds `grid` (the scene's baked grids'
   * words, a Uint32Array, empty for most scenes); throws the WebGPU compiler's messages. */
  async setShaders(wgsl, grid = new Uint32Array(0)) {
    const device = this.device;
    device.pushErrorScope("validation");
    const module = device.createShaderModule({ code: wgsl });
    const info = await module.getCompilationInfo();
    const errors = info.messages.filter((m) => m.type === "error");
    if (errors.length) {
      await device.popErrorScope();
      const lines = errors.map((m) => `${m.lineNum}:${m.linePos}: ${m.message}`).join("\n");
      throw new Error(`WebGPU rejected the generated WGSL (a compiler bug, please report it): ${lines}`);
    }
    const pipeline = await device.createRenderPipelineAsync({
      layout: "auto",
      vertex: { module, entryPoint: "vs_main" },
      fragment: { module, entryPoint: "fs_main", targets: [{ format: this.format }] },
      primitive: { topology: "triangle-list" },
    });
    const error = await device.popErrorScope();
    if (error) throw new Error(`WebGPU rejected the generated WGSL (a compiler bug, please report it): ${error.message}`);
    const entries = [{ binding: 0, resource: { buffer: this.uniforms } }];
    if (grid.length > 0) {
      // Only a shader of a scene with grids declares binding 2; "auto" layouts have it then.
      const buffer = device.createBuffer({ size: grid.byteLength, usage: GPUBufferUsage.STORAGE | GPUBufferUsage.COPY_DST });
      device.queue.writeBuffer(buffer, 0, grid);
      entries.push({ binding: 2, resource: { buffer } });
    }
    this.grid?.destroy();
    this.grid = entries[1]?.resource.buffer ?? null;
    this.pipeline = pipeline;
    this.bindGroup = device.createBindGroup({ layout: pipeline.getBindGroupLayout(0), entries });
  }

  /** One frame at the canvas's size. Unlike WebGL2's, `sync` can't wait for the GPU: the
   * queue's completion callbacks (onSubmittedWorkDone, mapAsync) fail under headless
   * Chromium's SwiftShader, so a latency measured here ends at submission. */
  draw({ time, viewMode, camera }) {
    if (!this.pipeline) return;
    const { width, height } = this.canvas;
    const data = new ArrayBuffer(48);
    const f = new Float32Array(data);
    f.set([width, height, time], 0);
    new Int32Array(data, 12, 1)[0] = viewMode;
    f.set([...camera.position, camera.fov_y, ...camera.target, 0], 4);
    this.device.queue.writeBuffer(this.uniforms, 0, data);
    const encoder = this.device.createCommandEncoder();
    const pass = encoder.beginRenderPass({
      colorAttachments: [{ view: this.context.getCurrentTexture().createView(), loadOp: "clear", storeOp: "store", clearValue: [0, 0, 0, 1] }],
    });
    pass.setPipeline(this.pipeline);
    pass.setBindGroup(0, this.bindGroup);
    pass.draw(3);
    pass.end();
    this.device.queue.submit([encoder.finish()]);
  }
}
