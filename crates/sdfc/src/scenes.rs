//! The tick's six task scenes, built into the binary so that `sdfc tasks` works from any
//! folder, not only from the repository root.

use crate::diagnostics::Failure;

/// The six task scenes as `(path, text)`; the path names them in diagnostics, as if read
/// from the repository.
pub const TASKS: [(&str, &str); 6] = [
    (
        "scenes/task1.ron",
        include_str!("../../../scenes/task1.ron"),
    ),
    (
        "scenes/task2.ron",
        include_str!("../../../scenes/task2.ron"),
    ),
    (
        "scenes/task3.ron",
        include_str!("../../../scenes/task3.ron"),
    ),
    (
        "scenes/task4.ron",
        include_str!("../../../scenes/task4.ron"),
    ),
    (
        "scenes/task5.ron",
        include_str!("../../../scenes/task5.ron"),
    ),
    (
        "scenes/task6.ron",
        include_str!("../../../scenes/task6.ron"),
    ),
];

/// Lowers a built-in scene with the default accelerations; diagnostics name it `path`.
pub fn compile(path: &str, text: &str) -> Result<sdfc_ir::Program, Failure> {
    Ok(sdfc::Scene::parse(path, text)?
        .compile(sdfc::Accel::default())?
        .into_program())
}
