//! Hot reload: the scene file's folder is watched with `notify`, events are filtered by the
//! file's name and debounced, and a worker thread recompiles the scene and builds its pipeline
//! while the window keeps drawing the last good one. The result reaches the event loop as a
//! [`Message`] through winit's proxy, which also wakes a paused (idle) window.
//!
//! Watching the folder rather than the file is what makes editors that save by writing a
//! temporary file and renaming it over the scene work: the old inode a file watch would hold
//! is gone after the first save, while the folder sees the new name arrive.

use std::ffi::{OsStr, OsString};
use std::panic::{AssertUnwindSafe, catch_unwind};
use std::path::{Path, PathBuf};
use std::sync::mpsc::{Receiver, RecvTimeoutError};
use std::time::{Duration, Instant};

use notify::event::{AccessKind, AccessMode};
use notify::{Event, EventKind, RecommendedWatcher, RecursiveMode, Watcher};
use winit::event_loop::EventLoopProxy;

use sdfc_render::gpu::UniformBlock;

use crate::gfx::Factory;
use crate::scene::{Compiled, Compiler, Failure};
use crate::{PreviewError, log};

/// How long the file must stay quiet after an event before it is read: editors that write
/// twice, or truncate and then write, finish within this.
pub const QUIET: Duration = Duration::from_millis(30);
/// The longest a stream of events may postpone a reload.
pub const MAX_WAIT: Duration = Duration::from_millis(300);

/// The reload thread's stack: the scene pipeline recurses over the scene, so it gets the
/// CLI's generous stack, enough for the deepest scene the parser accepts.
const STACK_BYTES: usize = 256 << 20;

/// What the worker tells the event loop.
#[derive(Debug)]
pub enum Message {
    /// A reload finished, well or badly.
    Reloaded(Box<Reload>),
}

/// A finished reload.
#[derive(Debug)]
pub struct Reload {
    /// Counts reloads from 1, for the log.
    pub number: u64,
    /// The new scene and its pipeline, or what is wrong with the file.
    pub outcome: Result<Ready, Failure>,
    /// When each stage ended.
    pub timing: Timing,
}

/// A scene ready to draw.
#[derive(Debug)]
pub struct Ready {
    /// The compiled scene.
    pub compiled: Compiled,
    /// Its pipeline for the window's surface format.
    pub pipeline: wgpu::RenderPipeline,
    /// New bindings holding its grid words, where they differ from the scene's on screen;
    /// `None` keeps the window's.
    pub bindings: Option<UniformBlock>,
}

/// The moments of one reload, for the latency log.
#[derive(Debug, Clone, Copy)]
pub struct Timing {
    /// The first file event of the batch.
    pub event: Instant,
    /// The file went quiet and was read.
    pub read: Instant,
    /// Parsing, checking, lowering and WGSL generation finished.
    pub compiled: Instant,
    /// The GPU pipeline was built (equal to `compiled` for a failure before it).
    pub built: Instant,
}

/// The folder to watch for `path` and the file name to filter its events by.
pub fn split(path: &Path) -> Result<(PathBuf, OsString), PreviewError> {
    let name = path.file_name().ok_or_else(|| PreviewError::Watch {
        path: path.display().to_string(),
        reason: "it is not a file path".into(),
    })?;
    let dir = match path.parent() {
        Some(p) if !p.as_os_str().is_empty() => p.to_path_buf(),
        _ => PathBuf::from("."),
    };
    Ok((dir, name.to_os_string()))
}

/// Starts watching the folder of `path`; events arrive on the returned channel for as long
/// as the watcher lives.
pub fn watch(
    path: &Path,
) -> Result<(RecommendedWatcher, Receiver<notify::Result<Event>>), PreviewError> {
    let (dir, _) = split(path)?;
    let (tx, rx) = std::sync::mpsc::channel();
    let err = |e: notify::Error| PreviewError::Watch {
        path: dir.display().to_string(),
        reason: e.to_string(),
    };
    let mut watcher = notify::recommended_watcher(tx).map_err(err)?;
    watcher
        .watch(&dir, RecursiveMode::NonRecursive)
        .map_err(err)?;
    Ok((watcher, rx))
}

/// Whether `event` may have changed the file called `name` (in the watched folder).
pub fn is_about(event: &Event, name: &OsStr) -> bool {
    let kind_counts = match event.kind {
        // Opening and reading do not change the file, and the worker's own reads cause them;
        // closing after writing is a save.
        EventKind::Access(AccessKind::Close(AccessMode::Write)) => true,
        EventKind::Access(_) => false,
        _ => true,
    };
    // A rescan request means events were lost: any of them may have been ours.
    kind_counts && (event.need_rescan() || event.paths.iter().any(|p| p.file_name() == Some(name)))
}

/// Blocks until an event about `name` arrives, then until the file has been quiet for
/// `quiet` (at most `max_wait` in all), and returns when the first event came; `None` once
/// the watcher is gone.
pub fn next_batch(
    events: &Receiver<notify::Result<Event>>,
    name: &OsStr,
    quiet: Duration,
    max_wait: Duration,
) -> Option<Instant> {
    // An error from the watcher (a queue overflow, say) may hide an event of ours: reload.
    let relevant = |e: &notify::Result<Event>| e.as_ref().map_or(true, |e| is_about(e, name));
    let first = loop {
        let e = events.recv().ok()?;
        if relevant(&e) {
            break Instant::now();
        }
    };
    let mut last = first;
    loop {
        let now = Instant::now();
        let deadline = (last + quiet).min(first + max_wait);
        if now >= deadline {
            return Some(first);
        }
        match events.recv_timeout(deadline - now) {
            Ok(e) if relevant(&e) => last = Instant::now(),
            Ok(_) => {}
            // A closed watch ends the batch; the next call reports it closed.
            Err(RecvTimeoutError::Timeout | RecvTimeoutError::Disconnected) => return Some(first),
        }
    }
}

/// Runs the reload worker on its own thread: waits for the window's pipeline factory, then
/// recompiles `path` with `compile` after each batch of events and sends the result through
/// `proxy`. `last_source` is the text already on screen, so a save that changed nothing is
/// skipped, and `grid` the grid words bound there, so new bindings are made only for new
/// words.
pub fn spawn(
    path: String,
    compile: Compiler,
    events: Receiver<notify::Result<Event>>,
    factory: Receiver<Factory>,
    proxy: EventLoopProxy<Message>,
    last_source: Option<String>,
    grid: Vec<u32>,
) -> Result<(), PreviewError> {
    let (_, name) = split(Path::new(&path))?;
    std::thread::Builder::new()
        .name("sdfc-preview-reload".into())
        .stack_size(STACK_BYTES)
        .spawn(move || {
            // Without a factory the window never opened; events queue up until then.
            let Ok(factory) = factory.recv() else { return };
            let mut worker = Worker {
                path,
                compile,
                factory,
                last_source,
                grid,
                number: 0,
            };
            while let Some(event) = next_batch(&events, &name, QUIET, MAX_WAIT) {
                if let Some(reload) = worker.reload(event)
                    && proxy
                        .send_event(Message::Reloaded(Box::new(reload)))
                        .is_err()
                {
                    // The event loop has ended.
                    return;
                }
            }
        })
        .map_err(|e| PreviewError::Window(format!("cannot start the reload thread: {e}")))?;
    Ok(())
}

struct Worker {
    path: String,
    compile: Compiler,
    factory: Factory,
    last_source: Option<String>,
    /// The grid words of the scene on screen: every good reload replaces it there.
    grid: Vec<u32>,
    number: u64,
}

impl Worker {
    /// Recompiles after a batch whose first event came at `event`; `None` when the text is
    /// the same as last time (the result would be too).
    fn reload(&mut self, event: Instant) -> Option<Reload> {
        let read = Instant::now();
        // A compiler bug on some odd scene must not end hot reload (the thread) or the
        // window: the panic's message is printed by the hook, and the save counts as failed.
        let compiled = catch_unwind(AssertUnwindSafe(|| (self.compile)(&self.path)))
            .unwrap_or_else(|_| Err(internal_error(&self.path, None)));
        let compiled_at = Instant::now();
        let source = match &compiled {
            Ok(c) => Some(&c.source),
            Err(f) => f.source.as_ref(),
        };
        if source.is_some() && source == self.last_source.as_ref() {
            log::line(|| format!("{}: event, but the text is unchanged", self.path));
            return None;
        }
        self.last_source = source.cloned();
        self.number += 1;
        let outcome = compiled.and_then(|compiled| {
            let built = catch_unwind(AssertUnwindSafe(|| {
                let pipeline = self.factory.build(&compiled.wgsl, self.factory.format())?;
                // The pipeline and its bindings go on screen together or not at all: a
                // broken save keeps the last good pair.
                let bindings = (compiled.grid != self.grid)
                    .then(|| self.factory.bindings(&compiled.grid))
                    .transpose()
                    .map_err(|e| format!("cannot bind its baked grids: {e}"))?;
                Ok::<_, String>((pipeline, bindings))
            }));
            match built {
                Ok(Ok((pipeline, bindings))) => {
                    if bindings.is_some() {
                        self.grid = compiled.grid.clone();
                    }
                    Ok(Ready {
                        compiled,
                        pipeline,
                        bindings,
                    })
                }
                Ok(Err(reason)) => Err(Failure {
                    report: format!(
                        "error: {}: the GPU rejected the shader: {reason}\n",
                        self.path
                    ),
                    summary: format!("the GPU rejected the shader: {reason}"),
                    source: Some(compiled.source),
                }),
                Err(_) => Err(internal_error(&self.path, Some(compiled.source))),
            }
        });
        Some(Reload {
            number: self.number,
            outcome,
            timing: Timing {
                event,
                read,
                compiled: compiled_at,
                built: Instant::now(),
            },
        })
    }
}

/// The failure of a save that made the compiler or wgpu panic.
fn internal_error(path: &str, source: Option<String>) -> Failure {
    Failure {
        report: format!(
            "error: internal compiler error while reloading `{path}` (the panic above); please report this with the scene file\n"
        ),
        summary: "internal compiler error (see the terminal)".into(),
        source,
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use notify::event::{CreateKind, ModifyKind, RemoveKind, RenameMode};

    fn ev(kind: EventKind, path: &str) -> Event {
        Event::new(kind).add_path(PathBuf::from(path))
    }

    /// A host-interface module that reads binding 2, so its pipeline needs the grid layout.
    const READS_GRID: &str = "
@group(0) @binding(2) var<storage, read> grid_data: array<u32>;
@vertex fn vs_main(@builtin(vertex_index) i: u32) -> @builtin(position) vec4<f32> {
    return vec4<f32>(f32(i), 0.0, 0.0, 1.0);
}
@fragment fn fs_main() -> @location(0) vec4<f32> {
    return unpack4x8unorm(grid_data[0]);
}
";

    #[test]
    fn new_grid_words_come_with_new_bindings_and_a_broken_save_keeps_the_last_good_ones() {
        let Some(factory) = Factory::headless() else {
            return;
        };
        // Each save is a different text; `None` words are a broken file.
        let saves: Vec<Option<Vec<u32>>> = vec![
            Some(vec![1, 2]),
            Some(vec![3, 4, 5]),
            None,
            Some(vec![3, 4, 5]),
            Some(vec![]),
        ];
        let camera = sdfc_ir::Camera {
            position: [0.0, 0.0, 3.0],
            target: [0.0; 3],
            fov_y: 1.0,
        };
        let calls = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
        let counter = calls.clone();
        let compile: Compiler = std::sync::Arc::new(move |_: &str| {
            let n = counter.fetch_add(1, std::sync::atomic::Ordering::SeqCst);
            let source = format!("save {n}");
            match saves[n].clone() {
                Some(grid) => Ok(Compiled {
                    name: "grid".into(),
                    wgsl: READS_GRID.into(),
                    grid,
                    presets: crate::scene::Presets::new(camera, |_| None),
                    source,
                }),
                None => Err(Failure {
                    report: "error: broken\n".into(),
                    summary: "broken".into(),
                    source: Some(source),
                }),
            }
        });
        let mut worker = Worker {
            path: "grid.ron".into(),
            compile,
            factory,
            last_source: None,
            grid: vec![1, 2],
            number: 0,
        };
        let mut bound = || {
            let reload = worker.reload(Instant::now()).expect("a new text");
            reload.outcome.map(|ready| {
                ready.bindings.map(|b| {
                    b.grid_buffer()
                        .expect("lavapipe has storage buffers")
                        .size()
                })
            })
        };
        // The words on screen already: the window's bindings stay.
        assert_eq!(bound().unwrap(), None);
        assert_eq!(bound().unwrap(), Some(12));
        assert!(bound().is_err());
        // The broken save changed nothing on screen, so the same words need nothing new.
        assert_eq!(bound().unwrap(), None);
        // No grid any more: the empty grid's zeroed buffer.
        assert_eq!(bound().unwrap(), Some(16));
    }

    #[test]
    fn split_finds_folder_and_name() {
        let (d, n) = split(Path::new("scene.ron")).unwrap();
        assert_eq!((d, n), (PathBuf::from("."), OsString::from("scene.ron")));
        let (d, n) = split(Path::new("/a/b/c.ron")).unwrap();
        assert_eq!((d, n), (PathBuf::from("/a/b"), OsString::from("c.ron")));
        assert!(split(Path::new("/")).is_err());
    }

    #[test]
    fn only_changes_to_our_name_count() {
        let name = OsStr::new("task1.ron");
        let modify = EventKind::Modify(ModifyKind::Any);
        assert!(is_about(&ev(modify, "/d/task1.ron"), name));
        assert!(is_about(
            &ev(EventKind::Create(CreateKind::File), "./task1.ron"),
            name
        ));
        assert!(is_about(
            &ev(EventKind::Remove(RemoveKind::File), "task1.ron"),
            name
        ));
        // A rename of a temporary file onto the scene names both.
        let rename = Event::new(EventKind::Modify(ModifyKind::Name(RenameMode::Both)))
            .add_path(PathBuf::from("/d/.task1.ron.swp"))
            .add_path(PathBuf::from("/d/task1.ron"));
        assert!(is_about(&rename, name));
        assert!(!is_about(&ev(modify, "/d/task1.ron~"), name));
        assert!(!is_about(&ev(modify, "/d/task2.ron"), name));
        // Our own reads are not changes; a close after writing is.
        let open = EventKind::Access(AccessKind::Open(AccessMode::Any));
        assert!(!is_about(&ev(open, "/d/task1.ron"), name));
        let closed = EventKind::Access(AccessKind::Close(AccessMode::Write));
        assert!(is_about(&ev(closed, "/d/task1.ron"), name));
        // Lost events might have been ours.
        let rescan = Event::new(EventKind::Other).set_flag(notify::event::Flag::Rescan);
        assert!(is_about(&rescan, name));
    }

    #[test]
    fn a_burst_of_events_is_one_batch_stamped_with_its_first_event() {
        let (tx, rx) = std::sync::mpsc::channel();
        let name = OsStr::new("s.ron");
        let modify = EventKind::Modify(ModifyKind::Any);
        tx.send(Ok(ev(modify, "other.ron"))).unwrap();
        let before = Instant::now();
        for _ in 0..5 {
            tx.send(Ok(ev(modify, "s.ron"))).unwrap();
        }
        let t = next_batch(&rx, name, Duration::from_millis(20), Duration::from_secs(1));
        let t = t.unwrap();
        assert!(t >= before);
        // Nothing left over: the next call waits for a new event.
        let sender = std::thread::spawn(move || {
            std::thread::sleep(Duration::from_millis(50));
            tx.send(Err(notify::Error::generic("overflow"))).unwrap();
            // Dropping the sender closes the watch.
        });
        let t2 = next_batch(&rx, name, Duration::from_millis(20), Duration::from_secs(1));
        assert!(t2.unwrap() >= t + Duration::from_millis(40));
        sender.join().unwrap();
        assert_eq!(
            next_batch(&rx, name, Duration::from_millis(20), Duration::from_secs(1)),
            None
        );
    }

    #[test]
    fn a_steady_stream_of_events_still_reloads_after_max_wait() {
        let (tx, rx) = std::sync::mpsc::channel();
        let stop = std::sync::Arc::new(std::sync::atomic::AtomicBool::new(false));
        let s = stop.clone();
        let feeder = std::thread::spawn(move || {
            while !s.load(std::sync::atomic::Ordering::Relaxed) {
                let e = ev(EventKind::Modify(ModifyKind::Any), "s.ron");
                if tx.send(Ok(e)).is_err() {
                    break;
                }
                std::thread::sleep(Duration::from_millis(5));
            }
        });
        let start = Instant::now();
        let t = next_batch(
            &rx,
            OsStr::new("s.ron"),
            Duration::from_millis(50),
            Duration::from_millis(200),
        );
        let took = start.elapsed();
        stop.store(true, std::sync::atomic::Ordering::Relaxed);
        feeder.join().unwrap();
        assert!(t.is_some());
        assert!(took < Duration::from_secs(2), "{took:?}");
    }
}
