//! `sdfc mesh` as a user runs it: each format written and summarised, and every bad flag a
//! clear error with exit status 1 that writes nothing.

use std::path::PathBuf;
use std::process::{Command, Output};

fn sdfc(args: &[&str]) -> Output {
    Command::new(env!("CARGO_BIN_EXE_sdfc"))
        .args(args)
        .current_dir(concat!(env!("CARGO_MANIFEST_DIR"), "/../.."))
        .env("NO_COLOR", "1")
        .env("SDFC_PROGRESS_AFTER_MS", "0")
        .output()
        .expect("sdfc runs")
}

/// A fresh path in this test's scratch folder.
fn scratch(name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("sdfc-mesh-cli-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let path = dir.join(name);
    let _ = std::fs::remove_file(&path);
    path
}

/// `sdfc mesh SCENE -o NAME EXTRA...` succeeds, writes NAME and says it is closed.
fn check_ok(scene: &str, name: &str, extra: &[&str]) -> Vec<u8> {
    let out_path = scratch(name);
    let out = out_path.to_str().unwrap();
    let mut args = vec!["mesh", scene, "-o", out];
    args.extend_from_slice(extra);
    let run = sdfc(&args);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(0), "{args:?}: {err}");
    assert!(run.stdout.is_empty(), "{args:?} printed to stdout");
    for stage in [
        "meshing",
        "checking the topology",
        &format!("writing {out}"),
    ] {
        let line = format!("sdfc: {stage}...");
        assert!(err.contains(&line), "{args:?}: no {line:?} in {err}");
    }
    let summary = err.lines().last().unwrap_or_default();
    assert!(
        summary.starts_with(&format!("wrote {out}: ")),
        "{args:?}: {summary}"
    );
    assert!(
        summary.contains(" vertices, ") && summary.contains(" triangles "),
        "{summary}"
    );
    assert!(
        summary.ends_with("; closed and manifold"),
        "{args:?}: {summary}"
    );
    std::fs::read(&out_path).expect("the mesh was written")
}

/// `sdfc mesh ARGS...` fails with exit 1, says `needle` and writes nothing.
fn check_error(args: &[&str], needle: &str) {
    let out_path = scratch("refused.stl");
    let mut args = args.to_vec();
    let out = out_path.to_str().unwrap().to_string();
    if !args.contains(&"-o") {
        args.extend(["-o", &out]);
    }
    let run = sdfc(&args);
    let err = String::from_utf8_lossy(&run.stderr);
    assert_eq!(run.status.code(), Some(1), "{args:?}: {err}");
    assert!(err.contains(needle), "{args:?}: no {needle:?} in\n{err}");
    assert!(!err.contains("panicked"), "{err}");
    assert!(!out_path.exists(), "{args:?} wrote a file");
}

#[test]
fn every_format_is_written_from_its_extension() {
    let stl = check_ok("scenes/task2.ron", "task2.stl", &["--resolution", "48"]);
    let triangles = u32::from_le_bytes(stl[80..84].try_into().unwrap()) as usize;
    assert_eq!(stl.len(), 84 + 50 * triangles);
    let obj = check_ok("scenes/task1.ron", "task1.obj", &["--cell", "0.1"]);
    assert!(
        String::from_utf8(obj)
            .unwrap()
            .lines()
            .any(|l| l.starts_with("f "))
    );
    let ply = check_ok(
        "scenes/task4.ron",
        "torus.PLY",
        &["--def", "torus", "--resolution", "40"],
    );
    assert!(ply.starts_with(b"ply\nformat binary_little_endian 1.0\n"));
    let glb = check_ok(
        "scenes/appendix/rounded_box.ron",
        "box.glb",
        &["--resolution", "32"],
    );
    assert_eq!(&glb[..4], b"glTF");
}

#[test]
fn unbounded_scenes_mesh_inside_the_bounds_given_and_stay_closed() {
    // A torus over a ground plane, cut to a box: the plane becomes a closed slab.
    check_ok(
        "scenes/task5.ron",
        "task5.stl",
        &["--bounds", "-5,-2,-5,5,5,5", "--resolution", "48"],
    );
    // An infinite lattice of rings, cut.
    check_ok(
        "scenes/task6.ron",
        "task6.glb",
        &["--bounds", "-8,-4,-8,8,4,8", "--resolution", "64"],
    );
    // An animated scene at a time.
    check_ok(
        "scenes/appendix/twisted_torus.ron",
        "twisted.obj",
        &["--time", "0.7", "--resolution", "48"],
    );
}

#[test]
fn bad_flags_are_clear_errors() {
    let cases: &[(&[&str], &str)] = &[
        (
            &["mesh", "scenes/task1.ron", "-o", "cube.gltf"],
            "`cube.gltf`: unknown mesh format; expected a file name ending in .stl, .obj, .ply or .glb",
        ),
        (
            &["mesh", "scenes/task1.ron", "-o", "-"],
            "unknown mesh format",
        ),
        (&["mesh", "scenes/task4.ron"], "the scene is unbounded"),
        (&["mesh", "scenes/task4.ron"], "--bounds X0,Y0,Z0,X1,Y1,Z1"),
        (
            &["mesh", "scenes/task1.ron", "--bounds", "1,2,3"],
            "--bounds `1,2,3`: found 3 values; expected six numbers",
        ),
        (
            &["mesh", "scenes/task1.ron", "--bounds", "-1,-1,-1,1,one,1"],
            "`one` is not a finite number",
        ),
        (
            &["mesh", "scenes/task1.ron", "--bounds", "-1,1,-1,1,-1,1"],
            "Y0 = 1 is not below Y1 = -1",
        ),
        (
            &["mesh", "scenes/task1.ron", "--bounds", "5,5,5,6,6,6"],
            "found no surface of the scene inside the region",
        ),
        (
            &["mesh", "scenes/task3.ron", "--def", "object"],
            "--def: no definition `object`: expected one of `cube`, `ball`, `objects`; did you mean `objects`?",
        ),
        (
            &["mesh", "scenes/task1.ron", "--def", "cube"],
            "no definition `cube`: the scene has no definitions",
        ),
        (
            &["mesh", "scenes/task1.ron", "--resolution", "1"],
            "thinner than a cell (try a finer --resolution or --cell)",
        ),
        (
            &["mesh", "scenes/task1.ron", "--resolution", "0"],
            "a resolution of 0 cells along the longest side is out of range; expected 1 to 4096",
        ),
        (
            &["mesh", "scenes/task1.ron", "--resolution", "5000"],
            "out of range",
        ),
        (
            &["mesh", "scenes/task1.ron", "--cell", "-0.5"],
            "the cell size -0.5 is not a positive number",
        ),
        (
            &["mesh", "scenes/task1.ron", "--cell", "0.0000001"],
            "out of range",
        ),
        (
            &[
                "mesh",
                "scenes/task1.ron",
                "--resolution",
                "8",
                "--cell",
                "0.1",
            ],
            "cannot be used with",
        ),
        (
            &["mesh", "scenes/task1.ron", "--time", "inf"],
            "--time must be a finite number",
        ),
        (&["mesh", "scenes/no_such.ron"], "no_such.ron"),
    ];
    for (args, needle) in cases {
        check_error(args, needle);
    }
}
