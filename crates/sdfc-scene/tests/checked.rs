//! What a checked scene answers for lowering: the numbering of materials and cameras, and
//! the definitions that names resolve to.

use sdfc_scene::{Checked, Spanned, check, parse_str};

fn checked(src: &str) -> Checked {
    parse_str(src).unwrap_or_else(|e| panic!("{src}: {e:?}"))
}

fn name(s: &str) -> Spanned<String> {
    Spanned::new(s.to_string(), Default::default())
}

#[test]
fn materials_are_numbered_default_first_then_in_file_order() {
    let c = checked(
        r#"Scene(root: Sphere(radius: 1), materials: {"red": (), "default": (ambient: 0.2), "blue": ()})"#,
    );
    let names: Vec<&str> = c.materials().into_iter().map(|(n, _)| n).collect();
    assert_eq!(names, ["default", "red", "blue"]);
    for (i, n) in names.iter().enumerate() {
        assert_eq!(c.material_index(&name(n)).unwrap(), i);
    }
    assert!(c.material_index(&name("green")).is_err());
    // The built-in default when the scene has none.
    let plain = checked("Scene(root: Sphere(radius: 1))");
    assert_eq!(plain.materials().len(), 1);
}

#[test]
fn cameras_are_the_presets_then_the_scene_s_own() {
    let c = checked(
        r#"Scene(root: Sphere(radius: 1), cameras: {"side": (position: (5, 0, 0)), "top": (position: (0, 9, 0))}, camera: "side")"#,
    );
    assert_eq!(c.camera_names(), ["front", "top", "angled", "side"]);
    assert_eq!(c.screenshot_camera().unwrap(), 3);
    let plain = checked("Scene(root: Sphere(radius: 1))");
    assert_eq!(
        plain.camera_names()[plain.screenshot_camera().unwrap()],
        "angled"
    );
}

#[test]
fn names_resolve_to_their_definitions() {
    let c = checked(r#"Scene(defs: {"ball": Sphere(radius: 1)}, root: Ref("ball"))"#);
    assert_eq!(
        c.definition(&name("ball")).unwrap().value.kind_name(),
        "Sphere"
    );
    let missing = c.definition(&name("bal")).unwrap_err();
    assert_eq!(missing.help.as_deref(), Some("did you mean `ball`?"));
    assert!(c.measured(&name("cube")).is_err());
}

#[test]
fn a_checked_scene_checks_again_unchanged() {
    let c = checked(r#"Scene(root: Torus(major: 2, minor: 0.5))"#);
    let again = check(c.clone().into_scene()).unwrap();
    assert_eq!(again, c);
}
