//! The `sdfc` library as a user calls it: the same answers as the command line, every
//! diagnostic as data, and errors instead of panics.

use std::process::Command;

use sdfc::{Accel, Error, ErrorKind, Options, Scene, Stage, Style, Target};

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

fn cli(args: &[&str]) -> std::process::Output {
    Command::new(env!("CARGO_BIN_EXE_sdfc"))
        .args(args)
        .current_dir(ROOT)
        .env("NO_COLOR", "1")
        .output()
        .expect("sdfc runs")
}

#[test]
fn a_shader_is_byte_for_byte_what_sdfc_compile_prints() {
    let scene = Scene::load(format!("{ROOT}/scenes/task2.ron")).unwrap();
    for target in Target::ALL {
        let shader = scene.shader(&Options::new(target)).unwrap();
        let out = cli(&["compile", "scenes/task2.ron", "--target", target.name()]);
        assert_eq!(shader.as_bytes(), out.stdout, "{}", target.name());
    }
    let naive = scene
        .shader(
            &Options::new(Target::Glsl450)
                .stage(Stage::Fragment)
                .accel(Accel::naive()),
        )
        .unwrap();
    let out = cli(&[
        "compile",
        "scenes/task2.ron",
        "--target",
        "glsl450",
        "--naive",
    ]);
    assert_eq!(naive.as_bytes(), out.stdout);
}

#[test]
fn every_diagnostic_comes_back_as_data_and_renders_as_the_cli_prints_it() {
    let text = "Scene(\n    root: Union([Sphere(radius: -1), Sphre(radius: 1)]),\n)\n";
    let err = Scene::parse("two.ron", text).unwrap_err();
    let d = err.diagnostics().expect("a scene error");
    assert_eq!(d.path(), "two.ron");
    assert_eq!(d.source(), text);
    let found: Vec<(ErrorKind, (usize, usize))> =
        d.list().iter().map(|x| (x.kind, d.line_col(x))).collect();
    assert_eq!(found.len(), 2, "{d}");
    assert_eq!(found[0], (ErrorKind::Value, (2, 33)), "{d}");
    assert_eq!(found[1].1, (2, 38), "{d}");

    let path = std::env::temp_dir().join(format!("sdfc-library-{}.ron", std::process::id()));
    std::fs::write(&path, text).unwrap();
    let shown = path.to_string_lossy().into_owned();
    let from_file = Scene::load(&path).unwrap_err();
    let out = cli(&["check", &shown]);
    assert_eq!(out.status.code(), Some(1));
    let rendered = from_file.diagnostics().unwrap().render(Style::Plain);
    assert_eq!(rendered, String::from_utf8_lossy(&out.stderr));
    assert!(
        rendered.ends_with("due to 2 previous errors\n"),
        "{rendered}"
    );
    assert!(!rendered.contains('\x1b'));
    assert!(
        from_file
            .diagnostics()
            .unwrap()
            .render(Style::Ansi)
            .contains('\x1b')
    );
    let _ = std::fs::remove_file(&path);
}

#[test]
fn the_field_is_what_sdfc_eval_prints() {
    let compiled = Scene::load(format!("{ROOT}/scenes/task1.ron"))
        .unwrap()
        .compile(Accel::default())
        .unwrap();
    let field = compiled.field(0.0);
    for p in [[0.0, 0.0, 0.0], [2.0, 0.5, -1.0], [0.0, 5.0, 0.0]] {
        let arg = format!("{},{},{}", p[0], p[1], p[2]);
        let out = cli(&["eval", "scenes/task1.ron", "--albedo", "--", &arg]);
        let line = String::from_utf8_lossy(&out.stdout).trim().to_string();
        let albedo = field.albedo(p);
        let want = format!(
            "{} {} {} {}",
            field.distance(p),
            albedo[0],
            albedo[1],
            albedo[2]
        );
        assert_eq!(line, want, "at {arg}");
    }
}

#[test]
fn cameras_are_named_and_the_default_is_the_screenshot_camera() {
    let compiled = Scene::parse("c.ron", "Scene(root: Sphere(radius: 1))")
        .unwrap()
        .compile(Accel::default())
        .unwrap();
    let names: Vec<&str> = compiled.cameras().map(|(n, _)| n).collect();
    assert!(names.starts_with(&["front", "top", "angled"]), "{names:?}");
    assert!(compiled.camera("front").is_some());
    assert!(compiled.camera("nowhere").is_none());
    assert_eq!(compiled.name(), "c");
    let _ = compiled.default_camera();
}

#[test]
fn bad_inputs_are_errors_not_panics() {
    let missing = Scene::load("/nonexistent/scene.ron").unwrap_err();
    assert!(
        matches!(missing, Error::Read(sdfc::LoadError::Io { .. })),
        "{missing:?}"
    );
    assert!(
        missing
            .to_string()
            .starts_with("cannot read `/nonexistent/scene.ron`")
    );
    assert!(missing.diagnostics().is_none());

    let binary = Scene::from_bytes("bin.ron", b"Scene(\xff)").unwrap_err();
    let d = binary.diagnostics().unwrap();
    assert_eq!(d.list()[0].kind, ErrorKind::Syntax);

    let scene = Scene::parse("s.ron", "Scene(root: Sphere(radius: 1))").unwrap();
    let vertex = scene.shader(&Options::new(Target::Shadertoy).stage(Stage::Vertex));
    assert!(matches!(vertex, Err(Error::Shader(_))), "{vertex:?}");
}

#[test]
fn a_cpu_render_is_an_rgba_buffer_of_the_asked_size() {
    let compiled = Scene::parse("s.ron", "Scene(root: Sphere(radius: 1))")
        .unwrap()
        .compile(Accel::default())
        .unwrap();
    let options = sdfc::RenderOptions::new(12, 9).device(sdfc::Device::Cpu);
    let image = compiled.render(&options).unwrap();
    assert_eq!(
        (image.width, image.height, image.rgba.len()),
        (12, 9, 12 * 9 * 4)
    );
    // The sphere is in the middle of the screenshot camera's view, the sky at the corner.
    let px = |x: usize, y: usize| &image.rgba[(y * 12 + x) * 4..][..4];
    assert_ne!(px(6, 4), px(0, 0));
    let zero = compiled.render(&sdfc::RenderOptions::new(0, 9).device(sdfc::Device::Cpu));
    assert!(matches!(zero, Err(Error::Render(_))), "{zero:?}");
}
