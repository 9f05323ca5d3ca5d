// The page around the view: examples, toolbar, shader tabs, eval and keyboard shortcuts.
import { EXAMPLES } from "./examples.js";
import { Orbit } from "./orbit.js";

const $ = (id) => document.getElementById(id);

/** Wires the page's controls to `state`; returns the hooks main.js calls back. */
export function createUi({ state, canvas, editor, view, version, load, share, redraw }) {
  for (const example of EXAMPLES) {
    const button = document.createElement("button");
    button.textContent = example.label;
    button.addEventListener("click", () => {
      history.replaceState(null, "", `?example=${example.key}`);
      load(example.file, example.text);
    });
    $("examples").append(button);
  }

  const setCamera = (name) => {
    const cameras = state.scene ? JSON.parse(state.scene.cameras()) : [];
    const camera = cameras.find((c) => c.name === name);
    if (camera) {
      state.orbit = new Orbit(camera);
      redraw();
    }
  };
  const togglePlay = () => {
    state.playing = !state.playing;
    $("play").textContent = state.playing ? "Pause" : "Play";
  };
  const toggleSteps = () => {
    state.viewMode = state.viewMode === 0 ? 1 : 0;
    $("steps").textContent = state.viewMode === 0 ? "Steps" : "Shaded";
    redraw();
  };
  $("play").textContent = state.playing ? "Pause" : "Play";
  $("play").addEventListener("click", togglePlay);
  $("steps").addEventListener("click", toggleSteps);
  for (const button of document.querySelectorAll("[data-camera]")) {
    button.addEventListener("click", () => setCamera(button.dataset.camera));
  }
  $("scale").addEventListener("change", (e) => {
    state.resolutionScale = Number(e.target.value);
    redraw();
  });
  // Shortcuts as in the native preview, except while typing in the editor.
  document.addEventListener("keydown", (e) => {
    if (editor.hasFocus || e.target.closest?.("input, select, textarea") || e.ctrlKey || e.metaKey || e.altKey) return;
    const action = { 1: () => setCamera("front"), 2: () => setCamera("top"), 3: () => setCamera("angled"), r: toggleSteps, R: toggleSteps, " ": togglePlay }[e.key];
    if (action) {
      e.preventDefault();
      action();
    }
  });

  $("png").addEventListener("click", () => {
    redraw();
    canvas.toBlob((blob) => download(blob, `${stem(state.file)}.png`), "image/png");
  });
  $("ron").addEventListener("click", () => {
    download(new Blob([editor.state.doc.toString()], { type: "text/plain" }), state.file);
  });
  $("share").addEventListener("click", async () => {
    const link = await share();
    status((await copyText(link)) ? `link copied (${link.length} characters)` : `the link is in the address bar (${link.length} characters)`);
  });

  let tab = "glsl300es";
  const showTab = () => {
    for (const b of document.querySelectorAll("[role=tab]")) b.setAttribute("aria-selected", String(b.dataset.target === tab));
    $("eval").hidden = tab !== "eval";
    $("shader").hidden = tab === "eval";
    $("copy").hidden = tab === "eval";
    if (tab !== "eval" && state.scene) {
      try {
        $("shader").textContent = state.scene.shader(tab, "fragment");
      } catch (e) {
        $("shader").textContent = String(e);
      }
    }
  };
  for (const b of document.querySelectorAll("[role=tab]")) {
    b.addEventListener("click", () => {
      tab = b.dataset.target;
      showTab();
    });
  }
  $("copy").addEventListener("click", async () => {
    const copied = await copyText($("shader").textContent);
    status(copied ? `copied the ${tab} shader` : "the browser refused the clipboard: select the text and copy it");
  });
  $("eval").addEventListener("submit", (e) => {
    e.preventDefault();
    const parts = $("point").value.split(/[\s,]+/).filter(Boolean).map(Number);
    if (parts.length !== 3 || !parts.every(Number.isFinite)) {
      $("distance").textContent = "expected three numbers: x, y, z";
      return;
    }
    const d = state.scene.distance(...parts, state.time);
    const rgb = state.scene.albedo(...parts, state.time);
    $("distance").textContent = `distance ${d}, albedo ${[...rgb].join(" ")} at t = ${state.time.toFixed(3)}`;
  });

  const status = (text) => {
    $("status").textContent = text;
  };
  let lastShown = 0;
  return {
    sceneChanged() {
      showTab();
      const s = state.stats;
      status(`sdfc ${version} · ${view.kind} · ${state.scene.name()}: compiled in ${s.compileMs.toFixed(1)} ms, linked in ${s.linkMs.toFixed(1)} ms` + (s.editToFrameMs != null ? ` · edit → frame ${s.editToFrameMs.toFixed(0)} ms` : ""));
    },
    frameDrawn() {
      const now = performance.now();
      if (now - lastShown < 250) return;
      lastShown = now;
      $("clock").textContent = `t = ${state.time.toFixed(2)} s`;
      $("fps").textContent = state.stats.fps == null ? "– fps" : `${state.stats.fps.toFixed(1)} fps at ${canvas.width}×${canvas.height}`;
    },
  };
}

/** Puts `text` on the clipboard; false where the browser refuses (an insecure origin, say). */
async function copyText(text) {
  try {
    await navigator.clipboard.writeText(text);
    return true;
  } catch {
    return false;
  }
}

function stem(file) {
  return file.replace(/\.ron$/, "");
}

function download(blob, name) {
  const a = document.createElement("a");
  a.href = URL.createObjectURL(blob);
  a.download = name;
  a.click();
  setTimeout(() => URL.revokeObjectURL(a.href), 1000);
}
