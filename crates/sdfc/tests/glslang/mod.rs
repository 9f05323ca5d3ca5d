//! glslangValidator, as the test binaries of this crate run it. It must be present wherever
//! the tests run (CI installs glslang-tools): a missing validator fails rather than silently
//! skipping the dialect checks.

use std::sync::atomic::{AtomicUsize, Ordering};

/// Files written so far by this test binary: each check gets its own, since the tests of
/// one binary run in parallel threads of one process.
static CHECKS: AtomicUsize = AtomicUsize::new(0);

/// Has glslangValidator compile `source` as a `stage` (`frag` or `vert`) shader; `vulkan`
/// compiles it to SPIR-V, as a Vulkan driver reads GLSL 4.50. The error is its report.
pub fn validate(stage: &str, source: &str, vulkan: bool) -> Result<(), String> {
    let dir = std::env::temp_dir().join(format!("sdfc-glslang-{}", std::process::id()));
    std::fs::create_dir_all(&dir).unwrap();
    let n = CHECKS.fetch_add(1, Ordering::Relaxed);
    let path = dir.join(format!("shader{n}.{stage}"));
    std::fs::write(&path, source).unwrap();
    let mut cmd = std::process::Command::new("glslangValidator");
    if vulkan {
        cmd.arg("-V")
            .arg("-o")
            .arg(dir.join(format!("shader{n}.{stage}.spv")));
    }
    let out = cmd.arg(&path).output().map_err(|e| {
        format!("glslangValidator could not run ({e}); install Debian's glslang-tools")
    })?;
    if out.status.success() {
        Ok(())
    } else {
        Err(format!(
            "{}{}",
            String::from_utf8_lossy(&out.stdout),
            String::from_utf8_lossy(&out.stderr)
        ))
    }
}

/// Shadertoy's own wrapper around `mainImage`, as WebGL2 compiles it.
pub fn shadertoy_host(code: &str) -> String {
    format!(
        "#version 300 es\nprecision highp float;\nprecision highp int;\nuniform vec3 iResolution;\nuniform float iTime;\nuniform vec4 iMouse;\nout vec4 shadertoy_out;\n{code}\nvoid main() {{ mainImage(shadertoy_out, gl_FragCoord.xy); }}\n"
    )
}
