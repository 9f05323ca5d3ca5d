//! What the page gets from the compiler: the command line's diagnostics, positioned for the
//! editor, and the library's shaders, cameras and field values.

use sdfc_web::playground::{self, CameraInfo};

/// `text` (named `scene.ron`) fails with exactly these `(headline, from, to)` problems.
fn check(text: &str, expected: &[(&str, usize, usize)]) {
    let report = playground::check("scene.ron", text).expect("the scene has problems");
    let got: Vec<_> = report
        .problems
        .iter()
        .map(|p| (p.headline.as_str(), p.from, p.to))
        .collect();
    assert_eq!(got, expected, "for {text:?}");
    for p in &report.problems {
        assert_eq!(
            p.headline,
            format!("scene.ron:{}:{}: {}", p.line, p.column, p.message)
        );
    }
    // The whole text is what `sdfc check` prints (the library's rendering of the CLI's).
    let cli = sdfc::Scene::parse("scene.ron", text).unwrap_err();
    assert_eq!(
        report.text,
        cli.diagnostics().unwrap().render(sdfc::Style::Plain)
    );
}

#[test]
fn diagnostics_carry_the_clis_line_column_and_an_editor_range() {
    check(
        "Scene(root: Sphre(radius: 1))",
        &[("scene.ron:1:13: unknown name `Sphre`", 12, 17)],
    );
    check(
        "Scene(\n    root: Sphere(radius: 1),)\n)\n",
        &[(
            "scene.ron:3:1: unexpected `)` after the end of the scene",
            37,
            38,
        )],
    );
    check(
        "Scene(root: Sphere(radius: -1))",
        &[(
            "scene.ron:1:28: `radius` must be greater than 0, found -1",
            27,
            29,
        )],
    );
}

#[test]
fn editor_ranges_count_utf16_units_where_columns_count_characters() {
    // `é` is 2 bytes and 1 UTF-16 unit, `🦀` 4 bytes and 2 units: both 1 column.
    check(
        "Scene(name: \"é🦀\", root: Sphere(radius: -1))",
        &[(
            "scene.ron:1:40: `radius` must be greater than 0, found -1",
            40,
            42,
        )],
    );
}

#[test]
fn every_independent_error_is_reported_in_source_order() {
    let report = playground::check(
        "scene.ron",
        "Scene(root: Union([Sphere(radius: -1), Sphre(radius: 1)]))",
    )
    .unwrap();
    let lines: Vec<_> = report.problems.iter().map(|p| p.column).collect();
    assert_eq!(lines, [35, 40]);
    assert_eq!(
        report.problems[1].help.as_deref(),
        Some("did you mean `Sphere`?")
    );
    assert_eq!(report.problems[0].kind, "value");
    assert_eq!(report.problems[1].kind, "schema");
}

#[test]
fn a_good_scene_checks_clean() {
    assert_eq!(
        playground::check("scene.ron", "Scene(root: Sphere(radius: 1))"),
        None
    );
}

#[test]
fn every_target_prints_the_librarys_bytes() {
    let text = include_str!("../../../scenes/task2.ron");
    let compiled = playground::compile("task2.ron", text).unwrap();
    let library = sdfc::Scene::parse("task2.ron", text).unwrap();
    for target in sdfc::Target::ALL {
        let options = sdfc::Options::new(target);
        assert_eq!(
            compiled.shader(target.name(), "fragment").unwrap(),
            library.shader(&options).unwrap(),
            "{}",
            target.name()
        );
    }
    assert_eq!(
        compiled.shader("glsl300es", "vertex").unwrap(),
        library
            .shader(&sdfc::Options::new(sdfc::Target::Glsl300es).stage(sdfc::Stage::Vertex))
            .unwrap()
    );
}

#[test]
fn bad_target_and_stage_names_say_what_was_expected() {
    let compiled = playground::compile("s.ron", "Scene(root: Sphere(radius: 1))").unwrap();
    let check = |target: &str, stage: &str, expected: &str| {
        assert_eq!(compiled.shader(target, stage).unwrap_err(), expected);
    };
    check(
        "hlsl",
        "fragment",
        "unknown target `hlsl`: expected one of wgsl, glsl450, glsl330, glsl300es, shadertoy",
    );
    check(
        "wgsl",
        "compute",
        "unknown stage `compute`: expected `fragment` or `vertex`",
    );
    check(
        "shadertoy",
        "vertex",
        "Shadertoy has no vertex stage: compile the fragment shader and paste it alone",
    );
}

#[test]
fn cameras_are_the_presets_then_the_scenes_and_the_screenshot_one_is_named() {
    let text = "Scene(root: Sphere(radius: 1), cameras: {\"close\": (position: (0, 0, 3), \
                target: (0, 0, 0), fov: 90)}, camera: \"close\")";
    let compiled = playground::compile("s.ron", text).unwrap();
    let names: Vec<_> = compiled.cameras().into_iter().map(|c| c.name).collect();
    assert_eq!(names, ["front", "top", "angled", "close"]);
    assert_eq!(
        compiled.screenshot_camera(),
        CameraInfo {
            name: "close".into(),
            position: [0.0, 0.0, 3.0],
            target: [0.0, 0.0, 0.0],
            fov_y: 90f32.to_radians(),
        }
    );
}

#[test]
fn eval_gives_the_fields_distance_and_albedo() {
    let compiled = playground::compile(
        "s.ron",
        "Scene(root: Translate(by: (\"time\", 0, 0), child: Sphere(radius: 1)))",
    )
    .unwrap();
    assert_eq!(compiled.distance([3.0, 0.0, 0.0], 0.0), 2.0);
    assert_eq!(compiled.distance([3.0, 0.0, 0.0], 1.0), 1.0);
    let albedo = compiled.albedo([3.0, 0.0, 0.0], 0.0);
    assert!(albedo.iter().all(|c| (0.0..=1.0).contains(c)), "{albedo:?}");
}
