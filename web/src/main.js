// The sdfc playground: the compiler (WebAssembly) turns the editor's RON into GLSL ES, drawn
// live by WebGL2. The URL contract (README, docs/web.md):
//   ?example=task3          opens an example
//   #ron=<base64url>        opens the given text (#z=<base64url deflate-raw> from Share)
//   &embed=1&width=W&height=H   only the canvas (#view) at W x H, screenshot camera, time 0
//   &width=W&height=H&paused=1  the full page with a fixed-size view and time stopped at 0
//   &renderer=webgpu            the WebGPU view of the `wgsl` output instead of WebGL2
import init, { compile, version } from "sdfc-web-pkg";
import { EXAMPLES } from "./examples.js";
import { Orbit } from "./orbit.js";
import { compressedFragment, textFromFragment } from "./share.js";
import { WebGL2View } from "./webgl.js";
import { createWebGPUView } from "./webgpu.js";
import { createEditor } from "./editor.js";
import { showReport, clearReport } from "./errors.js";
import { bindCamera } from "./controls.js";

const DEBOUNCE_MS = 150;
const params = new URLSearchParams(location.search);
const embed = params.get("embed") === "1";
const fixedSize = sizeParam("width") && sizeParam("height") ? [sizeParam("width"), sizeParam("height")] : null;
const root = document.documentElement;
const canvas = document.getElementById("view");

/** What the page is showing; `window.sdfcPlayground` exposes it to tests and the console. */
const state = {
  file: "scene.ron",
  scene: null, // the last scene that compiled (wasm object)
  orbit: null,
  time: 0,
  playing: !embed && params.get("paused") !== "1",
  viewMode: 0,
  resolutionScale: 1,
  frames: 0,
  programs: 0,
  // compileMs: text to GLSL ES in WebAssembly; linkMs: WebGL2's compile and link;
  // editToFrameMs: first keystroke of an edit to its frame drawn, debounce included.
  stats: { compileMs: null, linkMs: null, editToFrameMs: null, fps: null },
};

function sizeParam(name) {
  const n = Number.parseInt(params.get(name) ?? "", 10);
  return Number.isFinite(n) && n > 0 && n <= 8192 ? n : null;
}

async function initialScene() {
  const fromFragment = await textFromFragment(location.hash.slice(1)).catch((e) => {
    throw new Error(`the link's scene could not be read (${e.message})`);
  });
  if (fromFragment != null) return { file: "shared.ron", text: fromFragment };
  const key = params.get("example") ?? "task1";
  const example = EXAMPLES.find((e) => e.key === key);
  if (!example) {
    const keys = EXAMPLES.map((e) => e.key).join(", ");
    throw new Error(`unknown example \`${key}\`: expected one of ${keys}`);
  }
  return { file: example.file, text: example.text };
}

let generation = 0;

/** Compiles `text`; a failure is listed and underlined while the last good picture stays. */
async function rebuild(text, { resetCamera = false, editedAt = null } = {}) {
  const mine = ++generation;
  const t0 = performance.now();
  let scene;
  try {
    scene = compile(state.file, text);
  } catch (thrown) {
    const report = typeof thrown === "string" ? JSON.parse(thrown) : { problems: [], text: String(thrown) };
    showReport(report, editor);
    root.dataset.state = "error";
    return false;
  }
  let t1;
  try {
    const sources =
      view.wants === "wgsl"
        ? [scene.shader("wgsl", "fragment"), scene.grid_data()]
        : [scene.shader("glsl300es", "vertex"), scene.shader("glsl300es", "fragment")];
    t1 = performance.now();
    await view.setShaders(...sources);
  } catch (e) {
    // A shader the generator or WebGL2 rejects is a compiler bug, never the scene's fault.
    scene.free();
    showReport({ problems: [], text: `error: ${e instanceof Error ? e.message : e}\n` }, editor);
    root.dataset.state = "error";
    return false;
  }
  const t2 = performance.now();
  if (mine !== generation) {
    // A later edit's compile is under way; this one's picture would be stale at once.
    scene.free();
    return false;
  }
  state.scene?.free();
  state.scene = scene;
  state.text = text;
  state.programs++;
  if (resetCamera || !state.orbit) state.orbit = new Orbit(JSON.parse(scene.screenshot_camera()));
  clearReport(editor);
  state.stats.compileMs = t1 - t0;
  state.stats.linkMs = t2 - t1;
  await drawFrame(true);
  if (editedAt != null) state.stats.editToFrameMs = performance.now() - editedAt;
  root.dataset.programs = String(state.programs);
  root.dataset.state = "ok";
  ui?.sceneChanged(scene);
  return true;
}

function resize() {
  const [w, h] = fixedSize ?? [
    Math.max(1, Math.round(canvas.clientWidth * devicePixelRatio * state.resolutionScale)),
    Math.max(1, Math.round(canvas.clientHeight * devicePixelRatio * state.resolutionScale)),
  ];
  if (canvas.width !== w || canvas.height !== h) {
    canvas.width = w;
    canvas.height = h;
  }
}

function drawFrame(sync = false) {
  if (!state.scene) return;
  resize();
  const done = view.draw({ time: state.time, viewMode: state.viewMode, camera: state.orbit.camera() }, sync);
  state.frames++;
  root.dataset.frames = String(state.frames);
  return done;
}

/** The renderer the URL asks for; WebGL2 unless it says `webgpu`. WebGPU is opt-in, not
 * chosen automatically, because no browser this project's tests can run draws with it
 * (docs/web.md, "WebGPU"): an untested default would risk a blank view for everyone. */
async function createView() {
  const wanted = params.get("renderer") ?? "webgl2";
  if (wanted === "webgl2") return new WebGL2View(canvas);
  if (wanted === "webgpu") {
    const gpu = await createWebGPUView(canvas);
    if (!gpu) throw new Error("renderer=webgpu: this browser offers no WebGPU adapter");
    return gpu;
  }
  throw new Error(`unknown renderer \`${wanted}\`: expected webgl2 or webgpu`);
}

let lastTick = null;
let fpsWindow = { start: null, frames: 0 };
function tick(now) {
  if (lastTick != null && state.playing) state.time += (now - lastTick) / 1000;
  lastTick = now;
  drawFrame();
  fpsWindow.start ??= now;
  fpsWindow.frames++;
  if (now - fpsWindow.start >= 1000) {
    state.stats.fps = (fpsWindow.frames * 1000) / (now - fpsWindow.start);
    fpsWindow = { start: now, frames: 0 };
  }
  ui?.frameDrawn(state);
  requestAnimationFrame(tick);
}

function fatal(message) {
  document.getElementById("fatal").textContent = message;
  root.dataset.state = "fatal";
}

let view;
let editor = null;
let ui = null;

async function main() {
  if (embed) {
    root.classList.add("embed");
    if (fixedSize) {
      canvas.style.width = `${fixedSize[0]}px`;
      canvas.style.height = `${fixedSize[1]}px`;
    }
  } else if (fixedSize) {
    canvas.classList.add("fixed");
    canvas.style.width = `${fixedSize[0]}px`;
    canvas.style.height = `${fixedSize[1]}px`;
  }
  view = await createView();
  root.dataset.renderer = view.kind;
  await init({ module_or_path: new URL("sdfc_web_bg.wasm", import.meta.url) });
  const initial = await initialScene();
  state.file = initial.file;
  let pending = null;
  if (!embed) {
    editor = createEditor(document.getElementById("editor"), initial.text, () => {
      // The first keystroke of a burst starts the latency clock; the debounce is part of it.
      pending ??= performance.now();
      clearTimeout(rebuild.timer);
      rebuild.timer = setTimeout(() => {
        const editedAt = pending;
        pending = null;
        rebuild(editor.state.doc.toString(), { editedAt });
      }, DEBOUNCE_MS);
    });
    const { createUi } = await import("./ui.js");
    ui = createUi({ state, canvas, editor, view, version: version(), load, share, redraw: () => drawFrame() });
    bindCamera(canvas, state, () => drawFrame());
  }
  const ok = await rebuild(initial.text, { resetCamera: true });
  if (embed) {
    // The screenshot camera at time 0, drawn once: exactly what `sdfc render` draws. The
    // embed has no error list, so a scene that doesn't compile is the page's one message.
    if (!ok) throw new Error(document.getElementById("errors").title);
  } else {
    requestAnimationFrame(tick);
  }
  root.dataset.ready = "1";
}

/** Opens `text` as a new scene named `file` (an example or a loaded file). */
function load(file, text) {
  state.file = file;
  state.time = 0;
  editor.dispatch({ changes: { from: 0, to: editor.state.doc.length, insert: text } });
  clearTimeout(rebuild.timer);
  rebuild(text, { resetCamera: true });
}

/** Puts the scene in the address bar (compressed) and returns the link. */
async function share() {
  const link = `${location.origin}${location.pathname}#${await compressedFragment(editor.state.doc.toString())}`;
  history.replaceState(null, "", link);
  return link;
}

window.sdfcPlayground = {
  state,
  text: () => (editor ? editor.state.doc.toString() : state.text),
  /** The current picture as a PNG data URL, drawn in the same task (WebGPU's canvas is only
   * readable so). */
  capture: () => {
    drawFrame();
    return canvas.toDataURL("image/png");
  },
  share,
};

main().catch((e) => {
  console.error(e);
  fatal(`sdfc playground: ${e.message}`);
});
