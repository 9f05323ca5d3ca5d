//! The playground in a real browser: the site built by the README's command (web/build.sh),
//! served on 127.0.0.1, opened in Debian's chromium with software WebGL2 (SwiftShader) and
//! driven through playwright-core by web/e2e/browser.mjs. The pictures it captures must match
//! the CPU renderer's within the GPU/CPU tolerance.

mod support;

use std::path::PathBuf;
use std::process::Command;
use std::sync::LazyLock;

use sdfc_render::compare::compare;
use support::tools;

const WIDTH: u32 = 160;
const HEIGHT: u32 = 120;
const TASKS: [&str; 6] = ["task1", "task2", "task3", "task4", "task5", "task6"];
/// The scene the editing test opens through a `#ron=` link.
const BASE: &str = "Scene(\n    root: Sphere(radius: 1),\n)\n";
/// What is typed at the end of line 2: a stray bracket, a syntax error.
const TYPED: (usize, &str) = (2, ")");
/// The fix, pasted over everything: a different picture.
const FIXED: &str =
    "Scene(\n    root: Translate(by: (0.5, 0, 0), child: Sphere(radius: 1.5)),\n)\n";

/// One browser session's captures, shared by the tests below (a session takes seconds).
struct Session {
    out: PathBuf,
    results: serde_json::Value,
}

static SESSION: LazyLock<Option<Result<Session, String>>> = LazyLock::new(|| {
    let missing = tools::missing();
    if !missing.is_empty() {
        tools::skip_without_browser(&missing, "the browser test");
        return None;
    }
    Some(run_session())
});

fn run_session() -> Result<Session, String> {
    let work = PathBuf::from(env!("CARGO_TARGET_TMPDIR")).join("browser");
    let (site, out) = (work.join("dist"), work.join("out"));
    let _ = std::fs::remove_dir_all(&work);
    std::fs::create_dir_all(&out).map_err(|e| e.to_string())?;
    tools::build_site(&site)?;
    let plan = serde_json::json!({
        "url": support::serve::serve(site),
        "chromium": tools::CHROMIUM,
        "width": WIDTH,
        "height": HEIGHT,
        "tasks": TASKS,
        "renderers": ["webgl2"],
        "base": BASE,
        "typed": { "line": TYPED.0, "text": TYPED.1 },
        "fixed": FIXED,
    });
    let plan_path = work.join("plan.json");
    std::fs::write(&plan_path, plan.to_string()).map_err(|e| e.to_string())?;
    let run = Command::new("node")
        .arg(tools::root().join("web/e2e/browser.mjs"))
        .args([&plan_path, &out])
        .output()
        .map_err(|e| format!("cannot run node: {e}"))?;
    let results = std::fs::read_to_string(out.join("results.json")).unwrap_or_default();
    if !run.status.success() {
        return Err(format!(
            "web/e2e/browser.mjs failed:\n{}\n{results}",
            String::from_utf8_lossy(&run.stderr)
        ));
    }
    let results: serde_json::Value = serde_json::from_str(&results).map_err(|e| e.to_string())?;
    eprintln!("browser figures (ms): {}", results["tasks"]);
    Ok(Session { out, results })
}

/// The session, or `None` where the skip rule let the test skip.
fn session() -> Option<&'static Session> {
    match &*SESSION {
        None => None,
        Some(Ok(s)) => Some(s),
        Some(Err(e)) => panic!("{e}"),
    }
}

fn compiled(text: &str) -> sdfc::Compiled {
    sdfc::Scene::parse("scene.ron", text)
        .and_then(|s| s.compile(sdfc::Accel::default()))
        .unwrap_or_else(|e| panic!("{e}"))
}

/// The CPU renderer's picture of `text` at the test size and time 0, from `camera` (else the
/// scene's screenshot camera).
fn cpu_render(text: &str, camera: Option<sdfc::Camera>) -> Vec<u8> {
    let compiled = compiled(text);
    let options = sdfc::RenderOptions::new(WIDTH, HEIGHT).device(sdfc::Device::Cpu);
    let options = options.camera(camera.unwrap_or(compiled.default_camera()));
    compiled.render(&options).unwrap().rgba
}

/// The browser's capture called `name`, as RGBA8.
fn captured(session: &Session, name: &str) -> Vec<u8> {
    let path = session.out.join(format!("{name}.png"));
    let (w, h, rgba) = sdfc_render::png::read(path.to_str().unwrap()).unwrap();
    assert_eq!((w, h), (WIDTH, HEIGHT), "{name}.png is {w}x{h}");
    rgba
}

/// The capture `name` matches the CPU renderer's picture of `text` (from `camera`, else the
/// scene's screenshot camera).
fn check_matches_cpu(session: &Session, name: &str, text: &str, camera: Option<sdfc::Camera>) {
    let difference = compare(&captured(session, name), &cpu_render(text, camera));
    assert!(
        difference.within_tolerance(),
        "{name}: the browser's picture differs from the CPU renderer's: {difference:?} ({})",
        session.out.display()
    );
}

fn text(value: &serde_json::Value) -> &str {
    value
        .as_str()
        .unwrap_or_else(|| panic!("not text: {value}"))
}

fn scene_text(task: &str) -> String {
    let path = tools::root().join(format!("scenes/{task}.ron"));
    std::fs::read_to_string(&path).unwrap()
}

/// Every task example, embedded and drawn by `renderer`, matches the CPU renderer.
fn check_tasks(renderer: &str, kind: &str) {
    let Some(session) = session() else { return };
    for task in TASKS {
        let name = format!("{task}-{renderer}");
        assert_eq!(session.results["renderers"][&name], kind, "{name}");
        check_matches_cpu(session, &name, &scene_text(task), None);
    }
}

#[test]
fn each_task_example_embedded_in_webgl2_matches_the_cpu_renderer() {
    check_tasks("webgl2", "WebGL2");
}

#[test]
fn a_typed_syntax_error_is_listed_at_its_line_and_column_while_the_picture_stays() {
    let Some(session) = session() else { return };
    let edit = &session.results["edit"];
    let broken = text(&edit["broken_text"]);
    let (line, typed) = TYPED;
    let mut expected_text: Vec<String> = BASE.lines().map(String::from).collect();
    expected_text[line - 1].push_str(typed);
    assert_eq!(broken.lines().collect::<Vec<_>>(), expected_text);

    // The same diagnostics as the command line, at the same LINE:COLUMN.
    let error = sdfc::Scene::parse("shared.ron", broken).unwrap_err();
    let diagnostics = error.diagnostics().unwrap();
    let listed = edit["errors"].as_array().unwrap();
    assert_eq!(listed.len(), diagnostics.list().len(), "{listed:?}");
    for (entry, d) in listed.iter().zip(diagnostics.list()) {
        let (line, column) = diagnostics.line_col(d);
        let head = format!("shared.ron:{line}:{column}: {}", d.message);
        assert!(text(entry).starts_with(&head), "{entry} is not {head}");
    }
    assert_eq!(edit["marks"], 1, "one underline in the editor");

    check_matches_cpu(session, "before", BASE, None);
    assert_eq!(
        captured(session, "during"),
        captured(session, "before"),
        "the last good picture stays while the text is broken"
    );
}

#[test]
fn fixing_the_error_redraws_the_picture() {
    let Some(session) = session() else { return };
    let edit = &session.results["edit"];
    assert_eq!(text(&edit["fixed_text"]), FIXED);
    assert_eq!(edit["errors_after_fix"], 0, "the error list is emptied");
    // The camera stays while editing (as in the native preview): the first scene's.
    let camera = compiled(BASE).default_camera();
    check_matches_cpu(session, "fixed", FIXED, Some(camera));
    let moved = compare(&captured(session, "fixed"), &captured(session, "before"));
    assert!(!moved.within_tolerance(), "the picture changed: {moved:?}");
}

#[test]
fn a_shared_link_reproduces_the_scene() {
    let Some(session) = session() else { return };
    assert_eq!(text(&session.results["share"]["text"]), FIXED);
    check_matches_cpu(session, "shared", FIXED, None);
    check_matches_cpu(session, "ron", FIXED, None);
}

#[test]
fn the_page_logs_no_errors() {
    let Some(session) = session() else { return };
    assert_eq!(session.results["console"], serde_json::json!([]));
}
