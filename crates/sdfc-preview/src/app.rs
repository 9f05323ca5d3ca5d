//! The winit application: one window, the orbit camera on the mouse, the tick's hotkeys on
//! the keyboard, and the pipeline swapped in whenever the reload worker sends a good one.

use std::path::Path;
use std::sync::Arc;
use std::sync::mpsc::Sender;
use std::time::Instant;

use notify::RecommendedWatcher;
use sdfc_render::uniforms::Uniforms;
use sdfc_render::{Image, Request, StepStats, View};
use winit::application::ApplicationHandler;
use winit::dpi::PhysicalSize;
use winit::event::{ElementState, MouseButton, MouseScrollDelta, WindowEvent};
use winit::event_loop::{ActiveEventLoop, ControlFlow, EventLoop, EventLoopBuilder};
use winit::window::{Window, WindowId};

use crate::gfx::{Drawn, Factory, Gfx};
use crate::keys::{Action, Preset};
use crate::orbit::Orbit;
use crate::reload::{self, Message, Reload};
use crate::scene::{Compiled, Compiler, Presets};
use crate::timing::{Clock, FrameTimer};
use crate::{PreviewError, log, screenshot, title};

/// Pixels of a touchpad's smooth scroll that count as one wheel notch.
const PIXELS_PER_NOTCH: f64 = 50.0;

/// Opens the window on the scene at `path` (already checked for a display), compiled with
/// `compile`, and runs it.
pub fn run(path: &str, width: u32, height: u32, compile: Compiler) -> Result<(), PreviewError> {
    // Watch before the first read, so a save between the two is not missed.
    let (watcher, events) = reload::watch(Path::new(path))?;
    let initial = compile(path).map_err(|f| {
        eprint!("{}", f.report);
        PreviewError::Scene(format!(
            "`{path}` does not compile; fix it and run `sdfc preview` again"
        ))
    })?;
    let mut builder = EventLoop::<Message>::with_user_event();
    allow_any_thread(&mut builder);
    let event_loop = builder
        .build()
        .map_err(|e| PreviewError::NoDisplay(e.to_string()))?;
    let (factory_tx, factory_rx) = std::sync::mpsc::channel();
    reload::spawn(
        path.to_string(),
        compile,
        events,
        factory_rx,
        event_loop.create_proxy(),
        Some(initial.source.clone()),
        initial.grid.clone(),
    )?;
    let mut app = App::new(
        path,
        PhysicalSize::new(width, height),
        initial,
        factory_tx,
        watcher,
    );
    let ran = event_loop.run_app(&mut app);
    if let Some(e) = app.error.take() {
        return Err(e);
    }
    ran.map_err(|e| PreviewError::Window(e.to_string()))
}

/// Lets winit start on the CLI's worker thread (it runs every command on a thread with a
/// large stack). X11 and Wayland have no main-thread rule; winit only checks it to warn of
/// other platforms.
#[cfg(any(
    target_os = "linux",
    target_os = "dragonfly",
    target_os = "freebsd",
    target_os = "netbsd",
    target_os = "openbsd"
))]
fn allow_any_thread(builder: &mut EventLoopBuilder<Message>) {
    use winit::platform::wayland::EventLoopBuilderExtWayland;
    use winit::platform::x11::EventLoopBuilderExtX11;
    EventLoopBuilderExtX11::with_any_thread(builder, true);
    EventLoopBuilderExtWayland::with_any_thread(builder, true);
}

/// Elsewhere (macOS, Windows) the event loop must be made on the main thread: winit reports
/// the error, which `run` returns.
#[cfg(not(any(
    target_os = "linux",
    target_os = "dragonfly",
    target_os = "freebsd",
    target_os = "netbsd",
    target_os = "openbsd"
)))]
fn allow_any_thread(_builder: &mut EventLoopBuilder<Message>) {}

/// The scene being drawn.
struct Live {
    name: String,
    presets: Presets,
    wgsl: String,
    pipeline: wgpu::RenderPipeline,
    /// A pipeline for `Rgba8Unorm` screenshots, built on first use, when the surface format
    /// cannot be read back directly.
    capture: Option<wgpu::RenderPipeline>,
}

impl Live {
    fn new(compiled: Compiled, pipeline: wgpu::RenderPipeline) -> Live {
        Live {
            name: compiled.name,
            presets: compiled.presets,
            wgsl: compiled.wgsl,
            pipeline,
            capture: None,
        }
    }
}

/// Which buttons are held and where the cursor was.
#[derive(Debug, Default, Clone, Copy)]
struct Mouse {
    orbit: bool,
    pan: bool,
    at: Option<(f64, f64)>,
}

/// A reload waiting for its first frame on screen, for the latency log.
#[derive(Debug, Clone, Copy)]
struct Pending {
    number: u64,
    timing: reload::Timing,
    received: Instant,
}

/// The preview's state.
pub struct App {
    path: String,
    stem: String,
    size: PhysicalSize<u32>,
    initial: Option<Compiled>,
    factory_tx: Option<Sender<Factory>>,
    /// Kept alive: dropping it ends the watch and the reload thread.
    _watcher: RecommendedWatcher,
    gfx: Option<Gfx>,
    live: Option<Live>,
    orbit: Orbit,
    view: View,
    clock: Clock,
    frames: FrameTimer,
    stale: Option<String>,
    mouse: Mouse,
    pending: Option<Pending>,
    next_shot: u32,
    shown_title: String,
    error: Option<PreviewError>,
}

impl App {
    fn new(
        path: &str,
        size: PhysicalSize<u32>,
        initial: Compiled,
        factory_tx: Sender<Factory>,
        watcher: RecommendedWatcher,
    ) -> App {
        App {
            path: path.to_string(),
            stem: screenshot::stem(path),
            size,
            orbit: Orbit::from_camera(&initial.presets.start),
            initial: Some(initial),
            factory_tx: Some(factory_tx),
            _watcher: watcher,
            gfx: None,
            live: None,
            view: View::Shaded,
            clock: Clock::start(Instant::now()),
            frames: FrameTimer::new(),
            stale: None,
            mouse: Mouse::default(),
            pending: None,
            next_shot: 1,
            shown_title: String::new(),
            error: None,
        }
    }

    /// Stops the event loop with `e` as `run`'s result.
    fn fail(&mut self, event_loop: &ActiveEventLoop, e: PreviewError) {
        self.error.get_or_insert(e);
        event_loop.exit();
    }

    /// Creates the window, the GPU state and the first pipeline.
    fn open(&mut self, event_loop: &ActiveEventLoop) -> Result<(), PreviewError> {
        let Some(initial) = self.initial.take() else {
            return Ok(());
        };
        let attributes = Window::default_attributes()
            .with_title(format!("{} - sdfc preview", initial.name))
            .with_inner_size(self.size);
        let window = Arc::new(
            event_loop
                .create_window(attributes)
                .map_err(|e| PreviewError::Window(format!("cannot create the window: {e}")))?,
        );
        let mut gfx = Gfx::new(event_loop, window)?;
        log::line(|| format!("drawing on {}", gfx.adapter()));
        let factory = gfx.factory();
        let pipeline = factory
            .build(&initial.wgsl, factory.format())
            .map_err(|e| PreviewError::Gpu(format!("the GPU rejected the shader: {e}")))?;
        if !initial.grid.is_empty() {
            let block = factory.bindings(&initial.grid).map_err(|e| {
                PreviewError::Gpu(format!("cannot bind the scene's baked grids: {e}"))
            })?;
            gfx.rebind(block);
        }
        if let Some(tx) = self.factory_tx.take() {
            // The worker may already be gone only if its thread failed; then there is no hot
            // reload, but the window still works.
            let _ = tx.send(factory);
        }
        self.live = Some(Live::new(initial, pipeline));
        self.gfx = Some(gfx);
        self.update_title();
        Ok(())
    }

    /// The uniforms for the current view at the surface's size.
    fn uniforms(&mut self, width: u32, height: u32) -> Uniforms {
        Uniforms::new(&Request {
            width,
            height,
            camera: self.orbit.camera(),
            time: self.clock.time(Instant::now()),
            view: self.view,
        })
    }

    fn redraw(&mut self) {
        let Some(gfx) = self.gfx.as_ref() else {
            return;
        };
        let (w, h) = gfx.size();
        let u = self.uniforms(w, h);
        let (Some(gfx), Some(live)) = (self.gfx.as_mut(), self.live.as_ref()) else {
            return;
        };
        if gfx.draw(&live.pipeline, &u) == Drawn::Skipped {
            gfx.window().request_redraw();
            return;
        }
        let now = Instant::now();
        if let Some(p) = self.pending.take() {
            let t = p.timing;
            log::line(|| {
                format!(
                    "reload {} ok: file event -> new frame on screen {} (debounce {}, compile {}, pipeline {}, hand-over {}, first frame {})",
                    p.number,
                    log::ms(now.saturating_duration_since(t.event)),
                    log::ms(t.read.saturating_duration_since(t.event)),
                    log::ms(t.compiled.saturating_duration_since(t.read)),
                    log::ms(t.built.saturating_duration_since(t.compiled)),
                    log::ms(p.received.saturating_duration_since(t.built)),
                    log::ms(now.saturating_duration_since(p.received)),
                )
            });
        }
        if self.clock.paused() {
            // Frames drawn on demand say nothing about the frame rate.
            self.frames.restart();
        }
        if self.frames.frame(now) {
            self.update_title();
        }
    }

    fn update_title(&mut self) {
        let (Some(gfx), Some(live)) = (self.gfx.as_ref(), self.live.as_ref()) else {
            return;
        };
        let t = title::title(&title::Status {
            name: &live.name,
            frame_ms: self.frames.ms(),
            view: self.view,
            paused: self.clock.paused(),
            stale: self.stale.as_deref(),
        });
        // Setting the title is a round trip to the window system: only when it changed.
        if t != self.shown_title {
            gfx.window().set_title(&t);
            self.shown_title = t;
        }
    }

    fn request_redraw(&self) {
        if let Some(g) = &self.gfx {
            g.window().request_redraw();
        }
    }

    fn act(&mut self, event_loop: &ActiveEventLoop, action: Action) {
        match action {
            Action::Quit => event_loop.exit(),
            Action::Camera(preset) => {
                if let Some(live) = &self.live {
                    let p = &live.presets;
                    let camera = match preset {
                        Preset::Front => p.front,
                        Preset::Top => p.top,
                        Preset::Angled => p.angled,
                    };
                    self.orbit = Orbit::from_camera(&camera);
                }
            }
            Action::ToggleView => {
                self.view = match self.view {
                    View::Shaded => View::Steps,
                    View::Steps => View::Shaded,
                };
            }
            Action::TogglePause => self.clock.toggle(Instant::now()),
            Action::Screenshot => self.screenshot(),
        }
        self.update_title();
        self.request_redraw();
    }

    /// Saves the current view at the window's size as the next free `<stem>-NNN.png` in the
    /// current directory; a failure is printed, never fatal.
    fn screenshot(&mut self) {
        match self.save_screenshot() {
            Ok(path) => {
                println!("saved {}", path.display());
            }
            Err(e) => eprintln!("error: cannot save a screenshot: {e}"),
        }
    }

    fn save_screenshot(&mut self) -> Result<std::path::PathBuf, String> {
        let Some(gfx) = self.gfx.as_ref() else {
            return Err("the window is not open yet".into());
        };
        let (width, height) = gfx.size();
        let u = self.uniforms(width, height);
        let (Some(gfx), Some(live)) = (self.gfx.as_ref(), self.live.as_mut()) else {
            return Err("the window is not open yet".into());
        };
        let pipeline = if gfx.captures_with_window_pipeline() {
            &live.pipeline
        } else {
            if live.capture.is_none() {
                let p = gfx
                    .factory()
                    .build(&live.wgsl, wgpu::TextureFormat::Rgba8Unorm)?;
                live.capture = Some(p);
            }
            live.capture.as_ref().unwrap_or(&live.pipeline)
        };
        let rgba = gfx.capture(pipeline, &u)?;
        let (path, n) = screenshot::claim(Path::new("."), &self.stem, self.next_shot)
            .map_err(|e| format!("cannot create a file in the current directory: {e}"))?;
        self.next_shot = n.saturating_add(1);
        let image = Image {
            width,
            height,
            rgba,
            stats: StepStats::default(),
            device: gfx.adapter(),
            seconds: 0.0,
        };
        let shown = path.strip_prefix(".").unwrap_or(&path).to_path_buf();
        if let Err(e) = sdfc_render::png::write(&image, &path.to_string_lossy()) {
            // Give the claimed name back rather than leave an empty file behind.
            let _ = std::fs::remove_file(&path);
            return Err(e.to_string());
        }
        Ok(shown)
    }

    fn reloaded(&mut self, reload: Reload) {
        let received = Instant::now();
        match reload.outcome {
            Ok(ready) => {
                if self.stale.take().is_some() {
                    eprintln!("ok: {} compiles again", self.path);
                }
                // The old pipeline and bindings are dropped here; wgpu keeps them alive until
                // the GPU is done with the frames that use them.
                if let (Some(block), Some(gfx)) = (ready.bindings, self.gfx.as_mut()) {
                    gfx.rebind(block);
                }
                self.live = Some(Live::new(ready.compiled, ready.pipeline));
                self.pending = Some(Pending {
                    number: reload.number,
                    timing: reload.timing,
                    received,
                });
            }
            Err(failure) => {
                // The last good pipeline stays: the window goes on drawing it.
                eprint!("{}", failure.report);
                self.stale = Some(failure.summary);
                let t = reload.timing;
                log::line(|| {
                    format!(
                        "reload {} failed: file event -> error shown {}",
                        reload.number,
                        log::ms(received.saturating_duration_since(t.event))
                    )
                });
            }
        }
        self.update_title();
        self.request_redraw();
    }

    fn mouse_moved(&mut self, x: f64, y: f64) {
        let Some((px, py)) = self.mouse.at.replace((x, y)) else {
            return;
        };
        let (dx, dy) = ((x - px) as f32, (y - py) as f32);
        let Some(gfx) = &self.gfx else { return };
        let (w, h) = gfx.size();
        if self.mouse.orbit {
            self.orbit.rotate(dx, dy, w as f32, h as f32);
        } else if self.mouse.pan {
            self.orbit.pan(dx, dy, h as f32);
        } else {
            return;
        }
        self.request_redraw();
    }
}

impl ApplicationHandler<Message> for App {
    fn resumed(&mut self, event_loop: &ActiveEventLoop) {
        if self.gfx.is_some() {
            return;
        }
        if let Err(e) = self.open(event_loop) {
            self.fail(event_loop, e);
        }
    }

    fn window_event(&mut self, event_loop: &ActiveEventLoop, _id: WindowId, event: WindowEvent) {
        match event {
            // Closing by the window manager, or the window destroyed under us (nothing left
            // to draw on): a normal end either way.
            WindowEvent::CloseRequested | WindowEvent::Destroyed => event_loop.exit(),
            WindowEvent::Resized(size) => {
                if let Some(g) = self.gfx.as_mut() {
                    g.resize(size.width, size.height);
                }
                self.request_redraw();
            }
            WindowEvent::RedrawRequested => self.redraw(),
            // Synthetic presses are winit's replay of keys held when focus arrived.
            WindowEvent::KeyboardInput {
                event,
                is_synthetic: false,
                ..
            } if event.state == ElementState::Pressed && !event.repeat => {
                if let Some(action) = crate::keys::action(&event.logical_key) {
                    self.act(event_loop, action);
                }
            }
            WindowEvent::MouseInput { state, button, .. } => {
                let down = state == ElementState::Pressed;
                match button {
                    MouseButton::Left => self.mouse.orbit = down,
                    MouseButton::Right | MouseButton::Middle => self.mouse.pan = down,
                    _ => {}
                }
            }
            WindowEvent::CursorMoved { position, .. } => self.mouse_moved(position.x, position.y),
            WindowEvent::CursorLeft { .. } => self.mouse.at = None,
            WindowEvent::Focused(false) => {
                // A release outside the window is never seen: do not keep dragging.
                self.mouse.orbit = false;
                self.mouse.pan = false;
            }
            WindowEvent::MouseWheel { delta, .. } => {
                let notches = match delta {
                    MouseScrollDelta::LineDelta(_, y) => f64::from(y),
                    MouseScrollDelta::PixelDelta(p) => p.y / PIXELS_PER_NOTCH,
                };
                self.orbit.zoom(notches as f32);
                self.request_redraw();
            }
            _ => {}
        }
    }

    fn user_event(&mut self, _event_loop: &ActiveEventLoop, event: Message) {
        match event {
            Message::Reloaded(reload) => self.reloaded(*reload),
        }
    }

    fn about_to_wait(&mut self, event_loop: &ActiveEventLoop) {
        // Time runs: draw continuously. Paused: draw only when something changed, and sleep
        // until input or a reload wakes the loop.
        if self.clock.paused() {
            event_loop.set_control_flow(ControlFlow::Wait);
        } else {
            event_loop.set_control_flow(ControlFlow::Poll);
            self.request_redraw();
        }
    }
}
