//! End to end: the built `sdfc preview` in a real window under Xvfb (on lavapipe when there is
//! no GPU), driven with xdotool: screenshots, hot reload of good and broken saves, the step
//! view and a clean exit. Every wait has a deadline and every child is killed on failure.

use std::io::{BufRead, BufReader, Read};
use std::path::{Path, PathBuf};
use std::process::{Child, Command, ExitStatus, Stdio};
use std::sync::{Arc, Mutex, OnceLock};
use std::time::{Duration, Instant};

/// Window size: small, so software rendering keeps up.
const W: u32 = 320;
const H: u32 = 240;
/// Generous for a loaded 2-core CI machine rendering in software.
const LONG: Duration = Duration::from_secs(90);

fn repo() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("../..")
}

/// Whether a program is on PATH.
fn on_path(program: &str) -> bool {
    std::env::var_os("PATH")
        .is_some_and(|paths| std::env::split_paths(&paths).any(|d| d.join(program).is_file()))
}

fn in_ci() -> bool {
    std::env::var("CI").is_ok_and(|v| !v.is_empty() && v != "false" && v != "0")
}

/// Waits for `child` for at most `limit`, killing it when it runs over.
fn wait_with_deadline(child: &mut Child, limit: Duration) -> Option<ExitStatus> {
    let end = Instant::now() + limit;
    loop {
        match child.try_wait() {
            Ok(Some(status)) => return Some(status),
            Ok(None) if Instant::now() < end => std::thread::sleep(Duration::from_millis(20)),
            _ => {
                let _ = child.kill();
                let _ = child.wait();
                return None;
            }
        }
    }
}

/// Runs a short command with a deadline; its stdout, or a panic naming what went wrong.
fn run(cmd: &mut Command, limit: Duration) -> String {
    let what = format!("{cmd:?}");
    let mut child = cmd
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .unwrap_or_else(|e| panic!("cannot run {what}: {e}"));
    // Read the pipes on threads so a chatty child cannot block on a full pipe.
    let mut out = child.stdout.take().expect("piped stdout");
    let mut err = child.stderr.take().expect("piped stderr");
    let out_t = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = out.read_to_string(&mut s);
        s
    });
    let err_t = std::thread::spawn(move || {
        let mut s = String::new();
        let _ = err.read_to_string(&mut s);
        s
    });
    let status = wait_with_deadline(&mut child, limit);
    let stdout = out_t.join().unwrap_or_default();
    let stderr = err_t.join().unwrap_or_default();
    match status {
        Some(s) if s.success() => stdout,
        Some(s) => panic!("{what} failed with {s}:\n{stdout}\n{stderr}"),
        None => panic!("{what} ran past {limit:?}:\n{stdout}\n{stderr}"),
    }
}

/// The `sdfc` binary next to this test's executable, built (or brought up to date) first:
/// `cargo test -p sdfc-preview` alone does not build another crate's binary.
fn sdfc() -> PathBuf {
    static BIN: OnceLock<PathBuf> = OnceLock::new();
    BIN.get_or_init(|| {
        let exe = std::env::current_exe().expect("the test's own path");
        // target/<profile>/deps/window-<hash>
        let profile_dir = exe
            .parent()
            .and_then(Path::parent)
            .expect("the test runs from target/<profile>/deps")
            .to_path_buf();
        let bin = profile_dir.join(format!("sdfc{}", std::env::consts::EXE_SUFFIX));
        let profile = match profile_dir.file_name().and_then(|n| n.to_str()) {
            Some("debug") | None => "dev".to_string(),
            Some(other) => other.to_string(),
        };
        let target_dir = profile_dir.parent().expect("target dir").to_path_buf();
        let cargo = std::env::var_os("CARGO").unwrap_or_else(|| "cargo".into());
        let mut build = Command::new(cargo);
        build
            .args(["build", "--quiet", "-p", "sdfc", "--profile", &profile])
            .arg("--manifest-path")
            .arg(repo().join("Cargo.toml"))
            .arg("--target-dir")
            .arg(&target_dir);
        run(&mut build, Duration::from_secs(1500));
        assert!(bin.is_file(), "cargo built no {}", bin.display());
        bin
    })
    .clone()
}

/// A child process whose output is collected on threads and which is killed when dropped.
struct Proc {
    child: Child,
    stdout: Arc<Mutex<String>>,
    stderr: Arc<Mutex<String>>,
    readers: Vec<std::thread::JoinHandle<()>>,
}

fn collect(pipe: impl Read + Send + 'static) -> (Arc<Mutex<String>>, std::thread::JoinHandle<()>) {
    let text = Arc::new(Mutex::new(String::new()));
    let t = text.clone();
    let reader = std::thread::spawn(move || {
        for line in BufReader::new(pipe).lines() {
            let Ok(line) = line else { break };
            if let Ok(mut s) = t.lock() {
                s.push_str(&line);
                s.push('\n');
            }
        }
    });
    (text, reader)
}

impl Proc {
    fn spawn(cmd: &mut Command) -> Proc {
        let mut child = cmd
            .stdin(Stdio::null())
            .stdout(Stdio::piped())
            .stderr(Stdio::piped())
            .spawn()
            .unwrap_or_else(|e| panic!("cannot start {cmd:?}: {e}"));
        let (stdout, out) = collect(child.stdout.take().expect("piped stdout"));
        let (stderr, err) = collect(child.stderr.take().expect("piped stderr"));
        Proc {
            child,
            stdout,
            stderr,
            readers: vec![out, err],
        }
    }

    /// Waits for the exit (killing the child past `limit`) and for the last of its output.
    fn finish(&mut self, limit: Duration) -> Option<ExitStatus> {
        let status = wait_with_deadline(&mut self.child, limit);
        // The pipes close with the process, which ends the readers.
        for r in self.readers.drain(..) {
            let _ = r.join();
        }
        status
    }

    fn stdout(&self) -> String {
        self.stdout.lock().map(|s| s.clone()).unwrap_or_default()
    }

    fn stderr(&self) -> String {
        self.stderr.lock().map(|s| s.clone()).unwrap_or_default()
    }

    fn alive(&mut self) -> bool {
        matches!(self.child.try_wait(), Ok(None))
    }
}

impl Drop for Proc {
    fn drop(&mut self) {
        let _ = self.child.kill();
        let _ = self.child.wait();
    }
}

/// Polls `done` until it holds or `limit` passes; panics with `what` and the log otherwise.
fn wait_until(what: &str, limit: Duration, p: &mut Proc, mut done: impl FnMut(&mut Proc) -> bool) {
    let end = Instant::now() + limit;
    while !done(p) {
        if Instant::now() > end || !p.alive() {
            panic!(
                "gave up waiting for {what} (alive: {})\n--- stdout\n{}\n--- stderr\n{}",
                p.alive(),
                p.stdout(),
                p.stderr()
            );
        }
        std::thread::sleep(Duration::from_millis(25));
    }
}

/// A private X server on a free display number, stopped when dropped.
struct Xvfb {
    proc: Proc,
    display: String,
}

impl Xvfb {
    fn start() -> Xvfb {
        // -displayfd makes the server pick a free display itself and print its number, so
        // parallel test runs and a developer's own X servers never collide.
        let mut cmd = Command::new("Xvfb");
        cmd.args([
            "-displayfd",
            "1",
            "-screen",
            "0",
            "1280x1024x24",
            "-nolisten",
            "tcp",
        ]);
        let mut proc = Proc::spawn(&mut cmd);
        let mut number = String::new();
        wait_until(
            "Xvfb to report its display",
            Duration::from_secs(30),
            &mut proc,
            |p| {
                number = p.stdout().trim().to_string();
                !number.is_empty() && p.stdout().ends_with('\n')
            },
        );
        Xvfb {
            proc,
            display: format!(":{number}"),
        }
    }
}

fn xdotool(display: &str, args: &[&str]) -> String {
    run(
        Command::new("xdotool").args(args).env("DISPLAY", display),
        Duration::from_secs(60),
    )
}

/// Reads a PNG as (width, height, rgba).
fn png(path: &Path) -> (u32, u32, Vec<u8>) {
    sdfc_render::png::read(&path.to_string_lossy()).unwrap_or_else(|e| panic!("{e}"))
}

fn pixel(img: &(u32, u32, Vec<u8>), x: u32, y: u32) -> [u8; 3] {
    let i = ((y * img.0 + x) * 4) as usize;
    [img.2[i], img.2[i + 1], img.2[i + 2]]
}

/// The preview under test, with its window.
struct Preview {
    proc: Proc,
    display: String,
    window: String,
    dir: PathBuf,
    shots: usize,
}

impl Preview {
    fn title(&self) -> String {
        xdotool(&self.display, &["getwindowname", &self.window])
    }

    /// Waits until the window title satisfies `ok` (titles change asynchronously).
    fn wait_title(&mut self, what: &str, ok: impl Fn(&str) -> bool) -> String {
        let mut last = String::new();
        let (display, window) = (self.display.clone(), self.window.clone());
        wait_until(&format!("a title {what}"), LONG, &mut self.proc, |_| {
            last = xdotool(&display, &["getwindowname", &window]);
            ok(&last)
        });
        last
    }

    fn key(&self, key: &str) {
        // Keys reach the window that has the focus; there is no window manager to give it.
        xdotool(&self.display, &["windowfocus", "--sync", &self.window]);
        xdotool(&self.display, &["key", "--window", &self.window, key]);
    }

    /// Moves, clicks or scrolls the pointer through XTEST, as a real mouse would (winit reads
    /// the pointer through XInput2, which ignores events sent to a window directly).
    fn pointer(&self, args: &[&str]) {
        xdotool(&self.display, args);
    }

    /// Presses S and returns the screenshot it saved.
    fn screenshot(&mut self) -> (u32, u32, Vec<u8>) {
        self.key("s");
        self.shots += 1;
        let n = self.shots;
        let name = format!("task1-{n:03}.png");
        let line = format!("saved {name}\n");
        wait_until(&format!("screenshot {name}"), LONG, &mut self.proc, |p| {
            p.stdout().contains(&line)
        });
        let img = png(&self.dir.join(&name));
        assert_eq!((img.0, img.1), (W, H), "{name} is the window's size");
        img
    }

    /// Writes the scene and waits for the reload's log line (`ok` or `failed`).
    fn save(&mut self, text: &str, outcome: &str, how: Save) {
        let before = self.proc.stderr().matches("] reload ").count();
        let path = self.dir.join("task1.ron");
        match how {
            Save::InPlace => std::fs::write(&path, text).expect("write the scene"),
            Save::Twice => {
                // Truncate and write in two steps, as some editors do.
                std::fs::write(&path, "").expect("truncate the scene");
                let (a, b) = text.split_at(text.len() / 2);
                std::fs::write(&path, a).expect("write half the scene");
                let mut f = std::fs::OpenOptions::new()
                    .append(true)
                    .open(&path)
                    .expect("reopen the scene");
                std::io::Write::write_all(&mut f, b.as_bytes()).expect("write the rest");
            }
            Save::Rename => {
                // Write a temporary file and rename it over the scene, as vim and most IDEs do.
                let tmp = self.dir.join(".task1.ron.tmp");
                std::fs::write(&tmp, text).expect("write the temporary file");
                std::fs::rename(&tmp, &path).expect("rename over the scene");
            }
        }
        let want = format!(" {outcome}");
        wait_until(
            &format!("a reload that is {outcome}"),
            LONG,
            &mut self.proc,
            |p| {
                let log = p.stderr();
                log.lines()
                    .filter(|l| l.contains("] reload "))
                    .skip(before)
                    .any(|l| l.contains(&want))
            },
        );
    }
}

#[derive(Clone, Copy)]
enum Save {
    InPlace,
    Twice,
    Rename,
}

fn with_background(scene: &str, rgb: &str) -> String {
    let anchor = "render: (max_steps: 800),";
    assert!(scene.contains(anchor), "task1.ron changed shape");
    scene.replace(anchor, &format!("background: Color({rgb}),\n    {anchor}"))
}

fn is_red(p: [u8; 3]) -> bool {
    p[0] > 200 && p[1] < 40 && p[2] < 40
}

fn is_green(p: [u8; 3]) -> bool {
    p[1] > 200 && p[0] < 40 && p[2] < 40
}

#[test]
fn preview_screenshots_reloads_survives_bad_saves_and_quits_cleanly() {
    for tool in ["Xvfb", "xdotool"] {
        if !on_path(tool) {
            if in_ci() || tool == "xdotool" {
                panic!("`{tool}` is not installed (Debian: apt-get install xvfb xdotool)");
            }
            eprintln!("skipped: `Xvfb` is not on PATH (Debian: apt-get install xvfb xdotool)");
            return;
        }
    }
    let sdfc = sdfc();
    let x = Xvfb::start();
    let tmp = tempfile::tempdir().expect("temporary directory");
    let dir = tmp.path().to_path_buf();
    let original =
        std::fs::read_to_string(repo().join("scenes/task1.ron")).expect("read scenes/task1.ron");
    let scene = dir.join("task1.ron");

    // A scene that is broken at start-up is reported and the preview does not open.
    std::fs::write(&scene, "Scene(\n    root: Sphre(radius: 1),\n)\n").expect("write");
    let mut broken = Proc::spawn(
        Command::new(&sdfc)
            .args(["preview", "task1.ron"])
            .current_dir(&dir)
            .env("DISPLAY", &x.display)
            .env_remove("WAYLAND_DISPLAY")
            .env("NO_COLOR", "1"),
    );
    let status = broken.finish(LONG).expect("a broken start exits");
    assert_eq!(status.code(), Some(1), "{}", broken.stderr());
    assert!(
        broken
            .stderr()
            .contains("task1.ron:2:11: unknown name `Sphre`"),
        "{}",
        broken.stderr()
    );

    std::fs::write(&scene, &original).expect("write the scene");
    let proc = Proc::spawn(
        Command::new(&sdfc)
            .args([
                "preview",
                "task1.ron",
                "--width",
                &W.to_string(),
                "--height",
                &H.to_string(),
            ])
            .current_dir(&dir)
            .env("DISPLAY", &x.display)
            .env_remove("WAYLAND_DISPLAY")
            .env("NO_COLOR", "1")
            .env("SDFC_PREVIEW_LOG", "1"),
    );
    let found = run(
        Command::new("xdotool")
            .args(["search", "--sync", "--name", "sdfc preview"])
            .env("DISPLAY", &x.display),
        LONG,
    );
    let window = found
        .lines()
        .next()
        .expect("a window id")
        .trim()
        .to_string();
    let mut pv = Preview {
        proc,
        display: x.display.clone(),
        window,
        dir: dir.clone(),
        shots: 0,
    };
    assert!(
        pv.title().starts_with("Task 1: a unit cube - "),
        "{}",
        pv.title()
    );

    // 1. The first picture is the scene's screenshot camera: the same as `sdfc render`.
    let first = pv.screenshot();
    let reference = dir.join("reference.png");
    run(
        Command::new(&sdfc)
            .args([
                "render",
                "task1.ron",
                "-o",
                "reference.png",
                "--width",
                &W.to_string(),
            ])
            .args(["--height", &H.to_string(), "--device", "gpu"])
            .current_dir(&dir),
        LONG,
    );
    let reference = png(&reference);
    let worst = first
        .2
        .iter()
        .zip(&reference.2)
        .map(|(a, b)| a.abs_diff(*b))
        .max()
        .unwrap_or(255);
    assert!(
        worst <= 2,
        "preview and `sdfc render` differ by up to {worst}"
    );
    let centre = pixel(&first, W / 2, H / 2);
    let corner = pixel(&first, 2, 2);
    assert!(
        centre[0].abs_diff(centre[2]) < 8,
        "a grey cube in the middle: {centre:?}"
    );
    assert!(corner[2] > corner[0], "blue sky in the corner: {corner:?}");

    // 2. A good save (written in two steps) is picked up: the background turns red.
    pv.save(&with_background(&original, "(1, 0, 0)"), "ok", Save::Twice);
    let red = pv.screenshot();
    assert!(is_red(pixel(&red, 2, 2)), "{:?}", pixel(&red, 2, 2));
    let cube = pixel(&red, W / 2, H / 2);
    assert!(cube[0].abs_diff(cube[2]) < 8, "still a grey cube: {cube:?}");

    // 3. The camera: `1` is the front view (a square silhouette, symmetric both ways), the
    // wheel zooms in, a left drag orbits, and `3` is the angled view the window started in.
    pv.key("1");
    let front = pv.screenshot();
    let cube = |img: &(u32, u32, Vec<u8>), x: u32, y: u32| !is_red(pixel(img, x, y));
    let mut asymmetric = 0;
    for y in 0..H {
        for x in 0..W {
            let c = cube(&front, x, y);
            asymmetric += usize::from(c != cube(&front, W - 1 - x, y));
            asymmetric += usize::from(c != cube(&front, x, H - 1 - y));
        }
    }
    assert!(
        asymmetric < (W * H / 100) as usize,
        "front view asymmetric at {asymmetric} px"
    );
    let area = |img: &(u32, u32, Vec<u8>)| {
        img.2
            .chunks_exact(4)
            .filter(|p| !is_red([p[0], p[1], p[2]]))
            .count()
    };
    pv.pointer(&["mousemove", "--window", &pv.window, "160", "120"]);
    for _ in 0..3 {
        pv.pointer(&["click", "4"]);
    }
    let zoomed = pv.screenshot();
    assert!(area(&zoomed) > area(&front) * 11 / 10, "the wheel zooms in");
    pv.pointer(&[
        "mousemove",
        "--window",
        &pv.window,
        "100",
        "120",
        "mousedown",
        "1",
    ]);
    pv.pointer(&["mousemove", "--window", &pv.window, "140", "120"]);
    pv.pointer(&[
        "mousemove",
        "--window",
        &pv.window,
        "180",
        "120",
        "mouseup",
        "1",
    ]);
    let turned = pv.screenshot();
    assert_ne!(turned.2, zoomed.2, "a left drag turns the view");
    pv.key("3");
    let angled = pv.screenshot();
    let worst = angled
        .2
        .iter()
        .zip(&red.2)
        .map(|(a, b)| a.abs_diff(*b))
        .max();
    assert!(
        worst <= Some(2),
        "`3` returns to the start view (off by {worst:?})"
    );

    // 4. A broken save: the window lives on, the terminal names line:column, the title says
    // stale, and the picture is still the last good one.
    pv.save(
        "Scene(\n    root: Sphre(radius: 1),\n)\n",
        "failed",
        Save::InPlace,
    );
    assert!(pv.proc.alive());
    let log = pv.proc.stderr();
    assert!(
        log.contains("error: task1.ron:2:11: unknown name `Sphre`"),
        "{log}"
    );
    assert!(log.contains("help: did you mean `Sphere`?"), "{log}");
    pv.wait_title("saying STALE", |t| {
        t.contains("STALE: 2:11: unknown name `Sphre`")
    });
    let stale = pv.screenshot();
    assert_eq!(stale.2, angled.2, "the last good picture stays");
    // An empty file (an editor's save in progress) is just another failed reload.
    pv.save("", "failed", Save::InPlace);
    assert!(pv.proc.alive());

    // 5. Fixing the file (saved by rename) recovers: green background, no longer stale.
    pv.save(&with_background(&original, "(0, 1, 0)"), "ok", Save::Rename);
    pv.wait_title("without STALE", |t| !t.contains("STALE"));
    let green = pv.screenshot();
    assert!(is_green(pixel(&green, 2, 2)), "{:?}", pixel(&green, 2, 2));

    // 6. R: the step view, in grey.
    pv.key("r");
    let steps = pv.screenshot();
    assert!(
        steps
            .2
            .chunks_exact(4)
            .all(|p| p[0] == p[1] && p[1] == p[2]),
        "the step view is greyscale"
    );
    assert_ne!(steps.2, green.2);
    pv.wait_title("saying step count", |t| t.contains("step count"));

    // 7. Esc quits with status 0.
    pv.key("Escape");
    let status = pv.proc.finish(LONG).expect("Esc ends the preview");
    assert!(status.success(), "{status}\n{}", pv.proc.stderr());

    // The latency of the reloads, for the record (`cargo test -- --nocapture`).
    for line in pv.proc.stderr().lines().filter(|l| l.contains("] reload ")) {
        eprintln!("{line}");
    }
    drop(x.proc);
}

#[test]
fn preview_without_a_display_exits_1_and_suggests_render() {
    let sdfc = sdfc();
    let mut p = Proc::spawn(
        Command::new(&sdfc)
            .args(["preview"])
            .arg(repo().join("scenes/task1.ron"))
            .env_remove("DISPLAY")
            .env_remove("WAYLAND_DISPLAY"),
    );
    let status = p.finish(LONG).expect("exits by itself");
    assert_eq!(status.code(), Some(1), "{}", p.stderr());
    let err = p.stderr();
    assert!(err.contains("error: cannot open a window"), "{err}");
    assert!(err.contains("sdfc render"), "{err}");
    assert!(!err.contains("panicked"), "{err}");
}
