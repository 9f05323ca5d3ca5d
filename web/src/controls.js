// Mouse and touch on the view, as in the native preview: drag orbits, wheel or pinch zooms,
// right/middle drag (or shift drag, or two fingers) pans.

/** Moves `state.orbit` for pointer input on `canvas`; `redraw()` after each move. */
export function bindCamera(canvas, state, redraw) {
  const pointers = new Map();
  let pinch = null;
  canvas.addEventListener("contextmenu", (e) => e.preventDefault());
  canvas.addEventListener("pointerdown", (e) => {
    canvas.setPointerCapture(e.pointerId);
    pointers.set(e.pointerId, { x: e.clientX, y: e.clientY, pan: e.button !== 0 || e.shiftKey });
    pinch = pointers.size === 2 ? pinchOf(pointers) : null;
    canvas.focus();
  });
  canvas.addEventListener("pointermove", (e) => {
    const p = pointers.get(e.pointerId);
    if (!p || !state.orbit) return;
    const { clientWidth: w, clientHeight: h } = canvas;
    if (pointers.size === 2) {
      p.x = e.clientX;
      p.y = e.clientY;
      const now = pinchOf(pointers);
      if (pinch) {
        state.orbit.zoom(Math.log(now.span / pinch.span) / -Math.log(0.9));
        state.orbit.pan(now.x - pinch.x, now.y - pinch.y, h);
      }
      pinch = now;
    } else {
      const dx = e.clientX - p.x;
      const dy = e.clientY - p.y;
      p.x = e.clientX;
      p.y = e.clientY;
      if (p.pan) state.orbit.pan(dx, dy, h);
      else state.orbit.rotate(dx, dy, w, h);
    }
    redraw();
  });
  const up = (e) => {
    pointers.delete(e.pointerId);
    pinch = null;
  };
  canvas.addEventListener("pointerup", up);
  canvas.addEventListener("pointercancel", up);
  canvas.addEventListener(
    "wheel",
    (e) => {
      e.preventDefault();
      if (!state.orbit) return;
      // A notch is about 100 pixels of deltaY in Chromium and Firefox.
      state.orbit.zoom(-e.deltaY / (e.deltaMode === 0 ? 100 : 1));
      redraw();
    },
    { passive: false },
  );
}

function pinchOf(pointers) {
  const [a, b] = [...pointers.values()];
  return { x: (a.x + b.x) / 2, y: (a.y + b.y) / 2, span: Math.max(1, Math.hypot(a.x - b.x, a.y - b.y)) };
}
