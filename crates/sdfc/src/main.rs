//! The `sdfc` command line: `check`, `compile`, `snapshot`, `eval`, `render`, `mesh`, `tasks`, `bench`
//! and `preview`.

mod bench;
mod cli;
mod diagnostics;
mod images;
mod mesh;
mod output;
mod point;
#[cfg(feature = "preview")]
mod preview;
mod progress;
mod render;
mod run;
mod scenes;
mod snapshot;
mod zip;

use std::process::ExitCode;

use clap::Parser;

/// The pipeline recurses over the scene; run it on a thread with a generous stack so that
/// even the deepest scene the parser accepts never overflows.
const STACK_BYTES: usize = 256 << 20;

fn main() -> ExitCode {
    sdfc_render::gpu::quiet_wsi_probe();
    // A bad command line is a bad input like any other: exit status 1, not clap's 2.
    let args = match cli::Cli::try_parse() {
        Ok(args) => args,
        Err(e) => {
            let _ = e.print();
            return ExitCode::from(if e.use_stderr() { 1 } else { 0 });
        }
    };
    let outcome = if matches!(args.command, cli::Command::Preview { .. }) {
        // Window systems want their event loop on the main thread; the preview compiles scenes
        // on its own large-stack worker.
        Some(run::run(args))
    } else {
        std::thread::Builder::new()
            .stack_size(STACK_BYTES)
            .spawn(move || run::run(args))
            .ok()
            .and_then(|h| h.join().ok())
    };
    match outcome {
        Some(Ok(())) => ExitCode::SUCCESS,
        Some(Err(failure)) => {
            failure.report();
            ExitCode::from(1)
        }
        None => {
            eprintln!(
                "error: internal compiler error (the worker thread stopped); please report this with the scene file"
            );
            ExitCode::from(1)
        }
    }
}
